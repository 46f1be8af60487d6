//! # mobot-supermodularity
//!
//! The report calls a circuit more *supermodular* the larger the region of configuration space
//! in which it still works after relocation, and says this "may be quantified precisely by
//! measuring the relative volume" (section 3). This crate makes that measurement: Monte Carlo
//! estimates over documented configuration spaces, resource accounting in the sense of the
//! report's information invariants, and each circuit's graph (Figures 3 and 8).
//!
//! The measurement: [`spaces`] has one configuration space and one specification of "functions
//! correctly" per circuit; [`measure`](mod@measure) draws samples from a space in parallel and
//! estimates the fraction that succeeds with a [`wilson`] interval; [`order`] reads Figure 10's
//! partial order off the intervals and draws it.
//!
//! `mobot supermodularity all` (seed 0, each circuit's default sample count, TOMMY and LILY in
//! turn) measures every circuit; the crate's `tests/figure_10.rs` asserts Figure 10's order
//! (prim-push < push-track < align, ASYNC-ONLINE). The figures it gives and what they say:
//! docs/supermodularity.md. Each space's module says what fails in it and why.
//!
//! `--seed`, `--model camel` and `--model any` rerun the measurement on another seed or relocated
//! to CAMEL; past figures of such runs are in docs/notes/supermodularity-history.md.

pub mod graph_svg;
pub mod measure;
pub mod model;
pub mod order;
pub mod resources;
pub mod scene;
pub mod seed;
pub mod spaces;
pub mod wilson;
