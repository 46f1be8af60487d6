//! The motor and sensor bus (section 6.2.2): one trait per capability, in the style of
//! embedded-hal 1.0. Every call is fallible and every error has a [`kind`](Error::kind); a real
//! robot base or the simulator implements the traits, and `&mut T` forwards them.

mod bumpers;
mod clock;
mod error;
mod odometry;
mod panel;
mod sonar;
mod wheelbase;

pub use bumpers::{BumperMask, BumperRing, BumperShape};
pub use clock::Clock;
pub use error::{Error, ErrorKind, ErrorType};
pub use odometry::{Odometry, Pose};
pub use panel::{Buttons, Color, Leds};
pub use sonar::SonarRing;
pub use wheelbase::{Axis, AxisStatus, Direction, Drive, Param, ParamKind, Wheelbase};

/// A whole robot: every capability on one bus with one error type. Implemented for every type
/// that implements them all.
///
/// Report: section 6.2.2: "each robot contains, on average, more than nine individual processors".
pub trait Bus: Wheelbase + BumperRing + SonarRing + Odometry + Buttons + Leds + Clock {}

impl<T: Wheelbase + BumperRing + SonarRing + Odometry + Buttons + Leds + Clock + ?Sized> Bus for T {}
