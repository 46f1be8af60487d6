//! mobot: programming teams of mobile robots that move large objects together, after MOBOT
//! SCHEME (Cornell, 1996). This facade re-exports the workspace's crates under one name; the
//! package's binary is the `mobot` command (`src/main.rs`).
//!
//! - [`core`]: the `no_std`, allocation-free control core (report section 6).
//! - [`circuits`]: the report's circuits and protocols (section 5), seeing only the core.
//! - [`sim`]: the simulated world, its robots, scenarios, sessions and recordings.
//! - [`supermodularity`]: the fraction of configuration space in which a circuit works (report
//!   section 3, Figure 10).

pub use mobot_circuits as circuits;
pub use mobot_core as core;
pub use mobot_sim as sim;
pub use mobot_supermodularity as supermodularity;
