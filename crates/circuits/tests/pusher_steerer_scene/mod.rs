//! The Pusher/Steerer experiments' scene: a box between two TOMMYs, one at the middle of its
//! leading face (facing it) and one on its trailing face; paths built from straights and arcs;
//! cross-track errors; seeds run on two worker threads.
#![allow(dead_code)]

use mobot_circuits::Path;
use mobot_core::bus::Pose as CorePose;
use mobot_core::units::{Degrees, Millimetres};
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{BodyId, ObjectSpec, Pose, ROBOT_DIAMETER, RobotSpec, Shape, World, WorldConfig};

/// TOMMY's radius, m.
pub const R: f64 = ROBOT_DIAMETER / 2.0;

/// The box: `depth` along the direction of travel, `width` across (the faces the robots push
/// on), metres; centre of friction offset in the box frame, metres.
#[derive(Clone, Copy, Debug)]
pub struct BoxSpec {
    pub depth: f64,
    pub width: f64,
    pub mass: f64,
    pub floor_friction: f64,
    pub cof: [f64; 2],
}

impl BoxSpec {
    /// 600 mm deep, 800 mm faces, 20 kg on μ_s = 0.5 (98 N of friction), centred.
    pub const STANDARD: BoxSpec = BoxSpec {
        depth: 0.6,
        width: 0.8,
        mass: 20.0,
        floor_friction: 0.5,
        cof: [0.0, 0.0],
    };
}

/// A box at the origin heading +x, the front robot square on the middle of its leading face
/// (heading 180°, facing it), the rear robot on its trailing face `rear_dy` m to the left of the
/// middle with heading `rear_dth` degrees.
pub struct Scene {
    pub run: Runner,
    pub boxed: BodyId,
    pub front: RobotId,
    pub rear: RobotId,
    /// Where each robot's odometry zero is, path frame (mm, degrees).
    pub front_start: CorePose,
    pub rear_start: CorePose,
}

pub fn scene(seed: u64, b: BoxSpec, rear_dy: f64, rear_dth: f64) -> Scene {
    let world = World::new(WorldConfig {
        seed,
        ..WorldConfig::default()
    })
    .unwrap();
    let mut run = Runner::new(world, 100.0).unwrap();
    let mut spec = ObjectSpec::new(
        Shape::Box {
            width: b.depth,
            depth: b.width,
        },
        b.mass,
    );
    spec.floor_friction = b.floor_friction;
    spec.cof_offset = b.cof;
    let boxed = run
        .world_mut()
        .add_object("box", &spec, Pose::default())
        .unwrap();
    // Rims 0.5 mm from the faces.
    let x = b.depth / 2.0 + R + 0.0005;
    let front_pose = Pose {
        x,
        y: 0.0,
        theta: std::f64::consts::PI,
    };
    let rear_pose = Pose {
        x: -x,
        y: rear_dy,
        theta: rear_dth.to_radians(),
    };
    let front = run
        .add_robot("front", &RobotSpec::tommy(), front_pose)
        .unwrap();
    let rear = run
        .add_robot("rear", &RobotSpec::tommy(), rear_pose)
        .unwrap();
    Scene {
        run,
        boxed,
        front,
        rear,
        front_start: core_pose(front_pose),
        rear_start: core_pose(rear_pose),
    }
}

/// A world pose in the core's units.
pub fn core_pose(p: Pose) -> CorePose {
    CorePose {
        x: Millimetres((p.x * 1000.0) as f32),
        y: Millimetres((p.y * 1000.0) as f32),
        heading: Degrees(p.theta.to_degrees() as f32),
    }
}

/// Builds polylines from straights and arcs, a point every `step` mm.
pub struct PathBuilder {
    pub points: Vec<[f32; 2]>,
    at: [f64; 2],
    heading: f64,
    step: f64,
}

impl PathBuilder {
    /// Starting at `at` (mm) heading `heading_deg`.
    pub fn new(at: [f64; 2], heading_deg: f64, step: f64) -> Self {
        PathBuilder {
            points: vec![[at[0] as f32, at[1] as f32]],
            at,
            heading: heading_deg.to_radians(),
            step,
        }
    }

