//! The simulated world (rapier2d) whose robots implement the `mobot-core` bus traits.
//!
//! Nothing is implemented here yet: the world arrives with the simulator issue.
