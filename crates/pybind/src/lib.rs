//! The `mobot` Python package's native module, `mobot._mobot` (pyo3 + maturin).
//!
//! Robot programs are plain blocking Python functions, each on a thread of its own, stepped in
//! lockstep by the thread that owns the world (`sched.rs`): a motion call blocks its program while
//! the world advances, and the world advances only while every program waits on a motion or a
//! sleep. The Python package around this module lives in `python/mobot`.

mod circuits;
mod errors;
mod hub;
mod motion;
mod object;
mod params;
mod result;
mod robot;
mod scenario;
mod sched;
mod status;
mod units;
mod world;
mod world_core;

use pyo3::prelude::*;

/// The names of the built-in scenarios (`World.scenario(name)`), in a fixed order.
#[pyfunction]
fn scenarios() -> Vec<&'static str> {
    mobot_sim::builtin::builtins()
        .iter()
        .map(|b| b.name)
        .collect()
}

/// The seed of item `index` of a run seeded with `seed` (`mobot.sample_seeds`): the derivation
/// the simulator uses for a robot's own generator, one SplitMix64 step of (seed, index).
#[pyfunction]
fn _derive_seed(seed: u64, index: usize) -> u64 {
    mobot_sim::programs::robot_seed(seed, index)
}

/// Checks the settings `params` of circuit `name` as `Robot._circuit` would, without running it
/// (`mobot.protocols.async_online_with(...)` checks at its call).
#[pyfunction]
#[pyo3(signature = (name, params = None))]
fn _check_params(
    py: Python<'_>,
    name: &str,
    params: Option<Bound<'_, pyo3::types::PyDict>>,
) -> PyResult<()> {
    circuits::check_name(py, name)?;
    params::parse(py, name, params.as_ref()).map(|_| ())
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
    m.add_function(wrap_pyfunction!(_derive_seed, m)?)?;
    m.add_function(wrap_pyfunction!(_check_params, m)?)?;
    m.add("CORNER_RADIUS", f64::from(mobot_circuits::CORNER_RADIUS))?;
    Ok(())
}
