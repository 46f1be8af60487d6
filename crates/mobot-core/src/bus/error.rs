//! Errors of the bus, in embedded-hal style: every module has its own error type, and every error
//! can say what kind of failure it is so that generic code (a circuit) can react without knowing
//! the module.

use core::convert::Infallible;
use core::fmt::Debug;

/// What went wrong on the bus, independent of the module that reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ErrorKind {
    /// The module did not answer in time (a real robot's serial or RPC link).
    Timeout,
    /// The module reset and forgot its state (footnote 10); repeating the call after a
    /// write-out of the cache may succeed.
    ModuleReset,
    /// The module cannot do this (e.g. a compliant rotation axis).
    NotSupported,
    /// An argument the module rejects.
    InvalidArgument,
    /// Anything else.
    Other,
}

/// A bus error: any type that can tell its [`ErrorKind`].
///
/// Report: section 6.2.2 (RPC to the module processors can fail).
pub trait Error: Debug {
    /// The kind of this error.
    fn kind(&self) -> ErrorKind;
}

/// A kind is itself an error, so a reduced error (a task's fault) is still one.
impl Error for ErrorKind {
    fn kind(&self) -> ErrorKind {
        *self
    }
}

/// The error of a module that cannot fail, such as a simulated one.
impl Error for Infallible {
    fn kind(&self) -> ErrorKind {
        match *self {}
    }
}

/// The error type shared by every capability trait of one bus.
///
/// Report: section 6.2.2.
pub trait ErrorType {
    /// The error its fallible methods return.
    type Error: Error;
}

impl<T: ErrorType + ?Sized> ErrorType for &mut T {
    type Error = T::Error;
}
