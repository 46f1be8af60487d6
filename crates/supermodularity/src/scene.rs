//! The pieces every space's scene is made of: an object with drawn friction, its faces, robots
//! placed relative to a face, and the world-truth readings a specification judges by.
//!
//! Frames: the object is a rectangle centred on its origin; its faces are numbered
//! counter-clockwise from the one at −x (0: x = −a, 1: y = −b, 2: x = +a, 3: y = +b). A robot
//! on a face is described as it sees the face: `along` is its offset to its own left along the
//! face from the face's middle, `standoff` the distance of its centre from the face, `approach`
//! its heading off the face's inward normal (counter-clockwise positive).

use std::cell::Cell;
use std::future::Future;
use std::rc::Rc;

use mobot_core::{MotionError, Robot};
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{
    BlowUp, BlowUpCause, BodyId, ObjectSpec, Pose, ROBOT_DIAMETER, Shape, SimBus, SimError, World,
    WorldConfig,
};

use crate::model::Model;
use crate::seed::Draw;

/// Control rate of every scene, Hz (the experiments' default).
pub const CONTROL_HZ: f64 = 100.0;

/// The object's physical parameters, drawn per sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// Mass, kg.
    pub mass: f64,
    /// Object–floor friction μ_s.
    pub floor_friction: f64,
    /// Object–robot friction μ_c.
    pub surface_friction: f64,
    /// Centre of friction's offset from the centroid, metres, object frame.
    pub cof_offset: [f64; 2],
}

/// The ranges every space draws its [`Surface`] from (see [`Surface::draw`]).
pub const SURFACE_RANGES: &str = "mass 10-30 kg (up to twice a robot's, section 5), floor μ_s 0.3-0.6 \
(at 30 kg and 0.6 the floor resists with 177 N, just under TOMMY's 180 N push), object-robot μ_c \
0.1-0.9 (above tan 35° = 0.70 a push-track cannot slide: section 5.2.1's failure), centre of \
friction offset up to a quarter of each side from the centroid";

impl Surface {
    /// Draws a surface for an object of `size` (x, y extents, metres) from [`SURFACE_RANGES`].
    pub fn draw(d: &mut Draw, size: [f64; 2]) -> Self {
        Surface {
            mass: d.uniform(10.0, 30.0),
            floor_friction: d.uniform(0.3, 0.6),
            surface_friction: d.uniform(0.1, 0.9),
            cof_offset: [
                d.uniform(-0.25, 0.25) * size[0],
                d.uniform(-0.25, 0.25) * size[1],
            ],
        }
    }
}

/// One face of a rectangle `size` centred at its origin (object frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Face {
    /// The face's midpoint.
    pub middle: [f64; 2],
    /// Its outward normal's heading, radians.
    pub outward: f64,
    /// Half its length, metres.
    pub half: f64,
}

/// The four faces of a rectangle of `size`, numbered as in the module docs.
pub fn faces([w, d]: [f64; 2]) -> [Face; 4] {
    let (a, b) = (w / 2.0, d / 2.0);
    use std::f64::consts::{FRAC_PI_2, PI};
    [
        Face {
            middle: [-a, 0.0],
            outward: PI,
            half: b,
        },
        Face {
            middle: [0.0, -b],
            outward: -FRAC_PI_2,
            half: a,
        },
        Face {
            middle: [a, 0.0],
            outward: 0.0,
            half: b,
        },
        Face {
            middle: [0.0, b],
            outward: FRAC_PI_2,
            half: a,
        },
    ]
}

impl Face {
    /// The object-frame pose of a robot `along` the face (to its own left), its centre
    /// `standoff` from the face, heading `approach` off the inward normal.
    pub fn robot_pose(&self, along: f64, standoff: f64, approach: f64) -> Pose {
        let (so, co) = self.outward.sin_cos();
        // Facing the face is heading outward + π; the robot's left is then outward − π/2.
        let left = [so, -co];
        Pose {
            x: self.middle[0] + co * standoff + left[0] * along,
            y: self.middle[1] + so * standoff + left[1] * along,
            theta: self.outward + std::f64::consts::PI + approach,
        }
    }
}

