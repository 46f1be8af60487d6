//! MECHANICS.md §3: a sticking pusher on face x = −a/2 at offset e moves a uniform rectangle with
//! the "exact" quasi-static twist, which this test computes itself from the §1 integral.

#![allow(clippy::needless_range_loop)]

mod common;
use common::*;

/// (a, b, e) of the §3 rows and, only as a cross-check of our own integral, the table's "exact"
/// (v_x, v_y, ω).
const ROWS: [(f64, f64, f64, [f64; 3]); 5] = [
    (1.0, 1.0, 0.10, [0.9709, -0.1453, -0.2905]),
    (1.0, 1.0, 0.25, [0.8431, -0.3138, -0.6276]),
    (1.0, 1.0, 0.45, [0.6231, -0.4188, -0.8375]),
    (0.8, 2.0, 0.50, [0.6365, -0.2908, -0.7270]),
    (0.8, 2.0, 0.90, [0.4152, -0.2599, -0.6497]),
];

#[test]
fn our_integral_reproduces_the_table() {
    for (a, b, e, table) in ROWS {
        let (t, _) = exact_sticking(a, b, [-a / 2.0, e], [1.0, 0.0], [1.0, 0.0]);
        for k in 0..3 {
            let err = (t[k] - table[k]).abs() / table[k].abs();
            assert!(err < 0.005, "{a}×{b} e={e}: ours {t:?} vs table {table:?}");
        }
    }
    // And §2's closed form for c matches the quoted value for the square.
    assert!((c_rect(1.0, 1.0) - 0.382598).abs() < 1e-6);
}

/// The 14 × 14 default support reproduces the continuous friction wrench (§1 integral) to well
/// under 1 % over a spread of rotation centres, inside and outside the footprint.
#[test]
fn support_discretisation() {
    use mobot_sim::{ObjectSpec, Pose, Shape, World, WorldConfig};
    let mut worst: f64 = 0.0;
    for (a, b) in [(1.0, 1.0), (0.8, 2.0)] {
        let mut w = World::new(WorldConfig::default()).unwrap();
        let id = w
            .add_object(
                "o",
                &ObjectSpec::new(Shape::Box { width: a, depth: b }, 10.0),
                Pose::default(),
            )
            .unwrap();
        let fr = w.floor_friction(id).unwrap();
        for cor in [
            [0.0, 0.0],
            [-0.5, -0.1],
            [0.1, 0.3],
            [-0.4, -0.9],
            [0.0, -2.0],
            [3.0, 1.0],
        ] {
            // Rotation at ω = 1 about `cor`: velocity of the centre is ω × (0 − cor).
            let v = [cor[1], -cor[0], 1.0];
            let want = continuous_wrench(a, b, 0.5, 10.0, w.gravity(), v);
            let got = fr.sliding_wrench(v, w.gravity());
            let fmax = 0.5 * 10.0 * w.gravity();
            let scale = [fmax, fmax, fr.max_torque(w.gravity())];
            for k in 0..3 {
                worst = worst.max((got[k] - want[k]).abs() / scale[k]);
            }
        }
    }
    println!("discrete vs continuous wrench: worst error {worst:.5} of the limit");
    assert!(worst < 0.005, "{worst}");
}

#[test]
fn sticking_push_matches_exact_twist() {
    let v = 0.03; // m/s
    let mut worst: f64 = 0.0;
    for (a, b, e, _) in ROWS {
        let (_, ratio) = exact_sticking(a, b, [-a / 2.0, e], [1.0, 0.0], [1.0, 0.0]);
        // Enough pusher friction to stick with margin.
        let mu_c = (2.0 * ratio).max(1.0);
        let mut rig = push_rig(a, b, e, 20.0, 0.5, mu_c, 1000.0);
        rig.world.set_pusher_velocity(rig.pusher, [v, 0.0]).unwrap();
        rig.world.run_for(0.25).unwrap();
        let s0 = snap(&rig.world, rig.object, rig.pusher);
        rig.world.run_for(0.3).unwrap();
        let s1 = snap(&rig.world, rig.object, rig.pusher);
        let m = measure(&s0, &s1);
        let rc = [-a / 2.0, m.pusher_pos[1]];
        let (want, _) = exact_sticking(a, b, rc, m.pusher_dir, [1.0, 0.0]);
        let mut row_worst: f64 = 0.0;
        for k in 0..3 {
            row_worst = row_worst.max((m.twist[k] - want[k]).abs() / want[k].abs());
        }
        println!(
            "{a}×{b} e={e}: measured {:?} exact {:?} worst rel err {:.4} (mu_c {mu_c:.2})",
            m.twist, want, row_worst
        );
        worst = worst.max(row_worst);
    }
    println!("worst relative error {worst:.4}");
    assert!(worst < 0.03, "worst relative error {worst}");
}

/// The same check on the couch preset's footprint (pushed on its long side near one end, the
/// ASYNC-ONLINE situation), whose slow rotation tests the explicit friction branch's stability.
#[test]
fn couch_pushed_near_its_end_matches_exact_twist() {
    let [len, depth] = mobot_sim::COUCH_SIZE;
    // Long axis along y so that the pushed face is x = −a/2.
    let (a, b, e) = (depth, len, 0.8);
    let (_, ratio) = exact_sticking(a, b, [-a / 2.0, e], [1.0, 0.0], [1.0, 0.0]);
    let mut rig = push_rig(a, b, e, 30.0, 0.5, (2.0 * ratio).max(1.0), 1000.0);
    rig.world
        .set_pusher_velocity(rig.pusher, [0.03, 0.0])
        .unwrap();
    rig.world.run_for(0.3).unwrap();
    let s0 = snap(&rig.world, rig.object, rig.pusher);
    rig.world.run_for(0.3).unwrap();
    let s1 = snap(&rig.world, rig.object, rig.pusher);
    let m = measure(&s0, &s1);
    let (want, _) = exact_sticking(a, b, [-a / 2.0, m.pusher_pos[1]], m.pusher_dir, [1.0, 0.0]);
    let worst = (0..3)
        .map(|k| (m.twist[k] - want[k]).abs() / want[k].abs())
        .fold(0.0, f64::max);
    println!(
        "couch: measured {:?} exact {:?} worst rel err {worst:.4}",
        m.twist, want
    );
    assert!(worst < 0.03);
}
