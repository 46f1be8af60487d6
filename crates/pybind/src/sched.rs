//! A run: one thread per program, stepped in lockstep by the world's thread.
//!
//! At every control tick the stepper visits each task, robot by robot in insertion order and a
//! robot's tasks in the order they were started: a task waiting on a motion has its motion
//! polled (its predicate called here, on the stepper); a task whose motion or sleep ended is
//! resumed, and the stepper serves its calls until it waits again or ends. Only when every task
//! waits does the world advance one control period. So one Python program runs at a time, in a
//! fixed order, and a seeded run is the same every time.

use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::task::Poll;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use pyo3::prelude::*;

use mobot_core::Event;

use crate::errors::{CANCELLED, is_cancelled, mobot_error};
use crate::hub::{Mailbox, Msg, Reply, TaskCtx, set_task};
use crate::motion::{self, MotionWait};
use crate::result::{RunResult, Trajectories};
use crate::robot::Robot;
use crate::scenario::Goal;
use crate::world::World;
use crate::world_core::{Handle, WorldCore};

/// What started a task.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    /// A program given to `run`.
    Program,
    /// `r.spawn(fn)`.
    Spawned,
    /// A button's action, from the press until it returns.
    Button(u8),
}

/// Where a task is.
enum State {
    /// Its thread waits for its first turn.
    Fresh,
    /// It has the turn (its thread runs Python or waits for an answer).
    Running,
    /// It waits for this motion to end.
    Motion(Box<MotionWait>),
    /// It waits for this circuit of this robot to end.
    Circuit(crate::circuits::CircuitFuture, usize),
    /// It waits until this simulated time.
    Sleep(f64),
    /// It ended.
    Done,
}

/// One task of a run.
struct TaskRec {
    robot: usize,
    kind: Kind,
    mailbox: Arc<Mailbox<Reply>>,
    thread: Option<JoinHandle<()>>,
    /// Python's `threading.get_ident()` of its thread once it runs (0 before).
    ident: Arc<AtomicU64>,
    state: State,
}

/// The tasks of the run in progress.
pub(crate) struct Sched {
    tasks: Vec<TaskRec>,
}

fn put_reply(w: &WorldCore, t: usize, reply: Reply) {
    let mailbox = w
        .sched
        .borrow()
        .as_ref()
        .map(|s| s.tasks[t].mailbox.clone());
    if let Some(m) = mailbox {
        m.put(reply);
    }
}

fn set_state(w: &WorldCore, t: usize, state: State) -> State {
    let mut s = w.sched.borrow_mut();
    match s.as_mut() {
        Some(s) => std::mem::replace(&mut s.tasks[t].state, state),
        None => State::Done,
    }
}

/// The body of a task's thread: wait for the first turn, run `f`, report how it ended.
fn task_main(ctx: TaskCtx, f: Py<PyAny>, robot: Py<Robot>, thunk: bool, ident: Arc<AtomicU64>) {
    let first = ctx.mailbox.take();
    Python::attach(move |py| {
        let err = match first {
            Reply::Go => {
                if let Ok(id) = py
                    .import("threading")
                    .and_then(|t| t.call_method0("get_ident"))
                    .and_then(|i| i.extract::<u64>())
                {
                    ident.store(id, Ordering::SeqCst);
                }
                set_task(Some(ctx.clone()));
                let r = if thunk {
                    f.call0(py)
                } else {
                    f.call1(py, (robot,))
                };
                set_task(None);
                match r {
                    Ok(_) => None,
                    Err(e) if is_cancelled(py, &e) => None,
                    Err(e) => Some(e),
                }
            }
            _ => None,
        };
        ctx.hub.inbox.put((ctx.id, Msg::Done(err)));
    });
}