    /// Straight on for `length` mm.
    pub fn straight(mut self, length: f64) -> Self {
        let n = (length / self.step).ceil().max(1.0) as usize;
        let (x0, y0) = (self.at[0], self.at[1]);
        for i in 1..=n {
            let s = length * i as f64 / n as f64;
            self.at = [x0 + s * self.heading.cos(), y0 + s * self.heading.sin()];
            self.points.push([self.at[0] as f32, self.at[1] as f32]);
        }
        self
    }

    /// An arc of `radius` mm through `turn_deg` (positive: to the left).
    pub fn arc(mut self, radius: f64, turn_deg: f64) -> Self {
        let turn = turn_deg.to_radians();
        let n = ((radius * turn.abs()) / self.step).ceil().max(1.0) as usize;
        let side = turn.signum();
        // Centre of the turn, to the side turned to.
        let (cx, cy) = (
            self.at[0] - side * radius * self.heading.sin(),
            self.at[1] + side * radius * self.heading.cos(),
        );
        let h0 = self.heading;
        for i in 1..=n {
            let h = h0 + turn * i as f64 / n as f64;
            self.at = [cx + side * radius * h.sin(), cy - side * radius * h.cos()];
            self.points.push([self.at[0] as f32, self.at[1] as f32]);
        }
        self.heading = h0 + turn;
        self
    }

    pub fn heading_deg(&self) -> f64 {
        self.heading.to_degrees()
    }

    pub fn end(&self) -> [f64; 2] {
        self.at
    }

    pub fn path(&self) -> Path {
        Path::new(&self.points).unwrap()
    }
}

/// Ground truth of one sample.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    pub t: f64,
    pub boxed: Pose,
    pub front: Pose,
    pub rear: Pose,
}

/// Samples the scene every `dt` simulated seconds until `done` says so or `limit` seconds pass.
pub fn trace(
    s: &mut Scene,
    dt: f64,
    limit: f64,
    mut done: impl FnMut(&Runner, &Sample) -> bool,
) -> Vec<Sample> {
    let mut out = Vec::new();
    while s.run.world().time() < limit {
        s.run.run_for(dt).unwrap();
        let w = s.run.world();
        let sample = Sample {
            t: w.time(),
            boxed: w.pose(s.boxed).unwrap(),
            front: w.pose(s.run.body(s.front).unwrap()).unwrap(),
            rear: w.pose(s.run.body(s.rear).unwrap()).unwrap(),
        };
        out.push(sample);
        if done(&s.run, &sample) {
            break;
        }
    }
    out
}

/// A point in mm.
pub fn mm(p: Pose) -> [f32; 2] {
    [(p.x * 1000.0) as f32, (p.y * 1000.0) as f32]
}

/// An angle in (−180°, 180°].
pub fn wrap(d: f64) -> f64 {
    let mut d = d % 360.0;
    if d > 180.0 {
        d -= 360.0;
    } else if d <= -180.0 {
        d += 360.0;
    }
    d
}

/// Max and RMS of |cross-track| of `points` from `path`, progress kept monotone.
pub fn cross_track(path: &Path, points: impl Iterator<Item = [f32; 2]>) -> (f64, f64) {
    let (mut seg, mut max, mut sq, mut n) = (0usize, 0.0f64, 0.0f64, 0usize);
    for p in points {
        let at = path.locate_from(p, seg, 8);
        seg = at.segment;
        let c = at.cross.abs() as f64;
        max = max.max(c);
        sq += c * c;
        n += 1;
    }
    (max, (sq / n.max(1) as f64).sqrt())
}

/// Runs `job(k)` for every k in `0..n` (`common::over_seeds`: two workers, each job in a thread of
/// its own); results in order of k.
pub fn in_parallel<T: Send>(n: u64, job: fn(u64) -> T) -> Vec<T> {
    crate::common::over_seeds(0..n, job)
        .into_iter()
        .map(|(_, r)| r)
        .collect()
}
