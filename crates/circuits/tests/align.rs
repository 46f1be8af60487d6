//! The align experiment (report section 5.2, Figure 8): TOMMY approaches a heavy box's face from
//! up to ±60° off its normal and squares up; the final heading is within the bumper ring's bound
//! atan(δ/w) (the "accurate to within three degrees" of [JR93]) in at least 95 % of runs.

mod common;

use mobot_circuits::{AlignParams, Aligned, Rng, align};
use mobot_sim::{Pose, RING_SWITCHES, ROBOT_DIAMETER, RobotSpec, ring_align_angle};

const R: f64 = ROBOT_DIAMETER / 2.0;

struct Run {
    theta0: f64,
    final_theta: f64,
    outcome: Option<Aligned>,
}

/// One approach: the box's face at x = 0.5 m (normal along +x into the box), the robot 300 mm
/// from it, `offset` along it, heading `theta0` off the normal.
fn approach_and_align(seed: u64) -> Run {
    let mut pick = Rng::new(seed ^ 0xA11E);
    let theta0 = pick.uniform(-60.0, 60.0) as f64;
    let offset = pick.uniform(-0.3, 0.3) as f64;
    let (mut run, face, id) = common::fixed_face(
        seed,
        &RobotSpec::tommy(),
        Pose {
            x: common::FIXED_FACE_X - 0.3 - R,
            y: offset,
            theta: theta0.to_radians(),
        },
    );
    let outcome = common::spawn_keeping(&mut run, id, move |r| async move {
        let mut rng = Rng::new(seed);
        align(&r, &AlignParams::default(), &mut rng).await
    });
    run.run_for(60.0).unwrap();
    let body = run.body(id).unwrap();
    let heading = run.world().pose(body).unwrap().theta - run.world().pose(face).unwrap().theta;
    let final_theta = mobot_circuits::contact::wrap(heading.to_degrees() as f32) as f64;
    Run {
        theta0,
        final_theta,
        outcome: outcome.get(),
    }
}

#[test]
fn align_squares_up_within_the_bumper_bound_in_95_percent_of_approaches() {
    let spec = RobotSpec::tommy();
    let bound = ring_align_angle(R, RING_SWITCHES, spec.switches[0].travel).to_degrees();
    let runs: Vec<Run> = (0..40).map(approach_and_align).collect();
    let ok = runs
        .iter()
        .filter(|r| {
            matches!(r.outcome, Some(Aligned::Square { .. })) && r.final_theta.abs() <= bound
        })
        .count();
    let reacquired = runs
        .iter()
        .filter(|r| matches!(r.outcome, Some(Aligned::Square { reacquires, .. }) if reacquires > 0))
        .count();
    for r in &runs {
        println!(
            "from {:+6.1}°: {:?}, final {:+.2}°",
            r.theta0, r.outcome, r.final_theta
        );
    }
    println!(
        "align: {ok}/{} within ±{bound:.2}° ({} needed a random reacquire)",
        runs.len(),
        reacquired
    );
    let mean = runs.iter().map(|r| r.final_theta.abs()).sum::<f64>() / runs.len() as f64;
    common::experiment(
        "align, TOMMY, approaches up to ±60° off the normal",
        runs.len(),
        ok,
        &format!(
            "final |θ| ≤ {bound:.2}° (mean {mean:.2}°); {reacquired} needed a random reacquire"
        ),
        "Figure 8: align terminates with both front switches compressed",
    );
    assert!(ok * 100 >= 95 * runs.len(), "{ok}/{} aligned", runs.len());
    // Centred in the both-closed window rather than at its edge: far inside the bound on average.
    println!("mean |final θ| {mean:.2}°");
    assert!(
        mean < bound / 3.0,
        "mean |θ| {mean:.2}° is not centred in ±{bound:.2}°"
    );
}