/// Adds a task running `f` (`f(robot)`, or `f()` for a button action) to the run.
fn add_task(
    py: Python<'_>,
    w: &WorldCore,
    h: &Handle,
    robot: usize,
    kind: Kind,
    f: Py<PyAny>,
) -> PyResult<()> {
    let name = w.sim.borrow().robots[robot].name.clone();
    let robot_obj = Py::new(
        py,
        Robot {
            h: h.clone_ref(py),
            index: robot,
            name: name.clone(),
        },
    )?;
    let mut sched = w.sched.borrow_mut();
    let sched = sched
        .as_mut()
        .ok_or_else(|| mobot_error(py, "no run is in progress"))?;
    let id = sched.tasks.len();
    let mailbox = Arc::new(Mailbox::new());
    let ctx = TaskCtx {
        hub: h.hub.clone(),
        id,
        mailbox: mailbox.clone(),
    };
    let ident = Arc::new(AtomicU64::new(0));
    let ident2 = ident.clone();
    let thunk = matches!(kind, Kind::Button(_));
    let thread = std::thread::Builder::new()
        .name(format!("mobot-{name}-{id}"))
        .spawn(move || task_main(ctx, f, robot_obj, thunk, ident2))
        .map_err(|e| mobot_error(py, format!("cannot start a program thread: {e}")))?;
    sched.tasks.push(TaskRec {
        robot,
        kind,
        mailbox,
        thread: Some(thread),
        ident,
        state: State::Fresh,
    });
    Ok(())
}

/// `r.spawn(fn)`: a new task of a run in progress (outside a run there is no task to add to).
pub(crate) fn spawn(
    py: Python<'_>,
    w: &WorldCore,
    h: &Handle,
    robot: usize,
    f: Py<PyAny>,
) -> PyResult<()> {
    if w.sched.borrow().is_some() {
        add_task(py, w, h, robot, Kind::Spawned, f)
    } else {
        Err(crate::errors::mobot_error(
            py,
            "spawn() adds a task to a run: call it from a program (or pass the function to \
             w.run as a program)",
        ))
    }
}

/// Waits for the next message of a program thread, letting Ctrl-C through.
fn wait_msg(py: Python<'_>, h: &Handle) -> PyResult<(usize, Msg)> {
    loop {
        let hub = h.hub.clone();
        if let Some(m) = py.detach(move || hub.inbox.take_timeout(Duration::from_millis(50))) {
            return Ok(m);
        }
        py.check_signals()?;
    }
}

fn join(py: Python<'_>, w: &WorldCore, t: usize) {
    let thread = w
        .sched
        .borrow_mut()
        .as_mut()
        .and_then(|s| s.tasks[t].thread.take());
    if let Some(th) = thread {
        let _ = py.detach(move || th.join());
    }
}

/// Gives task `t` its turn with `reply`, and serves its calls until it waits again or ends.
fn resume(py: Python<'_>, w: &WorldCore, h: &Handle, t: usize, reply: Reply) -> PyResult<()> {
    put_reply(w, t, reply);
    loop {
        let (from, msg) = wait_msg(py, h)?;
        if from != t {
            // Only a thread that outlived its run's shutdown can speak out of turn.
            continue;
        }
        match msg {
            Msg::Op(f) => {
                let r = f(py, w);
                put_reply(w, t, Reply::Value(r));
            }
            Msg::Motion(req) => match motion::start(w, &req) {
                Ok(run) => {
                    set_state(w, t, State::Motion(Box::new(MotionWait { run, req: *req })));
                    return Ok(());
                }
                Err(e) => {
                    let r = motion::finish(py, w, h, req.robot, req.tolerate, (Err(e), None));
                    put_reply(w, t, Reply::Outcome(r));
                }
            },
            Msg::Circuit(req) => {
                let fut = crate::circuits::start(w, &req);
                set_state(w, t, State::Circuit(fut, req.robot));
                return Ok(());
            }
            Msg::Sleep(d) => {
                let now = w.sim.borrow().time();
                set_state(w, t, State::Sleep(now + d));
                return Ok(());
            }
            Msg::Done(err) => {
                set_state(w, t, State::Done);
                join(py, w, t);
                if let Some(e) = err {
                    // A program that raised stops its robot.
                    let robot = w.sched.borrow().as_ref().map(|s| s.tasks[t].robot);
                    if let Some(r) = robot {
                        let core = w.sim.borrow().robots[r].core.clone();
                        let _ = core.stop();
                    }
                    return Err(e);
                }
                return Ok(());
            }
        }
    }
}

