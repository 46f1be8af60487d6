//! The keywords of a motion (Figure 14) and how missing ones default from the robot's table.

use super::MotionKind;
use crate::bus::{Direction, Drive};
use crate::defaults::Defaults;
use crate::error::{ArgError, at_least_zero, finite, positive};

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
    /// `'by`: signed distance (mm or degrees); negative goes the other way. No default. With
    /// `'compliant`, how far the axis must be pushed (in `'dir`) for the motion to end.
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
    /// `'compliant`: leave the axis compliant instead of driving it (section 5.3, property 5):
    /// it yields to any push above this force (torque units); 0 leaves it free. `None`: drive it.
    pub compliant: Option<f32>,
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
            compliant: None,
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
        let compliant = match self.compliant {
            Some(level) => Some(at_least_zero("compliant", level)?),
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
            compliant,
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
    /// `'compliant`, if given: the force the axis yields at (0: free), checked not negative.
    pub compliant: Option<f32>,
}

impl Resolved {
    /// What the axis is told: a distance move when `'by` is given, else run in `'dir`. A
    /// compliant motion is free (`Drive::Compliant`) at level 0; above it, a zero-distance move
    /// that resets the axis's travel and leaves it holding still, at the level as its torque
    /// limit, so that it yields to a push above that ([`torque_limit`](Self::torque_limit)).
    pub fn drive(&self) -> Drive {
        match (self.compliant, self.by) {
            (Some(0.0), _) => Drive::Compliant,
            (Some(_), _) => Drive::Distance(0.0),
            (None, Some(by)) => Drive::Distance(by * self.dir.sign()),
            (None, None) => Drive::Velocity(self.dir),
        }
    }

    /// The torque limit the axis runs with: the compliance level of a braked compliant motion,
    /// else `'torque`.
    pub fn torque_limit(&self) -> f32 {
        match self.compliant {
            Some(level) if level > 0.0 => level,
            _ => self.torque,
        }
    }

    /// Whether a compliant motion with `'by` has been pushed that far: travel `position` (axis
    /// units) at least `by` in `'dir` (a compliant axis reports no `done` of its own).
    pub fn pushed_by(&self, position: f32) -> bool {
        match (self.compliant, self.by) {
            (Some(_), Some(by)) => {
                let want = by * self.dir.sign();
                if want >= 0.0 {
                    position >= want
                } else {
                    position <= want
                }
            }
            _ => false,
        }
    }
}
