//! Spin (Figure 6b) in the loop of Figure 6a: push-track until the end of the face, spin around
//! the corner onto the next face, push-track again, for 150 s on seeds 0-4. What is asserted:
//! every spin after a contact break reacquires contact, and each run makes at least two. What
//! is printed: how far the box turned, which may be either way (a spin can put the robot on the
//! short face near its right end, where sliding left pushes the box along and turns it
//! counter-clockwise first). Turning one way for ever is ASYNC-ONLINE's job, with graze, and is
//! not claimed here.
//!
//! Rerun: `cargo test -p mobot-circuits --test spin -- --nocapture`. It writes no
//! `EXPERIMENTS.md` row; earlier turns are in `docs/notes/circuits-history.md`.

mod common;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{PushTrackParams, Rng, Slide, SpinParams, Tracked, push_track, spin};
use mobot_sim::{Pose, ROBOT_DIAMETER};

const R: f64 = ROBOT_DIAMETER / 2.0;

/// Returns the box's rotation (degrees) after `seconds`, and how many spins reacquired contact
/// and how many did not.
fn reorient(seed: u64, seconds: f64) -> (f64, u32, u32) {
    let mut pick = Rng::new(seed ^ 0x5917);
    let y = pick.uniform(-0.3, 0.3) as f64;
    let (mut run, boxed, id) = common::box_and_tommy(
        seed,
        [0.6, 1.2],
        20.0,
        Pose::default(),
        Pose {
            x: -0.3 - R - 0.002,
            y,
            theta: 0.0,
        },
    );
    let (ok, missed) = (Rc::new(Cell::new(0u32)), Rc::new(Cell::new(0u32)));
    let (o, m) = (ok.clone(), missed.clone());
    run.spawn(id, move |r| async move {
        let mut rng = Rng::new(seed);
        let (track, around) = (PushTrackParams::default(), SpinParams::default());
        loop {
            if push_track(&r, &track, &mut rng).await? == Tracked::ContactBreak {
                if spin(&r, Slide::Left, &around).await? {
                    o.set(o.get() + 1);
                } else {
                    m.set(m.get() + 1);
                    return Ok::<(), mobot_core::MotionError<core::convert::Infallible>>(());
                }
            }
        }
    })
    .unwrap();
    run.run_for(seconds).unwrap();
    (
        run.world().turned(boxed).unwrap().to_degrees(),
        ok.get(),
        missed.get(),
    )
}

#[test]
fn after_every_contact_break_spin_reacquires_contact() {
    for seed in 0..5 {
        let (turned, ok, missed) = reorient(seed, 150.0);
        println!(
            "seed {seed}: box turned {turned:+.0}° in 150 s, {ok} spins reacquired contact, {missed} did not"
        );
        assert_eq!(missed, 0, "seed {seed}: a spin found no face");
        assert!(ok >= 2, "seed {seed}: only {ok} spins in 150 s");
    }
}
