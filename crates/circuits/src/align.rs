//! `(align)`, Figure 8: a virtual orientation sensor that "by actively exerting compliant control
//! changes the robot's heading to lie at a particular, desired angular relation to a manipulated
//! object".
//!
//! > The robot reads its bumper configuration and either terminates, rotates clockwise, rotates
//! > counterclockwise, or randomly repositions itself on the face of the object depending on the
//! > bumper values. If the two front bumpers are compressed it terminates. [...] If the robot
//! > fails to align after several rotates, it reacquires contact by randomization.
//!
//! The report's wording ("right bumpers compressed: rotate counterclockwise") names the sides as
//! seen from the object; here each rotation turns toward the pressed switches, which is the same
//! motion: it brings the front pair onto the face.
//!
//! CAMEL's flat blade (section 7: "by transforming circuits into other equivalent circuits, we
//! have 'ported' our strategies without difficulty from TOMMY to CAMEL") gets the transformed
//! circuit: its front pair is the blade's two ends, and each turn runs in parallel with a gentle
//! forward press, because a blade turning in place swings its ends off the face where a ring
//! turns without moving its rim.

use core::convert::Infallible;
use core::future::Future;

use mobot_core::bus::{BumperShape, Bus, Direction};
use mobot_core::tasks::{Either, race};
use mobot_core::units::Degrees;
use mobot_core::{MotionError, Outcome, Robot};

use crate::contact::{BumperLayout, Side};
use crate::rng::Rng;

/// The settings of `align`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AlignParams {
    /// Speed of the approach and of the press onto the face, mm/s.
    pub approach_vel: f32,
    /// How far the robot presses on after the first switch closes, mm: its bumper travel and a
    /// little more, so the rigid rim meets the face and the front pair can both close.
    pub press: f32,
    /// Rotation speed while aligning, °/s.
    pub rotate_vel: f32,
    /// Rotations to try before reacquiring contact at random.
    pub tries: u32,
    /// Reacquires to try before giving up.
    pub reacquires: u32,
    /// How far the robot backs off before a random reacquire, mm.
    pub back_off: f32,
    /// The largest random turn of a reacquire, degrees either way.
    pub reacquire_turn: f32,
    /// Longest approach before giving up on finding a face, mm.
    pub reach: f32,
    /// Once both front switches close, sweep on to where they open again and come back half
    /// way: the heading ends in the middle of the both-closed window (±3° wide on TOMMY)
    /// instead of at the edge it entered by.
    pub centre: bool,
    /// Rotation speed of that sweep, °/s (slow, so stopping overshoots by a fraction of a degree).
    pub centre_vel: f32,
    /// On a blade: the speed of the forward press that runs with every turn, mm/s.
    pub press_vel: f32,
    /// On a blade: the force limit of that press, torque units (gentle: it holds the blade on
    /// the face without pushing a box along).
    pub press_torque: f32,
}

impl Default for AlignParams {
    fn default() -> Self {
        AlignParams {
            approach_vel: 80.0,
            press: 12.0,
            rotate_vel: 20.0,
            tries: 4,
            reacquires: 4,
            back_off: 60.0,
            reacquire_turn: 30.0,
            reach: 1500.0,
            centre: true,
            centre_vel: 5.0,
            press_vel: 40.0,
            press_torque: 30.0,
        }
    }
}

/// How `align` ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Aligned {
    /// Both front switches are pressed; the heading changed by this much on the way.
    Square {
        /// Rotations it took.
        rotations: u32,
        /// Random reacquires it took.
        reacquires: u32,
    },
    /// No face within reach, or no alignment after every reacquire.
    Failed,
}

/// Moves forward until a switch closes, then presses onto the face by `press` (stopping early
/// if the robot stalls against something heavy). Returns whether it touched anything.
pub async fn approach<B: Bus>(
    r: &Robot<B>,
    p: &AlignParams,
) -> Result<bool, MotionError<B::Error>> {
    let touched = r
        .tolerate_impediments(
            r.translate()
                .by(p.reach)
                .vel(p.approach_vel)
                .until(|s| !s.bumpers.is_empty()),
        )
        .await?;
    if !matches!(touched, Outcome::Until(true) | Outcome::Impediment) {
        return Ok(false);
    }
    r.tolerate_impediments(r.translate().by(p.press).vel(p.approach_vel))
        .await?;
    Ok(!r.read_bumpers()?.is_empty())
}

