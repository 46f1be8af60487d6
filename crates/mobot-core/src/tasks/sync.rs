//! Synchronisation between the tasks of one robot (section 6: "Locks and condition variables
//! provide synchronization"). All tasks of a robot run on one thread, so these are cells, not
//! atomics; waiting is polling once per tick.

use core::cell::{Cell, RefCell, RefMut};
use core::future::Future;
use core::ops::{Deref, DerefMut};
use core::pin::Pin;
use core::task::{Context, Poll};

/// A value one task hands to another: `signal` stores it, `wait` takes it (the latest wins).
#[derive(Debug, Default)]
///
/// Report: section 6 ("locks and condition variables provide synchronization").
pub struct Signal<T: Copy> {
    value: Cell<Option<T>>,
}

impl<T: Copy> Signal<T> {
    /// An empty signal.
    pub const fn new() -> Self {
        Signal {
            value: Cell::new(None),
        }
    }

    /// Stores `value`, replacing any not yet taken.
    pub fn signal(&self, value: T) {
        self.value.set(Some(value));
    }

    /// Takes the value if there is one.
    pub fn try_take(&self) -> Option<T> {
        self.value.take()
    }

    /// Whether a value waits.
    pub fn is_signaled(&self) -> bool {
        self.value.get().is_some()
    }

    /// Waits for a value and takes it.
    pub fn wait(&self) -> impl Future<Output = T> + '_ {
        core::future::poll_fn(move |_| match self.value.take() {
            Some(v) => Poll::Ready(v),
            None => Poll::Pending,
        })
    }
}

/// A lock around a value: `lock().await` waits until no other task holds it.
#[derive(Debug, Default)]
///
/// Report: section 6.
pub struct Lock<T> {
    value: RefCell<T>,
}

impl<T> Lock<T> {
    /// A lock around `value`.
    pub const fn new(value: T) -> Self {
        Lock {
            value: RefCell::new(value),
        }
    }

    /// Takes the lock now if it is free.
    pub fn try_lock(&self) -> Option<LockGuard<'_, T>> {
        self.value.try_borrow_mut().ok().map(LockGuard)
    }

    /// Waits for the lock; it is held, across ticks if need be, until the guard is dropped.
    pub fn lock(&self) -> impl Future<Output = LockGuard<'_, T>> + '_ {
        core::future::poll_fn(move |_| match self.value.try_borrow_mut() {
            Ok(guard) => Poll::Ready(LockGuard(guard)),
            Err(_) => Poll::Pending,
        })
    }

    /// Whether some task holds it.
    pub fn is_locked(&self) -> bool {
        self.value.try_borrow_mut().is_err()
    }
}

/// A held [`Lock`]; holding it across `.await` is what it is for.
#[derive(Debug)]
///
/// Report: section 6.
pub struct LockGuard<'a, T>(RefMut<'a, T>);

impl<T> Deref for LockGuard<'_, T> {
    type Target = T;
    fn deref(&self) -> &T {
        &self.0
    }
}

impl<T> DerefMut for LockGuard<'_, T> {
    fn deref_mut(&mut self) -> &mut T {
        &mut self.0
    }
}

/// A condition wait: ready at the first tick at which `condition` holds.
#[must_use = "futures do nothing unless awaited"]
///
/// Report: section 6.
pub struct WaitUntil<F> {
    condition: F,
}

/// Waits until `condition()` is true, checking once per tick (a condition variable whose
/// notification is the tick).
///
/// Report: section 6.
pub fn wait_until<F: FnMut() -> bool>(condition: F) -> WaitUntil<F> {
    WaitUntil { condition }
}

impl<F: FnMut() -> bool + Unpin> Future for WaitUntil<F> {
    type Output = ();
    fn poll(mut self: Pin<&mut Self>, _cx: &mut Context<'_>) -> Poll<()> {
        if (self.condition)() {
            Poll::Ready(())
        } else {
            Poll::Pending
        }
    }
}
