//! Protocol Pusher/Steerer (section 5.3, Figure 11): two robots guide an object along a path,
//! the object between them, without communicating. One robot is the **Pusher**:
//!
//! 1. torque-controlled translations push the object in front of it,
//! 2. it follows the object by continually turning to align its front bumpers with the rear
//!    face (rotation and translation decoupled, in parallel),
//! 3. it does *not* know the path;
//!
//! the other is the **Steerer**:
//!
//! 4. it knows the path,
//! 5. it is translationally compliant (it controls the heading of its wheels, not their rate),
//! 6. it moves as the object, pushed by the Pusher, pushes it.
//!
//! [`pusher`] is properties 1-3: `(align)` to find the face, then `(SPR)` = `(align) ∥
//! (prim-push)` for ever (section 5.3.1: "the Pusher is equivalent to a single pushing robot").
//! [`steerer`] is properties 4-6: the [`steer`] circuit with its path. Both are plain programs of
//! one robot; the only link between them is the object.
//!
//! # Role trading (section 5.3.2)
//!
//! [`pusher_steerer`] gives both robots the same *plan*, a list of legs (each a [`Path`] for the
//! centre of the robot that steers it), and each a first [`Role`]: the Steerer steers legs 0, 2,
//! 4, ..., the Pusher legs 1, 3, .... At each leg's end they trade roles ("back-and-fill"); both
//! face the object all the time, so a trade is a change of program only. Without communication:
//!
//! - **Steerer → Pusher** at the end of its leg (its own odometry): it brakes, waits
//!   [`hold`](PusherSteererParams::hold) s, and pushes.
//! - **Pusher → Steerer** when its push stalls: it yields, compliant, for up to
//!   [`yield_time`](PusherSteererParams::yield_time) s; pushed back by
//!   [`trade_push`](PusherSteererParams::trade_push) mm, it steers the next leg, else it pushes
//!   again. In the plan's last leg, two unanswered yields end its program.
//! - A Pusher yields only after [`trade_min_travel`](PusherSteererParams::trade_min_travel) mm of
//!   pushing in its current stint: the asymmetry that keeps the two from yielding to each other.
//!
//! The Steerer's scenario pose must face the object, and its path starts where it stands (at most
//! [`MAX_PATH_POINTS`](crate::steer::MAX_PATH_POINTS) points). How each robot knows when to trade,
//! the signatures for a program registry, and what the tests measure (tests/steer.rs,
//! tests/pusher_steerer.rs, EXPERIMENTS.md): docs/notes/pusher-steerer.md.

use core::convert::Infallible;

use mobot_core::bus::{Axis, Bus, Pose};
use mobot_core::tasks::{Either, race};
use mobot_core::units::Seconds;
use mobot_core::{ArgError, MotionError, MotionStatus, Outcome, Robot};

use crate::align::{AlignParams, align};
use crate::prim_push::{PushParams, prim_push};
use crate::rng::Rng;
use crate::spr::track_face;
use crate::steer::{Path, SteerParams, Steered, at_least_zero, comply, hold, positive, steer};

/// The settings of the Pusher.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PusherParams {
    /// The push (its `'torque` is the Pusher's force limit).
    pub push: PushParams,
    /// The align: its approach at the start, and its rotation servo while pushing.
    pub align: AlignParams,
    /// Seed of align's random reacquire.
    pub seed: u64,
}

impl Default for PusherParams {
    /// [`PushParams::default`] but accelerating at 100 mm/s², and align's defaults. The Pusher
    /// pushes the floor friction and the Steerer's brake: near its force limit, a push that
    /// accelerates at prim-push's 300 mm/s² saturates the servo before it is up to speed, the
    /// stall detector ends it, and the push made again stalls again, so a heavy object crawls.
    fn default() -> Self {
        PusherParams {
            push: PushParams {
                accel: 100.0,
                ..PushParams::default()
            },
            align: AlignParams::default(),
            seed: 0,
        }
    }
}

