//! Benchmarks live in `benches/`; see BENCHMARKS.md.

pub mod scenes;