impl Face {
    /// Where an object-frame point `p` lies as a robot at this face sees it: its offset along
    /// the face to the left of the middle, and its distance out from the face (negative inside),
    /// metres: the inverse of [`Face::robot_pose`]'s position.
    pub fn locate(&self, p: Pose) -> (f64, f64) {
        let (so, co) = self.outward.sin_cos();
        let (dx, dy) = (p.x - self.middle[0], p.y - self.middle[1]);
        (so * dx - co * dy, co * dx + so * dy)
    }
}

/// The face of a rectangle of `size` nearest to the object-frame point `p` (distance to each
/// face as a segment), numbered as in the module docs.
pub fn nearest_face(size: [f64; 2], p: Pose) -> usize {
    let distance = |f: &Face| {
        let (along, out) = f.locate(p);
        (along.abs() - f.half).max(0.0).hypot(out)
    };
    let fs = faces(size);
    (0..4)
        .min_by(|&a, &b| distance(&fs[a]).total_cmp(&distance(&fs[b])))
        .expect("four faces")
}

/// Ticks `run` until `done` says so or `limit` simulated seconds have passed; returns whether
/// `done` said so. A body that leaves the world's valid range ends the sample as not done: the
/// circuit went where the physics no longer holds, and did not do its job there.
pub fn run_until(run: &mut Runner, limit: f64, mut done: impl FnMut(&Runner) -> bool) -> bool {
    while run.world().time() < limit {
        match run.tick() {
            Ok(()) => {}
            Err(SimError::BlowUp(BlowUp {
                cause: BlowUpCause::OutOfRange { .. },
                ..
            })) => return false,
            Err(e) => panic!("the simulation runs: {e}"),
        }
        if done(run) {
            return true;
        }
    }
    false
}

/// A pose in the object's frame carried to the world by the object's pose.
pub fn to_world(object: Pose, p: Pose) -> Pose {
    let (s, c) = object.theta.sin_cos();
    Pose {
        x: object.x + c * p.x - s * p.y,
        y: object.y + s * p.x + c * p.y,
        theta: object.theta + p.theta,
    }
}

/// A world pose in the object's frame.
pub fn to_object(object: Pose, p: Pose) -> Pose {
    let (s, c) = object.theta.sin_cos();
    let (dx, dy) = (p.x - object.x, p.y - object.y);
    Pose {
        x: c * dx + s * dy,
        y: -s * dx + c * dy,
        theta: p.theta - object.theta,
    }
}

/// `a` wrapped into (−π, π].
pub fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    let r = a.rem_euclid(TAU);
    if r > PI { r - TAU } else { r }
}

/// A seeded runner at the default physics rate and [`CONTROL_HZ`] with one rectangular object of
/// `shape` at `pose`.
pub fn world_with_object(
    seed: u64,
    shape: Shape,
    surface: &Surface,
    pose: Pose,
) -> (Runner, BodyId) {
    let world = World::new(WorldConfig {
        seed,
        ..WorldConfig::default()
    })
    .expect("the default world config is valid");
    let mut run = Runner::new(world, CONTROL_HZ).expect("a valid control rate");
    let spec = ObjectSpec {
        floor_friction: surface.floor_friction,
        surface_friction: surface.surface_friction,
        cof_offset: surface.cof_offset,
        ..ObjectSpec::new(shape, surface.mass)
    };
    let object = run
        .world_mut()
        .add_object("object", &spec, pose)
        .expect("a drawn object is valid");
    (run, object)
}

/// [`world_with_object`] for a box of `size` = [width, depth] (metres) centred on the origin,
/// square to the axes: the scene of most spaces.
pub fn world_with_box(seed: u64, size: [f64; 2], surface: &Surface) -> (Runner, BodyId) {
    let shape = Shape::Box {
        width: size[0],
        depth: size[1],
    };
    world_with_object(seed, shape, surface, Pose::default())
}

