//! The world as Python sees it: `mobot.World`, and the state that stays on its thread.

use std::cell::RefCell;
use std::path::PathBuf;
use std::sync::Arc;

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::scenario::Model;
use mobot_sim::{BodyId, BodyKind, ObjectSpec, RecordingMeta, Shape, WallSpec, WorldConfig};

use crate::errors::{invalid, mobot_error, sim_error, simulation_error};
use crate::hub::Hub;
use crate::object::Object;
use crate::robot::Robot;
use crate::scenario::Origin;
use crate::sched::{self, Plan};
use crate::units::{Seed, check_finite, mm, pose_from};
use crate::world_core::{Handle, ObjRec, Sim, WorldCore};
use mobot_sim::limits;
use mobot_sim::load::{OVERLAP_TOLERANCE, overlap_message};

/// A simulated floor with robots, objects and walls (API.md: `mobot.World`).
#[pyclass(module = "mobot._mobot", frozen)]
pub struct World {
    pub(crate) h: Handle,
}

fn model_spec(py: Python<'_>, model: &str) -> PyResult<mobot_sim::RobotSpec> {
    let m = match model {
        "tommy" => Model::Tommy,
        "lily" => Model::Lily,
        "camel" => Model::Camel,
        "pusher" => Model::Pusher,
        _ => {
            return Err(invalid(
                py,
                "model",
                format!(
                    "unknown model {model:?} (expected \"tommy\", \"lily\", \"camel\" or \"pusher\")"
                ),
            ));
        }
    };
    Ok(mobot_sim::load::preset(m))
}

/// Refuses a body that would overlap one of `world`'s at the start, as the scenario loader does
/// (`mobot_sim::limits::overlap`): `add` builds it alone in a scratch world first, so a refused
/// body is never added. The error names `argument` (where the body goes).
fn admit(
    py: Python<'_>,
    world: &mobot_sim::World,
    name: &str,
    argument: &str,
    add: impl FnOnce(&mut mobot_sim::World) -> Result<BodyId, mobot_sim::SimError>,
) -> PyResult<()> {
    let count = world.body_ids().count() + 1;
    limits::body_count(count).map_err(|m| mobot_error(py, m))?;
    let mut probe = mobot_sim::World::new(WorldConfig::default()).map_err(|e| sim_error(py, e))?;
    // The world's own checks of the body (its name, its spec) come from the real add.
    if world.find(name).is_ok() {
        return Ok(());
    }
    let Ok(id) = add(&mut probe) else {
        return Ok(());
    };
    let found = limits::overlap(world, count - 1, &probe, id, OVERLAP_TOLERANCE)
        .map_err(|e| sim_error(py, e))?;
    match found {
        None => Ok(()),
        Some((other, depth)) => Err(invalid(
            py,
            argument,
            overlap_message(
                world.name(other).unwrap_or("?"),
                probe.name(id).unwrap_or("?"),
                depth,
            ),
        )),
    }
}

impl World {
    fn from_scenario(
        py: Python<'_>,
        source: mobot_sim::session::Source,
        seed: Option<u64>,
        arg: &str,
    ) -> PyResult<World> {
        let scenario = mobot_sim::scenario::parse(&source.file, &source.text)
            .map_err(|e| invalid(py, arg, e.to_string()))?;
        let seed = seed.unwrap_or(scenario.seed);
        let loaded = mobot_sim::load::load(&scenario, Some(seed))
            .map_err(|e| invalid(py, arg, e.to_string()))?;
        let names: Vec<String> = loaded.robots.iter().map(|r| r.name.clone()).collect();
        let runner = Runner::from_loaded(loaded).map_err(|e| sim_error(py, e))?;
        let mut sim = Sim {
            runner,
            robots: Vec::new(),
            objects: Vec::new(),
            floor_friction: scenario.world.floor_friction,
            origin: None,
        };
        for (i, name) in names.into_iter().enumerate() {
            sim.adopt_robot(name, RobotId(i))?;
        }
        let world = sim.runner.world();
        let objects: Vec<ObjRec> = world
            .body_ids()
            .filter(|&b| world.kind(b).ok() == Some(BodyKind::Object))
            .map(|body| ObjRec {
                name: world.name(body).unwrap_or("?").to_string(),
                body,
            })
            .collect();
        sim.objects = objects;
        sim.origin = Some(Origin {
            scenario,
            text: source.text,
            seed,
            started: false,
            changed: false,
        });
        World::from_runner(py, sim)
    }

