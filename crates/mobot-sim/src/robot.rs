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
//! # The servos (one per axis, run at physics rate)
//!
//! Each axis is a force-limited velocity servo. A reference velocity `v_ref` moves toward the
//! commanded velocity by at most `accel · dt` per step (the trapezoidal profile; a `'by` move
//! follows the braking curve `√(2·accel·remaining)` of the encoder distance so it stops on
//! target, the reference being allowed to fall at up to `2·accel` to stay on that curve in the
//! last steps; `stop` ramps the reference down at `accel`). A reference that must pass through
//! zero (a stop, a drive the other way) while something holds the robot back starts its ramp
//! from the velocity the robot has: the anti-windup of a rate-limited reference, so a robot
//! stopped against a wall can back off at once. The servo asks for the generalised force
//! that would bring the measured velocity to `v_ref` within the step,
//! `F_req = m (v_ref − v)/dt` (or `I (ω_ref − ω)/dt`), and applies it clamped to the torque
//! limit. It is therefore a very stiff servo that saturates whenever the axis lags its
//! reference by more than `F_max·dt/m` (12 mm/s for TOMMY at the default torque).
//!
//! **Stall detector** (footnote 7, the impediment signal): while a `Velocity` or `Distance`
//! drive runs, if the servo is saturated (`|F_req| > F_max`) for `stall_debounce` seconds without
//! a break, the axis reports `stalled`, and the module stops the motor: the reference drops to
//! zero and the drive ends (the axis then holds still, again force-limited). A compliant axis
//! never stalls; a stopped axis that is pushed resists up to its limit but does not report a
//! stall (no motion was commanded).
//!
//! **Torque units** (Figure 14's "obscure units", default 180): per model,
//! [`RobotSpec::newtons_per_unit`] and [`RobotSpec::newton_metres_per_unit`]. For TOMMY,
//! translation 1 unit = 1 N at the wheels and rotation 1 unit = the torque of 1 N at the rim
//! (0.1525 N·m); see [`RobotSpec::tommy`] for why, and [`RobotSpec::camel`] for CAMEL's.
//!
//! # Encoders, odometry, axis status
//!
//! The axes' `position` and `velocity` come from the encoders, as on the real motion controller:
//! each physics step the true travel along the heading `Δs` and the true turn `Δθ` are read with
//! a per-robot scale error (drawn once), and random-walk noise with the variance of the travel is
//! added once per [`EncoderNoise::period`]; the result is integrated. A `'by` move
//! therefore stops when the *encoders* say it covered the distance; ground truth is the world's
//! [`World::pose`](crate::World::pose). Encoders see no sideways slip.
//!
//! # Bumpers and sonar
//!
//! Once per [`RobotSpec::bumper_period`] (on the physics step that ends it) each switch ray-casts
//! its stroke (rapier scene query, the robot's own body excluded) and is closed if anything lies
//! on it. Each sonar unit, in turn within its ring's period, casts [`SonarSpec::beam_rays`] rays
//! across its beam and reads the nearest hit beyond its minimum range, with Gaussian range
//! noise; other units keep their last reading.
//!
//! # Commands and time
//!
//! The [`SimBus`] and the world share the robot's module state. Commands written through the bus
//! take effect from the next physics step; readings (status, bumpers, odometry, clock) are the
//! values sampled at the end of the last physics step. The clock is simulated time.

use core::convert::Infallible;
use std::sync::{Arc, Mutex, MutexGuard};

use mobot_core::bus::{
    Axis, AxisStatus, BumperMask, BumperRing, BumperShape, Buttons, Clock, Color, Direction, Drive,
    ErrorType, Leds, Odometry, Param, ParamKind, Pose as CorePose, SonarRing, Wheelbase,
};
use mobot_core::units::{ButtonId, Degrees, Instant, LedId, Millimetres, SonarId, SwitchId};

use crate::rng::SeededStream;
use crate::shapes::ROBOT_DIAMETER;
use crate::world::BodyId;

/// TOMMY's mass, kg. The report gives none; a 1990s synchro-drive base about 30 cm across with
/// batteries, bumper ring and sonar ring weighs of the order of 15 kg (assumption).
pub const TOMMY_MASS: f64 = 15.0;

/// The align tolerance the bumper ring is designed for: `atan(δ/w)` with `δ/w = 0.052`
/// (≈ 2.98°), the "accurate to within three degrees" of \[JR93\] (report, section 4).
pub const ALIGN_TOLERANCE: f64 = 0.052;

/// One bumper switch: a plunger at `base` (robot frame, metres) that sticks out `travel` metres
/// along `direction` (unit vector, robot frame) when free. It is closed while an obstacle (any
/// other collider) lies on its stroke, the segment from `base` to `base + travel·direction`;
/// the rigid body behind it stops the obstacle from pushing it in further.
#[derive(Clone, Debug, PartialEq)]
pub struct BumperSwitch {
    /// Bearing reported by `switch_bearing`, radians from the heading, counter-clockwise.
    pub bearing: f64,
    /// Where the plunger sits, robot frame, metres.
    pub base: [f64; 2],
    /// Which way it sticks out (unit vector, robot frame).
    pub direction: [f64; 2],
    /// How far it sticks out when free, metres.
    pub travel: f64,
}

impl BumperSwitch {
    /// A plunger on the rim of a disc of `radius`, at `bearing` (radians), pointing outward.
    pub fn radial(radius: f64, bearing: f64, travel: f64) -> Self {
        let (s, c) = (libm::sin(bearing), libm::cos(bearing));
        Self {
            bearing,
            base: [radius * c, radius * s],
            direction: [c, s],
            travel,
        }
    }
}

/// A ring of `n` radial switches on a disc of `radius`, numbered counter-clockwise from the back like
/// the mock's: switch `i` at bearing `−180° + (i + ½)·360°/n`, so for even `n` the front pair is
/// `n/2 − 1` (right, −180°/n) and `n/2` (left, +180°/n).
pub fn ring_of_switches(n: usize, radius: f64, travel: f64) -> Vec<BumperSwitch> {
    (0..n)
        .map(|i| {
            let bearing =
                -core::f64::consts::PI + (i as f64 + 0.5) * 2.0 * core::f64::consts::PI / n as f64;
            BumperSwitch::radial(radius, bearing, travel)
        })
        .collect()
}