/// Adds a robot of `model` named `name` at `pose` (world frame).
pub fn add_robot(run: &mut Runner, name: &str, model: Model, pose: Pose) -> RobotId {
    run.add_robot(name, &model.spec(), pose)
        .expect("a placed robot is valid")
}

/// A robot standing in contact with a face (2 mm off, square to it): where "other robots" of a
/// space stand.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Which face (module docs).
    pub face: usize,
    /// Offset along it, metres, to the robot's left.
    pub along: f64,
}

/// Draws up to `n` contacts on the faces of a rectangle `size` for robots of `model`, anywhere
/// on the perimeter at least a robot's half-width from a corner, each centre at least two robot
/// diameters from every centre in `taken` and from each other. Gives up on a contact after 100
/// tries (a crowded face), so fewer may come back.
pub fn draw_contacts(
    d: &mut Draw,
    size: [f64; 2],
    model: Model,
    n: usize,
    taken: &[[f64; 2]],
) -> Vec<Contact> {
    let fs = faces(size);
    let perimeter: f64 = fs.iter().map(|f| 2.0 * f.half).sum();
    let margin = model.reach_toward(std::f64::consts::FRAC_PI_2);
    let mut centres: Vec<[f64; 2]> = taken.to_vec();
    let mut out = Vec::new();
    for _ in 0..n {
        for _ in 0..100 {
            let mut s = d.uniform(0.0, perimeter);
            let mut face = 0;
            while s >= 2.0 * fs[face].half {
                s -= 2.0 * fs[face].half;
                face += 1;
            }
            let along = s - fs[face].half;
            if along.abs() > fs[face].half - margin {
                continue;
            }
            let p = fs[face].robot_pose(along, contact_standoff(model), 0.0);
            if centres
                .iter()
                .any(|c| (c[0] - p.x).hypot(c[1] - p.y) < 2.0 * ROBOT_DIAMETER)
            {
                continue;
            }
            centres.push([p.x, p.y]);
            out.push(Contact { face, along });
            break;
        }
    }
    out
}

/// Adds a robot of `model` named `name` standing at contact `c` of a rectangle of `size` at the
/// origin, square to its face.
pub fn add_at_contact(
    run: &mut Runner,
    name: &str,
    size: [f64; 2],
    model: Model,
    c: Contact,
) -> RobotId {
    let pose = faces(size)[c.face].robot_pose(c.along, contact_standoff(model), 0.0);
    add_robot(run, name, model, pose)
}

/// The standoff of a robot of `model` square to a face and 2 mm off it.
pub fn contact_standoff(model: Model) -> f64 {
    model.reach_toward(0.0) + 0.002
}

/// Spawns `program` on `robot` and returns where its value lands once it ends.
pub fn spawn_keeping<T, F, Fut>(run: &mut Runner, robot: RobotId, program: F) -> Rc<Cell<Option<T>>>
where
    T: Copy + 'static,
    F: FnOnce(Rc<Robot<SimBus>>) -> Fut,
    Fut: Future<Output = Result<T, MotionError<core::convert::Infallible>>> + 'static,
{
    let kept = Rc::new(Cell::new(None));
    let slot = kept.clone();
    let fut = program(run.core(robot).expect("the robot exists").clone());
    run.spawn(robot, move |_| async move {
        slot.set(Some(fut.await?));
        Ok::<(), MotionError<core::convert::Infallible>>(())
    })
    .expect("the robot exists");
    kept
}

/// A program that never ends by itself (a protocol run for ever, stopped by the run), as one
/// the runner can spawn: its only value is an error.
pub async fn for_ever<E>(
    program: impl Future<Output = Result<core::convert::Infallible, E>>,
) -> Result<(), E> {
    program.await.map(|never| match never {})
}

/// The robot's pose in the object's frame now (world truth).
pub fn robot_in_object(run: &Runner, robot: RobotId, object: BodyId) -> Pose {
    let w = run.world();
    let body = run.body(robot).expect("the robot exists");
    to_object(
        w.pose(object).expect("the object exists"),
        w.pose(body).expect("the robot's body exists"),
    )
}

