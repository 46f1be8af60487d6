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

use core::fmt::{self, Write};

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

const fn sensor(c: Capability) -> Vertex {
    Vertex {
        name: c.name(),
        kind: VertexKind::Sensor,
        capability: Some(c),
    }
}

const fn actuator(c: Capability) -> Vertex {
    Vertex {
        name: c.name(),
        kind: VertexKind::Actuator,
        capability: Some(c),
    }
}

const fn compute(name: &'static str) -> Vertex {
    Vertex {
        name,
        kind: VertexKind::Computation,
        capability: None,
    }
}

const fn edge(from: &'static str, to: &'static str, label: &'static str) -> Edge {
    Edge { from, to, label }
}

use Capability::{
    Bumpers, Clock, LinkReceive, LinkSend, Odometry, RotationEncoder, RotationServo, Sonar,
    TranslationEncoder, TranslationServo,
};

const BUMPERS: Vertex = sensor(Bumpers);
const SONAR: Vertex = sensor(Sonar);
const ODOMETRY: Vertex = sensor(Odometry);
const CLOCK: Vertex = sensor(Clock);
const T_ENC: Vertex = sensor(TranslationEncoder);
const R_ENC: Vertex = sensor(RotationEncoder);
const T_SERVO: Vertex = actuator(TranslationServo);
const R_SERVO: Vertex = actuator(RotationServo);
const STATUS: Vertex = compute("motion status");

