//! What the world's bodies are made of and its settings: poses, twists, body kinds, and the
//! specs of objects, walls and pushers.

use super::{GRIPPY, STANDARD_GRAVITY};
use crate::friction::{CofDrift, FrictionSolverParams};
use crate::shapes::{DEFAULT_SUPPORT_POINTS, Shape};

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