/// The object's clockwise rotation since it was placed, degrees (world truth; the sense
/// push-track sliding left and ASYNC-ONLINE impart).
pub fn clockwise_deg(run: &Runner, object: BodyId) -> f64 {
    -run.world()
        .turned(object)
        .expect("the object exists")
        .to_degrees()
}

/// How far `p` (object frame) lies outside a rectangle of `size` centred at the origin, metres
/// (0 inside).
pub fn outside_rectangle([w, d]: [f64; 2], p: Pose) -> f64 {
    let dx = (p.x.abs() - w / 2.0).max(0.0);
    let dy = (p.y.abs() - d / 2.0).max(0.0);
    dx.hypot(dy)
}

/// The robot's heading relative to the nearest face normal of a rectangle whose frame is the
/// object's, radians in (−π/4, π/4]: how far from square it stands to whichever face it is at.
pub fn off_square(in_object: Pose) -> f64 {
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4};
    let r = wrap(in_object.theta).rem_euclid(FRAC_PI_2);
    if r > FRAC_PI_4 { r - FRAC_PI_2 } else { r }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_robot_on_face_0_faces_plus_x_with_its_left_at_plus_y() {
        let f = faces([0.6, 1.2]);
        let p = f[0].robot_pose(0.1, 0.2, 0.0);
        assert!(
            (p.x + 0.5).abs() < 1e-12 && (p.y - 0.1).abs() < 1e-12,
            "{p:?}"
        );
        assert!(wrap(p.theta).abs() < 1e-12);
        // Face 3 (y = +b): facing −y, its left is +x.
        let p = f[3].robot_pose(0.1, 0.2, 0.0);
        assert!(
            (p.x - 0.1).abs() < 1e-12 && (p.y - 0.8).abs() < 1e-12,
            "{p:?}"
        );
        assert!((wrap(p.theta) + std::f64::consts::FRAC_PI_2).abs() < 1e-12);
    }

    #[test]
    fn locate_inverts_robot_pose_and_finds_the_nearest_face() {
        let size = [0.6, 1.2];
        for (i, f) in faces(size).iter().enumerate() {
            let p = f.robot_pose(0.2, 0.3, 0.4);
            let (along, out) = f.locate(p);
            assert!(
                (along - 0.2).abs() < 1e-12 && (out - 0.3).abs() < 1e-12,
                "face {i}"
            );
            assert_eq!(nearest_face(size, p), i);
        }
    }

    #[test]
    fn a_sample_that_leaves_the_range_is_not_done_and_no_panic() {
        let world = World::new(WorldConfig::default()).unwrap();
        let mut run = Runner::new(world, 100.0).unwrap();
        let edge = mobot_sim::limits::MAX_COORDINATE / 1000.0;
        let pose = Pose {
            x: edge - 0.2,
            y: 0.0,
            theta: 0.0,
        };
        let robot = run
            .add_robot("r", &mobot_sim::RobotSpec::tommy(), pose)
            .unwrap();
        run.spawn(robot, |r| async move {
            r.translate()
                .vel(300.0)
                .by((mobot_sim::limits::RUN_MARGIN + 1000.0) as f32)
                .await
                .map(|_| ())
        })
        .unwrap();
        // 0.2 m plus the margin to its end at 300 mm/s: out of range after about that long.
        let expected = (0.2 + mobot_sim::limits::RUN_MARGIN / 1000.0) / 0.3;
        assert!(!run_until(&mut run, 2.0 * expected + 10.0, |_| false));
        let t = run.world().time();
        assert!(
            t > expected && t < expected + 4.0,
            "ended at {t} s, expected about {expected} s"
        );
    }

    #[test]
    fn object_frame_round_trips() {
        let o = Pose {
            x: 1.0,
            y: -2.0,
            theta: 0.7,
        };
        let p = Pose {
            x: 0.3,
            y: 0.4,
            theta: -0.2,
        };
        let q = to_object(o, to_world(o, p));
        assert!(
            (q.x - p.x).abs() < 1e-12
                && (q.y - p.y).abs() < 1e-12
                && (q.theta - p.theta).abs() < 1e-12
        );
    }
}
