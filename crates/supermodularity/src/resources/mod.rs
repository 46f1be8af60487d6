//! Resource accounting in the sense of the report's information invariants (section 3,
//! \[Don95\]): for each circuit, what it senses, what it communicates, what it remembers and how
//! much it computes, measured by running it in the simulator, not declared.
//!
//! Each circuit runs in a short seeded scene of its own ([`measure`]) on a robot whose bus is a
//! [`CountingBus`] over the simulator's, and, for the communicating variant, over a
//! [`MemoryLink`] pair. The figures:
//!
//! - **sensors** and **actuators**: the bus capabilities ([`Capability`]) called at least once
//!   while the circuit ran, including the calls mobot-core's motions make on its behalf (every
//!   motion reads its axis's encoder, the bumpers and the clock at every tick, Figure 13). Not
//!   counted as sensing: the wheelbase's reset counter (module health, read by the write-through
//!   cache) and the bus's fixed geometry (switch and sonar counts and bearings).
//! - **bits**: bits sent over a link by all the scene's robots, and per second of simulated
//!   time. Zero for every protocol of the report: none has a link.
//! - **state**: `core::mem::size_of_val` of the circuit's future (the `async fn` called with its
//!   arguments, before its first poll), in bytes: the state machine that is everything kept
//!   across control ticks (the locals live at its largest suspension point, its arguments, the
//!   references it holds). Not counted: the robot's core (bus handle, write-through cache,
//!   defaults, event log), shared by every circuit, and the bytes of the arguments' referents
//!   (parameters, the path), which are the circuit's configuration, not its state.
//! - **computation per tick**: bus calls (after the write-through cache, so the calls that
//!   reach the modules; link sends and receives included) and predicate evaluations per control
//!   tick of one robot, mean and max over the ticks it ran. A predicate evaluation is one
//!   motion's combined termination predicate (the system's stall and done checks ORed with the
//!   circuit's `'until`, Figure 13), which mobot-core evaluates once per active motion per tick,
//!   right after reading that motion's axis status; it is counted as those status reads. No wall
//!   time: the figures are counts, the same on any machine.
//!
//! Settings: `seed` ([`measure`], `mobot resources --seed`) seeds each scene's world and the
//! circuits' own random choices; the control rate is 100 Hz; each scene has its own time limit
//! and ends sooner once every measured robot's program has ended.
//!
//! Layout: `counting` holds [`CountingBus`], `link` [`MemoryLink`], `harness` the scene and
//! its per-tick sampling; `one_robot` and `two_robots` hold one function per circuit (per
//! family, where circuits share a scene) that builds its scene, and this module's table maps
//! each circuit's name to it.

mod counting;
mod harness;
mod link;
mod one_robot;
mod two_robots;

use std::fmt;

use mobot_circuits::graph::{Capability, CapabilitySet, CircuitGraph};
use mobot_core::Robot;
use mobot_sim::SimBus;

pub use counting::CountingBus;
use harness::Scene;
pub use link::{LinkCounter, MemoryLink};

/// A mean and a maximum over control ticks.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PerTick {
    /// Mean per tick.
    pub mean: f64,
    /// Most in one tick.
    pub max: u64,
}

/// One circuit's resources, as measured in its scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Resources {
    /// The circuit's name.
    pub circuit: &'static str,
    /// Sensing capabilities it called.
    pub sensors: CapabilitySet,
    /// Acting capabilities it called.
    pub actuators: CapabilitySet,
    /// Bits sent over links by all the scene's robots.
    pub bits: u64,
    /// The same per second of simulated time the circuit ran.
    pub bits_per_second: f64,
    /// `size_of_val` of one robot's circuit future, bytes (the largest, if robots differ).
    pub state_bytes: usize,
    /// Bus and link calls per control tick of one robot.
    pub calls: PerTick,
    /// Motion predicate evaluations per control tick of one robot.
    pub predicates: PerTick,
    /// Robot-ticks measured (ticks while counting, summed over the measured robots).
    pub ticks: u64,
    /// How many robots ran it.
    pub robots: usize,
    /// Simulated seconds the scene ran.
    pub seconds: f64,
}

