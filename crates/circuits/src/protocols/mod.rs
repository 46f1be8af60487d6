//! The report's protocols: whole programs, the same on every robot of the team, built from the
//! circuits: Protocol 2Mθ (section 5.1, Figures 2 and 12), its communicating variant (footnote
//! 2), ASYNC-ONLINE (section 5.2) and Pusher/Steerer (section 5.3).

pub mod async_online;
pub mod pusher_steerer;
pub mod two_m_communicating;
pub mod two_m_theta;

pub use async_online::{AsyncOnlineParams, AsyncStep, async_online, async_online_observed};
pub use pusher_steerer::{
    PusherParams, PusherSteererParams, Role, Traded, pusher, pusher_steerer, steerer,
};
pub use two_m_communicating::{Reading, State, TwoMCommunicatingParams, two_m_communicating};
pub use two_m_theta::{Shift, TwoMThetaParams, shift, two_m_theta};
