//! The building blocks of the circuits' graphs: the constructors of vertices and edges, the
//! sensor and actuator vertices most graphs use, the vertex and data paths of the motion status
//! every motion senses through (Figure 13), and `edges!`, which puts a graph's own data paths
//! after its motion-status ones.
//!
//! Why a file of its own: every graph of `circuits` is written with these, and the motion status
//! is the one part the report's figures leave out, so it is said once, here. No settings.

use super::{Capability, Edge, Vertex, VertexKind};

pub(super) const fn sensor(c: Capability) -> Vertex {
    Vertex {
        name: c.name(),
        kind: VertexKind::Sensor,
        capability: Some(c),
    }
}

pub(super) const fn actuator(c: Capability) -> Vertex {
    Vertex {
        name: c.name(),
        kind: VertexKind::Actuator,
        capability: Some(c),
    }
}

pub(super) const fn compute(name: &'static str) -> Vertex {
    Vertex {
        name,
        kind: VertexKind::Computation,
        capability: None,
    }
}

pub(super) const fn edge(from: &'static str, to: &'static str, label: &'static str) -> Edge {
    Edge { from, to, label }
}

use Capability::{
    Bumpers, Clock, Odometry, RotationEncoder, RotationServo, Sonar, TranslationEncoder,
    TranslationServo,
};

pub(super) const BUMPERS: Vertex = sensor(Bumpers);
pub(super) const SONAR: Vertex = sensor(Sonar);
pub(super) const ODOMETRY: Vertex = sensor(Odometry);
pub(super) const CLOCK: Vertex = sensor(Clock);
pub(super) const T_ENC: Vertex = sensor(TranslationEncoder);
pub(super) const R_ENC: Vertex = sensor(RotationEncoder);
pub(super) const T_SERVO: Vertex = actuator(TranslationServo);
pub(super) const R_SERVO: Vertex = actuator(RotationServo);
pub(super) const STATUS: Vertex = compute("motion status");

/// The motion status of one axis's motions: encoder, bumpers, clock.
pub(super) const STATUS_T: [Edge; 3] = [
    edge("translation encoder", "motion status", "travel, stall"),
    edge("bumpers", "motion status", "switch mask"),
    edge("clock", "motion status", "time"),
];
/// The same with the rotation encoder too.
pub(super) const STATUS_TR: [Edge; 4] = [
    edge("translation encoder", "motion status", "travel, stall"),
    edge("rotation encoder", "motion status", "turned, done"),
    edge("bumpers", "motion status", "switch mask"),
    edge("clock", "motion status", "time"),
];

macro_rules! edges {
    ($status:expr; $($e:expr),* $(,)?) => {{
        const S: &[Edge] = &$status;
        const N: usize = S.len() + [$($e),*].len();
        const E: [Edge; N] = {
            let more = [$($e),*];
            let mut out = [edge("", "", ""); N];
            let mut i = 0;
            while i < S.len() {
                out[i] = S[i];
                i += 1;
            }
            let mut j = 0;
            while j < more.len() {
                out[S.len() + j] = more[j];
                j += 1;
            }
            out
        };
        &E
    }};
}
pub(super) use edges;
