//! Units and ids at the bus edge: millimetres, degrees and seconds, the report's units (Figure 14).

use core::ops::{Add, Sub};

/// A length in millimetres.
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
///
/// Report: section 6.2.1 (Figure 13's distances are in mm).
pub struct Millimetres(pub f32);

/// An angle in degrees; counter-clockwise is positive, 0° faces the robot's front.
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
///
/// Report: section 5.1 (θ, the relative orientation).
pub struct Degrees(pub f32);

/// A duration in seconds.
#[derive(Clone, Copy, Debug, Default, PartialEq, PartialOrd)]
///
/// Report: section 6.2.1.
pub struct Seconds(pub f32);

/// A point in time read from the robot's [`Clock`](crate::bus::Clock), in microseconds since power-on.
///
/// Integer microseconds so that time never loses resolution on a long run (an `f32` of seconds
/// would after a few hours).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
///
/// Report: section 6.
pub struct Instant(pub u64);

impl Instant {
    /// The time from `earlier` to `self` (zero if `earlier` is later).
    pub fn since(self, earlier: Instant) -> Seconds {
        Seconds(self.0.saturating_sub(earlier.0) as f32 * 1e-6)
    }
}

impl Add<Seconds> for Instant {
    type Output = Instant;
    /// Negative and NaN durations add nothing; durations round to the microsecond.
    fn add(self, d: Seconds) -> Instant {
        let us = if d.0 > 0.0 {
            (d.0 as f64 * 1e6 + 0.5) as u64
        } else {
            0
        };
        Instant(self.0.saturating_add(us))
    }
}

impl Sub for Instant {
    type Output = Seconds;
    fn sub(self, earlier: Instant) -> Seconds {
        self.since(earlier)
    }
}

macro_rules! id {
    ($(#[$doc:meta])* $name:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
        pub struct $name(pub u8);
    };
}

id!(
    /// One bumper switch of a bumper ring, numbered from 0.
    SwitchId
);
id!(
    /// One sonar unit of a sonar ring, numbered from 0 (Figure 13's `(read-sonar 2)`).
    SonarId
);
id!(
    /// One push-button on top of the robot (section 6.2.3).
    ButtonId
);
id!(
    /// One LED on top of the robot (section 6.2.3).
    LedId
);
