//! The simulated world of mobot: a deterministic, top-down rapier2d world in which robots push
//! furniture (MECHANICS.md has the mechanics it must reproduce).
//!
//! This layer is the physics: [`World`] (SI units inside: metres, kilograms, seconds, radians),
//! objects with floor friction from a pressure distribution ([`friction`]), fixed walls, and the
//! kinematic pusher probe used by the mechanics tests, and simulated robots ([`robot`]: TOMMY,
//! LILY and CAMEL presets) whose [`SimBus`] implements every mobot-core bus trait in the bus's
//! millimetres and degrees.
//!
//! Contact friction: every collider uses rapier's `Min` combine rule, so a contact's μ is the
//! smaller of its two surfaces'. Robot and pusher surfaces default to [`GRIPPY`] (μ = 10), which
//! makes an object's `surface_friction` the robot–object μ_c; a pusher given a lower friction
//! (e.g. 0 for a frictionless probe) imposes its own.
//!
//! [`record`] writes a run as an MCAP file (Foxglove opens it), reads it back, compares two
//! recordings and draws one.

pub mod builtin;
pub mod error;
pub mod friction;
pub mod limits;
pub mod load;
pub mod programs;
pub mod record;
pub mod rng;
pub mod robot;
pub mod runner;
pub mod scenario;
pub mod session;
pub mod shapes;
pub mod world;

pub use error::{BlowUp, BlowUpCause, SimError};
pub use friction::{CofDrift, FloorFriction, FrictionRegime, FrictionSolverParams, Support};
pub use record::{RecordError, RecordStats, Recorder, Recording, RecordingMeta};
pub use rng::SeededStream;
pub use robot::{
    ALIGN_TOLERANCE, BumperSwitch, Chassis, EncoderNoise, MotorReading, POWER_ON, RING_SWITCHES,
    RobotSpec, SimBus, SonarSpec, SonarUnit, TOMMY_MASS, blade_of_switches, ring_align_angle,
    ring_of_switches, ring_travel_for_align,
};
pub use shapes::{COUCH_SIZE, DEFAULT_SUPPORT_POINTS, FILE_CABINET_SIZE, ROBOT_DIAMETER, Shape};
pub use world::{
    BodyId, BodyKind, GRIPPY, ObjectSpec, Pose, PusherSpec, STANDARD_GRAVITY, Twist, WallSpec,
    World, WorldConfig,
};
