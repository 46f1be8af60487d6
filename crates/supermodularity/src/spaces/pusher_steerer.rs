//! Protocol Pusher/Steerer's space: a box between two robots, the Steerer on its leading face
//! knowing an arc for its own centre, the Pusher placed anywhere near the middle of the trailing
//! face, with no path; the box of any of a range of sizes, masses and frictions.
//!
//! # Relocation
//!
//! Section 5.3 and Figure 11: the Pusher (align ∥ prim-push, no path) pushes, the compliant
//! Steerer turns its wheels along its path, and "the pair recovers from a poor initial placement"
//! of the Pusher. The scene is crates/circuits' tests/steer.rs's (the Steerer facing the middle of
//! the leading face within ±30 mm, 0.5 mm off; the Pusher behind, the path 200 mm straight, an
//! arc, 1 m straight, for the box to settle behind the Steerer); relocating the protocol is:
//!
//! - the Pusher anywhere within ±150 mm of the middle of the trailing face (tests/steer.rs places
//!   it 50-120 mm off, and measures 120-200 mm too), within ±5° of square, its outline 0.5-30 mm
//!   off (its align closes the gap);
//! - the path: an arc of radius 2-3 m through 30-60° to either side (shorter than the test's
//!   2.5 m × 90°, so a sample costs under a minute of simulation);
//! - the box: 500-800 mm deep, a 600-1200 mm face, 10-20 kg on μ_s 0.3-0.5, μ_c 0.1-0.9, its
//!   centre of friction within a quarter of each side. Floor friction stops at the experiment's
//!   98 N: the Pusher must push it plus the Steerer's 40 N brake within its own 180 N, and
//!   heavier boxes are outside the protocol's domain (tests/steer.rs measures one at 123 N);
//! - the model, both robots the same.
//!
//! # Specification
//!
//! tests/steer.rs's: the Steerer reaches the end of its path within the time allowed (the
//! path's length at 60 mm/s, plus 20 s), and the box's faces are then within 10° of perpendicular
//! to the path (its heading within 10° of the path's direction at the point nearest its centre;
//! world truth).
//!
//! # Measured
//!
//! `mobot supermodularity pusher-steerer` measures it; past figures are in
//! docs/notes/supermodularity-history.md. The box centre trails on the inside of the curve;
//! tests/steer.rs's poorer placements on its longer 90° arc are where this space's edge would be.
//! Recovers from a poor placement, as Figure 11 says.

use mobot_circuits::{Path, PusherParams, SteerParams, pusher, steerer};
use mobot_core::bus::Pose as CorePose;
use mobot_core::units::{Degrees, Millimetres};
use mobot_sim::Pose;

use crate::model::Model;
use crate::scene::{self, Surface, wrap};
use crate::seed::Draw;
use crate::spaces::Trial;

/// The largest face error at the end, degrees.
pub const MAX_FACE_ERROR_DEG: f64 = 10.0;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 40;

/// The space in words.
pub const SPACE: &str = "a box 500-800 mm deep with a 600-1200 mm face, 10-20 kg on mu_s \
0.3-0.5 (at most 98 N), mu_c 0.1-0.9, centre of friction within a quarter side; the Steerer \
facing the leading face within 30 mm of its middle, its path 200 mm straight, an arc of radius \
2-3 m through 30-60 deg to either side, 1 m straight; the Pusher within 150 mm of the middle \
of the trailing face, within 5 deg of square, 0.5-30 mm off";

/// The specification in words.
pub const SPEC: &str = "the Steerer reaches the end of its path in time (length at 60 mm/s + \
20 s) and the box's faces are then within 10 deg of perpendicular to the path";

/// The arc the Steerer's centre follows: straight on, an arc, straight on.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Arc {
    /// The first straight, metres.
    pub lead: f64,
    /// The arc's radius, metres.
    pub radius: f64,
    /// The arc's turn, radians, positive to the left.
    pub turn: f64,
    /// The last straight, metres.
    pub tail: f64,
}

