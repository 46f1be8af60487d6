//! Simulated robots over the mobot-core bus: a `mobot_core::Robot` on a `SimBus`, stepped the way
//! the control loop will step it (10 physics steps of 1 ms, then one poll of the program). Every
//! expected figure is computed from the spec and textbook kinematics, never pasted.

mod common;

use core::future::Future;
use core::pin::{Pin, pin};
use core::task::{Context, Poll, Waker};

use mobot_core::bus::{Axis, BumperRing, Direction, Drive, Param, SonarRing, Wheelbase};
use mobot_core::units::{ButtonId, LedId, SonarId, SwitchId};
use mobot_core::{Event, MotionError, Outcome, Robot};
use mobot_sim::{
    Chassis, ObjectSpec, Pose, RING_SWITCHES, RobotSpec, STANDARD_GRAVITY, Shape, WallSpec, World,
    WorldConfig, ring_align_angle,
};

/// Physics steps per control tick (1 kHz physics, 100 Hz control).
const STEPS_PER_TICK: u64 = 10;

fn world() -> World {
    World::new(WorldConfig::default()).unwrap()
}

/// Polls `fut` once per control tick, stepping the world 10 physics steps between polls.
/// Returns the output and the number of ticks after the first poll.
fn run<F: Future>(world: &mut World, mut fut: Pin<&mut F>, max_ticks: u32) -> (F::Output, u32) {
    let mut cx = Context::from_waker(Waker::noop());
    for tick in 0..max_ticks {
        if tick > 0 {
            world.step_n(STEPS_PER_TICK).unwrap();
        }
        if let Poll::Ready(out) = fut.as_mut().poll(&mut cx) {
            return (out, tick);
        }
    }
    panic!("motion did not finish in {max_ticks} ticks");
}

fn dist(a: Pose, b: Pose) -> f64 {
    ((a.x - b.x).powi(2) + (a.y - b.y).powi(2)).sqrt()
}

/// Duration of a trapezoidal move of `d` at cruise `v` and acceleration `a` (d ≥ v²/a).
fn trapezoid_time(d: f64, v: f64, a: f64) -> f64 {
    d / v + v / a
}

#[test]
fn translate_by_750_ends_on_target() {
    let mut w = world();
    let start = Pose {
        x: 0.2,
        y: -0.1,
        theta: 0.3,
    };
    let (id, bus) = w
        .add_robot("tommy", &RobotSpec::tommy().noiseless(), start)
        .unwrap();
    let robot = Robot::new(bus);
    let d = robot.defaults();
    let (out, ticks) = run(&mut w, pin!(robot.translate().by(750.0)), 2000);
    assert_eq!(out, Ok(Outcome::Completed));
    let end = w.pose(id).unwrap();
    let travelled = dist(start, end);
    let along = (end.x - start.x) * start.theta.cos() + (end.y - start.y) * start.theta.sin();
    let t = ticks as f64 * 0.01;
    let t_exp = trapezoid_time(
        0.75,
        d.get(mobot_core::DefaultKey::Vel) as f64 * 1e-3,
        d.get(mobot_core::DefaultKey::Accel) as f64 * 1e-3,
    );
    println!(
        "750 mm: travelled {:.3} mm (along heading {:.3}), heading change {:.4}°, took {t:.2} s (trapezoid {t_exp:.3} s)",
        travelled * 1e3,
        along * 1e3,
        (end.theta - start.theta).to_degrees()
    );
    assert!((travelled - 0.75).abs() < 0.5e-3, "travelled {travelled}");
    assert!((along - travelled).abs() < 0.05e-3, "sideways slip");
    assert!((end.theta - start.theta).abs().to_degrees() < 0.01);
    assert!((t - t_exp).abs() < 0.02, "took {t} s, trapezoid {t_exp} s");
}

#[test]
fn translate_with_noisy_encoders_stays_within_their_error() {
    let spec = RobotSpec::tommy();
    let mut w = World::new(WorldConfig {
        seed: 7,
        ..WorldConfig::default()
    })
    .unwrap();
    let (id, bus) = w.add_robot("tommy", &spec, Pose::default()).unwrap();
    let scale = bus.encoder_scale()[0];
    let robot = Robot::new(bus);
    let (out, _) = run(&mut w, pin!(robot.translate().by(750.0)), 2000);
    assert_eq!(out, Ok(Outcome::Completed));
    let travelled = dist(Pose::default(), w.pose(id).unwrap());
    // The encoders count 750 mm; the truth is 750 / scale, give or take the random walk.
    let expected = 0.75 / scale;
    let walk = 4.0 * spec.encoder_noise.translation_walk * 0.75f64.sqrt();
    println!(
        "noisy 750 mm: scale {scale:.5}, truth {:.3} mm, expected {:.3} ± {:.3} mm",
        travelled * 1e3,
        expected * 1e3,
        (walk + 0.5e-3) * 1e3
    );
    assert!((travelled - expected).abs() < walk + 0.5e-3);
}

