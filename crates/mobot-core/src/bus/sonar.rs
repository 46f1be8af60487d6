//! The sonar ring: range sensors around the robot (Figure 13's `(read-sonar 2)`; the wall and
//! corner detector of [JR93] that `graze` uses).

use super::ErrorType;
use crate::units::{Degrees, Millimetres, SonarId};

/// A ring of sonar units, each pinging at its own rate.
///
/// Report: section 5.2 (graze's sonar corner detector) and Figure 13's `(read-sonar 2)`.
pub trait SonarRing: ErrorType {
    /// How many units there are.
    fn sonar_count(&self) -> u8;
    /// Where unit `id` points, as a bearing from the robot's heading.
    fn sonar_bearing(&self, id: SonarId) -> Degrees;
    /// The last range unit `id` measured, or `None` when nothing echoed.
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, Self::Error>;
}

impl<T: SonarRing + ?Sized> SonarRing for &mut T {
    fn sonar_count(&self) -> u8 {
        T::sonar_count(self)
    }
    fn sonar_bearing(&self, id: SonarId) -> Degrees {
        T::sonar_bearing(self, id)
    }
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, Self::Error> {
        T::read_sonar(self, id)
    }
}