    fn from_runner(py: Python<'_>, sim: Sim) -> PyResult<World> {
        let core = Py::new(
            py,
            WorldCore {
                sim: RefCell::new(sim),
                sched: RefCell::new(None),
                inline: std::cell::Cell::new(false),
            },
        )?;
        Ok(World {
            h: Handle {
                core,
                hub: Hub::new(std::thread::current().id()),
            },
        })
    }

    /// `run({...})`: the programs given.
    fn plan_programs(
        py: Python<'_>,
        world: &World,
        programs: &Bound<'_, PyDict>,
        until: Option<Py<PyAny>>,
        timeout: Option<f64>,
        record: Option<PathBuf>,
    ) -> PyResult<Plan> {
        let mut progs = Vec::new();
        for (k, v) in programs.iter() {
            let index = if let Ok(r) = k.cast::<Robot>() {
                let r = r.get();
                if !Arc::ptr_eq(&r.h.hub, &world.h.hub) {
                    return Err(invalid(
                        py,
                        "programs",
                        format!("robot {:?} is of another world", r.name),
                    ));
                }
                r.index
            } else if let Ok(name) = k.extract::<String>() {
                let core = world.h.core.bind(py).borrow();
                let sim = core.sim.borrow();
                sim.robot_index(py, &name)?
            } else {
                return Err(invalid(
                    py,
                    "programs",
                    "keys must be robot names or robots",
                ));
            };
            if !v.is_callable() {
                return Err(invalid(
                    py,
                    "programs",
                    "values must be callables program(robot)",
                ));
            }
            progs.push((index, v.unbind()));
        }
        let core = world.h.core.bind(py).borrow();
        let sim = core.sim.borrow();
        let start = sim.time();
        let scenario_name = match &sim.origin {
            // Python functions cannot be re-run from a file: the recording says so, and embeds
            // no scenario, so that `mobot replay --verify` refuses it instead of diverging.
            Some(o) => format!(
                "{} (Python programs: cannot be re-simulated)",
                o.scenario.name
            ),
            None => "python".to_string(),
        };
        Ok(Plan {
            programs: progs,
            until,
            end: timeout.map(|t| start + t),
            record,
            rust_programs: false,
            goal: None,
            meta: RecordingMeta {
                scenario_name,
                scenario_toml: String::new(),
                seed: sim.runner.world().config().seed,
                mobot_version: env!("CARGO_PKG_VERSION").to_string(),
            },
        })
    }

    /// `run()`: the scenario's own programs, to its goal.
    fn plan_scenario(
        py: Python<'_>,
        world: &World,
        until: Option<Py<PyAny>>,
        timeout: Option<f64>,
        record: Option<PathBuf>,
    ) -> PyResult<Plan> {
        let core = world.h.core.bind(py).borrow();
        if core.sched.borrow().is_some() {
            return Err(mobot_error(py, "this world is already running"));
        }
        let mut sim = core.sim.borrow_mut();
        let Some(mut origin) = sim.origin.take() else {
            return Err(PyTypeError::new_err(
                "run() needs programs: {robot: program, ...} (only a world from a scenario has \
                 programs of its own)",
            ));
        };
        // Re-simulable only from the file as loaded, with nothing of Python's in the run.
        let replayable = origin.pristine(&sim.runner) && until.is_none();
        let started = origin.start_programs(&mut sim.runner);
        let goal = match (&until, &started) {
            (None, Ok(())) => origin.goal(&sim.runner).map_err(|e| sim_error(py, e)),
            _ => Ok(None),
        };
        let end = timeout.map_or(origin.timeout(), |t| sim.time() + t);
        let meta = RecordingMeta {
            scenario_name: origin.scenario.name.clone(),
            scenario_toml: if replayable {
                origin.text.clone()
            } else {
                String::new()
            },
            seed: origin.seed,
            mobot_version: env!("CARGO_PKG_VERSION").to_string(),
        };
        sim.origin = Some(origin);
        started.map_err(|e| simulation_error(py, e))?;
        Ok(Plan {
            programs: Vec::new(),
            until,
            end: Some(end),
            record,
            rust_programs: true,
            goal: goal?,
            meta,
        })
    }