#[test]
fn rotate_by_90_turns_a_quarter() {
    let mut w = world();
    let (id, bus) = w
        .add_robot("tommy", &RobotSpec::tommy().noiseless(), Pose::default())
        .unwrap();
    let robot = Robot::new(bus);
    let d = robot.defaults();
    let (out, ticks) = run(&mut w, pin!(robot.rotate().by(90.0)), 2000);
    assert_eq!(out, Ok(Outcome::Completed));
    let turned = w.turned(id).unwrap().to_degrees();
    let moved = dist(Pose::default(), w.pose(id).unwrap());
    let t = ticks as f64 * 0.01;
    let t_exp = trapezoid_time(
        90.0,
        d.get(mobot_core::DefaultKey::RotateVel) as f64,
        d.get(mobot_core::DefaultKey::RotateAccel) as f64,
    );
    println!(
        "rotate 90: turned {turned:.4}°, centre moved {:.4} mm, took {t:.2} s (trapezoid {t_exp:.3} s)",
        moved * 1e3
    );
    assert!((turned - 90.0).abs() < 0.05, "turned {turned}");
    assert!(moved < 0.05e-3);
    assert!((t - t_exp).abs() < 0.02);
}

#[test]
fn driving_into_a_wall_stalls_and_raises_an_impediment() {
    let mut w = world();
    let spec = RobotSpec::tommy().noiseless();
    // Wall face at x = 0.45.
    w.add_wall("wall", &common::wall_across_x(0.5)).unwrap();
    let (id, bus) = w.add_robot("tommy", &spec, Pose::default()).unwrap();
    let probe = bus.clone();
    let robot = Robot::new(bus);
    let (out, ticks) = run(&mut w, pin!(robot.translate().by(1000.0)), 1000);
    let Err(MotionError::Impediment(status)) = out else {
        panic!("expected an impediment, got {out:?}")
    };
    let gap = 0.45 - spec.chassis.front();
    // Accelerate at 225 mm/s² to 300 mm/s (over 200 mm), cruise to contact, then the debounce.
    let (v, a) = (0.3, 0.225);
    let t_contact = v / a + (gap - v * v / (2.0 * a)) / v;
    let t_exp = t_contact + spec.stall_debounce;
    let t = ticks as f64 * 0.01;
    let x = w.pose(id).unwrap().x;
    let motor = probe.motor(Axis::Translation);
    println!(
        "wall: stalled at {:.3} mm (gap {:.3} mm), truth x {:.3} mm, after {t:.2} s (contact {t_contact:.3} + debounce {} = {t_exp:.3} s); status {status:?}; motor now {motor:?}",
        status.distance,
        gap * 1e3,
        x * 1e3,
        spec.stall_debounce
    );
    assert!(status.stalled);
    assert!((status.distance as f64 - gap * 1e3).abs() < 1.0);
    assert!((x - gap).abs() < 1e-3);
    assert!(
        (t - t_exp).abs() <= 0.02,
        "stalled after {t} s, expected {t_exp} s"
    );
    // The module stopped the motor: the robot rests against the wall.
    w.step_n(200).unwrap();
    assert!((w.pose(id).unwrap().x - x).abs() < 0.1e-3);
    assert!(w.velocity(id).unwrap().vx.abs() < 1e-3);
}

/// A robot that stops on touching a wall (the program's stop, not the stall detector) ends
/// pressed against it; a drive back started at once must move it off the wall as from rest,
/// not first ramp the old forward reference down (`speed/accel`, 1.3 s) while pressing the wall
/// and stalling. Bound: the time to move 1 mm from rest at `accel`, plus the time the reference
/// takes to lag the robot by the servo's saturation margin `F_max·dt/m` (the held force to
/// unwind), plus a control tick, doubled.
#[test]
fn a_robot_stopped_against_a_wall_backs_off_at_once() {
    let mut w = world();
    let spec = RobotSpec::tommy().noiseless();
    w.add_wall("wall", &common::wall_across_x(0.5)).unwrap();
    let (id, mut bus) = w.add_robot("tommy", &spec, Pose::default()).unwrap();
    let (speed, accel, torque) = (300.0, 225.0, 180.0);
    bus.write_param(Param::TRANSLATE_SPEED, speed).unwrap();
    bus.write_param(Param::TRANSLATE_ACCEL, accel).unwrap();
    bus.write_param(Param::TRANSLATE_TORQUE, torque).unwrap();
    bus.start(Axis::Translation, Drive::Velocity(Direction::Forward))
        .unwrap();
    // Drive until a bumper closes, then stop (as a guarded move does) and let the stop carry
    // the robot onto the wall.
    let mut ticks = 0;
    while bus.read_bumpers().unwrap().is_empty() {
        w.step_n(STEPS_PER_TICK).unwrap();
        ticks += 1;
        assert!(ticks < 1000, "never touched the wall");
    }
    bus.stop(Axis::Translation).unwrap();
    w.run_for(0.2).unwrap();
    let pressed = w.pose(id).unwrap().x;
    let gap = 0.45 - spec.chassis.front();
    assert!(
        (pressed - gap).abs() < 1e-3,
        "not against the wall: x {pressed}, wall contact at {gap}"
    );
    // Back off at once.
    bus.start(Axis::Translation, Drive::Velocity(Direction::Reverse))
        .unwrap();
    let (d, a) = (1e-3, accel as f64 * 1e-3);
    let dt = 1.0 / w.config().physics_hz;
    let margin = torque as f64 * spec.newtons_per_unit * dt / spec.mass;
    let bound = 2.0 * ((2.0 * d / a).sqrt() + margin / a + 0.01);
    let mut t = 0.0;
    while w.pose(id).unwrap().x > pressed - d {
        w.step_n(STEPS_PER_TICK).unwrap();
        t += STEPS_PER_TICK as f64 * dt;
        assert!(t < 3.0, "never backed off the wall");
    }
    let s = bus.status(Axis::Translation).unwrap();
    println!(
        "backed off 1 mm after {t:.3} s (bound {bound:.3} s; old reference ramp {:.2} s); status {s:?}",
        speed / accel
    );
    assert!(!s.stalled, "the drive back stalled against the wall: {s:?}");
    assert!(t <= bound, "backed off after {t} s, bound {bound} s");
}

