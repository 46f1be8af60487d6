//! `(push-track)`, section 5.2: "a virtual effector that given a velocity control, executes a
//! guarded move while in contact, to apply a force along a desired line-of-pushing", "realized as
//! the sequential composition of (align) and (prim-push). (align) is invoked first to orient the
//! robot to the face and to choose the correct pushing direction. Then, keeping that heading
//! fixed, (prim-push) is invoked."
//!
//! The pushing direction is [`angle`](PushTrackParams::angle) off the face normal toward the
//! [`slide`](PushTrackParams::slide) side, outside the friction cone (footnote 4), so the robot
//! slides along the face as it pushes, toward its end: the push ends on a contact break (past the
//! end of the face, every switch open for [`break_ticks`](PushTrackParams::break_ticks) ticks) or
//! an impediment (the object would not move).
//!
//! # On a blade (section 7's transformation)
//!
//! "On a robot such as CAMEL, whose bumper geometry is essentially a flat blade, the effect of
//! pushing against an object may be different from that of, say, TOMMY [...] by transforming
//! circuits into other equivalent circuits, we have 'ported' our strategies" (section 7). Two
//! vertices of push-track change on a blade; align before it and prim-push after it do not.
//!
//! - **Choosing the pushing direction.** A ring turns in place without moving its rim, so on TOMMY
//!   it is one rotation, made touching the face. A blade turned in place sweeps its leading end
//!   forward into the face (50 mm for CAMEL's 40° turn, its end switches 250 mm from the centre),
//!   and the turn stalls against the object at once, leaving the robot square to push straight on.
//!   On a blade the rotation is replaced by a sequence that makes the same turn off the face: back
//!   off by [`clear`](PushTrackParams::clear) ; rotate ; approach at the new heading until the
//!   leading end switch closes ([`turn_to_push`]).
//! - **The angle.** A disc touches a flat face level with its centre, whatever its heading; a blade
//!   at an angle touches it with its leading end, which trails the centre by `ρ sin(β − α)` along
//!   the face when the heading is α off the normal, β being that end switch's bearing and ρ its
//!   distance from the centre (36.9° and 250 mm on CAMEL). The push's line then passes nearer the
//!   middle of the face than a ring's would, and from the face's first half it turns the object the
//!   wrong way for longer; that turns the face under the held heading until the push is inside the
//!   friction cone and the slide stops. So on a blade the line of pushing is at least β +
//!   [`blade_margin`](PushTrackParams::blade_margin) off the normal ([`pushing_angle`]): the
//!   leading end starts level with the centre or ahead of it toward the slide, as a ring's contact
//!   does, and stays so until the face has turned by the margin.
//!
//! Then the blade's end touches the face as the ring's rim does, one point of contact at an angle
//! outside the friction cone, and the same `(prim-push)` slides it along the face to the end, on
//! CAMEL as on TOMMY and LILY (`tests/portability.rs`; the runs: docs/notes/push-track.md).

use mobot_core::bus::{BumperShape, Bus, Direction};
use mobot_core::{MotionError, MotionStatus, Outcome, Robot};

use crate::align::{AlignParams, Aligned, align, approach};
use crate::contact::BumperLayout;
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

impl Slide {
    /// The slide side as a sense of rotation from the heading: `1` for left (counter-clockwise),
    /// `-1` for right.
    pub fn sign(self) -> f32 {
        match self {
            Slide::Left => 1.0,
            Slide::Right => -1.0,
        }
    }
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
    /// On a blade: how far to back off before turning to the pushing angle, mm (more than the
    /// blade's end sweeps forward in the turn; see the module docs). Unused on a ring.
    pub clear: f32,
    /// On a blade: the line of pushing is at least the leading end switch's bearing plus this
    /// many degrees off the normal (see the module docs). Unused on a ring.
    pub blade_margin: f32,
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
            clear: 80.0,
            blade_margin: 3.0,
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

/// `(push-track)` = `(align)` ; `(prim-push)` at [`pushing_angle`] to the face (`p.angle` on
/// a ring).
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
    if !turn_to_push(r, p).await? {
        return Ok(Tracked::ContactBreak);
    }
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

/// The angle between the line of pushing and the face normal on this robot, degrees: `p.angle`
/// on a ring; on a blade at least the leading end switch's bearing plus
/// [`blade_margin`](PushTrackParams::blade_margin) (see the module docs).
pub fn pushing_angle(layout: &BumperLayout, p: &PushTrackParams) -> f32 {
    if layout.shape() == BumperShape::Ring {
        return p.angle;
    }
    // Sliding left the heading turns counter-clockwise, leading with the right end.
    let (left, right) = layout.front_pair();
    let leading = match p.slide {
        Slide::Left => right,
        Slide::Right => left,
    };
    p.angle
        .max(libm::fabsf(layout.bearing(leading).0) + p.blade_margin)
}

/// Push-track's choice of the pushing direction: from square on the face, turn
/// [`pushing_angle`] off the normal toward the slide side. On a ring, one rotation in place; on
/// a blade, the transformed sequence back off ; rotate ; approach (see the module docs).
/// Returns whether the robot touches the face at the end (a ring always does: it turned in
/// place).
pub async fn turn_to_push<B: Bus>(
    r: &Robot<B>,
    p: &PushTrackParams,
) -> Result<bool, MotionError<B::Error>> {
    let layout = BumperLayout::of_robot(r);
    let angle = pushing_angle(&layout, p);
    let turn = match p.slide {
        Slide::Left => angle,
        Slide::Right => -angle,
    };
    let rotate = r.tolerate_impediments(r.rotate().by(turn).vel(p.align.rotate_vel));
    if layout.shape() == BumperShape::Ring {
        rotate.await?;
        return Ok(true);
    }
    r.tolerate_impediments(
        r.translate()
            .by(p.clear)
            .dir(Direction::Reverse)
            .vel(p.align.approach_vel),
    )
    .await?;
    rotate.await?;
    approach(r, &p.align).await
}
