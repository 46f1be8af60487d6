//! What happened, as events (section 6.3). A *contact change* is external (ground truth, seen by
//! an outside observer such as the simulator); an *impediment* is internal (signalled by the
//! robot's stall detector); a *collision* convolves the two: an impediment caused by a positive
//! contact change. They are distinct kinds of event, and [`CollisionDetector`] derives the third
//! from the first two.

use crate::bus::Axis;
use crate::cache::WriteOutReport;
use crate::motion::{MotionKind, MotionStatus};
use crate::units::{ButtonId, Instant, Seconds};

/// How serious an event is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
///
/// Report: footnote 10 (the warning message on the workstation).
pub enum Severity {
    /// Routine.
    Info,
    /// Worth a look (the workstation's warning message of footnote 10).
    Warning,
}

/// How a motion ended, for the log.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: section 6.1 (the software logic analyzer).
pub enum EndKind {
    /// Its `'until` predicate returned a value.
    Until,
    /// Its `'by` distance was covered.
    Completed,
    /// It stalled.
    Impediment,
    /// It was rejected or the bus failed.
    Error,
    /// Its future was dropped before it ended (e.g. the losing side of a race).
    Cancelled,
}

/// One event.
#[derive(Clone, Copy, Debug, PartialEq)]
///
/// Report: section 6.3.
pub enum Event {
    /// A motion started on an axis.
    MotionStarted {
        /// When.
        at: Instant,
        /// Which motion.
        motion: MotionKind,
    },
    /// A motion ended.
    MotionEnded {
        /// When.
        at: Instant,
        /// Which motion.
        motion: MotionKind,
        /// How.
        end: EndKind,
    },
    /// The stall detector fired during a motion (internal).
    Impediment {
        /// When.
        at: Instant,
        /// The motion's status then.
        status: MotionStatus,
    },
    /// The number of surfaces touching the robot changed (external).
    ContactChange {
        /// When.
        at: Instant,
        /// Surfaces in contact before.
        before: u8,
        /// Surfaces in contact after.
        after: u8,
    },
    /// An impediment caused by a positive contact change.
    Collision {
        /// When the impediment fired.
        at: Instant,
        /// The axis that stalled.
        axis: Axis,
    },
    /// The cache wrote every parameter out.
    CacheWriteOut {
        /// When.
        at: Instant,
        /// Why, and how many.
        report: WriteOutReport,
    },
    /// A button was pressed and its action started (section 6.2.3).
    ButtonPressed {
        /// When.
        at: Instant,
        /// Which button.
        button: ButtonId,
    },
}

impl Event {
    /// Its kind's name, as the recorder and the summary count it.
    pub fn name(&self) -> &'static str {
        match self {
            Event::MotionStarted { .. } => "motion_start",
            Event::MotionEnded { .. } => "motion_end",
            Event::Impediment { .. } => "impediment",
            Event::ContactChange { before, after, .. } if after < before => "contact_break",
            Event::ContactChange { .. } => "contact_change",
            Event::Collision { .. } => "collision",
            Event::CacheWriteOut { .. } => "cache_write_out",
            Event::ButtonPressed { .. } => "button",
        }
    }

    /// How serious it is: a write-out after a module reset is a warning.
    pub fn severity(&self) -> Severity {
        match self {
            Event::CacheWriteOut { report, .. }
                if matches!(report.reason, crate::cache::WriteOut::ModuleReset { .. }) =>
            {
                Severity::Warning
            }
            Event::Impediment { .. } | Event::Collision { .. } => Severity::Warning,
            _ => Severity::Info,
        }
    }
}

/// A fixed-capacity queue of events. When full, the oldest event is dropped and counted: the
/// control loop never waits for whoever reads the log.
#[derive(Debug)]
///
/// Report: section 6.1.
pub struct EventQueue<const N: usize> {
    buf: [Option<Event>; N],
    head: usize,
    len: usize,
    dropped: u32,
}

impl<const N: usize> EventQueue<N> {
    /// An empty queue.
    pub const fn new() -> Self {
        EventQueue {
            buf: [None; N],
            head: 0,
            len: 0,
            dropped: 0,
        }
    }

    /// Appends `event`, dropping the oldest if full.
    pub fn push(&mut self, event: Event) {
        if N == 0 {
            self.dropped = self.dropped.saturating_add(1);
            return;
        }
        if self.len == N {
            self.head = (self.head + 1) % N;
            self.len -= 1;
            self.dropped = self.dropped.saturating_add(1);
        }
        self.buf[(self.head + self.len) % N] = Some(event);
        self.len += 1;
    }

    /// Takes the oldest event.
    pub fn pop(&mut self) -> Option<Event> {
        if self.len == 0 {
            return None;
        }
        let event = self.buf[self.head].take();
        self.head = (self.head + 1) % N;
        self.len -= 1;
        event
    }

    /// How many events wait.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether none wait.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// How many events were dropped because nobody took them in time.
    pub fn dropped(&self) -> u32 {
        self.dropped
    }
}

impl<const N: usize> Default for EventQueue<N> {
    fn default() -> Self {
        Self::new()
    }
}

/// Derives collisions: an impediment within `window` of a positive contact change, with no contact
/// broken since, is a collision; any other impediment is just an impediment.
#[derive(Clone, Copy, Debug)]
///
/// Report: section 6.3.
pub struct CollisionDetector {
    window: Seconds,
    contacts: u8,
    last_positive: Option<Instant>,
}

impl CollisionDetector {
    /// A detector that links an impediment to a contact change at most `window` earlier.
    pub const fn new(window: Seconds) -> Self {
        CollisionDetector {
            window,
            contacts: 0,
            last_positive: None,
        }
    }

    /// Records the number of contacts at `at`; returns the contact-change event if it changed.
    pub fn contacts(&mut self, at: Instant, after: u8) -> Option<Event> {
        let before = self.contacts;
        if after == before {
            return None;
        }
        self.contacts = after;
        // A broken contact may be the one that was made last: after any break, no contact is
        // taken as the cause of a later impediment until a new one is made.
        self.last_positive = if after > before { Some(at) } else { None };
        Some(Event::ContactChange { at, before, after })
    }

    /// Classifies an impediment of `axis` at `at`: a collision event if a positive contact change
    /// caused it.
    pub fn impediment(&mut self, at: Instant, axis: Axis) -> Option<Event> {
        let caused = self
            .last_positive
            .is_some_and(|t| at.since(t) <= self.window);
        caused.then_some(Event::Collision { at, axis })
    }
}
