//! Peshkin & Sanderson (1988): with a frictionless pusher, support within radius a of the centre of
//! friction and the line of force at distance d from it, the body turns at least d/(a² + d²)
//! radians per unit of pusher advance.

mod common;
use common::*;
use mobot_sim::SeededStream;

#[test]
fn frictionless_pushes_turn_at_least_peshkins_bound() {
    let mut rng = SeededStream::new(0x9E5C_1988);
    let mut worst_ratio = f64::INFINITY;
    let mut n = 0;
    for _ in 0..200 {
        let a = rng.range(0.3, 1.2);
        let b = rng.range(0.3, 1.2);
        let cof = [rng.range(-0.15, 0.15) * a, rng.range(-0.15, 0.15) * b];
        let e = rng.range(-0.42, 0.42) * b;
        let mut rig = oblique_rig(a, b, cof, 0.5, e, 0.0, [1.0, 0.0], 0.03);
        rig.world.run_for(0.12).unwrap();
        let s0 = snap(&rig.world, rig.object, rig.pusher);
        let p0 = pusher_in_body(&rig);
        rig.world.run_for(0.15).unwrap();
        let s1 = snap(&rig.world, rig.object, rig.pusher);
        let p1 = pusher_in_body(&rig);
        let m = measure(&s0, &s1);
        // Frictionless: the force is along the face normal (+x in the object frame) through the
        // contact point, so d = |y_contact − y_cof|, taken mid-window. "Advance" is along the normal.
        let fr = rig.world.floor_friction(rig.object).unwrap();
        let c = fr.support().centre_of_friction();
        let radius = fr.support().radius_about_cof();
        let d = (0.5 * (p0[1] + p1[1]) - c[1]).abs();
        let bound = d / (radius * radius + d * d);
        let normal_advance = m.pusher_dir[0];
        let rate = m.twist[2].abs() / normal_advance;
        if d > 0.01 {
            n += 1;
            worst_ratio = worst_ratio.min(rate / bound);
        }
    }
    println!("{n} pushes with d > 1 cm: smallest turning rate / Peshkin bound = {worst_ratio:.4}");
    assert!(n > 150);
    assert!(
        worst_ratio >= 0.99,
        "turning rate below Peshkin's bound: ratio {worst_ratio}"
    );
}