#[test]
fn pushing_a_box_moves_it_quasi_statically() {
    let mut w = world();
    let spec = RobotSpec::tommy().noiseless();
    let (mass, mu_s, gap) = (10.0, 0.5, 0.1);
    let mut obj = ObjectSpec::new(
        Shape::Box {
            width: 0.4,
            depth: 0.6,
        },
        mass,
    );
    obj.floor_friction = mu_s;
    let box_start = Pose {
        x: spec.chassis.front() + gap + 0.2,
        y: 0.0,
        theta: 0.0,
    };
    let bx = w.add_object("box", &obj, box_start).unwrap();
    let (id, bus) = w.add_robot("tommy", &spec, Pose::default()).unwrap();
    let probe = bus.clone();
    let robot = Robot::new(bus);
    let mut effort_mid = 0.0;
    let (out, _) = {
        let mut fut = pin!(robot.translate().by(600.0));
        let mut cx = Context::from_waker(Waker::noop());
        let mut tick = 0u32;
        loop {
            if tick > 0 {
                w.step_n(STEPS_PER_TICK).unwrap();
            }
            // Mid-push, at cruise speed (the box is met at ~0.75 s, cruise ends at ~2 s).
            if tick == 150 {
                effort_mid = probe.motor(Axis::Translation).effort;
            }
            if let Poll::Ready(o) = fut.as_mut().poll(&mut cx) {
                break (o, tick);
            }
            tick += 1;
            assert!(tick < 2000);
        }
    };
    assert_eq!(out, Ok(Outcome::Completed));
    let robot_moved = dist(Pose::default(), w.pose(id).unwrap());
    let p1 = w.pose(bx).unwrap();
    let box_moved = p1.x - box_start.x;
    let friction = mu_s * mass * STANDARD_GRAVITY;
    println!(
        "box: robot {:.3} mm, box {:.3} mm (expected {:.1}), box turned {:.3}°, sideways {:.3} mm; push force at cruise {effort_mid:.2} N (μ m g = {friction:.2} N)",
        robot_moved * 1e3,
        box_moved * 1e3,
        (0.6 - gap) * 1e3,
        p1.theta.to_degrees(),
        p1.y * 1e3
    );
    assert!((robot_moved - 0.6).abs() < 0.5e-3);
    assert!(
        (box_moved - (0.6 - gap)).abs() < 2e-3,
        "box moved {box_moved}"
    );
    assert!(
        (effort_mid - friction).abs() < 0.05 * friction,
        "push force {effort_mid}"
    );
    // Quasi-static: once the robot has stopped, so has the box.
    w.step_n(500).unwrap();
    let p2 = w.pose(bx).unwrap();
    println!("box after 0.5 s more: moved {:.4} mm", dist(p1, p2) * 1e3);
    assert!(dist(p1, p2) < 0.5e-3);
}

