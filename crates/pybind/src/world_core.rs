//! The world's state on its own thread ([`WorldCore`]: the runner, the robots and objects by
//! name, the scheduler of a run in progress) and the [`Handle`] through which Python objects and
//! program threads reach it. The Python classes (`World`, `Robot`, `Object`, motions, circuits)
//! reach the world only through these; it holds a run's `Sched` but uses no Python class.

use std::cell::RefCell;
use std::rc::Rc;
use std::sync::Arc;

use pyo3::prelude::*;

use mobot_circuits::BumperLayout;
use mobot_core::Robot as CoreRobot;
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{BodyId, SimBus};

use crate::errors::{sim_error, simulation_error, unknown};
use crate::hub::{AnyBox, Hub, Msg, Op, Reply, current_task, rpc};
use crate::scenario::Origin;
use crate::sched::Sched;

/// One robot, as the world keeps it.
pub(crate) struct RobotRec {
    pub(crate) name: String,
    pub(crate) body: BodyId,
    pub(crate) core: Rc<CoreRobot<SimBus>>,
    pub(crate) bus: SimBus,
    pub(crate) layout: BumperLayout,
    /// `r.impediment_handler`.
    pub(crate) handler: Option<Py<PyAny>>,
    /// `r.set_button_action(i, thunk)`, by button.
    pub(crate) buttons: Vec<(u8, Py<PyAny>)>,
    /// Presses not yet seen by a tick (bit i = button i).
    pub(crate) presses: u32,
}

/// One object.
pub(crate) struct ObjRec {
    pub(crate) name: String,
    pub(crate) body: BodyId,
}

/// Everything of a world that is not Python: the runner and what the binding adds.
pub(crate) struct Sim {
    pub(crate) runner: Runner,
    pub(crate) robots: Vec<RobotRec>,
    pub(crate) objects: Vec<ObjRec>,
    pub(crate) floor_friction: f64,
    /// The scenario the world came from, if it did.
    pub(crate) origin: Option<Origin>,
}

impl Sim {
    pub(crate) fn adopt_robot(&mut self, name: String, id: RobotId) -> PyResult<()> {
        let core = self
            .runner
            .core(id)
            .map_err(|e| Python::attach(|py| sim_error(py, e)))?
            .clone();
        let body = self
            .runner
            .body(id)
            .map_err(|e| Python::attach(|py| sim_error(py, e)))?;
        let bus = core.with_bus(|b| b.inner().clone());
        let layout = core.with_bus(|b| BumperLayout::of(&*b));
        self.robots.push(RobotRec {
            name,
            body,
            core,
            bus,
            layout,
            handler: None,
            buttons: Vec::new(),
            presses: 0,
        });
        Ok(())
    }

    /// The robot called `name`.
    pub(crate) fn robot_index(&self, py: Python<'_>, name: &str) -> PyResult<usize> {
        self.robots
            .iter()
            .position(|r| r.name == name)
            .ok_or_else(|| unknown(py, "robot", name))
    }

    /// The object called `name`.
    pub(crate) fn object_index(&self, py: Python<'_>, name: &str) -> PyResult<usize> {
        self.objects
            .iter()
            .position(|o| o.name == name)
            .ok_or_else(|| unknown(py, "object", name))
    }

    /// Ground truth pose of `body` in mm, mm, degrees.
    pub(crate) fn pose_mm(&self, py: Python<'_>, body: BodyId) -> PyResult<(f64, f64, f64)> {
        let p = self
            .runner
            .world()
            .pose(body)
            .map_err(|e| sim_error(py, e))?;
        Ok((p.x * 1000.0, p.y * 1000.0, p.theta.to_degrees()))
    }

    /// One control tick of the world (no program runs).
    pub(crate) fn tick(&mut self, py: Python<'_>) -> PyResult<()> {
        self.runner.tick().map_err(|e| sim_error(py, e))
    }

    /// Simulated seconds.
    pub(crate) fn time(&self) -> f64 {
        self.runner.world().time()
    }

    /// Notes a change by hand (a robot, object or wall added, a fault injected): the world is
    /// no longer its scenario as loaded.
    pub(crate) fn changed(&mut self) {
        if let Some(o) = &mut self.origin {
            o.changed = true;
        }
    }
}

/// The world's state on its own thread (never shared with another thread).
#[pyclass(unsendable, module = "mobot._mobot")]
pub struct WorldCore {
    pub(crate) sim: RefCell<Sim>,
    pub(crate) sched: RefCell<Option<Sched>>,
    /// A motion or circuit called outside a run is advancing the world (its predicate may be
    /// running now).
    pub(crate) inline: std::cell::Cell<bool>,
}

impl WorldCore {
    /// Whether the world is advancing already: in a run, or in a motion outside one. A motion,
    /// sleep or step started now (from a predicate, a handler or `until`) is refused.
    pub(crate) fn busy(&self) -> bool {
        self.sched.borrow().is_some() || self.inline.get()
    }

    /// Runs `f` (a motion or circuit outside a run) with the world marked busy.
    pub(crate) fn advancing<R>(&self, f: impl FnOnce() -> R) -> R {
        struct Reset<'a>(&'a std::cell::Cell<bool>);
        impl Drop for Reset<'_> {
            fn drop(&mut self) {
                self.0.set(false);
            }
        }
        self.inline.set(true);
        let _reset = Reset(&self.inline);
        f()
    }
}

/// A shareable handle on a world: usable from the world's thread directly and from its programs'
/// threads through the hub.
pub(crate) struct Handle {
    pub(crate) core: Py<WorldCore>,
    pub(crate) hub: Arc<Hub>,
}

impl Handle {
    /// Another handle on the same world.
    pub(crate) fn clone_ref(&self, py: Python<'_>) -> Handle {
        Handle {
            core: self.core.clone_ref(py),
            hub: self.hub.clone(),
        }
    }

    /// Whether this thread owns the world.
    pub(crate) fn on_owner(&self) -> bool {
        std::thread::current().id() == self.hub.owner
    }

    /// Runs `f` on the world: here if this thread owns it, else on the owner through the hub
    /// (this thread must then be one of the world's programs).
    pub(crate) fn exec<R, F>(&self, py: Python<'_>, f: F) -> PyResult<R>
    where
        R: Send + 'static,
        F: for<'py> FnOnce(Python<'py>, &WorldCore) -> PyResult<R> + Send + 'static,
    {
        if self.on_owner() {
            let core = self.core.bind(py).borrow();
            return f(py, &core);
        }
        match current_task() {
            Some(ctx) if Arc::ptr_eq(&ctx.hub, &self.hub) => {
                let op: Op = Box::new(move |py, w| f(py, w).map(|r| Box::new(r) as AnyBox));
                match rpc(py, &ctx, Msg::Op(op)) {
                    Reply::Value(Ok(b)) => b
                        .downcast::<R>()
                        .map(|b| *b)
                        .map_err(|_| simulation_error(py, "a world call answered the wrong type")),
                    Reply::Value(Err(e)) | Reply::Outcome(Err(e)) => Err(e),
                    Reply::Cancel => Err(crate::errors::cancelled(py)),
                    _ => Err(simulation_error(
                        py,
                        "unexpected answer from the world's thread",
                    )),
                }
            }
            Some(_) => Err(simulation_error(
                py,
                "this program belongs to another world than the one it used",
            )),
            None => Err(simulation_error(
                py,
                "a world can be used only from the thread that made it and from its programs",
            )),
        }
    }
}