/// For a ring of `n` radial switches on a disc of `radius` with travel `travel`, pressed against
/// a flat face: the largest angle between the heading and the face's normal at which both front
/// switches are closed, `acos(R/(R + δ)) − π/n` (the front plungers sit at ±π/n; a plunger at
/// angle ψ from the contact normal reaches the face iff `(R + δ)·cos ψ ≥ R`). Negative if the
/// two can never be closed together.
pub fn ring_align_angle(radius: f64, n: usize, travel: f64) -> f64 {
    libm::acos(radius / (radius + travel)) - core::f64::consts::PI / n as f64
}

/// The travel that makes [`ring_align_angle`] equal `angle`: `δ = R (1/cos(π/n + angle) − 1)`.
pub fn ring_travel_for_align(radius: f64, n: usize, angle: f64) -> f64 {
    radius * (1.0 / libm::cos(core::f64::consts::PI / n as f64 + angle) - 1.0)
}

/// Encoder errors. Per robot, a scale error is drawn once for each axis (Gaussian, σ =
/// `scale_sigma`); every physics step adds zero-mean Gaussian noise whose variance grows with
/// the distance moved (a random walk), and translation adds heading drift.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EncoderNoise {
    /// σ of the relative scale error of each axis (0.003 = 0.3 %).
    pub scale_sigma: f64,
    /// Translation random walk, metres per √metre travelled.
    pub translation_walk: f64,
    /// Rotation random walk, radians per √radian turned.
    pub rotation_walk: f64,
    /// Heading drift while translating, radians per √metre travelled.
    pub drift_walk: f64,
    /// The random walks are drawn once per this many seconds, with the variance of the travel in
    /// it (the same distribution as one draw per step, at a tenth of the cost at 1 kHz).
    pub period: f64,
}

impl EncoderNoise {
    /// Perfect encoders.
    pub const NONE: EncoderNoise = EncoderNoise {
        scale_sigma: 0.0,
        translation_walk: 0.0,
        rotation_walk: 0.0,
        drift_walk: 0.0,
        period: 0.01,
    };

    /// The presets' encoders (assumed, order of magnitude of a good synchro-drive base): 0.3 %
    /// scale error, 1 mm/√m and 0.2°/√rad random walk, 0.5°/√m heading drift.
    pub const SYNCHRO: EncoderNoise = EncoderNoise {
        scale_sigma: 0.003,
        translation_walk: 0.001,
        rotation_walk: 0.2 * core::f64::consts::PI / 180.0,
        drift_walk: 0.5 * core::f64::consts::PI / 180.0,
        period: 0.01,
    };
}

/// One sonar unit at `origin` pointing along `bearing` (robot frame); its beam's width is the
/// ring's [`SonarSpec::beam_width`].
#[derive(Clone, Debug, PartialEq)]
pub struct SonarUnit {
    /// Where it points, radians from the heading (counter-clockwise).
    pub bearing: f64,
    /// Where the transducer sits, robot frame, metres.
    pub origin: [f64; 2],
}

/// A sonar ring's settings.
#[derive(Clone, Debug, PartialEq)]
pub struct SonarSpec {
    /// The units, in id order.
    pub units: Vec<SonarUnit>,
    /// Nearest range that echoes, metres (closer reads as no echo).
    pub min_range: f64,
    /// Farthest range that echoes, metres.
    pub max_range: f64,
    /// Each unit pings once per this many seconds; unit `i` pings at offset `i/n` of the
    /// period, so the ring fires in turn (cross-talk avoidance).
    pub period: f64,
    /// σ of the range noise, relative to the range (0.01 = 1 %).
    pub noise: f64,
    /// Full width of each beam, radians: a ping returns the nearest echo of `beam_rays` rays
    /// spread evenly across it (a cone seen in the plane).
    pub beam_width: f64,
    /// Rays per ping (1 = a single ray along the bearing).
    pub beam_rays: usize,
}

impl SonarSpec {
    /// `n` units on the rim of a disc of `radius`, 360°/n apart, unit 0 facing forward,
    /// counter-clockwise, with Polaroid-like figures (assumed): 0.15–6 m, 1 % noise, each unit
    /// at 2 Hz.
    pub fn ring(n: usize, radius: f64) -> Self {
        let units = (0..n)
            .map(|i| {
                let bearing = i as f64 * 2.0 * core::f64::consts::PI / n as f64;
                SonarUnit {
                    bearing,
                    origin: [radius * libm::cos(bearing), radius * libm::sin(bearing)],
                }
            })
            .collect();
        Self {
            units,
            min_range: 0.15,
            max_range: 6.0,
            period: 0.5,
            noise: 0.01,
            // The Polaroid 6500's main lobe is about 25° wide.
            beam_width: 25f64.to_radians(),
            beam_rays: 5,
        }
    }
}

/// The rigid outline of a robot (its bumpers fully compressed), centred on the robot's centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Chassis {
    /// A disc (TOMMY, LILY).
    Disc {
        /// Radius, metres.
        radius: f64,
    },
    /// A rectangle, `length` along the heading and `width` across (CAMEL).
    Rectangle {
        /// Extent along the heading, metres.
        length: f64,
        /// Extent across it, metres.
        width: f64,
    },
}

impl Chassis {
    /// How far the outline reaches ahead of the centre along the heading, metres.
    pub fn front(&self) -> f64 {
        match *self {
            Chassis::Disc { radius } => radius,
            Chassis::Rectangle { length, .. } => length / 2.0,
        }
    }

    /// The rotational inertia of a uniform body of this outline and `mass` about its centre.
    pub fn uniform_inertia(&self, mass: f64) -> f64 {
        match *self {
            Chassis::Disc { radius } => 0.5 * mass * radius * radius,
            Chassis::Rectangle { length, width } => mass * (length * length + width * width) / 12.0,
        }
    }
}

