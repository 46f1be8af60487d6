//! `mobot.Robot`: the handle a program gets, with the report's motions, sensors, defaults,
//! impediment handling, cache and action cues.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use mobot_core::bus::{BumperRing, Color, SonarRing};
use mobot_core::units::{LedId, SonarId};
use mobot_core::{DefaultKey, MotionKind};

use crate::errors::{arg_error, invalid, mobot_error};
use crate::hub::{Msg, Reply, current_task, rpc, tolerate_step, tolerating};
use crate::motion::{self, MotionReq};
use crate::units::check_finite;
use crate::world_core::Handle;

/// A robot of a world.
#[pyclass(module = "mobot._mobot", frozen)]
pub struct Robot {
    pub(crate) h: Handle,
    pub(crate) index: usize,
    pub(crate) name: String,
}

impl Robot {
    /// Runs a motion: on a program's thread it waits for the stepper; on the world's thread
    /// outside a run the world advances until the motion ends.
    fn motion(&self, py: Python<'_>, req: MotionReq) -> PyResult<Py<PyAny>> {
        if self.h.on_owner() {
            let busy = self.h.core.bind(py).borrow().busy();
            if busy {
                return Err(mobot_error(
                    py,
                    "a motion cannot start inside a predicate, a handler or run()'s until",
                ));
            }
            return motion::run_inline(py, &self.h, req);
        }
        let ctx = self.task(py)?;
        match rpc(py, &ctx, Msg::Motion(Box::new(req))) {
            Reply::Outcome(r) => r,
            Reply::Cancel => Err(crate::errors::cancelled(py)),
            Reply::Value(Err(e)) => Err(e),
            _ => Err(crate::errors::simulation_error(
                py,
                "unexpected answer to a motion",
            )),
        }
    }

    /// This thread's task link, if it is one of this world's programs.
    fn task(&self, py: Python<'_>) -> PyResult<crate::hub::TaskCtx> {
        match current_task() {
            Some(ctx) if std::sync::Arc::ptr_eq(&ctx.hub, &self.h.hub) => Ok(ctx),
            _ => Err(crate::errors::simulation_error(
                py,
                "a robot can be used only from its world's thread and from its world's programs",
            )),
        }
    }

    fn key(py: Python<'_>, key: &str) -> PyResult<DefaultKey> {
        key.parse::<DefaultKey>()
            .map_err(|e| invalid(py, "key", format!("{e}, got {key:?}")))
    }
}

#[pymethods]
impl Robot {
    /// Its name.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// Ground truth (x mm, y mm, heading degrees).
    #[getter]
    fn pose(&self, py: Python<'_>) -> PyResult<(f64, f64, f64)> {
        let i = self.index;
        self.h.exec(py, move |py, w| {
            let sim = w.sim.borrow();
            sim.pose_mm(py, sim.robots[i].body)
        })
    }

    /// `(translate ...)` (Figures 13-14): distances in mm, speeds in mm/s. Returns `until`'s
    /// value if it stopped the motion, `True` if `by` completed, `"impediment"` if an
    /// impediment occurred while tolerated, or the impediment handler's value. `compliant=level`
    /// leaves the axis compliant instead of driving it (section 5.3, property 5): it holds still
    /// but yields to any push above `level` (torque units), or is free at 0; with `by` the motion
    /// ends once pushed that far. The axis's torque limit is put back when the motion ends.
    #[pyo3(signature = (*, by = None, vel = None, accel = None, dir = None, torque = None, until = None, on_exit = None, compliant = None))]
    #[allow(clippy::too_many_arguments)]
    fn translate(
        &self,
        py: Python<'_>,
        by: Option<f64>,
        vel: Option<f64>,
        accel: Option<f64>,
        dir: Option<f64>,
        torque: Option<f64>,
        until: Option<Py<PyAny>>,
        on_exit: Option<&str>,
        compliant: Option<f64>,
    ) -> PyResult<Py<PyAny>> {
        let kw = (by, vel, accel, dir, torque, compliant);
        self.motion_call(py, MotionKind::Translate, kw, until, on_exit)
    }

