//! Motions from Python: the keywords checked at the call, the motion driven tick by tick by the
//! world's thread, the user's predicate called with a status object, and the outcome turned into
//! the Python result (Figures 13, 14 and 17).

use std::convert::Infallible;
use std::task::Poll;

use pyo3::intern;
use pyo3::prelude::*;

use mobot_circuits::BumperLayout;
use mobot_core::bus::Direction;
use mobot_core::motion::{MotionArgs, MotionRun};
use mobot_core::predicate::Until;
use mobot_core::{MotionError, MotionKind, MotionStatus, OnExit, Outcome};

use crate::errors::{AXIS_BUSY, IMPEDIMENT, MODULE_RESET, arg_error, invalid};
use crate::robot::Robot;
use crate::status::Status;
use crate::units::{check_finite, check_positive};
use crate::world_core::{Handle, WorldCore};

/// A motion asked for by a program: which robot, its keywords, its predicate, and whether
/// `tolerate_impediments` was in force where it was called.
pub(crate) struct MotionReq {
    pub(crate) robot: usize,
    pub(crate) args: MotionArgs,
    pub(crate) until: Option<Py<PyAny>>,
    pub(crate) tolerate: bool,
}

/// A started motion waiting for its end.
pub(crate) struct MotionWait {
    pub(crate) run: MotionRun,
    pub(crate) req: MotionReq,
}

/// The numeric keywords of one call, as given: `by`, `vel`, `accel`, `dir`, `torque`,
/// `compliant`.
pub(crate) type Keywords = (
    Option<f64>,
    Option<f64>,
    Option<f64>,
    Option<f64>,
    Option<f64>,
    Option<f64>,
);

/// Checks the keywords of one `translate`/`rotate` call (before anything moves).
pub(crate) fn motion_args(
    py: Python<'_>,
    kind: MotionKind,
    (by, vel, accel, dir, torque, compliant): Keywords,
    on_exit: Option<&str>,
) -> PyResult<MotionArgs> {
    let mut a = MotionArgs::new(kind);
    if let Some(v) = compliant {
        check_finite(py, "compliant", v)?;
        if v < 0.0 {
            return Err(invalid(
                py,
                "compliant",
                format!("must be zero or more, got {v}"),
            ));
        }
        a.compliant = Some(v as f32);
    }
    if let Some(v) = by {
        a.by = Some(check_finite(py, "by", v)? as f32);
    }
    if let Some(v) = vel {
        a.vel = Some(check_positive(py, "vel", v)? as f32);
    }
    if let Some(v) = accel {
        a.accel = Some(check_positive(py, "accel", v)? as f32);
    }
    if let Some(v) = torque {
        a.torque = Some(check_positive(py, "torque", v)? as f32);
    }
    if let Some(d) = dir {
        a.dir = Some(if d == 1.0 {
            Direction::Forward
        } else if d == -1.0 {
            Direction::Reverse
        } else {
            return Err(invalid(py, "dir", format!("must be 1 or -1, got {d}")));
        });
    }
    a.on_exit = match on_exit {
        None | Some("stop") => OnExit::Stop,
        Some("continue") => OnExit::Continue,
        Some(other) => {
            return Err(invalid(
                py,
                "on_exit",
                format!("must be \"stop\" or \"continue\", got {other:?}"),
            ));
        }
    };
    Ok(a)
}

/// The user's `until` as the core's predicate: called with a [`Status`]; a falsy value goes on,
/// anything else ends the motion and is its result. An exception ends the motion too and is
/// kept for the program.
struct PyUntil<'a, 'py> {
    py: Python<'py>,
    f: Option<&'a Bound<'py, PyAny>>,
    layout: &'a BumperLayout,
    err: Option<PyErr>,
}

impl Until for PyUntil<'_, '_> {
    type Value = Py<PyAny>;
    const GIVEN: bool = true;
    fn check(&mut self, s: &MotionStatus) -> Option<Py<PyAny>> {
        let f = self.f?;
        let verdict = Bound::new(self.py, Status::new(s, self.layout))
            .and_then(|status| f.call1((status,)))
            .and_then(|v| v.is_truthy().map(|t| (v, t)));
        match verdict {
            Ok((v, true)) => Some(v.unbind()),
            Ok((_, false)) => None,
            Err(e) => {
                self.err = Some(e);
                Some(self.py.None())
            }
        }
    }
}

/// How a motion ended, before it becomes a Python value.
pub(crate) type Ended = (
    Result<Outcome<Py<PyAny>>, MotionError<Infallible>>,
    Option<PyErr>,
);

/// Starts `req`'s motion now.
pub(crate) fn start(w: &WorldCore, req: &MotionReq) -> Result<MotionRun, MotionError<Infallible>> {
    let core = w.sim.borrow().robots[req.robot].core.clone();
    MotionRun::start(&core, &req.args, req.until.is_some())
}

