//! One configuration space and one specification of "functions correctly" per measured circuit
//! (report section 3: "a circuit X is more supermodular than circuit Y if the region C(X) of the
//! configuration space in which X functions correctly strictly contains C(Y)").
//!
//! Each module documents its space (the ranges and why: what relocating that circuit means) and
//! its specification, which judges the finished run by world truth (the object's rotation, the
//! robot's pose relative to the face), never by what the circuit itself reports. A sample's
//! configuration is drawn from its own seed ([`crate::seed::sample_seed`]); the world and the
//! circuits' own random choices are seeded from it too.
//!
//! What every space shares: the object's [`Surface`](crate::scene::Surface) is drawn from
//! [`SURFACE_RANGES`](crate::scene::SURFACE_RANGES); the robot model is the sample's
//! ([`Models::for_sample`](crate::model::Models::for_sample)); the other robots are of the same
//! model and run the same circuit (the report's "replicated" circuit: the new circuits present
//! at the new location).

pub mod align;
pub mod async_online;
pub mod placement;
pub mod prim_push;
pub mod push_track;

use std::fmt;
use std::str::FromStr;

use crate::model::Model;

/// A circuit whose supermodularity is measured.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Circuit {
    /// `(prim-push)`, section 5.1.
    PrimPush,
    /// `(push-track)`, section 5.2.
    PushTrack,
    /// `(align)`, Figure 8.
    Align,
    /// Protocol ASYNC-ONLINE, section 5.2.
    AsyncOnline,
}

/// The circuit names of the `mobot` command, including those without a space yet.
pub const ALL_NAMES: [&str; 13] = [
    "align",
    "prim-push",
    "push-track",
    "spr",
    "spin",
    "graze",
    "steer",
    "two-m-theta",
    "async-online",
    "pusher",
    "steerer",
    "pusher-steerer",
    "two-m-communicating",
];

impl Circuit {
    /// Figure 10's circuits, lowest first as the report orders them.
    pub const FIGURE_10: [Circuit; 4] = [
        Circuit::PrimPush,
        Circuit::PushTrack,
        Circuit::Align,
        Circuit::AsyncOnline,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Circuit::PrimPush => "prim-push",
            Circuit::PushTrack => "push-track",
            Circuit::Align => "align",
            Circuit::AsyncOnline => "async-online",
        }
    }

    /// The configuration space, in words (the module docs say why).
    pub fn space(self) -> &'static str {
        match self {
            Circuit::PrimPush => prim_push::SPACE,
            Circuit::PushTrack => push_track::SPACE,
            Circuit::Align => align::SPACE,
            Circuit::AsyncOnline => async_online::SPACE,
        }
    }

    /// The specification of "functions correctly", in words.
    pub fn spec(self) -> &'static str {
        match self {
            Circuit::PrimPush => prim_push::SPEC,
            Circuit::PushTrack => push_track::SPEC,
            Circuit::Align => align::SPEC,
            Circuit::AsyncOnline => async_online::SPEC,
        }
    }

    /// Samples drawn when none are asked for: enough that Figure 10's intervals separate (see
    /// each module's "Measured").
    pub fn default_samples(self) -> u64 {
        match self {
            Circuit::PrimPush => prim_push::DEFAULT_SAMPLES,
            Circuit::PushTrack => push_track::DEFAULT_SAMPLES,
            Circuit::Align => align::DEFAULT_SAMPLES,
            Circuit::AsyncOnline => async_online::DEFAULT_SAMPLES,
        }
    }

    /// Draws the configuration of the sample seeded `seed` for `model`, runs it, and judges it.
    pub fn sample(self, seed: u64, model: Model) -> Trial {
        match self {
            Circuit::PrimPush => prim_push::Config::draw(seed, model).run(),
            Circuit::PushTrack => push_track::Config::draw(seed, model).run(),
            Circuit::Align => align::Config::draw(seed, model).run(),
            Circuit::AsyncOnline => async_online::Config::draw(seed, model).run(),
        }
    }
}

impl fmt::Display for Circuit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Circuit {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        let measured = Circuit::FIGURE_10.map(Circuit::name).join(", ");
        match Circuit::FIGURE_10.into_iter().find(|c| c.name() == s) {
            Some(c) => Ok(c),
            None if ALL_NAMES.contains(&s) => Err(format!(
                "no configuration space for `{s}` yet; measured circuits: {measured}, or all"
            )),
            None => Err(format!(
                "unknown circuit `{s}`: expected one of {measured}, or all"
            )),
        }
    }
}

/// What one sample measured.
#[derive(Clone, Debug, PartialEq)]
pub struct Trial {
    /// Whether the circuit functioned correctly (the space's specification).
    pub success: bool,
    /// The quantity the specification judges (degrees: the object's clockwise rotation, or
    /// align's final |θ|).
    pub value: f64,
    /// One line: the configuration drawn and how the run ended.
    pub detail: String,
}