/// A blade of `n ≥ 2` switches on a line: the front edge `x = front` of a rectangle `width`
/// across, evenly spaced from one front corner to the other (switch 0 on the right, y = −w/2),
/// all pushing straight back. With the end switches at the corners, the rigid edge pivots on
/// one end switch when a tilted face meets it, so both end switches are closed together only
/// when `|θ| ≤ atan(δ/w)`: the flat-pair geometry of the align circuit.
pub fn blade_of_switches(n: usize, front: f64, width: f64, travel: f64) -> Vec<BumperSwitch> {
    (0..n)
        .map(|i| {
            let y = -width / 2.0 + width * i as f64 / (n.max(2) - 1) as f64;
            BumperSwitch {
                bearing: libm::atan2(y, front),
                base: [front, y],
                direction: [1.0, 0.0],
                travel,
            }
        })
        .collect()
}

/// Everything that makes one simulated robot. SI units (metres, kilograms, seconds, radians).
#[derive(Clone, Debug, PartialEq)]
pub struct RobotSpec {
    /// The model's name ("TOMMY", "LILY", "CAMEL").
    pub model: &'static str,
    /// The rigid outline (bumpers fully compressed).
    pub chassis: Chassis,
    /// Mass, kg.
    pub mass: f64,
    /// Rotational inertia about the centre, kg·m².
    pub inertia: f64,
    /// Lateral wheel–floor friction coefficient: the largest sideways force the wheels hold is
    /// `wheel_grip · mass · g`.
    pub wheel_grip: f64,
    /// The largest torque the floor exerts against turning (tread scrub of a skid-steer), N·m.
    pub turn_scrub: f64,
    /// Friction of the robot's bumper surface against objects (combined by `Min`).
    pub surface_friction: f64,
    /// Newtons of drive force per unit of `translate-torque`.
    pub newtons_per_unit: f64,
    /// Newton-metres of turning torque per unit of `rotate-torque`.
    pub newton_metres_per_unit: f64,
    /// How long the servo must stay saturated before the stall detector fires, seconds.
    pub stall_debounce: f64,
    /// The bumper switches are sampled once per this many seconds, on the physics step that ends
    /// each period (0.01 s: the last step before each control tick at 100 Hz, which is when the
    /// core reads them). Ray-casting every switch at the physics rate cost more than rapier's
    /// own step.
    pub bumper_period: f64,
    /// The bumper switches, in id order (at most 32).
    pub switches: Vec<BumperSwitch>,
    /// The sonar ring.
    pub sonar: SonarSpec,
    /// Encoder errors.
    pub encoder_noise: EncoderNoise,
    /// Push-buttons on top (at most 32).
    pub buttons: u8,
    /// LEDs on top.
    pub leds: u8,
    /// What the wheelbase uses for a parameter it does not hold (at power-on and after a
    /// reset), in bus units, indexed by [`Param::index`].
    pub power_on: [f32; Param::COUNT],
}

/// The presets' power-on parameters (assumed): speeds 0, so a module that has forgotten its
/// parameters does not move when started; Figure 14's accelerations (225 mm/s², and our 90°/s²)
/// so that it still stops; torque limits 180, so that it holds its position and heading.
pub const POWER_ON: [f32; Param::COUNT] = [0.0, 225.0, 180.0, 0.0, 90.0, 180.0];

/// How many bumper switches the TOMMY and LILY presets have.
pub const RING_SWITCHES: usize = 12;

impl RobotSpec {
    /// TOMMY, a synchro-drive disc. The report gives almost no numbers; these are the
    /// assumptions:
    ///
    /// - diameter 305 mm ([`ROBOT_DIAMETER`], "about 12 inches"), mass 15 kg ([`TOMMY_MASS`]),
    ///   inertia of a uniform disc `½ m R²` = 0.174 kg·m²;
    /// - lateral wheel grip μ = 0.8 (rubber on a hard floor): holds 118 N sideways;
    /// - torque units: the default 180 must let one robot push the report's heaviest object
    ///   alone, twice its own mass on μ_s = 0.5 (0.5 · 30 kg · g = 147 N), while accelerating it
    ///   and itself at the default 225 mm/s² (45 kg · 0.225 = 10 N), with about 15 % headroom:
    ///   180 units = 180 N, i.e. **1 unit = 1 N**. Rotation uses the same motor class: 1 unit =
    ///   1 N at the rim = 0.1525 N·m (180 → 27.5 N·m). Wheel slip along the heading is not
    ///   modelled (the drive force is limited by the motor only);
    /// - stall debounce 0.1 s: long enough to ride through meeting a box of its own mass at the
    ///   default 300 mm/s (the servo saturates for ≈ 45 ms while it re-accelerates robot and
    ///   box against 73 N of friction), short enough that a blocked robot gives up within a
    ///   tenth of a second;
    /// - 12 radial bumper switches 30° apart, the front pair at ±15° (baseline w = 2R sin 15° =
    ///   79 mm); travel δ from [`ring_travel_for_align`] so that both front switches can be
    ///   closed together only within `atan(0.052)` ≈ 2.98° of square ([`ALIGN_TOLERANCE`]):
    ///   δ = 7.8 mm. (The issue's `atan(δ/w)` is the flat-pair formula; on a disc with radial
    ///   plungers the same 3° needs this δ.);
    /// - 8 sonar units 45° apart ([`SonarSpec::ring`]), 3 buttons, 3 LEDs (as the mock);
    /// - encoders [`EncoderNoise::SYNCHRO`].
    pub fn tommy() -> Self {
        let radius = ROBOT_DIAMETER / 2.0;
        let mass = TOMMY_MASS;
        let travel = ring_travel_for_align(radius, RING_SWITCHES, libm::atan(ALIGN_TOLERANCE));
        let chassis = Chassis::Disc { radius };
        Self {
            model: "TOMMY",
            chassis,
            mass,
            inertia: chassis.uniform_inertia(mass),
            wheel_grip: 0.8,
            turn_scrub: 0.0,
            surface_friction: crate::world::GRIPPY,
            newtons_per_unit: 1.0,
            newton_metres_per_unit: radius,
            stall_debounce: 0.1,
            bumper_period: 0.01,
            switches: ring_of_switches(RING_SWITCHES, radius, travel),
            sonar: SonarSpec::ring(8, radius),
            encoder_noise: EncoderNoise::SYNCHRO,
            buttons: 3,
            leds: 3,
            power_on: POWER_ON,
        }
    }

