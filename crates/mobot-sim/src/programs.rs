//! The built-in programs a scenario's robots run (`program = "..."`), spawned on a [`Runner`] by
//! name with the parameters of `[robot.params]`. The programs themselves live in
//! `mobot-circuits`; this module only maps a scenario's names and numbers onto them.
//!
//! | `program` | runs | `[robot.params]` |
//! | --- | --- | --- |
//! | `align` | `align`, then optionally `prim-push` along the squared heading | `approach_vel`, `rotate_vel`, `reach`, `push` (mm, 0: none), `vel`, `torque` |
//! | `push-track` | one `push-track` | `angle`, `slide`, `vel`, `accel`, `torque`, `approach_vel`, `rotate_vel` |
//! | `two-m-theta` | Protocol 2Mθ, for ever | `vel`, `accel`, `torque`, `step`, `tolerance`, `fine` (true/false) |
//! | `async-online` | ASYNC-ONLINE, for ever | none |
//! | `pusher` | the Pusher, for ever | `vel`, `accel`, `torque` |
//! | `steerer` | the Steerer along `path` (world mm), told its start pose; ends at the path's end | `path` |
//! | `pusher-steerer` | role trading along `plan` (one path per leg), starting as `role` | `role`, `plan` |
//! | `idle` | nothing | none |
//!
//! Each robot that randomises (align's reacquire, Figure 8) gets its own generator, seeded from
//! the run's seed and the robot's place in the file, so a seeded run is the same every time and
//! two robots of one run do not draw the same numbers.

use core::fmt;

use mobot_circuits::{
    AlignParams, Aligned, AsyncOnlineParams, CORNER_RADIUS, Path, PushParams, PushTrackParams,
    PusherParams, PusherSteererParams, Rng, Role, Slide, SteerParams, TwoMThetaParams, align,
    async_online, prim_push, push_track, pusher, pusher_steerer, steerer, two_m_theta,
};
use mobot_core::MotionStatus;
use mobot_core::bus::Pose as CorePose;
use mobot_core::units::{Degrees, Millimetres};

use crate::error::SimError;
use crate::runner::{RobotId, Runner};
use crate::scenario::{Params, Program, RobotEntry, RoleEntry, SlideEntry};

/// Why a program could not be started.
#[derive(Clone, Debug, PartialEq)]
pub enum ProgramError {
    /// The Steerer's path is not one it can follow (too many points, a repeated point, a corner
    /// too sharp to round).
    Path(String),
    /// The runner refused (no such robot).
    Sim(SimError),
}

impl fmt::Display for ProgramError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProgramError::Path(e) => write!(f, "the steerer's path: {e}"),
            ProgramError::Sim(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for ProgramError {}

impl From<SimError> for ProgramError {
    fn from(e: SimError) -> Self {
        ProgramError::Sim(e)
    }
}

/// The programs [`spawn`] can start, in the order the schema lists them.
pub fn available() -> &'static [Program] {
    &[
        Program::Align,
        Program::PushTrack,
        Program::TwoMTheta,
        Program::AsyncOnline,
        Program::Pusher,
        Program::Steerer,
        Program::PusherSteerer,
        Program::Idle,
    ]
}

/// The seed of robot number `index`'s own generator in a run seeded with `seed`.
pub fn robot_seed(seed: u64, index: usize) -> u64 {
    // One SplitMix64 step of (seed, index): neighbouring seeds and robots land far apart.
    let mut rng = Rng::new(seed ^ (index as u64).wrapping_mul(0xD1B5_4A32_D192_ED03));
    rng.next_u64()
}

