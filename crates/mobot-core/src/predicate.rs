//! Termination predicates (section 6.2.1): a function of the motion's status that returns "keep
//! going" or a value. As in Scheme, where anything but `#f` stops the motion, a predicate may
//! return `bool` (`true` stops, and the motion's result is `true`) or `Option<T>` (`Some(v)`
//! stops, and `v` is the result: Figure 12's `push 'until` returns the sign of the change).

use crate::motion::MotionStatus;

/// What a predicate's return value means: `None` is "keep going", `Some(v)` ends the motion with
/// result `v`.
///
/// Report: section 6.2.1 ("stops when this function evaluates to something other than false").
pub trait Verdict {
    /// The motion's result when this verdict stops it.
    type Value;
    /// `None` to continue, `Some(value)` to stop.
    fn into_value(self) -> Option<Self::Value>;
}

impl Verdict for bool {
    type Value = bool;
    fn into_value(self) -> Option<bool> {
        self.then_some(true)
    }
}

impl<T> Verdict for Option<T> {
    type Value = T;
    fn into_value(self) -> Option<T> {
        self
    }
}

/// Scheme's `(or a b)` over predicates: `a`'s value if it has one, else `b`'s; `b` is not
/// evaluated when `a` stops the motion. Nest it to compose more.
///
/// Report: Figure 13 (the system's own `or`).
pub fn or<A, B, VA, VB>(mut a: A, mut b: B) -> impl FnMut(&MotionStatus) -> Option<VA::Value>
where
    A: FnMut(&MotionStatus) -> VA,
    B: FnMut(&MotionStatus) -> VB,
    VA: Verdict,
    VB: Verdict<Value = VA::Value>,
{
    move |s| a(s).into_value().or_else(|| b(s).into_value())
}

/// Scheme's `(and a b)`: `b`'s value when both stop, evaluated only when `a` does.
///
/// Report: section 6.2.1.
pub fn and<A, B, VA, VB>(mut a: A, mut b: B) -> impl FnMut(&MotionStatus) -> Option<VB::Value>
where
    A: FnMut(&MotionStatus) -> VA,
    B: FnMut(&MotionStatus) -> VB,
    VA: Verdict,
    VB: Verdict,
{
    move |s| a(s).into_value().and_then(|_| b(s).into_value())
}

/// The user's part of a motion's termination predicate, as the motion stores it.
///
/// Report: section 6.2.1 and Figure 14's `'until`.
pub trait Until {
    /// The motion's result when this predicate stops it.
    type Value;
    /// Whether `until` was given at all (Figure 13 builds a different predicate without it).
    const GIVEN: bool;
    /// Evaluates the predicate on `status`.
    fn check(&mut self, status: &MotionStatus) -> Option<Self::Value>;
}

/// No `'until` keyword: only the system's predicates end the motion.
#[derive(Clone, Copy, Debug, Default)]
///
/// Report: Figure 13 (rows without `'until`).
pub struct NoUntil;

impl Until for NoUntil {
    type Value = core::convert::Infallible;
    const GIVEN: bool = false;
    fn check(&mut self, _: &MotionStatus) -> Option<Self::Value> {
        None
    }
}

/// A user predicate given with `'until`.
#[derive(Clone, Copy, Debug)]
///
/// Report: Figure 14's `'until`.
pub struct UntilFn<F>(pub F);

impl<F, V> Until for UntilFn<F>
where
    F: FnMut(&MotionStatus) -> V,
    V: Verdict,
{
    type Value = V::Value;
    const GIVEN: bool = true;
    fn check(&mut self, status: &MotionStatus) -> Option<V::Value> {
        (self.0)(status).into_value()
    }
}