#[test]
fn meeting_a_box_of_its_own_mass_at_full_speed_does_not_stall() {
    let mut w = world();
    let spec = RobotSpec::tommy().noiseless();
    let (mass, mu_s, gap) = (spec.mass, 0.5, 0.25);
    let mut obj = ObjectSpec::new(
        Shape::Box {
            width: 0.4,
            depth: 0.6,
        },
        mass,
    );
    obj.floor_friction = mu_s;
    w.add_object(
        "box",
        &obj,
        Pose {
            x: spec.chassis.front() + gap + 0.2,
            y: 0.0,
            theta: 0.0,
        },
    )
    .unwrap();
    let (_, bus) = w.add_robot("tommy", &spec, Pose::default()).unwrap();
    let probe = bus.clone();
    let robot = Robot::new(bus);
    let mut fut = pin!(robot.translate().by(600.0));
    let mut cx = Context::from_waker(Waker::noop());
    let mut longest: f64 = 0.0;
    let out = loop {
        if let Poll::Ready(o) = fut.as_mut().poll(&mut cx) {
            break o;
        }
        for _ in 0..STEPS_PER_TICK {
            w.step().unwrap();
            longest = longest.max(probe.motor(Axis::Translation).saturated_for);
        }
    };
    // Inelastic impact at 300 mm/s: robot and box share 150 mm/s, then the servo at its 180 N
    // limit re-accelerates both (30 kg) against μ m g of friction.
    let (v, f) = (0.3, 180.0 * spec.newtons_per_unit);
    let friction = mu_s * mass * STANDARD_GRAVITY;
    let expected = 2.0 * mass * (v / 2.0) / (f - friction);
    println!(
        "impact: servo saturated for {:.1} ms at most (estimate {:.1} ms, debounce {} ms)",
        longest * 1e3,
        expected * 1e3,
        spec.stall_debounce * 1e3
    );
    assert_eq!(out, Ok(Outcome::Completed));
    assert!(longest < spec.stall_debounce);
    assert!((longest - expected).abs() < 0.3 * expected);
}

#[test]
fn compliant_translation_rolls_along_the_heading_only() {
    let mut w = world();
    let spec = RobotSpec::tommy().noiseless();
    let theta: f64 = 30f64.to_radians();
    let (id, mut bus) = w
        .add_robot(
            "tommy",
            &spec,
            Pose {
                x: 0.0,
                y: 0.0,
                theta,
            },
        )
        .unwrap();
    // Hold the heading (rotation axis stopped, with its parameters), leave translation free.
    bus.write_param(Param::ROTATE_SPEED, 45.0).unwrap();
    bus.write_param(Param::ROTATE_ACCEL, 90.0).unwrap();
    bus.write_param(Param::ROTATE_TORQUE, 180.0).unwrap();
    bus.start(Axis::Translation, Drive::Compliant).unwrap();
    let (h, l) = ([theta.cos(), theta.sin()], [-theta.sin(), theta.cos()]);
    let m = spec.mass;
    let grip = spec.wheel_grip * m * STANDARD_GRAVITY;
    let t = 1.0;
    let steps = 1000;
    // (force along heading, force sideways) in N, applied for 1 s from rest each.
    let mut last = w.pose(id).unwrap();
    for (fa, fl) in [(20.0, 0.0), (0.0, 50.0), (30.0, 30.0), (0.0, 0.9 * grip)] {
        w.set_velocity(id, Default::default()).unwrap();
        let f = [fa * h[0] + fl * l[0], fa * h[1] + fl * l[1]];
        w.set_external_force(id, f, 0.0).unwrap();
        let pos0 = bus.status(Axis::Translation).unwrap().position as f64;
        w.step_n(steps).unwrap();
        let p = w.pose(id).unwrap();
        let d = [p.x - last.x, p.y - last.y];
        let along = d[0] * h[0] + d[1] * h[1];
        let side = d[0] * l[0] + d[1] * l[1];
        let expected = 0.5 * fa / m * t * t;
        let enc = (bus.status(Axis::Translation).unwrap().position as f64 - pos0) * 1e-3;
        println!(
            "compliant, force ({fa} along, {fl:.1} sideways) N for 1 s: along {:.3} mm (½ F/m t² = {:.3}), sideways {:.4} mm, encoder {:.3} mm, heading {:.4}°",
            along * 1e3,
            expected * 1e3,
            side * 1e3,
            enc * 1e3,
            p.theta.to_degrees()
        );
        assert!(
            (along - expected).abs() < 0.01 * expected.max(1e-3),
            "along {along}"
        );
        assert!(side.abs() < 0.1e-3, "sideways {side}");
        assert!((enc - along).abs() < 0.01e-3);
        assert!((p.theta - theta).abs().to_degrees() < 0.01);
        last = p;
    }
    // Beyond the wheels' grip the robot slides sideways, at (F − μ m g)/m.
    w.set_velocity(id, Default::default()).unwrap();
    let fl = 2.0 * grip;
    w.set_external_force(id, [fl * l[0], fl * l[1]], 0.0)
        .unwrap();
    w.step_n(steps).unwrap();
    let p = w.pose(id).unwrap();
    let side = (p.x - last.x) * l[0] + (p.y - last.y) * l[1];
    let expected = 0.5 * (fl - grip) / m * t * t;
    println!(
        "force 2 × grip sideways: slid {:.2} mm (expected {:.2})",
        side * 1e3,
        expected * 1e3
    );
    assert!((side - expected).abs() < 0.01 * expected);
}

