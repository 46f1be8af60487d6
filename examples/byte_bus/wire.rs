//! A serial line in one process: bytes written go straight into the base's firmware, and its
//! replies wait to be read. It can flip a bit, to show what a noisy line does.

use std::cell::RefCell;
use std::rc::Rc;

use crate::base::Base;
use crate::host::Line;

/// The host's end of the line.
pub struct Loopback {
    /// The base at the other end (shared with whoever advances its time).
    pub base: Rc<RefCell<Base>>,
    /// Flip the lowest bit of the reply byte this many bytes from now (`None`: a clean line).
    pub corrupt_in: Option<usize>,
}

impl Line for Loopback {
    fn write(&mut self, bytes: &[u8]) {
        let mut base = self.base.borrow_mut();
        for &b in bytes {
            base.receive(b);
        }
    }

    fn read(&mut self) -> Option<u8> {
        let byte = self.base.borrow_mut().outbox.pop_front()?;
        Some(match self.corrupt_in {
            Some(0) => {
                self.corrupt_in = None;
                byte ^ 1
            }
            Some(n) => {
                self.corrupt_in = Some(n - 1);
                byte
            }
            None => byte,
        })
    }
}