    /// LILY: TOMMY's sister, "mechanically similar" (report, section 7) but not identical: the
    /// report says sharing code between them meant adjusting constants of mass and gear ratio.
    /// Assumed: 1 kg heavier (16 kg) and a 10 % lower gear ratio (0.9 N per unit); everything
    /// else as TOMMY.
    pub fn lily() -> Self {
        let mut s = Self::tommy();
        s.model = "LILY";
        s.mass = 16.0;
        s.inertia = s.chassis.uniform_inertia(s.mass);
        s.newtons_per_unit = 0.9;
        s.newton_metres_per_unit = 0.9 * s.chassis.front();
        s
    }

    /// CAMEL, the treaded robot ("treaded rather than wheel-based ... its contact bumpers are
    /// distributed on a line", footnote 3). The report gives no numbers; assumed:
    ///
    /// - a rectangular base 400 mm long and 300 mm wide, 20 kg, uniform (inertia
    ///   `m (L² + W²)/12` = 0.417 kg·m²);
    /// - treads: sideways grip μ = 0.8 like the wheels; turning in place scrubs the treads
    ///   sideways, a Coulomb torque `μ m g L/4` = 15.7 N·m (two tracks of contact length L, each
    ///   carrying half the weight, sliding about the centre);
    /// - torque units: as TOMMY's argument, pushing twice its mass on μ_s = 0.5 (196 N) while
    ///   accelerating 60 kg at 225 mm/s² (13.5 N) with 7 % headroom: 180 units = 225 N, **1 unit
    ///   = 1.25 N**; rotation: 180 units = twice the scrub, 1 unit = 0.174 N·m;
    /// - stall debounce 0.1 s as TOMMY;
    /// - a blade of 5 switches across the whole front edge ([`blade_of_switches`]), the end
    ///   pair at the corners w = 300 mm apart, travel δ = 0.052 w = 15.6 mm, so that both end
    ///   switches closed means |θ| ≤ atan(δ/w) ≈ 2.98° (the flat-pair relation, exact
    ///   here);
    /// - no sonar (the report mentions none on CAMEL: `sonar_count` is 0), 3 buttons, 3 LEDs;
    /// - encoders [`EncoderNoise::SYNCHRO`] (tread slip while turning is not modelled).
    pub fn camel() -> Self {
        let (length, width, mass, grip) = (0.40, 0.30, 20.0, 0.8);
        let chassis = Chassis::Rectangle { length, width };
        let scrub = grip * mass * crate::world::STANDARD_GRAVITY * length / 4.0;
        let travel = ALIGN_TOLERANCE * width;
        Self {
            model: "CAMEL",
            chassis,
            mass,
            inertia: chassis.uniform_inertia(mass),
            wheel_grip: grip,
            turn_scrub: scrub,
            surface_friction: crate::world::GRIPPY,
            newtons_per_unit: 1.25,
            newton_metres_per_unit: 2.0 * scrub / 180.0,
            stall_debounce: 0.1,
            bumper_period: 0.01,
            switches: blade_of_switches(5, length / 2.0, width, travel),
            sonar: SonarSpec {
                units: Vec::new(),
                ..SonarSpec::ring(0, 0.0)
            },
            encoder_noise: EncoderNoise::SYNCHRO,
            buttons: 3,
            leds: 3,
            power_on: POWER_ON,
        }
    }

    /// The `pusher` probe as a robot on the bus: a 20 mm disc that "moves as commanded regardless
    /// of load" (the mechanics tests' probe): 1 kN per torque unit (180 kN at the default), so no
    /// furniture stalls it, wheels that never slip sideways, a heading the contact's friction
    /// cannot kick (a rotational inertia of 1 kg·m²: the disc's own, 0.0004 kg·m², would turn a
    /// few tenths of a degree at every contact before its servo answered), perfect encoders, no
    /// sonar. A stall still ends a motion when it meets something
    /// fixed.
    pub fn pusher() -> Self {
        let radius = 0.02;
        let mass = 2.0;
        let chassis = Chassis::Disc { radius };
        Self {
            model: "pusher",
            chassis,
            mass,
            inertia: PROBE_INERTIA,
            wheel_grip: 1.0e4,
            turn_scrub: 0.0,
            surface_friction: crate::world::GRIPPY,
            newtons_per_unit: 1000.0,
            newton_metres_per_unit: 1000.0 * radius,
            stall_debounce: 0.1,
            bumper_period: 0.01,
            switches: ring_of_switches(RING_SWITCHES, radius, 0.002),
            sonar: SonarSpec::ring(0, radius),
            encoder_noise: EncoderNoise::NONE,
            buttons: 3,
            leds: 3,
            power_on: POWER_ON,
        }
    }

    /// This spec with perfect encoders and noiseless sonar (for tests that need exact figures).
    pub fn noiseless(mut self) -> Self {
        self.encoder_noise = EncoderNoise::NONE;
        self.sonar.noise = 0.0;
        self
    }

    pub(crate) fn validate(&self) -> Result<(), String> {
        if !self.power_on.iter().all(|v| v.is_finite() && *v >= 0.0) {
            return Err("power-on parameters must be finite and ≥ 0".into());
        }
        let pos = |x: f64| x.is_finite() && x > 0.0;
        let nonneg = |x: f64| x.is_finite() && x >= 0.0;
        let outline_ok = match self.chassis {
            Chassis::Disc { radius } => pos(radius),
            Chassis::Rectangle { length, width } => pos(length) && pos(width),
        };
        if !(outline_ok && pos(self.mass) && pos(self.inertia)) {
            return Err("chassis dimensions, mass and inertia must be finite and positive".into());
        }
        if !(nonneg(self.wheel_grip)
            && nonneg(self.turn_scrub)
            && nonneg(self.surface_friction)
            && pos(self.newtons_per_unit)
            && pos(self.newton_metres_per_unit)
            && nonneg(self.stall_debounce)
            && pos(self.bumper_period))
        {
            return Err("grip, friction, unit mappings and debounce must be finite".into());
        }
        if self.switches.len() > 32 || self.buttons > 32 {
            return Err("at most 32 switches and 32 buttons".into());
        }
        if self.sonar.units.len() > 255 {
            return Err("at most 255 sonar units".into());
        }
        for s in &self.switches {
            let n = libm::hypot(s.direction[0], s.direction[1]);
            if !(s.base[0].is_finite() && s.base[1].is_finite() && pos(s.travel))
                || (n - 1.0).abs() > 1e-6
            {
                return Err("a switch needs a finite base, a unit direction and travel > 0".into());
            }
        }
        let so = &self.sonar;
        if !pos(self.encoder_noise.period) {
            return Err("the encoders' noise period must be finite and positive".into());
        }
        if !(nonneg(so.min_range)
            && pos(so.max_range)
            && pos(so.period)
            && nonneg(so.noise)
            && nonneg(so.beam_width)
            && so.beam_rays >= 1)
        {
            return Err("sonar ranges, period and noise must be finite".into());
        }
        let n = &self.encoder_noise;
        if ![
            n.scale_sigma,
            n.translation_walk,
            n.rotation_walk,
            n.drift_walk,
        ]
        .into_iter()
        .all(nonneg)
        {
            return Err("encoder noise must be finite and ≥ 0".into());
        }
        Ok(())
    }
}

