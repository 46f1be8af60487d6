//! The top-down physical world: rapier2d plus distributed floor friction (SI units inside). The
//! physics runs in f64 (`rapier2d-f64`): in f32 a step's displacement is rounded to the
//! coordinate's resolution, a bias that turns a pushed box metres from the origin
//! (docs/notes/world-range.md).
//!
//! # The parts
//!
//! - `specs`: what a body is made of ([`ObjectSpec`], [`WallSpec`], [`PusherSpec`]) and the
//!   world's settings ([`WorldConfig`]), poses and twists;
//! - `build`: adding objects, walls, pushers and robots ([`World::add_object`], ...);
//! - `state`: reading and setting the bodies' state between steps (pose, velocity, forces,
//!   floor friction);
//! - `sense`: sampling each robot's bumpers and sonar after a step, on its own schedule;
//! - `step`: one physics step (floor friction, rapier, bookkeeping) and running for a time;
//! - `check`: the blow-up check around each step and the state hash that guards determinism.

use rapier2d_f64::math::Vector as RVec;
use rapier2d_f64::prelude::*;

use crate::error::{BlowUp, SimError};
use crate::friction::FloorFriction;
use std::sync::{Arc, Mutex};

use mobot_core::units::Instant;

use crate::robot::RobotModule;

mod build;
mod check;
mod sense;
mod specs;
mod state;
mod step;

use sense::SenseSchedule;
pub use specs::{BodyKind, ObjectSpec, Pose, PusherSpec, Twist, WallSpec, WorldConfig};

/// Friction of robot and pusher surfaces unless set otherwise: so grippy that, under the `Min`
/// combine rule, the object's own surface friction is the contact's μ_c.
pub const GRIPPY: f64 = 10.0;

/// Standard gravity, m/s² (only the floor's normal load uses it: the plane has no gravity).
pub const STANDARD_GRAVITY: f64 = 9.81;

/// A body of the world, numbered in insertion order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct BodyId(pub usize);

#[derive(Clone, Debug)]
struct Body {
    name: String,
    kind: BodyKind,
    handle: RigidBodyHandle,
    friction: Option<FloorFriction>,
    mass: f64,
    inertia: f64,
    /// Centre of mass in the body frame.
    com: [f64; 2],
    /// Persistent external force (world frame, at the centre of mass) and torque.
    force: [f64; 2],
    torque: f64,
    /// Unwrapped cumulative rotation since insertion, radians.
    turned: f64,
    last_rot: [f64; 2],
    /// A robot's modules, shared with its [`SimBus`] handles.
    robot: Option<Arc<Mutex<RobotModule>>>,
    /// A robot's sensor timing in physics steps (from its spec and the step length).
    schedule: SenseSchedule,
    /// The footprint in the body frame (counter-clockwise), for recordings and pictures.
    outline: Vec<[f64; 2]>,
    /// The twist (world frame: vx, vy, ω) handed to rapier this step, and what rapier's contact
    /// solve added to it: the contact impulse over the mass, which the next step's floor
    /// friction (an object) or wheel grip and tread scrub (a robot) count as load.
    v_before: [f64; 3],
    contact_dv: [f64; 3],
}

/// The physical world: rapier2d seen from above (no gravity in the plane) with floor friction from
/// each object's pressure distribution. Deterministic: fixed step, bodies processed in insertion
/// order, transcendentals through libm, no hash-map iteration.
pub struct World {
    physics: PhysicsWorld,
    config: WorldConfig,
    dt: f64,
    bodies: Vec<Body>,
    steps: u64,
    time: f64,
    poisoned: Option<BlowUp>,
    /// When set, every robot's bumpers are sampled every this many steps instead of per its
    /// `bumper_period`: the runner sets it to its control period so the core always reads them
    /// fresh.
    bumper_steps: Option<u64>,
    /// Whether the state was changed from outside since the last step (so the pre-step
    /// blow-up check has something to look at).
    dirty: bool,
}

/// `atan2(s, c)` for the small turn of one step: below a milliradian `t − t³/3` with
/// `t = s/c` (the next term, t⁵/5, is under 2e-16 rad), else libm's atan2.
fn small_angle(s: f64, c: f64) -> f64 {
    let t = s / c;
    if c > 0.0 && t.abs() < 1e-3 {
        t - t * t * t / 3.0
    } else {
        libm::atan2(s, c)
    }
}

impl std::fmt::Debug for World {
    /// The time and the bodies by name; rapier's sets are left out.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<&str> = self.bodies.iter().map(|b| b.name.as_str()).collect();
        f.debug_struct("World")
            .field("time", &self.time)
            .field("steps", &self.steps)
            .field("bodies", &names)
            .finish()
    }
}

fn invalid(what: &'static str, reason: impl Into<String>) -> SimError {
    SimError::InvalidArgument {
        what,
        reason: reason.into(),
    }
}

