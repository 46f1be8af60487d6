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
//! What the spaces share: the object's [`Surface`](crate::scene::Surface) is drawn from
//! [`SURFACE_RANGES`](crate::scene::SURFACE_RANGES) (2Mθ, steer and Pusher/Steerer narrow it to
//! their protocols' premises: a box the pair can move and one robot cannot, a floor friction the
//! Pusher can overcome with the Steerer's brake; each module says how); the robot model is the
//! sample's ([`Models::for_sample`](crate::model::Models::for_sample)); other robots are of the
//! same model and run the same circuit (the report's "replicated" circuit: the new circuits
//! present at the new location), except in graze's and spin's spaces, where a second robot only
//! stands in contact, in the way or not.

pub mod align;
pub mod async_online;
pub mod graze;
pub mod placement;
pub mod prim_push;
pub mod push_track;
pub mod pusher_steerer;
pub mod spin;
pub mod spr;
pub mod steer;
pub mod two_m_communicating;
pub mod two_m_theta;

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
    /// `(SPR)` = `(align)` ∥ `(prim-push)`, section 5.1.
    Spr,
    /// `(graze)`, section 5.2.
    Graze,
    /// `(spin)`, section 5.2, Figure 6b.
    Spin,
    /// `(steer)`, the Steerer's circuit, section 5.3.
    Steer,
    /// Protocol 2Mθ, section 5.1, Figure 12.
    TwoMTheta,
    /// The communicating 2M of footnote 2.
    TwoMCommunicating,
    /// Protocol Pusher/Steerer, section 5.3, Figure 11.
    PusherSteerer,
}

/// The circuit names of the `mobot` command (its `graph` and `resources`), including the two
/// halves of Pusher/Steerer, which are measured together as `pusher-steerer`.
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

    /// Every measured circuit: Figure 10's, then the other circuits and protocols.
    pub const ALL: [Circuit; 11] = [
        Circuit::PrimPush,
        Circuit::PushTrack,
        Circuit::Align,
        Circuit::AsyncOnline,
        Circuit::Spr,
        Circuit::Graze,
        Circuit::Spin,
        Circuit::Steer,
        Circuit::TwoMTheta,
        Circuit::TwoMCommunicating,
        Circuit::PusherSteerer,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Circuit::PrimPush => "prim-push",
            Circuit::PushTrack => "push-track",
            Circuit::Align => "align",
            Circuit::AsyncOnline => "async-online",
            Circuit::Spr => "spr",
            Circuit::Graze => "graze",
            Circuit::Spin => "spin",
            Circuit::Steer => "steer",
            Circuit::TwoMTheta => "two-m-theta",
            Circuit::TwoMCommunicating => "two-m-communicating",
            Circuit::PusherSteerer => "pusher-steerer",
        }
    }

    /// The configuration space, in words (the module docs say why).
    pub fn space(self) -> &'static str {
        match self {
            Circuit::PrimPush => prim_push::SPACE,
            Circuit::PushTrack => push_track::SPACE,
            Circuit::Align => align::SPACE,
            Circuit::AsyncOnline => async_online::SPACE,
            Circuit::Spr => spr::SPACE,
            Circuit::Graze => graze::SPACE,
            Circuit::Spin => spin::SPACE,
            Circuit::Steer => steer::SPACE,
            Circuit::TwoMTheta => two_m_theta::SPACE,
            Circuit::TwoMCommunicating => two_m_communicating::SPACE,
            Circuit::PusherSteerer => pusher_steerer::SPACE,
        }
    }

    /// The specification of "functions correctly", in words.
    pub fn spec(self) -> &'static str {
        match self {
            Circuit::PrimPush => prim_push::SPEC,
            Circuit::PushTrack => push_track::SPEC,
            Circuit::Align => align::SPEC,
            Circuit::AsyncOnline => async_online::SPEC,
            Circuit::Spr => spr::SPEC,
            Circuit::Graze => graze::SPEC,
            Circuit::Spin => spin::SPEC,
            Circuit::Steer => steer::SPEC,
            Circuit::TwoMTheta => two_m_theta::SPEC,
            Circuit::TwoMCommunicating => two_m_communicating::SPEC,
            Circuit::PusherSteerer => pusher_steerer::SPEC,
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
            Circuit::Spr => spr::DEFAULT_SAMPLES,
            Circuit::Graze => graze::DEFAULT_SAMPLES,
            Circuit::Spin => spin::DEFAULT_SAMPLES,
            Circuit::Steer => steer::DEFAULT_SAMPLES,
            Circuit::TwoMTheta => two_m_theta::DEFAULT_SAMPLES,
            Circuit::TwoMCommunicating => two_m_communicating::DEFAULT_SAMPLES,
            Circuit::PusherSteerer => pusher_steerer::DEFAULT_SAMPLES,
        }
    }

    /// Draws the configuration of the sample seeded `seed` for `model`, runs it, and judges it.
    pub fn sample(self, seed: u64, model: Model) -> Trial {
        match self {
            Circuit::PrimPush => prim_push::Config::draw(seed, model).run(),
            Circuit::PushTrack => push_track::Config::draw(seed, model).run(),
            Circuit::Align => align::Config::draw(seed, model).run(),
            Circuit::AsyncOnline => async_online::Config::draw(seed, model).run(),
            Circuit::Spr => spr::Config::draw(seed, model).run(),
            Circuit::Graze => graze::Config::draw(seed, model).run(),
            Circuit::Spin => spin::Config::draw(seed, model).run(),
            Circuit::Steer => steer::sample(seed, model),
            Circuit::TwoMTheta => {
                two_m_theta::Config::draw(seed, model).run(two_m_theta::Team::Theta)
            }
            Circuit::TwoMCommunicating => two_m_communicating::sample(seed, model),
            Circuit::PusherSteerer => pusher_steerer::sample(seed, model),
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
        let measured = Circuit::ALL.map(Circuit::name).join(", ");
        match Circuit::ALL.into_iter().find(|c| c.name() == s) {
            Some(c) => Ok(c),
            None if s == "pusher" || s == "steerer" => Err(format!(
                "`{s}` is half of Protocol Pusher/Steerer: its space is measured as pusher-steerer"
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
    /// The quantity the specification judges: degrees for the rotations (the object's clockwise
    /// turn; align's final |θ|; 2Mθ's heading change; Pusher/Steerer's face error), millimetres
    /// for the distances (graze: how far along it moved; spin: its centre from the next face;
    /// steer: its largest cross-track error).
    pub value: f64,
    /// One line: the configuration drawn and how the run ended.
    pub detail: String,
}
