//! The robot models: TOMMY and LILY (synchro-drive discs with a ring of bumper switches and
//! sonar), CAMEL (a treaded skid-steer with a flat blade) and the `pusher` probe. The report
//! gives almost no numbers; each preset's docs list its assumptions.

use super::spec::{
    ALIGN_TOLERANCE, Chassis, EncoderNoise, POWER_ON, RING_SWITCHES, RobotSpec, SonarSpec,
    TOMMY_MASS, blade_of_switches, ring_of_switches, ring_travel_for_align,
};
use crate::shapes::ROBOT_DIAMETER;

/// The `pusher` probe's rotational inertia, kg·m² (see [`RobotSpec::pusher`]).
const PROBE_INERTIA: f64 = 1.0;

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
}
