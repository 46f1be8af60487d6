//! The `mobot` Python package's native module, `mobot._mobot` (pyo3 + maturin).
//!
//! Robot programs are plain blocking Python functions, each on a thread of its own, stepped in
//! lockstep by the thread that owns the world ([`sched`]): a motion call blocks its program while
//! the world advances, and the world advances only while every program waits on a motion or a
//! sleep. The Python package around this module lives in `python/mobot`.

mod circuits;
mod errors;
mod hub;
mod motion;
mod object;
mod result;
mod robot;
mod sched;
mod status;
mod units;
mod world;

use pyo3::prelude::*;

/// The names of the built-in scenarios (`World.scenario(name)`), in a fixed order.
#[pyfunction]
fn scenarios() -> Vec<&'static str> {
    mobot_sim::builtin::builtins().iter().map(|b| b.name).collect()
}

/// The native module.
#[pymodule]
fn _mobot(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<world::World>()?;
    m.add_class::<robot::Robot>()?;
    m.add_class::<robot::Tolerate>()?;
    m.add_class::<object::Object>()?;
    m.add_class::<status::Status>()?;
    m.add_class::<result::RunResult>()?;
    m.add_function(wrap_pyfunction!(scenarios, m)?)?;
    Ok(())
}