/// Task `t`'s part of a control tick.
fn step_task(py: Python<'_>, w: &WorldCore, h: &Handle, t: usize) -> PyResult<()> {
    match set_state(w, t, State::Running) {
        State::Fresh => resume(py, w, h, t, Reply::Go),
        State::Motion(mut mw) => match motion::poll(py, w, &mut mw) {
            Poll::Pending => {
                set_state(w, t, State::Motion(mw));
                Ok(())
            }
            Poll::Ready(ended) => {
                let r = motion::finish(py, w, h, mw.req.robot, mw.req.tolerate, ended);
                resume(py, w, h, t, Reply::Outcome(r))
            }
        },
        State::Circuit(mut fut, robot) => match crate::circuits::poll(&mut fut) {
            Poll::Pending => {
                set_state(w, t, State::Circuit(fut, robot));
                Ok(())
            }
            Poll::Ready(out) => {
                drop(fut);
                let r = crate::circuits::finish(py, w, h, robot, out);
                resume(py, w, h, t, Reply::Outcome(r))
            }
        },
        State::Sleep(deadline) => {
            let (now, eps) = {
                let sim = w.sim.borrow();
                (sim.time(), 0.5 * sim.runner.world().dt())
            };
            if now >= deadline - eps {
                resume(py, w, h, t, Reply::Slept)
            } else {
                set_state(w, t, State::Sleep(deadline));
                Ok(())
            }
        }
        other => {
            set_state(w, t, other);
            Ok(())
        }
    }
}

/// Presses since the last tick: log them and start the buttons' actions.
fn start_button_tasks(py: Python<'_>, w: &WorldCore, h: &Handle) -> PyResult<()> {
    let mut starts = Vec::new();
    {
        let mut sim = w.sim.borrow_mut();
        let at = sim.runner.world().instant();
        let live: Vec<(usize, u8)> = w
            .sched
            .borrow()
            .as_ref()
            .map(|s| {
                s.tasks
                    .iter()
                    .filter_map(|t| match (t.kind, &t.state) {
                        (_, State::Done) => None,
                        (Kind::Button(b), _) => Some((t.robot, b)),
                        _ => None,
                    })
                    .collect()
            })
            .unwrap_or_default();
        for (r, rec) in sim.robots.iter_mut().enumerate() {
            let presses = std::mem::take(&mut rec.presses);
            for b in 0..32u8 {
                if presses & (1 << b) == 0 {
                    continue;
                }
                rec.core.emit(Event::ButtonPressed {
                    at,
                    button: mobot_core::units::ButtonId(b),
                });
                if live.contains(&(r, b)) {
                    continue; // a press while its action runs is ignored
                }
                if let Some((_, thunk)) = rec.buttons.iter().find(|(i, _)| *i == b) {
                    starts.push((r, b, thunk.clone_ref(py)));
                }
            }
        }
    }
    for (r, b, thunk) in starts {
        add_task(py, w, h, r, Kind::Button(b), thunk)?;
    }
    Ok(())
}

/// The tasks in stepping order: by robot, then by start.
fn order(w: &WorldCore) -> Vec<usize> {
    let sched = w.sched.borrow();
    let Some(s) = sched.as_ref() else {
        return Vec::new();
    };
    let mut ids: Vec<usize> = (0..s.tasks.len()).collect();
    ids.sort_by_key(|&t| (s.tasks[t].robot, t));
    ids
}