/// A circuit name that is not one of [`CircuitGraph::names`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownCircuit(pub String);

impl fmt::Display for UnknownCircuit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown circuit `{}`; the circuits are: ", self.0)?;
        for (i, n) in CircuitGraph::names().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            f.write_str(n)?;
        }
        Ok(())
    }
}

impl std::error::Error for UnknownCircuit {}

/// A robot program's core on a counting bus.
pub type Counted = Robot<CountingBus<SimBus>>;

/// Builds a circuit's scene from the seed: its robots placed and their programs spawned, ready
/// to be measured.
type BuildScene = fn(u64) -> Scene;

/// Each circuit's scene, by the circuit's name.
const SCENES: &[(&str, BuildScene)] = &[
    ("align", one_robot::align),
    ("prim-push", one_robot::prim_push),
    ("spr", one_robot::spr),
    ("push-track", one_robot::push_track),
    ("spin", one_robot::spin),
    ("graze", one_robot::graze),
    ("steer", two_robots::steer),
    ("steerer", two_robots::steerer),
    ("pusher", two_robots::pusher),
    ("pusher-steerer", two_robots::pusher_steerer),
    ("two-m-theta", two_robots::two_m_theta),
    ("two-m-communicating", two_robots::two_m_communicating),
    ("async-online", two_robots::async_online),
];

/// Measures `circuit`'s resources in its scene, seeded by `seed`.
pub fn measure(circuit: &str, seed: u64) -> Result<Resources, UnknownCircuit> {
    let graph = CircuitGraph::by_name(circuit).ok_or_else(|| UnknownCircuit(circuit.into()))?;
    let name = graph.name;
    let (_, scene) = SCENES
        .iter()
        .find(|(n, _)| *n == name)
        .unwrap_or_else(|| unreachable!("every graph has a scene: {name}"));
    Ok(scene(seed).measure(name))
}

/// Every circuit's resources, in [`CircuitGraph::names`] order.
pub fn measure_all(seed: u64) -> Vec<Resources> {
    CircuitGraph::names()
        .map(|n| measure(n, seed).expect("every name has a scene"))
        .collect()
}

/// The capabilities' names, comma-separated ("-" for none).
pub fn names(set: CapabilitySet) -> String {
    let v: Vec<&str> = set.iter().map(Capability::name).collect();
    if v.is_empty() {
        "-".into()
    } else {
        v.join(", ")
    }
}

/// The table, one row per circuit, as text.
pub fn table(rows: &[Resources]) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:<20} {:>6} {:>8} {:>6} {:>13} {:>13}  sensors read | actuators driven",
        "circuit", "bits", "bit/s", "state", "calls/tick", "preds/tick"
    );
    let _ = writeln!(
        out,
        "{:<20} {:>6} {:>8} {:>6} {:>13} {:>13}",
        "", "", "", "bytes", "mean (max)", "mean (max)"
    );
    for r in rows {
        let _ = writeln!(
            out,
            "{:<20} {:>6} {:>8.1} {:>6} {:>7.2} ({:>3}) {:>7.2} ({:>3})  {} | {}",
            r.circuit,
            r.bits,
            r.bits_per_second,
            r.state_bytes,
            r.calls.mean,
            r.calls.max,
            r.predicates.mean,
            r.predicates.max,
            names(r.sensors),
            names(r.actuators)
        );
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_circuit_has_exactly_one_scene_and_every_scene_a_circuit() {
        for name in CircuitGraph::names() {
            let n = SCENES.iter().filter(|(s, _)| *s == name).count();
            assert_eq!(n, 1, "{name} has {n} scenes");
        }
        for (s, _) in SCENES {
            assert!(CircuitGraph::names().any(|n| n == *s), "{s} is no circuit");
        }
    }
}
