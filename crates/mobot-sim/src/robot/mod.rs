//! Simulated robots: synchro-drive discs (TOMMY, LILY) and a treaded skid-steer (CAMEL) whose
//! modules implement every mobot-core bus trait through a [`SimBus`] handle.
//!
//! # The body
//!
//! A dynamic rapier body of the robot's [`Chassis`] (a disc, or CAMEL's rectangle) and mass,
//! centre of mass at its centre, heading = body rotation (the bumper and sonar rings turn with
//! the wheels, as on a synchro-drive turret). The floor acts on it only through the wheels or
//! treads:
//!
//! - **along the heading**: the translation servo's force (nothing at all when the axis is
//!   compliant: free rolling, no rolling resistance). Wheel or tread slip along the heading is
//!   not modelled: the drive force is limited by the motor's torque limit only;
//! - **sideways**: the wheels resist lateral velocity and side loads, the contacts' included,
//!   with an impulse of at most `wheel_grip · m · g · dt` per step (Coulomb: no sideways creep
//!   below that friction limit, slip above it);
//! - **turning**: the rotation servo's torque, against the treads' scrub on a skid-steer (a
//!   Coulomb torque of at most [`RobotSpec::turn_scrub`] opposing the spin; 0 for the
//!   synchro-drive, whose wheels pivot in place).
//!
//! Both kinds drive through the same two axes: CAMEL's treads are mixed from a translation and a
//! rotation command, and its translation can be left compliant too (back-drivable tread motors).
//!
//! # The parts
//!
//! - `spec`: what makes one robot, [`RobotSpec`] (chassis, mass, grip, torque units, bumper
//!   switches, sonar ring, encoder errors);
//! - `presets`: TOMMY, LILY, CAMEL and the `pusher` probe ([`RobotSpec::tommy`], ...);
//! - `servo`: one axis's force-limited velocity servo and its stall detector;
//! - `module`: the robot's modules as the world steps them (wheels, servos, encoders, bumpers,
//!   sonar);
//! - `bus`: [`SimBus`], the handle a robot program drives those modules through.

mod bus;
mod module;
mod presets;
mod servo;
mod spec;

pub use bus::SimBus;
pub(crate) use module::RobotModule;
pub use servo::{MotorReading, SERVO_INTEGRAL_TIME};
pub use spec::{
    ALIGN_TOLERANCE, BumperSwitch, Chassis, EncoderNoise, POWER_ON, RING_SWITCHES, RobotSpec,
    SonarSpec, SonarUnit, TOMMY_MASS, blade_of_switches, ring_align_angle, ring_of_switches,
    ring_travel_for_align,
};
