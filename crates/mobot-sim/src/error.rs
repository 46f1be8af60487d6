//! Errors of the simulated world.

use core::fmt;

use crate::world::BodyId;

/// What went wrong with a body's state.
#[derive(Clone, Debug, PartialEq)]
pub enum BlowUpCause {
    /// A pose or velocity component is NaN or infinite.
    NonFinite {
        /// Which quantity: "position", "rotation", "linear velocity", "angular velocity",
        /// "external force".
        quantity: &'static str,
    },
    /// The body moves faster than the world's speed limit (m/s).
    RunawaySpeed {
        /// The speed found, m/s.
        speed: f64,
        /// The configured limit, m/s.
        limit: f64,
    },
    /// The body spins faster than the world's angular-speed limit (rad/s).
    RunawaySpin {
        /// The angular speed found, rad/s.
        spin: f64,
        /// The configured limit, rad/s.
        limit: f64,
    },
    /// rapier disabled the body because its state went non-finite inside the step.
    Quarantined,
    /// The body left the world's valid range ([`crate::limits::MAX_COORDINATE`]).
    OutOfRange {
        /// Where it was, mm.
        x_mm: f64,
        /// Where it was, mm.
        y_mm: f64,
        /// The range, ± mm on each axis.
        limit_mm: f64,
    },
}

/// A physics blow-up: the world stops rather than continue from a state that means nothing.
#[derive(Clone, Debug, PartialEq)]
pub struct BlowUp {
    /// The first offending body (in insertion order).
    pub body: BodyId,
    /// Its name.
    pub name: String,
    /// The physics step at which it was detected (steps completed before it).
    pub step: u64,
    /// What was wrong.
    pub cause: BlowUpCause,
}

/// Errors of [`crate::World`].
#[derive(Clone, Debug, PartialEq)]
pub enum SimError {
    /// An argument was out of range or not finite; `what` names it.
    InvalidArgument {
        /// The argument's name.
        what: &'static str,
        /// Why it was refused.
        reason: String,
    },
    /// A body with this name already exists.
    DuplicateName(String),
    /// No body with this name.
    UnknownName(String),
    /// The id does not refer to a body of this world.
    UnknownBody(BodyId),
    /// The operation needs another kind of body (e.g. commanding a wall as a pusher).
    WrongKind {
        /// The body.
        body: BodyId,
        /// The kind the operation needs.
        expected: &'static str,
    },
    /// The physics blew up; the world refuses to step further.
    BlowUp(BlowUp),
}

impl fmt::Display for BlowUpCause {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BlowUpCause::NonFinite { quantity } => write!(f, "non-finite {quantity}"),
            BlowUpCause::RunawaySpeed { speed, limit } => {
                write!(f, "runaway speed {speed:.3e} m/s (limit {limit} m/s)")
            }
            BlowUpCause::RunawaySpin { spin, limit } => {
                write!(f, "runaway spin {spin:.3e} rad/s (limit {limit} rad/s)")
            }
            BlowUpCause::Quarantined => write!(f, "state went non-finite inside the physics step"),
            BlowUpCause::OutOfRange {
                x_mm,
                y_mm,
                limit_mm,
            } => write!(
                f,
                "left the world's valid range (±{limit_mm} mm on each axis) at \
                 ({x_mm:.0}, {y_mm:.0}) mm"
            ),
        }
    }
}

impl fmt::Display for SimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SimError::InvalidArgument { what, reason } => write!(f, "invalid {what}: {reason}"),
            SimError::DuplicateName(n) => write!(f, "a body named {n:?} already exists"),
            SimError::UnknownName(n) => write!(f, "no body named {n:?}"),
            SimError::UnknownBody(b) => write!(f, "no body {b:?} in this world"),
            SimError::WrongKind { body, expected } => {
                write!(f, "body {body:?} is not a {expected}")
            }
            SimError::BlowUp(b) => write!(
                f,
                "physics blew up at step {}: body {:?} ({:?}): {}",
                b.step, b.name, b.body, b.cause
            ),
        }
    }
}

impl std::error::Error for SimError {}
