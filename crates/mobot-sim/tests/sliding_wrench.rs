//! The fast-sliding wrench is computed in f32 SIMD lanes: it must equal the f64 sum
//! `−Σ μ m g w_i û_i` over the support, and stay homogeneous of degree 0 in the twist from
//! creeping to absurd speeds (the f32 pass must neither underflow nor overflow).

use mobot_sim::{ObjectSpec, Pose, Shape, World, WorldConfig};

/// The wrench summed directly in f64 from the support's points and weights.
fn reference(fr: &mobot_sim::FloorFriction, v: [f64; 3], g: f64) -> [f64; 3] {
    let com = fr.centre_of_mass();
    let mass_g = fr.max_force(g) / fr.mu(); // m·g
    let mut f = [0.0; 3];
    for (p, w) in fr.support().points().iter().zip(fr.support().weights()) {
        let r = [p[0] - com[0], p[1] - com[1]];
        let u = [v[0] - v[2] * r[1], v[1] + v[2] * r[0]];
        let n = (u[0] * u[0] + u[1] * u[1]).sqrt();
        if n == 0.0 {
            continue;
        }
        let c = fr.mu() * mass_g * w / n;
        f[0] -= c * u[0];
        f[1] -= c * u[1];
        f[2] += r[0] * (-c * u[1]) - r[1] * (-c * u[0]);
    }
    f
}

#[test]
fn f32_lanes_match_the_f64_sum_at_every_scale() {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let couch = w
        .add_object(
            "couch",
            &ObjectSpec::new(Shape::Couch, 30.0),
            Pose::default(),
        )
        .unwrap();
    let g = w.gravity();
    let fr = w.floor_friction(couch).unwrap();
    let limits = [fr.max_force(g), fr.max_force(g), fr.max_torque(g)];
    let p0 = fr.support().points()[0];
    let com = fr.centre_of_mass();
    let twists = [
        [1.0, 0.0, 0.0],                            // pure translation
        [0.0, 0.0, 1.0],                            // spin about the centre of mass
        [0.3, -0.2, 0.7],                           // a general twist
        [-0.05, 0.4, -2.0],                         // rotation centre inside the footprint
        [(p0[1] - com[1]), -(p0[0] - com[0]), 1.0], // rotation about a support point
    ];
    let mut worst: f64 = 0.0;
    for v in twists {
        let want = reference(fr, v, g);
        for scale in [1e-20, 1e-6, 1.0, 1e3, 1e12] {
            let vs = [v[0] * scale, v[1] * scale, v[2] * scale];
            let got = fr.sliding_wrench(vs, g);
            for k in 0..3 {
                assert!(got[k].is_finite(), "v {vs:?}: {got:?}");
                worst = worst.max((got[k] - want[k]).abs() / limits[k]);
            }
        }
    }
    println!("f32 lanes vs f64 sum: worst error {worst:.2e} of the limit");
    assert!(worst < 1e-5, "{worst}");
    assert_eq!(fr.sliding_wrench([0.0; 3], g), [0.0; 3], "at rest");
}
