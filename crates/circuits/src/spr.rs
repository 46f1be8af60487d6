//! `(SPR)`, the single pushing robot of section 5.1, equation (1):
//!
//! > (SPR) =₀ (align) + (prim-push), where the composition of (align) and (prim-push) is
//! > parallel.
//!
//! [`spr`] is literally that: a [`race`] of a persistent [`prim_push`] and [`track_face`], align's
//! rotation servo, running in the same task each tick. While the robot pushes, `track_face`
//! keeps turning its heading back square to the face whenever a front switch opens, so the line
//! of pushing follows the face normal wherever the face turns. That is what makes SPR modular
//! but not supermodular (Figure 5): the torque it imparts depends only on where it happens to
//! stand, and nothing in it ever moves the robot along the face.
//!
//! Only align's *rotation* runs in parallel: align's approach and press (Figure 8's forward
//! motion onto the face) drive the translation axis, which the push owns; the push's own forward
//! motion is what keeps the bumpers pressed.

use core::convert::Infallible;

use mobot_core::bus::Bus;
use mobot_core::predicate::Verdict;
use mobot_core::tasks::{Either, race};
use mobot_core::{MotionError, MotionStatus, Outcome, Robot};

use crate::align::AlignParams;
use crate::contact::{BumperLayout, Side};
use crate::prim_push::{PushParams, prim_push};

/// Align's rotation servo, for ever: each tick, if the pressed switches lie to one side, turn
/// toward them (by their bearing, stopping as soon as both front switches close); otherwise
/// wait a tick. It only ever drives the rotation axis. Ends only on a bus error.
pub async fn track_face<B: Bus>(
    r: &Robot<B>,
    p: &AlignParams,
) -> Result<Infallible, MotionError<B::Error>> {
    let layout = BumperLayout::of_robot(r);
    loop {
        let pressed = r.read_bumpers()?;
        match layout.side(pressed) {
            Side::Front | Side::None => r.next_tick().await,
            Side::Left | Side::Right => {
                let bearing = layout.contact_bearing(pressed).map_or(0.0, |b| b.0);
                r.tolerate_impediments(
                    r.rotate()
                        .by(bearing)
                        .vel(p.rotate_vel)
                        .until(|s| !matches!(layout.side(s.bumpers), Side::Left | Side::Right)),
                )
                .await?;
            }
        }
    }
}

/// `(SPR 'until until)`: push along the face normal, re-aligning in parallel, until `until`
/// returns a value, which is the result. A push that stalls at its force limit is simply made
/// again (the single pushing robot has no other move).
pub async fn spr<B, F, V>(
    r: &Robot<B>,
    push: &PushParams,
    align: &AlignParams,
    mut until: F,
) -> Result<V::Value, MotionError<B::Error>>
where
    B: Bus,
    F: FnMut(&MotionStatus) -> V,
    V: Verdict,
{
    let pushing = async {
        loop {
            if let Outcome::Until(v) = prim_push(r, push, |s: &MotionStatus| until(s)).await? {
                return Ok::<_, MotionError<B::Error>>(v);
            }
        }
    };
    // (align) ∥ (prim-push)
    match race(pushing, track_face(r, align)).await {
        Either::Left(v) => v,
        Either::Right(e) => match e {
            Err(e) => Err(e),
        },
    }
}
