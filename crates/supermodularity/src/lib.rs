//! # mobot-supermodularity
//!
//! The report calls a circuit more *supermodular* the larger the region of configuration space
//! in which it still works after relocation, and says this "may be quantified precisely by
//! measuring the relative volume" (section 3). This crate makes that measurement: Monte Carlo
//! estimates over documented configuration spaces, resource accounting in the sense of the
//! report's information invariants, and each circuit's graph (Figures 3 and 8).

pub mod graph_svg;
pub mod resources;
