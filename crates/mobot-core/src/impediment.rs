//! Impediments as exceptions (section 6.3, Figure 17).
//!
//! "A global variable called `impediment-handler` is ... called when the motion control system
//! detects the impediment condition." Here it is a per-robot function. The default stops the
//! motors and raises: the motion returns [`MotionError::Impediment`](crate::MotionError) with
//! the motion's status, the report's entry into the debugger. [`tolerate_impediments`] replaces
//! it, for the duration of its body, with one that makes the motion return
//! [`Outcome::Impediment`](crate::Outcome), the report's `'impediment`.

use core::cell::Cell;
use core::future::Future;
use core::pin::Pin;
use core::task::{Context, Poll};

use pin_project_lite::pin_project;

use crate::motion::MotionStatus;

/// What an impediment handler decides. The motion's axis is stopped in every case.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: section 6.3 and Figure 17.
pub enum Handled {
    /// Raise: the motion fails with `MotionError::Impediment(status)` (the default).
    Raise,
    /// Trap: the motion returns `Outcome::Impediment`.
    Tolerate,
    /// Trap with a value of the handler's own: the motion returns `Outcome::Handled(value)`.
    Value(i32),
}

/// An impediment handler: given the motion's status, decides what the motion returns.
///
/// Report: section 6.3 (`impediment-handler`).
pub type ImpedimentHandler = fn(&MotionStatus) -> Handled;

/// The default handler: raise.
///
/// Report: section 6.3 and Figure 17 Example 2.
pub fn raise(_: &MotionStatus) -> Handled {
    Handled::Raise
}

pin_project! {
    /// A future that runs `body` with impediments tolerated (see [`tolerate_impediments`]).
    #[must_use = "futures do nothing unless awaited"]
    ///
    /// Report: Figure 17 Example 3.
    pub struct Tolerate<'r, F> {
        depth: &'r Cell<u16>,
        #[pin]
        body: F,
    }
}

/// Figure 17 Example 3, `(tolerate-impediments (translate))`: while `body` is being polled, any
/// impediment of this robot's motions is trapped and returned as `Outcome::Impediment`.
///
/// The extent is exactly `body`'s polls, so other tasks of the same robot keep the normal
/// handler even while `body` waits between ticks.
pub fn tolerate_impediments<F: Future>(depth: &Cell<u16>, body: F) -> Tolerate<'_, F> {
    Tolerate { depth, body }
}

impl<F: Future> Future for Tolerate<'_, F> {
    type Output = F::Output;
    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<F::Output> {
        let this = self.project();
        this.depth.set(this.depth.get().saturating_add(1));
        let out = this.body.poll(cx);
        this.depth.set(this.depth.get().saturating_sub(1));
        out
    }
}
