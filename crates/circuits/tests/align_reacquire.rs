//! Figure 8's fallback: "If the robot fails to align after several rotates, it reacquires contact
//! by randomization". On the mock bus the side switch stays pressed whatever the robot does, so
//! every rotation fails and align must back off, turn at random (seeded) and come back, and in
//! the end give up rather than loop for ever.

use core::pin::pin;
use core::task::{Context, Poll, Waker};

use mobot_circuits::{AlignParams, Aligned, Rng, align};
use mobot_core::Robot;
use mobot_core::bus::{Axis, BumperMask, Drive};
use mobot_core::mock::MockBus;
use mobot_core::units::Seconds;

/// Runs align on the mock with switch 2 (bearing −67.5°, right) always pressed; returns the
/// outcome and every rotation the robot was told to make.
fn stuck_on_the_right(seed: u64) -> (Aligned, Vec<f32>, u32) {
    let mut bus = MockBus::new();
    bus.bumpers = BumperMask(1 << 2);
    let r = Robot::new(bus);
    let params = AlignParams::default();
    let mut rng = Rng::new(seed);
    let mut a = pin!(align(&r, &params, &mut rng));
    let mut cx = Context::from_waker(Waker::noop());
    let (mut turns, mut backs) = (Vec::new(), 0);
    let mut last_starts = 0;
    for _ in 0..200_000 {
        if let Poll::Ready(out) = a.as_mut().poll(&mut cx) {
            return (out.unwrap(), turns, backs);
        }
        r.with_bus(|b| {
            let m = b.inner_mut();
            if m.starts() != last_starts {
                last_starts = m.starts();
                match (
                    m.axis(Axis::Rotation).drive,
                    m.axis(Axis::Translation).drive,
                ) {
                    (Some(Drive::Distance(d)), _) => turns.push(d),
                    (_, Some(Drive::Distance(d))) if d < 0.0 => backs += 1,
                    _ => {}
                }
            }
            m.advance(Seconds(0.01));
        });
    }
    panic!("align never gave up");
}

#[test]
fn after_failed_rotations_align_reacquires_at_random_and_finally_gives_up() {
    let p = AlignParams::default();
    let (out, turns, backs) = stuck_on_the_right(1);
    assert_eq!(out, Aligned::Failed);
    assert_eq!(backs, p.reacquires, "one back-off per reacquire");
    // Every try turns toward the pressed switch (clockwise, by its bearing); between each block
    // of `tries` comes one random turn within ±reacquire_turn.
    let toward = turns.iter().filter(|&&t| (t + 67.5).abs() < 1e-3).count() as u32;
    assert_eq!(toward, p.tries * (p.reacquires + 1));
    let random: Vec<f32> = turns
        .iter()
        .copied()
        .filter(|&t| (t + 67.5).abs() >= 1e-3)
        .collect();
    assert_eq!(random.len() as u32, p.reacquires);
    assert!(
        random.iter().all(|t| t.abs() <= p.reacquire_turn),
        "{random:?}"
    );
    // Seeded: the same seed turns the same way, another seed otherwise.
    assert_eq!(stuck_on_the_right(1).1, turns);
    assert_ne!(stuck_on_the_right(2).1, turns);
}
