//! `(push-track)`, section 5.2: "a virtual effector that given a velocity control, executes a
//! guarded move while in contact, to apply a force along a desired line-of-pushing", "realized as
//! the sequential composition of (align) and (prim-push). (align) is invoked first to orient the
//! robot to the face and to choose the correct pushing direction. Then, keeping that heading
//! fixed, (prim-push) is invoked."
//!
//! The pushing direction makes an acute angle with the face, outside the friction cone (footnote
//! 4), so the robot slides along the face as it pushes, toward its end: the push ends on a
//! contact break (the robot slid past the end of the face, every switch open) or an impediment
//! (the object would not move).

use mobot_core::bus::Bus;
use mobot_core::{MotionError, MotionStatus, Outcome, Robot};

use crate::align::{AlignParams, Aligned, align};
use crate::prim_push::{PushParams, prim_push};
use crate::rng::Rng;

/// Which way along the face the robot slides.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slide {
    /// Toward the robot's left (its heading turned counter-clockwise from the face normal).
    Left,
    /// Toward its right.
    Right,
}

/// The settings of `push_track`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PushTrackParams {
    /// Angle between the line of pushing and the face normal, degrees: more than the friction
    /// cone's half-angle atan(μ_c) (17° at μ_c = 0.3), so the robot slides.
    pub angle: f32,
    /// Which way to slide.
    pub slide: Slide,
    /// Control ticks with every switch open that count as a contact break (the bumpers bounce
    /// for a tick or two as the contact moves from switch to switch).
    pub break_ticks: u32,
    /// The push.
    pub push: PushParams,
    /// The align before it.
    pub align: AlignParams,
}

impl Default for PushTrackParams {
    fn default() -> Self {
        PushTrackParams {
            angle: 35.0,
            slide: Slide::Left,
            break_ticks: 5,
            push: PushParams::default(),
            align: AlignParams::default(),
        }
    }
}

/// How a push-track ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tracked {
    /// The robot passed the end of the face (or found no face to align to).
    ContactBreak,
    /// The object would not move at the push's force limit.
    Impediment,
}

/// `(push-track)` = `(align)` ; `(prim-push)` at `p.angle` to the face.
pub async fn push_track<B: Bus>(
    r: &Robot<B>,
    p: &PushTrackParams,
    rng: &mut Rng,
) -> Result<Tracked, MotionError<B::Error>> {
    // (align): face the face, square.
    if align(r, &p.align, rng).await? == Aligned::Failed {
        return Ok(Tracked::ContactBreak);
    }
    // Choose the pushing direction: turn off the normal toward the side to slide to.
    let turn = match p.slide {
        Slide::Left => p.angle,
        Slide::Right => -p.angle,
    };
    r.tolerate_impediments(r.rotate().by(turn).vel(p.align.rotate_vel))
        .await?;
    // (prim-push), heading held, until every switch has been open for `break_ticks` ticks.
    let mut open_for = 0;
    let contact_broken = |s: &MotionStatus| {
        open_for = if s.bumpers.is_empty() {
            open_for + 1
        } else {
            0
        };
        open_for >= p.break_ticks
    };
    Ok(match prim_push(r, &p.push, contact_broken).await? {
        Outcome::Until(_) => Tracked::ContactBreak,
        _ => Tracked::Impediment,
    })
}
