//! A communication link between two robots: fixed-size messages, every bit counted. None of the
//! report's protocols has one (they communicate only "through the mechanics of the
//! robots-and-object system", section 5.3.2); footnote 2's alternative to task dynamics,
//! "the robots could exchange the sensed torque at their points of contact", needs one, and
//! [`two_m_communicating`](mod@crate::protocols::two_m_communicating) is that alternative.
//!
//! The trait is the robot's side of the link: what a radio module on the bus would offer. It is
//! not a bus capability of mobot-core (no robot of the report had one), so a circuit that talks
//! takes its link as an argument, and whoever runs it provides one (the tests and the resource
//! accounting use an in-memory pair).

/// How many bytes every message has.
pub const MESSAGE_BYTES: usize = 4;

/// How many bits every message has: what one [`Link::send`] costs.
pub const MESSAGE_BITS: u64 = 8 * MESSAGE_BYTES as u64;

/// One message: a fixed number of bytes.
pub type Message = [u8; MESSAGE_BYTES];

/// One robot's end of a link to one partner.
pub trait Link {
    /// Sends `message` to the partner. Returns whether the link took it (a full or broken link
    /// drops it; the sender goes on either way).
    fn send(&mut self, message: &Message) -> bool;
    /// The oldest message from the partner not yet received, if any.
    fn receive(&mut self) -> Option<Message>;
    /// How many bits this end has sent so far (the messages the link took, times
    /// [`MESSAGE_BITS`]).
    fn bits_sent(&self) -> u64;
}

impl<T: Link + ?Sized> Link for &mut T {
    fn send(&mut self, message: &Message) -> bool {
        T::send(self, message)
    }
    fn receive(&mut self) -> Option<Message> {
        T::receive(self)
    }
    fn bits_sent(&self) -> u64 {
        T::bits_sent(self)
    }
}
