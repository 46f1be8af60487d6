//! The top-down physical world: rapier2d plus distributed floor friction (SI units inside). The
//! physics runs in f64 (`rapier2d-f64`): in f32 a step's displacement is rounded to the
//! coordinate's resolution, a bias that turns a pushed box metres from the origin
//! (docs/notes/world-range.md).

use rapier2d_f64::math::{Pose as RPose, Vector as RVec};
use rapier2d_f64::prelude::*;

use crate::error::{BlowUp, BlowUpCause, SimError};
use crate::friction::{CofDrift, FloorFriction, FrictionRegime, FrictionSolverParams};
use std::sync::{Arc, Mutex};

use mobot_core::bus::BumperMask;
use mobot_core::units::Instant;

use crate::rng::SeededStream;
use crate::robot::{Chassis, RobotModule, RobotSpec, SimBus};
use crate::shapes::{DEFAULT_SUPPORT_POINTS, Shape};

/// Friction of robot and pusher surfaces unless set otherwise: so grippy that, under the `Min`
/// combine rule, the object's own surface friction is the contact's μ_c.
pub const GRIPPY: f64 = 10.0;

/// Standard gravity, m/s² (only the floor's normal load uses it: the plane has no gravity).
pub const STANDARD_GRAVITY: f64 = 9.81;

/// A body of the world, numbered in insertion order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct BodyId(pub usize);

/// A planar pose: position of the body's reference point (metres) and heading (radians, CCW).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Pose {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, radians counter-clockwise, in (−π, π].
    pub theta: f64,
}

/// A planar velocity: of a point (m/s) and the body's angular velocity (rad/s, CCW).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Twist {
    /// Velocity along x, m/s.
    pub vx: f64,
    /// Velocity along y, m/s.
    pub vy: f64,
    /// Angular velocity, rad/s counter-clockwise.
    pub omega: f64,
}

/// What a body is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BodyKind {
    /// A piece of furniture: dynamic, with distributed floor friction.
    Object,
    /// A fixed wall.
    Wall,
    /// A kinematic probe disc that moves exactly as commanded.
    Pusher,
    /// A simulated robot: a dynamic disc driven by its wheels' servos (see [`crate::robot`]).
    Robot,
}

/// World settings.
#[derive(Clone, Debug, PartialEq)]
pub struct WorldConfig {
    /// Physics steps per second (fixed step).
    pub physics_hz: f64,
    /// Gravity for the floor's normal load, m/s².
    pub gravity: f64,
    /// Seed from which every random stream (e.g. centre-of-friction drift) is derived.
    pub seed: u64,
    /// A body faster than this (m/s) is a blow-up. Furniture and robots move at well under 2 m/s.
    pub max_speed: f64,
    /// A body spinning faster than this (rad/s) is a blow-up.
    pub max_angular_speed: f64,
    /// rapier's solver iterations (TGS substeps) per step. One: with substeps the body's positions
    /// move with partially re-converged velocities after the floor-friction impulse, which shows
    /// up as ~1 % slip at a "sticking" pusher; a single, fully converged solve does not.
    pub solver_iterations: usize,
    /// rapier's Gauss–Seidel iterations inside each substep: enough for the pusher–object
    /// contact (normal and tangential rows coupled through the object's inertia) to converge.
    /// Four suffice: the mechanics tests' worst error (§3 twists, 0.16 %) is the same at 4, 8
    /// and 16, and a step costs 10-15 % less than at 16 (benches/sim_step).
    pub pgs_iterations: usize,
    /// Floor-friction solve settings.
    pub friction: FrictionSolverParams,
    /// Natural frequency (Hz) and damping ratio of rapier's contact constraints (contacts with
    /// fixed bodies get twice the frequency). rapier's default (30 Hz, ζ = 10) is tuned for piles
    /// and lets a pusher sink into the object for tens of steps, so the object lags it by ~0.5 %;
    /// furniture and robot bumpers are stiff.
    pub contact_stiffness: (f64, f64),
}

impl Default for WorldConfig {
    fn default() -> Self {
        Self {
            physics_hz: 1000.0,
            gravity: STANDARD_GRAVITY,
            seed: 0,
            max_speed: 20.0,
            max_angular_speed: 200.0,
            solver_iterations: 1,
            pgs_iterations: 4,
            friction: FrictionSolverParams::default(),
            contact_stiffness: (1000.0, 1.0),
        }
    }
}

/// A piece of furniture.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectSpec {
    /// Footprint.
    pub shape: Shape,
    /// Mass, kg.
    pub mass: f64,
    /// Object–floor friction coefficient μ_s.
    pub floor_friction: f64,
    /// Object–robot (surface) friction coefficient μ_c.
    pub surface_friction: f64,
    /// Centre-of-friction offset from the footprint's centroid, metres (object frame).
    pub cof_offset: [f64; 2],
    /// Optional drift of the centre of friction.
    pub cof_drift: Option<CofDrift>,
    /// Number of support points (see [`DEFAULT_SUPPORT_POINTS`]).
    pub support_points: usize,
}

impl ObjectSpec {
    /// An object with μ_s = 0.5, μ_c = 0.3, centred friction, no drift, default support.
    pub fn new(shape: Shape, mass: f64) -> Self {
        Self {
            shape,
            mass,
            floor_friction: 0.5,
            surface_friction: 0.3,
            cof_offset: [0.0, 0.0],
            cof_drift: None,
            support_points: DEFAULT_SUPPORT_POINTS,
        }
    }
}