/// One control tick of a started motion: its status read and its predicate evaluated.
pub(crate) fn poll(py: Python<'_>, w: &WorldCore, mw: &mut MotionWait) -> Poll<Ended> {
    // The borrow ends before the predicate runs: it may read the world itself.
    let (core, layout) = {
        let sim = w.sim.borrow();
        let r = &sim.robots[mw.req.robot];
        (r.core.clone(), r.layout)
    };
    let f = mw.req.until.as_ref().map(|u| u.bind(py));
    let mut until = PyUntil {
        py,
        f,
        layout: &layout,
        err: None,
    };
    match mw.run.poll(&*core, &mut until) {
        Poll::Pending => Poll::Pending,
        Poll::Ready(r) => Poll::Ready((r, until.err)),
    }
}

/// Cancels a started motion (its run is stopping): stops its axis unless `on_exit` said not to.
pub(crate) fn cancel(w: &WorldCore, mw: &mut MotionWait) {
    let core = w.sim.borrow().robots[mw.req.robot].core.clone();
    mw.run.cancel(&*core);
}

/// The Python result of a motion that ended: the predicate's value, `True` for a completed
/// `by`, `"impediment"` when tolerated, the handler's value, or the exception.
pub(crate) fn finish<'py>(
    py: Python<'py>,
    w: &WorldCore,
    h: &Handle,
    robot: usize,
    tolerate: bool,
    ended: Ended,
) -> PyResult<Py<PyAny>> {
    let (result, until_err) = ended;
    let (name, layout, core, handler) = {
        let sim = w.sim.borrow();
        let r = &sim.robots[robot];
        (
            r.name.clone(),
            r.layout,
            r.core.clone(),
            r.handler.as_ref().map(|f| f.clone_ref(py)),
        )
    };
    if let Some(e) = until_err {
        // A predicate that raised stops its robot.
        let _ = core.stop();
        return Err(e);
    }
    let impediment = intern!(py, "impediment");
    match result {
        Ok(Outcome::Until(v)) => Ok(v),
        Ok(Outcome::Completed) => Ok(true.into_pyobject(py)?.to_owned().into_any().unbind()),
        Ok(Outcome::Impediment) => Ok(impediment.clone().into_any().unbind()),
        Ok(Outcome::Handled(v)) => Ok(v.into_pyobject(py)?.into_any().unbind()),
        Err(MotionError::Impediment(s)) => {
            if tolerate {
                return Ok(impediment.clone().into_any().unbind());
            }
            let status = Bound::new(py, Status::new(&s, &layout))?;
            if let Some(f) = handler {
                let r = Robot {
                    h: h.clone_ref(py),
                    index: robot,
                    name,
                };
                return Ok(f.bind(py).call1((r, status))?.unbind());
            }
            // Figure 17 Example 2: "Error: Impediment translate 100".
            let msg = format!(
                "Impediment {} {:.0} ({} stalled after {:.1} {} in {:.2} s)",
                s.motion.name(),
                s.distance,
                name,
                s.distance,
                s.motion.unit(),
                s.time.0
            );
            Err(IMPEDIMENT.err(py, (msg, name, s.motion.name(), status)))
        }
        Err(MotionError::ModuleReset(s)) => {
            let status = Bound::new(py, Status::new(&s, &layout))?;
            let msg = format!(
                "the wheelbase of {name} reset during {} after {:.1} {}; its parameters were written back",
                s.motion.name(),
                s.distance,
                s.motion.unit()
            );
            Err(MODULE_RESET.err(py, (msg, name, s.motion.name(), status)))
        }
        Err(MotionError::AxisBusy(axis)) => Err(AXIS_BUSY.err(
            py,
            (format!(
                "{name}: the {axis:?} axis is already driven by another motion"
            ),),
        )),
        Err(MotionError::Arg(a)) => Err(arg_error(py, &a)),
        Err(MotionError::Bus(never)) => match never {},
    }
}

/// A motion called on the world's own thread with no run going on: the world advances until it
/// ends (the REPL of Figure 17). Ctrl-C stops it.
pub(crate) fn run_inline(py: Python<'_>, h: &Handle, req: MotionReq) -> PyResult<Py<PyAny>> {
    let core = h.core.bind(py).borrow();
    let w: &WorldCore = &core;
    w.advancing(|| advance(py, h, w, req))
}

fn advance(py: Python<'_>, h: &Handle, w: &WorldCore, req: MotionReq) -> PyResult<Py<PyAny>> {
    let robot = req.robot;
    let tolerate = req.tolerate;
    let run = match start(w, &req) {
        Ok(run) => run,
        Err(e) => return finish(py, w, h, robot, tolerate, (Err(e), None)),
    };
    let mut mw = MotionWait { run, req };
    loop {
        if let Poll::Ready(ended) = poll(py, w, &mut mw) {
            return finish(py, w, h, robot, tolerate, ended);
        }
        let stepped = w.sim.borrow_mut().tick(py);
        if let Err(e) = stepped.and_then(|()| py.check_signals()) {
            cancel(w, &mut mw);
            return Err(e);
        }
    }
}
