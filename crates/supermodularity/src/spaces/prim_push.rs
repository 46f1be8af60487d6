//! `(prim-push)`'s space: the robot against any face of a box, anywhere along it, heading
//! roughly at it, pushing 300 mm along its held heading.
//!
//! # Relocation
//!
//! "(prim-push) is not a supermodular circuit, as its functionality (quantified by the applied
//! torque) depends on its spatial location. When relocated, (prim-push) does not impart the same
//! torque (see Figure 5)" (section 5.1.1). Relocating it is moving the pushing robot to another
//! face and another point along it, at another small angle to the face and distance from it;
//! another robot model and object ([`SURFACE_RANGES`](crate::scene::SURFACE_RANGES)); and, with
//! probability one half, a second robot of the same model pushing on another face ("the presence
//! of the second robot interferes with the action of the first robot", section 7).
//!
//! The ranges, and why: the contact point uniform along the face less the robot's half-width
//! at each end (the push must land on the face); the heading within ±20° of the face normal,
//! the circuit's own domain ("a force at a fixed direction with respect to the surface",
//! roughly along the normal: beyond the friction cone the robot slides, which is push-track's
//! business); the outline 2-150 mm from the face.
//!
//! # Specification
//!
//! The circuit is meant to impart a torque of one sign, the one it imparts at its original
//! location A of Figure 5. That sign is taken to be clockwise, the sense push-track (sliding
//! left) and ASYNC-ONLINE turn objects, so that all of Figure 10 is judged by one intent: after
//! the push (300 mm of travel beyond the gap, or a stall, within 20 s) the box has turned at
//! least 1° clockwise (world truth). A push through the centre of friction, which turns the box
//! by less than that either way, imparts no torque and fails.
//!
//! # Measured
//!
//! `mobot supermodularity prim-push` measures it; past figures are in
//! docs/notes/supermodularity-history.md. Most failures turn the box the wrong way, some of them
//! pushes that stalled against a second robot pushing from another face. Not supermodular: about a
//! coin toss, as Figure 5 says.

use mobot_circuits::{PushParams, prim_push};
use mobot_core::Outcome;
use mobot_sim::Pose;

use crate::model::Model;
use crate::scene::{self, Surface};
use crate::seed::Draw;
use crate::spaces::Trial;
use crate::spaces::placement::Placement;

/// The box: 600 mm along x, 1200 mm along y (as align's).
pub const BOX: [f64; 2] = [0.6, 1.2];
/// Simulated seconds allowed.
pub const LIMIT: f64 = 20.0;
/// Push this far beyond the gap, mm.
pub const PUSH_MM: f64 = 300.0;
/// The smallest clockwise rotation that counts as a torque of the intended sign, degrees.
pub const TURN_DEG: f64 = 1.0;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 100;

/// The space in words.
pub const SPACE: &str = "a 600 x 1200 mm box; the robot at any face, its contact uniform along \
the face less half a robot width at each end, heading within 20 deg of the face normal, its \
outline 2-150 mm from the face; with probability 1/2 a second robot pushing on another face; \
object as every space (mass 10-30 kg, floor mu_s 0.3-0.6, mu_c 0.1-0.9, centre of friction within a \
quarter side)";

/// The specification in words.
pub const SPEC: &str = "after pushing 300 mm past the gap (or stalling), within 20 s, the box \
has turned at least 1 deg clockwise: a torque of the intended sign (the sense push-track and \
ASYNC-ONLINE turn it)";

/// One sample's configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// The sample's seed.
    pub seed: u64,
    /// The robot model.
    pub model: Model,
    /// The box's mass and friction.
    pub surface: Surface,
    /// Where the robot (and a second one, if any) starts: its heading aimed at the point of
    /// contact.
    pub place: Placement,
}

impl Config {
    /// Draws the configuration of the sample seeded `seed`.
    pub fn draw(seed: u64, model: Model) -> Self {
        let mut d = Draw::new(seed);
        let surface = Surface::draw(&mut d, BOX);
        let place = Placement::draw(&mut d, BOX, model, 20.0, (0.002, 0.15));
        Config {
            seed,
            model,
            surface,
            place,
        }
    }

    /// The robot's starting pose (object frame = world frame).
    pub fn start(&self) -> Pose {
        self.place.start(BOX, self.model)
    }

    /// Runs the sample and judges it.
    pub fn run(&self) -> Trial {
        let (mut run, object) = scene::world_with_box(self.seed, BOX, &self.surface);
        let robot = scene::add_robot(&mut run, "robot", self.model, self.start());
        let travel = (self.place.gap * 1000.0 + PUSH_MM) as f32;
        let push = move |r: std::rc::Rc<mobot_core::Robot<mobot_sim::SimBus>>| async move {
            let out = prim_push(&r, &PushParams::default(), |s| {
                (s.distance >= travel).then_some(())
            })
            .await?;
            Ok(matches!(out, Outcome::Until(())))
        };
        let pushed = scene::spawn_keeping(&mut run, robot, push);
        if let Some(other) = self.place.add_other(&mut run, BOX, self.model) {
            scene::spawn_keeping(&mut run, other, push);
        }
        run.run_for(LIMIT).expect("the simulation runs");
        let cw = scene::clockwise_deg(&run, object);
        Trial {
            success: cw >= TURN_DEG,
            value: cw,
            detail: format!(
                "{}, {} kg μs {:.2} μc {:.2}{}: {}, box turned {:+.1}° clockwise",
                self.place.describe(),
                self.surface.mass.round(),
                self.surface.floor_friction,
                self.surface.surface_friction,
                self.place.with_other(),
                match pushed.get() {
                    Some(true) => "pushed",
                    Some(false) => "stalled",
                    None => "still pushing",
                },
                cw,
            ),
        }
    }
}
