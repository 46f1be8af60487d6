//! The scenes of the circuits and protocols two robots run on one object: the Steerer and
//! Pusher pair (one scene for steer, steerer and pusher, measuring one of the two robots),
//! Pusher/Steerer role trading, 2Mθ and its communicating variant (one experiment, with and
//! without a [`MemoryLink`]), and ASYNC-ONLINE on the couch.

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{
    self as circuits, AsyncOnlineParams, Path, PushParams, PusherParams, PusherSteererParams, Role,
    Shift, SteerParams, TwoMCommunicatingParams, TwoMThetaParams,
};
use mobot_core::bus::Pose as CorePose;
use mobot_core::units::{Degrees, Millimetres};
use mobot_sim::runner::RobotId;
use mobot_sim::{COUCH_SIZE, ObjectSpec, Pose, Shape};

use super::harness::{R, Scene, behind, sized};
use super::{Counted, MemoryLink};

/// steer, in the Steerer's place of [`steer_and_push`]'s scene.
pub(super) fn steer(seed: u64) -> Scene {
    steer_and_push("steer", seed)
}

/// The Steerer, in [`steer_and_push`]'s scene.
pub(super) fn steerer(seed: u64) -> Scene {
    steer_and_push("steerer", seed)
}

/// The Pusher, in [`steer_and_push`]'s scene (the Steerer runs unmeasured).
pub(super) fn pusher(seed: u64) -> Scene {
    steer_and_push("pusher", seed)
}

/// The Steerer and Pusher scenes' start: a 600 × 800 mm, 20 kg box on μ 0.5 at the origin and a
/// robot square against its leading face (facing back along −x); returns that robot's x (m) and id.
fn box_and_front_robot(s: &mut Scene) -> (f64, RobotId) {
    let mut spec = ObjectSpec::new(
        Shape::Box {
            width: 0.6,
            depth: 0.8,
        },
        20.0,
    );
    spec.floor_friction = 0.5;
    s.add_object(&spec, Pose::default());
    let x = 0.3 + R + 0.0005;
    let front = s.add_robot(Pose {
        x,
        y: 0.0,
        theta: std::f64::consts::PI,
    });
    (x, front)
}

/// A Steerer on the leading face and a Pusher (measured for "pusher") on the trailing face of a
/// 20 kg box (tests/pusher_steerer_scene), 1.5 m straight; `name` is "steer", "steerer" or
/// "pusher", the circuit measured.
fn steer_and_push(name: &'static str, seed: u64) -> Scene {
    let mut s = Scene::new(seed, if name == "pusher" { 20.0 } else { 40.0 });
    let (x, front) = box_and_front_robot(&mut s);
    // 60 mm off the middle and 8° off square, so its align turns (tests/steer.rs places it
    // 50-120 mm off).
    let rear = s.add_robot(Pose {
        theta: 8f64.to_radians(),
        ..behind(0.6, 0.06)
    });
    let start = CorePose {
        x: Millimetres((x * 1000.0) as f32),
        y: Millimetres(0.0),
        heading: Degrees(180.0),
    };
    let x0 = start.x.0;
    let path = Path::new(&[[x0, 0.0], [x0 + 1500.0, 0.0]]).expect("two points");
    let sp = SteerParams {
        start,
        ..SteerParams::default()
    };
    let pp = PusherParams {
        seed,
        ..PusherParams::default()
    };
    let steering = move |r: Rc<Counted>, state: Rc<Cell<usize>>| async move {
        if name == "steer" {
            sized(circuits::steer(&r, &path, &sp), &state).await?;
        } else {
            sized(circuits::steerer(&r, &path, &sp), &state).await?;
        }
        Ok(())
    };
    let pushing = move |r: Rc<Counted>, state: Rc<Cell<usize>>| async move {
        sized(circuits::pusher(&r, &pp), &state).await?;
        Ok(())
    };
    if name == "pusher" {
        s.spawn(rear, None, pushing);
        // The Steerer runs unmeasured, on the simulator's own core.
        s.run
            .spawn(front, move |r| async move {
                circuits::steerer(&r, &path, &sp).await.map(|_| ())
            })
            .expect("the robot exists");
    } else {
        s.spawn(front, None, steering);
        s.run
            .spawn(rear, move |r| async move {
                circuits::pusher(&r, &pp).await.map(|_| ())
            })
            .expect("the robot exists");
    }
    s
}