/// What an axis's motor is doing, as its drive electronics would report it (the motor-current
/// signal the stall detector watches).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotorReading {
    /// Force (N, translation) or torque (N·m, rotation) applied in the last physics step.
    pub effort: f64,
    /// The same in the axis's torque units (Figure 14's "obscure units").
    pub effort_units: f64,
    /// Whether the servo was at its limit in the last physics step.
    pub saturated: bool,
    /// How long it has been at its limit without a break, seconds.
    pub saturated_for: f64,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
enum Mode {
    /// Stopped: the servo holds zero velocity (decelerating at the axis's acceleration).
    #[default]
    Hold,
    /// Run at the axis speed with this sign.
    Velocity(f64),
    /// Move to this position (SI) from the start, then hold.
    Distance(f64),
    /// No drive at all.
    Compliant,
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct AxisState {
    mode: Mode,
    /// Encoder travel since the last start, SI.
    position: f64,
    /// Measured velocity, SI.
    velocity: f64,
    v_ref: f64,
    /// The servo's integral term, N or N·m: the load it has learnt to hold.
    bias: f64,
    stalled: bool,
    done: bool,
    motor: MotorReading,
}

/// A robot's modules: what the world and the robot's [`SimBus`] share.
#[derive(Debug)]
pub(crate) struct RobotModule {
    pub(crate) spec: RobotSpec,
    params: [Option<f32>; Param::COUNT],
    resets: u32,
    axes: [AxisState; 2],
    bumpers: BumperMask,
    sonar: Vec<Option<f64>>,
    now: Instant,
    buttons: u32,
    leds: Vec<Color>,
    /// Dead-reckoned pose: x, y (m), heading (rad, unwrapped).
    odometry: [f64; 3],
    /// Encoder scale factors (1 + error) of translation and rotation.
    scale: [f64; 2],
    encoder_rng: SeededStream,
    sonar_rng: SeededStream,
    /// Ground truth at the last sample: x, y (m), unwrapped rotation since insertion (rad).
    last_truth: [f64; 3],
    /// The heading at insertion (rad), to which the unwrapped rotation is added.
    heading0: f64,
    /// |travel| and |turn| since the last draw of the encoders' random walks, and the time.
    walk_pending: [f64; 3],
}

/// Per-robot stream labels (the robot's body index is mixed in).
const ENCODER_STREAM: u64 = 0x0E4C_0000_0000_0000;
const SONAR_STREAM: u64 = 0x050A_0000_0000_0000;

fn lock(m: &Mutex<RobotModule>) -> MutexGuard<'_, RobotModule> {
    // A panic while holding the lock cannot leave the plain-data state half-updated in a way
    // that matters more than the panic itself; keep going.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl RobotModule {
    /// `truth` is the pose at insertion: x, y (m), heading (rad).
    pub(crate) fn new(
        spec: RobotSpec,
        seed: u64,
        index: usize,
        truth: [f64; 3],
        now: Instant,
    ) -> Self {
        let mut encoder_rng = SeededStream::derive(seed, ENCODER_STREAM ^ index as u64);
        let sonar_rng = SeededStream::derive(seed, SONAR_STREAM ^ index as u64);
        let sigma = spec.encoder_noise.scale_sigma;
        let scale = [
            1.0 + sigma * encoder_rng.gaussian(),
            1.0 + sigma * encoder_rng.gaussian(),
        ];
        Self {
            params: [None; Param::COUNT],
            resets: 0,
            axes: [AxisState::default(); 2],
            bumpers: BumperMask::NONE,
            sonar: vec![None; spec.sonar.units.len()],
            now,
            buttons: 0,
            leds: vec![Color::Off; spec.leds as usize],
            odometry: [0.0; 3],
            scale,
            encoder_rng,
            sonar_rng,
            last_truth: [truth[0], truth[1], 0.0],
            heading0: truth[2],
            walk_pending: [0.0; 3],
            spec,
        }
    }

    fn param_si(&self, axis: Axis, kind: ParamKind) -> f64 {
        let i = Param::new(axis, kind).index();
        let raw = self.params[i].unwrap_or(self.spec.power_on[i]) as f64;
        let raw = if raw.is_finite() { raw.abs() } else { 0.0 };
        match (axis, kind) {
            (Axis::Translation, ParamKind::Torque) => raw * self.spec.newtons_per_unit,
            (Axis::Rotation, ParamKind::Torque) => raw * self.spec.newton_metres_per_unit,
            (Axis::Translation, _) => raw * 1e-3,
            (Axis::Rotation, _) => raw.to_radians(),
        }
    }

    fn units_per_si(&self, axis: Axis) -> (f64, f64) {
        // (status units per SI unit, torque units per SI effort)
        match axis {
            Axis::Translation => (1e3, 1.0 / self.spec.newtons_per_unit),
            Axis::Rotation => (
                180.0 / core::f64::consts::PI,
                1.0 / self.spec.newton_metres_per_unit,
            ),
        }
    }