/// The Pusher (properties 1-3), for ever: `(align)` onto the face ahead, then `(align) ∥
/// (prim-push)`, a stalled push simply made again. Returns only on a bus or argument error.
pub async fn pusher<B: Bus>(
    r: &Robot<B>,
    p: &PusherParams,
) -> Result<Infallible, MotionError<B::Error>> {
    let mut rng = Rng::new(p.seed);
    align(r, &p.align, &mut rng).await?;
    match race(push_for_ever(r, &p.push), track_face(r, &p.align)).await {
        Either::Left(e) | Either::Right(e) => e,
    }
}

/// `(prim-push)` again and again: a stalled push is simply made again.
async fn push_for_ever<B: Bus>(
    r: &Robot<B>,
    p: &PushParams,
) -> Result<Infallible, MotionError<B::Error>> {
    loop {
        prim_push(r, p, |_: &MotionStatus| false).await?;
    }
}

/// The Steerer (properties 4-6): `(steer path)` and nothing else. Returns at the path's end,
/// braked.
pub async fn steerer<B: Bus>(
    r: &Robot<B>,
    path: &Path,
    p: &SteerParams,
) -> Result<Steered, MotionError<B::Error>> {
    steer(r, path, p).await
}

/// A robot's role in the Pusher/Steerer system.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// Pushes, knowing no path.
    Pusher,
    /// Steers along the path, compliant.
    Steerer,
}

/// The settings of [`pusher_steerer`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PusherSteererParams {
    /// The Pusher role.
    pub pusher: PusherParams,
    /// The Steerer role (its `start` places the plan in the robot's odometry frame).
    pub steer: SteerParams,
    /// How long a Steerer at the end of its leg holds the object before it pushes, s.
    pub hold: f32,
    /// How long a stalled Pusher waits, compliant, to be pushed back, s.
    pub yield_time: f32,
    /// How far a yielding Pusher must be pushed back to take the Steerer's role, mm.
    pub trade_push: f32,
    /// How far a Pusher must have pushed in its current stint before a stall makes it yield, mm.
    pub trade_min_travel: f32,
}

impl PusherSteererParams {
    /// Checks every setting: a bad one is an error naming it.
    pub fn check(&self) -> Result<(), ArgError> {
        self.steer.check()?;
        at_least_zero("hold", self.hold)?;
        at_least_zero("yield_time", self.yield_time)?;
        positive("trade_push", self.trade_push)?;
        at_least_zero("trade_min_travel", self.trade_min_travel)?;
        Ok(())
    }
}

impl Default for PusherSteererParams {
    fn default() -> Self {
        PusherSteererParams {
            pusher: PusherParams::default(),
            steer: SteerParams::default(),
            hold: 1.0,
            yield_time: 8.0,
            trade_push: 30.0,
            trade_min_travel: 200.0,
        }
    }
}

/// How a robot's part of a plan ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Traded {
    /// How many times this robot traded roles.
    pub trades: u32,
    /// Its role at the end.
    pub role: Role,
}

/// What a Pusher's stint ended in.
enum Stint {
    /// It was pushed back: its partner is the Pusher now.
    Traded,
    /// Nobody answered its yield in the plan's last leg: the plan is over.
    Over,
}