impl Arc {
    /// The path from `start` (metres, world frame) heading +x, as a polyline in millimetres with
    /// a point every 100 mm or less.
    pub fn path(&self, start: [f64; 2]) -> Path {
        const STEP: f64 = 0.1;
        let mut points = vec![start];
        let line = |points: &mut Vec<[f64; 2]>, heading: f64, length: f64| {
            let from = *points.last().expect("a start");
            let n = (length / STEP).ceil().max(1.0) as usize;
            for i in 1..=n {
                let s = length * i as f64 / n as f64;
                points.push([from[0] + s * heading.cos(), from[1] + s * heading.sin()]);
            }
        };
        line(&mut points, 0.0, self.lead);
        // Heading +x at the arc's start, its centre `radius` to the side turned to.
        let side = self.turn.signum();
        let from = *points.last().expect("a start");
        let centre = [from[0], from[1] + side * self.radius];
        let n = (self.radius * self.turn.abs() / STEP).ceil().max(1.0) as usize;
        for i in 1..=n {
            let h = self.turn * i as f64 / n as f64;
            points.push([
                centre[0] + side * self.radius * h.sin(),
                centre[1] - side * self.radius * h.cos(),
            ]);
        }
        line(&mut points, self.turn, self.tail);
        let mm: Vec<[f32; 2]> = points
            .iter()
            .map(|p| [(p[0] * 1000.0) as f32, (p[1] * 1000.0) as f32])
            .collect();
        Path::new(&mm).expect("an arc's points are finite and distinct")
    }

    /// The path's length, metres.
    pub fn length(&self) -> f64 {
        self.lead + self.radius * self.turn.abs() + self.tail
    }
}

/// A Pusher/Steerer scene: what the pusher-steerer and steer spaces both draw.
#[derive(Clone, Debug, PartialEq)]
pub struct Pair {
    /// The sample's seed.
    pub seed: u64,
    /// Both robots' model.
    pub model: Model,
    /// The box's mass and friction.
    pub surface: Surface,
    /// The box: depth along the travel (x), face width across (y), metres.
    pub size: [f64; 2],
    /// The Steerer's offset from the middle of the leading face, metres (+ is +y).
    pub steerer_y: f64,
    /// The Pusher's offset from the middle of the trailing face (metres, + is +y), heading off
    /// the normal (radians) and gap (metres).
    pub pusher: (f64, f64, f64),
    /// The Steerer's path.
    pub arc: Arc,
    /// How far to the side (+y, metres) of where it stands the Steerer is told it stands (the
    /// pose its odometry's zero stands for): 0 in the spaces.
    pub told_off: f64,
}

/// What a Pusher/Steerer run came to (world truth).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ran {
    /// The Steerer reached the end of its path (its own odometry says).
    pub finished: bool,
    /// Simulated seconds.
    pub time: f64,
    /// The box's heading less the path's direction at the point nearest its centre, degrees.
    pub face_error: f64,
    /// The Steerer's centre's largest distance from its path, metres (sampled every 0.1 s).
    pub steerer_cross: f64,
    /// The box centre's largest distance from the path, metres.
    pub box_cross: f64,
}

/// Where a world pose lies on `path`: millimetres, as the path holds them.
fn mm(p: Pose) -> [f32; 2] {
    [(p.x * 1000.0) as f32, (p.y * 1000.0) as f32]
}

impl Pair {
    /// Seconds allowed: the path at 60 mm/s (the push is 80 mm/s) plus 20 s for the Pusher's
    /// align and the start.
    pub fn limit(&self) -> f64 {
        self.arc.length() / 0.06 + 20.0
    }

    /// Runs the pair.
    pub fn run(&self) -> Ran {
        let (mut run, object) = scene::world_with_box(self.seed, self.size, &self.surface);
        let front = Pose {
            x: self.size[0] / 2.0 + self.model.reach_toward(0.0) + 0.0005,
            y: self.steerer_y,
            theta: std::f64::consts::PI,
        };
        let (py, pth, gap) = self.pusher;
        let rear = Pose {
            x: -(self.size[0] / 2.0 + self.model.reach_toward(pth) + gap),
            y: py,
            theta: pth,
        };
        let steering = scene::add_robot(&mut run, "steerer", self.model, front);
        let pushing = scene::add_robot(&mut run, "pusher", self.model, rear);
        // The path starts where the Steerer stands; its odometry's zero is where it is told it
        // stands.
        let path = self.arc.path([front.x, front.y]);
        let told = [front.x, front.y + self.told_off];
        let sp = SteerParams {
            start: CorePose {
                x: Millimetres((told[0] * 1000.0) as f32),
                y: Millimetres((told[1] * 1000.0) as f32),
                heading: Degrees(180.0),
            },
            ..SteerParams::default()
        };
        let done = scene::spawn_keeping(&mut run, steering, move |r| async move {
            steerer(&r, &path, &sp).await.map(|_| ())
        });
        let pp = PusherParams {
            seed: self.seed,
            ..PusherParams::default()
        };
        run.spawn(pushing, move |r| async move {
            scene::for_ever(pusher(&r, &pp)).await
        })
        .expect("the robot exists");
        let body = run.body(steering).expect("the robot exists");
        // Cross-track with progress kept monotone (the path's own locate_from window).
        let (mut seg_s, mut seg_b, mut steerer_cross, mut box_cross) = (0, 0, 0.0f64, 0.0f64);
        let mut ticks = 0u64;
        let finished = scene::run_until(&mut run, self.limit(), |run| {
            ticks += 1;
            if ticks % 10 == 0 || done.get().is_some() {
                let w = run.world();
                let at = path.locate_from(mm(w.pose(body).expect("a body")), seg_s, 8);
                seg_s = at.segment;
                steerer_cross = steerer_cross.max(at.cross.abs() as f64 / 1000.0);
                let at = path.locate_from(mm(w.pose(object).expect("the box")), seg_b, 8);
                seg_b = at.segment;
                box_cross = box_cross.max(at.cross.abs() as f64 / 1000.0);
            }
            done.get().is_some()
        });
        let w = run.world();
        let boxed = w.pose(object).expect("the box");
        let end = path.locate(mm(boxed));
        let direction = (path.direction_at(end.along) as f64).to_radians();
        Ran {
            finished,
            time: w.time(),
            face_error: wrap(boxed.theta - direction).to_degrees(),
            steerer_cross,
            box_cross,
        }
    }