    /// `(rotate ...)`: as `translate`, with `by` in degrees and `vel` in degrees/s
    /// (counter-clockwise positive).
    #[pyo3(signature = (*, by = None, vel = None, accel = None, dir = None, torque = None, until = None, on_exit = None, compliant = None))]
    #[allow(clippy::too_many_arguments)]
    fn rotate(
        &self,
        py: Python<'_>,
        by: Option<f64>,
        vel: Option<f64>,
        accel: Option<f64>,
        dir: Option<f64>,
        torque: Option<f64>,
        until: Option<Py<PyAny>>,
        on_exit: Option<&str>,
        compliant: Option<f64>,
    ) -> PyResult<Py<PyAny>> {
        let kw = (by, vel, accel, dir, torque, compliant);
        self.motion_call(py, MotionKind::Rotate, kw, until, on_exit)
    }

    /// `(set-default! key value)`; keys: vel accel dir torque rotate_vel rotate_accel
    /// rotate_dir rotate_torque.
    fn set_default(&self, py: Python<'_>, key: &str, value: f64) -> PyResult<()> {
        let k = Robot::key(py, key)?;
        let i = self.index;
        self.h.exec(py, move |py, w| {
            let sim = w.sim.borrow();
            sim.robots[i]
                .core
                .set_default(k, value as f32)
                .map_err(|e| arg_error(py, &e))
        })
    }

    /// `(get-default key)`.
    fn get_default(&self, py: Python<'_>, key: &str) -> PyResult<f64> {
        let k = Robot::key(py, key)?;
        let i = self.index;
        self.h.exec(py, move |_, w| {
            Ok(f64::from(w.sim.borrow().robots[i].core.get_default(k)))
        })
    }

    /// `(stop)`: halts both axes.
    fn stop(&self, py: Python<'_>) -> PyResult<()> {
        let i = self.index;
        self.h.exec(py, move |_, w| {
            let core = w.sim.borrow().robots[i].core.clone();
            let _ = core.stop();
            Ok(())
        })
    }

    /// `(read-bumpers)`: bit i set when switch i is compressed.
    fn read_bumpers(&self, py: Python<'_>) -> PyResult<u32> {
        let i = self.index;
        self.h.exec(py, move |_, w| {
            let core = w.sim.borrow().robots[i].core.clone();
            Ok(core.read_bumpers().map_or(0, |m| m.0))
        })
    }

    /// How many bumper switches.
    #[getter]
    fn bumper_count(&self, py: Python<'_>) -> PyResult<u8> {
        let i = self.index;
        self.h.exec(py, move |_, w| {
            Ok(w.sim.borrow().robots[i].core.with_bus(|b| b.switch_count()))
        })
    }

    /// `(read-sonar i)`: range in mm, `None` when nothing echoes.
    fn read_sonar(&self, py: Python<'_>, i: i64) -> PyResult<Option<f64>> {
        let r = self.index;
        self.h.exec(py, move |py, w| {
            let core = w.sim.borrow().robots[r].core.clone();
            let n = core.with_bus(|b| b.sonar_count());
            if i < 0 || i >= i64::from(n) {
                return Err(invalid(
                    py,
                    "i",
                    format!("no sonar {i} (this robot has {n})"),
                ));
            }
            Ok(core
                .read_sonar(SonarId(i as u8))
                .ok()
                .flatten()
                .map(|m| f64::from(m.0)))
        })
    }

    /// How many sonar units.
    #[getter]
    fn sonar_count(&self, py: Python<'_>) -> PyResult<u8> {
        let i = self.index;
        self.h.exec(py, move |_, w| {
            Ok(w.sim.borrow().robots[i].core.with_bus(|b| b.sonar_count()))
        })
    }

