//! `(SPR)`'s space, the single pushing robot (align ∥ prim-push, equation (1)): align's space
//! (the robot anywhere in front of any face of a box, heading at it from up to 60° off its
//! normal), pushing 300 mm past the gap while its rotation servo keeps it square to the face.
//!
//! # Relocation
//!
//! "(SPR) is modular but not supermodular" (section 5.1, Figure 5): align's half adapts the
//! line of pushing to the face wherever the robot stands, but nothing in it moves the robot along
//! the face, so the torque it imparts is set by where it happens to stand. Relocating it is
//! what relocating align is (its parallel half is align's rotation servo, so its domain is
//! align's: see [`super::align`]; the configuration is drawn exactly as align's, sample for
//! sample), with a second robot pushing by SPR on another face with probability one half.
//!
//! # Specification
//!
//! As prim-push's, so that Figure 10's circuits are judged by one intent: after pushing 300 mm
//! beyond the gap (a stalled push is made again), within 20 simulated seconds, the box has turned
//! at least 1° clockwise (world truth), the sense push-track and ASYNC-ONLINE turn objects.
//!
//! # Measured
//!
//! `mobot supermodularity spr` measures it; past figures are in
//! docs/notes/supermodularity-history.md. It is prim-push's coin toss: squaring up to the face does
//! not choose the sign of the torque; where the robot stands does. A second robot pushing back
//! through the box keeps a sample pushing to the time limit (SPR makes a stalled push again), which
//! makes a sample dear.

use mobot_circuits::{AlignParams, PushParams, spr};

use crate::model::Model;
use crate::scene;
use crate::spaces::{Trial, align};

/// The box (align's).
pub const BOX: [f64; 2] = align::BOX;
/// Simulated seconds allowed.
pub const LIMIT: f64 = 20.0;
/// Push this far beyond the gap, mm.
pub const PUSH_MM: f64 = 300.0;
/// The smallest clockwise rotation that counts as a torque of the intended sign, degrees.
pub const TURN_DEG: f64 = 1.0;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 100;

/// The space in words.
pub const SPACE: &str = "align's space (a 600 x 1200 mm box; the robot in front of any face, \
aim uniform along it less half a robot width at each end, -60..60 deg off the normal, 20-400 mm \
off; with probability 1/2 a second robot pushing by SPR on another face; mass 10-30 kg, floor \
mu_s 0.3-0.6, mu_c 0.1-0.9, centre of friction within a quarter side)";

/// The specification in words.
pub const SPEC: &str = "after pushing 300 mm past the gap (align's rotation servo in parallel), \
within 20 s, the box has turned at least 1 deg clockwise: a torque of the intended sign";

/// One sample's configuration: align's placement, run as SPR.
#[derive(Clone, Debug, PartialEq)]
pub struct Config(pub align::Config);

impl Config {
    /// Draws the configuration of the sample seeded `seed` (align's draw).
    pub fn draw(seed: u64, model: Model) -> Self {
        Config(align::Config::draw(seed, model))
    }

    /// Runs the sample and judges it.
    pub fn run(&self) -> Trial {
        let c = &self.0;
        let (mut run, object) = scene::world_with_box(c.seed, BOX, &c.surface);
        let robot = scene::add_robot(&mut run, "robot", c.model, c.start());
        let travel = (c.place.gap * 1000.0 + PUSH_MM) as f32;
        let push = move |r: std::rc::Rc<mobot_core::Robot<mobot_sim::SimBus>>| async move {
            let (p, a) = (PushParams::default(), AlignParams::default());
            spr(&r, &p, &a, |s| (s.distance >= travel).then_some(())).await
        };
        let pushed = scene::spawn_keeping(&mut run, robot, push);
        let other = c
            .place
            .add_other(&mut run, BOX, c.model)
            .map(|other| scene::spawn_keeping(&mut run, other, push));
        // Until both pushes have gone their distance (SPR makes a stalled push again).
        scene::run_until(&mut run, LIMIT, |_| {
            pushed.get().is_some() && other.as_ref().is_none_or(|o| o.get().is_some())
        });
        let cw = scene::clockwise_deg(&run, object);
        Trial {
            success: cw >= TURN_DEG,
            value: cw,
            detail: format!(
                "{}, {} kg μs {:.2} μc {:.2}{}: {}, box turned {:+.1}° clockwise",
                c.place.describe(),
                c.surface.mass.round(),
                c.surface.floor_friction,
                c.surface.surface_friction,
                c.place.with_other(),
                if pushed.get().is_some() {
                    "pushed"
                } else {
                    "still pushing"
                },
                cw,
            ),
        }
    }
}
