//! A finer `(measure-theta)`: the bearing of the face normal, found by sweeping the front
//! pair's both-closed window from edge to edge and taking its middle.
//!
//! Section 5.1: "The relative orientation sensor is implemented by using the circuit (align)";
//! align is "a virtual orientation sensor which by actively exerting compliant control changes
//! the robot's heading". Read passively ([`measure_theta`](crate::contact::measure_theta)), a
//! ring of switches says only *whether* the face normal lies within the front pair's window
//! (±atan(δ/w) ≈ ±3° on TOMMY) and, outside it, which switch it is nearest (15° steps). Read
//! actively, the same switches give the normal to a fraction of a degree: turn one way until the
//! pair opens (the heading is then the normal + the window's half-width), turn the other way
//! until it opens at the other edge (the normal − the half-width), and the middle of the two
//! headings, read from the robot's own odometry, is the normal. That is align's `centre` sweep
//! used as a measurement; [`bracket_theta`] then turns back to the heading it started from, so a
//! push along that heading keeps its line of pushing.
//!
//! The window's half-width is the same on both sides (the geometry is symmetric about the
//! heading), so it cancels; what is left is the bumper sampling (a switch is read once per tick:
//! 0.1° at 10°/s) and the rotation encoder's noise. Only the *rotation* axis moves, so a push
//! can go on while the robot brackets (the two run in parallel, as in SPR). A ring only: a
//! blade swings its ends off the face when it turns in place (see [`align`](mod@crate::align)).

use mobot_core::bus::{BumperShape, Bus};
use mobot_core::units::Degrees;
use mobot_core::{MotionError, MotionStatus, Outcome, Robot};

use crate::contact::{BumperLayout, wrap};

/// The settings of [`bracket_theta`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BracketParams {
    /// Rotation speed of the sweep, °/s (slow: the heading at an edge is read to one tick).
    pub vel: f32,
    /// Rotation acceleration, °/s² (the overshoot past an edge is vel²/(2·accel)).
    pub accel: f32,
    /// The farthest the sweep turns from its start either way looking for an edge, degrees.
    pub reach: f32,
}

impl Default for BracketParams {
    fn default() -> Self {
        BracketParams {
            vel: 10.0,
            accel: 100.0,
            reach: 12.0,
        }
    }
}

/// The bearing of the face normal from the robot's heading now (positive to the left, as
/// [`measure_theta`](crate::contact::measure_theta)), by sweeping the front pair's window;
/// the heading is restored before it returns. `None` without contact, when an edge is not
/// found within [`reach`](BracketParams::reach) of the start (the normal is farther off than
/// the reach less the window's half-width), or on a blade.
pub async fn bracket_theta<B: Bus>(
    r: &Robot<B>,
    p: &BracketParams,
) -> Result<Option<Degrees>, MotionError<B::Error>> {
    Ok(bracket_window(r, p).await?.map(|w| w.normal))
}

/// What a full sweep found: the face normal's bearing from the heading at the start, and the
/// half-width of the front pair's window (the same on both sides), degrees.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Window {
    /// The bearing of the face normal from the heading the sweep began at.
    pub normal: Degrees,
    /// Half the angle between the two edges.
    pub half_width: Degrees,
}

/// [`bracket_theta`], with the window's half-width it measured on the way.
pub async fn bracket_window<B: Bus>(
    r: &Robot<B>,
    p: &BracketParams,
) -> Result<Option<Window>, MotionError<B::Error>> {
    let layout = BumperLayout::of_robot(r);
    let pressed = r.read_bumpers()?;
    if layout.shape() != BumperShape::Ring {
        return Ok(None);
    }
    // Toward the contact first (counter-clockwise when the pair is closed): a normal outside
    // the window is brought into it, and the sweep goes on to the far edge.
    let toward: f32 = match layout.contact_bearing(pressed) {
        None => return Ok(None),
        Some(_) if layout.front_pair_pressed(pressed) => 1.0,
        Some(b) if b.0 >= 0.0 => 1.0,
        Some(_) => -1.0,
    };
    let start = r.odometry()?.heading.0;
    let first = sweep(r, &layout, p, toward * p.reach).await?;
    let turned = wrap(r.odometry()?.heading.0 - start);
    // Back the other way through the window to where it opens on the other side.
    let second = sweep(r, &layout, p, -toward * p.reach - turned).await?;
    // Back to the heading the sweep began at: the line of pushing.
    let back = wrap(start - r.odometry()?.heading.0);
    r.tolerate_impediments(r.rotate().by(back).vel(p.vel).accel(p.accel))
        .await?;
    // Both edges as headings from the start; the normal is their middle.
    Ok(match (first, second) {
        (Outcome::Until(a), Outcome::Until(b)) => Some(Window {
            normal: Degrees(0.5 * (a + turned + b)),
            half_width: Degrees(0.5 * libm::fabsf(a - (turned + b))),
        }),
        _ => None,
    })
}

/// Turns by `by` until the front pair has closed and opened again (an edge of its window),
/// returning the turn at that edge; `Completed` if the edge was not met.
async fn sweep<B: Bus>(
    r: &Robot<B>,
    layout: &BumperLayout,
    p: &BracketParams,
    by: f32,
) -> Result<Outcome<f32>, MotionError<B::Error>> {
    let mut inside = false;
    r.tolerate_impediments(
        r.rotate()
            .by(by)
            .vel(p.vel)
            .accel(p.accel)
            .until(|s: &MotionStatus| {
                let both = layout.front_pair_pressed(s.bumpers);
                inside |= both;
                (inside && !both).then_some(s.distance)
            }),
    )
    .await
}
