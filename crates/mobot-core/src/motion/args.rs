//! The keywords of a motion (Figure 14) and how missing ones default from the robot's table.

use super::MotionKind;
use crate::bus::{Direction, Drive};
use crate::defaults::Defaults;
use crate::error::{ArgError, finite, positive};

/// Figure 14's `'on-exit`: what to do when the motion ends without an impediment.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum OnExit {
    /// `(stop)`: halt the axis (the default).
    #[default]
    Stop,
    /// Leave the axis running, so the next motion takes over without stopping (the axis is free
    /// for it at once).
    Continue,
}

/// The keywords given to one call of `translate` or `rotate`; `None` means "use the default".
#[derive(Clone, Copy, Debug, PartialEq)]
///
/// Report: Figure 14.
pub struct MotionArgs {
    /// Which motion.
    pub kind: MotionKind,
    /// `'by`: signed distance (mm or degrees); negative goes the other way. No default.
    pub by: Option<f32>,
    /// `'vel`: speed, positive.
    pub vel: Option<f32>,
    /// `'accel`: acceleration, positive.
    pub accel: Option<f32>,
    /// `'dir`: direction of travel.
    pub dir: Option<Direction>,
    /// `'torque`: torque limit and stall threshold, positive.
    pub torque: Option<f32>,
    /// `'on-exit`.
    pub on_exit: OnExit,
}

impl MotionArgs {
    /// No keywords: every value from the defaults.
    pub const fn new(kind: MotionKind) -> MotionArgs {
        MotionArgs {
            kind,
            by: None,
            vel: None,
            accel: None,
            dir: None,
            torque: None,
            on_exit: OnExit::Stop,
        }
    }

    /// Fills in the defaults and checks every value. Nothing is sent to the bus before this
    /// succeeds, so a bad argument never moves the robot.
    pub fn resolve(&self, defaults: &Defaults) -> Result<Resolved, ArgError> {
        let d = defaults.for_axis(self.kind.axis());
        // Errors name the defaults key the value stands for, e.g. `rotate_vel`.
        let rotating = self.kind == MotionKind::Rotate;
        let name = |t: &'static str, r: &'static str| if rotating { r } else { t };
        let by = match self.by {
            Some(by) => Some(finite("by", by)?),
            None => None,
        };
        Ok(Resolved {
            kind: self.kind,
            by,
            vel: positive(name("vel", "rotate_vel"), self.vel.unwrap_or(d.vel))?,
            accel: positive(name("accel", "rotate_accel"), self.accel.unwrap_or(d.accel))?,
            dir: self.dir.unwrap_or(d.dir),
            torque: positive(
                name("torque", "rotate_torque"),
                self.torque.unwrap_or(d.torque),
            )?,
            on_exit: self.on_exit,
        })
    }
}

/// A motion's keywords with every default filled in and every value checked.
#[derive(Clone, Copy, Debug, PartialEq)]
///
/// Report: Figures 13-14.
pub struct Resolved {
    /// Which motion.
    pub kind: MotionKind,
    /// `'by`, if given.
    pub by: Option<f32>,
    /// Speed.
    pub vel: f32,
    /// Acceleration.
    pub accel: f32,
    /// Direction.
    pub dir: Direction,
    /// Torque limit.
    pub torque: f32,
    /// `'on-exit`.
    pub on_exit: OnExit,
}

impl Resolved {
    /// What the axis is told: a distance move when `'by` is given, else run in `'dir`.
    pub fn drive(&self) -> Drive {
        match self.by {
            Some(by) => Drive::Distance(by * self.dir.sign()),
            None => Drive::Velocity(self.dir),
        }
    }
}