/// The motion status of one axis's motions: encoder, bumpers, clock.
const STATUS_T: [Edge; 3] = [
    edge("translation encoder", "motion status", "travel, stall"),
    edge("bumpers", "motion status", "switch mask"),
    edge("clock", "motion status", "time"),
];
/// The same with the rotation encoder too.
const STATUS_TR: [Edge; 4] = [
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

static GRAPHS: [CircuitGraph; 13] = [
    CircuitGraph {
        name: "align",
        title: "(align): square up to a face by the bumpers (Figure 8)",
        report: "section 5.2, Figure 8",
        vertices: &[
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("approach"),
            compute("read bumper configuration"),
            compute("count rotates"),
            compute("reacquire (random)"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("motion status", "approach", "contact? stalled?"),
            edge("approach", "translate servo", "forward until contact, press"),
            edge("bumpers", "read bumper configuration", "switch mask"),
            edge("motion status", "read bumper configuration", "front pair closed?"),
            edge("read bumper configuration", "rotate servo", "left: ccw / right: cw / front: stop"),
            edge("read bumper configuration", "count rotates", "not square"),
            edge("count rotates", "reacquire (random)", "too many rotates"),
            edge("reacquire (random)", "translate servo", "back off, step along the face"),
            edge("reacquire (random)", "rotate servo", "turn"),
        ],
    },
    CircuitGraph {
        name: "prim-push",
        title: "(prim-push): a force-limited push along the held heading",
        report: "section 5.1",
        vertices: &[
            BUMPERS,
            T_ENC,
            CLOCK,
            STATUS,
            compute("'until predicate"),
            compute("force limit ('torque)"),
            T_SERVO,
        ],
        edges: edges![STATUS_T;
            edge("motion status", "'until predicate", "status"),
            edge("motion status", "force limit ('torque)", "stalled (impediment)"),
            edge("force limit ('torque)", "translate servo", "forward at vel, torque limit"),
            edge("'until predicate", "translate servo", "stop"),
        ],
    },
    CircuitGraph {
        name: "push-track",
        title: "(push-track) = (align) ; (prim-push) at an angle, sliding along the face",
        report: "section 5.2, footnote 4",
        vertices: &[
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("align"),
            compute("turn to the pushing angle"),
            compute("contact-break detector"),
            compute("prim-push"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("bumpers", "align", "switch mask"),
            edge("motion status", "align", "status"),
            edge("align", "rotate servo", "rotate to square"),
            edge("align", "translate servo", "approach"),
            edge("align", "turn to the pushing angle", "square"),
            edge("turn to the pushing angle", "rotate servo", "rotate by the angle"),
            edge("turn to the pushing angle", "prim-push", "heading held"),
            edge("motion status", "contact-break detector", "switches open for k ticks"),
            edge("contact-break detector", "prim-push", "'until"),
            edge("motion status", "prim-push", "stalled (impediment)"),
            edge("prim-push", "translate servo", "push, force-limited"),
        ],
    },
    CircuitGraph {
        name: "spr",
        title: "(SPR) =₀ (align) + (prim-push), composed in parallel",
        report: "section 5.1, equation (1), Figure 5",
        vertices: &[
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("read bumper configuration"),
            compute("track face (align's rotation)"),
            compute("prim-push"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("bumpers", "read bumper configuration", "switch mask"),
            edge("read bumper configuration", "track face (align's rotation)", "left / right: bearing"),
            edge("motion status", "track face (align's rotation)", "front pair closed?"),
            edge("track face (align's rotation)", "rotate servo", "rotate toward the contact"),
            edge("motion status", "prim-push", "'until, stalled"),
            edge("prim-push", "translate servo", "push, force-limited"),
        ],
    },
    CircuitGraph {
        name: "spin",
        title: "(spin): turn round the end of a face to reacquire contact",
        report: "section 5.2, Figure 6b",
        vertices: &[
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("clear the corner"),
            compute("turn toward the object"),
            compute("approach"),
            compute("retry"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("clear the corner", "translate servo", "forward by clear"),
            edge("motion status", "clear the corner", "done"),
            edge("clear the corner", "turn toward the object", "cleared"),
            edge("turn toward the object", "rotate servo", "rotate by turn"),
            edge("motion status", "turn toward the object", "done"),
            edge("turn toward the object", "approach", "facing the next face"),
            edge("motion status", "approach", "contact? reach?"),
            edge("approach", "translate servo", "forward until contact"),
            edge("approach", "retry", "no contact"),
            edge("retry", "rotate servo", "rotate by retry turn"),
        ],
    },
    CircuitGraph {
        name: "graze",
        title: "(graze): a guarded move near-parallel to the face after an impediment",
        report: "section 5.2",
        vertices: &[
            BUMPERS,
            SONAR,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("square up, back off, turn along"),
            compute("guarded move"),
            compute("recontact detector"),
            compute("corner detector [JR93]"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("square up, back off, turn along", "rotate servo", "rotate"),
            edge("square up, back off, turn along", "translate servo", "back off"),
            edge("motion status", "square up, back off, turn along", "done"),
            edge("square up, back off, turn along", "guarded move", "running along the face"),
            edge("motion status", "recontact detector", "switch mask"),
            edge("sonar", "corner detector [JR93]", "range across at the face"),
            edge("recontact detector", "guarded move", "(I) recontact"),
            edge("corner detector [JR93]", "guarded move", "(II) passed the end"),
            edge("guarded move", "translate servo", "skim, then converge"),
            edge("guarded move", "rotate servo", "turn toward the face"),
        ],
    },
    CircuitGraph {
        name: "steer",
        title: "(steer): follow a path from odometry, translation compliant",
        report: "section 5.3, properties 4-6",
        vertices: &[
            ODOMETRY,
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("path (a priori)"),
            compute("locate on the path"),
            compute("pure pursuit"),
            compute("compliance (brake)"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("odometry", "locate on the path", "pose"),
            edge("path (a priori)", "locate on the path", "polyline"),
            edge("locate on the path", "pure pursuit", "along, cross-track"),
            edge("pure pursuit", "rotate servo", "heading toward the lookahead"),
            edge("motion status", "pure pursuit", "retarget ticks"),
            edge("locate on the path", "compliance (brake)", "end of the path"),
            edge("compliance (brake)", "translate servo", "yield above 40 N; hold at the end"),
        ],
    },
    CircuitGraph {
        name: "two-m-theta",
        title: "Protocol 2Mθ: push straight, step along the face when θ changes (Figure 3)",
        report: "section 5.1, Figures 2, 3, 4 and 12",
        vertices: &[
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("measure-θ"),
            compute("θ₀"),
            compute("θ(t) ≠ θ₀ ?"),
            compute("push"),
            compute("translate-left / right"),
            compute("approach"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("bumpers", "measure-θ", "switch mask"),
            edge("measure-θ", "θ₀", "θ(0)"),
            edge("motion status", "θ(t) ≠ θ₀ ?", "θ(t) from the switch mask"),
            edge("θ₀", "θ(t) ≠ θ₀ ?", "θ₀"),
            edge("θ(t) ≠ θ₀ ?", "push", "'until: sign(θ(t) − θ₀)"),
            edge("motion status", "push", "stalled"),
            edge("push", "translate servo", "push, force-limited"),
            edge("push", "translate-left / right", "+: left, −: right"),
            edge("translate-left / right", "rotate servo", "±90°, back"),
            edge("translate-left / right", "translate servo", "back off, step"),
            edge("translate-left / right", "approach", "heading held"),
            edge("motion status", "approach", "contact?"),
            edge("approach", "translate servo", "forward until contact"),
        ],
    },
    CircuitGraph {
        name: "async-online",
        title: "Protocol ASYNC-ONLINE: push-track; spin on contact break; graze on impediment",
        report: "section 5.2, Figure 6",
        vertices: &[
            BUMPERS,
            SONAR,
            ODOMETRY,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("push-track"),
            compute("friction-cone sensor"),
            compute("face tracker"),
            compute("spin"),
            compute("graze"),
            compute("regraze?"),
            compute("sonar search"),
            compute("touch search"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("bumpers", "push-track", "switch mask (align)"),
            edge("motion status", "push-track", "contact break, stall"),
            edge("motion status", "friction-cone sensor", "contact bearing"),
            edge("friction-cone sensor", "push-track", "inside the cone"),
            edge("motion status", "face tracker", "contact bearing"),
            edge("face tracker", "push-track", "turned past the angle: re-aim"),
            edge("push-track", "spin", "contact break"),
            edge("push-track", "graze", "impediment"),
            edge("graze", "spin", "(II) passed the end"),
            edge("odometry", "regraze?", "moved along the face"),
            edge("graze", "regraze?", "(I) recontact"),
            edge("regraze?", "graze", "again: the object came back"),
            edge("sonar", "graze", "corner detector"),
            edge("spin", "sonar search", "no face found"),
            edge("sonar", "sonar search", "ranges at each stop of the scan"),
            edge("odometry", "sonar search", "heading at each stop"),
            edge("spin", "touch search", "no face found, no sonar"),
            edge("odometry", "touch search", "pose at the last contact"),
            edge("motion status", "touch search", "contact?"),
            edge("push-track", "translate servo", "push"),
            edge("push-track", "rotate servo", "align, angle, re-aim"),
            edge("spin", "translate servo", "clear, approach"),
            edge("spin", "rotate servo", "turn"),
            edge("graze", "translate servo", "back off, guarded move"),
            edge("graze", "rotate servo", "turn"),
            edge("sonar search", "rotate servo", "scan, turn to the extended surface"),
            edge("sonar search", "translate servo", "approach"),
            edge("touch search", "rotate servo", "aim where it last touched"),
            edge("touch search", "translate servo", "guarded approach, back up"),
        ],
    },
    CircuitGraph {
        name: "pusher",
        title: "The Pusher: (align), then (align) ∥ (prim-push), knowing no path",
        report: "section 5.3, properties 1-3",
        vertices: &[
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("align"),
            compute("track face (align's rotation)"),
            compute("prim-push"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("bumpers", "align", "switch mask"),
            edge("motion status", "align", "status"),
            edge("align", "rotate servo", "rotate to square"),
            edge("align", "translate servo", "approach"),
            edge("align", "prim-push", "square"),
            edge("bumpers", "track face (align's rotation)", "switch mask"),
            edge("track face (align's rotation)", "rotate servo", "rotate toward the contact"),
            edge("motion status", "prim-push", "stalled"),
            edge("prim-push", "translate servo", "push, force-limited"),
        ],
    },
    CircuitGraph {
        name: "steerer",
        title: "The Steerer: (steer) and the path, translation compliant",
        report: "section 5.3, properties 4-6",
        vertices: &[
            ODOMETRY,
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("path (a priori)"),
            compute("steer"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("odometry", "steer", "pose"),
            edge("path (a priori)", "steer", "polyline"),
            edge("motion status", "steer", "retarget ticks"),
            edge("steer", "rotate servo", "heading toward the lookahead"),
            edge("steer", "translate servo", "brake: yield above 40 N"),
        ],
    },
    CircuitGraph {
        name: "pusher-steerer",
        title: "Pusher/Steerer with role trading (back-and-fill)",
        report: "section 5.3.2",
        vertices: &[
            ODOMETRY,
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            STATUS,
            compute("plan (paths)"),
            compute("role"),
            compute("pusher"),
            compute("steerer"),
            compute("yield and feel pushed back"),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("plan (paths)", "steerer", "this leg's path"),
            edge("odometry", "steerer", "pose"),
            edge("role", "pusher", "Pusher"),
            edge("role", "steerer", "Steerer"),
            edge("bumpers", "pusher", "switch mask (align)"),
            edge("motion status", "pusher", "stalled"),
            edge("pusher", "yield and feel pushed back", "stalled after a stint"),
            edge("odometry", "yield and feel pushed back", "pushed back by"),
            edge("clock", "yield and feel pushed back", "yield time"),
            edge("yield and feel pushed back", "role", "trade"),
            edge("steerer", "role", "end of the leg: hold, then push"),
            edge("pusher", "translate servo", "push"),
            edge("pusher", "rotate servo", "align"),
            edge("steerer", "rotate servo", "heading"),
            edge("steerer", "translate servo", "brake"),
            edge("yield and feel pushed back", "translate servo", "compliant"),
        ],
    },
    CircuitGraph {
        name: "two-m-communicating",
        title: "2M with communication: the pair exchanges what each senses at its contact (footnote 2)",
        report: "section 5.1, footnote 2 ([DJR93, DJR94a])",
        vertices: &[
            ODOMETRY,
            BUMPERS,
            T_ENC,
            R_ENC,
            CLOCK,
            sensor(LinkReceive),
            STATUS,
            compute("advance along the line"),
            compute("turn = right − left"),
            compute("push"),
            compute("translate-left / right"),
            compute("approach"),
            actuator(LinkSend),
            T_SERVO,
            R_SERVO,
        ],
        edges: edges![STATUS_TR;
            edge("odometry", "advance along the line", "pose"),
            edge("advance along the line", "link (send)", "my advance, pushing?"),
            edge("link (receive)", "turn = right − left", "partner's advance, pushing?"),
            edge("advance along the line", "turn = right − left", "my advance"),
            edge("turn = right − left", "push", "'until: change beyond the threshold"),
            edge("motion status", "push", "stalled"),
            edge("push", "translate servo", "push, force-limited"),
            edge("push", "translate-left / right", "ccw: left, cw: right"),
            edge("translate-left / right", "link (send)", "away"),
            edge("translate-left / right", "rotate servo", "±90°, back"),
            edge("translate-left / right", "translate servo", "back off, step"),
            edge("translate-left / right", "approach", "heading held"),
            edge("motion status", "approach", "contact?"),
            edge("approach", "translate servo", "forward until contact"),
        ],
    },
];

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

    /// Writes the graph in Graphviz DOT: sensors as ellipses on the left, computations as boxes,
    /// actuators as double octagons on the right, edges labelled.
    pub fn write_dot(&self, w: &mut impl Write) -> fmt::Result {
        writeln!(w, "digraph \"{}\" {{", escape(self.name))?;
        writeln!(w, "  rankdir=LR;")?;
        writeln!(
            w,
            "  label=\"{} ({})\";",
            Escaped(self.title),
            Escaped(self.report)
        )?;
        writeln!(w, "  labelloc=t;")?;
        for (kind, shape, rank) in [
            (VertexKind::Sensor, "ellipse", "source"),
            (VertexKind::Computation, "box", ""),
            (VertexKind::Actuator, "doubleoctagon", "sink"),
        ] {
            if rank.is_empty() {
                for v in self.vertices.iter().filter(|v| v.kind == kind) {
                    writeln!(w, "  \"{}\" [shape={shape}];", Escaped(v.name))?;
                }
            } else {
                writeln!(w, "  {{ rank={rank};")?;
                for v in self.vertices.iter().filter(|v| v.kind == kind) {
                    writeln!(w, "    \"{}\" [shape={shape}];", Escaped(v.name))?;
                }
                writeln!(w, "  }}")?;
            }
        }
        for e in self.edges {
            writeln!(
                w,
                "  \"{}\" -> \"{}\" [label=\"{}\"];",
                Escaped(e.from),
                Escaped(e.to),
                Escaped(e.label)
            )?;
        }
        writeln!(w, "}}")
    }
}

/// A name as it goes inside DOT's double quotes.
fn escape(s: &str) -> Escaped<'_> {
    Escaped(s)
}

struct Escaped<'a>(&'a str);

impl fmt::Display for Escaped<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for c in self.0.chars() {
            match c {
                '"' | '\\' => {
                    f.write_char('\\')?;
                    f.write_char(c)?;
                }
                _ => f.write_char(c)?,
            }
        }
        Ok(())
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