    /// For a sample's detail line.
    pub fn describe(&self, ran: &Ran) -> String {
        format!(
            "box {:.0}x{:.0} mm {} kg μs {:.2} μc {:.2}, Steerer {:+.0} mm, Pusher {:+.0} mm \
             {:+.1}° {:.0} mm off, arc R {:.2} m {:+.0}°: {} in {:.1} s, face error {:+.1}°, \
             cross-track Steerer {:.0} mm box {:.0} mm",
            self.size[0] * 1000.0,
            self.size[1] * 1000.0,
            self.surface.mass.round(),
            self.surface.floor_friction,
            self.surface.surface_friction,
            self.steerer_y * 1000.0,
            self.pusher.0 * 1000.0,
            self.pusher.1.to_degrees(),
            self.pusher.2 * 1000.0,
            self.arc.radius,
            self.arc.turn.to_degrees(),
            if ran.finished { "end" } else { "no end" },
            ran.time,
            ran.face_error,
            ran.steerer_cross * 1000.0,
            ran.box_cross * 1000.0,
        )
    }
}

/// Draws an arc of `radius` (metres) and |turn| (degrees), either side, between a 200 mm lead and
/// a `tail` (metres).
pub fn draw_arc(d: &mut Draw, radius: (f64, f64), turn_deg: (f64, f64), tail: f64) -> Arc {
    let radius = d.uniform(radius.0, radius.1);
    let side = if d.chance(0.5) { 1.0 } else { -1.0 };
    let turn = side * d.uniform(turn_deg.0, turn_deg.1).to_radians();
    Arc {
        lead: 0.2,
        radius,
        turn,
        tail,
    }
}

/// Draws the Pusher/Steerer space's configuration of the sample seeded `seed`.
pub fn draw(seed: u64, model: Model) -> Pair {
    let mut d = Draw::new(seed);
    let size = [d.uniform(0.5, 0.8), d.uniform(0.6, 1.2)];
    let surface = Surface {
        mass: d.uniform(10.0, 20.0),
        floor_friction: d.uniform(0.3, 0.5),
        surface_friction: d.uniform(0.1, 0.9),
        cof_offset: [
            d.uniform(-0.25, 0.25) * size[0],
            d.uniform(-0.25, 0.25) * size[1],
        ],
    };
    let steerer_y = d.uniform(-0.03, 0.03);
    let pusher = (
        d.uniform(-0.15, 0.15),
        d.uniform(-5.0, 5.0).to_radians(),
        d.uniform(0.0005, 0.03),
    );
    let arc = draw_arc(&mut d, (2.0, 3.0), (30.0, 60.0), 1.0);
    Pair {
        seed,
        model,
        surface,
        size,
        steerer_y,
        pusher,
        arc,
        told_off: 0.0,
    }
}

/// Draws, runs and judges the sample seeded `seed`.
pub fn sample(seed: u64, model: Model) -> Trial {
    let pair = draw(seed, model);
    let ran = pair.run();
    Trial {
        success: ran.finished && ran.face_error.abs() <= MAX_FACE_ERROR_DEG,
        value: ran.face_error,
        detail: pair.describe(&ran),
    }
}
