//! MECHANICS.md §4: two pushers on one face at lateral offsets y₁ > y₂ moving along +x at speeds
//! v₁, v₂, both in contact, fix ω = (v₂ − v₁)/(y₁ − y₂).

use mobot_sim::{GRIPPY, ObjectSpec, Pose, PusherSpec, Shape, World, WorldConfig};

#[test]
fn two_pushers_fix_the_turning_rate() {
    let (a, b) = (1.0, 1.0);
    let radius = 0.02;
    let mut worst: f64 = 0.0;
    for (y1, y2, v1, v2, mu_c) in [
        (0.3, -0.3, 0.030, 0.036, 0.0),
        (0.35, -0.1, 0.040, 0.030, 0.0),
        (0.2, -0.4, 0.030, 0.034, 0.3),
    ] {
        let mut w = World::new(WorldConfig::default()).unwrap();
        let mut spec = ObjectSpec::new(Shape::Box { width: a, depth: b }, 20.0);
        spec.surface_friction = GRIPPY;
        let o = w.add_object("box", &spec, Pose::default()).unwrap();
        let x0 = -a / 2.0 - radius - 0.0005;
        let p1 = w
            .add_pusher(
                "p1",
                &PusherSpec {
                    radius,
                    friction: mu_c,
                },
                [x0, y1],
            )
            .unwrap();
        let p2 = w
            .add_pusher(
                "p2",
                &PusherSpec {
                    radius,
                    friction: mu_c,
                },
                [x0, y2],
            )
            .unwrap();
        w.set_pusher_velocity(p1, [v1, 0.0]).unwrap();
        w.set_pusher_velocity(p2, [v2, 0.0]).unwrap();
        w.run_for(0.3).unwrap();
        let th0 = w.turned(o).unwrap();
        let q0 = [body_pos(&w, o, p1), body_pos(&w, o, p2)];
        w.run_for(0.7).unwrap();
        let th1 = w.turned(o).unwrap();
        let q1 = [body_pos(&w, o, p1), body_pos(&w, o, p2)];
        let omega = (th1 - th0) / 0.7;
        // Contact points mid-window, along the face; the face normal has turned by θ, so each
        // pusher's normal speed is v cos θ (a 10⁻⁵ effect here, kept for honesty).
        let dy = 0.5 * ((q0[0][1] + q1[0][1]) - (q0[1][1] + q1[1][1]));
        let th = 0.5 * (th0 + th1);
        let want = (v2 - v1) * th.cos() / dy;
        // Both still touching: disc centres one radius (± 0.2 mm) off the face.
        for q in [q1[0], q1[1]] {
            assert!(
                (q[0] - (-a / 2.0 - radius)).abs() < 2e-4,
                "a pusher lost contact: {q:?}"
            );
        }
        let err = (omega - want).abs() / want.abs();
        println!(
            "y1 {y1} y2 {y2} v1 {v1} v2 {v2} mu_c {mu_c}: omega {omega:.6} want {want:.6} rel err {err:.4}"
        );
        worst = worst.max(err);
    }
    assert!(worst < 0.02, "{worst}");
}

fn body_pos(w: &World, o: mobot_sim::BodyId, p: mobot_sim::BodyId) -> [f64; 2] {
    let op = w.pose(o).unwrap();
    let pp = w.pose(p).unwrap();
    let (c, s) = (op.theta.cos(), op.theta.sin());
    let d = [pp.x - op.x, pp.y - op.y];
    [c * d[0] + s * d[1], -s * d[0] + c * d[1]]
}
