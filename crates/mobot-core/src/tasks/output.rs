//! What a task ends with. Tasks of one robot return different things (a program may fail with an
//! impediment, a poller never ends); the executor keeps one summary type, [`TaskExit`].

use core::convert::Infallible;
use core::future::Future;
use core::pin::Pin;
use core::task::{Context, Poll};

use crate::bus::{Error, ErrorKind};
use crate::error::MotionError;

/// Why a task failed: a motion error with the bus error reduced to its kind.
///
/// Report: section 6.3.
pub type Fault = MotionError<ErrorKind>;

/// How a task ended.
///
/// Report: section 6.3.
pub type TaskExit = Result<(), Fault>;

/// A task's return value, as the executor records it.
///
/// Report: section 6.
pub trait TaskOutput {
    /// The summary.
    fn into_exit(self) -> TaskExit;
}

impl TaskOutput for () {
    fn into_exit(self) -> TaskExit {
        Ok(())
    }
}

impl TaskOutput for Infallible {
    fn into_exit(self) -> TaskExit {
        match self {}
    }
}

impl<T, E: Error> TaskOutput for Result<T, MotionError<E>> {
    fn into_exit(self) -> TaskExit {
        self.map(|_| ()).map_err(|e| e.map_bus(|b| b.kind()))
    }
}

impl<T, E: Error> TaskOutput for Result<T, E> {
    fn into_exit(self) -> TaskExit {
        self.map(|_| ()).map_err(|e| MotionError::Bus(e.kind()))
    }
}

/// Anything the executor can poll: every future whose output is a [`TaskOutput`].
///
/// Report: section 6.
pub trait Task {
    /// Polls it once.
    fn poll_task(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<TaskExit>;
}

impl<F> Task for F
where
    F: Future,
    F::Output: TaskOutput,
{
    fn poll_task(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<TaskExit> {
        self.poll(cx).map(TaskOutput::into_exit)
    }
}