    /// One physics step of the wheels and servos. `heading` is (cos θ, sin θ); `vel` the body's
    /// (vx, vy, ω) now; `ext` an external force and torque acting on it; `contact` what the
    /// contacts added to (vx, vy, ω) in the last step (they add it again in this step's solve,
    /// after these impulses). Returns the velocity after the wheels' and motors' impulses.
    pub(crate) fn actuate(
        &mut self,
        heading: [f64; 2],
        vel: [f64; 3],
        ext: [f64; 3],
        contact: [f64; 3],
        dt: f64,
        g: f64,
    ) -> [f64; 3] {
        let (c, s) = (heading[0], heading[1]);
        let m = self.spec.mass;
        let inertia = self.spec.inertia;
        let vx = vel[0] + dt * ext[0] / m;
        let vy = vel[1] + dt * ext[1] / m;
        let w = vel[2] + dt * ext[2] / inertia;
        // Robot frame: along the heading and to its left.
        let v_along = c * vx + s * vy;
        let v_side = -s * vx + c * vy;
        // Sideways: the wheels hold up to their friction limit, against the motion and the
        // contacts' push together (the contacts add `contact_side` again in this step's solve,
        // after this impulse), as an object's floor friction is solved: a side load the grip
        // can hold leaves the robot still. (Against the motion alone, such a load crept the
        // robot sideways by F·dt/m a step.)
        let contact_side = -s * contact[0] + c * contact[1];
        let j_max = self.spec.wheel_grip * m * g * dt;
        let j_side = (-m * (v_side + contact_side)).clamp(-j_max, j_max);
        let v_side = v_side + j_side / m;
        let debounce = self.spec.stall_debounce;
        let mut out = [0.0; 2];
        for (i, axis) in Axis::ALL.into_iter().enumerate() {
            let speed = self.param_si(axis, ParamKind::Speed);
            let accel = self.param_si(axis, ParamKind::Accel);
            let limit = self.param_si(axis, ParamKind::Torque);
            let (v, inertia, scale) = match axis {
                Axis::Translation => (v_along, m, self.scale[0]),
                Axis::Rotation => (w, inertia, self.scale[1]),
            };
            // The servo regulates what its encoder measures.
            let measured = v * scale;
            let effort = servo(
                &mut self.axes[i],
                speed,
                accel,
                limit,
                measured,
                inertia,
                dt,
                debounce,
            );
            out[i] = v + dt * effort / inertia;
        }
        let (v_along, mut w) = (out[0], out[1]);
        // Turning: the treads' scrub is Coulomb friction up to `turn_scrub` against the motor's
        // torque and the contacts' together (the contacts add `contact[2]` again in this
        // step's solve, after these impulses), as an object's floor friction is solved: a
        // contact torque the scrub can hold leaves the heading still. (Against the spin before
        // the contacts only, such a torque crept the heading by τ·dt/I a step, unseen by the
        // servo.) A ring robot has no scrub and turns freely.
        let k_max = self.spec.turn_scrub * dt;
        if k_max > 0.0 {
            w += (-inertia * (w + contact[2])).clamp(-k_max, k_max) / inertia;
        }
        [c * v_along - s * v_side, s * v_along + c * v_side, w]
    }

    /// Samples the sensors after a physics step: encoders (from the true motion since the last
    /// sample), odometry, bumper switches, sonar readings, clock. `truth` is x, y (m) and the
    /// unwrapped rotation since insertion (rad).
    pub(crate) fn sense(
        &mut self,
        truth: [f64; 3],
        dt: f64,
        now: Instant,
        bumpers: BumperMask,
        sonar: &[(usize, Option<f64>)],
    ) {
        let [x0, y0, t0] = self.last_truth;
        let [x1, y1, t1] = truth;
        let mid = self.heading0 + 0.5 * (t0 + t1);
        let (sin_mid, cos_mid) = libm::sincos(mid);
        let ds = (x1 - x0) * cos_mid + (y1 - y0) * sin_mid;
        let dth = t1 - t0;
        let n = self.spec.encoder_noise;
        let mut ds_enc = ds * self.scale[0];
        let mut dth_enc = dth * self.scale[1];
        // The random walks, drawn once per `period` with the variance of the travel in it.
        let p = &mut self.walk_pending;
        p[0] += ds.abs();
        p[1] += dth.abs();
        p[2] += dt;
        if p[2] >= n.period - 0.5 * dt {
            let noisy = n.translation_walk != 0.0 || n.rotation_walk != 0.0 || n.drift_walk != 0.0;
            if noisy {
                let (g1, g2, g3) = (
                    self.encoder_rng.gaussian(),
                    self.encoder_rng.gaussian(),
                    self.encoder_rng.gaussian(),
                );
                ds_enc += n.translation_walk * libm::sqrt(p[0]) * g1;
                dth_enc +=
                    n.rotation_walk * libm::sqrt(p[1]) * g2 + n.drift_walk * libm::sqrt(p[0]) * g3;
            }
            *p = [0.0; 3];
        }
        self.last_truth = truth;
        let [ox, oy, oth] = self.odometry;
        let (sin_h, cos_h) = libm::sincos(oth + 0.5 * dth_enc);
        self.odometry = [ox + ds_enc * cos_h, oy + ds_enc * sin_h, oth + dth_enc];
        for (i, (d, v)) in [
            (ds_enc, ds / dt * self.scale[0]),
            (dth_enc, dth / dt * self.scale[1]),
        ]
        .into_iter()
        .enumerate()
        {
            let a = &mut self.axes[i];
            a.position += d;
            a.velocity = v;
            if let Mode::Distance(target) = a.mode {
                if (target - a.position) * target.signum() <= 0.0 {
                    a.done = true;
                    a.mode = Mode::Hold;
                    a.v_ref = 0.0;
                    a.bias = 0.0;
                }
            }
        }
        self.bumpers = bumpers;
        for &(i, r) in sonar {
            let noisy = r.map(|r| r * (1.0 + self.spec.sonar.noise * self.sonar_rng.gaussian()));
            if let Some(slot) = self.sonar.get_mut(i) {
                *slot = noisy;
            }
        }
        self.now = now;
    }

    /// Makes `truth` (x, y, unwrapped rotation) the encoders' reference after a teleport, the
    /// unwrapped rotation counting from `heading0`.
    pub(crate) fn reanchor(&mut self, truth: [f64; 3], heading0: f64) {
        self.last_truth = truth;
        self.heading0 = heading0;
    }

    /// The bumper switches as last sampled.
    pub(crate) fn bumpers(&self) -> BumperMask {
        self.bumpers
    }

    fn reset_module(&mut self) {
        self.params = [None; Param::COUNT];
        self.resets += 1;
        for a in &mut self.axes {
            a.mode = Mode::Hold;
            a.v_ref = 0.0;
            a.bias = 0.0;
        }
    }

