//! Protocol 2Mθ's space: two robots square against the long rear face of the 2Mθ experiment's
//! box, anywhere on either half of it, the box's centre of friction anywhere within a fifth of
//! the face from its middle, pushing it 3 m straight.
//!
//! # Relocation
//!
//! 2Mθ (section 5.1, Figure 12) keeps a box from turning while two robots push it, each stepping
//! along the face, away from the leading side, when the angle it senses on its bumpers changes.
//! Its precondition is the experiment's (crates/circuits/tests/two_m_theta.rs, whose scene this
//! is): a 1200 × 600 mm, 20 kg box on μ_s = 0.5 (98 N of floor friction) and two robots each
//! force-limited at 70 N, so neither moves it alone and the pair can. Relocating it is moving
//! what that leaves free: each robot anywhere on its half of the face (its centre 150 mm from the
//! middle to half a robot width from the end: the experiment starts them at ±300 mm), its
//! heading within ±3° of the normal (align's bound: the robots arrive square by align) and its
//! outline 0.5-2 mm off (in contact, both front switches closed, as Figure 12 starts); the
//! centre of friction offset
//! sideways up to ±240 mm (a fifth of the face: the experiment's range; by moment balance the
//! pair holds the box straight without stepping only within about ±130 mm) and up to a quarter of
//! the depth fore and aft; the object–robot friction μ_c 0.1-0.9; another model.
//!
//! The communicating variant of footnote 2 (see [`super::two_m_communicating`]) is measured on
//! this same space, sample for sample.
//!
//! # Specification
//!
//! Issue 4's bound on the experiment: within 110 simulated seconds the box travels 3 m along
//! the push, its heading changes by at most 5° and its centre drifts sideways by at most 150 mm
//! (world truth; the run stops when it has gone 3 m, or once the box has turned more than 60°).
//!
//! # Measured
//!
//! `mobot supermodularity two-m-theta` measures it; past figures, and what an earlier draw of the
//! space gave, are in docs/notes/supermodularity-history.md. Failures turn the box away (the steps
//! along the face did not stop the turn), fall short of 3 m in time (the pair jammed), or go the
//! 3 m turned past the bound. Here the robots stand anywhere on their halves (their spacing
//! varies) with headings within ±3°, so the pair's window and one step's reach vary with them, and
//! the protocol's fixed step does not fit every draw. 2Mθ is not near complete here, and is not
//! fixed in this crate: the figures are for the circuits' owners (issue 4).

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{
    PushParams, Shift, TwoMCommunicatingParams, TwoMThetaParams, two_m_communicating, two_m_theta,
};

use crate::model::Model;
use crate::resources::MemoryLink;
use crate::scene::{self, Surface};
use crate::seed::Draw;
use crate::spaces::Trial;

/// The box: 600 mm along x (the push), 1200 mm along y (the face).
pub const BOX: [f64; 2] = [0.6, 1.2];
/// The face pushed on: the rear one, at x = −300 mm (face 0 of [`scene`]).
pub const FACE: usize = 0;
/// How far the box must go, metres.
pub const TRAVEL: f64 = 3.0;
/// The largest heading change allowed, degrees.
pub const MAX_HEADING_DEG: f64 = 5.0;
/// The largest sideways drift allowed, metres.
pub const MAX_DRIFT: f64 = 0.15;
/// Simulated seconds allowed.
pub const LIMIT: f64 = 110.0;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 40;

/// The space in words.
pub const SPACE: &str = "the 2M-theta experiment's 1200 x 600 mm, 20 kg box on mu_s 0.5 (98 N), \
two robots force-limited at 70 N square against its long rear face, one on each half (centre \
150 mm from the middle to half a robot width from the end), each within 3 deg of the normal and \
0.5-2 mm off; centre of friction up to 240 mm sideways and a quarter of the depth fore and aft; \
mu_c 0.1-0.9";

/// The specification in words.
pub const SPEC: &str = "within 110 s the box travels 3 m with its heading changed by at most 5 \
deg and its centre drifted sideways by at most 150 mm";

/// How the two robots coordinate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Team {
    /// Protocol 2Mθ: each reads θ on its own bumpers; nothing is sent.
    Theta,
    /// Footnote 2: the robots exchange how far each has advanced.
    Communicating,
}

/// One sample's configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Config {
    /// The sample's seed.
    pub seed: u64,
    /// The robot model.
    pub model: Model,
    /// The box: the experiment's mass and floor friction, drawn μ_c and centre of friction.
    pub surface: Surface,
    /// Each robot's offset along the face (metres, + toward the robots' left), heading off the
    /// normal (radians) and gap (metres): the left one first.
    pub robots: [(f64, f64, f64); 2],
}

