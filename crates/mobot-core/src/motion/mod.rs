//! Motions with keyword arguments and termination predicates (section 6.2.1, Figures 13-14).

mod args;
mod future;
mod run;
mod status;
mod termination;

pub use args::{MotionArgs, OnExit, Resolved};
pub use future::Motion;
pub use run::MotionRun;
pub use status::{MotionKind, MotionStatus, Outcome};
pub use termination::{Ending, Term, Termination};

/// What awaiting a motion gives: its outcome, or why it has none.
///
/// Report: Figures 12, 13 and 17.
pub type MotionResult<T, E> = Result<Outcome<T>, crate::error::MotionError<E>>;
