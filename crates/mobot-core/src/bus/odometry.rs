//! Odometry: the robot's own dead-reckoned pose from its encoders. It drifts and slips; ground
//! truth is something only an outside observer has.

use super::ErrorType;
use crate::units::{Degrees, Millimetres};

/// A planar pose: x right, y up, heading 0° along +x, counter-clockwise positive.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
///
/// Report: section 5.3 (odometry drifts; the Pusher/Steerer compensates by sensing).
pub struct Pose {
    /// x, mm.
    pub x: Millimetres,
    /// y, mm.
    pub y: Millimetres,
    /// Heading, degrees.
    pub heading: Degrees,
}

/// The encoders' estimate of where the robot is.
///
/// Report: section 5.3 and Figure 13 (`stopped?` "is triggered by checking odometry").
pub trait Odometry: ErrorType {
    /// The dead-reckoned pose since power-on.
    fn odometry(&mut self) -> Result<Pose, Self::Error>;
}

impl<T: Odometry + ?Sized> Odometry for &mut T {
    fn odometry(&mut self) -> Result<Pose, Self::Error> {
        T::odometry(self)
    }
}
