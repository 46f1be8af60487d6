//! The combined termination predicate, built as Figure 13's table says: the system always checks
//! `(impediment?)`; it ORs in the user's `'until` predicate when given and `(stopped? status)`
//! when `'by` is given, in that order:
//!
//! ```text
//! (or (impediment?) (lambda (status) (or (user status) (stopped? status))))
//! ```

use super::MotionStatus;
use crate::predicate::Until;

/// One term of the combined predicate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: Figure 13.
pub enum Term {
    /// `(impediment?)`: the motors stalled.
    Impediment,
    /// The user's `'until` predicate.
    User,
    /// `(stopped? status)`: the `'by` distance was covered.
    Stopped,
}

/// Why the combined predicate ended the motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: Figure 13.
pub enum Ending<T> {
    /// `(impediment?)` fired: the impediment handler decides what happens.
    Impediment,
    /// The user's predicate returned this value.
    Until(T),
    /// `(stopped? status)`.
    Stopped,
}

/// The combined predicate of one motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: Figure 13.
pub struct Termination {
    /// Whether `'until` was given.
    pub user: bool,
    /// Whether `'by` was given.
    pub by: bool,
}

impl Termination {
    /// Its terms in evaluation order (Figure 13's right-hand column); unused slots are `None`.
    pub fn terms(&self) -> [Option<Term>; 3] {
        [
            Some(Term::Impediment),
            self.user.then_some(Term::User),
            self.by.then_some(Term::Stopped),
        ]
    }

    /// Evaluates it on `status`, calling `until` only if the motion has not stalled.
    pub fn decide<U: Until>(
        &self,
        until: &mut U,
        status: &MotionStatus,
    ) -> Option<Ending<U::Value>> {
        if status.stalled {
            return Some(Ending::Impediment);
        }
        if let Some(v) = until.check(status) {
            return Some(Ending::Until(v));
        }
        (self.by && status.done).then_some(Ending::Stopped)
    }
}
