//! The Python exceptions, defined in `mobot/_errors.py` (they need multiple inheritance, e.g.
//! `InvalidArgument(MobotError, ValueError)`), looked up once and raised from Rust.

use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyType;

use mobot_core::ArgError;
use mobot_sim::SimError;

/// One exception class of `mobot._errors`, imported at first use.
pub(crate) struct ErrorClass {
    name: &'static str,
    cell: PyOnceLock<Py<PyType>>,
}

impl ErrorClass {
    const fn new(name: &'static str) -> Self {
        ErrorClass {
            name,
            cell: PyOnceLock::new(),
        }
    }

    /// The class.
    pub(crate) fn get<'py>(&self, py: Python<'py>) -> PyResult<&Bound<'py, PyType>> {
        self.cell.import(py, "mobot._errors", self.name)
    }

    /// An instance made from `args`, as a `PyErr` to raise.
    pub(crate) fn err<'py, A: pyo3::call::PyCallArgs<'py>>(
        &self,
        py: Python<'py>,
        args: A,
    ) -> PyErr {
        match self.get(py).and_then(|t| t.call1(args)) {
            Ok(e) => PyErr::from_value(e),
            Err(e) => e,
        }
    }
}

pub(crate) static MOBOT_ERROR: ErrorClass = ErrorClass::new("MobotError");
pub(crate) static INVALID_ARGUMENT: ErrorClass = ErrorClass::new("InvalidArgument");
pub(crate) static UNKNOWN_NAME: ErrorClass = ErrorClass::new("UnknownName");
pub(crate) static IMPEDIMENT: ErrorClass = ErrorClass::new("Impediment");
pub(crate) static MODULE_RESET: ErrorClass = ErrorClass::new("ModuleReset");
pub(crate) static AXIS_BUSY: ErrorClass = ErrorClass::new("AxisBusy");
pub(crate) static SIMULATION_ERROR: ErrorClass = ErrorClass::new("SimulationError");
pub(crate) static CANCELLED: ErrorClass = ErrorClass::new("Cancelled");

/// `InvalidArgument` (a `ValueError`) naming `argument`.
pub(crate) fn invalid(py: Python<'_>, argument: &str, message: impl Into<String>) -> PyErr {
    let message = message.into();
    INVALID_ARGUMENT.err(
        py,
        (format!("`{argument}`: {message}"), argument.to_string()),
    )
}

/// A core argument error as `InvalidArgument`.
pub(crate) fn arg_error(py: Python<'_>, e: &ArgError) -> PyErr {
    INVALID_ARGUMENT.err(py, (e.to_string(), e.name.to_string()))
}

/// A world error as the matching Python exception.
pub(crate) fn sim_error(py: Python<'_>, e: SimError) -> PyErr {
    match &e {
        SimError::InvalidArgument { what, .. } => {
            INVALID_ARGUMENT.err(py, (e.to_string(), what.to_string()))
        }
        SimError::DuplicateName(_) => INVALID_ARGUMENT.err(py, (e.to_string(), "name")),
        SimError::UnknownName(_) => UNKNOWN_NAME.err(py, (e.to_string(),)),
        _ => SIMULATION_ERROR.err(py, (e.to_string(),)),
    }
}

/// `MobotError(message)`.
pub(crate) fn mobot_error(py: Python<'_>, message: impl Into<String>) -> PyErr {
    MOBOT_ERROR.err(py, (message.into(),))
}

/// `SimulationError(message)`.
pub(crate) fn simulation_error(py: Python<'_>, message: impl Into<String>) -> PyErr {
    SIMULATION_ERROR.err(py, (message.into(),))
}

/// `Cancelled()`.
pub(crate) fn cancelled(py: Python<'_>) -> PyErr {
    CANCELLED.err(py, ("the run is stopping",))
}

/// Whether `e` is the `Cancelled` a stopping run raised.
pub(crate) fn is_cancelled(py: Python<'_>, e: &PyErr) -> bool {
    CANCELLED.get(py).is_ok_and(|t| e.is_instance(py, t))
}

/// `UnknownName` (a `KeyError`).
pub(crate) fn unknown(py: Python<'_>, what: &str, name: &str) -> PyErr {
    UNKNOWN_NAME.err(py, (format!("no {what} is named {name:?}"),))
}
