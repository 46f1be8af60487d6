//! The per-robot task set: fixed capacity `N` (at most 256) chosen at compile time, polled once
//! per tick in slot order. Overflow is an error, not a panic.

use core::fmt;
use core::pin::Pin;
use core::task::{Context, Poll, Waker};

use super::{Task, TaskExit};

/// A task's slot number, in spawn order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
///
/// Report: section 6.
pub struct TaskId(pub u8);

/// The task set is full.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: section 6 (fixed memory: "a fixed upper bound").
pub struct Full {
    /// Its capacity.
    pub capacity: usize,
}

impl fmt::Display for Full {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "task set full: all {} slots are in use", self.capacity)
    }
}

/// Where a task is.
#[derive(Clone, Copy, Debug, PartialEq)]
///
/// Report: section 6.1.
pub enum TaskState {
    /// Still running.
    Running,
    /// Ended, with this result.
    Finished(TaskExit),
}

enum Slot<'a> {
    Free,
    Running(Pin<&'a mut (dyn Task + 'a)>),
    Finished(TaskExit),
}

/// Up to `N` tasks of one robot.
///
/// Report: section 6 ("light-weight processes (threads) implemented using continuations").
pub struct Tasks<'a, const N: usize> {
    slots: [Slot<'a>; N],
}

impl<'a, const N: usize> Tasks<'a, N> {
    /// An empty set.
    pub const fn new() -> Self {
        const { assert!(N <= 256, "a task set holds at most 256 tasks (ids are u8)") };
        Tasks {
            slots: [const { Slot::Free }; N],
        }
    }

    /// Adds a task in the lowest free slot; it is polled from the next tick on, in slot order
    /// (so after every task spawned before it, unless a slot below was reaped).
    pub fn spawn(&mut self, task: Pin<&'a mut (dyn Task + 'a)>) -> Result<TaskId, Full> {
        let free = self
            .slots
            .iter()
            .position(|s| matches!(s, Slot::Free))
            .ok_or(Full { capacity: N })?;
        self.slots[free] = Slot::Running(task);
        Ok(TaskId(free as u8))
    }

    /// Polls every running task once, in slot order. Returns how many are still running.
    pub fn tick(&mut self) -> usize {
        // Tasks are polled every tick whether or not they were woken, so no waker is needed.
        let mut cx = Context::from_waker(Waker::noop());
        let mut running = 0;
        for slot in self.slots.iter_mut() {
            if let Slot::Running(task) = slot {
                match task.as_mut().poll_task(&mut cx) {
                    Poll::Ready(exit) => *slot = Slot::Finished(exit),
                    Poll::Pending => running += 1,
                }
            }
        }
        running
    }

    /// Where task `id` is, or `None` for a free slot.
    pub fn state(&self, id: TaskId) -> Option<TaskState> {
        match self.slots.get(id.0 as usize)? {
            Slot::Free => None,
            Slot::Running(_) => Some(TaskState::Running),
            Slot::Finished(exit) => Some(TaskState::Finished(*exit)),
        }
    }

    /// How many tasks are running.
    pub fn running(&self) -> usize {
        self.slots
            .iter()
            .filter(|s| matches!(s, Slot::Running(_)))
            .count()
    }

    /// Frees the slot of a finished task so it can be reused; returns its result.
    pub fn reap(&mut self, id: TaskId) -> Option<TaskExit> {
        let slot = self.slots.get_mut(id.0 as usize)?;
        match *slot {
            Slot::Finished(exit) => {
                *slot = Slot::Free;
                Some(exit)
            }
            _ => None,
        }
    }

    /// The capacity `N`.
    pub const fn capacity(&self) -> usize {
        N
    }
}

impl<const N: usize> Default for Tasks<'_, N> {
    fn default() -> Self {
        Self::new()
    }
}