/// Whether every task ended (a button's action is a task only while it runs: a run does not
/// wait for presses).
fn finished(w: &WorldCore, with_rust: bool) -> bool {
    let python_done = w
        .sched
        .borrow()
        .as_ref()
        .is_none_or(|s| s.tasks.iter().all(|t| matches!(t.state, State::Done)));
    // and, in a run of a scenario's own programs, those (a run of Python programs ends with
    // them, even if the scenario's programs started by an earlier run go on)
    python_done && (!with_rust || w.sim.borrow().runner.finished())
}

/// The tick loop; returns why the run ended.
#[allow(clippy::too_many_arguments)]
fn drive(
    py: Python<'_>,
    w: &WorldCore,
    h: &Handle,
    world: &Py<World>,
    until: Option<&Py<PyAny>>,
    mut goal: Option<&mut Goal>,
    rust_programs: bool,
    end: Option<f64>,
    traj: &mut Trajectories,
    mut rec: Option<&mut Recording>,
) -> PyResult<&'static str> {
    loop {
        start_button_tasks(py, w, h)?;
        for t in order(w) {
            step_task(py, w, h, t)?;
        }
        // A scenario's goal first, as `mobot run` checks it (mobot_sim::session).
        if let Some(reason) = goal
            .as_deref()
            .and_then(|g| g.check(&w.sim.borrow().runner))
        {
            return Ok(reason);
        }
        if finished(w, rust_programs) {
            return Ok("finished");
        }
        if let Some(u) = until {
            if u.call1(py, (world.clone_ref(py),))?.bind(py).is_truthy()? {
                return Ok("until");
            }
        }
        if let Some(end) = end {
            let sim = w.sim.borrow();
            if sim.time() >= end - 0.5 * sim.runner.world().dt() {
                return Ok("timeout");
            }
        }
        let ticked = w.sim.borrow_mut().runner.tick();
        if let Err(e) = ticked {
            if let Some(r) = rec.as_deref_mut() {
                // The file says why it ends.
                let _ = r.record_error(&w.sim.borrow().runner, &e);
            }
            return Err(crate::errors::sim_error(py, e));
        }
        let sim = w.sim.borrow();
        if let Some(g) = goal.as_deref_mut() {
            g.observe(&sim.runner);
        }
        traj.sample(&sim);
        if let Some(r) = rec.as_deref_mut() {
            r.record_tick(&sim.runner)
                .map_err(|e| mobot_error(py, e.to_string()))?;
        }
        drop(sim);
        py.check_signals()?;
    }
}

/// Interrupts a thread that is running Python code with `Cancelled` (best effort).
fn interrupt(py: Python<'_>, ident: u64) {
    let _ = (|| -> PyResult<()> {
        let ctypes = py.import("ctypes")?;
        let cls = CANCELLED.get(py)?;
        let id = ctypes.getattr("c_ulong")?.call1((ident,))?;
        let exc = ctypes.getattr("py_object")?.call1((cls,))?;
        ctypes
            .getattr("pythonapi")?
            .getattr("PyThreadState_SetAsyncExc")?
            .call1((id, exc))?;
        Ok(())
    })();
}

/// Ends every task that has not ended: its motion is cancelled and it gets `Cancelled`.
fn shutdown(py: Python<'_>, w: &WorldCore, h: &Handle) {
    let n = w.sched.borrow().as_ref().map_or(0, |s| s.tasks.len());
    for t in 0..n {
        let (state, ident) = {
            let mut s = w.sched.borrow_mut();
            let Some(s) = s.as_mut() else { return };
            let task = &mut s.tasks[t];
            (
                std::mem::replace(&mut task.state, State::Done),
                task.ident.load(Ordering::SeqCst),
            )
        };
        match state {
            State::Done => {
                join(py, w, t);
                continue;
            }
            State::Motion(mut mw) => {
                motion::cancel(w, &mut mw);
                put_reply(w, t, Reply::Cancel);
            }
            State::Running => {
                if ident != 0 {
                    interrupt(py, ident);
                }
            }
            State::Circuit(fut, _) => {
                drop(fut); // cancels its motion
                put_reply(w, t, Reply::Cancel);
            }
            State::Fresh | State::Sleep(_) => put_reply(w, t, Reply::Cancel),
        }
        // Everything it asks from now on is answered with Cancelled, until it ends.
        let deadline = Instant::now() + Duration::from_secs(5);
        loop {
            let hub = h.hub.clone();
            let got = py.detach(move || hub.inbox.take_timeout(Duration::from_millis(50)));
            match got {
                Some((from, Msg::Done(_))) if from == t => {
                    join(py, w, t);
                    break;
                }
                Some((from, _)) if from == t => put_reply(w, t, Reply::Cancel),
                Some(_) => {}
                None if Instant::now() > deadline => break, // it ignores Cancelled: leave it
                None => {}
            }
        }
    }
}