/// A fixed wall: a segment with thickness (a rectangle whose centre line is the segment).
#[derive(Clone, Debug, PartialEq)]
pub struct WallSpec {
    /// One end of the centre line, metres.
    pub start: [f64; 2],
    /// The other end, metres.
    pub end: [f64; 2],
    /// Thickness, metres.
    pub thickness: f64,
    /// Surface friction against objects and robots.
    pub friction: f64,
}

/// The pusher probe: a small stiff disc that moves exactly as commanded.
#[derive(Clone, Debug, PartialEq)]
pub struct PusherSpec {
    /// Radius, metres.
    pub radius: f64,
    /// Contact friction μ_c (combined with the object's by `Min`).
    pub friction: f64,
}

impl Default for PusherSpec {
    fn default() -> Self {
        Self {
            radius: 0.02,
            friction: GRIPPY,
        }
    }
}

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

/// When a robot's sensors sample, in physics steps: its spec's periods divided by the step
/// length once (when the robot is added or the rate changes) instead of at every step.
#[derive(Clone, Debug, Default)]
struct SenseSchedule {
    /// The bumpers are sampled on steps that are a multiple of this (unless the world says).
    bumper_steps: u64,
    /// The sonar ring's period.
    sonar_period_steps: u64,
    /// Sonar unit `k` pings on the steps whose remainder modulo the period is `sonar_slots[k]`.
    sonar_slots: Vec<u64>,
}

impl SenseSchedule {
    fn new(spec: &RobotSpec, dt: f64) -> Self {
        let sonar = &spec.sonar;
        let n = sonar.units.len();
        let period_steps = libm::round(sonar.period / dt).max(1.0) as u64;
        Self {
            bumper_steps: libm::round(spec.bumper_period / dt).max(1.0) as u64,
            sonar_period_steps: period_steps,
            sonar_slots: (0..n)
                .map(|k| (k as u64 * period_steps) / n.max(1) as u64)
                .collect(),
        }
    }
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

    fn check_name(&self, name: &str) -> Result<(), SimError> {
        if name.is_empty() {
            return Err(invalid("name", "must not be empty"));
        }
        if self.bodies.iter().any(|b| b.name == name) {
            return Err(SimError::DuplicateName(name.to_string()));
        }
        Ok(())
    }

    #[allow(clippy::too_many_arguments)] // private constructor of one record
    fn push_body(
        &mut self,
        name: &str,
        kind: BodyKind,
        handle: RigidBodyHandle,
        friction: Option<FloorFriction>,
        mass: f64,
        inertia: f64,
        com: [f64; 2],
    ) -> BodyId {
        let rot = *self.physics.bodies[handle].rotation();
        self.bodies.push(Body {
            name: name.to_string(),
            kind,
            handle,
            friction,
            mass,
            inertia,
            com,
            force: [0.0; 2],
            torque: 0.0,
            turned: 0.0,
            last_rot: [rot.cos(), rot.sin()],
            robot: None,
            schedule: SenseSchedule::default(),
            outline: Vec::new(),
            v_before: [0.0; 3],
            contact_dv: [0.0; 3],
        });
        BodyId(self.bodies.len() - 1)
    }

