//! `mobot.Object`: a piece of furniture's ground truth.

use pyo3::prelude::*;

use crate::world_core::Handle;

/// A piece of furniture in a world.
#[pyclass(module = "mobot._mobot", frozen)]
pub struct Object {
    pub(crate) h: Handle,
    pub(crate) index: usize,
    pub(crate) name: String,
}

#[pymethods]
impl Object {
    /// Its name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// Ground truth (x mm, y mm, heading degrees) of the shape's frame.
    #[getter]
    fn pose(&self, py: Python<'_>) -> PyResult<(f64, f64, f64)> {
        let i = self.index;
        self.h.exec(py, move |py, w| {
            let sim = w.sim.borrow();
            sim.pose_mm(py, sim.objects[i].body)
        })
    }

    /// Cumulative signed rotation in degrees since the object was added (unwrapped).
    #[getter]
    fn turned(&self, py: Python<'_>) -> PyResult<f64> {
        let i = self.index;
        self.h.exec(py, move |py, w| {
            let sim = w.sim.borrow();
            let t = sim
                .runner
                .world()
                .turned(sim.objects[i].body)
                .map_err(|e| crate::errors::sim_error(py, e))?;
            Ok(t.to_degrees())
        })
    }

    /// (vx mm/s, vy mm/s, omega degrees/s) of the reference point.
    #[getter]
    fn velocity(&self, py: Python<'_>) -> PyResult<(f64, f64, f64)> {
        let i = self.index;
        self.h.exec(py, move |py, w| {
            let sim = w.sim.borrow();
            let v = sim
                .runner
                .world()
                .velocity(sim.objects[i].body)
                .map_err(|e| crate::errors::sim_error(py, e))?;
            Ok((v.vx * 1000.0, v.vy * 1000.0, v.omega.to_degrees()))
        })
    }

    fn __repr__(&self) -> String {
        format!("Object({:?})", self.name)
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Object>().is_ok_and(|o| {
            let o = o.get();
            o.index == self.index && std::sync::Arc::ptr_eq(&o.h.hub, &self.h.hub)
        })
    }

    fn __hash__(&self) -> u64 {
        (std::sync::Arc::as_ptr(&self.h.hub) as usize as u64) ^ ((self.index as u64) << 48) ^ 0x0b
    }
}