/// Places the robot touching a flat wall (face x = 0.45) with its heading `theta` off the face
/// normal, lets the world sample once, and reads the bumpers.
fn bumpers_against_wall(theta: f64) -> u32 {
    let mut w = world();
    let spec = RobotSpec::tommy();
    w.add_wall("wall", &common::wall_across_x(0.5)).unwrap();
    let (_, mut bus) = w
        .add_robot(
            "tommy",
            &spec,
            Pose {
                x: 0.45 - spec.chassis.front(),
                y: 0.0,
                theta,
            },
        )
        .unwrap();
    // Bumpers are sampled on the step that ends each 10 ms (RobotSpec::bumper_period).
    w.step_n(10).unwrap();
    bus.read_bumpers().unwrap().0
}

#[test]
fn both_front_switches_close_only_near_square() {
    let spec = RobotSpec::tommy();
    let bus_switches = spec.switches.len();
    assert_eq!(bus_switches, RING_SWITCHES);
    let (right, left) = (RING_SWITCHES / 2 - 1, RING_SWITCHES / 2);
    let limit = ring_align_angle(spec.chassis.front(), RING_SWITCHES, spec.switches[0].travel);
    let spec_limit = mobot_sim::ALIGN_TOLERANCE.atan();
    assert!((limit - spec_limit).abs() < 1e-9);
    // Sweep the heading in 0.05° steps; find where "both front" stops holding on each side.
    let mut widest = [0.0f64; 2];
    for (side, sign) in [(0, 1.0), (1, -1.0)] {
        for k in 0..=160 {
            let th = sign * (k as f64 * 0.05).to_radians();
            let m = bumpers_against_wall(th);
            let both = m & (1 << right) != 0 && m & (1 << left) != 0;
            if both {
                widest[side] = th.abs();
            }
            if k as f64 * 0.05 > limit.to_degrees() + 0.1 {
                assert!(!both, "both front closed at {}°", th.to_degrees());
            }
            assert!(
                m != 0,
                "no switch closed at {}° while touching",
                th.to_degrees()
            );
        }
    }
    println!(
        "align: both front switches closed up to {:.2}° / {:.2}° (model acos(R/(R+δ)) − π/n = {:.3}°, atan(0.052) = {:.3}°; δ = {:.2} mm)",
        widest[0].to_degrees(),
        widest[1].to_degrees(),
        limit.to_degrees(),
        spec_limit.to_degrees(),
        spec.switches[0].travel * 1e3
    );
    for wdt in widest {
        assert!(
            (wdt - limit).abs().to_degrees() <= 0.1,
            "widest {}",
            wdt.to_degrees()
        );
    }
    // Bearings as the bus reports them: the front pair straddles the heading.
    let mut w = world();
    let (_, bus) = w.add_robot("t", &spec, Pose::default()).unwrap();
    let b = |i: usize| bus.switch_bearing(SwitchId(i as u8)).0 as f64;
    assert!((b(right) + 15.0).abs() < 1e-4 && (b(left) - 15.0).abs() < 1e-4);
}

#[test]
fn a_robot_pressed_into_a_wall_reads_its_angle() {
    // Driven (not placed) against the wall at 1.5° and at 5°: square enough, and not.
    for (deg, both_expected) in [(1.5f64, true), (5.0, false)] {
        let mut w = world();
        let spec = RobotSpec::tommy().noiseless();
        w.add_wall("wall", &common::wall_across_x(0.5)).unwrap();
        let (id, bus) = w
            .add_robot(
                "tommy",
                &spec,
                Pose {
                    x: 0.0,
                    y: 0.0,
                    theta: deg.to_radians(),
                },
            )
            .unwrap();
        let robot = Robot::new(bus);
        let (out, _) = run(
            &mut w,
            pin!(robot.tolerate_impediments(robot.translate().vel(100.0))),
            2000,
        );
        assert_eq!(out, Ok(Outcome::Impediment));
        w.step_n(100).unwrap();
        let m = robot.read_bumpers().unwrap();
        let (r, l) = (
            SwitchId((RING_SWITCHES / 2 - 1) as u8),
            SwitchId((RING_SWITCHES / 2) as u8),
        );
        let both = m.is_pressed(r) && m.is_pressed(l);
        println!(
            "pressed at {deg}°: bumpers {:012b}, heading now {:.3}°",
            m.0,
            w.pose(id).unwrap().theta.to_degrees()
        );
        assert_eq!(both, both_expected);
        // Heading turned counter-clockwise: the wall's normal is on the right of the heading.
        assert!(
            m.is_pressed(r),
            "the right front switch meets the wall first"
        );
        assert!(m.0 & !((1 << r.0) | (1 << l.0)) == 0, "only front switches");
        // The heading is held (the rotation axis holds with its power-on torque).
        assert!((w.pose(id).unwrap().theta.to_degrees() - deg).abs() < 0.05);
    }
}

