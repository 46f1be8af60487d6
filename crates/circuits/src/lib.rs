//! The report's circuits and protocols (section 5), written only against `mobot-core`.
//!
//! Nothing is implemented here yet: the circuits arrive with the circuits issue. The crate exists
//! so the workspace has its final shape and the dependency rule (circuits see only the core) is
//! enforced by `Cargo.toml` from the start.
#![no_std]
