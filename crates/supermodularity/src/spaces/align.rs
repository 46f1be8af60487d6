//! `(align)`'s space: the robot anywhere in front of any face of a box, heading at the face
//! from up to 60° off its normal.
//!
//! # Relocation
//!
//! "(align) adapts to the surface normal to determine the heading of the robot no matter where
//! the robot is located" (section 5.1.1). Relocating it is putting the robot somewhere else in
//! front of the object: another face (the box is 600 × 1200 mm, so a short or a long face), another
//! point along it, another distance and approach angle, another robot model, another object
//! (mass and friction, [`SURFACE_RANGES`](crate::scene::SURFACE_RANGES)), and, with probability
//! one half, a second robot of the same model aligning on another face at the same time.
//!
//! The ranges, and why: the point where the robot's heading meets the face (the *aim*) is
//! uniform over the face less the robot's half-width at each end, and the approach angle uniform
//! in ±60°: align's precondition is a face straight ahead, and the report's robots find it with
//! a forward guarded move, so a heading that misses the face altogether is outside the circuit's
//! domain, not a relocation of it. The robot's outline starts 20-400 mm from the face.
//!
//! # Specification
//!
//! Within 60 simulated seconds align ends square, and the robot's heading (world truth) is
//! within the model's bound atan(δ/w) (about 3°, [`Model::align_bound`]) of the normal of the
//! face it ends at, with the robot touching the box (its centre no further from the box than its
//! front reach plus 30 mm).
//!
//! # Measured
//!
//! `mobot supermodularity align` measures it; past figures are in
//! docs/notes/supermodularity-history.md. An earlier run's one failure was a robot near a corner of
//! a long face, far off the normal, with a second robot on the box: align *reported* square after
//! four reacquires but stood well off the face (world truth), which is why the specification does
//! not trust the circuit's own word.

use mobot_circuits::{AlignParams, Aligned, Rng, align};
use mobot_sim::Pose;

use crate::model::Model;
use crate::scene::{self, Surface};
use crate::seed::Draw;
use crate::spaces::Trial;
use crate::spaces::placement::Placement;

/// The box: 600 mm along x, 1200 mm along y.
pub const BOX: [f64; 2] = [0.6, 1.2];
/// Simulated seconds allowed.
pub const LIMIT: f64 = 60.0;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 100;

/// The space in words.
pub const SPACE: &str = "a 600 x 1200 mm box; the robot in front of any face (aim point uniform \
along the face less half a robot width at each end), heading at it from -60..60 deg off its normal, \
its outline 20-400 mm from the face; with probability 1/2 a second robot aligning on another face; \
object as every space (mass 10-30 kg, floor mu_s 0.3-0.6, mu_c 0.1-0.9, centre of friction within a \
quarter side)";

/// The specification in words.
pub const SPEC: &str = "within 60 s align ends square, the robot touching the box with its \
heading within the model's atan(delta/w) bound (about 3 deg) of the face normal";

/// One sample's configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// The sample's seed (world and circuits are seeded from it).
    pub seed: u64,
    /// The robot model.
    pub model: Model,
    /// The box's mass and friction.
    pub surface: Surface,
    /// Where the robot (and a second one, if any) starts.
    pub place: Placement,
}

impl Config {
    /// Draws the configuration of the sample seeded `seed`.
    pub fn draw(seed: u64, model: Model) -> Self {
        let mut d = Draw::new(seed);
        let surface = Surface::draw(&mut d, BOX);
        let place = Placement::draw(&mut d, BOX, model, 60.0, (0.02, 0.40));
        Config {
            seed,
            model,
            surface,
            place,
        }
    }

    /// The robot's starting pose (object frame = world frame: the box starts at the origin).
    pub fn start(&self) -> Pose {
        self.place.start(BOX, self.model)
    }

    /// Runs the sample and judges it.
    pub fn run(&self) -> Trial {
        let (mut run, object) = scene::world_with_box(self.seed, BOX, &self.surface);
        let robot = scene::add_robot(&mut run, "robot", self.model, self.start());
        let seed = self.seed;
        let outcome = scene::spawn_keeping(&mut run, robot, move |r| async move {
            align(&r, &AlignParams::default(), &mut Rng::new(seed ^ 0xA11E)).await
        });
        if let Some(other) = self.place.add_other(&mut run, BOX, self.model) {
            scene::spawn_keeping(&mut run, other, move |r| async move {
                align(&r, &AlignParams::default(), &mut Rng::new(seed ^ 0x07E4)).await
            });
        }
        run.run_for(LIMIT).expect("the simulation runs");
        let at = scene::robot_in_object(&run, robot, object);
        let off = scene::off_square(at).to_degrees();
        let touching = scene::outside_rectangle(BOX, at) <= self.model.reach_toward(0.0) + 0.03;
        let square = matches!(outcome.get(), Some(Aligned::Square { .. }));
        let bound = self.model.align_bound().to_degrees();
        Trial {
            success: square && touching && off.abs() <= bound,
            value: off.abs(),
            detail: format!(
                "{}, {} kg μs {:.2} μc {:.2}{}: {:?}, final {:+.2}° (bound {:.2}°){}",
                self.place.describe(),
                self.surface.mass.round(),
                self.surface.floor_friction,
                self.surface.surface_friction,
                self.place.with_other(),
                outcome.get(),
                off,
                bound,
                if touching { "" } else { ", not touching" },
            ),
        }
    }
}
