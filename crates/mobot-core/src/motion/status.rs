//! What a termination predicate sees, and what a motion returns.

use crate::bus::{Axis, BumperMask};
use crate::units::Seconds;

/// Which motion function.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
///
/// Report: Figure 13.
pub enum MotionKind {
    /// `translate`: along the heading, in mm.
    Translate,
    /// `rotate`: turning in place, in degrees.
    Rotate,
}

impl MotionKind {
    /// The wheelbase axis it drives.
    pub const fn axis(self) -> Axis {
        match self {
            MotionKind::Translate => Axis::Translation,
            MotionKind::Rotate => Axis::Rotation,
        }
    }

    /// `"translate"` or `"rotate"`.
    pub const fn name(self) -> &'static str {
        match self {
            MotionKind::Translate => "translate",
            MotionKind::Rotate => "rotate",
        }
    }

    /// `"mm"` or `"deg"`.
    pub const fn unit(self) -> &'static str {
        match self {
            MotionKind::Translate => "mm",
            MotionKind::Rotate => "deg",
        }
    }
}

/// "The current knowledge of the status of the motion" (section 6.2.1), given to the predicate
/// at every control tick and carried by an impediment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotionStatus {
    /// Which motion.
    pub motion: MotionKind,
    /// Signed travel since the motion started (mm or degrees).
    pub distance: f32,
    /// Signed velocity now (mm/s or degrees/s).
    pub velocity: f32,
    /// Time since the motion started.
    pub time: Seconds,
    /// The impediment detector fired (`impediment?`).
    pub stalled: bool,
    /// A `'by` move completed (`stopped?`).
    pub done: bool,
    /// The bumper switches compressed now.
    pub bumpers: BumperMask,
    /// How many times the predicate has been evaluated before this one.
    pub ticks: u32,
}

/// How a motion ended, when it ended without an error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: Figures 12, 13 and 17.
pub enum Outcome<T> {
    /// The `'until` predicate stopped it with this value.
    Until(T),
    /// The `'by` distance was covered (Scheme's `#t`).
    Completed,
    /// An impediment occurred while tolerated (Figure 17 Example 3: `'impediment`).
    Impediment,
    /// A replaced impediment handler returned this value.
    Handled(i32),
}

impl<T> Outcome<T> {
    /// The predicate's value, if the predicate ended the motion.
    pub fn until(self) -> Option<T> {
        match self {
            Outcome::Until(v) => Some(v),
            _ => None,
        }
    }

    /// Whether the motion ended on an impediment (tolerated or handled).
    pub fn is_impediment(&self) -> bool {
        matches!(self, Outcome::Impediment | Outcome::Handled(_))
    }
}
