//! The public units (mm, degrees) and the world's SI units, and argument checks.

use pyo3::prelude::*;

use mobot_sim::Pose;

use crate::errors::invalid;

/// Millimetres to metres.
pub(crate) fn mm(v: f64) -> f64 {
    v / 1000.0
}

/// Degrees to radians.
pub(crate) fn deg(v: f64) -> f64 {
    v.to_radians()
}

/// `InvalidArgument` unless `value` is finite.
pub(crate) fn check_finite(py: Python<'_>, name: &str, value: f64) -> PyResult<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(invalid(
            py,
            name,
            format!("must be a finite number, got {value}"),
        ))
    }
}

/// `InvalidArgument` unless `value` is finite and positive.
pub(crate) fn check_positive(py: Python<'_>, name: &str, value: f64) -> PyResult<f64> {
    check_finite(py, name, value)?;
    if value > 0.0 {
        Ok(value)
    } else {
        Err(invalid(py, name, format!("must be positive, got {value}")))
    }
}

/// A pose from x mm, y mm, heading degrees, checked as a scenario file's (the world's range,
/// `mobot_sim::limits`).
pub(crate) fn pose_from(py: Python<'_>, x: f64, y: f64, heading: f64) -> PyResult<Pose> {
    use mobot_sim::limits;
    limits::coordinate(x).map_err(|m| invalid(py, "x", m))?;
    limits::coordinate(y).map_err(|m| invalid(py, "y", m))?;
    limits::heading(heading).map_err(|m| invalid(py, "heading", m))?;
    Ok(Pose {
        x: mm(x),
        y: mm(y),
        theta: deg(heading),
    })
}

/// A `seed=` argument: an int from 0 to 2**64 - 1. A negative or too large int is
/// `InvalidArgument` naming `seed` (not a bare `OverflowError`); what is not an int, `TypeError`.
#[derive(Clone, Copy)]
pub(crate) struct Seed(pub(crate) u64);

impl<'a, 'py> FromPyObject<'a, 'py> for Seed {
    type Error = PyErr;

    fn extract(obj: pyo3::Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        if !obj.is_instance_of::<pyo3::types::PyInt>() {
            return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "seed must be an int, got {}",
                obj.get_type().name()?
            )));
        }
        obj.extract::<u64>().map(Seed).map_err(|_| {
            invalid(
                obj.py(),
                "seed",
                format!("must be an integer from 0 to 2**64 - 1, got {}", &*obj),
            )
        })
    }
}
