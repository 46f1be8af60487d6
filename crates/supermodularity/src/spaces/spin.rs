//! `(spin)`'s space: the robot at a corner of a box, just where a push-track sliding along a face
//! loses it, heading off the normal toward that end, spinning round the corner.
//!
//! # Relocation
//!
//! "When the end of the face is reached, the robot may turn around to reacquire contact"
//! (section 5.2, Figure 6b). Spin starts where a push-track's contact broke at an end of a face;
//! relocating it is starting it at another such place: another face of align's 600 × 1200 mm box
//! (so a corner between a short and a long face, either way round), either end, heading 25-45°
//! off the normal toward the end (push-track's 35° ± the turn of the face as it slid off), and
//! the robot where its contact breaks: a disc pushing at an angle ψ off the normal rolls round
//! the corner until the line from the corner to its centre is ψ above the face (it then moves
//! tangentially and no longer presses), and the break is seen a few ticks later. So the robot's
//! outline is 0-20 mm from the corner, in the direction 15-65° above the face's line beyond its
//! end (90° would be straight out from the end, 0° alongside the next face); another model;
//! another object ([`SURFACE_RANGES`](crate::scene::SURFACE_RANGES)); and with probability one
//! half a second robot of the same model standing square in contact elsewhere on the perimeter.
//!
//! # Specification
//!
//! Within 30 simulated seconds spin reports that it reacquired contact, and the robot is
//! touching the next face round the corner (world truth, object frame): its centre no further
//! from that face than its largest reach plus 30 mm and opposite the face itself, at least 10 mm
//! from its ends (a robot that met the corner it spun round has not reacquired the face).
//!
//! # Measured
//!
//! `mobot supermodularity spin` measures it; past figures and what failed are in
//! docs/notes/supermodularity-history.md. The failures sit at one edge of the space, the robot
//! starting nearly straight out from the end: spin's fixed 180 mm run-on and 125° turn, made for a
//! robot that has rolled round the corner, bring it back onto the corner or the face it left.

use mobot_circuits::{Slide, SpinParams, spin};
use mobot_sim::Pose;

use crate::model::Model;
use crate::scene::{self, Contact, Surface};
use crate::seed::Draw;
use crate::spaces::Trial;
use crate::spaces::graze::sign;

/// The box (align's).
pub const BOX: [f64; 2] = [0.6, 1.2];
/// Simulated seconds allowed.
pub const LIMIT: f64 = 30.0;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 100;

/// The space in words.
pub const SPACE: &str = "a 600 x 1200 mm box; the robot at either end of any face, heading 25-45 \
deg off the normal toward that end, its outline 0-20 mm from the corner in the direction 15-65 deg \
above the face's line beyond the end (where a push-track's contact breaks); with probability 1/2 a \
second robot \
standing square in contact elsewhere; object as every space (mass 10-30 kg, floor mu_s 0.3-0.6, \
mu_c 0.1-0.9, centre of friction within a quarter side)";

/// The specification in words.
pub const SPEC: &str = "within 30 s spin reports contact reacquired and the robot touches the \
next face round the corner, at least 10 mm from its ends";

/// One sample's configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// The sample's seed.
    pub seed: u64,
    /// The robot model.
    pub model: Model,
    /// The box's mass and friction.
    pub surface: Surface,
    /// Which face it slid along (see [`scene`]).
    pub face: usize,
    /// Which end it slid off.
    pub slide: Slide,
    /// The direction from the corner to its centre above the face's line beyond the end,
    /// radians.
    pub round: f64,
    /// Clearance between its outline and the corner, metres.
    pub gap: f64,
    /// Its heading off the normal toward that end, degrees.
    pub from_normal: f64,
    /// A second robot standing in contact, if any.
    pub other: Option<Contact>,
}

impl Config {
    /// Draws the configuration of the sample seeded `seed`.
    pub fn draw(seed: u64, model: Model) -> Self {
        let mut d = Draw::new(seed);
        let surface = Surface::draw(&mut d, BOX);
        let face = d.below(4) as usize;
        let slide = if d.chance(0.5) {
            Slide::Left
        } else {
            Slide::Right
        };
        let round = d.uniform(15.0, 65.0).to_radians();
        let gap = d.uniform(0.0, 0.02);
        let from_normal = d.uniform(25.0, 45.0);
        let mut c = Config {
            seed,
            model,
            surface,
            face,
            slide,
            round,
            gap,
            from_normal,
            other: None,
        };
        if d.chance(0.5) {
            let p = c.start();
            c.other = scene::draw_contacts(&mut d, BOX, model, 1, &[[p.x, p.y]])
                .into_iter()
                .next();
        }
        c
    }

    /// The next face round the corner it slid off: counter-clockwise faces are numbered
    /// counter-clockwise, and sliding left along a face goes clockwise round the box.
    pub fn next_face(&self) -> usize {
        match self.slide {
            Slide::Left => (self.face + 3) % 4,
            Slide::Right => (self.face + 1) % 4,
        }
    }

    /// The robot's starting pose (object frame = world frame).
    pub fn start(&self) -> Pose {
        let s = sign(self.slide);
        let approach = s * self.from_normal.to_radians();
        let face = scene::faces(BOX)[self.face];
        let from_corner = self.model.reach_toward(approach) + self.gap;
        let (out, past) = self.round.sin_cos();
        face.robot_pose(
            s * (face.half + from_corner * past),
            from_corner * out,
            approach,
        )
    }

    /// Runs the sample and judges it.
    pub fn run(&self) -> Trial {
        let (mut run, object) = scene::world_with_box(self.seed, BOX, &self.surface);
        let robot = scene::add_robot(&mut run, "robot", self.model, self.start());
        if let Some(c) = self.other {
            scene::add_at_contact(&mut run, "other", BOX, self.model, c);
        }
        let slide = self.slide;
        let spun = scene::spawn_keeping(&mut run, robot, move |r| async move {
            spin(&r, slide, &SpinParams::default()).await
        });
        scene::run_until(&mut run, LIMIT, |_| spun.get().is_some());
        let at = scene::robot_in_object(&run, robot, object);
        let next = scene::faces(BOX)[self.next_face()];
        let (along, out) = next.locate(at);
        // Opposite the face itself, not its corners (the spun-round one, or the far one).
        let on_face = along.abs() <= next.half - 0.01;
        let reach = self.model.reach_toward(std::f64::consts::FRAC_PI_4) + 0.03;
        let touching = on_face && (0.0..=reach).contains(&out);
        let face = scene::nearest_face(BOX, at);
        Trial {
            success: spun.get() == Some(true) && touching,
            value: out * 1000.0,
            detail: format!(
                "face {} end {:?}, {:.0} mm from the corner at {:.0}°, {:.0}° off, {} kg μs {:.2} \
                 μc {:.2}{}: {:?}, nearest face {} (next {}), {:+.0} mm along it, {:.0} mm off",
                self.face,
                self.slide,
                self.gap * 1000.0,
                self.round.to_degrees(),
                self.from_normal,
                self.surface.mass.round(),
                self.surface.floor_friction,
                self.surface.surface_friction,
                if self.other.is_some() {
                    ", with another"
                } else {
                    ""
                },
                spun.get(),
                face,
                self.next_face(),
                along * 1000.0,
                out * 1000.0,
            ),
        }
    }
}
