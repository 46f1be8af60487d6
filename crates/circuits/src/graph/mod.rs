//! Circuits as graphs (section 3): "a sensori-computational unit consisting of sensors and
//! actuators connected by data paths. We model our circuits as graphs. Vertices correspond to
//! different sensori-computational components. Edges correspond to the data paths through which
//! the information passes."
//!
//! Every circuit and protocol of this crate has one [`CircuitGraph`], static data drawn from its
//! code, as close to the report's Figures 3 (2Mθ) and 8 (align) as the code allows. Sensor and
//! actuator vertices name the bus [`Capability`] they stand for, so a graph can be checked
//! against what the circuit really reads and drives when it runs (the supermodularity crate's
//! counting bus does that in its tests).
//!
//! What the graphs show that the report's figures leave out: every motion of mobot-core reads,
//! at each control tick, its axis's encoder (travel, velocity, stall, done), the bumper switches
//! and the clock, and gives them to the motion's termination predicate as one status (Figure
//! 13). That is the vertex `motion status` of every graph; a circuit that drives an axis senses
//! through it whether or not its own logic looks at all of it. Not shown: the wheelbase's reset
//! counter (module health, read by the write-through cache, footnote 10) and the bus's fixed
//! geometry (how many switches and sonar units, and where they point).
//!
//! Where it lives: this file holds the graph types ([`Vertex`], [`Edge`], [`CircuitGraph`], the
//! [`Capability`] a sensor or actuator stands for) and the lookups; `parts` the vertices and
//! data paths every graph shares (the motion status) and the constructors the graphs are written
//! with; `circuits` the table of every circuit's and protocol's graph; `dot` the Graphviz text
//! ([`CircuitGraph::write_dot`]). The SVG picture is drawn outside this crate, from the same
//! data (the supermodularity crate's `graph_svg`). No settings: the graphs are `static` data and
//! need only `core`, like the rest of this `no_std` crate.

mod circuits;
mod dot;
mod parts;

use circuits::GRAPHS;

/// What kind of component a vertex is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum VertexKind {
    /// Reads the world (a bus capability that returns a reading).
    Sensor,
    /// Computes from data (a predicate, a decision, a stored value).
    Computation,
    /// Acts on the world (a bus capability that drives something).
    Actuator,
}

/// A capability of the robot a sensor or actuator vertex stands for: the bus traits of
/// mobot-core, per axis for the wheelbase, and the two ends of a [`Link`](crate::link::Link).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Capability {
    /// `read_bumpers`.
    Bumpers,
    /// `read_sonar`.
    Sonar,
    /// `odometry`.
    Odometry,
    /// `now`.
    Clock,
    /// `status(Translation)`: travel, velocity, stall, done.
    TranslationEncoder,
    /// `status(Rotation)`.
    RotationEncoder,
    /// `is_pressed`.
    Buttons,
    /// `write_param`, `start`, `stop` of the translation axis.
    TranslationServo,
    /// The same of the rotation axis.
    RotationServo,
    /// `set_led`.
    Leds,
    /// [`Link::receive`](crate::link::Link::receive).
    LinkReceive,
    /// [`Link::send`](crate::link::Link::send).
    LinkSend,
}

impl Capability {
    /// Every capability, in the order of [`Capability::index`].
    pub const ALL: [Capability; 12] = [
        Capability::Bumpers,
        Capability::Sonar,
        Capability::Odometry,
        Capability::Clock,
        Capability::TranslationEncoder,
        Capability::RotationEncoder,
        Capability::Buttons,
        Capability::TranslationServo,
        Capability::RotationServo,
        Capability::Leds,
        Capability::LinkReceive,
        Capability::LinkSend,
    ];
    /// How many there are.
    pub const COUNT: usize = 12;

    /// A dense index in `0..COUNT`.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// Whether it senses or acts.
    pub const fn kind(self) -> VertexKind {
        match self {
            Capability::TranslationServo
            | Capability::RotationServo
            | Capability::Leds
            | Capability::LinkSend => VertexKind::Actuator,
            _ => VertexKind::Sensor,
        }
    }

    /// Its name, as its vertex is called in every graph.
    pub const fn name(self) -> &'static str {
        match self {
            Capability::Bumpers => "bumpers",
            Capability::Sonar => "sonar",
            Capability::Odometry => "odometry",
            Capability::Clock => "clock",
            Capability::TranslationEncoder => "translation encoder",
            Capability::RotationEncoder => "rotation encoder",
            Capability::Buttons => "buttons",
            Capability::TranslationServo => "translate servo",
            Capability::RotationServo => "rotate servo",
            Capability::Leds => "LEDs",
            Capability::LinkReceive => "link (receive)",
            Capability::LinkSend => "link (send)",
        }
    }
}