/// `(align)`: square the robot's front pair onto the face it touches (or finds straight ahead).
pub async fn align<B: Bus>(
    r: &Robot<B>,
    p: &AlignParams,
    rng: &mut Rng,
) -> Result<Aligned, MotionError<B::Error>> {
    let layout = BumperLayout::of_robot(r);
    let (mut rotations, mut reacquires, mut failed) = (0, 0, 0);
    loop {
        let pressed = r.read_bumpers()?;
        match layout.side(pressed) {
            Side::Front => {
                return Ok(Aligned::Square {
                    rotations,
                    reacquires,
                });
            }
            Side::None => {
                if !approach(r, p).await? {
                    return Ok(Aligned::Failed);
                }
            }
            Side::Left | Side::Right => {
                // Turn toward the pressed switches by their bearing, stopping as soon as both
                // front switches close.
                let bearing = layout.contact_bearing(pressed).unwrap_or(Degrees(0.0)).0;
                let out = turn(
                    r,
                    &layout,
                    p,
                    r.tolerate_impediments(
                        r.rotate()
                            .by(bearing)
                            .vel(p.rotate_vel)
                            .until(|s| layout.front_pair_pressed(s.bumpers)),
                    ),
                )
                .await?;
                rotations += 1;
                if out != Outcome::Until(true) {
                    failed += 1;
                } else if p.centre {
                    centre(r, &layout, bearing.signum(), p).await?;
                }
                if !layout.front_pair_pressed(r.read_bumpers()?) {
                    // Lost the face while turning, or did not close the pair: press on again.
                    r.tolerate_impediments(r.translate().by(p.press).vel(p.approach_vel))
                        .await?;
                }
            }
        }
        if failed >= p.tries {
            if reacquires >= p.reacquires {
                return Ok(Aligned::Failed);
            }
            reacquire(r, p, rng).await?;
            reacquires += 1;
            failed = 0;
        }
    }
}

/// Having entered the both-closed window turning `sign`-wards, sweep on slowly until the pair
/// opens, then turn back half the width swept.
async fn centre<B: Bus>(
    r: &Robot<B>,
    layout: &BumperLayout,
    sign: f32,
    p: &AlignParams,
) -> Result<(), MotionError<B::Error>> {
    let sweep = turn(
        r,
        layout,
        p,
        r.tolerate_impediments(
            r.rotate()
                .by(sign * 30.0)
                .vel(p.centre_vel)
                .until(|s| (!layout.front_pair_pressed(s.bumpers)).then_some(s.distance)),
        ),
    )
    .await?;
    if let Outcome::Until(width) = sweep {
        turn(
            r,
            layout,
            p,
            r.tolerate_impediments(r.rotate().by(-width / 2.0).vel(p.centre_vel)),
        )
        .await?;
    }
    Ok(())
}

/// One of align's turns: on a ring just the rotation; on a blade, the rotation ∥ a gentle
/// forward press, ending with the rotation.
async fn turn<B: Bus, T>(
    r: &Robot<B>,
    layout: &BumperLayout,
    p: &AlignParams,
    rotation: impl Future<Output = Result<Outcome<T>, MotionError<B::Error>>>,
) -> Result<Outcome<T>, MotionError<B::Error>> {
    if layout.shape() == BumperShape::Ring {
        return rotation.await;
    }
    match race(rotation, press_on(r, p)).await {
        Either::Left(out) => out,
        Either::Right(Err(e)) => Err(e),
    }
}

/// Presses forward gently for ever (a stall against the face is the point, not an error).
async fn press_on<B: Bus>(
    r: &Robot<B>,
    p: &AlignParams,
) -> Result<Infallible, MotionError<B::Error>> {
    loop {
        r.tolerate_impediments(r.translate().vel(p.press_vel).torque(p.press_torque))
            .await?;
    }
}

/// Figure 8's random repositioning: back off, turn by a random angle, and approach again.
async fn reacquire<B: Bus>(
    r: &Robot<B>,
    p: &AlignParams,
    rng: &mut Rng,
) -> Result<(), MotionError<B::Error>> {
    r.tolerate_impediments(
        r.translate()
            .by(p.back_off)
            .dir(Direction::Reverse)
            .vel(p.approach_vel),
    )
    .await?;
    let turn = rng.uniform(-p.reacquire_turn, p.reacquire_turn);
    r.tolerate_impediments(r.rotate().by(turn).vel(p.rotate_vel))
        .await?;
    approach(r, p).await?;
    Ok(())
}
