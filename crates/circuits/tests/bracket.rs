//! The active orientation sensor (`bracket_theta`, section 5.1's "the relative orientation
//! sensor is implemented by using the circuit (align)"): a TOMMY pressed against a heavy box's
//! face at a seeded angle within ±6° of its normal reads the face normal's bearing by sweeping
//! its front pair's window edge to edge. Compared against the world's ground truth (the box's
//! and the robot's true headings), with the robot's own encoder noise: the reading is within a
//! fraction of a degree, where the ring read as it stands (`measure_theta`) only says 0 within
//! the window's ±3° and 15° beyond it; and the robot ends on the heading it started with.

mod common;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{BracketParams, Rng, bracket_window, measure_theta};
use mobot_core::units::Seconds;
use mobot_sim::{Pose, RING_SWITCHES, ROBOT_DIAMETER, RobotSpec, ring_align_angle};

const R: f64 = ROBOT_DIAMETER / 2.0;

struct Reading {
    truth: f64,
    bracket: Option<f64>,
    half_width: Option<f64>,
    ring: Option<f64>,
    heading_change: f64,
}

/// One reading: the box's face at x = 0.5 m (normal along +x into the box), the robot's rim
/// 0.5 mm from it with its heading `off` degrees from the normal.
fn read(seed: u64) -> Reading {
    let mut pick = Rng::new(seed ^ 0xB7AC);
    let off = pick.uniform(-6.0, 6.0) as f64;
    let offset = pick.uniform(-0.3, 0.3) as f64;
    let (mut run, face, id) = common::fixed_face(
        seed,
        &RobotSpec::tommy(),
        Pose {
            x: common::FIXED_FACE_X - R - 0.0005,
            y: offset,
            theta: off.to_radians(),
        },
    );
    let ring = Rc::new(Cell::new(None));
    let ring_seen = ring.clone();
    let got = common::spawn_keeping(&mut run, id, move |r| async move {
        // The bumpers are first read at the end of the first physics step.
        r.sleep(Seconds(0.05)).await?;
        ring_seen.set(Some(measure_theta(&r).unwrap().map(|d| d.0 as f64)));
        bracket_window(&r, &BracketParams::default()).await
    });
    let body = run.body(id).unwrap();
    let start = run.world().pose(body).unwrap().theta;
    run.run_for(10.0).unwrap();
    let end = run.world().pose(body).unwrap().theta;
    let face_theta = run.world().pose(face).unwrap().theta;
    let window = got.get().expect("bracket_window ended");
    Reading {
        // The normal's bearing from the heading the robot started with.
        truth: (face_theta - start).to_degrees(),
        bracket: window.map(|w| w.normal.0 as f64),
        half_width: window.map(|w| w.half_width.0 as f64),
        ring: ring.get().flatten(),
        heading_change: (end - start).to_degrees(),
    }
}

#[test]
fn bracket_reads_the_face_normal_to_a_fraction_of_a_degree() {
    let readings: Vec<Reading> = (0..20).map(read).collect();
    let travel = RobotSpec::tommy().switches[0].travel;
    // The front pair's window on a ring: closed while the normal is within this of the heading.
    let half_width = ring_align_angle(R, RING_SWITCHES, travel).to_degrees();
    let mut worst: f64 = 0.0;
    let mut worst_ring: f64 = 0.0;
    for r in &readings {
        let b = r
            .bracket
            .expect("a normal within the sweep's reach is read");
        println!(
            "truth {:+6.2}°: bracket {:+6.2}° (window ±{:.2}°), ring {:?}, heading change {:+.3}°",
            r.truth,
            b,
            r.half_width.unwrap(),
            r.ring,
            r.heading_change
        );
        worst = worst.max((b - r.truth).abs());
        if let Some(ring) = r.ring {
            worst_ring = worst_ring.max((ring - r.truth).abs());
        }
        // The two edges lie the window's half-width either side of the normal: at most the
        // geometry's atan(δ/w) for a rim on the face, a little less with the rim 0.5 mm off it.
        let hw = r.half_width.unwrap();
        assert!(
            hw > 0.5 * half_width && hw <= half_width + 0.2,
            "half-width {hw:.2}° against the geometry's {half_width:.2}°"
        );
        assert!(
            r.heading_change.abs() <= 0.5,
            "the sweep did not come back: heading changed by {:.2}°",
            r.heading_change
        );
    }
    println!(
        "bracket: worst error {worst:.2}° over {} readings; ring as it stands: worst {worst_ring:.2}°",
        readings.len()
    );
    // Each edge is read to one control tick of the sweep (10°/s × 10 ms = 0.1°), plus the
    // rotation encoder's noise over a few degrees of turning.
    assert!(worst <= 0.5, "bracket error up to {worst:.2}°");
    assert!(
        worst_ring >= 4.0 * worst,
        "the ring alone: {worst_ring:.2}°"
    );
}
