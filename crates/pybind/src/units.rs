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

/// A checked pose from x mm, y mm, heading degrees.
pub(crate) fn pose_from(py: Python<'_>, x: f64, y: f64, heading: f64) -> PyResult<Pose> {
    check_finite(py, "x", x)?;
    check_finite(py, "y", y)?;
    check_finite(py, "heading", heading)?;
    Ok(Pose {
        x: mm(x),
        y: mm(y),
        theta: deg(heading),
    })
}
