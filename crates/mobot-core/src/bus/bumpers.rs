//! The bumper ring: push-button switches around the robot that detect contact and, read together,
//! measure the relative orientation of a face (section 6.2.3, [JR93]).

use super::ErrorType;
use crate::units::{Degrees, SwitchId};

/// Which switches are compressed: bit `i` is switch `i` (what `(read-bumpers)` returns).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
///
/// Report: section 6.2.3 (the pushbutton bumpers) and Figure 13's `(read-bumpers)`.
pub struct BumperMask(pub u32);

impl BumperMask {
    /// No switch compressed.
    pub const NONE: BumperMask = BumperMask(0);

    /// Whether switch `id` is compressed.
    pub const fn is_pressed(self, id: SwitchId) -> bool {
        id.0 < 32 && self.0 & (1 << id.0) != 0
    }

    /// Whether no switch is compressed (`(zero? (read-bumpers))`).
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// How many switches are compressed.
    pub const fn count(self) -> u32 {
        self.0.count_ones()
    }

    /// This mask with switch `id` compressed.
    pub const fn with(self, id: SwitchId) -> BumperMask {
        if id.0 < 32 {
            BumperMask(self.0 | (1 << id.0))
        } else {
            self
        }
    }
}

/// How the switches are laid out, which decides how a circuit reads them (report section 7: a
/// flat blade and a semicircular bumper interact with a face differently, so circuits are
/// transformed for one or the other).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BumperShape {
    /// Around a round body (TOMMY, LILY): the body turns in place without moving its rim.
    Ring,
    /// Along a flat front edge (CAMEL): turning in place swings the blade's ends on and off a
    /// face.
    Blade,
}

/// A ring (or, on CAMEL, a line) of bumper switches.
///
/// Report: sections 5.2 and 6.2.3, Figure 8 (align reads the bumper configuration).
pub trait BumperRing: ErrorType {
    /// How many switches there are (at most 32).
    fn switch_count(&self) -> u8;
    /// Where switch `id` sits, as a bearing from the robot's heading (counter-clockwise positive).
    /// Circuits use it to tell front, left and right switches apart on any robot.
    fn switch_bearing(&self, id: SwitchId) -> Degrees;
    /// How the switches are laid out.
    fn bumper_shape(&self) -> BumperShape;
    /// The switches compressed now.
    fn read_bumpers(&mut self) -> Result<BumperMask, Self::Error>;
}

impl<T: BumperRing + ?Sized> BumperRing for &mut T {
    fn switch_count(&self) -> u8 {
        T::switch_count(self)
    }
    fn switch_bearing(&self, id: SwitchId) -> Degrees {
        T::switch_bearing(self, id)
    }
    fn bumper_shape(&self) -> BumperShape {
        T::bumper_shape(self)
    }
    fn read_bumpers(&mut self) -> Result<BumperMask, Self::Error> {
        T::read_bumpers(self)
    }
}