#[test]
fn a_module_reset_forgets_the_parameters_and_the_cache_restores_them() {
    let mut w = world();
    let (id, bus) = w
        .add_robot("tommy", &RobotSpec::tommy().noiseless(), Pose::default())
        .unwrap();
    let probe = bus.clone();
    let robot = Robot::new(bus);
    let (out, _) = run(&mut w, pin!(robot.translate().by(200.0)), 1000);
    assert_eq!(out, Ok(Outcome::Completed));
    assert_eq!(probe.param(Param::TRANSLATE_SPEED), Some(300.0));
    probe.inject_module_reset();
    assert_eq!(probe.param(Param::TRANSLATE_SPEED), None);
    assert_eq!(robot.with_bus(|b| b.reset_count()), Ok(1));
    while robot.pop_event().is_some() {}
    let (out, _) = run(&mut w, pin!(robot.translate().by(200.0)), 1000);
    assert_eq!(out, Ok(Outcome::Completed));
    let mut wrote_out = false;
    while let Some(e) = robot.pop_event() {
        wrote_out |= matches!(e, Event::CacheWriteOut { .. });
    }
    let moved = dist(Pose::default(), w.pose(id).unwrap());
    println!(
        "reset: total travel {:.3} mm, cache write-out event: {wrote_out}",
        moved * 1e3
    );
    assert!(wrote_out);
    assert_eq!(probe.param(Param::TRANSLATE_SPEED), Some(300.0));
    assert!((moved - 0.4).abs() < 0.5e-3);
    // A program that talks to the module directly and misses the reset: the module runs on its
    // power-on parameters (speed 0) and does not move.
    let mut raw = probe.clone();
    raw.write_param(Param::TRANSLATE_SPEED, 300.0).unwrap();
    probe.inject_module_reset();
    raw.start(Axis::Translation, Drive::Distance(200.0))
        .unwrap();
    w.run_for(1.0).unwrap();
    let moved2 = dist(Pose::default(), w.pose(id).unwrap());
    let s = raw.status(Axis::Translation).unwrap();
    println!(
        "reset missed: moved {:.4} mm more in 1 s, status {s:?}",
        (moved2 - moved) * 1e3
    );
    assert!((moved2 - moved).abs() < 1e-6 && !s.done);
}

#[test]
fn odometry_drifts_from_the_truth_within_its_noise() {
    let spec = RobotSpec::tommy();
    let run_once = |seed: u64| {
        let mut w = World::new(WorldConfig {
            seed,
            ..WorldConfig::default()
        })
        .unwrap();
        let (id, bus) = w.add_robot("tommy", &spec, Pose::default()).unwrap();
        let robot = Robot::new(bus);
        let (out, _) = run(&mut w, pin!(robot.translate().by(2000.0).vel(400.0)), 3000);
        assert_eq!(out, Ok(Outcome::Completed));
        let (out, _) = run(&mut w, pin!(robot.rotate().by(180.0)), 3000);
        assert_eq!(out, Ok(Outcome::Completed));
        let odo = robot.odometry().unwrap();
        let truth = w.pose(id).unwrap();
        (odo, truth, w.state_hash())
    };
    let (odo, truth, h1) = run_once(3);
    let (_, _, h2) = run_once(3);
    let (odo_b, _, h3) = run_once(4);
    let ex = odo.x.0 as f64 * 1e-3 - truth.x;
    let ey = odo.y.0 as f64 * 1e-3 - truth.y;
    let eth = (odo.heading.0 as f64).to_radians() - w_turn(truth.theta);
    // 4σ bounds from the spec: scale error on 2 m plus the walk; heading drift √2 m·σ_d plus
    // the rotation walk and scale on π.
    let n = spec.encoder_noise;
    let bound_x = 4.0 * (n.scale_sigma * 2.0 + n.translation_walk * 2f64.sqrt());
    let bound_th = 4.0
        * (n.drift_walk * 2f64.sqrt()
            + n.rotation_walk * core::f64::consts::PI.sqrt()
            + n.scale_sigma * core::f64::consts::PI);
    let bound_y = 2.0 * bound_th; // lateral error ≈ ∫ heading error ds ≤ 2 m × max heading error
    println!(
        "odometry after 2 m + 180°: error x {:.3} mm (4σ {:.2}), y {:.3} mm (≤ {:.2}), heading {:.4}° (4σ {:.3}°); other seed x {:.3} mm",
        ex * 1e3,
        bound_x * 1e3,
        ey * 1e3,
        bound_y * 1e3,
        eth.to_degrees(),
        bound_th.to_degrees(),
        odo_b.x.0
    );
    assert_eq!(h1, h2, "same seed, same bits");
    assert_ne!(h1, h3);
    assert!(ex.abs() < bound_x && ey.abs() < bound_y && eth.abs() < bound_th);
    assert!(ex.abs() + ey.abs() > 1e-6, "odometry shows no noise at all");
}

/// The world's heading is in (−π, π]; after +180° the robot may read −180°.
fn w_turn(theta: f64) -> f64 {
    if theta < 0.0 {
        theta + 2.0 * core::f64::consts::PI
    } else {
        theta
    }
}