    /// Dead-reckoned (x mm, y mm, heading degrees) from the robot's own encoders.
    fn odometry(&self, py: Python<'_>) -> PyResult<(f64, f64, f64)> {
        let i = self.index;
        self.h.exec(py, move |_, w| {
            let core = w.sim.borrow().robots[i].core.clone();
            let p = core.odometry().unwrap_or_default();
            Ok((f64::from(p.x.0), f64::from(p.y.0), f64::from(p.heading.0)))
        })
    }

    /// `(measure-theta)`: the relative orientation (degrees) of the contacted face from the
    /// bumpers, `None` without contact.
    fn measure_theta(&self, py: Python<'_>) -> PyResult<Option<f64>> {
        let i = self.index;
        self.h.exec(py, move |_, w| {
            let core = w.sim.borrow().robots[i].core.clone();
            Ok(mobot_circuits::measure_theta(&*core)
                .ok()
                .flatten()
                .map(|d| f64::from(d.0)))
        })
    }

    /// `with r.tolerate_impediments(): ...`: inside, motions return `"impediment"` instead
    /// of raising (Figure 17 Example 3). The extent is the program's own code: other programs
    /// of the same robot keep the normal handling.
    fn tolerate_impediments(&self) -> Tolerate {
        Tolerate
    }

    /// `fn(robot, status)`, whose value an impeded motion returns; `None` (the default) stops
    /// the motors and raises `Impediment`.
    #[getter]
    fn get_impediment_handler(&self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
        let i = self.index;
        self.h.exec(py, move |py, w| {
            Ok(w.sim.borrow().robots[i]
                .handler
                .as_ref()
                .map(|f| f.clone_ref(py)))
        })
    }

    #[setter]
    fn set_impediment_handler(&self, py: Python<'_>, f: Option<Py<PyAny>>) -> PyResult<()> {
        if let Some(f) = &f {
            if !f.bind(py).is_callable() {
                return Err(invalid(
                    py,
                    "impediment_handler",
                    "must be callable fn(robot, status) or None",
                ));
            }
        }
        let i = self.index;
        self.h.exec(py, move |_, w| {
            w.sim.borrow_mut().robots[i].handler = f;
            Ok(())
        })
    }

