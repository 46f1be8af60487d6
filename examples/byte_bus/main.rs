//! Embedding mobot-core and the circuits on a robot of your own: a bus implemented over a simple
//! byte protocol to a base (here a stand-in base in the same process, a kinematic disc before a
//! box too heavy to move), then `align` and ASYNC-ONLINE's loop run on it unchanged.
//!
//! ```text
//! cargo run --example byte_bus
//! ```
//!
//! `protocol.rs` (frames and CRC) and `host.rs` (the bus traits over a [`host::Line`]) are what
//! someone with a real robot writes; `base.rs`, `stand_in.rs` and `wire.rs` stand in for the
//! robot.

mod base;
mod host;
mod protocol;
mod run;
mod stand_in;
mod wire;

use mobot_circuits::{AlignParams, AsyncOnlineParams, Rng, align, async_online_observed};

use stand_in::FixedBox;

fn main() {
    // A 1000 × 600 mm box whose near face is 400 mm ahead; the robot 25° off its normal.
    let obstacle = FixedBox {
        min: [550.0, -300.0],
        max: [1550.0, 300.0],
    };
    let (robot, base) = run::connect([0.0, 0.0, 25.0], obstacle).expect("the base answers");
    let aligned = run::drive(
        &base,
        align(&robot, &AlignParams::default(), &mut Rng::new(1)),
        60.0,
    );
    let heading = base.borrow().body.pose[2];
    println!(
        "align: {aligned:?}; heading now {heading:.2}° off the face normal (bound ±{:.2}°)",
        stand_in::align_bound()
    );
    let mut steps = Vec::new();
    let _ = run::drive(
        &base,
        async_online_observed(&robot, &AsyncOnlineParams::default(), |s| steps.push(s)),
        120.0,
    );
    println!("ASYNC-ONLINE's loop, 120 s against a box that does not move:");
    for s in &steps {
        println!("  {s:?}");
    }
    // A noisy line: a flipped bit in a reply is caught by its checksum, and the call says so.
    robot.with_bus(|b| b.inner_mut().line_mut().corrupt_in = Some(3));
    println!(
        "a bumper read with one bit flipped: {:?}",
        robot.read_bumpers()
    );
    let stats = robot.with_bus(|b| b.inner().stats());
    println!(
        "the line: {} requests, {} bytes sent, {} received",
        stats.requests, stats.sent, stats.received
    );
}