fn finite_pos(what: &'static str, x: f64) -> Result<f64, SimError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(invalid(
            what,
            format!("must be finite and positive, got {x}"),
        ))
    }
}

fn finite_nonneg(what: &'static str, x: f64) -> Result<f64, SimError> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(invalid(what, format!("must be finite and ≥ 0, got {x}")))
    }
}

fn finite2(what: &'static str, p: [f64; 2]) -> Result<[f64; 2], SimError> {
    if p[0].is_finite() && p[1].is_finite() {
        Ok(p)
    } else {
        Err(invalid(what, "must be finite"))
    }
}

fn check_pose(p: Pose) -> Result<(), SimError> {
    if p.x.is_finite() && p.y.is_finite() && p.theta.is_finite() {
        Ok(())
    } else {
        Err(invalid("pose", "must be finite"))
    }
}

impl World {
    /// An empty floor.
    pub fn new(config: WorldConfig) -> Result<Self, SimError> {
        finite_pos("physics_hz", config.physics_hz)?;
        finite_pos("gravity", config.gravity)?;
        finite_pos("max_speed", config.max_speed)?;
        finite_pos("max_angular_speed", config.max_angular_speed)?;
        if config.solver_iterations == 0 {
            return Err(invalid("solver_iterations", "must be at least 1"));
        }
        if config.friction.kappa.is_nan() || config.friction.kappa < 1.0 {
            return Err(invalid(
                "friction.kappa",
                "must be ≥ 1 (below it the stick test is unsound)",
            ));
        }
        let mut physics = PhysicsWorld::new();
        // Top-down: the floor's weight enters only through the friction model.
        physics.gravity = RVec::ZERO;
        let p = &mut physics.integration_parameters;
        p.num_solver_iterations = config.solver_iterations;
        p.num_internal_pgs_iterations = config.pgs_iterations.max(1);
        // Recycled contacts may be up to 5 cm stale: far too coarse for millimetre pushing.
        p.contact_recycling = false;
        let (f, z) = config.contact_stiffness;
        p.contact_softness = rapier2d_f64::dynamics::SpringCoefficients::new(f, z);
        p.static_contact_softness = rapier2d_f64::dynamics::SpringCoefficients::new(2.0 * f, z);
        let mut w = Self {
            physics,
            dt: 0.0,
            config,
            bodies: Vec::new(),
            steps: 0,
            time: 0.0,
            poisoned: None,
            bumper_steps: None,
            dirty: true,
        };
        w.set_physics_hz(w.config.physics_hz)?;
        Ok(w)
    }

    /// The settings.
    pub fn config(&self) -> &WorldConfig {
        &self.config
    }

    /// Changes the fixed physics rate.
    pub fn set_physics_hz(&mut self, hz: f64) -> Result<(), SimError> {
        finite_pos("physics_hz", hz)?;
        if self.steps > 0 {
            // time = steps · dt: a new dt would rewrite the past.
            return Err(invalid(
                "physics_hz",
                "can only be set before the first step",
            ));
        }
        self.config.physics_hz = hz;
        self.dt = 1.0 / hz;
        self.physics.integration_parameters.dt = self.dt;
        for b in self.bodies.iter_mut() {
            if let Some(m) = &b.robot {
                let m = m.lock().unwrap_or_else(|e| e.into_inner());
                b.schedule = SenseSchedule::new(&m.spec, self.dt);
            }
        }
        Ok(())
    }

    /// The physics step, seconds.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Simulated time, seconds.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Physics steps taken.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Gravity used for floor loads.
    pub fn gravity(&self) -> f64 {
        self.config.gravity
    }

    /// All bodies, in insertion order.
    pub fn body_ids(&self) -> impl Iterator<Item = BodyId> + '_ {
        (0..self.bodies.len()).map(BodyId)
    }

    /// A body by name.
    pub fn find(&self, name: &str) -> Result<BodyId, SimError> {
        self.bodies
            .iter()
            .position(|b| b.name == name)
            .map(BodyId)
            .ok_or_else(|| SimError::UnknownName(name.to_string()))
    }

    /// A body's name.
    pub fn name(&self, id: BodyId) -> Result<&str, SimError> {
        Ok(&self.body(id)?.name)
    }

    /// A body's kind.
    pub fn kind(&self, id: BodyId) -> Result<BodyKind, SimError> {
        Ok(self.body(id)?.kind)
    }

    fn body(&self, id: BodyId) -> Result<&Body, SimError> {
        self.bodies.get(id.0).ok_or(SimError::UnknownBody(id))
    }

    fn body_mut(&mut self, id: BodyId) -> Result<&mut Body, SimError> {
        self.bodies.get_mut(id.0).ok_or(SimError::UnknownBody(id))
    }

    /// Simulated time as a bus [`Instant`] (whole microseconds).
    pub fn instant(&self) -> Instant {
        Instant(libm::round(self.time * 1e6) as u64)
    }
}
