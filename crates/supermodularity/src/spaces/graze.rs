//! `(graze)`'s space: the robot in contact anywhere along any face of a long box, heading off
//! the normal toward one end as a push-track leaves it when it stalls, grazing toward that end.
//!
//! # Relocation
//!
//! "When an impediment is encountered, the robot executes a guarded move near-parallel to, but
//! towards the face of the object [...] graze terminates in (I) reacquiring the object at a
//! contact with a longer moment arm, or (II) missing altogether" (section 5.2). Graze starts where
//! a push-track stalled; relocating it is starting it at another such place: another face of a
//! 600 × 2000 mm box (the graze experiment's, crates/circuits/tests/graze.rs, so that a face has
//! room for a graze step of 633 mm and some do not), another point along it (uniform, less half
//! a robot width at each end), either end to slide toward, the heading 20-45° off the normal
//! toward it (push-track's 35° ± the turn of the face while it stalled), the outline 2 mm off;
//! another model (CAMEL has no sonar: it detects the end by distance alone); another object
//! ([`SURFACE_RANGES`](crate::scene::SURFACE_RANGES)); and with probability one half a second
//! robot of the same model standing square in contact elsewhere on the perimeter, where it may be
//! in the way.
//!
//! # Specification
//!
//! Within 30 simulated seconds graze ends, and what it reports is true of the world: either
//! (I) it reports recontact and the robot is touching the box (its centre no further from it than
//! its largest reach plus 30 mm) on the same face, at least 100 mm further along toward the end it
//! slid to; or (II) it reports passing the end and the robot's centre is past that end of the
//! face (world truth in the object's frame, at the end of the run).
//!
//! # Measured
//!
//! `mobot supermodularity graze` measures it; past figures are in
//! docs/notes/supermodularity-history.md. The failures mostly have the second robot on the box:
//! standing on the same face ahead, it closes the graze's switches (a "recontact" on a robot), or
//! its echo ends the sonar's corner detector early (a pass-the-end report short of the end); a
//! recontact at the far corner itself, nearer the next face than its own, fails too.

use mobot_circuits::{GrazeParams, Grazed, Slide, graze};
use mobot_sim::Pose;

use crate::model::Model;
use crate::scene::{self, Contact, Surface};
use crate::seed::Draw;
use crate::spaces::Trial;

/// The box: 600 mm along x, 2000 mm along y (the graze experiment's).
pub const BOX: [f64; 2] = [0.6, 2.0];
/// Simulated seconds allowed.
pub const LIMIT: f64 = 30.0;
/// How much further along a recontact must be, metres.
pub const FURTHER: f64 = 0.1;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 100;

/// The space in words.
pub const SPACE: &str = "a 600 x 2000 mm box; the robot in contact (2 mm off) on any face, \
uniform along it less half a robot width at each end, heading 20-45 deg off the normal toward \
either end (a stalled push-track's pose), grazing toward that end; with probability 1/2 a second \
robot standing square in contact elsewhere; object as every space (mass 10-30 kg, floor mu_s \
0.3-0.6, mu_c 0.1-0.9, centre of friction within a quarter side)";

/// The specification in words.
pub const SPEC: &str = "within 30 s graze ends and is right: a recontact touches the same face \
at least 100 mm further toward the end it slid to, or a pass-the-end report has the robot's \
centre past that end";

/// One sample's configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// The sample's seed.
    pub seed: u64,
    /// The robot model.
    pub model: Model,
    /// The box's mass and friction.
    pub surface: Surface,
    /// Which face (see [`scene`]).
    pub face: usize,
    /// Where the robot stands along it, metres to its left of the middle.
    pub along: f64,
    /// Which end it slid toward and grazes to.
    pub slide: Slide,
    /// Its heading off the normal toward that end, degrees.
    pub from_normal: f64,
    /// A second robot standing in contact, if any.
    pub other: Option<Contact>,
}

/// +1 for sliding to the robot's left (along grows), −1 to its right.
pub fn sign(slide: Slide) -> f64 {
    match slide {
        Slide::Left => 1.0,
        Slide::Right => -1.0,
    }
}

impl Config {
    /// Draws the configuration of the sample seeded `seed`.
    pub fn draw(seed: u64, model: Model) -> Self {
        let mut d = Draw::new(seed);
        let surface = Surface::draw(&mut d, BOX);
        let face = d.below(4) as usize;
        let half = scene::faces(BOX)[face].half;
        let margin = model.reach_toward(std::f64::consts::FRAC_PI_2);
        let along = d.uniform(-(half - margin), half - margin);
        let slide = if d.chance(0.5) {
            Slide::Left
        } else {
            Slide::Right
        };
        let from_normal = d.uniform(20.0, 45.0);
        let mut c = Config {
            seed,
            model,
            surface,
            face,
            along,
            slide,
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

    /// The robot's starting pose (object frame = world frame).
    pub fn start(&self) -> Pose {
        let approach = sign(self.slide) * self.from_normal.to_radians();
        let standoff = self.model.reach_toward(approach) + 0.002;
        scene::faces(BOX)[self.face].robot_pose(self.along, standoff, approach)
    }

    /// Runs the sample and judges it.
    pub fn run(&self) -> Trial {
        let (mut run, object) = scene::world_with_box(self.seed, BOX, &self.surface);
        let robot = scene::add_robot(&mut run, "robot", self.model, self.start());
        if let Some(c) = self.other {
            scene::add_at_contact(&mut run, "other", BOX, self.model, c);
        }
        let (slide, from_normal) = (self.slide, self.from_normal as f32);
        let grazed = scene::spawn_keeping(&mut run, robot, move |r| async move {
            graze(&r, slide, from_normal, &GrazeParams::default()).await
        });
        scene::run_until(&mut run, LIMIT, |_| grazed.get().is_some());
        let face = scene::faces(BOX)[self.face];
        let at = scene::robot_in_object(&run, robot, object);
        let (along, _) = face.locate(at);
        let s = sign(self.slide);
        let moved = s * (along - self.along);
        let touching = scene::outside_rectangle(BOX, at)
            <= self.model.reach_toward(std::f64::consts::FRAC_PI_4) + 0.03;
        let same_face = scene::nearest_face(BOX, at) == self.face;
        let past_end = s * along > face.half;
        let success = match grazed.get() {
            Some(Grazed::Recontact) => touching && same_face && moved >= FURTHER,
            Some(Grazed::PassedEnd) => past_end,
            None => false,
        };
        Trial {
            success,
            value: moved * 1000.0,
            detail: format!(
                "face {} at {:+.3} m sliding {:?} {:.0}° off, {} kg μs {:.2} μc {:.2}{}: {:?}, \
                 moved {:+.0} mm along (centre {:+.3} m of ±{:.1}){}{}",
                self.face,
                self.along,
                self.slide,
                self.from_normal,
                self.surface.mass.round(),
                self.surface.floor_friction,
                self.surface.surface_friction,
                if self.other.is_some() {
                    ", with another"
                } else {
                    ""
                },
                grazed.get(),
                moved * 1000.0,
                along,
                face.half,
                if touching { ", touching" } else { "" },
                if same_face { "" } else { ", at another face" },
            ),
        }
    }
}
