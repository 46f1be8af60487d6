//! Parallel composition of circuits. Sequential composition is one `.await` after another
//! (push-track = align ; prim-push); parallel is [`join`] (SPR = align ∥ prim-push), and
//! [`race`] runs two until the first ends (a guarded move against a detector).

use core::future::Future;
use core::pin::Pin;
use core::task::{Context, Poll};

use pin_project_lite::pin_project;

pin_project! {
    /// Both futures, polled each tick until both are done.
    #[must_use = "futures do nothing unless awaited"]
    ///
    /// Report: sections 5.1 and 5.3.1 (parallel composition).
    pub struct Join<A: Future, B: Future> {
        #[pin]
        a: A,
        #[pin]
        b: B,
        a_out: Option<A::Output>,
        b_out: Option<B::Output>,
    }
}

/// `a ∥ b`: runs both in the same task, `a` first each tick; ready with both results.
///
/// Report: section 5.1, equation (1): (SPR) = (align) + (prim-push), composed in parallel.
pub fn join<A: Future, B: Future>(a: A, b: B) -> Join<A, B> {
    Join {
        a,
        b,
        a_out: None,
        b_out: None,
    }
}

impl<A: Future, B: Future> Future for Join<A, B> {
    type Output = (A::Output, B::Output);
    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        let this = self.project();
        if this.a_out.is_none() {
            if let Poll::Ready(v) = this.a.poll(cx) {
                *this.a_out = Some(v);
            }
        }
        if this.b_out.is_none() {
            if let Poll::Ready(v) = this.b.poll(cx) {
                *this.b_out = Some(v);
            }
        }
        if this.a_out.is_some() && this.b_out.is_some() {
            if let (Some(a), Some(b)) = (this.a_out.take(), this.b_out.take()) {
                return Poll::Ready((a, b));
            }
        }
        Poll::Pending
    }
}

/// Which side of a [`race`] ended first.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: section 5.2.
pub enum Either<A, B> {
    /// The first future.
    Left(A),
    /// The second future.
    Right(B),
}

pin_project! {
    /// Two futures, until the first is done.
    #[must_use = "futures do nothing unless awaited"]
    ///
    /// Report: section 5.2 (graze: a guarded move against a detector).
    pub struct Race<A, B> {
        #[pin]
        a: A,
        #[pin]
        b: B,
    }
}

/// Runs both, `a` first each tick; ready with whichever ends first. The other is dropped with
/// the race (a dropped motion stops its axis).
///
/// Report: section 5.2.
pub fn race<A: Future, B: Future>(a: A, b: B) -> Race<A, B> {
    Race { a, b }
}

impl<A: Future, B: Future> Future for Race<A, B> {
    type Output = Either<A::Output, B::Output>;
    fn poll(self: Pin<&mut Self>, cx: &mut Context<'_>) -> Poll<Self::Output> {
        let this = self.project();
        if let Poll::Ready(v) = this.a.poll(cx) {
            return Poll::Ready(Either::Left(v));
        }
        this.b.poll(cx).map(Either::Right)
    }
}