    /// Adds a piece of furniture at `pose` (pose of the shape's frame origin).
    pub fn add_object(
        &mut self,
        name: &str,
        spec: &ObjectSpec,
        pose: Pose,
    ) -> Result<BodyId, SimError> {
        self.dirty = true;
        self.check_name(name)?;
        spec.shape.validate().map_err(|r| invalid("shape", r))?;
        let mass = finite_pos("mass", spec.mass)?;
        let mu_s = finite_nonneg("floor_friction", spec.floor_friction)?;
        let mu_c = finite_nonneg("surface_friction", spec.surface_friction)?;
        finite2("cof_offset", spec.cof_offset)?;
        if spec.support_points == 0 {
            return Err(invalid("support_points", "must be at least 1"));
        }
        check_pose(pose)?;
        if let Some(d) = spec.cof_drift {
            finite_nonneg("cof_drift.sigma", d.sigma)?;
            finite_pos("cof_drift.tau", d.tau)?;
            finite_pos("cof_drift.interval", d.interval)?;
            finite_nonneg("cof_drift.limit", d.limit)?;
        }
        // Uniform density: inertia from the footprint's polar moment, centre of mass at its
        // centroid. The centre of friction is separate (floor pressure × μ may be uneven).
        let (area, com, polar) = spec.shape.area_properties();
        let inertia = mass * polar / area;
        let mut support = spec
            .shape
            .support(spec.support_points)
            .map_err(|r| invalid("shape", r))?;
        support
            .set_offset(spec.cof_offset)
            .map_err(|r| invalid("cof_offset", r))?;
        let mut friction = FloorFriction::new(support, mu_s, mass, inertia, com);
        if let Some(d) = spec.cof_drift {
            let stream = SeededStream::derive(
                self.config.seed,
                0x00C0_F000_0000_0000 ^ self.bodies.len() as u64,
            );
            friction.set_drift(d, stream);
        }

        let rb = RigidBodyBuilder::dynamic()
            .pose(RPose::new(RVec::from([pose.x, pose.y]), pose.theta))
            // Sleeping would freeze a body our friction solve is holding; keep everything awake.
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(RVec::from(com), mass, inertia))
            .build();
        let handle = self.physics.bodies.insert(rb);
        for piece in spec.shape.convex_pieces() {
            let pts: Vec<RVec> = piece.iter().map(|p| RVec::from(*p)).collect();
            let c = ColliderBuilder::convex_hull(&pts)
                .ok_or_else(|| invalid("shape", "degenerate convex piece"))?;
            self.attach(handle, c, mu_c);
        }
        let id = self.push_body(
            name,
            BodyKind::Object,
            handle,
            Some(friction),
            mass,
            inertia,
            com,
        );
        self.bodies[id.0].outline = spec.shape.outline();
        Ok(id)
    }

    /// Adds a fixed wall.
    pub fn add_wall(&mut self, name: &str, spec: &WallSpec) -> Result<BodyId, SimError> {
        self.dirty = true;
        self.check_name(name)?;
        let a = finite2("start", spec.start)?;
        let b = finite2("end", spec.end)?;
        let t = finite_pos("thickness", spec.thickness)?;
        let mu = finite_nonneg("friction", spec.friction)?;
        let len = libm::hypot(b[0] - a[0], b[1] - a[1]);
        if len.is_nan() || len <= 0.0 {
            return Err(invalid("end", "a wall needs distinct start and end"));
        }
        let angle = libm::atan2(b[1] - a[1], b[0] - a[0]);
        let mid = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        let rb = RigidBodyBuilder::fixed()
            .pose(RPose::new(RVec::from(mid), angle))
            .build();
        let handle = self.physics.bodies.insert(rb);
        self.attach(handle, ColliderBuilder::cuboid(len / 2.0, t / 2.0), mu);
        let id = self.push_body(name, BodyKind::Wall, handle, None, 0.0, 0.0, [0.0; 2]);
        let (hx, hy) = (len / 2.0, t / 2.0);
        self.bodies[id.0].outline = vec![[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]];
        Ok(id)
    }

    /// Gives body `handle` a collider with surface friction `mu` under the world's one contact
    /// rule (crate docs): μ of a contact is the smaller of its two surfaces' (`Min`), no bounce.
    /// Density 0: a body's mass properties are set on the body itself.
    fn attach(&mut self, handle: RigidBodyHandle, collider: ColliderBuilder, mu: f64) {
        let c = collider
            .density(0.0)
            .friction(mu)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0)
            .restitution_combine_rule(CoefficientCombineRule::Min)
            .build();
        self.physics
            .colliders
            .insert_with_parent(c, handle, &mut self.physics.bodies);
    }

    /// Adds a pusher probe at `position`, at rest.
    pub fn add_pusher(
        &mut self,
        name: &str,
        spec: &PusherSpec,
        position: [f64; 2],
    ) -> Result<BodyId, SimError> {
        self.dirty = true;
        self.check_name(name)?;
        let r = finite_pos("radius", spec.radius)?;
        let mu = finite_nonneg("friction", spec.friction)?;
        finite2("position", position)?;
        // Velocity-based kinematic: infinite mass, follows its commanded velocity whatever the load.
        let rb = RigidBodyBuilder::kinematic_velocity_based()
            .translation(RVec::from(position))
            .can_sleep(false)
            .build();
        let handle = self.physics.bodies.insert(rb);
        self.attach(handle, ColliderBuilder::ball(r), mu);
        Ok(self.push_body(name, BodyKind::Pusher, handle, None, 0.0, 0.0, [0.0; 2]))
    }

    /// Adds a robot at `pose` (centre and heading) and returns its body and a [`SimBus`] handle
    /// on its modules (clone it for more handles). Its noise streams derive from the world's
    /// seed and the robot's place among the robots.
    pub fn add_robot(
        &mut self,
        name: &str,
        spec: &RobotSpec,
        pose: Pose,
    ) -> Result<(BodyId, SimBus), SimError> {
        self.dirty = true;
        self.check_name(name)?;
        spec.validate().map_err(|r| invalid("robot spec", r))?;
        check_pose(pose)?;
        let rb = RigidBodyBuilder::dynamic()
            .pose(RPose::new(RVec::from([pose.x, pose.y]), pose.theta))
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(RVec::ZERO, spec.mass, spec.inertia))
            .build();
        let handle = self.physics.bodies.insert(rb);
        let c = match spec.chassis {
            Chassis::Disc { radius } => ColliderBuilder::ball(radius),
            Chassis::Rectangle { length, width } => {
                ColliderBuilder::cuboid(length / 2.0, width / 2.0)
            }
        };
        self.attach(handle, c, spec.surface_friction);
        // Noise streams follow the robot's place among the robots, so adding an object or a wall
        // does not change any robot's noise.
        let robot_index = self.bodies.iter().filter(|b| b.robot.is_some()).count();
        let module = RobotModule::new(
            spec.clone(),
            self.config.seed,
            robot_index,
            [pose.x, pose.y, pose.theta],
            self.instant(),
        );
        let module = Arc::new(Mutex::new(module));
        let id = self.push_body(
            name,
            BodyKind::Robot,
            handle,
            None,
            spec.mass,
            spec.inertia,
            [0.0; 2],
        );
        self.bodies[id.0].robot = Some(module.clone());
        self.bodies[id.0].schedule = SenseSchedule::new(spec, self.dt);
        // First sample, so the bus reads sensible values before the first step (the broad phase
        // only knows colliders after a step, so the bumpers and sonar read nothing yet).
        self.sense_robots_from(id.0, id.0 + 1, true);
        Ok((id, SimBus::new(module, id)))
    }

    /// Another handle on robot `id`'s modules.
    pub fn robot_bus(&self, id: BodyId) -> Result<SimBus, SimError> {
        let b = self.body(id)?;
        match &b.robot {
            Some(m) => Ok(SimBus::new(m.clone(), id)),
            None => Err(SimError::WrongKind {
                body: id,
                expected: "robot",
            }),
        }
    }

    /// Simulated time as a bus [`Instant`] (whole microseconds).
    pub fn instant(&self) -> Instant {
        Instant(libm::round(self.time * 1e6) as u64)
    }

    /// Samples the sensors of robots in `bodies[from..to]` after a step; `all` samples the
    /// bumpers whatever their period.
    fn sense_robots_from(&self, from: usize, to: usize, all: bool) {
        let now = self.instant();
        let dt = self.dt;
        let steps = self.steps;
        for b in &self.bodies[from..to] {
            let Some(module) = &b.robot else { continue };
            let mut m = module.lock().unwrap_or_else(|e| e.into_inner());
            let rb = &self.physics.bodies[b.handle];
            let t = rb.translation();
            let (tx, ty) = (t.x, t.y);
            let r = rb.rotation();
            let (c, s) = (r.cos(), r.sin());
            let to_world = |p: [f64; 2]| [tx + c * p[0] - s * p[1], ty + s * p[0] + c * p[1]];
            let rot = |d: [f64; 2]| [c * d[0] - s * d[1], s * d[0] + c * d[1]];
            let filter = QueryFilter::default()
                .exclude_rigid_body(b.handle)
                .exclude_sensors();
            let schedule = &b.schedule;
            let bumper_steps = self.bumper_steps.unwrap_or(schedule.bumper_steps);
            let mask = if all || steps % bumper_steps == 0 {
                self.bumper_mask(&m.spec, &to_world, &rot, filter)
            } else {
                m.bumpers()
            };
            // Sonar: unit k pings when the step count passes its slot in the ring's period.
            let sonar = &m.spec.sonar;
            let phase = steps % schedule.sonar_period_steps;
            let mut pings: Vec<(usize, Option<f64>)> = Vec::new();
            for (k, (u, &slot)) in sonar.units.iter().zip(&schedule.sonar_slots).enumerate() {
                if phase != slot {
                    continue;
                }
                // The nearest echo across the beam.
                let rays = sonar.beam_rays.max(1);
                let hit = (0..rays)
                    .filter_map(|j| {
                        let f = if rays == 1 {
                            0.0
                        } else {
                            j as f64 / (rays - 1) as f64 - 0.5
                        };
                        let bearing = u.bearing + f * sonar.beam_width;
                        let (sb, cb) = (libm::sin(bearing), libm::cos(bearing));
                        let ray =
                            Ray::new(RVec::from(to_world(u.origin)), RVec::from(rot([cb, sb])));
                        self.physics
                            .cast_ray(&ray, sonar.max_range, true, filter)
                            .map(|(_, toi)| toi)
                            // Echoes inside the blanking range are lost, not the ones behind.
                            .filter(|&r| r >= sonar.min_range)
                    })
                    .fold(None, |best: Option<f64>, r| {
                        Some(best.map_or(r, |b| b.min(r)))
                    });
                pings.push((k, hit));
            }
            m.sense([tx, ty, b.turned], dt, now, mask, &pings);
        }
    }

    /// Which of a robot's switches touch something: each switch is a ray of its travel. One
    /// broad-phase query finds the few colliders near the ring; the rays are cast at those
    /// alone (a query per ray walked the whole tree twelve times).
    fn bumper_mask(
        &self,
        spec: &RobotSpec,
        to_world: &impl Fn([f64; 2]) -> [f64; 2],
        rot: &impl Fn([f64; 2]) -> [f64; 2],
        filter: QueryFilter<'_>,
    ) -> BumperMask {
        let rays = spec.switches.iter().map(|sw| {
            let o = to_world(sw.base);
            let d = rot(sw.direction);
            (Ray::new(RVec::from(o), RVec::from(d)), sw.travel)
        });
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for (ray, travel) in rays.clone() {
            for t in [0.0, travel] {
                let p = [ray.origin.x + t * ray.dir.x, ray.origin.y + t * ray.dir.y];
                lo = [lo[0].min(p[0]), lo[1].min(p[1])];
                hi = [hi[0].max(p[0]), hi[1].max(p[1])];
            }
        }
        if !(lo[0] <= hi[0] && lo[1] <= hi[1]) {
            return BumperMask::NONE; // no switches
        }
        // The tree holds the AABBs of the step's start; bodies move far less than this a step.
        const MARGIN: f64 = 0.05;
        let aabb = Aabb::new(
            RVec::from([lo[0] - MARGIN, lo[1] - MARGIN]),
            RVec::from([hi[0] + MARGIN, hi[1] + MARGIN]),
        );
        let query = self.physics.query_pipeline_with_filter(filter);
        let mut near: [Option<&Collider>; 8] = [None; 8];
        let mut count = 0;
        for (_, co) in query.intersect_aabb_conservative(aabb) {
            if count == near.len() {
                // A crowd: fall back to a full query per ray.
                return rays
                    .enumerate()
                    .filter(|(_, (ray, travel))| query.cast_ray(ray, *travel, true).is_some())
                    .fold(BumperMask::NONE, |m, (k, _)| BumperMask(m.0 | (1 << k)));
            }
            near[count] = Some(co);
            count += 1;
        }
        if count == 0 {
            return BumperMask::NONE;
        }
        // A convex shape lies behind the tangent line at its point nearest the robot's centre:
        // a switch whose whole travel stays in front of that line cannot touch it, and needs no
        // ray cast (most of the ring, when the robot presses one face).
        let centre = to_world([0.0, 0.0]);
        let mut tangent: [Option<([f64; 2], [f64; 2])>; 8] = [None; 8];
        for (t, co) in tangent.iter_mut().zip(near[..count].iter().flatten()) {
            if !co.shape().is_convex() {
                continue;
            }
            let proj = co
                .shape()
                .project_point(co.position(), RVec::from(centre), true);
            let c = [proj.point.x, proj.point.y];
            let n = [centre[0] - c[0], centre[1] - c[1]];
            let len = (n[0] * n[0] + n[1] * n[1]).sqrt();
            if !proj.is_inside && len > 1e-6 {
                *t = Some((c, [n[0] / len, n[1] / len]));
            }
        }
        /// Slack for rounding in the geometry: a switch this close to the tangent line is cast anyway.
        const SLACK: f64 = 1e-4;
        rays.enumerate()
            .filter(|(_, (ray, travel))| {
                near[..count].iter().flatten().zip(&tangent).any(|(co, t)| {
                    if let Some((c, n)) = t {
                        let o = [ray.origin.x - c[0], ray.origin.y - c[1]];
                        let ahead = o[0] * n[0] + o[1] * n[1];
                        let towards = -(ray.dir.x * n[0] + ray.dir.y * n[1]);
                        if ahead - travel * towards.max(0.0) > SLACK {
                            return false;
                        }
                    }
                    co.shape()
                        .cast_ray(co.position(), ray, *travel, true)
                        .is_some()
                })
            })
            .fold(BumperMask::NONE, |m, (k, _)| BumperMask(m.0 | (1 << k)))
    }

    /// Commands a pusher's velocity (m/s, world frame); it keeps it until told otherwise.
    pub fn set_pusher_velocity(&mut self, id: BodyId, v: [f64; 2]) -> Result<(), SimError> {
        self.dirty = true;
        let b = self.body(id)?;
        if b.kind != BodyKind::Pusher {
            return Err(SimError::WrongKind {
                body: id,
                expected: "pusher",
            });
        }
        let h = b.handle;
        // Not validated here on purpose: a non-finite command is caught by `step` as a blow-up.
        self.physics.bodies[h].set_linvel(RVec::from(v), true);
        Ok(())
    }

    /// The pose of a body's reference point (the frame its shape is given in).
    pub fn pose(&self, id: BodyId) -> Result<Pose, SimError> {
        let rb = &self.physics.bodies[self.body(id)?.handle];
        let t = rb.translation();
        let r = rb.rotation();
        Ok(Pose {
            x: t.x,
            y: t.y,
            theta: libm::atan2(r.sin(), r.cos()),
        })
    }

    /// The footprint of a body in its own frame (metres, counter-clockwise): an object's shape, a
    /// wall's rectangle; empty for robots and pushers (their outline is their spec's).
    pub fn outline(&self, id: BodyId) -> Result<&[[f64; 2]], SimError> {
        Ok(&self.body(id)?.outline)
    }

    /// Cumulative signed rotation since the body was added, radians (unwrapped).
    pub fn turned(&self, id: BodyId) -> Result<f64, SimError> {
        Ok(self.body(id)?.turned)
    }

    /// Velocity of the body's reference point and its angular velocity (world frame).
    pub fn velocity(&self, id: BodyId) -> Result<Twist, SimError> {
        let b = self.body(id)?;
        let rb = &self.physics.bodies[b.handle];
        let v = rb.linvel();
        let w = rb.angvel();
        // rapier's linvel is the centre of mass's; shift it to the reference point.
        let d = self.com_offset_world(b, rb);
        Ok(Twist {
            vx: v.x + w * d[1],
            vy: v.y - w * d[0],
            omega: w,
        })
    }

    fn com_offset_world(&self, b: &Body, rb: &RigidBody) -> [f64; 2] {
        let r = rb.rotation();
        let (c, s) = (r.cos(), r.sin());
        [c * b.com[0] - s * b.com[1], s * b.com[0] + c * b.com[1]]
    }

    /// Sets a body's velocity (reference point, world frame). Not validated: a non-finite or absurd
    /// value is caught by the next [`World::step`] as a blow-up, like any other corrupt state.
    pub fn set_velocity(&mut self, id: BodyId, v: Twist) -> Result<(), SimError> {
        self.dirty = true;
        let b = self.body(id)?;
        let rb = &self.physics.bodies[b.handle];
        let d = self.com_offset_world(b, rb);
        let lin = [v.vx - v.omega * d[1], v.vy + v.omega * d[0]];
        let h = b.handle;
        let rb = &mut self.physics.bodies[h];
        rb.set_linvel(RVec::from(lin), true);
        rb.set_angvel(v.omega, true);
        Ok(())
    }

    /// Teleports a body (pose of its reference point). Its held friction impulses are forgotten.
    pub fn set_pose(&mut self, id: BodyId, pose: Pose) -> Result<(), SimError> {
        self.dirty = true;
        check_pose(pose)?;
        let b = self.body(id)?;
        let h = b.handle;
        self.physics.bodies[h]
            .set_position(RPose::new(RVec::from([pose.x, pose.y]), pose.theta), true);
        let r = *self.physics.bodies[h].rotation();
        let b = self.body_mut(id)?;
        let now = [r.cos(), r.sin()];
        let (c0, s0) = (b.last_rot[0], b.last_rot[1]);
        // The body did turn: the unwrapped rotation takes the teleport's turn too.
        b.turned += libm::atan2(now[1] * c0 - now[0] * s0, now[0] * c0 + now[1] * s0);
        b.last_rot = now;
        b.contact_dv = [0.0; 3];
        if let Some(f) = b.friction.as_mut() {
            f.forget_held_impulses();
        }
        // A robot's encoders see motion, not teleports: re-anchor them at the new pose.
        if let Some(m) = &b.robot {
            let turned = b.turned;
            m.lock()
                .unwrap_or_else(|e| e.into_inner())
                .reanchor([pose.x, pose.y, turned], pose.theta - turned);
        }
        Ok(())
    }

    /// Sets a persistent external force (N, world frame, acting at the centre of mass) and torque
    /// (N·m) on an object or a robot. On an object it is folded into the floor-friction solve, so
    /// a load inside the limit surface is held exactly; on a robot it acts before its wheels and
    /// servos do. Not validated here: non-finite values are caught by `step`.
    pub fn set_external_force(
        &mut self,
        id: BodyId,
        force: [f64; 2],
        torque: f64,
    ) -> Result<(), SimError> {
        self.dirty = true;
        let b = self.body_mut(id)?;
        if !matches!(b.kind, BodyKind::Object | BodyKind::Robot) {
            return Err(SimError::WrongKind {
                body: id,
                expected: "object or robot",
            });
        }
        b.force = force;
        b.torque = torque;
        Ok(())
    }

    /// The floor friction of an object (support, coefficient, limits).
    pub fn floor_friction(&self, id: BodyId) -> Result<&FloorFriction, SimError> {
        self.body(id)?.friction.as_ref().ok_or(SimError::WrongKind {
            body: id,
            expected: "object",
        })
    }

    /// Changes an object's nominal centre-of-friction offset (metres from its footprint centroid).
    pub fn set_cof_offset(&mut self, id: BodyId, offset: [f64; 2]) -> Result<(), SimError> {
        self.dirty = true;
        let b = self.body_mut(id)?;
        let f = b.friction.as_mut().ok_or(SimError::WrongKind {
            body: id,
            expected: "object",
        })?;
        f.set_offset(offset).map_err(|r| invalid("cof_offset", r))
    }

    /// The centre of friction of an object, world frame.
    pub fn centre_of_friction(&self, id: BodyId) -> Result<[f64; 2], SimError> {
        let c = self.floor_friction(id)?.support().centre_of_friction();
        self.to_world(id, c)
    }

    /// The centre of mass of a body, world frame.
    pub fn centre_of_mass(&self, id: BodyId) -> Result<[f64; 2], SimError> {
        let c = self.body(id)?.com;
        self.to_world(id, c)
    }

    /// Mass (kg) and rotational inertia about the centre of mass (kg·m²) of an object.
    pub fn mass_properties(&self, id: BodyId) -> Result<(f64, f64), SimError> {
        let b = self.body(id)?;
        Ok((b.mass, b.inertia))
    }

    /// A point given in a body's frame, in world coordinates.
    pub fn to_world(&self, id: BodyId, p: [f64; 2]) -> Result<[f64; 2], SimError> {
        let rb = &self.physics.bodies[self.body(id)?.handle];
        let t = rb.translation();
        let r = rb.rotation();
        let (c, s) = (r.cos(), r.sin());
        Ok([t.x + c * p[0] - s * p[1], t.y + s * p[0] + c * p[1]])
    }

    /// The regime the floor-friction solve used on an object in the last step.
    pub fn friction_regime(&self, id: BodyId) -> Result<FrictionRegime, SimError> {
        Ok(self.floor_friction(id)?.last_regime())
    }
    /// How many other bodies touch body `id` now (ground truth, from the last step's contacts):
    /// the count whose changes are section 6.3's contact changes.
    pub fn contact_count(&self, id: BodyId) -> Result<u8, SimError> {
        let b = self.body(id)?;
        let mut others: Vec<RigidBodyHandle> = Vec::new();
        for &c in self.physics.bodies[b.handle].colliders() {
            for pair in self.physics.narrow_phase.contact_pairs_with(c) {
                if !pair.has_any_active_contact() {
                    continue;
                }
                let other = if pair.collider1 == c {
                    pair.collider2
                } else {
                    pair.collider1
                };
                if let Some(h) = self.physics.colliders.get(other).and_then(|o| o.parent()) {
                    if h != b.handle && !others.contains(&h) {
                        others.push(h);
                    }
                }
            }
        }
        Ok(others.len().min(u8::MAX as usize) as u8)
    }

    /// Samples every robot's bumpers once per `steps` physics steps, on the last step of each
    /// period, whatever their `bumper_period` (the runner sets its control period here).
    pub fn sample_bumpers_every(&mut self, steps: u64) {
        self.bumper_steps = Some(steps.max(1));
    }

    /// Read-only access to the underlying rapier world (contacts, queries).
    pub fn rapier(&self) -> &PhysicsWorld {
        &self.physics
    }

    /// The first corrupt body state, if any.
    fn check_state(&self, include_forces: bool) -> Option<BlowUp> {
        for (i, b) in self.bodies.iter().enumerate() {
            let rb = &self.physics.bodies[b.handle];
            let fail = |cause| {
                Some(BlowUp {
                    body: BodyId(i),
                    name: b.name.clone(),
                    step: self.steps,
                    cause,
                })
            };
            let t = rb.translation();
            let r = rb.rotation();
            let v = rb.linvel();
            let w = rb.angvel();
            if !(t.x.is_finite() && t.y.is_finite()) {
                return fail(BlowUpCause::NonFinite {
                    quantity: "position",
                });
            }
            if !(r.cos().is_finite() && r.sin().is_finite()) {
                return fail(BlowUpCause::NonFinite {
                    quantity: "rotation",
                });
            }
            if !(v.x.is_finite() && v.y.is_finite()) {
                return fail(BlowUpCause::NonFinite {
                    quantity: "linear velocity",
                });
            }
            if !w.is_finite() {
                return fail(BlowUpCause::NonFinite {
                    quantity: "angular velocity",
                });
            }
            if include_forces
                && !(b.force[0].is_finite() && b.force[1].is_finite() && b.torque.is_finite())
            {
                return fail(BlowUpCause::NonFinite {
                    quantity: "external force",
                });
            }
            // Squared: the check runs twice a step for every body, and hypot is costly.
            let (vx, vy) = (v.x, v.y);
            if vx * vx + vy * vy > self.config.max_speed * self.config.max_speed {
                return fail(BlowUpCause::RunawaySpeed {
                    speed: libm::hypot(vx, vy),
                    limit: self.config.max_speed,
                });
            }
            let spin = w.abs();
            // Also a blow-up: a quarter turn or more in one step, near where the unwrapped rotation
            // (`turned`) could no longer count.
            let spin_limit = self
                .config
                .max_angular_speed
                .min(0.5 * core::f64::consts::PI / self.dt);
            if spin > spin_limit {
                return fail(BlowUpCause::RunawaySpin {
                    spin,
                    limit: spin_limit,
                });
            }
            if !rb.is_enabled() && b.kind != BodyKind::Wall {
                return fail(BlowUpCause::Quarantined);
            }
        }
        None
    }

    /// Advances the world by one physics step.
    ///
    /// Order: blow-up check → floor friction for every object (insertion order) → rapier's step
    /// (contacts, integration) → blow-up check → bookkeeping. After a blow-up the world keeps
    /// returning the same error: it never continues from a corrupt state.
    pub fn step(&mut self) -> Result<(), SimError> {
        if let Some(b) = &self.poisoned {
            return Err(SimError::BlowUp(b.clone()));
        }
        // What the last step left was checked after it; only outside changes need a look.
        if self.dirty {
            if let Some(b) = self.check_state(true) {
                self.poisoned = Some(b.clone());
                return Err(SimError::BlowUp(b));
            }
            self.dirty = false;
        }
        let dt = self.dt;
        let g = self.config.gravity;
        let params = self.config.friction;
        for b in self.bodies.iter_mut() {
            let Some(fr) = b.friction.as_mut() else {
                continue;
            };
            fr.advance_drift(dt);
            let rb = &mut self.physics.bodies[b.handle];
            let r = rb.rotation();
            let (c, s) = (r.cos(), r.sin());
            let v = rb.linvel();
            let (vx, vy, w) = (v.x, v.y, rb.angvel());
            // Body frame: rotate world vectors by −θ.
            let to_body = |x: f64, y: f64| [c * x + s * y, -s * x + c * y];
            let lin = to_body(vx, vy);
            let v_n = [lin[0], lin[1], w];
            let fb = to_body(b.force[0], b.force[1]);
            // The load includes what the contacts pushed last step (they push again this step,
            // after friction, in rapier's solve): friction is solved against external and
            // contact load together and the expected contact impulse taken back out, so a push
            // through a contact inside the limit surface leaves the body at rest instead of
            // creeping by F·dt/m a step.
            let cl = to_body(b.contact_dv[0], b.contact_dv[1]);
            let contact = [cl[0], cl[1], b.contact_dv[2]];
            let v_star = [
                v_n[0] + dt * fb[0] / b.mass + contact[0],
                v_n[1] + dt * fb[1] / b.mass + contact[1],
                v_n[2] + dt * b.torque / b.inertia + contact[2],
            ];
            let solved = fr.solve(v_n, v_star, dt, g, &params);
            let out = [
                solved[0] - contact[0],
                solved[1] - contact[1],
                solved[2] - contact[2],
            ];
            let wl = [c * out[0] - s * out[1], s * out[0] + c * out[1]];
            if out != v_n {
                rb.set_linvel(RVec::from(wl), true);
                rb.set_angvel(out[2], true);
            }
            let (lv, av) = (rb.linvel(), rb.angvel());
            b.v_before = [lv.x, lv.y, av];
        }
        for b in self.bodies.iter_mut() {
            let Some(module) = &b.robot else {
                continue;
            };
            let mut m = module.lock().unwrap_or_else(|e| e.into_inner());
            let rb = &mut self.physics.bodies[b.handle];
            let r = rb.rotation();
            let heading = [r.cos(), r.sin()];
            let v = rb.linvel();
            let vel = [v.x, v.y, rb.angvel()];
            let ext = [b.force[0], b.force[1], b.torque];
            let out = m.actuate(heading, vel, ext, b.contact_dv, dt, g);
            rb.set_linvel(RVec::from([out[0], out[1]]), true);
            rb.set_angvel(out[2], true);
            let lv = rb.linvel();
            b.v_before = [lv.x, lv.y, rb.angvel()];
        }
        self.physics.step();
        self.steps += 1;
        self.time = self.steps as f64 * dt;
        let quarantined = self.physics.quarantine().bodies().first().copied();
        if let Some(h) = quarantined {
            let i = self.bodies.iter().position(|b| b.handle == h).unwrap_or(0);
            let b = BlowUp {
                body: BodyId(i),
                name: self.bodies[i].name.clone(),
                step: self.steps,
                cause: BlowUpCause::Quarantined,
            };
            self.poisoned = Some(b.clone());
            return Err(SimError::BlowUp(b));
        }
        if let Some(b) = self.check_state(false) {
            self.poisoned = Some(b.clone());
            return Err(SimError::BlowUp(b));
        }
        for b in self.bodies.iter_mut() {
            // What the contacts added to the velocity in this step: an object's floor friction
            // and a robot's wheel grip and tread scrub are solved against it in the next.
            if b.robot.is_some() || b.friction.is_some() {
                let rb = &self.physics.bodies[b.handle];
                let (lv, av) = (rb.linvel(), rb.angvel());
                let after = [lv.x, lv.y, av];
                b.contact_dv = [
                    after[0] - b.v_before[0],
                    after[1] - b.v_before[1],
                    after[2] - b.v_before[2],
                ];
            }
            let r = self.physics.bodies[b.handle].rotation();
            let now = [r.cos(), r.sin()];
            let (c0, s0) = (b.last_rot[0], b.last_rot[1]);
            // Relative rotation since the last step, always small, so atan2 is unambiguous.
            b.turned += small_angle(now[1] * c0 - now[0] * s0, now[0] * c0 + now[1] * s0);
            b.last_rot = now;
        }
        self.sense_robots_from(0, self.bodies.len(), false);
        Ok(())
    }

    /// Steps `n` times, stopping at the first error.
    pub fn step_n(&mut self, n: u64) -> Result<(), SimError> {
        for _ in 0..n {
            self.step()?;
        }
        Ok(())
    }

    /// Steps for (the nearest whole number of steps to) `seconds` of simulated time.
    pub fn run_for(&mut self, seconds: f64) -> Result<(), SimError> {
        finite_nonneg("seconds", seconds)?;
        let n = libm::round(seconds / self.dt) as u64;
        self.step_n(n)
    }

    /// A 64-bit FNV-1a hash of the world state: step count, then for every body in insertion
    /// order the raw bits of its position, rotation (cos, sin), linear and angular velocity and
    /// unwrapped rotation, plus each object's friction state (pressure weights, warm-start
    /// impulses, drift stream). Equal hashes ⇔ (with overwhelming probability) identical bits.
    pub fn state_hash(&self) -> u64 {
        let mut h = Fnv1a::new();
        h.u64(self.steps);
        for b in &self.bodies {
            let rb = &self.physics.bodies[b.handle];
            let t = rb.translation();
            let r = rb.rotation();
            let v = rb.linvel();
            for x in [t.x, t.y, r.cos(), r.sin(), v.x, v.y, rb.angvel()] {
                h.u64(x.to_bits());
            }
            h.u64(b.turned.to_bits());
            if let Some(f) = &b.friction {
                for w in f.support().weights() {
                    h.u64(w.to_bits());
                }
                for l in f.warm_impulses() {
                    h.u64(l[0].to_bits());
                    h.u64(l[1].to_bits());
                }
                h.u64(f.drift_state().unwrap_or(0));
            }
            if let Some(m) = &b.robot {
                let m = m.lock().unwrap_or_else(|e| e.into_inner());
                m.hash_into(&mut |x| h.u64(x));
            }
        }
        h.finish()
    }
}

fn check_pose(p: Pose) -> Result<(), SimError> {
    if p.x.is_finite() && p.y.is_finite() && p.theta.is_finite() {
        Ok(())
    } else {
        Err(invalid("pose", "must be finite"))
    }
}

/// 64-bit FNV-1a over little-endian bytes.
struct Fnv1a(u64);

impl Fnv1a {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
    fn u64(&mut self, x: u64) {
        for byte in x.to_le_bytes() {
            self.0 ^= byte as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn finish(&self) -> u64 {
        self.0
    }
}
