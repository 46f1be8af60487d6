//! The per-robot defaults table behind every motion keyword (section 6.2.1: "a set of defaults
//! must be maintained, and there are `set-default!` and `get-default` functions").

use core::str::FromStr;

use crate::bus::{Axis, Direction};
use crate::error::{ArgError, Problem, UnknownKey, finite, positive};

/// A key of the defaults table: the keywords of Figure 14 for `translate`, and the same for
/// `rotate` with a `rotate_` prefix.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DefaultKey {
    /// `'vel` of `translate`, mm/s.
    Vel,
    /// `'accel` of `translate`, mm/s².
    Accel,
    /// `'dir` of `translate`, +1 or −1.
    Dir,
    /// `'torque` of `translate`.
    Torque,
    /// `'vel` of `rotate`, degrees/s.
    RotateVel,
    /// `'accel` of `rotate`, degrees/s².
    RotateAccel,
    /// `'dir` of `rotate`, +1 (counter-clockwise) or −1.
    RotateDir,
    /// `'torque` of `rotate`.
    RotateTorque,
}

impl DefaultKey {
    /// Every key, in table order.
    pub const ALL: [DefaultKey; 8] = [
        DefaultKey::Vel,
        DefaultKey::Accel,
        DefaultKey::Dir,
        DefaultKey::Torque,
        DefaultKey::RotateVel,
        DefaultKey::RotateAccel,
        DefaultKey::RotateDir,
        DefaultKey::RotateTorque,
    ];

    /// The key's name as users spell it (`"vel"`, `"rotate_torque"`, ...).
    pub const fn name(self) -> &'static str {
        match self {
            DefaultKey::Vel => "vel",
            DefaultKey::Accel => "accel",
            DefaultKey::Dir => "dir",
            DefaultKey::Torque => "torque",
            DefaultKey::RotateVel => "rotate_vel",
            DefaultKey::RotateAccel => "rotate_accel",
            DefaultKey::RotateDir => "rotate_dir",
            DefaultKey::RotateTorque => "rotate_torque",
        }
    }

    /// The key for `keyword` ("vel", "accel", "dir", "torque") of a motion on `axis`.
    pub const fn of(axis: Axis, keyword: Keyword) -> DefaultKey {
        match (axis, keyword) {
            (Axis::Translation, Keyword::Vel) => DefaultKey::Vel,
            (Axis::Translation, Keyword::Accel) => DefaultKey::Accel,
            (Axis::Translation, Keyword::Dir) => DefaultKey::Dir,
            (Axis::Translation, Keyword::Torque) => DefaultKey::Torque,
            (Axis::Rotation, Keyword::Vel) => DefaultKey::RotateVel,
            (Axis::Rotation, Keyword::Accel) => DefaultKey::RotateAccel,
            (Axis::Rotation, Keyword::Dir) => DefaultKey::RotateDir,
            (Axis::Rotation, Keyword::Torque) => DefaultKey::RotateTorque,
        }
    }

    /// Checks that `value` is allowed for this key.
    pub fn validate(self, value: f32) -> Result<f32, ArgError> {
        let name = self.name();
        match self {
            DefaultKey::Dir | DefaultKey::RotateDir => {
                finite(name, value)?;
                if value == 1.0 || value == -1.0 {
                    Ok(value)
                } else {
                    Err(ArgError {
                        name,
                        problem: Problem::NotADirection,
                        value,
                    })
                }
            }
            _ => positive(name, value),
        }
    }
}

impl FromStr for DefaultKey {
    type Err = UnknownKey;
    fn from_str(s: &str) -> Result<Self, UnknownKey> {
        DefaultKey::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or(UnknownKey)
    }
}

/// A motion keyword that has a default (Figure 14; `'by`, `'until` and `'on-exit` have none that
/// can be changed).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Keyword {
    /// `'vel`.
    Vel,
    /// `'accel`.
    Accel,
    /// `'dir`.
    Dir,
    /// `'torque`.
    Torque,
}

/// The defaults a motion on one axis resolves to.
#[derive(Clone, Copy, Debug, PartialEq)]
///
/// Report: Figure 14.
pub struct AxisDefaults {
    /// Speed.
    pub vel: f32,
    /// Acceleration.
    pub accel: f32,
    /// Direction.
    pub dir: Direction,
    /// Torque limit.
    pub torque: f32,
}

/// The defaults table of one robot.
#[derive(Clone, Copy, Debug, PartialEq)]
///
/// Report: section 6.2.1 and Figure 14.
pub struct Defaults {
    values: [f32; 8],
}

impl Defaults {
    /// Figure 14: `'vel` 300 mm/s, `'accel` 225 mm/s², `'dir` 1, `'torque` 180. The report gives
    /// no rotation defaults; ours are 45 °/s and 90 °/s² (a 305 mm disc's rim then moves at
    /// 120 mm/s, below the translation default) with the same direction and torque.
    pub const FIGURE_14: Defaults = Defaults {
        values: [300.0, 225.0, 1.0, 180.0, 45.0, 90.0, 1.0, 180.0],
    };

    /// The value of `key`.
    pub fn get(&self, key: DefaultKey) -> f32 {
        self.values[key as usize]
    }

    /// Sets `key` to `value` after checking it; a rejected value leaves the table unchanged.
    pub fn set(&mut self, key: DefaultKey, value: f32) -> Result<(), ArgError> {
        self.values[key as usize] = key.validate(value)?;
        Ok(())
    }

    /// The defaults of a motion on `axis`.
    pub fn for_axis(&self, axis: Axis) -> AxisDefaults {
        let dir = self.get(DefaultKey::of(axis, Keyword::Dir));
        AxisDefaults {
            vel: self.get(DefaultKey::of(axis, Keyword::Vel)),
            accel: self.get(DefaultKey::of(axis, Keyword::Accel)),
            dir: if dir < 0.0 {
                Direction::Reverse
            } else {
                Direction::Forward
            },
            torque: self.get(DefaultKey::of(axis, Keyword::Torque)),
        }
    }
}

impl Default for Defaults {
    fn default() -> Self {
        Defaults::FIGURE_14
    }
}
