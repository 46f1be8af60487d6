//! Reading the bumpers as the report's robots did: which switches face front, left and right on
//! this robot (from the bus's own geometry, so the same circuit runs on any bumper layout), and
//! the relative orientation of the contacted face (\[JR93\]; section 5.1: "our robots can use their
//! pushbutton bumpers to measure the relative angle between their heading and the orientation of
//! the face").

use mobot_core::Robot;
use mobot_core::bus::{BumperMask, BumperRing, BumperShape, Bus};
use mobot_core::units::{Degrees, SwitchId};

/// Most switches a layout can hold (a [`BumperMask`] has 32 bits).
pub const MAX_SWITCHES: usize = 32;

/// Where the contact is, as the bumpers tell it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// No switch is pressed.
    None,
    /// Both front switches are pressed: the face is square ahead (Figure 8: "terminate").
    Front,
    /// The pressed switches lie to the left of the heading.
    Left,
    /// The pressed switches lie to the right.
    Right,
}

/// A robot's bumper geometry: each switch's bearing, and the front pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BumperLayout {
    count: usize,
    bearings: [f32; MAX_SWITCHES],
    front_left: u8,
    front_right: u8,
    shape: BumperShape,
}

impl BumperLayout {
    /// Reads the layout from a bumper ring. The front pair is the pair whose closing together
    /// means the face is square: on a ring, the switch with the smallest positive bearing (left)
    /// and the one with the largest negative bearing (right); on a blade, its two ends (the
    /// widest pair, so the finest angle: atan(δ/w)).
    pub fn of<R: BumperRing + ?Sized>(ring: &R) -> BumperLayout {
        let count = (ring.switch_count() as usize).min(MAX_SWITCHES);
        let shape = ring.bumper_shape();
        let mut bearings = [0.0; MAX_SWITCHES];
        let (mut front_left, mut front_right) = (0u8, 0u8);
        // Ring: nearest the heading on each side. Blade: farthest from it.
        let nearer = |b: f32, best: f32| match shape {
            BumperShape::Ring => b.abs() < best.abs(),
            BumperShape::Blade => b.abs() > best.abs(),
        };
        let start = match shape {
            BumperShape::Ring => f32::INFINITY,
            BumperShape::Blade => 0.0,
        };
        let (mut best_left, mut best_right) = (start, -start);
        for (i, b) in bearings.iter_mut().enumerate().take(count) {
            *b = wrap(ring.switch_bearing(SwitchId(i as u8)).0);
            if *b >= 0.0 && nearer(*b, best_left) {
                best_left = *b;
                front_left = i as u8;
            }
            if *b < 0.0 && nearer(*b, best_right) {
                best_right = *b;
                front_right = i as u8;
            }
        }
        BumperLayout {
            count,
            bearings,
            front_left,
            front_right,
            shape,
        }
    }

    /// How the switches are laid out (a blade gets the transformed circuits, section 7).
    pub fn shape(&self) -> BumperShape {
        self.shape
    }

    /// The layout of `robot`'s bumpers.
    pub fn of_robot<B: Bus>(robot: &Robot<B>) -> BumperLayout {
        robot.with_bus(|bus| BumperLayout::of(&*bus))
    }

    /// How many switches.
    pub fn count(&self) -> usize {
        self.count
    }

    /// The bearing of switch `id` from the heading, in (−180°, 180°] (0 for a switch the
    /// layout does not hold).
    pub fn bearing(&self, id: SwitchId) -> Degrees {
        Degrees(self.bearings.get(id.0 as usize).copied().unwrap_or(0.0))
    }

    /// The front pair (left, right).
    pub fn front_pair(&self) -> (SwitchId, SwitchId) {
        (SwitchId(self.front_left), SwitchId(self.front_right))
    }

    /// Whether both front switches are pressed (Figure 8's termination test).
    pub fn front_pair_pressed(&self, mask: BumperMask) -> bool {
        mask.is_pressed(SwitchId(self.front_left)) && mask.is_pressed(SwitchId(self.front_right))
    }

    /// Which side the pressed switches are on.
    pub fn side(&self, mask: BumperMask) -> Side {
        if self.front_pair_pressed(mask) {
            return Side::Front;
        }
        match self.contact_bearing(mask) {
            None => Side::None,
            Some(b) if b.0 >= 0.0 => Side::Left,
            Some(_) => Side::Right,
        }
    }

    /// The bearing of the contact: the circular mean of the pressed switches' bearings, the
    /// estimate of the face normal's direction from the heading. `None` without contact.
    pub fn contact_bearing(&self, mask: BumperMask) -> Option<Degrees> {
        let (mut sx, mut sy, mut n) = (0.0f32, 0.0f32, 0);
        for i in 0..self.count {
            if mask.is_pressed(SwitchId(i as u8)) {
                let r = self.bearings[i].to_radians();
                sx += libm::cosf(r);
                sy += libm::sinf(r);
                n += 1;
            }
        }
        (n > 0).then(|| Degrees(libm::atan2f(sy, sx).to_degrees()))
    }
}

/// `(measure-theta)`: the relative orientation of the contacted face, in degrees, from the
/// bumpers now: 0 when it is square ahead, positive when its normal lies to the left. `None`
/// without contact.
pub fn measure_theta<B: Bus>(robot: &Robot<B>) -> Result<Option<Degrees>, B::Error> {
    let layout = BumperLayout::of_robot(robot);
    Ok(layout.contact_bearing(robot.read_bumpers()?))
}

/// An angle in (−180°, 180°].
pub fn wrap(deg: f32) -> f32 {
    let mut d = deg % 360.0;
    if d > 180.0 {
        d -= 360.0;
    } else if d <= -180.0 {
        d += 360.0;
    }
    d
}
