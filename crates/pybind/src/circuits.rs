//! The report's circuits and protocols, from Rust (`mobot.circuits.*`, `mobot.protocols.*`):
//! a program calls one and blocks while the circuit, a future of `mobot-circuits`, is polled at
//! the program's turn of every control tick, as a motion is.

use std::convert::Infallible;
use std::future::Future;
use std::pin::Pin;
use std::task::{Context, Poll, Waker};

use pyo3::prelude::*;
use pyo3::types::PyDict;

use mobot_circuits::{AsyncOnlineParams, Path, PusherParams, Rng, Slide, TwoMThetaParams};
use mobot_core::{MotionError, MotionStatus};

use crate::errors::invalid;
use crate::motion;
use crate::params::Params;
use crate::world_core::{Handle, WorldCore};

/// What a circuit returned, before it becomes a Python value.
pub(crate) enum Value {
    /// An outcome's name ("square", "contact_break", ...).
    Name(String),
    /// A yes/no (spin: contact reacquired).
    Bool(bool),
    /// The Steerer's end: pose (mm, mm, degrees) and the largest distance from the path (mm).
    Steered([f64; 3], f64),
}

/// A running circuit.
pub(crate) type CircuitFuture =
    Pin<Box<dyn Future<Output = Result<Value, MotionError<Infallible>>>>>;

/// A circuit asked for by a program.
pub(crate) struct CircuitReq {
    pub(crate) robot: usize,
    pub(crate) name: String,
    pub(crate) path: Option<Vec<[f32; 2]>>,
    /// Round the path's corners to arcs of this radius, mm (`mobot.protocols.steerer`).
    pub(crate) corner_radius: Option<f32>,
    pub(crate) slid: Slide,
    pub(crate) from_normal: f32,
    /// Its settings, from the call's keywords (checked there).
    pub(crate) params: Params,
}

/// The names `Robot._circuit` knows.
pub(crate) const NAMES: &[&str] = &[
    "align",
    "push-track",
    "spin",
    "graze",
    "prim-push",
    "steer",
    "two-m-theta",
    "async-online",
    "pusher",
];

/// `Aligned::Square { .. }` → `"square"`: the variant's name in snake case.
fn variant(v: &impl std::fmt::Debug) -> Value {
    let s = format!("{v:?}");
    let head: String = s.chars().take_while(|c| c.is_alphanumeric()).collect();
    let mut out = String::new();
    for (i, c) in head.chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            out.push('_');
        }
        out.extend(c.to_lowercase());
    }
    Value::Name(out)
}

/// Checks a circuit's name at the call.
pub(crate) fn check_name(py: Python<'_>, name: &str) -> PyResult<()> {
    if !NAMES.contains(&name) {
        return Err(invalid(
            py,
            "name",
            format!("unknown circuit {name:?} (known: {})", NAMES.join(", ")),
        ));
    }
    Ok(())
}

/// Checks a request at the call (before anything runs), rounding its path's corners if asked.
pub(crate) fn check(py: Python<'_>, req: &mut CircuitReq) -> PyResult<()> {
    check_name(py, &req.name)?;
    if req.name == "steer" {
        let pts = req.path.as_deref().unwrap_or(&[]);
        let path = match req.corner_radius {
            Some(radius) => Path::rounded(pts, radius),
            None => Path::new(pts),
        };
        let key = match path {
            Err(mobot_circuits::PathError::BadRadius) => "corner_radius",
            _ => "path",
        };
        let path = path.map_err(|e| invalid(py, key, e.to_string()))?;
        req.path = Some(path.points().to_vec());
    }
    Ok(())
}

