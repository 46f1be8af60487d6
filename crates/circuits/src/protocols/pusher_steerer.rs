//! Protocol Pusher/Steerer (section 5.3): being written (issue 4).