/// One leg of role trading: the Steerer steers 1 m, holds, pushes; the Pusher stalls, yields,
/// is pushed back and takes the Steerer's role; both measured.
pub(super) fn pusher_steerer(seed: u64) -> Scene {
    let mut s = Scene::new(seed, 60.0);
    let (x, front) = box_and_front_robot(&mut s);
    let rear = s.add_robot(behind(0.6, 0.0));
    let x0 = (x * 1000.0) as f32;
    let plan = [Path::new(&[[x0, 0.0], [x0 + 1000.0, 0.0]]).expect("two points")];
    for (id, at, first) in [
        (front, [x0, 180.0], Role::Steerer),
        (rear, [-x0, 0.0], Role::Pusher),
    ] {
        let p = PusherSteererParams {
            steer: SteerParams {
                start: CorePose {
                    x: Millimetres(at[0]),
                    y: Millimetres(0.0),
                    heading: Degrees(at[1]),
                },
                ..SteerParams::default()
            },
            pusher: PusherParams {
                seed,
                ..PusherParams::default()
            },
            ..PusherSteererParams::default()
        };
        s.spawn(id, None, move |r, state| async move {
            sized(circuits::pusher_steerer(&r, &plan, first, &p), &state).await?;
            Ok(())
        });
    }
    s
}

/// 2Mθ's experiment (crates/circuits/tests/two_m_theta.rs): a 1200 mm face, 20 kg, two robots
/// ±300 mm off its middle, centre of friction `cof` m to their left.
fn two_m_scene(seed: u64, cof: f64, limit: f64) -> (Scene, [RobotId; 2]) {
    let mut s = Scene::new(seed, limit);
    let mut spec = ObjectSpec::new(
        Shape::Box {
            width: 0.6,
            depth: 1.2,
        },
        20.0,
    );
    spec.floor_friction = 0.5;
    spec.cof_offset = [0.0, cof];
    s.add_object(&spec, Pose::default());
    let left = s.add_robot(behind(0.6, 0.3));
    let right = s.add_robot(behind(0.6, -0.3));
    (s, [left, right])
}

fn two_m_push() -> PushParams {
    PushParams {
        vel: 80.0,
        accel: 100.0,
        torque: 70.0,
    }
}

/// 2Mθ's experiment, centre of friction 180 mm left (beyond the pair's window, so the robots
/// step), 30 s.
pub(super) fn two_m_theta(seed: u64) -> Scene {
    let (mut s, ids) = two_m_scene(seed, 0.18, 30.0);
    for (i, id) in ids.into_iter().enumerate() {
        s.spawn(id, None, move |r, state| async move {
            let p = TwoMThetaParams {
                push: two_m_push(),
                seed: mobot_sim::programs::robot_seed(seed, i),
                ..TwoMThetaParams::default()
            };
            sized(circuits::two_m_theta(&r, &p, |_| {}), &state).await?;
            Ok(())
        });
    }
    s
}

/// The same scene, the robots talking over an in-memory link.
pub(super) fn two_m_communicating(seed: u64) -> Scene {
    let (mut s, [left, right]) = two_m_scene(seed, 0.18, 30.0);
    let (a, b) = MemoryLink::pair(64);
    for (id, mut link, place) in [(left, a, Shift::Left), (right, b, Shift::Right)] {
        let counter = link.counter();
        s.spawn(id, Some(counter), move |r, state| async move {
            let p = TwoMCommunicatingParams {
                base: TwoMThetaParams {
                    push: two_m_push(),
                    ..TwoMThetaParams::default()
                },
                ..TwoMCommunicatingParams::default()
            };
            sized(
                circuits::two_m_communicating(&r, &mut link, place, &p, |_| {}),
                &state,
            )
            .await?;
            Ok(())
        });
    }
    s
}

/// Two robots on opposite long faces of the couch, 40 s.
pub(super) fn async_online(seed: u64) -> Scene {
    let mut s = Scene::new(seed, 40.0);
    s.add_object(&ObjectSpec::new(Shape::Couch, 25.0), Pose::default());
    let off = COUCH_SIZE[1] / 2.0 + R + 0.001;
    let a = s.add_robot(Pose {
        x: -0.4,
        y: -off,
        theta: 90f64.to_radians(),
    });
    let b = s.add_robot(Pose {
        x: 0.4,
        y: off,
        theta: -90f64.to_radians(),
    });
    for (i, id) in [a, b].into_iter().enumerate() {
        s.spawn(id, None, move |r, state| async move {
            let p = AsyncOnlineParams {
                seed: seed.wrapping_mul(31).wrapping_add(i as u64),
                ..AsyncOnlineParams::default()
            };
            sized(circuits::async_online(&r, &p), &state).await?;
            Ok(())
        });
    }
    s
}
