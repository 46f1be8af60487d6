//! MECHANICS.md §4 "Quasi-static": when every pusher stops, the object stops within a few
//! millimetres and a fraction of a degree; a load inside the limit surface (80 % of it) moves it by
//! well under a millimetre in ten seconds; and (cross-check) a load outside it slides.

mod common;
use common::*;
use mobot_sim::{FrictionRegime, ObjectSpec, Pose, SeededStream, Shape, World, WorldConfig};

#[test]
fn object_stops_when_the_pusher_stops() {
    let v = 0.03;
    let mut rig = push_rig(1.0, 1.0, 0.2, 20.0, 0.5, 1.0, 1000.0);
    rig.world.set_pusher_velocity(rig.pusher, [v, 0.0]).unwrap();
    rig.world.run_for(0.5).unwrap();
    rig.world
        .set_pusher_velocity(rig.pusher, [0.0, 0.0])
        .unwrap();
    let p0 = rig.world.pose(rig.object).unwrap();
    let t0 = rig.world.turned(rig.object).unwrap();
    rig.world.run_for(1.0).unwrap();
    let p1 = rig.world.pose(rig.object).unwrap();
    let moved = ((p1.x - p0.x).powi(2) + (p1.y - p0.y).powi(2)).sqrt();
    let turned = (rig.world.turned(rig.object).unwrap() - t0).abs();
    let vel = rig.world.velocity(rig.object).unwrap();
    // Coasting from v against at least μ g·(something ≤ 1) is v²/(2 μ g) ≈ 0.09 mm; allow 1 mm.
    let coast = v * v / (2.0 * 0.5 * rig.world.gravity());
    println!(
        "after stop: moved {:.4} mm (free-coast estimate {:.4} mm), turned {:.5}°",
        moved * 1e3,
        coast * 1e3,
        turned.to_degrees()
    );
    assert!(moved < 1e-3, "moved {moved}");
    assert!(turned.to_degrees() < 0.1, "turned {turned}");
    assert_eq!(
        (vel.vx, vel.vy, vel.omega),
        (0.0, 0.0, 0.0),
        "not exactly at rest"
    );
    // Held (Stick) or with nothing left acting on it at all (Idle).
    let regime = rig.world.friction_regime(rig.object).unwrap();
    assert!(
        matches!(regime, FrictionRegime::Stick | FrictionRegime::Idle),
        "{regime:?}"
    );
}

/// Largest displacement of any footprint corner between two poses.
fn max_corner_motion(a: f64, b: f64, p0: Pose, p1: Pose) -> f64 {
    let corner = |p: Pose, x: f64, y: f64| {
        [
            p.x + p.theta.cos() * x - p.theta.sin() * y,
            p.y + p.theta.sin() * x + p.theta.cos() * y,
        ]
    };
    let mut m: f64 = 0.0;
    for (x, y) in [
        (-a / 2.0, -b / 2.0),
        (a / 2.0, -b / 2.0),
        (a / 2.0, b / 2.0),
        (-a / 2.0, b / 2.0),
    ] {
        let (c0, c1) = (corner(p0, x, y), corner(p1, x, y));
        m = m.max(((c1[0] - c0[0]).powi(2) + (c1[1] - c0[1]).powi(2)).sqrt());
    }
    m
}

#[test]
fn load_inside_the_limit_surface_does_not_creep() {
    let (a, b, mass) = (0.9, 0.6, 15.0);
    let mut rng = SeededStream::new(80);
    let mut worst: f64 = 0.0;
    for (case, cof) in [
        ("force", [0.0, 0.0]),
        ("torque", [0.0, 0.0]),
        ("combined", [0.0, 0.0]),
        ("force, offset cof", [0.12, -0.08]),
        ("combined, offset cof", [-0.1, 0.05]),
    ] {
        let mut w = World::new(WorldConfig::default()).unwrap();
        let mut spec = ObjectSpec::new(Shape::Box { width: a, depth: b }, mass);
        spec.cof_offset = cof;
        let id = w.add_object("o", &spec, Pose::default()).unwrap();
        let g = w.gravity();
        let fr = w.floor_friction(id).unwrap();
        let c = fr.support().centre_of_friction();
        // The load as a wrench about the centre of mass (at the origin), body = world frame here.
        let load = if case.starts_with("force") {
            let phi = rng.range(0.0, std::f64::consts::TAU);
            let f = [
                0.8 * fr.max_force(g) * phi.cos(),
                0.8 * fr.max_force(g) * phi.sin(),
            ];
            // Through the centre of friction: torque (c − com) × F.
            [f[0], f[1], c[0] * f[1] - c[1] * f[0]]
        } else if case == "torque" {
            [0.0, 0.0, 0.8 * fr.max_torque(g)]
        } else {
            // 80 % of a point on the limit surface: the sliding wrench of some twist, reversed.
            let xi = [
                rng.range(-1.0, 1.0),
                rng.range(-1.0, 1.0),
                rng.range(-2.0, 2.0),
            ];
            let f = fr.sliding_wrench(xi, g);
            [-0.8 * f[0], -0.8 * f[1], -0.8 * f[2]]
        };
        w.set_external_force(id, [load[0], load[1]], load[2])
            .unwrap();
        let p0 = w.pose(id).unwrap();
        w.run_for(10.0).unwrap();
        let p1 = w.pose(id).unwrap();
        let moved = max_corner_motion(a, b, p0, p1);
        println!(
            "{case}: load {load:?}, largest corner motion in 10 s: {:.6} mm",
            moved * 1e3
        );
        worst = worst.max(moved);
    }
    assert!(worst < 1e-4, "creep {worst} m");
}

#[test]
fn load_outside_the_limit_surface_slides_at_the_coulomb_rate() {
    // A pure force of 1.2 f_max through the centre of friction: the body translates with
    // acceleration (1.2 − 1)·μ g, so in t seconds it moves 0.1·μ g t².
    let (mu, t) = (0.5, 0.3);
    let mut w = World::new(WorldConfig::default()).unwrap();
    let mut spec = ObjectSpec::new(
        Shape::Box {
            width: 0.5,
            depth: 0.5,
        },
        10.0,
    );
    spec.floor_friction = mu;
    let id = w.add_object("o", &spec, Pose::default()).unwrap();
    let g = w.gravity();
    w.set_external_force(id, [1.2 * mu * 10.0 * g, 0.0], 0.0)
        .unwrap();
    w.run_for(t).unwrap();
    let p = w.pose(id).unwrap();
    let want = 0.5 * 0.2 * mu * g * t * t;
    println!(
        "slid {:.5} m, Coulomb {:.5} m, rotation {:e}",
        p.x, want, p.theta
    );
    assert!((p.x - want).abs() < 0.02 * want);
    assert!(p.y.abs() < 1e-6 && p.theta.abs() < 1e-6);
}