/// Starts the circuit of `req` on its robot.
pub(crate) fn start(w: &WorldCore, req: &CircuitReq) -> CircuitFuture {
    let (core, seed) = {
        let sim = w.sim.borrow();
        // A robot's own seed, as `mobot run` gives its program (mobot_sim::programs).
        let seed = mobot_sim::programs::robot_seed(sim.runner.world().config().seed, req.robot);
        (sim.robots[req.robot].core.clone(), seed)
    };
    let (slid, from_normal) = (req.slid, req.from_normal);
    let path = req.path.clone().unwrap_or_default();
    match req.params {
        Params::Align(p) => Box::pin(async move {
            let mut rng = Rng::new(seed);
            mobot_circuits::align(&*core, &p, &mut rng)
                .await
                .map(|a| variant(&a))
        }),
        Params::PushTrack(p) => Box::pin(async move {
            let mut rng = Rng::new(seed);
            mobot_circuits::push_track(&*core, &p, &mut rng)
                .await
                .map(|t| variant(&t))
        }),
        Params::Spin(p) => Box::pin(async move {
            mobot_circuits::spin(&*core, slid, &p)
                .await
                .map(Value::Bool)
        }),
        Params::Graze(p) => Box::pin(async move {
            mobot_circuits::graze(&*core, slid, from_normal, &p)
                .await
                .map(|g| variant(&g))
        }),
        Params::PrimPush(p) => Box::pin(async move {
            mobot_circuits::prim_push(&*core, &p, |_: &MotionStatus| false)
                .await
                .map(|o| variant(&o))
        }),
        Params::Steer(p) => Box::pin(async move {
            // Checked at the call.
            let path = Path::new(&path)
                .map_err(|_| MotionError::AxisBusy(mobot_core::bus::Axis::Translation))?;
            mobot_circuits::steer(&*core, &path, &p).await.map(|s| {
                Value::Steered(
                    [
                        f64::from(s.pose.x.0),
                        f64::from(s.pose.y.0),
                        f64::from(s.pose.heading.0),
                    ],
                    f64::from(s.max_cross),
                )
            })
        }),
        Params::TwoMTheta(p) => Box::pin(async move {
            let p = TwoMThetaParams { seed, ..p };
            match mobot_circuits::two_m_theta(&*core, &p, |_| {}).await {
                Ok(never) => match never {},
                Err(e) => Err(e),
            }
        }),
        Params::AsyncOnline(p) => Box::pin(async move {
            let p = AsyncOnlineParams { seed, ..p };
            match mobot_circuits::async_online(&*core, &p).await {
                Ok(never) => match never {},
                Err(e) => Err(e),
            }
        }),
        Params::Pusher(p) => Box::pin(async move {
            let p = PusherParams { seed, ..p };
            match mobot_circuits::pusher(&*core, &p).await {
                Ok(never) => match never {},
                Err(e) => Err(e),
            }
        }),
    }
}

/// One control tick of a circuit.
pub(crate) fn poll(fut: &mut CircuitFuture) -> Poll<Result<Value, MotionError<Infallible>>> {
    let mut cx = Context::from_waker(Waker::noop());
    fut.as_mut().poll(&mut cx)
}

/// The Python value of a circuit that ended.
pub(crate) fn finish(
    py: Python<'_>,
    w: &WorldCore,
    h: &Handle,
    robot: usize,
    out: Result<Value, MotionError<Infallible>>,
) -> PyResult<Py<PyAny>> {
    match out {
        Ok(Value::Name(s)) => Ok(s.into_pyobject(py)?.into_any().unbind()),
        Ok(Value::Bool(b)) => Ok(b.into_pyobject(py)?.to_owned().into_any().unbind()),
        Ok(Value::Steered(pose, max_cross)) => {
            let d = PyDict::new(py);
            d.set_item("pose", (pose[0], pose[1], pose[2]))?;
            d.set_item("max_cross", max_cross)?;
            Ok(d.into_any().unbind())
        }
        Err(e) => motion::finish(py, w, h, robot, false, (Err(e), None)),
    }
}

/// A circuit called on the world's own thread outside a run: the world advances until it ends.
pub(crate) fn run_inline(py: Python<'_>, h: &Handle, req: CircuitReq) -> PyResult<Py<PyAny>> {
    let core = h.core.bind(py).borrow();
    let w: &WorldCore = &core;
    w.advancing(|| advance(py, h, w, req))
}

fn advance(py: Python<'_>, h: &Handle, w: &WorldCore, req: CircuitReq) -> PyResult<Py<PyAny>> {
    let mut fut = start(w, &req);
    loop {
        if let Poll::Ready(out) = poll(&mut fut) {
            return finish(py, w, h, req.robot, out);
        }
        let stepped = w.sim.borrow_mut().tick(py);
        if let Err(e) = stepped.and_then(|()| py.check_signals()) {
            drop(fut); // cancels its motion
            return Err(e);
        }
    }
}
