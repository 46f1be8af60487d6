//! Lightweight tasks (section 6: "light-weight processes (threads) implemented using
//! continuations"). Here a task is a future stored wherever its owner likes (no heap), and a
//! robot's [`Tasks`] polls each once per control tick, in a fixed order.

mod button;
mod compose;
mod executor;
mod output;
mod sync;
mod time;

pub use button::button_action;
pub use compose::{Either, Join, Race, join, race};
pub use executor::{Full, TaskId, TaskState, Tasks};
pub use output::{Fault, Task, TaskExit, TaskOutput};
pub use sync::{Lock, LockGuard, Signal, WaitUntil, wait_until};
pub use time::{NextTick, Sleep};
