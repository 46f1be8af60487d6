//! [`MemoryLink`], the in-memory link the communicating variant's two robots talk over, and its
//! [`LinkCounter`], where a scene's bits and link calls come from.

use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::rc::Rc;

use mobot_circuits::graph::{Capability, CapabilitySet};
use mobot_circuits::link::{Link, MESSAGE_BITS, Message};

/// What one end of a [`MemoryLink`] has done.
#[derive(Debug, Default)]
pub struct LinkCounter {
    /// Messages the link took from this end.
    pub sent: Cell<u64>,
    /// Messages this end received.
    pub received: Cell<u64>,
    /// `receive` calls (with or without a message).
    pub receives: Cell<u64>,
    /// `send` calls (taken or dropped).
    pub sends: Cell<u64>,
}

impl LinkCounter {
    /// Bits sent from this end.
    pub fn bits(&self) -> u64 {
        self.sent.get() * MESSAGE_BITS
    }

    /// Send and receive calls.
    pub fn calls(&self) -> u64 {
        self.sends.get() + self.receives.get()
    }

    /// The link capabilities used.
    pub fn used(&self) -> CapabilitySet {
        let mut s = CapabilitySet::EMPTY;
        if self.sends.get() > 0 {
            s = s.with(Capability::LinkSend);
        }
        if self.receives.get() > 0 {
            s = s.with(Capability::LinkReceive);
        }
        s
    }
}

/// One end of an in-memory link between two robots of one simulation: a queue each way,
/// shared by the two robots' tasks (the runner polls them in turn on one thread), delivering a
/// message from the next poll of the partner on, in order; a full queue drops the message.
#[derive(Debug)]
pub struct MemoryLink {
    outbox: Rc<RefCell<VecDeque<Message>>>,
    inbox: Rc<RefCell<VecDeque<Message>>>,
    capacity: usize,
    counter: Rc<LinkCounter>,
}

impl MemoryLink {
    /// Two connected ends, each queue holding at most `capacity` messages.
    pub fn pair(capacity: usize) -> (MemoryLink, MemoryLink) {
        let (a, b) = (Rc::default(), Rc::default());
        let end = |outbox: &Rc<RefCell<VecDeque<Message>>>, inbox: &Rc<_>| MemoryLink {
            outbox: outbox.clone(),
            inbox: Rc::clone(inbox),
            capacity,
            counter: Rc::default(),
        };
        (end(&a, &b), end(&b, &a))
    }

    /// This end's counter (shared: it stays readable after the end moves into a task).
    pub fn counter(&self) -> Rc<LinkCounter> {
        self.counter.clone()
    }
}

impl Link for MemoryLink {
    fn send(&mut self, message: &Message) -> bool {
        let c = &self.counter;
        c.sends.set(c.sends.get() + 1);
        let mut q = self.outbox.borrow_mut();
        if q.len() >= self.capacity {
            return false;
        }
        q.push_back(*message);
        c.sent.set(c.sent.get() + 1);
        true
    }

    fn receive(&mut self) -> Option<Message> {
        let c = &self.counter;
        c.receives.set(c.receives.get() + 1);
        let m = self.inbox.borrow_mut().pop_front();
        if m.is_some() {
            c.received.set(c.received.get() + 1);
        }
        m
    }

    fn bits_sent(&self) -> u64 {
        self.counter.bits()
    }
}