/// Protocol Pusher/Steerer with role trading: this robot's part of `plan`, starting in role
/// `first` (see the module docs). Returns when its part is over: as the Steerer, at the end of
/// the last leg (braked); as the Pusher, when a yield in the last leg is not answered. An empty
/// plan is the plain [`pusher`] (which never returns).
pub async fn pusher_steerer<B: Bus>(
    r: &Robot<B>,
    plan: &[Path],
    first: Role,
    p: &PusherSteererParams,
) -> Result<Traded, MotionError<B::Error>> {
    p.check().map_err(MotionError::Arg)?;
    if plan.is_empty() {
        return pusher(r, &p.pusher).await.map(|never| match never {});
    }
    let mut rng = Rng::new(p.pusher.seed);
    let (mut role, mut leg, mut trades) = (first, 0usize, 0u32);
    loop {
        match role {
            Role::Steerer => {
                steer(r, &plan[leg], &p.steer).await?;
                if leg + 2 > plan.len() {
                    return Ok(Traded { trades, role });
                }
                // Braked by `steer`; hold, then push the other way.
                r.sleep(Seconds(p.hold)).await?;
                role = Role::Pusher;
                trades += 1;
            }
            Role::Pusher => {
                let last = leg + 1 >= plan.len();
                match push_stint(r, p, &mut rng, last).await? {
                    Stint::Over => return Ok(Traded { trades, role }),
                    Stint::Traded => {
                        role = Role::Steerer;
                        trades += 1;
                    }
                }
            }
        }
        leg += 1;
    }
}

/// The robot's distance from `from`, mm.
fn moved(from: Pose, to: Pose) -> f32 {
    libm::hypotf(to.x.0 - from.x.0, to.y.0 - from.y.0)
}

/// How far the robot has moved backward along its heading since `from`, mm.
fn backed(from: Pose, to: Pose) -> f32 {
    let h = from.heading.0.to_radians();
    -((to.x.0 - from.x.0) * libm::cosf(h) + (to.y.0 - from.y.0) * libm::sinf(h))
}

/// One stint as the Pusher, with role trading: align, then `(align) ∥ (prim-push)`; a stall
/// after `trade_min_travel` mm makes it yield.
async fn push_stint<B: Bus>(
    r: &Robot<B>,
    p: &PusherSteererParams,
    rng: &mut Rng,
    last: bool,
) -> Result<Stint, MotionError<B::Error>> {
    align(r, &p.pusher.align, rng).await?;
    let begun = r.odometry().map_err(MotionError::Bus)?;
    // Where the last unanswered yield was, in the last leg.
    let mut unanswered: Option<Pose> = None;
    let pushing = async {
        loop {
            let pushed = prim_push(r, &p.pusher.push, |_: &MotionStatus| false).await?;
            let here = r.odometry().map_err(MotionError::Bus)?;
            if pushed != Outcome::Impediment || moved(begun, here) < p.trade_min_travel {
                continue;
            }
            // The object stopped: yield, and see whether the partner pushes back.
            comply(r, p.steer.compliance).map_err(MotionError::Bus)?;
            let yielded = here;
            let deadline = r.now().map_err(MotionError::Bus)? + Seconds(p.yield_time);
            let answered = loop {
                r.next_tick().await;
                let now = r.odometry().map_err(MotionError::Bus)?;
                if backed(yielded, now) >= p.trade_push {
                    break true;
                }
                if r.now().map_err(MotionError::Bus)? >= deadline {
                    break false;
                }
            };
            if answered {
                return Ok::<_, MotionError<B::Error>>(Stint::Traded);
            }
            // In the last leg, an unanswered yield is the end only if the push before it did not
            // move the object (the Steerer holds it, braked at the end of its path); a push that
            // moved it first stalled on something else, and is made again.
            let held = unanswered.is_some_and(|at| moved(at, here) < p.trade_push);
            if last && held {
                // Hold the object where the plan left it.
                hold(r, r.get_default(mobot_core::DefaultKey::Torque)).await?;
                return Ok(Stint::Over);
            }
            unanswered = Some(here);
        }
    };
    let out = match race(pushing, track_face(r, &p.pusher.align)).await {
        Either::Left(out) => out?,
        Either::Right(e) => match e? {},
    };
    // The race dropped align's rotation; make sure the heading is still.
    r.with_bus(|bus| mobot_core::bus::Wheelbase::stop(bus, Axis::Rotation))
        .map_err(MotionError::Bus)?;
    Ok(out)
}
