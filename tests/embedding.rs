//! The embedding example (`examples/byte_bus`): mobot-core and the circuits on a bus of the
//! user's own, a byte protocol to a stand-in base. Its modules are compiled here as they are.

#[path = "../examples/byte_bus/base.rs"]
mod base;
#[path = "../examples/byte_bus/host.rs"]
mod host;
#[path = "../examples/byte_bus/protocol.rs"]
mod protocol;
#[path = "../examples/byte_bus/run.rs"]
mod run;
#[path = "../examples/byte_bus/stand_in.rs"]
mod stand_in;
#[path = "../examples/byte_bus/wire.rs"]
mod wire;

use mobot_circuits::{
    AlignParams, AsyncOnlineParams, AsyncStep, Rng, align, async_online_observed,
};
use mobot_core::bus::{Axis, BumperRing, Drive, Error, ErrorKind, Wheelbase};
use mobot_core::units::SwitchId;

use host::LinkError;
use protocol::Nak;
use stand_in::FixedBox;

/// A 1000 × 600 mm box whose near face (x = 550 mm) faces a robot at the origin.
const OBSTACLE: FixedBox = FixedBox {
    min: [550.0, -300.0],
    max: [1550.0, 300.0],
};

#[test]
fn the_layout_crosses_the_line() {
    let (robot, _) = run::connect([0.0, 0.0, 0.0], OBSTACLE).unwrap();
    robot.with_bus(|b| {
        assert_eq!(b.switch_count() as usize, stand_in::SWITCHES);
        for i in 0..stand_in::SWITCHES {
            // Sent as hundredths of a degree.
            let sent = b.switch_bearing(SwitchId(i as u8)).0;
            assert!(
                (sent - stand_in::switch_bearing(i)).abs() <= 0.005,
                "switch {i}"
            );
        }
    });
}

#[test]
fn align_squares_up_over_the_byte_bus_from_every_approach() {
    // A face 2.4 m wide, so that every approach up to ±50° meets it.
    let wall = FixedBox {
        min: [550.0, -1200.0],
        max: [1550.0, 1200.0],
    };
    let bound = stand_in::align_bound();
    assert!(
        (bound - 3.0).abs() < 0.01,
        "δ is chosen for a 3° bound: {bound}"
    );
    let mut squared = 0;
    let headings: Vec<f32> = (-10..=10).map(|k| k as f32 * 5.0).collect();
    for (i, &h) in headings.iter().enumerate() {
        let (robot, base) = run::connect([0.0, 0.0, h], wall).unwrap();
        let out = run::drive(
            &base,
            align(&robot, &AlignParams::default(), &mut Rng::new(i as u64)),
            90.0,
        );
        let heading = base.borrow().body.pose[2];
        let square = matches!(out, Some(Ok(mobot_circuits::Aligned::Square { .. })));
        // The face normal is along −x: square means heading ≈ 0.
        if square && heading.abs() <= bound {
            squared += 1;
        }
        println!("from {h:+.0}°: {out:?}, heading {heading:+.2}°");
    }
    println!(
        "align on the byte bus: {squared}/{} within ±{bound:.2}°",
        headings.len()
    );
    // A row of EXPERIMENTS.md (scripts/experiments).
    println!(
        "EXPERIMENT\tembedding: align over the byte bus\t{}\t{squared}\tfinal |θ| ≤ {bound:.2}° \
         from ±50°\tsection 6.2.2: the robot's program reaches its modules over a serial link",
        headings.len()
    );
    assert_eq!(squared, headings.len());
}

#[test]
fn async_online_loop_runs_round_a_box_that_does_not_move() {
    let (robot, base) = run::connect([0.0, 0.0, 10.0], OBSTACLE).unwrap();
    let mut steps = Vec::new();
    let out = run::drive(
        &base,
        async_online_observed(&robot, &AsyncOnlineParams::default(), |s| steps.push(s)),
        120.0,
    );
    assert!(
        out.is_none(),
        "the protocol runs for ever unless the bus fails: {out:?}"
    );
    let tracked = steps
        .iter()
        .filter(|s| matches!(s, AsyncStep::Tracked(_)))
        .count();
    let grazed = steps
        .iter()
        .filter(|s| matches!(s, AsyncStep::Grazed(_)))
        .count();
    let spun = steps
        .iter()
        .filter(|s| matches!(s, AsyncStep::Spun(true)))
        .count();
    println!(
        "{} steps: {tracked} push-tracks, {grazed} grazes, {spun} spins: {steps:?}",
        steps.len()
    );
    assert!(tracked >= 3 && grazed >= 3 && spun >= 1, "{steps:?}");
    // Every bus call was one request and one reply, each at least sync, length, command, CRC.
    let line = robot.with_bus(|b| b.inner().stats());
    assert!(line.requests > 1000, "{line:?}");
    assert!(line.sent >= 4 * line.requests as u64 && line.received >= 4 * line.requests as u64);
    // It went round at least one corner: it now faces another face of the box.
    let body = &base.borrow().body;
    assert!(body.obstacle.distance([body.pose[0], body.pose[1]]) < stand_in::RADIUS + 300.0);
    assert!(body.pose[2].abs() > 45.0, "heading {}", body.pose[2]);
}

#[test]
fn a_flipped_bit_is_a_checksum_error_and_the_next_call_works() {
    let (robot, _) = run::connect([0.0, 0.0, 0.0], OBSTACLE).unwrap();
    for at in 0..7 {
        robot.with_bus(|b| b.inner_mut().line_mut().corrupt_in = Some(at));
        let err = robot
            .read_bumpers()
            .expect_err("a corrupted reply is refused");
        assert!(
            matches!(
                err,
                LinkError::BadChecksum | LinkError::Timeout | LinkError::Garbled
            ),
            "byte {at}: {err:?}"
        );
        assert!(
            robot.read_bumpers().is_ok(),
            "after a bad reply at byte {at}"
        );
    }
}

#[test]
fn the_base_refuses_what_it_cannot_do_and_the_error_says_which_kind() {
    let (robot, _) = run::connect([0.0, 0.0, 0.0], OBSTACLE).unwrap();
    robot.with_bus(|b| {
        let bus = b.inner_mut();
        let err = bus.start(Axis::Rotation, Drive::Compliant).unwrap_err();
        assert_eq!(err, LinkError::Refused(Nak::NotSupported));
        assert_eq!(err.kind(), ErrorKind::NotSupported);
        let err = bus
            .start(Axis::Translation, Drive::Distance(f32::NAN))
            .unwrap_err();
        assert_eq!(err.kind(), ErrorKind::InvalidArgument);
    });
}

#[test]
fn a_compliant_rotation_is_refused_through_the_motion_keyword() {
    let (robot, base) = run::connect([0.0, 0.0, 0.0], OBSTACLE).unwrap();
    let out = run::drive(&base, robot.rotate().compliant(0.0), 1.0);
    match out {
        Some(Err(mobot_core::MotionError::Bus(e))) => assert_eq!(e.kind(), ErrorKind::NotSupported),
        other => panic!("expected NotSupported, got {other:?}"),
    }
    assert!(!robot.is_busy(Axis::Rotation), "the axis is free again");
    // A free translation the base can do: it ends once pushed (here: by nothing, so never).
    let out = run::drive(&base, robot.translate().compliant(0.0).by(10.0), 0.5);
    assert!(out.is_none(), "{out:?}");
}