    /// What the write-through cache saved: `writes_sent`, `writes_skipped`, `reads`.
    fn bus_stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let i = self.index;
        let s = self.h.exec(py, move |_, w| {
            Ok(w.sim.borrow().robots[i].core.bus_stats())
        })?;
        let d = PyDict::new(py);
        d.set_item("writes_sent", s.writes_sent)?;
        d.set_item("writes_skipped", s.writes_skipped)?;
        d.set_item("reads", s.reads)?;
        Ok(d)
    }

    /// Forces the cached parameters out to the modules (Figure 16's `write-wb-state`); returns
    /// how many were written.
    fn write_cache(&self, py: Python<'_>) -> PyResult<u8> {
        let i = self.index;
        self.h.exec(py, move |_, w| {
            let core = w.sim.borrow().robots[i].core.clone();
            Ok(core.write_cache().unwrap_or(0))
        })
    }

    /// Whether the write-through cache is in use; `False` sends every write to the bus.
    #[getter]
    fn get_cache_enabled(&self, py: Python<'_>) -> PyResult<bool> {
        let i = self.index;
        self.h.exec(py, move |_, w| {
            Ok(w.sim.borrow().robots[i].core.cache_enabled())
        })
    }

    #[setter]
    fn set_cache_enabled(&self, py: Python<'_>, on: bool) -> PyResult<()> {
        let i = self.index;
        self.h.exec(py, move |_, w| {
            w.sim.borrow().robots[i].core.set_cache_enabled(on);
            Ok(())
        })
    }

    /// `(set-button-action! i thunk)`: `thunk()` runs as its own task when button `i` is
    /// pressed during a run (a press while it runs is ignored); `None` removes the action.
    fn set_button_action(&self, py: Python<'_>, i: u8, thunk: Option<Py<PyAny>>) -> PyResult<()> {
        if let Some(t) = &thunk {
            if !t.bind(py).is_callable() {
                return Err(invalid(py, "thunk", "must be callable thunk() or None"));
            }
        }
        let r = self.index;
        self.h.exec(py, move |py, w| {
            let mut sim = w.sim.borrow_mut();
            let rec = &mut sim.robots[r];
            let n = rec
                .core
                .with_bus(|b| mobot_core::bus::Buttons::button_count(&*b));
            if i >= n {
                return Err(invalid(
                    py,
                    "i",
                    format!("no button {i} (this robot has {n})"),
                ));
            }
            rec.buttons.retain(|(b, _)| *b != i);
            if let Some(t) = thunk {
                rec.buttons.push((i, t));
            }
            Ok(())
        })
    }

    /// A person presses button `i`: its action starts at the next control tick of a run.
    fn press_button(&self, py: Python<'_>, i: u8) -> PyResult<()> {
        let r = self.index;
        self.h.exec(py, move |py, w| {
            let mut sim = w.sim.borrow_mut();
            let rec = &mut sim.robots[r];
            let n = rec
                .core
                .with_bus(|b| mobot_core::bus::Buttons::button_count(&*b));
            if i >= n {
                return Err(invalid(
                    py,
                    "i",
                    format!("no button {i} (this robot has {n})"),
                ));
            }
            rec.presses |= 1 << i;
            Ok(())
        })
    }

    /// Lights LED `i` in `color` ("off", "red", "green", "yellow", "blue").
    fn set_led(&self, py: Python<'_>, i: u8, color: &str) -> PyResult<()> {
        let c = Color::from_name(color).ok_or_else(|| {
            invalid(
                py,
                "color",
                format!("unknown colour {color:?} (off, red, green, yellow, blue)"),
            )
        })?;
        let r = self.index;
        self.h.exec(py, move |py, w| {
            let core = w.sim.borrow().robots[r].core.clone();
            let n = core.with_bus(|b| mobot_core::bus::Leds::led_count(&*b));
            if i >= n {
                return Err(invalid(py, "i", format!("no LED {i} (this robot has {n})")));
            }
            let _ = core.set_led(LedId(i), c);
            Ok(())
        })
    }

    /// The colour LED `i` shows.
    fn led(&self, py: Python<'_>, i: u8) -> PyResult<&'static str> {
        let r = self.index;
        self.h.exec(py, move |_, w| {
            Ok(w.sim.borrow().robots[r].bus.led(LedId(i)).name())
        })
    }

    /// Starts `fn(robot)` as another task of this robot (from the next tick; outside a run,
    /// with the next run).
    fn spawn(&self, py: Python<'_>, f: Py<PyAny>) -> PyResult<()> {
        if !f.bind(py).is_callable() {
            return Err(invalid(py, "fn", "must be callable fn(robot)"));
        }
        let r = self.index;
        let h = self.h.clone_ref(py);
        self.h
            .exec(py, move |py, w| crate::sched::spawn(py, w, &h, r, f))
    }

    /// Waits `seconds` of simulated time (on the world's thread outside a run, the world
    /// advances).
    fn sleep(&self, py: Python<'_>, seconds: f64) -> PyResult<()> {
        check_finite(py, "seconds", seconds)?;
        if seconds < 0.0 {
            return Err(invalid(
                py,
                "seconds",
                format!("must be zero or more, got {seconds}"),
            ));
        }
        if self.h.on_owner() {
            let core = self.h.core.bind(py).borrow();
            if core.busy() {
                return Err(mobot_error(
                    py,
                    "sleep() cannot be called inside a predicate",
                ));
            }
            let end = core.sim.borrow().time() + seconds;
            loop {
                let t = core.sim.borrow().time();
                let dt = 0.5 * core.sim.borrow().runner.world().dt();
                if t >= end - dt {
                    return Ok(());
                }
                core.sim.borrow_mut().tick(py)?;
                py.check_signals()?;
            }
        }
        let ctx = self.task(py)?;
        match rpc(py, &ctx, Msg::Sleep(seconds)) {
            Reply::Slept => Ok(()),
            Reply::Cancel => Err(crate::errors::cancelled(py)),
            Reply::Value(Err(e)) | Reply::Outcome(Err(e)) => Err(e),
            _ => Err(crate::errors::simulation_error(
                py,
                "unexpected answer to a sleep",
            )),
        }
    }

    /// Runs one of the report's circuits or protocols from Rust on this robot (what
    /// `mobot.circuits` and `mobot.protocols` call): blocks until it ends (the protocols never
    /// do) and returns its outcome.
    #[pyo3(signature = (name, *, path = None, corner_radius = None, slid = "left", from_normal = 0.0, params = None))]
    #[allow(clippy::too_many_arguments)]
    fn _circuit(
        &self,
        py: Python<'_>,
        name: String,
        path: Option<Vec<(f32, f32)>>,
        corner_radius: Option<f32>,
        slid: &str,
        from_normal: f32,
        params: Option<Bound<'_, PyDict>>,
    ) -> PyResult<Py<PyAny>> {
        let slid = match slid {
            "left" => mobot_circuits::Slide::Left,
            "right" => mobot_circuits::Slide::Right,
            other => {
                return Err(invalid(
                    py,
                    "slid",
                    format!("must be \"left\" or \"right\", got {other:?}"),
                ));
            }
        };
        check_finite(py, "from_normal", f64::from(from_normal))?;
        crate::circuits::check_name(py, &name)?;
        let params = crate::params::parse(py, &name, params.as_ref())?;
        let mut req = crate::circuits::CircuitReq {
            robot: self.index,
            name,
            path: path.map(|p| p.into_iter().map(|(x, y)| [x, y]).collect()),
            corner_radius,
            slid,
            from_normal,
            params,
        };
        crate::circuits::check(py, &mut req)?;
        if self.h.on_owner() {
            let busy = self.h.core.bind(py).borrow().busy();
            if busy {
                return Err(mobot_error(
                    py,
                    "a circuit cannot start inside a predicate or a handler",
                ));
            }
            return crate::circuits::run_inline(py, &self.h, req);
        }
        let ctx = self.task(py)?;
        match rpc(py, &ctx, Msg::Circuit(Box::new(req))) {
            Reply::Outcome(r) => r,
            Reply::Cancel => Err(crate::errors::cancelled(py)),
            Reply::Value(Err(e)) => Err(e),
            _ => Err(crate::errors::simulation_error(
                py,
                "unexpected answer to a circuit",
            )),
        }
    }

    fn __repr__(&self) -> String {
        format!("Robot({:?})", self.name)
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other.cast::<Robot>().is_ok_and(|o| {
            let o = o.get();
            o.index == self.index && std::sync::Arc::ptr_eq(&o.h.hub, &self.h.hub)
        })
    }

    fn __hash__(&self) -> u64 {
        (std::sync::Arc::as_ptr(&self.h.hub) as usize as u64) ^ ((self.index as u64) << 48)
    }
}

impl Robot {
    fn motion_call(
        &self,
        py: Python<'_>,
        kind: MotionKind,
        keywords: motion::Keywords,
        until: Option<Py<PyAny>>,
        on_exit: Option<&str>,
    ) -> PyResult<Py<PyAny>> {
        let args = motion::motion_args(py, kind, keywords, on_exit)?;
        if let Some(u) = &until {
            if !u.bind(py).is_callable() {
                return Err(invalid(
                    py,
                    "until",
                    "must be a callable until(status) or None",
                ));
            }
        }
        let req = MotionReq {
            robot: self.index,
            args,
            until,
            tolerate: tolerating(),
        };
        self.motion(py, req)
    }
}

/// The context manager of `tolerate_impediments()`.
#[pyclass(module = "mobot._mobot", frozen)]
pub struct Tolerate;

#[pymethods]
impl Tolerate {
    fn __enter__(&self) {
        tolerate_step(true);
    }

    #[pyo3(signature = (*_exc))]
    fn __exit__(&self, _exc: &Bound<'_, pyo3::types::PyTuple>) -> bool {
        tolerate_step(false);
        false
    }
}