/// An MCAP recording of a run.
type Recording = mobot_sim::record::Recorder<std::io::BufWriter<std::fs::File>>;

/// What a run is to do (`World.run`'s arguments, resolved).
pub(crate) struct Plan {
    /// The Python programs, by robot.
    pub(crate) programs: Vec<(usize, Py<PyAny>)>,
    /// `until(world)`.
    pub(crate) until: Option<Py<PyAny>>,
    /// When it times out, simulated seconds since the world began.
    pub(crate) end: Option<f64>,
    /// Where to record it.
    pub(crate) record: Option<std::path::PathBuf>,
    /// The scenario's own programs run (Rust tasks of the runner): the run waits for them.
    pub(crate) rust_programs: bool,
    /// The scenario's goal, when the scenario's own programs run to it.
    pub(crate) goal: Option<Goal>,
    /// What a recording says it is.
    pub(crate) meta: mobot_sim::RecordingMeta,
}

/// `World.run`.
pub(crate) fn run(
    py: Python<'_>,
    world: Py<World>,
    h: &Handle,
    plan: Plan,
) -> PyResult<Py<RunResult>> {
    let Plan {
        programs,
        until,
        end,
        record,
        rust_programs,
        mut goal,
        meta,
    } = plan;
    let core = h.core.bind(py).borrow();
    let w: &WorldCore = &core;
    if w.sched.borrow().is_some() {
        return Err(mobot_error(py, "this world is already running"));
    }
    // A world is freed only on its own thread; a program thread may run Python's cycle
    // collector, so garbage (e.g. a finished world caught in a traceback's cycle) is collected
    // here, before and after the program threads run.
    let gc = py.import("gc")?;
    gc.call_method0("collect")?;
    w.sim.borrow_mut().runner.take_log();
    let mut recorder = match &record {
        None => None,
        Some(path) => {
            let sim = w.sim.borrow();
            match mobot_sim::record::Recorder::create(path, &meta, &sim.runner) {
                Ok(r) => Some(r),
                Err(e) => return Err(crate::errors::invalid(py, "record", e.to_string())),
            }
        }
    };
    *w.sched.borrow_mut() = Some(Sched { tasks: Vec::new() });
    let mut traj = Trajectories::new(&w.sim.borrow());
    let mut outcome = Ok("finished");
    for (r, f) in programs {
        if let Err(e) = add_task(py, w, h, r, Kind::Program, f) {
            outcome = Err(e);
        }
    }
    if outcome.is_ok() {
        outcome = drive(
            py,
            w,
            h,
            &world,
            until.as_ref(),
            goal.as_mut(),
            rust_programs,
            end,
            &mut traj,
            recorder.as_mut(),
        );
    }
    shutdown(py, w, h);
    *w.sched.borrow_mut() = None;
    gc.call_method0("collect")?;
    // The programs are over: no robot drives on.
    {
        let sim = w.sim.borrow();
        for r in &sim.robots {
            let _ = r.core.stop();
        }
    }
    if let Some(r) = recorder {
        let finished = r.finish().map_err(|e| mobot_error(py, e.to_string()));
        if outcome.is_ok() {
            finished?;
        }
    }
    let reason = outcome?;
    let result = RunResult::new(py, reason, &mut w.sim.borrow_mut(), traj)?;
    Py::new(py, result)
}
