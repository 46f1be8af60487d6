//! `(prim-push)`, section 5.1: "it applies a force at a fixed direction with respect to the
//! surface of the object".
//!
//! On a synchro-drive base translation is along the heading, so "a fixed direction" is "the
//! heading the robot has now": `prim_push` drives the translation axis forward and leaves the
//! rotation axis alone. A stopped rotation axis holds its heading (force-limited, like every
//! axis), so the line of pushing stays where it was when the push began; whoever composes
//! `prim_push` with something that turns the robot ([`spr`](mod@crate::spr), equation (1)) changes
//! that line on purpose.
//!
//! "Apply a force" is the `'torque` keyword: the drive is a velocity servo whose force is capped
//! at the torque limit, and the same limit is the stall threshold. A push the robot cannot make
//! at that force ends in an impediment ("a robot whose maximum applied force ... does not change
//! the pose of the object has encountered an impediment", section 5.2); `prim_push` tolerates it
//! and returns [`Outcome::Impediment`], so the caller decides whether to push again.
//!
//! The push ends when its `until` predicate says so (Figure 12's `push 'until`), with the
//! predicate's value as the result.

use mobot_core::bus::{Bus, Direction};
use mobot_core::predicate::Verdict;
use mobot_core::{MotionError, MotionStatus, Outcome, Robot};

/// The settings of a push.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PushParams {
    /// Pushing speed, mm/s (slow: the report's pushing is quasi-static).
    pub vel: f32,
    /// Acceleration to that speed and braking at the end, mm/s².
    pub accel: f32,
    /// `'torque`: the force limit of the push, and its stall threshold.
    pub torque: f32,
}

impl Default for PushParams {
    /// 80 mm/s at 300 mm/s² with the robot's full default torque (180).
    fn default() -> Self {
        PushParams {
            vel: 80.0,
            accel: 300.0,
            torque: 180.0,
        }
    }
}

/// `(prim-push 'until until)`: translate forward along the held heading, force-limited at
/// `p.torque`, until `until` returns a value (the result) or the robot stalls at its force limit
/// ([`Outcome::Impediment`]).
pub async fn prim_push<B, F, V>(
    r: &Robot<B>,
    p: &PushParams,
    until: F,
) -> Result<Outcome<V::Value>, MotionError<B::Error>>
where
    B: Bus,
    F: FnMut(&MotionStatus) -> V,
    V: Verdict,
{
    r.tolerate_impediments(
        r.translate()
            .dir(Direction::Forward)
            .vel(p.vel)
            .accel(p.accel)
            .torque(p.torque)
            .until(until),
    )
    .await
}
