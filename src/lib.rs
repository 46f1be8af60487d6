//! mobot: programming teams of mobile robots that move large objects together, after MOBOT
//! SCHEME (Cornell, 1996). This facade re-exports the workspace's crates under one name; the
//! `mobot` command joins it with the recording issue.
//!
//! - [`core`]: the `no_std`, allocation-free control core (report section 6).
//! - [`circuits`]: the report's circuits and protocols (section 5), seeing only the core.

pub use mobot_circuits as circuits;
pub use mobot_core as core;
