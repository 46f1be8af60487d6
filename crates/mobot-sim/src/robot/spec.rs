//! What makes one simulated robot: [`RobotSpec`] and its parts (chassis, bumper switches, sonar
//! ring, encoder errors), and checking that a spec is physical.
//!
//! **Torque units** (Figure 14's "obscure units", default 180): per model,
//! [`RobotSpec::newtons_per_unit`] and [`RobotSpec::newton_metres_per_unit`]. For TOMMY,
//! translation 1 unit = 1 N at the wheels and rotation 1 unit = the torque of 1 N at the rim
//! (0.1525 N·m); see [`RobotSpec::tommy`] for why, and [`RobotSpec::camel`] for CAMEL's.

use mobot_core::bus::Param;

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
