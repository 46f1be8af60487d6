//! What a run returns: why it ended, when, what happened, and where everything went.

use pyo3::prelude::*;
use pyo3::types::{PyByteArray, PyDict, PyList};

use mobot_core::Event;
use mobot_core::cache::WriteOut;
use mobot_core::events::EndKind;
use mobot_sim::BodyId;

use crate::world_core::Sim;

/// Poses of every robot and object at every control tick of a run.
pub(crate) struct Trajectories {
    bodies: Vec<(String, BodyId)>,
    /// Per body: rows of (time s, x mm, y mm, heading degrees).
    rows: Vec<Vec<f64>>,
}

impl Trajectories {
    /// Starts with the poses now.
    pub(crate) fn new(sim: &Sim) -> Trajectories {
        let bodies: Vec<(String, BodyId)> = sim
            .robots
            .iter()
            .map(|r| (r.name.clone(), r.body))
            .chain(sim.objects.iter().map(|o| (o.name.clone(), o.body)))
            .collect();
        let mut t = Trajectories {
            rows: vec![Vec::new(); bodies.len()],
            bodies,
        };
        t.sample(sim);
        t
    }

    /// Adds the poses now.
    pub(crate) fn sample(&mut self, sim: &Sim) {
        let world = sim.runner.world();
        let time = world.time();
        for ((_, body), rows) in self.bodies.iter().zip(&mut self.rows) {
            if let Ok(p) = world.pose(*body) {
                rows.extend_from_slice(&[time, p.x * 1000.0, p.y * 1000.0, p.theta.to_degrees()]);
            }
        }
    }
}

/// The result of `World.run`.
#[pyclass(module = "mobot._mobot", frozen, get_all)]
pub struct RunResult {
    /// `"until"`, `"strayed"` (a scenario's goal can no longer be met), `"timeout"` or
    /// `"finished"`.
    pub reason: &'static str,
    /// Simulated seconds at the end of the run.
    pub time: f64,
    /// What happened, in order: dicts with at least `time`, `robot` and `kind`.
    pub events: Py<PyList>,
    /// Per robot and object name: a numpy array of shape (n, 4), rows (time s, x mm, y mm,
    /// heading degrees), one per control tick from the start of the run.
    pub trajectories: Py<PyDict>,
}

fn event_dict<'py>(py: Python<'py>, robot: &str, e: &Event) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let at = match e {
        Event::MotionStarted { at, .. }
        | Event::MotionEnded { at, .. }
        | Event::Impediment { at, .. }
        | Event::ContactChange { at, .. }
        | Event::Collision { at, .. }
        | Event::CacheWriteOut { at, .. }
        | Event::ButtonPressed { at, .. } => *at,
    };
    d.set_item("time", at.0 as f64 / 1e6)?;
    d.set_item("robot", robot)?;
    d.set_item("kind", e.name())?;
    let severity = match e.severity() {
        mobot_core::events::Severity::Info => "info",
        mobot_core::events::Severity::Warning => "warning",
    };
    d.set_item("severity", severity)?;
    match e {
        Event::MotionStarted { motion, .. } => d.set_item("motion", motion.name())?,
        Event::MotionEnded { motion, end, .. } => {
            d.set_item("motion", motion.name())?;
            let end = match end {
                EndKind::Until => "until",
                EndKind::Completed => "completed",
                EndKind::Impediment => "impediment",
                EndKind::Error => "error",
                EndKind::Cancelled => "cancelled",
            };
            d.set_item("end", end)?;
        }
        Event::Impediment { status, .. } => {
            d.set_item("motion", status.motion.name())?;
            d.set_item("distance", f64::from(status.distance))?;
        }
        Event::ContactChange { before, after, .. } => {
            d.set_item("before", *before)?;
            d.set_item("after", *after)?;
        }
        Event::Collision { axis, .. } => d.set_item("axis", format!("{axis:?}").to_lowercase())?,
        Event::CacheWriteOut { report, .. } => {
            let reason = match report.reason {
                WriteOut::Forced => "forced",
                WriteOut::ModuleReset { .. } => "module_reset",
            };
            d.set_item("reason", reason)?;
            d.set_item("written", report.written)?;
        }
        Event::ButtonPressed { button, .. } => d.set_item("button", button.0)?,
    }
    Ok(d)
}

impl RunResult {
    pub(crate) fn new(
        py: Python<'_>,
        reason: &'static str,
        sim: &mut Sim,
        traj: Trajectories,
    ) -> PyResult<RunResult> {
        let events = PyList::empty(py);
        for logged in sim.runner.take_log() {
            let name = sim
                .robots
                .get(logged.robot.0)
                .map_or("?", |r| r.name.as_str());
            events.append(event_dict(py, name, &logged.event)?)?;
        }
        // What the last tick's tasks did after the world's last step (e.g. the end of the
        // motion that finished the run) is still in the robots' own logs.
        for r in &sim.robots {
            while let Some(e) = r.core.pop_event() {
                events.append(event_dict(py, &r.name, &e)?)?;
            }
        }
        let numpy = py.import("numpy")?;
        let float64 = numpy.getattr("float64")?;
        let trajectories = PyDict::new(py);
        for ((name, _), rows) in traj.bodies.iter().zip(&traj.rows) {
            let bytes: Vec<u8> = rows.iter().flat_map(|v| v.to_ne_bytes()).collect();
            let buf = PyByteArray::new(py, &bytes);
            let kwargs = PyDict::new(py);
            kwargs.set_item("dtype", &float64)?;
            let arr = numpy
                .call_method("frombuffer", (buf,), Some(&kwargs))?
                .call_method1("reshape", (-1i64, 4i64))?;
            trajectories.set_item(name, arr)?;
        }
        Ok(RunResult {
            reason,
            time: sim.time(),
            events: events.unbind(),
            trajectories: trajectories.unbind(),
        })
    }
}

#[pymethods]
impl RunResult {
    fn __repr__(&self, py: Python<'_>) -> String {
        format!(
            "RunResult(reason={:?}, time={:.3}, events={})",
            self.reason,
            self.time,
            self.events.bind(py).len()
        )
    }
}
