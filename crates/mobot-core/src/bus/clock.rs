//! The clock, injected like every other module so that a simulated robot runs on simulated time
//! and a test on a mock clock (the copper-rs and embassy-time way).

use super::ErrorType;
use crate::units::Instant;

/// A monotonic clock.
///
/// Report: section 6 (real-time constraints) and footnote 8 (predicate rate).
pub trait Clock: ErrorType {
    /// The time now.
    fn now(&mut self) -> Result<Instant, Self::Error>;
}

impl<T: Clock + ?Sized> Clock for &mut T {
    fn now(&mut self) -> Result<Instant, Self::Error> {
        T::now(self)
    }
}
