//! Errors of the core's own calls: a bad argument is a typed error at the call, never a panic and
//! never a silently clamped value.

use core::fmt;

use crate::bus::Axis;
use crate::motion::MotionStatus;

/// What is wrong with an argument.
#[derive(Clone, Copy, Debug, PartialEq)]
///
/// Report: Figure 14 (the keywords' domains).
pub enum Problem {
    /// NaN or infinite.
    NotFinite,
    /// Zero or negative where only a positive value makes sense (a speed, an acceleration, a
    /// torque limit: a zero torque limit would stall at once).
    NotPositive,
    /// Negative where zero is the least (a sleep's duration).
    Negative,
    /// Not +1 or −1 (`'dir`).
    NotADirection,
}

/// A rejected argument: its name (the report's keyword), the problem and the value given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArgError {
    /// The argument's name, e.g. `"vel"` or `"rotate_accel"`.
    pub name: &'static str,
    /// What is wrong with it.
    pub problem: Problem,
    /// The value that was given.
    pub value: f32,
}

impl fmt::Display for ArgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let want = match self.problem {
            Problem::NotFinite => "a finite number",
            Problem::NotPositive => "positive",
            Problem::Negative => "zero or more",
            Problem::NotADirection => "1 or -1",
        };
        write!(f, "`{}` must be {}, got {}", self.name, want, self.value)
    }
}

/// A default key that does not exist (`set_default("speed", ..)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: section 6.2.1 (`set-default!`).
pub struct UnknownKey;

impl fmt::Display for UnknownKey {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("unknown default key (expected one of vel, accel, dir, torque, rotate_vel, rotate_accel, rotate_dir, rotate_torque)")
    }
}

/// Checks that `value` is finite and positive.
pub(crate) fn positive(name: &'static str, value: f32) -> Result<f32, ArgError> {
    if !value.is_finite() {
        Err(ArgError {
            name,
            problem: Problem::NotFinite,
            value,
        })
    } else if value <= 0.0 {
        Err(ArgError {
            name,
            problem: Problem::NotPositive,
            value,
        })
    } else {
        Ok(value)
    }
}

/// Checks that `value` is finite and not negative.
pub(crate) fn at_least_zero(name: &'static str, value: f32) -> Result<f32, ArgError> {
    if finite(name, value)? < 0.0 {
        Err(ArgError {
            name,
            problem: Problem::Negative,
            value,
        })
    } else {
        Ok(value)
    }
}

/// Checks that `value` is finite.
pub(crate) fn finite(name: &'static str, value: f32) -> Result<f32, ArgError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ArgError {
            name,
            problem: Problem::NotFinite,
            value,
        })
    }
}

/// Why a motion (or a sleep) did not end with a result.
#[derive(Clone, Copy, Debug, PartialEq)]
///
/// Report: section 6.3 and Figure 17 Example 2.
pub enum MotionError<E> {
    /// An argument was rejected before anything moved.
    Arg(ArgError),
    /// The impediment detector fired and the handler raised it (section 6.3, Figure 17 Example
    /// 2: "Error: Impediment translate"). The motors were stopped; the status is the debugger's.
    Impediment(MotionStatus),
    /// The wheelbase reset during the motion (footnote 10) and forgot it: the cache wrote every
    /// parameter back, but the motion did not complete. The status is the last one read.
    ModuleReset(MotionStatus),
    /// Another motion already drives this axis.
    AxisBusy(Axis),
    /// The bus failed. The motion's axis was told to stop (best effort).
    Bus(E),
}

/// A bus error inside a robot program converts with `?`, so one program can mix sensor reads and
/// motions.
impl<E> From<E> for MotionError<E> {
    fn from(e: E) -> Self {
        MotionError::Bus(e)
    }
}

impl<E> MotionError<E> {
    /// The same error with the bus error mapped by `f` (e.g. to its kind).
    pub fn map_bus<F>(self, f: impl FnOnce(E) -> F) -> MotionError<F> {
        match self {
            MotionError::Arg(a) => MotionError::Arg(a),
            MotionError::Impediment(s) => MotionError::Impediment(s),
            MotionError::ModuleReset(s) => MotionError::ModuleReset(s),
            MotionError::AxisBusy(a) => MotionError::AxisBusy(a),
            MotionError::Bus(e) => MotionError::Bus(f(e)),
        }
    }
}

impl<E: fmt::Debug> fmt::Display for MotionError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MotionError::Arg(e) => e.fmt(f),
            MotionError::Impediment(s) => write!(
                f,
                "impediment during {} after {:.1} {} in {:.2} s",
                s.motion.name(),
                s.distance,
                s.motion.unit(),
                s.time.0
            ),
            MotionError::ModuleReset(s) => write!(
                f,
                "the wheelbase reset during {} after {:.1} {}; its parameters were written back",
                s.motion.name(),
                s.distance,
                s.motion.unit()
            ),
            MotionError::AxisBusy(axis) => {
                write!(f, "the {axis:?} axis is already driven by another motion")
            }
            MotionError::Bus(e) => write!(f, "bus error: {e:?}"),
        }
    }
}
