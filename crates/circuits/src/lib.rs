//! # mobot-circuits
//!
//! The report's circuits and protocols (section 5), written only against `mobot-core`: a circuit
//! that cannot see the simulator is portable by construction (section 3's supermodularity as a
//! dependency rule). Each circuit is an `async fn` over a [`Robot`](mobot_core::Robot); sequential
//! composition is one `.await` after another, parallel composition a
//! [`join`](mobot_core::tasks::join) or [`race`](mobot_core::tasks::race).
//!
//! Implemented so far:
//!
//! - [`contact`]: the bumper reading (`measure_theta`, the relative orientation sensor);
//! - [`bracket`](mod@bracket): the same sensor read actively, to a fraction of a degree, by
//!   sweeping the front pair's window edge to edge ([`bracket_theta`]);
//! - [`align`](mod@align): Figure 8's `(align)`, with its approach and seeded random reacquire;
//! - [`prim_push`](mod@prim_push): `(prim-push)`, a force-limited push along the held heading
//!   (section 5.1);
//! - [`spr`](mod@spr): `(SPR) = (align) ∥ (prim-push)`, equation (1), and align's rotation servo
//!   [`track_face`] that runs in parallel with the push;
//! - [`two_m_theta`](mod@protocols::two_m_theta): Protocol 2Mθ (Figures 2 and 12), with
//!   translate-left/right for a synchro drive ([`shift`]);
//! - [`two_m_communicating`](mod@protocols::two_m_communicating): footnote 2's alternative to 2Mθ,
//!   two robots that exchange what they sense at their points of contact over a [`Link`]
//!   ([`two_m_communicating()`]); the only circuit here that communicates;
//! - [`push_track`](mod@push_track): `(push-track)` = `(align)` ; `(prim-push)` at an angle to the
//!   face, sliding along it until contact break or impediment (section 5.2);
//! - [`spin`](mod@spin): `(spin)`, turning around a face's end to reacquire contact (Figure 6b);
//! - [`graze`](mod@graze): `(graze)`, a guarded move near-parallel to and towards the face after an
//!   impediment, ending on recontact further along or on the sonar corner detector (section 5.2);
//! - [`seek`](mod@seek): `(seek)`, finding the object again after a spin found no face: by sonar
//!   (section 5.2's wall detection), or by touch ([`touch_search`](mod@touch_search));
//! - [`async_online`](mod@protocols::async_online): Protocol ASYNC-ONLINE (section 5.2, Figure 6b):
//!   push-track, spin and graze, the same program on any number of robots ([`async_online()`]);
//! - [`path`](mod@path): the Steerer's [`Path`], a polyline whose corners can be rounded to arcs
//!   the pair can follow ([`Path::rounded`]);
//! - [`steer`](mod@steer): `(steer)`, following a [`Path`] from the robot's own odometry with its
//!   translation compliant (section 5.3, properties 4-6);
//! - [`pusher_steerer`](mod@protocols::pusher_steerer): Pusher/Steerer (Figure 11): [`pusher`],
//!   [`steerer`], and role trading for back-and-fill (section 5.3.2, [`pusher_steerer()`]);
//! - [`graph`](mod@graph): every circuit as the report's graph (section 3, Figures 3 and 8):
//!   sensors, computations and actuators as vertices, data paths as edges, exported as DOT.
#![no_std]

pub mod align;
pub mod bracket;
pub mod contact;
pub mod graph;
pub mod graze;
pub mod link;
pub mod path;
pub mod prim_push;
pub mod protocols;
pub mod push_track;
pub mod rng;
pub mod seek;
pub mod spin;
pub mod spr;
pub mod steer;
pub mod touch_search;

pub use align::{AlignParams, Aligned, align, approach};
pub use bracket::{BracketParams, Window, bracket_theta, bracket_window};
pub use contact::{BumperLayout, Side, measure_theta};
pub use graph::{Capability, CapabilitySet, CircuitGraph, Edge, Vertex, VertexKind};
pub use graze::{GrazeParams, Grazed, graze};
pub use link::{Link, MESSAGE_BITS, MESSAGE_BYTES, Message};
pub use path::{ARC_STEP, CORNER_RADIUS, Located, MAX_PATH_POINTS, Path, PathError};
pub use prim_push::{PushParams, prim_push};
pub use protocols::{AsyncOnlineParams, AsyncStep, async_online, async_online_observed};
pub use protocols::{
    PusherParams, PusherSteererParams, Role, Traded, pusher, pusher_steerer, steerer,
};
pub use protocols::{Reading, TwoMCommunicatingParams, two_m_communicating};
pub use protocols::{Shift, TwoMThetaParams, shift, two_m_theta};
pub use push_track::{PushTrackParams, Slide, Tracked, push_track, pushing_angle, turn_to_push};
pub use rng::Rng;
pub use seek::{SeekParams, seek};
pub use spin::{SpinParams, spin};
pub use spr::{spr, track_face};
pub use steer::{Compliance, SteerParams, Steered, comply, hold, steer};
pub use touch_search::{LastContact, seek_by_touch, seek_toward};
