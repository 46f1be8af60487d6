//! `(spin)`, section 5.2 and Figure 6b: "When the end of the face is reached, the robot may turn
//! around to reacquire contact". After a push-track has slid the robot past the end of a face,
//! the object lies behind it on the side it slid away from; the robot goes on a little past the
//! corner, turns toward that side until it faces the next face, and approaches it.

use mobot_core::bus::Bus;
use mobot_core::{MotionError, Robot};

use crate::align::{AlignParams, approach};
use crate::push_track::Slide;

/// The settings of `spin`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpinParams {
    /// How far to go on past the corner before turning, mm (about a robot radius, so the turn
    /// clears the corner and the approach meets the next face).
    pub clear: f32,
    /// The turn toward the object, degrees (the push-track angle plus a right angle turns a robot
    /// that slid along one face to face the next one of a rectangle).
    pub turn: f32,
    /// Further turns, degrees each, if the approach finds nothing.
    pub retry_turn: f32,
    /// How many further turns to try.
    pub retries: u32,
    /// The approach.
    pub align: AlignParams,
}

impl Default for SpinParams {
    fn default() -> Self {
        SpinParams {
            clear: 180.0,
            turn: 125.0,
            retry_turn: 30.0,
            retries: 3,
            align: AlignParams {
                reach: 600.0,
                ..AlignParams::default()
            },
        }
    }
}

/// `(spin)` after sliding off a face toward `slid`: returns whether contact was reacquired.
pub async fn spin<B: Bus>(
    r: &Robot<B>,
    slid: Slide,
    p: &SpinParams,
) -> Result<bool, MotionError<B::Error>> {
    // The object is on the side opposite the slide: turn that way (clockwise after sliding left).
    let toward = -slid.sign();
    r.tolerate_impediments(r.translate().by(p.clear).vel(p.align.approach_vel))
        .await?;
    r.tolerate_impediments(r.rotate().by(toward * p.turn).vel(p.align.rotate_vel * 2.0))
        .await?;
    for _ in 0..=p.retries {
        if approach(r, &p.align).await? {
            return Ok(true);
        }
        r.tolerate_impediments(
            r.rotate()
                .by(toward * p.retry_turn)
                .vel(p.align.rotate_vel * 2.0),
        )
        .await?;
    }
    Ok(false)
}