/// A set of capabilities (a bit per [`Capability::index`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct CapabilitySet(pub u16);

impl CapabilitySet {
    /// No capability.
    pub const EMPTY: CapabilitySet = CapabilitySet(0);

    /// This set with `c` in it.
    pub const fn with(self, c: Capability) -> CapabilitySet {
        CapabilitySet(self.0 | 1 << c.index())
    }

    /// Whether `c` is in it.
    pub const fn contains(self, c: Capability) -> bool {
        self.0 & (1 << c.index()) != 0
    }

    /// Both sets together.
    pub const fn union(self, other: CapabilitySet) -> CapabilitySet {
        CapabilitySet(self.0 | other.0)
    }

    /// Only the members of `kind`.
    pub fn of_kind(self, kind: VertexKind) -> CapabilitySet {
        self.iter()
            .filter(|c| c.kind() == kind)
            .fold(CapabilitySet::EMPTY, CapabilitySet::with)
    }

    /// The members, in [`Capability::ALL`] order.
    pub fn iter(self) -> impl Iterator<Item = Capability> {
        Capability::ALL
            .into_iter()
            .filter(move |c| self.contains(*c))
    }
}

/// A vertex: a sensor, a computation or an actuator.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Vertex {
    /// Its name, unique in its graph ("bumpers", "measure-θ", "rotate servo").
    pub name: &'static str,
    /// What it is.
    pub kind: VertexKind,
    /// For a sensor or an actuator, the capability it stands for.
    pub capability: Option<Capability>,
}

/// An edge: a data path from one vertex to another, labelled with what passes along it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    /// The vertex the data comes from (its name).
    pub from: &'static str,
    /// The vertex it goes to.
    pub to: &'static str,
    /// What passes.
    pub label: &'static str,
}

/// One circuit's graph.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CircuitGraph {
    /// The circuit's name on the command line (`align`, `two-m-theta`, ...).
    pub name: &'static str,
    /// What it is, in the report's words.
    pub title: &'static str,
    /// Where the report describes it.
    pub report: &'static str,
    /// Its vertices.
    pub vertices: &'static [Vertex],
    /// Its data paths.
    pub edges: &'static [Edge],
}

impl CircuitGraph {
    /// Every circuit's graph, in a fixed order.
    pub fn all() -> &'static [CircuitGraph] {
        &GRAPHS
    }

    /// The graph of the circuit called `name`.
    pub fn by_name(name: &str) -> Option<&'static CircuitGraph> {
        GRAPHS.iter().find(|g| g.name == name)
    }

    /// Every circuit's name, in the order of [`CircuitGraph::all`].
    pub fn names() -> impl Iterator<Item = &'static str> {
        GRAPHS.iter().map(|g| g.name)
    }

    /// The vertex called `name`.
    pub fn vertex(&self, name: &str) -> Option<&'static Vertex> {
        self.vertices.iter().find(|v| v.name == name)
    }

    /// The capabilities its sensor and actuator vertices stand for.
    pub fn capabilities(&self) -> CapabilitySet {
        self.vertices
            .iter()
            .filter_map(|v| v.capability)
            .fold(CapabilitySet::EMPTY, CapabilitySet::with)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_edge_joins_two_vertices_of_its_graph_and_names_are_unique() {
        for g in CircuitGraph::all() {
            for e in g.edges {
                assert!(
                    g.vertex(e.from).is_some(),
                    "{}: no vertex {:?}",
                    g.name,
                    e.from
                );
                assert!(g.vertex(e.to).is_some(), "{}: no vertex {:?}", g.name, e.to);
                assert!(!e.label.is_empty(), "{}: unlabelled edge", g.name);
            }
            for (i, v) in g.vertices.iter().enumerate() {
                assert!(
                    g.vertices[..i].iter().all(|u| u.name != v.name),
                    "{}: two vertices named {:?}",
                    g.name,
                    v.name
                );
                // Data flows from sensors and into actuators only.
                let out = g.edges.iter().any(|e| e.from == v.name);
                let into = g.edges.iter().any(|e| e.to == v.name);
                match v.kind {
                    VertexKind::Sensor => assert!(out && !into, "{}: sensor {:?}", g.name, v.name),
                    VertexKind::Actuator => {
                        assert!(into && !out, "{}: actuator {:?}", g.name, v.name)
                    }
                    VertexKind::Computation => {
                        assert!(out || into, "{}: {:?} is isolated", g.name, v.name)
                    }
                }
            }
        }
    }

    #[test]
    fn lookup_by_name() {
        assert_eq!(CircuitGraph::by_name("align").unwrap().name, "align");
        assert!(CircuitGraph::by_name("no-such").is_none());
        assert_eq!(CircuitGraph::names().count(), 13);
    }
}