    pub(crate) fn hash_into(&self, h: &mut impl FnMut(u64)) {
        for a in &self.axes {
            for x in [
                a.position,
                a.velocity,
                a.v_ref,
                a.bias,
                a.motor.effort,
                a.motor.saturated_for,
            ] {
                h(x.to_bits());
            }
            let (tag, arg) = match a.mode {
                Mode::Hold => (0, 0.0),
                Mode::Velocity(s) => (1, s),
                Mode::Distance(d) => (2, d),
                Mode::Compliant => (3, 0.0),
            };
            h(tag);
            h(arg.to_bits());
            h(u64::from(a.stalled) | u64::from(a.done) << 1);
        }
        for p in self.params {
            h(p.map_or(u64::MAX, |v| u64::from(v.to_bits())));
        }
        h(u64::from(self.resets));
        for x in self.scale.into_iter().chain(self.last_truth) {
            h(x.to_bits());
        }
        for r in &self.sonar {
            h(r.map_or(u64::MAX, f64::to_bits));
        }
        for c in &self.leds {
            h(*c as u64);
        }
        h(u64::from(self.buttons));
        for x in self.odometry {
            h(x.to_bits());
        }
        h(self.bumpers.0 as u64);
        h(self.encoder_rng.state());
        for x in self.walk_pending {
            h(x.to_bits());
        }
        h(self.sonar_rng.state());
    }
}

/// The `pusher` probe's rotational inertia, kg·m² (see [`RobotSpec::pusher`]).
const PROBE_INERTIA: f64 = 1.0;

/// Time constant of the servos' integral action, seconds.
pub const SERVO_INTEGRAL_TIME: f64 = 0.02;

/// One physics step of one axis's servo; returns the force (or torque) applied.
#[allow(clippy::too_many_arguments)] // one servo's inputs, kept as plain numbers
fn servo(
    a: &mut AxisState,
    speed: f64,
    accel: f64,
    limit: f64,
    v: f64,
    inertia: f64,
    dt: f64,
    debounce: f64,
) -> f64 {
    let target = match a.mode {
        Mode::Compliant => {
            a.v_ref = v;
            a.motor = MotorReading::default();
            return 0.0;
        }
        Mode::Hold => 0.0,
        Mode::Velocity(sign) => sign * speed,
        Mode::Distance(target) => {
            let remaining = target - a.position;
            let braking = libm::sqrt(2.0 * accel * remaining.abs());
            // The floor of one step's acceleration keeps the last micrometres from taking
            // forever; a speed of 0 still means no motion.
            remaining.signum() * speed.min(braking.max(accel * dt))
        }
    };
    // On the braking curve of a `'by` move, let the reference follow the curve: in discrete
    // steps the curve falls slightly faster than `accel·dt` per step (by (accel·dt)²/2v), and
    // clamping at exactly `accel·dt` would leave the robot ahead of it, arriving early with a
    // velocity step. Twice the acceleration is ample and is reached only in the last steps.
    let braking = matches!(a.mode, Mode::Distance(_))
        && target.abs() < a.v_ref.abs()
        && target * a.v_ref >= 0.0;
    // Anti-windup of the rate-limited reference: a reference that must pass through zero (a
    // stop, or a drive the other way) while something holds the robot back (the servo at its
    // limit, the robot moving the reference's way but slower) starts its ramp from the velocity
    // the robot actually has. Without this a robot stopped against a wall would go on pressing
    // it until the reference had ramped down from the old speed (`speed/accel`, 1.3 s at the
    // defaults) and a drive back would stall against the wall meanwhile. A robot pushed back
    // against its reference is overpowered, not held: it keeps resisting. A braking `'by` move
    // keeps its sign and is left alone: held, it stalls.
    let held = a.motor.saturated && v * a.v_ref >= 0.0 && v.abs() < a.v_ref.abs();
    if held && target * a.v_ref <= 0.0 {
        a.v_ref = v;
    }
    let max_dv = if braking {
        2.0 * accel * dt
    } else {
        accel * dt
    };
    a.v_ref += (target - a.v_ref).clamp(-max_dv, max_dv);
    // Proportional on the robot's own inertia (reach v_ref within the step), plus an integral
    // term with time constant SERVO_INTEGRAL_TIME for the load it pushes: without it a slow push
    // against a heavy object asks for only inertia·v/dt, neither moving it nor saturating (so it
    // would never stall either); with it the servo holds its speed under load and a load beyond
    // the limit saturates it.
    let error = a.v_ref - v;
    a.bias = (a.bias + inertia * error / SERVO_INTEGRAL_TIME).clamp(-limit, limit);
    let required = inertia * error / dt + a.bias;
    let effort = required.clamp(-limit, limit);
    let saturated = required.abs() > limit;
    let running = matches!(a.mode, Mode::Velocity(_) | Mode::Distance(_));
    let saturated_for = if saturated {
        a.motor.saturated_for + dt
    } else {
        0.0
    };
    a.motor = MotorReading {
        effort,
        effort_units: 0.0,
        saturated,
        saturated_for,
    };
    if running && saturated && saturated_for >= debounce - 0.5 * dt {
        // Footnote 7: the impediment detector fires and the module stops the motor.
        a.stalled = true;
        a.mode = Mode::Hold;
        a.v_ref = 0.0;
        a.bias = 0.0;
    }
    effort
}

/// A handle on one simulated robot's modules: implements every mobot-core bus trait, so
/// `mobot_core::Robot::new(bus)` runs a robot program on the simulated robot. Clones share the
/// same robot. Nothing on it can fail (`Error = Infallible`).
#[derive(Clone, Debug)]
pub struct SimBus {
    module: Arc<Mutex<RobotModule>>,
    body: BodyId,
}

impl SimBus {
    pub(crate) fn new(module: Arc<Mutex<RobotModule>>, body: BodyId) -> Self {
        Self { module, body }
    }

    /// The robot's body in the world (its ground truth is `world.pose(body)`).
    pub fn body(&self) -> BodyId {
        self.body
    }

    /// The robot's spec.
    pub fn spec(&self) -> RobotSpec {
        lock(&self.module).spec.clone()
    }

