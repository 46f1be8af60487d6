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
//! `mobot supermodularity two-m-communicating` measures it on 2Mθ's configurations, sample for
//! sample; past figures are in docs/notes/supermodularity-history.md. At 40 samples the two
//! intervals overlap, so the order between the two is suggested, not shown.

use crate::model::Model;
use crate::spaces::Trial;
use crate::spaces::two_m_theta::{self, Team};

/// Samples by default (2Mθ's).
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
