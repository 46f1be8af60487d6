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
//! Measured (`mobot supermodularity all`: seed 0, each circuit's default sample
//! count, TOMMY and LILY in turn; the crate's `tests/figure_10.rs` asserts the order):
//!
//! | circuit | functioned correctly | 95 % Wilson interval |
//! |---|---|---|
//! | prim-push | 42/100 | [0.33, 0.52] |
//! | push-track | 73/100 | [0.64, 0.81] |
//! | align | 100/100 | [0.96, 1.00] |
//! | ASYNC-ONLINE | 40/40 | [0.91, 1.00] |
//!
//! Figure 10's order comes out with non-overlapping intervals: prim-push < push-track < align,
//! ASYNC-ONLINE (the last two overlap: the report does not order them either). Each space's
//! module says what failed and why.
//!
//! The other circuits and protocols (`mobot supermodularity all` measures them after Figure 10's
//! four; same seed, models and default counts):
//!
//! | circuit | functioned correctly | 95 % Wilson interval |
//! |---|---|---|
//! | SPR (align ∥ prim-push) | 47/100 | [0.38, 0.57] |
//! | graze | 93/100 | [0.86, 0.97] |
//! | spin | 82/100 | [0.73, 0.88] |
//! | steer | 40/40 | [0.91, 1.00] |
//! | 2Mθ | 24/40 | [0.45, 0.74] |
//! | communicating 2M (footnote 2) | 27/40 | [0.52, 0.80] |
//! | Pusher/Steerer | 40/40 | [0.91, 1.00] |
//!
//! SPR sits with prim-push, as Figure 5 says (modular, not supermodular); graze and spin are
//! near complete but for an edge each (a second robot in graze's way; spin from straight out of
//! a corner); the Steerer and Pusher/Steerer complete; 2Mθ, on relocated starts and centres of
//! friction, well below its experiment, and the communicating pair on the same configurations
//! above it (27 against 24; the intervals overlap).
//! Each space's module says what failed and why.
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