    /// Fault injection: the wheelbase processor resets (footnote 10). It forgets every
    /// parameter (it falls back to [`RobotSpec::power_on`]: for the presets, speeds of 0, so it
    /// will not move until the parameters are written again), both axes stop at once, and
    /// `reset_count` goes up.
    pub fn inject_module_reset(&self) {
        lock(&self.module).reset_module();
    }

    /// The value the module holds for `param` (`None` if never written or forgotten).
    pub fn param(&self, param: Param) -> Option<f32> {
        lock(&self.module).params[param.index()]
    }

    /// The researcher's finger: holds button `id` down (`true`) or releases it.
    pub fn set_button(&self, id: ButtonId, pressed: bool) {
        if id.0 < 32 {
            let mut m = lock(&self.module);
            if pressed {
                m.buttons |= 1 << id.0;
            } else {
                m.buttons &= !(1 << id.0);
            }
        }
    }

    /// The colour LED `id` shows (`Off` for an LED that does not exist).
    pub fn led(&self, id: LedId) -> Color {
        lock(&self.module)
            .leds
            .get(id.0 as usize)
            .copied()
            .unwrap_or(Color::Off)
    }

    /// What `axis`'s motor did in the last physics step.
    pub fn motor(&self, axis: Axis) -> MotorReading {
        let m = lock(&self.module);
        let mut r = m.axes[axis.index()].motor;
        r.effort_units = r.effort * m.units_per_si(axis).1;
        r
    }

    /// The encoder scale factors (1 + error) of translation and rotation drawn for this robot.
    pub fn encoder_scale(&self) -> [f64; 2] {
        lock(&self.module).scale
    }
}

impl ErrorType for SimBus {
    type Error = Infallible;
}

impl Wheelbase for SimBus {
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), Infallible> {
        lock(&self.module).params[param.index()] = Some(value);
        Ok(())
    }

    fn start(&mut self, axis: Axis, drive: Drive) -> Result<(), Infallible> {
        let mut m = lock(&self.module);
        let per_si = m.units_per_si(axis).0;
        let a = &mut m.axes[axis.index()];
        a.position = 0.0;
        a.stalled = false;
        a.done = false;
        a.motor.saturated_for = 0.0;
        a.mode = match drive {
            Drive::Velocity(Direction::Forward) => Mode::Velocity(1.0),
            Drive::Velocity(Direction::Reverse) => Mode::Velocity(-1.0),
            Drive::Distance(d) if d == 0.0 || !d.is_finite() => {
                a.done = true;
                Mode::Hold
            }
            Drive::Distance(d) => Mode::Distance(d as f64 / per_si),
            // Both axes can be left free (the synchro-drive's steering is back-drivable too).
            Drive::Compliant => Mode::Compliant,
        };
        Ok(())
    }

    fn stop(&mut self, axis: Axis) -> Result<(), Infallible> {
        lock(&self.module).axes[axis.index()].mode = Mode::Hold;
        Ok(())
    }

    fn status(&mut self, axis: Axis) -> Result<AxisStatus, Infallible> {
        let m = lock(&self.module);
        let per_si = m.units_per_si(axis).0;
        let a = &m.axes[axis.index()];
        Ok(AxisStatus {
            position: (a.position * per_si) as f32,
            velocity: (a.velocity * per_si) as f32,
            stalled: a.stalled,
            done: a.done,
        })
    }

    fn reset_count(&mut self) -> Result<u32, Infallible> {
        Ok(lock(&self.module).resets)
    }
}

impl BumperRing for SimBus {
    fn switch_count(&self) -> u8 {
        lock(&self.module).spec.switches.len() as u8
    }
    fn switch_bearing(&self, id: SwitchId) -> Degrees {
        let m = lock(&self.module);
        Degrees(
            m.spec
                .switches
                .get(id.0 as usize)
                .map_or(0.0, |s| s.bearing.to_degrees() as f32),
        )
    }
    fn bumper_shape(&self) -> BumperShape {
        // Switches that all push the same way sit on a line: a blade.
        let m = lock(&self.module);
        let d0 = m.spec.switches.first().map_or([1.0, 0.0], |s| s.direction);
        let parallel = m
            .spec
            .switches
            .iter()
            .all(|s| s.direction[0] * d0[0] + s.direction[1] * d0[1] > 0.9999);
        if parallel && m.spec.switches.len() > 1 {
            BumperShape::Blade
        } else {
            BumperShape::Ring
        }
    }
    fn read_bumpers(&mut self) -> Result<BumperMask, Infallible> {
        Ok(lock(&self.module).bumpers)
    }
}

impl SonarRing for SimBus {
    fn sonar_count(&self) -> u8 {
        lock(&self.module).spec.sonar.units.len() as u8
    }
    fn sonar_bearing(&self, id: SonarId) -> Degrees {
        let m = lock(&self.module);
        Degrees(
            m.spec
                .sonar
                .units
                .get(id.0 as usize)
                .map_or(0.0, |u| u.bearing.to_degrees() as f32),
        )
    }
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, Infallible> {
        let m = lock(&self.module);
        Ok(m.sonar
            .get(id.0 as usize)
            .copied()
            .flatten()
            .map(|r| Millimetres((r * 1e3) as f32)))
    }
}

impl Odometry for SimBus {
    fn odometry(&mut self) -> Result<CorePose, Infallible> {
        let [x, y, th] = lock(&self.module).odometry;
        Ok(CorePose {
            x: Millimetres((x * 1e3) as f32),
            y: Millimetres((y * 1e3) as f32),
            heading: Degrees(th.to_degrees() as f32),
        })
    }
}

impl Buttons for SimBus {
    fn button_count(&self) -> u8 {
        lock(&self.module).spec.buttons
    }
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, Infallible> {
        Ok(id.0 < 32 && lock(&self.module).buttons & (1 << id.0) != 0)
    }
}

impl Leds for SimBus {
    fn led_count(&self) -> u8 {
        lock(&self.module).spec.leds
    }
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), Infallible> {
        if let Some(led) = lock(&self.module).leds.get_mut(id.0 as usize) {
            *led = color;
        }
        Ok(())
    }
}

impl Clock for SimBus {
    fn now(&mut self) -> Result<Instant, Infallible> {
        Ok(lock(&self.module).now)
    }
}