#[test]
fn sonar_ranges_the_wall_ahead() {
    let mut w = world();
    let spec = RobotSpec::tommy();
    w.add_wall(
        "wall",
        &WallSpec {
            start: [1.5, -3.0],
            end: [1.5, 3.0],
            thickness: 0.1,
            friction: 0.5,
        },
    )
    .unwrap();
    let (_, mut bus) = w.add_robot("tommy", &spec, Pose::default()).unwrap();
    w.run_for(spec.sonar.period * 2.0).unwrap();
    let ahead = bus
        .read_sonar(SonarId(0))
        .unwrap()
        .expect("an echo from the wall");
    let expected = (1.45 - spec.chassis.front()) * 1e3;
    let behind = bus.read_sonar(SonarId(4)).unwrap();
    let left = bus.read_sonar(SonarId(2)).unwrap();
    println!(
        "sonar: ahead {:.1} mm (expected {expected:.1}), behind {behind:?}, left {left:?}",
        ahead.0
    );
    assert!((ahead.0 as f64 - expected).abs() < 4.0 * spec.sonar.noise * expected);
    assert_eq!(behind, None);
    assert_eq!(left, None);
    assert_eq!(bus.sonar_bearing(SonarId(2)).0, 90.0);
}

#[test]
fn buttons_and_leds() {
    let mut w = world();
    let (_, bus) = w
        .add_robot("lily", &RobotSpec::lily(), Pose::default())
        .unwrap();
    let finger = bus.clone();
    let robot = Robot::new(bus);
    assert_eq!(robot.is_pressed(ButtonId(1)), Ok(false));
    finger.set_button(ButtonId(1), true);
    assert_eq!(robot.is_pressed(ButtonId(1)), Ok(true));
    robot
        .set_led(LedId(2), mobot_core::bus::Color::Green)
        .unwrap();
    assert_eq!(finger.led(LedId(2)), mobot_core::bus::Color::Green);
}

#[test]
fn velocity_drive_and_stop_through_the_bus() {
    let mut w = world();
    let (id, mut bus) = w
        .add_robot("tommy", &RobotSpec::tommy().noiseless(), Pose::default())
        .unwrap();
    bus.write_param(Param::TRANSLATE_SPEED, 200.0).unwrap();
    bus.write_param(Param::TRANSLATE_ACCEL, 400.0).unwrap();
    bus.write_param(Param::TRANSLATE_TORQUE, 180.0).unwrap();
    bus.start(Axis::Translation, Drive::Velocity(Direction::Reverse))
        .unwrap();
    w.run_for(1.0).unwrap();
    let s = bus.status(Axis::Translation).unwrap();
    // 0.5 s to reach 200 mm/s (25 mm... 50 mm), then 0.5 s at 200 mm/s: −150 mm.
    let expected = -(0.5 * 400.0 * 0.5 * 0.5 + 200.0 * 0.5);
    println!("velocity: status {s:?}, expected position {expected} mm");
    assert!((s.velocity + 200.0).abs() < 0.1);
    assert!((s.position - expected).abs() < 1.0);
    bus.stop(Axis::Translation).unwrap();
    w.run_for(1.0).unwrap();
    let s2 = bus.status(Axis::Translation).unwrap();
    // Decelerating at 400 mm/s² from 200 mm/s: 50 mm more.
    println!("after stop: {s2:?}");
    assert!(s2.velocity.abs() < 0.01);
    assert!((s2.position - (expected - 50.0)).abs() < 1.0);
    assert!((w.pose(id).unwrap().x * 1e3 - s2.position as f64).abs() < 0.01);
}

/// CAMEL placed with its leading front corner touching the wall face x = 0.45 at heading `theta`.
fn camel_against_wall(theta: f64) -> u32 {
    let mut w = world();
    let spec = RobotSpec::camel();
    let Chassis::Rectangle { length, width } = spec.chassis else {
        unreachable!()
    };
    w.add_wall("wall", &common::wall_across_x(0.5)).unwrap();
    let reach = length / 2.0 * theta.cos() + width / 2.0 * theta.sin().abs();
    let (_, mut bus) = w
        .add_robot(
            "camel",
            &spec,
            Pose {
                x: 0.45 - reach,
                y: 0.0,
                theta,
            },
        )
        .unwrap();
    // Bumpers are sampled on the step that ends each 10 ms (RobotSpec::bumper_period).
    w.step_n(10).unwrap();
    bus.read_bumpers().unwrap().0
}