/// Starts `entry`'s program on robot `id` of `runner`, its generator seeded with `seed` (see
/// [`robot_seed`]). `idle` starts nothing: an idle robot does not keep a run going.
pub fn spawn(
    runner: &mut Runner,
    id: RobotId,
    entry: &RobotEntry,
    seed: u64,
) -> Result<(), ProgramError> {
    let p = entry.params;
    match entry.program {
        Program::Idle => Ok(()),
        Program::Align => {
            let align_p = align_params(&p, AlignParams::default());
            let push_p = push_params(&p, PushParams::default());
            let push_by = p.push.unwrap_or(0.0) as f32;
            runner.spawn(id, move |r| async move {
                let mut rng = Rng::new(seed);
                let aligned = align(&r, &align_p, &mut rng).await?;
                if push_by > 0.0 && aligned != Aligned::Failed {
                    // Square on the face: push along the new heading, so the object's line of
                    // travel shows how square the robot ended up.
                    prim_push(&r, &push_p, |s: &MotionStatus| s.distance >= push_by).await?;
                }
                Ok::<_, mobot_core::MotionError<core::convert::Infallible>>(aligned)
            })?;
            Ok(())
        }
        Program::PushTrack => {
            let d = PushTrackParams::default();
            let pt = PushTrackParams {
                angle: p.angle.map_or(d.angle, |a| a as f32),
                slide: match p.slide {
                    None => d.slide,
                    Some(SlideEntry::Left) => Slide::Left,
                    Some(SlideEntry::Right) => Slide::Right,
                },
                push: push_params(&p, d.push),
                align: align_params(&p, d.align),
                ..d
            };
            runner.spawn(id, move |r| async move {
                let mut rng = Rng::new(seed);
                push_track(&r, &pt, &mut rng).await
            })?;
            Ok(())
        }
        Program::TwoMTheta => {
            let d = TwoMThetaParams::default();
            let tm = TwoMThetaParams {
                push: push_params(&p, d.push),
                step: p.step.map_or(d.step, |s| s as f32),
                tolerance: p.tolerance.map_or(d.tolerance, |t| t as f32),
                fine: p.fine.unwrap_or(d.fine),
                seed,
                ..d
            };
            runner.spawn(
                id,
                move |r| async move { two_m_theta(&r, &tm, |_| {}).await },
            )?;
            Ok(())
        }
        Program::AsyncOnline => {
            let d = AsyncOnlineParams::default();
            let ao = AsyncOnlineParams {
                retrack: p.retrack.map_or(d.retrack, |t| t as f32),
                seed,
                ..d
            };
            runner.spawn(id, move |r| async move { async_online(&r, &ao).await })?;
            Ok(())
        }
        Program::Pusher => {
            let d = PusherParams::default();
            let pp = PusherParams {
                push: push_params(&p, d.push),
                seed,
                ..d
            };
            runner.spawn(id, move |r| async move { pusher(&r, &pp).await })?;
            Ok(())
        }
        Program::Steerer => {
            let path = path_of(entry.path.as_deref().unwrap_or_default())?;
            let sp = steer_params(entry);
            runner.spawn(id, move |r| async move { steerer(&r, &path, &sp).await })?;
            Ok(())
        }
        Program::PusherSteerer => {
            let plan = entry
                .plan
                .iter()
                .flatten()
                .enumerate()
                .map(|(i, leg)| {
                    path_of(leg).map_err(|e| match e {
                        ProgramError::Path(why) => ProgramError::Path(format!("leg {i}: {why}")),
                        other => other,
                    })
                })
                .collect::<Result<Vec<Path>, _>>()?;
            let first = match p.role {
                Some(RoleEntry::Steerer) => Role::Steerer,
                _ => Role::Pusher,
            };
            let d = PusherSteererParams::default();
            let ps = PusherSteererParams {
                pusher: PusherParams { seed, ..d.pusher },
                steer: steer_params(entry),
                ..d
            };
            runner.spawn(id, move |r| async move {
                pusher_steerer(&r, &plan, first, &ps).await
            })?;
            Ok(())
        }
    }
}

/// A path the Steerer can follow, from a scenario's millimetres: its corners rounded to arcs of
/// [`CORNER_RADIUS`].
fn path_of(points: &[[f64; 2]]) -> Result<Path, ProgramError> {
    let points: Vec<[f32; 2]> = points.iter().map(|q| [q[0] as f32, q[1] as f32]).collect();
    Path::rounded(&points, CORNER_RADIUS).map_err(|e| ProgramError::Path(e.to_string()))
}

/// The steer settings of a robot: it is told where it was placed, and dead-reckons from there.
fn steer_params(entry: &RobotEntry) -> SteerParams {
    SteerParams {
        start: CorePose {
            x: Millimetres(entry.pose[0] as f32),
            y: Millimetres(entry.pose[1] as f32),
            heading: Degrees(entry.pose[2] as f32),
        },
        ..SteerParams::default()
    }
}

fn push_params(p: &Params, d: PushParams) -> PushParams {
    PushParams {
        vel: p.vel.map_or(d.vel, |v| v as f32),
        accel: p.accel.map_or(d.accel, |v| v as f32),
        torque: p.torque.map_or(d.torque, |v| v as f32),
    }
}

fn align_params(p: &Params, d: AlignParams) -> AlignParams {
    AlignParams {
        approach_vel: p.approach_vel.map_or(d.approach_vel, |v| v as f32),
        rotate_vel: p.rotate_vel.map_or(d.rotate_vel, |v| v as f32),
        reach: p.reach.map_or(d.reach, |v| v as f32),
        ..d
    }
}
