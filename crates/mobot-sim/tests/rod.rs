//! MECHANICS.md §4: a uniform rod of length 2L pushed perpendicular at distance x from its middle
//! rotates about the point of the rod at y = x − √(x² + L²); pushed at its end, y = −(√2 − 1)·L.
//!
//! The rod is a rectangle 10 mm wide and 1 m long (L = 0.5 m). The formula assumes a line of
//! support; a width w changes the friction moments by O(w²/L²) = 4·10⁻⁴, far below the 3 % asked.

mod common;
use common::*;
use mobot_sim::{GRIPPY, ObjectSpec, Pose, PusherSpec, Shape, World, WorldConfig};

#[test]
fn rod_pushed_at_its_end_pivots_at_the_far_side() {
    let (w, l) = (0.01, 0.5);
    let radius = 0.02;
    // As close to the end as the pusher disc allows (its centre on the rod's extent).
    let x_push = l - radius;
    let mut world = World::new(WorldConfig::default()).unwrap();
    let mut spec = ObjectSpec::new(
        Shape::Box {
            width: w,
            depth: 2.0 * l,
        },
        5.0,
    );
    spec.surface_friction = GRIPPY;
    let rod = world.add_object("rod", &spec, Pose::default()).unwrap();
    let p = world
        .add_pusher(
            "p",
            &PusherSpec {
                radius,
                friction: 1.0,
            },
            [-w / 2.0 - radius - 0.0005, x_push],
        )
        .unwrap();
    world.set_pusher_velocity(p, [0.04, 0.0]).unwrap();
    world.run_for(0.25).unwrap();
    let s0 = snap(&world, rod, p);
    world.run_for(0.25).unwrap();
    let s1 = snap(&world, rod, p);
    let m = measure(&s0, &s1);
    // Rotation centre in the rod's frame: the point with zero velocity, r = (−v_y/ω, v_x/ω).
    let cor = [-m.twist[1] / m.twist[2], m.twist[0] / m.twist[2]];
    let x = m.pusher_pos[1];
    let general = x - (x * x + l * l).sqrt();
    let end = -(2f64.sqrt() - 1.0) * l;
    println!("pivot at {cor:?} (push at x = {x:.4}); formula {general:.4}, end formula {end:.4}");
    println!(
        "error vs formula {:.4} L, vs end formula {:.4} L",
        (cor[1] - general).abs() / l,
        (cor[1] - end).abs() / l
    );
    assert!((cor[1] - general).abs() < 0.03 * l);
    assert!((cor[1] - end).abs() < 0.03 * l);
    // The pivot is on the rod.
    assert!(cor[0].abs() < 0.03 * l);
}