    fn robot_handle(&self, py: Python<'_>, index: usize, name: String) -> Robot {
        Robot {
            h: self.h.clone_ref(py),
            index,
            name,
        }
    }
}

#[pymethods]
impl World {
    /// An empty floor.
    #[new]
    #[pyo3(
        signature = (*, seed = Seed(0), physics_hz = 1000.0, control_hz = 100.0, floor_friction = 0.5),
        text_signature = "(*, seed=0, physics_hz=1000.0, control_hz=100.0, floor_friction=0.5)"
    )]
    fn new(
        py: Python<'_>,
        seed: Seed,
        physics_hz: f64,
        control_hz: f64,
        floor_friction: f64,
    ) -> PyResult<World> {
        // The scenario loader's checks (mobot_sim::limits), naming the argument.
        let seed = seed.0;
        limits::rates(physics_hz, control_hz).map_err(|(what, m)| invalid(py, what, m))?;
        limits::FRICTION
            .check(floor_friction)
            .map_err(|m| invalid(py, "floor_friction", m))?;
        let config = WorldConfig {
            physics_hz,
            seed,
            ..WorldConfig::default()
        };
        let world = mobot_sim::World::new(config).map_err(|e| sim_error(py, e))?;
        let runner = Runner::new(world, control_hz).map_err(|e| sim_error(py, e))?;
        World::from_runner(
            py,
            Sim {
                runner,
                robots: Vec::new(),
                objects: Vec::new(),
                floor_friction,
                origin: None,
            },
        )
    }

    /// A world from a scenario file (API.md's TOML); `seed` overrides the file's. `run()`
    /// without programs runs the file's own programs to its goal, as `mobot run` does; `run`
    /// with programs runs those instead.
    #[staticmethod]
    #[pyo3(signature = (path, seed = None))]
    fn load(py: Python<'_>, path: PathBuf, seed: Option<Seed>) -> PyResult<World> {
        let seed = seed.map(|s| s.0);
        let source = mobot_sim::session::Source::file(&path)
            .map_err(|e| invalid(py, "path", e.to_string()))?;
        World::from_scenario(py, source, seed, "path")
    }

    /// The built-in scenario `name` (see `mobot.scenarios()`); `seed` overrides its own.
    /// `run()` without programs runs its own programs to its goal, as `mobot run` does.
    #[staticmethod]
    #[pyo3(signature = (name, seed = None))]
    fn scenario(py: Python<'_>, name: &str, seed: Option<Seed>) -> PyResult<World> {
        let seed = seed.map(|s| s.0);
        let b = mobot_sim::builtin::builtin(name).ok_or_else(|| {
            invalid(
                py,
                "name",
                format!(
                    "no built-in scenario is named {name:?} (built-ins: {})",
                    mobot_sim::builtin::names()
                ),
            )
        })?;
        let source = mobot_sim::session::Source {
            file: format!("builtin:{}", b.name),
            text: b.toml.to_string(),
        };
        World::from_scenario(py, source, seed, "name")
    }

    /// Adds a robot of `model` ("tommy", "lily", "camel", "pusher") at (x, y) mm facing
    /// `heading` degrees.
    #[pyo3(signature = (name, *, model = "tommy", x = 0.0, y = 0.0, heading = 0.0))]
    fn add_robot(
        &self,
        py: Python<'_>,
        name: String,
        model: &str,
        x: f64,
        y: f64,
        heading: f64,
    ) -> PyResult<Robot> {
        let spec = model_spec(py, model)?;
        let pose = pose_from(py, x, y, heading)?;
        let n = name.clone();
        let index = self.h.exec(py, move |py, w| {
            if w.sched.borrow().is_some() {
                return Err(mobot_error(py, "robots cannot be added during a run"));
            }
            let mut sim = w.sim.borrow_mut();
            admit(py, sim.runner.world(), &n, "x", |probe| {
                probe.add_robot(&n, &spec, pose).map(|(id, _)| id)
            })?;
            let id = sim
                .runner
                .add_robot(&n, &spec, pose)
                .map_err(|e| sim_error(py, e))?;
            sim.adopt_robot(n, id)?;
            sim.changed();
            Ok(sim.robots.len() - 1)
        })?;
        Ok(self.robot_handle(py, index, name))
    }

    /// Adds a piece of furniture. Shapes: "box" (`width`, `depth` mm), "couch",
    /// "file-cabinet", "polygon" (`points` in mm, in the object's frame). `friction` is the
    /// object–floor μ (the world's `floor_friction` if not given), `surface_friction` the
    /// object–robot μ, `cof` the centre of friction's offset from the centroid (mm).
    #[pyo3(signature = (name, *, shape = "box", x = 0.0, y = 0.0, heading = 0.0, mass = 10.0,
        friction = None, surface_friction = 0.3, cof = None, width = None, depth = None,
        points = None))]
    #[allow(clippy::too_many_arguments)]
    fn add_object(
        &self,
        py: Python<'_>,
        name: String,
        shape: &str,
        x: f64,
        y: f64,
        heading: f64,
        mass: f64,
        friction: Option<f64>,
        surface_friction: f64,
        cof: Option<(f64, f64)>,
        width: Option<f64>,
        depth: Option<f64>,
        points: Option<Vec<(f64, f64)>>,
    ) -> PyResult<Object> {
        let sized = |what: &str| -> PyResult<()> {
            if width.is_some() || depth.is_some() {
                return Err(invalid(py, "width", format!("a {what} has a fixed size")));
            }
            Ok(())
        };
        // The scenario loader's checks (mobot_sim::limits), naming the argument.
        let shape = match shape {
            "box" => {
                let w = width.ok_or_else(|| invalid(py, "width", "a box needs width= (mm)"))?;
                let d = depth.ok_or_else(|| invalid(py, "depth", "a box needs depth= (mm)"))?;
                let [w, d] = limits::box_size([w, d]).map_err(|m| {
                    invalid(
                        py,
                        if limits::SIZE.check(w).is_ok() {
                            "depth"
                        } else {
                            "width"
                        },
                        m,
                    )
                })?;
                Shape::Box {
                    width: mm(w),
                    depth: mm(d),
                }
            }
            "couch" => {
                sized("couch")?;
                Shape::Couch
            }
            "file-cabinet" => {
                sized("file cabinet")?;
                Shape::FileCabinet
            }
            "polygon" => {
                let pts = points
                    .as_ref()
                    .ok_or_else(|| invalid(py, "points", "a polygon needs points=[(x, y), ...]"))?;
                let pts: Vec<[f64; 2]> = pts.iter().map(|&(a, b)| [a, b]).collect();
                limits::polygon(&pts).map_err(|m| invalid(py, "points", m))?;
                Shape::Polygon {
                    points: pts.iter().map(|p| [mm(p[0]), mm(p[1])]).collect(),
                }
            }
            other => {
                return Err(invalid(
                    py,
                    "shape",
                    format!(
                        "unknown shape {other:?} (expected \"box\", \"couch\", \"file-cabinet\" or \"polygon\")"
                    ),
                ));
            }
        };
        if points.is_some() && !matches!(shape, Shape::Polygon { .. }) {
            return Err(invalid(py, "points", "only a polygon takes points="));
        }
        let mass = limits::MASS
            .check(mass)
            .map_err(|m| invalid(py, "mass", m))?;
        let surface_friction = limits::FRICTION
            .check(surface_friction)
            .map_err(|m| invalid(py, "surface_friction", m))?;
        let cof = cof.unwrap_or((0.0, 0.0));
        limits::offset([cof.0, cof.1]).map_err(|m| invalid(py, "cof", m))?;
        if let Some(f) = friction {
            limits::FRICTION
                .check(f)
                .map_err(|m| invalid(py, "friction", m))?;
        }
        let pose = pose_from(py, x, y, heading)?;
        let n = name.clone();
        let index = self.h.exec(py, move |py, w| {
            let mut sim = w.sim.borrow_mut();
            let mut spec = ObjectSpec::new(shape, mass);
            spec.floor_friction = friction.unwrap_or(sim.floor_friction);
            spec.surface_friction = surface_friction;
            spec.cof_offset = [mm(cof.0), mm(cof.1)];
            admit(py, sim.runner.world(), &n, "x", |probe| {
                probe.add_object(&n, &spec, pose)
            })?;
            let body = sim
                .runner
                .world_mut()
                .add_object(&n, &spec, pose)
                .map_err(|e| match e {
                    mobot_sim::SimError::InvalidArgument { what, reason } => {
                        let arg = match what {
                            "floor_friction" => "friction",
                            "cof_offset" => "cof",
                            other => other,
                        };
                        invalid(py, arg, reason)
                    }
                    e => sim_error(py, e),
                })?;
            sim.objects.push(ObjRec { name: n, body });
            sim.changed();
            Ok(sim.objects.len() - 1)
        })?;
        Ok(Object {
            h: self.h.clone_ref(py),
            index,
            name,
        })
    }

    /// Adds a fixed wall from `start` to `end` (mm) of `thickness` mm.
    #[pyo3(signature = (name, *, start, end, thickness = 100.0))]
    fn add_wall(
        &self,
        py: Python<'_>,
        name: String,
        start: (f64, f64),
        end: (f64, f64),
        thickness: f64,
    ) -> PyResult<()> {
        let start = limits::position([start.0, start.1]).map_err(|m| invalid(py, "start", m))?;
        let end = limits::position([end.0, end.1]).map_err(|m| invalid(py, "end", m))?;
        limits::wall_ends(start, end).map_err(|m| invalid(py, "end", m))?;
        let thickness = limits::SIZE
            .check(thickness)
            .map_err(|m| invalid(py, "thickness", m))?;
        self.h.exec(py, move |py, w| {
            let spec = WallSpec {
                start: [mm(start[0]), mm(start[1])],
                end: [mm(end[0]), mm(end[1])],
                thickness: mm(thickness),
                friction: 0.5,
            };
            let mut sim = w.sim.borrow_mut();
            admit(py, sim.runner.world(), &name, "start", |probe| {
                probe.add_wall(&name, &spec)
            })?;
            sim.runner
                .world_mut()
                .add_wall(&name, &spec)
                .map_err(|e| sim_error(py, e))?;
            sim.changed();
            Ok(())
        })
    }

    /// The robots, in insertion order.
    #[getter]
    fn robots(&self, py: Python<'_>) -> PyResult<Vec<Robot>> {
        let names = self.h.exec(py, |_, w| {
            Ok(w.sim
                .borrow()
                .robots
                .iter()
                .map(|r| r.name.clone())
                .collect::<Vec<_>>())
        })?;
        Ok(names
            .into_iter()
            .enumerate()
            .map(|(i, n)| self.robot_handle(py, i, n))
            .collect())
    }

    /// The objects, in insertion order.
    #[getter]
    fn objects(&self, py: Python<'_>) -> PyResult<Vec<Object>> {
        let names = self.h.exec(py, |_, w| {
            Ok(w.sim
                .borrow()
                .objects
                .iter()
                .map(|o| o.name.clone())
                .collect::<Vec<_>>())
        })?;
        Ok(names
            .into_iter()
            .enumerate()
            .map(|(index, name)| Object {
                h: self.h.clone_ref(py),
                index,
                name,
            })
            .collect())
    }

    /// The robot called `name` (`KeyError` if none).
    fn robot(&self, py: Python<'_>, name: String) -> PyResult<Robot> {
        let n = name.clone();
        let index = self
            .h
            .exec(py, move |py, w| w.sim.borrow().robot_index(py, &n))?;
        Ok(self.robot_handle(py, index, name))
    }

    /// The object called `name` (`KeyError` if none).
    fn object(&self, py: Python<'_>, name: String) -> PyResult<Object> {
        let n = name.clone();
        let index = self
            .h
            .exec(py, move |py, w| w.sim.borrow().object_index(py, &n))?;
        Ok(Object {
            h: self.h.clone_ref(py),
            index,
            name,
        })
    }

    /// Simulated seconds since the world began.
    #[getter]
    fn time(&self, py: Python<'_>) -> PyResult<f64> {
        self.h.exec(py, |_, w| Ok(w.sim.borrow().time()))
    }

    /// Fault injection (footnote 10): `module` of robot `robot` resets and forgets its
    /// parameters. The only module with parameters is "wheelbase".
    fn reset_module(&self, py: Python<'_>, robot: String, module: String) -> PyResult<()> {
        if module != "wheelbase" {
            return Err(invalid(
                py,
                "module",
                format!("unknown module {module:?} (the modules with parameters: \"wheelbase\")"),
            ));
        }
        self.h.exec(py, move |py, w| {
            let mut sim = w.sim.borrow_mut();
            let i = sim.robot_index(py, &robot)?;
            sim.robots[i].bus.inject_module_reset();
            sim.changed();
            Ok(())
        })
    }

    /// Advances `n` control ticks by hand; no program runs.
    #[pyo3(signature = (n = 1))]
    fn step(&self, py: Python<'_>, n: u64) -> PyResult<()> {
        if !self.h.on_owner() {
            return Err(mobot_error(
                py,
                "step() is for the world's own thread, not a program",
            ));
        }
        let core = self.h.core.bind(py).borrow();
        if core.busy() {
            return Err(mobot_error(
                py,
                "step() cannot be called during a run or a motion",
            ));
        }
        for _ in 0..n {
            core.sim.borrow_mut().tick(py)?;
            py.check_signals()?;
        }
        Ok(())
    }

    /// Runs one program per robot, concurrently and in lockstep, until every task ends
    /// ("finished"), `until(world)` is true ("until") or `timeout` simulated seconds pass
    /// ("timeout"). Keys are robot names or robots; values are `program(robot)`.
    ///
    /// Without programs, a world from a scenario runs the scenario's own programs (Rust, as
    /// `mobot run` does), until its goal is met ("until") or can no longer be ("strayed"), or
    /// its timeout (from the world's start); `until` and `timeout` given replace those.
    #[pyo3(signature = (programs = None, *, until = None, timeout = None, record = None))]
    fn run(
        slf: &Bound<'_, World>,
        py: Python<'_>,
        programs: Option<&Bound<'_, PyDict>>,
        until: Option<Py<PyAny>>,
        timeout: Option<f64>,
        record: Option<PathBuf>,
    ) -> PyResult<Py<crate::result::RunResult>> {
        if let Some(t) = timeout {
            check_finite(py, "timeout", t)?;
            if t < 0.0 {
                return Err(invalid(
                    py,
                    "timeout",
                    format!("must be zero or more, got {t}"),
                ));
            }
        }
        let world = slf.get();
        if !world.h.on_owner() {
            return Err(mobot_error(
                py,
                "run() is for the world's own thread (a program can use spawn())",
            ));
        }
        if world.h.core.bind(py).borrow().busy() {
            return Err(mobot_error(
                py,
                "run() cannot start inside a predicate, a handler or another run",
            ));
        }
        if let Some(u) = &until {
            if !u.bind(py).is_callable() {
                return Err(invalid(py, "until", "must be a callable until(world)"));
            }
        }
        let plan = match programs {
            Some(programs) => World::plan_programs(py, world, programs, until, timeout, record)?,
            None => World::plan_scenario(py, world, until, timeout, record)?,
        };
        sched::run(py, slf.clone().unbind(), &world.h, plan)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        self.h.exec(py, |_, w| {
            let sim = w.sim.borrow();
            Ok(format!(
                "World(time={:.3}, robots={:?}, objects={:?})",
                sim.time(),
                sim.robots
                    .iter()
                    .map(|r| r.name.as_str())
                    .collect::<Vec<_>>(),
                sim.objects
                    .iter()
                    .map(|o| o.name.as_str())
                    .collect::<Vec<_>>()
            ))
        })
    }
}