#[test]
fn camels_blade_closes_both_ends_only_within_atan_delta_over_w() {
    let spec = RobotSpec::camel();
    let Chassis::Rectangle { width, .. } = spec.chassis else {
        unreachable!()
    };
    let n = spec.switches.len();
    let travel = spec.switches[0].travel;
    let limit = (travel / width).atan();
    let mut widest = [0.0f64; 2];
    for (side, sign) in [(0, 1.0), (1, -1.0)] {
        for k in 0..=120 {
            let th = sign * (k as f64 * 0.05).to_radians();
            let m = camel_against_wall(th);
            let both = m & 1 != 0 && m & (1 << (n - 1)) != 0;
            if both {
                widest[side] = th.abs();
            }
            assert!(m != 0);
        }
    }
    println!(
        "CAMEL blade: both end switches closed up to {:.2}° / {:.2}° (atan(δ/w) = atan({:.1} mm / {:.0} mm) = {:.3}°)",
        widest[0].to_degrees(),
        widest[1].to_degrees(),
        travel * 1e3,
        width * 1e3,
        limit.to_degrees()
    );
    for wdt in widest {
        assert!(wdt <= limit && limit - wdt < 0.05f64.to_radians());
    }
    // Square to the wall, every switch of the blade is closed.
    assert_eq!(camel_against_wall(0.0), (1 << n) - 1);
}

#[test]
fn camel_drives_and_turns_against_its_tread_scrub() {
    let mut w = world();
    let spec = RobotSpec::camel().noiseless();
    let (id, bus) = w.add_robot("camel", &spec, Pose::default()).unwrap();
    let probe = bus.clone();
    let robot = Robot::new(bus);
    let (out, _) = run(&mut w, pin!(robot.translate().by(500.0)), 2000);
    assert_eq!(out, Ok(Outcome::Completed));
    let travelled = dist(Pose::default(), w.pose(id).unwrap());
    // Rotate by 90 and sample the rotation motor during the cruise (45°/s from 0.5 s to 2 s).
    let mut fut = pin!(robot.rotate().by(90.0));
    let mut cx = Context::from_waker(Waker::noop());
    let mut tick = 0;
    let mut cruise_effort = 0.0;
    let out = loop {
        if let Poll::Ready(o) = fut.as_mut().poll(&mut cx) {
            break o;
        }
        w.step_n(STEPS_PER_TICK).unwrap();
        tick += 1;
        if tick == 120 {
            cruise_effort = probe.motor(Axis::Rotation).effort;
        }
    };
    assert_eq!(out, Ok(Outcome::Completed));
    let turned = w.turned(id).unwrap().to_degrees();
    println!(
        "CAMEL: travelled {:.3} mm, turned {turned:.4}°, rotation torque at cruise {cruise_effort:.3} N·m (scrub {:.3} N·m)",
        travelled * 1e3,
        spec.turn_scrub
    );
    assert!((travelled - 0.5).abs() < 0.5e-3);
    assert!((turned - 90.0).abs() < 0.05);
    assert!((cruise_effort - spec.turn_scrub).abs() < 0.01 * spec.turn_scrub);
    assert_eq!(robot.with_bus(|b| b.sonar_count()), 0);
}

/// CAMEL pushing a box with one end of its blade at 35° off the face: the contact's friction,
/// at that end's 250 mm lever, turns it clockwise with a torque below what its tread scrub and
/// rotation servo hold together (μ_c · 225 N · 0.25 m ≈ 17 N·m against 15.7 + 31.4 N·m). The
/// heading stays put. (The scrub once acted only on the spin before the contacts' solve, so a
/// steady contact torque crept the heading by τ·dt/I a step, unseen by the servo: 1.6° in
/// this push.)
#[test]
fn camel_holds_its_heading_against_a_contact_torque_its_scrub_can_hold() {
    let mut w = world();
    let spec = RobotSpec::camel().noiseless();
    let Chassis::Rectangle { length, width } = spec.chassis else {
        unreachable!()
    };
    let boxed = w
        .add_object(
            "box",
            &ObjectSpec::new(
                Shape::Box {
                    width: 0.6,
                    depth: 1.2,
                },
                20.0,
            ),
            Pose::default(),
        )
        .unwrap();
    let theta = 35f64.to_radians();
    // The blade's right end 2 mm off the box's face x = −0.3.
    let reach = length / 2.0 * theta.cos() + width / 2.0 * theta.sin();
    let start = Pose {
        x: -0.3 - reach - 0.002,
        y: 0.0,
        theta,
    };
    let (id, bus) = w.add_robot("camel", &spec, start).unwrap();
    let robot = Robot::new(bus);
    let (out, _) = run(&mut w, pin!(robot.translate().by(150.0).vel(80.0)), 1000);
    let turned = w.turned(id).unwrap().to_degrees();
    let moved = w.pose(boxed).unwrap();
    println!(
        "CAMEL at 35°: {out:?}, heading turned {turned:+.3}°, box at ({:+.3}, {:+.3}) m, turned {:+.2}°",
        moved.x,
        moved.y,
        w.turned(boxed).unwrap().to_degrees()
    );
    assert_eq!(out, Ok(Outcome::Completed));
    assert!(moved.x > 0.05, "the push moved the box");
    assert!(turned.abs() < 0.2, "heading turned {turned}°");
}
