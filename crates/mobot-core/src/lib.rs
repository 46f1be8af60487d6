//! # mobot-core
//!
//! The control core of a mobile robot after MOBOT SCHEME, the infrastructure of the 1996 Cornell
//! report (section 6), in Rust: `no_std`, no `alloc`, bounded time per tick, so it could run on a
//! robot's microcontroller.
//!
//! - [`bus`]: one trait per capability (wheelbase, bumper ring, sonar ring, odometry, buttons
//!   and LEDs, clock), in embedded-hal style. A real base or the simulator implements them.
//! - [`Robot::translate`] and [`Robot::rotate`]: motions with Figure 14's keywords, defaulting
//!   from a per-robot table ([`Robot::set_default`]), ended by the combined termination
//!   predicate of Figure 13 ([`motion::Termination`]).
//! - [`impediment`]: the stall signal raised as an exception, trapped with
//!   [`Robot::tolerate_impediments`], the handler replaceable (Figure 17).
//! - [`cache`]: the write-through cache of wheelbase parameters (Figures 15-16).
//! - [`tasks`]: lightweight tasks polled once per tick, with sleep, signals, locks, and the
//!   parallel composition of circuits.
//!
//! ```
//! use mobot_core::{mock::MockBus, Robot, Outcome, units::Seconds};
//! use core::pin::pin;
//!
//! let robot = Robot::new(MockBus::new());
//! // (translate 'by 750)
//! let mut motion = pin!(robot.translate().by(750.0));
//! let result = mobot_core::testing::run_until_ready(&robot, motion.as_mut(), Seconds(0.01), 1000);
//! assert_eq!(result, Some(Ok(Outcome::Completed)));
//! ```
#![no_std]

pub mod bus;
pub mod cache;
pub mod defaults;
pub mod error;
pub mod events;
pub mod impediment;
pub mod mock;
pub mod motion;
pub mod predicate;
mod robot;
pub mod tasks;
pub mod testing;
pub mod units;

pub use cache::{BusStats, Cache};
pub use defaults::{DefaultKey, Defaults};
pub use error::{ArgError, MotionError, Problem, UnknownKey};
pub use events::Event;
pub use impediment::Handled;
pub use motion::{MotionKind, MotionStatus, OnExit, Outcome};
pub use predicate::{and, or};
pub use robot::{EVENT_CAPACITY, Robot};
pub use tasks::{Task, TaskExit, Tasks};
