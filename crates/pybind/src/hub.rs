//! How program threads talk to the thread that owns the world.
//!
//! The world (rapier, `Rc`s) never leaves its thread. A program runs on a thread of its own; every
//! call it makes on the world is a closure sent to the owner ("the stepper") and run there, and
//! the program blocks (without the GIL) until the answer comes. Only one program runs at a time:
//! the stepper hands each its turn in a fixed order and waits until it blocks in a motion or a
//! sleep, so a run does the same thing in the same order every time.

use std::any::Any;
use std::cell::{Cell, RefCell};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::ThreadId;
use std::time::Duration;

use pyo3::prelude::*;

use crate::motion::MotionReq;
use crate::world_core::WorldCore;

/// A one-slot mailbox.
pub(crate) struct Mailbox<T> {
    slot: Mutex<Option<T>>,
    cv: Condvar,
}

impl<T> Mailbox<T> {
    pub(crate) fn new() -> Self {
        Mailbox {
            slot: Mutex::new(None),
            cv: Condvar::new(),
        }
    }

    /// Leaves `value` for the reader.
    pub(crate) fn put(&self, value: T) {
        let mut slot = self.slot.lock().unwrap_or_else(|e| e.into_inner());
        *slot = Some(value);
        self.cv.notify_one();
    }

    /// Waits for a value.
    pub(crate) fn take(&self) -> T {
        let mut slot = self.slot.lock().unwrap_or_else(|e| e.into_inner());
        loop {
            if let Some(v) = slot.take() {
                return v;
            }
            slot = self.cv.wait(slot).unwrap_or_else(|e| e.into_inner());
        }
    }

    /// Waits at most `timeout` for a value.
    pub(crate) fn take_timeout(&self, timeout: Duration) -> Option<T> {
        let mut slot = self.slot.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(v) = slot.take() {
            return Some(v);
        }
        let (mut slot, _) = self
            .cv
            .wait_timeout_while(slot, timeout, |s| s.is_none())
            .unwrap_or_else(|e| e.into_inner());
        slot.take()
    }
}

/// Any answer of a world call.
pub(crate) type AnyBox = Box<dyn Any + Send>;

/// A call on the world, run by its owner thread.
pub(crate) type Op = Box<dyn for<'py> FnOnce(Python<'py>, &WorldCore) -> PyResult<AnyBox> + Send>;

/// What a program thread asks of the stepper.
pub(crate) enum Msg {
    /// Run this call now and answer.
    Op(Op),
    /// Start this motion; answer when it ends. (Requests are boxed: each is several times the
    /// size of the other messages.)
    Motion(Box<MotionReq>),
    /// Run this circuit; answer when it ends.
    Circuit(Box<crate::circuits::CircuitReq>),
    /// Answer after this many simulated seconds.
    Sleep(f64),
    /// The program returned (`None`) or raised.
    Done(Option<PyErr>),
}

/// What the stepper answers.
pub(crate) enum Reply {
    /// Your turn: start the program.
    Go,
    /// The answer of an `Op`.
    Value(PyResult<AnyBox>),
    /// The result of a motion.
    Outcome(PyResult<Py<PyAny>>),
    /// The sleep is over.
    Slept,
    /// The run is stopping: raise `Cancelled`.
    Cancel,
}

/// The stepper's side: who owns the world, and the inbox of the program whose turn it is.
pub(crate) struct Hub {
    /// The thread that owns the world.
    pub(crate) owner: ThreadId,
    /// Messages from program threads, tagged with the task's index.
    pub(crate) inbox: Mailbox<(usize, Msg)>,
}

impl Hub {
    pub(crate) fn new(owner: ThreadId) -> Arc<Hub> {
        Arc::new(Hub {
            owner,
            inbox: Mailbox::new(),
        })
    }
}

/// A program thread's link to its stepper.
#[derive(Clone)]
pub(crate) struct TaskCtx {
    pub(crate) hub: Arc<Hub>,
    pub(crate) id: usize,
    pub(crate) mailbox: Arc<Mailbox<Reply>>,
}

thread_local! {
    static TASK: RefCell<Option<TaskCtx>> = const { RefCell::new(None) };
    static TOLERATE: Cell<u32> = const { Cell::new(0) };
}

/// Marks this thread as task `ctx` (or clears it).
pub(crate) fn set_task(ctx: Option<TaskCtx>) {
    TASK.with(|t| *t.borrow_mut() = ctx);
}

/// This thread's task link, if it is a program thread.
pub(crate) fn current_task() -> Option<TaskCtx> {
    TASK.with(|t| t.borrow().clone())
}

/// Whether `tolerate_impediments` is in force on this thread.
pub(crate) fn tolerating() -> bool {
    TOLERATE.with(|t| t.get() > 0)
}

/// Enters (`+1`) or leaves (`-1`) a `tolerate_impediments` block on this thread.
pub(crate) fn tolerate_step(enter: bool) {
    TOLERATE.with(|t| {
        let v = t.get();
        t.set(if enter {
            v.saturating_add(1)
        } else {
            v.saturating_sub(1)
        });
    });
}

/// Sends `msg` to the stepper and waits, without the GIL, for the answer.
pub(crate) fn rpc(py: Python<'_>, ctx: &TaskCtx, msg: Msg) -> Reply {
    ctx.hub.inbox.put((ctx.id, msg));
    let mailbox = ctx.mailbox.clone();
    py.detach(move || mailbox.take())
}
