//! ASYNC-ONLINE's space: two or three robots of one model in contact anywhere on a couch's
//! body, every one running the protocol, asked for the first eighth of a turn.
//!
//! # Relocation
//!
//! "ASYNC-ONLINE is more supermodular than (push-track) since there are no constraints on where
//! this circuit can be relocated, so long as it is on the body of the object" (section 5.2.1).
//! Relocating it is starting the robots at other contacts: anywhere on the couch's perimeter
//! (1830 × 760 mm, six robot diameters long) at least a robot's half-width from a corner and two
//! diameters from each other, each heading within ±15° of its face's normal, its outline 2 mm
//! off; the couch at any heading; two robots (the protocol's team) or, with probability one
//! half, three (a replicated circuit joining, section 7); another model; another object
//! ([`SURFACE_RANGES`](crate::scene::SURFACE_RANGES)).
//!
//! # Specification, and why it is short
//!
//! The object turns the intended way by the intended amount in time: the couch turns at least
//! 45° clockwise within 120 simulated seconds (world truth; the run stops as soon as it has).
//! The report's runs turned couches through more than three revolutions, and mobot-circuits'
//! `tests/async_online.rs` measures that: minutes of simulation per run, too dear for hundreds of
//! samples. An eighth of a turn is where the protocol has already had to go through its hard part:
//! a first push-track from a random start, usually a spin or a graze, and the friction-cone sensor
//! where a robot starts on the wrong half of a face; 120 s is about four times the mean time to 45°
//! at the couch test's rate with the held heading (eight times with the face tracked, the default).
//! It takes 40 samples by default against the single-robot circuits' 100: with every sample
//! succeeding that is the interval [0.91, 1], already clear of push-track's, and a sample costs two
//! or three robots' simulation.
//!
//! # Measured
//!
//! `mobot supermodularity async-online` measures it; past figures are in
//! docs/notes/supermodularity-history.md. Where it has failed on the ring robots, three robots
//! turned the couch the wrong way. On CAMEL (`--model any`) it fails more often: its spins land
//! the blade's end on corners, and without sonar it must find the couch again by touch.

use mobot_circuits::{AsyncOnlineParams, async_online};
use mobot_core::MotionError;
use mobot_sim::{COUCH_SIZE, Pose, Shape};

use crate::model::Model;
use crate::scene::{self, Contact, Surface};
use crate::seed::Draw;
use crate::spaces::Trial;

/// Simulated seconds allowed.
pub const LIMIT: f64 = 120.0;
/// The intended amount, degrees clockwise.
pub const GOAL_DEG: f64 = 45.0;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 40;

/// The space in words.
pub const SPACE: &str = "a 1830 x 760 mm couch at any heading; 2 robots (3 with probability \
1/2) at contacts anywhere on its perimeter at least half a robot width from a corner and two \
diameters apart, each within 15 deg of its face normal, 2 mm off; object as every space (mass \
10-30 kg, floor mu_s 0.3-0.6, mu_c 0.1-0.9, centre of friction within a quarter side)";

/// The specification in words.
pub const SPEC: &str = "within 120 s the couch turns at least 45 deg clockwise (the \
protocol's sense; the run stops when it has)";

/// One sample's configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// The sample's seed.
    pub seed: u64,
    /// The robots' model.
    pub model: Model,
    /// The couch's mass and friction.
    pub surface: Surface,
    /// The couch's heading, radians.
    pub heading: f64,
    /// Where each robot starts, and its heading off its face's normal, radians.
    pub robots: Vec<(Contact, f64)>,
}

impl Config {
    /// Draws the configuration of the sample seeded `seed`.
    pub fn draw(seed: u64, model: Model) -> Self {
        let mut d = Draw::new(seed);
        let surface = Surface::draw(&mut d, COUCH_SIZE);
        let heading = d.uniform(-180.0, 180.0).to_radians();
        let n = if d.chance(0.5) { 3 } else { 2 };
        let robots = scene::draw_contacts(&mut d, COUCH_SIZE, model, n, &[])
            .into_iter()
            .map(|c| (c, d.uniform(-15.0, 15.0).to_radians()))
            .collect();
        Config {
            seed,
            model,
            surface,
            heading,
            robots,
        }
    }

    /// Runs the sample and judges it.
    pub fn run(&self) -> Trial {
        let couch_pose = Pose {
            x: 0.0,
            y: 0.0,
            theta: self.heading,
        };
        let (mut run, couch) =
            scene::world_with_object(self.seed, Shape::Couch, &self.surface, couch_pose);
        let faces = scene::faces(COUCH_SIZE);
        for (i, (c, approach)) in self.robots.iter().enumerate() {
            let standoff = self.model.reach_toward(*approach) + 0.002;
            let pose = scene::to_world(
                couch_pose,
                faces[c.face].robot_pose(c.along, standoff, *approach),
            );
            let id = scene::add_robot(&mut run, &format!("robot{i}"), self.model, pose);
            let params = AsyncOnlineParams {
                seed: self.seed.wrapping_mul(31).wrapping_add(i as u64),
                ..AsyncOnlineParams::default()
            };
            run.spawn(id, move |r| async move {
                // The protocol never ends by itself; the run stops it.
                let ended: Result<(), MotionError<core::convert::Infallible>> =
                    async_online(&r, &params).await.map(|never| match never {});
                ended
            })
            .expect("the robot exists");
        }
        let mut reached = None;
        while run.world().time() < LIMIT {
            run.tick().expect("the simulation runs");
            if scene::clockwise_deg(&run, couch) >= GOAL_DEG {
                reached = Some(run.world().time());
                break;
            }
        }
        let cw = scene::clockwise_deg(&run, couch);
        Trial {
            success: reached.is_some(),
            value: cw,
            detail: format!(
                "{} robots at {}, couch at {:+.0}°, {} kg μs {:.2} μc {:.2}: turned {:+.1}° clockwise {}",
                self.robots.len(),
                self.robots
                    .iter()
                    .map(|(c, a)| format!(
                        "face {} {:+.2} m {:+.0}°",
                        c.face,
                        c.along,
                        a.to_degrees()
                    ))
                    .collect::<Vec<_>>()
                    .join(", "),
                self.heading.to_degrees(),
                self.surface.mass.round(),
                self.surface.floor_friction,
                self.surface.surface_friction,
                cw,
                match reached {
                    Some(t) => format!("by {t:.1} s"),
                    None => format!("in {LIMIT} s"),
                },
            ),
        }
    }
}
