//! Mason's voting theorem (1986): the push line and the two edges of the contact friction cone
//! each vote for a sense of rotation by which side of the centre of friction they pass; when the
//! vote is unanimous, the pushed body turns that way.

mod common;
use common::*;
use mobot_sim::SeededStream;

#[test]
fn unanimous_votes_predict_the_sense_of_rotation() {
    let mut rng = SeededStream::new(0x0005_0715_1986);
    let (mut unanimous, mut agreed, mut majority_ok, mut decided) = (0, 0, 0, 0);
    for trial in 0..500 {
        let a = rng.range(0.3, 1.2);
        let b = rng.range(0.3, 1.2);
        let cof = [rng.range(-0.15, 0.15) * a, rng.range(-0.15, 0.15) * b];
        let mu_s = rng.range(0.3, 0.7);
        let e = rng.range(-0.4, 0.4) * b;
        let mu_c = rng.range(0.0, 1.2);
        let phi = rng.range(-60.0f64, 60.0).to_radians();
        let dir = [phi.cos(), phi.sin()];
        let mut rig = oblique_rig(a, b, cof, mu_s, e, mu_c, dir, 0.03);
        rig.world.run_for(0.12).unwrap();
        let th0 = rig.world.turned(rig.object).unwrap();
        // The vote, at the contact as it is now (object frame).
        let p = pusher_in_body(&rig);
        let rc = [-a / 2.0, p[1]];
        let c = rig
            .world
            .floor_friction(rig.object)
            .unwrap()
            .support()
            .centre_of_friction();
        let arm = [rc[0] - c[0], rc[1] - c[1]];
        let o = rig.world.pose(rig.object).unwrap();
        let (co, so) = (o.theta.cos(), o.theta.sin());
        let d_body = [co * dir[0] + so * dir[1], -so * dir[0] + co * dir[1]];
        let half = mu_c.atan();
        let edges = [[half.cos(), half.sin()], [half.cos(), -half.sin()]];
        let lines = [d_body, edges[0], edges[1]];
        let moments: Vec<f64> = lines.iter().map(|u| cross(arm, *u)).collect();
        rig.world.run_for(0.15).unwrap();
        let turn = rig.world.turned(rig.object).unwrap() - th0;
        // A line through (or within 5 mm of) the centre of friction casts no clear vote.
        let clear = moments.iter().all(|m| m.abs() > 0.005);
        let sum: i32 = moments.iter().map(|m| m.signum() as i32).sum();
        if clear && turn.abs() > 1e-5 {
            decided += 1;
            if (sum > 0) == (turn > 0.0) {
                majority_ok += 1;
            }
        }
        if clear && sum.abs() == 3 {
            unanimous += 1;
            let ok = turn.signum() == sum.signum() as f64 && turn.abs() > 1e-6;
            if ok {
                agreed += 1;
            } else {
                println!(
                    "trial {trial}: votes {moments:?} but turned {turn:e} (a {a:.3} b {b:.3} e {e:.3} mu_c {mu_c:.2} phi {:.1}°)",
                    phi.to_degrees()
                );
            }
        }
    }
    println!(
        "500 contacts: {unanimous} unanimous, {agreed} of them agreed; majority rule held in {majority_ok}/{decided} clear cases"
    );
    assert!(
        unanimous >= 100,
        "too few unanimous votes to mean anything: {unanimous}"
    );
    assert_eq!(agreed, unanimous);
}
