//! Driving a program on the byte bus: the control loop a robot's computer runs (poll the
//! program once per 10 ms tick), with the stand-in base's time advanced between ticks.

use std::cell::RefCell;
use std::future::Future;
use std::pin::pin;
use std::rc::Rc;
use std::task::{Context, Poll, Waker};

use mobot_core::Robot;

use crate::base::Base;
use crate::host::{ByteBus, LinkError};
use crate::stand_in::{FixedBox, StandIn};
use crate::wire::Loopback;

/// The control period, s.
pub const TICK: f32 = 0.01;

/// A robot on the byte line.
pub type ByteRobot = Robot<ByteBus<Loopback>>;

/// A robot whose bus is the byte line to a stand-in base at `pose` (x, y mm, heading degrees)
/// before `obstacle`; and the base, to advance its time and look at its body.
pub fn connect(
    pose: [f32; 3],
    obstacle: FixedBox,
) -> Result<(ByteRobot, Rc<RefCell<Base>>), LinkError> {
    let base = Rc::new(RefCell::new(Base::new(StandIn::new(pose, obstacle))));
    let line = Loopback {
        base: base.clone(),
        corrupt_in: None,
    };
    Ok((Robot::new(ByteBus::connect(line)?), base))
}

/// Runs `program` tick by tick for at most `seconds`; its output if it ended.
pub fn drive<F: Future>(base: &RefCell<Base>, program: F, seconds: f32) -> Option<F::Output> {
    let mut program = pin!(program);
    let mut cx = Context::from_waker(Waker::noop());
    for _ in 0..(seconds / TICK).ceil() as u32 {
        if let Poll::Ready(out) = program.as_mut().poll(&mut cx) {
            return Some(out);
        }
        base.borrow_mut().body.advance(TICK);
    }
    None
}
