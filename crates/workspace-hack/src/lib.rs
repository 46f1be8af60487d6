//! Nothing to use: this crate exists for its dependencies' features (see its `Cargo.toml`).
//! `scripts/test` builds the tests and then the wheel; with the same features on the crates they
//! share, the wheel's build reuses the tests' rapier instead of compiling its own.
#![no_std]
