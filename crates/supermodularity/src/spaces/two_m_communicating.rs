//! The communicating 2M of footnote 2: 2Mθ's space and specification (see
//! [`super::two_m_theta`]), sample for sample, with the two robots exchanging over an in-memory
//! link how far each point of contact has advanced, and stepping toward the lagging one when the
//! difference changes, instead of each reading θ on its own bumpers.
//!
//! Measuring both on the same configurations compares what the bits buy: the report's
//! protocols communicate nothing (`mobot resources`), and this one sends about 1.2 kbit/s.
//!
//! # Measured
//!
//! 2026-12-12, seed 0 (`mobot supermodularity two-m-communicating`, 40 samples, TOMMY and LILY
//! in turn): **27/40 = 0.68, 95 % interval [0.52, 0.80]** (TOMMY 16/20, LILY 11/20), against
//! 2Mθ's 18/40 [0.31, 0.60] on the very same configurations: every sample 2Mθ passed the
//! communicating pair passed too, and 9 more. It sent 48-106 kbit a run (mean 59 kbit). The
//! intervals overlap at 40 samples, so the order between the two is suggested, not shown.
//! Remeasured after the servo's anti-windup and 2Mθ's 150 mm step (19:28 UTC, the same
//! command): **29/40 = 0.73 [0.57, 0.84]** (TOMMY 16/20, LILY 13/20) against 2Mθ's 19/40
//! [0.33, 0.63]; the intervals still overlap.

use crate::model::Model;
use crate::spaces::Trial;
use crate::spaces::two_m_theta::{self, Team};

/// Samples by default (2Mθ's). Measured 2026-12-12, seed 0: see the module docs.
pub const DEFAULT_SAMPLES: u64 = two_m_theta::DEFAULT_SAMPLES;

/// The space in words.
pub const SPACE: &str = "2M-theta's space, sample for sample; the robots talk over an in-memory \
link (4-byte readings at 20 Hz each)";

/// The specification in words.
pub const SPEC: &str = two_m_theta::SPEC;

/// Draws 2Mθ's configuration of the sample seeded `seed`, runs it with the robots talking, and
/// judges it.
pub fn sample(seed: u64, model: Model) -> Trial {
    two_m_theta::Config::draw(seed, model).run(Team::Communicating)
}