/// Each robot's push: force-limited at 70 N (the experiment's), so neither moves the box alone.
pub fn push_params() -> PushParams {
    PushParams {
        vel: 80.0,
        accel: 100.0,
        torque: 70.0,
    }
}

impl Config {
    /// Draws the configuration of the sample seeded `seed`.
    pub fn draw(seed: u64, model: Model) -> Self {
        let mut d = Draw::new(seed);
        let surface = Surface {
            mass: 20.0,
            floor_friction: 0.5,
            surface_friction: d.uniform(0.1, 0.9),
            cof_offset: [
                d.uniform(-0.25, 0.25) * BOX[0],
                d.uniform(-0.2, 0.2) * BOX[1],
            ],
        };
        let far = BOX[1] / 2.0 - model.reach_toward(std::f64::consts::FRAC_PI_2);
        let mut robot = |side: f64| {
            (
                side * d.uniform(0.15, far),
                d.uniform(-3.0, 3.0).to_radians(),
                d.uniform(0.0005, 0.002),
            )
        };
        let robots = [robot(1.0), robot(-1.0)];
        Config {
            seed,
            model,
            surface,
            robots,
        }
    }

    /// Runs the sample with `team` coordinating and judges it.
    pub fn run(&self, team: Team) -> Trial {
        let (mut run, object) = scene::world_with_box(self.seed, BOX, &self.surface);
        let face = scene::faces(BOX)[FACE];
        let mut add = |name, (along, approach, gap): (f64, f64, f64)| {
            let standoff = self.model.reach_toward(approach) + gap;
            let pose = face.robot_pose(along, standoff, approach);
            scene::add_robot(&mut run, name, self.model, pose)
        };
        let ids = [add("left", self.robots[0]), add("right", self.robots[1])];
        let shifts = Rc::new(Cell::new(0u32));
        let base = TwoMThetaParams {
            push: push_params(),
            ..TwoMThetaParams::default()
        };
        let mut bits = Vec::new();
        let (a, b) = MemoryLink::pair(64);
        let places = [(Shift::Left, a), (Shift::Right, b)];
        for (i, (id, (place, mut link))) in ids.into_iter().zip(places).enumerate() {
            let count = shifts.clone();
            let on_shift = move |_| count.set(count.get() + 1);
            match team {
                Team::Theta => {
                    let p = TwoMThetaParams {
                        seed: mobot_sim::programs::robot_seed(self.seed, i),
                        ..base
                    };
                    run.spawn(id, move |r| async move {
                        scene::for_ever(two_m_theta(&r, &p, on_shift)).await
                    })
                }
                Team::Communicating => {
                    bits.push(link.counter());
                    let p = TwoMCommunicatingParams {
                        base,
                        ..TwoMCommunicatingParams::default()
                    };
                    run.spawn(id, move |r| async move {
                        scene::for_ever(two_m_communicating(&r, &mut link, place, &p, on_shift))
                            .await
                    })
                }
            }
            .expect("the robot exists");
        }
        scene::run_until(&mut run, LIMIT, |run| {
            let w = run.world();
            let pose = w.pose(object).expect("the object exists");
            pose.x >= TRAVEL
                || w.turned(object).expect("the object exists").abs() > 60f64.to_radians()
        });
        let w = run.world();
        let pose = w.pose(object).expect("the object exists");
        let heading = w.turned(object).expect("the object exists").to_degrees();
        let sent: u64 = bits.iter().map(|c| c.bits()).sum();
        Trial {
            success: pose.x >= TRAVEL
                && heading.abs() <= MAX_HEADING_DEG
                && pose.y.abs() <= MAX_DRIFT,
            value: heading,
            detail: format!(
                "robots at {:+.3} m {:+.1}° and {:+.3} m {:+.1}°, cof ({:+.0}, {:+.0}) mm, μc \
                 {:.2}: {:.2} m in {:.1} s, heading {:+.2}°, drift {:+.0} mm, {} steps, {} bits",
                self.robots[0].0,
                self.robots[0].1.to_degrees(),
                self.robots[1].0,
                self.robots[1].1.to_degrees(),
                self.surface.cof_offset[0] * 1000.0,
                self.surface.cof_offset[1] * 1000.0,
                self.surface.surface_friction,
                pose.x,
                w.time(),
                heading,
                pose.y * 1000.0,
                shifts.get(),
                sent,
            ),
        }
    }
}
