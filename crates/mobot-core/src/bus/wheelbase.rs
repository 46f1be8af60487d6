//! The wheelbase: a translation axis and a rotation axis, each a force-limited velocity servo run
//! by its own processor (section 6.2.2), which keeps its parameters between motions.

use super::ErrorType;

/// One axis of a synchro-drive wheelbase. Translation is in mm, mm/s, mm/s²; rotation in degrees,
/// degrees/s, degrees/s² ("axis units").
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
///
/// Report: section 5.3 ("the rotational and translational motions here are decoupled").
pub enum Axis {
    /// Forward and backward along the heading.
    Translation,
    /// Turning the heading in place.
    Rotation,
}

impl Axis {
    /// Both axes, in their fixed order.
    pub const ALL: [Axis; 2] = [Axis::Translation, Axis::Rotation];

    /// 0 for translation, 1 for rotation.
    pub const fn index(self) -> usize {
        self as usize
    }
}

/// Which parameter of an axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
///
/// Report: Figures 14 and 16.
pub enum ParamKind {
    /// Cruise speed (axis units per second), always positive.
    Speed,
    /// Acceleration (axis units per second²), always positive.
    Accel,
    /// Torque limit, which is also the stall threshold (footnote 9), always positive.
    Torque,
}

/// A wheelbase parameter: the key of the write-through cache (Figure 16's `translate-speed`,
/// `translate-accel`, `translate-torque`, and the same for rotation).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Param {
    /// The axis it belongs to.
    pub axis: Axis,
    /// Which of its parameters.
    pub kind: ParamKind,
}

impl Param {
    /// Figure 16's `translate-speed`.
    pub const TRANSLATE_SPEED: Param = Param::new(Axis::Translation, ParamKind::Speed);
    /// Figure 16's `translate-accel`.
    pub const TRANSLATE_ACCEL: Param = Param::new(Axis::Translation, ParamKind::Accel);
    /// Figure 16's `translate-torque`.
    pub const TRANSLATE_TORQUE: Param = Param::new(Axis::Translation, ParamKind::Torque);
    /// Rotation speed.
    pub const ROTATE_SPEED: Param = Param::new(Axis::Rotation, ParamKind::Speed);
    /// Rotation acceleration.
    pub const ROTATE_ACCEL: Param = Param::new(Axis::Rotation, ParamKind::Accel);
    /// Rotation torque limit.
    pub const ROTATE_TORQUE: Param = Param::new(Axis::Rotation, ParamKind::Torque);
    /// Every parameter, in the order of [`Param::index`].
    pub const ALL: [Param; 6] = [
        Param::TRANSLATE_SPEED,
        Param::TRANSLATE_ACCEL,
        Param::TRANSLATE_TORQUE,
        Param::ROTATE_SPEED,
        Param::ROTATE_ACCEL,
        Param::ROTATE_TORQUE,
    ];
    /// How many parameters a wheelbase has.
    pub const COUNT: usize = 6;

    /// The parameter `kind` of `axis`.
    pub const fn new(axis: Axis, kind: ParamKind) -> Param {
        Param { axis, kind }
    }

    /// A dense index in `0..Param::COUNT`, for fixed-size tables.
    pub const fn index(self) -> usize {
        self.axis as usize * 3 + self.kind as usize
    }
}

/// Direction of travel (Figure 14's `'dir`: forward is positive).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Direction {
    /// `'dir 1`: forward, or counter-clockwise for rotation.
    #[default]
    Forward,
    /// `'dir -1`: backward, or clockwise for rotation.
    Reverse,
}

impl Direction {
    /// +1 or −1.
    pub const fn sign(self) -> f32 {
        match self {
            Direction::Forward => 1.0,
            Direction::Reverse => -1.0,
        }
    }

    /// The opposite direction.
    pub const fn reversed(self) -> Direction {
        match self {
            Direction::Forward => Direction::Reverse,
            Direction::Reverse => Direction::Forward,
        }
    }
}

/// What an axis is told to do when started.
#[derive(Clone, Copy, Debug, PartialEq)]
///
/// Report: Figures 13-14 and section 5.3, property 5.
pub enum Drive {
    /// Run at the axis speed in this direction until stopped.
    Velocity(Direction),
    /// Move this signed distance (axis units) from where the axis is, then stop: the `'by` motion.
    Distance(f32),
    /// Leave the axis free: it turns only as outside forces make it (the Steerer's translation,
    /// section 5.3, property 5). A module that cannot do this reports `NotSupported`.
    Compliant,
}

/// What the axis's processor reports about the current motion (section 6.2.1: "the motion
/// controller reports this status information").
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AxisStatus {
    /// Signed travel since the last start, axis units.
    pub position: f32,
    /// Signed velocity, axis units per second.
    pub velocity: f32,
    /// The impediment detector fired: holding the speed would take more than the torque limit.
    /// The module has stopped the motor (footnote 7).
    pub stalled: bool,
    /// A [`Drive::Distance`] move has completed (Figure 13's `stopped?`).
    pub done: bool,
}

/// The wheelbase module: two axes with cached parameters, start, stop and status.
///
/// Report: sections 6.2.1-6.2.2 and footnote 7.
pub trait Wheelbase: ErrorType {
    /// Sets one parameter on the module (an RPC on a real robot).
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), Self::Error>;
    /// Starts `axis` with the parameters the module holds.
    fn start(&mut self, axis: Axis, drive: Drive) -> Result<(), Self::Error>;
    /// Stops `axis` (decelerating at its acceleration).
    fn stop(&mut self, axis: Axis) -> Result<(), Self::Error>;
    /// The status of the current or last motion of `axis`.
    fn status(&mut self, axis: Axis) -> Result<AxisStatus, Self::Error>;
    /// How many times the module has reset since power-on. A change means it forgot its
    /// parameters (footnote 10).
    fn reset_count(&mut self) -> Result<u32, Self::Error>;
}

impl<T: Wheelbase + ?Sized> Wheelbase for &mut T {
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), Self::Error> {
        T::write_param(self, param, value)
    }
    fn start(&mut self, axis: Axis, drive: Drive) -> Result<(), Self::Error> {
        T::start(self, axis, drive)
    }
    fn stop(&mut self, axis: Axis) -> Result<(), Self::Error> {
        T::stop(self, axis)
    }
    fn status(&mut self, axis: Axis) -> Result<AxisStatus, Self::Error> {
        T::status(self, axis)
    }
    fn reset_count(&mut self) -> Result<u32, Self::Error> {
        T::reset_count(self)
    }
}
