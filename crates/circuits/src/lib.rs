//! # mobot-circuits
//!
//! The report's circuits and protocols (section 5), written only against `mobot-core`: a
//! circuit that cannot see the simulator is portable by construction (section 3's
//! supermodularity as a dependency rule). Each circuit is an `async fn` over a
//! [`Robot`](mobot_core::Robot); sequential composition is one `.await` after another,
//! parallel composition a [`join`](mobot_core::tasks::join).
//!
//! Implemented so far: the bumper reading of [`contact`] (`measure_theta`) and [`align`]
//! (Figure 8). The other circuits and the three protocols follow.
#![no_std]

pub mod align;
pub mod contact;
pub mod rng;

pub use align::{AlignParams, Aligned, align, approach};
pub use contact::{BumperLayout, Side, measure_theta};
pub use rng::Rng;
