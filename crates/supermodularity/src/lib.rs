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
//! module says what failed and why. Another seed gives the same order (`--seed 1`: 38/100
//! [0.29, 0.48], 74/100 [0.65, 0.82], 98/100 [0.93, 0.99], 40/40 [0.91, 1.00]).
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
//! | 2Mθ | 21/40 | [0.37, 0.67] |
//! | communicating 2M (footnote 2) | 28/40 | [0.55, 0.82] |
//! | Pusher/Steerer | 40/40 | [0.91, 1.00] |
//!
//! SPR sits with prim-push, as Figure 5 says (modular, not supermodular); graze and spin are
//! near complete but for an edge each (a second robot in graze's way; spin from straight out of
//! a corner); the Steerer and Pusher/Steerer complete; 2Mθ, on relocated starts and centres of
//! friction, well below its experiment, and the communicating pair on the same configurations
//! above it (28 against 21; the intervals overlap).
//! Each space's module says what failed and why.
//!
//! Relocated to CAMEL alone (`--model camel`, seed 0, small counts, 2026-12-12): graze 19/20,
//! SPR 6/20, **spin 6/20** (its fixed run-on and 125° turn are a ring robot's), steer 8/8,
//! **Pusher/Steerer 4/8**; 2Mθ and the communicating 2M were not measured on CAMEL.
//!
//! Relocated across all three models (`--model any`, 150 samples; ASYNC-ONLINE 60) the fractions
//! are 0.40 [0.33, 0.48], 0.73 [0.66, 0.80], 0.93 [0.88, 0.96] and 0.87 [0.76, 0.93] (push-track
//! and ASYNC-ONLINE remeasured after push-track's blade transformation): CAMEL brings
//! ASYNC-ONLINE down to 14/20, and its interval then overlaps push-track's. The order is
//! the report's on its ring robots, not across the TOMMY → CAMEL relocation.

pub mod graph_svg;
pub mod measure;
pub mod model;
pub mod order;
pub mod resources;
pub mod scene;
pub mod seed;
pub mod spaces;
pub mod wilson;
