//! Scenario files (TOML, the schema of API.md): what a world holds at the start and what counts
//! as success. Values are in the public units (mm, degrees, kg, seconds).
//!
//! A mistake is an error that names the file, the line and column, and the key (`robot[2].mass`),
//! never a silently ignored key, extra array element or clamped value. The ranges (the world's:
//! positions within ±16 m of the origin; rates, masses, sizes, counts, file size) and their
//! checks are [`crate::limits`]'s, shared with the Python package.

use std::fmt;
use std::path::Path;

use serde::Deserialize;

use crate::limits;

mod check;
mod raw;
mod source;

use check::Check;
use source::Source;

/// The robot models a scenario may name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Model {
    /// Synchro-drive disc with a bumper ring and a sonar ring.
    Tommy,
    /// TOMMY's sibling.
    Lily,
    /// Treaded skid-steer with a flat blade of switches.
    Camel,
    /// The small stiff probe of the mechanics tests.
    Pusher,
}

/// The built-in programs a robot may run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Program {
    /// `align` (Figure 8).
    Align,
    /// `push-track` (section 5.2).
    PushTrack,
    /// Protocol 2Mθ (Figures 2, 12).
    TwoMTheta,
    /// ASYNC-ONLINE (section 5.2).
    AsyncOnline,
    /// The Pusher of section 5.3.
    Pusher,
    /// The Steerer of section 5.3 (needs `params.path`).
    Steerer,
    /// Pusher/Steerer with role trading, section 5.3.2 (needs `params.role` and `params.plan`).
    PusherSteerer,
    /// Does nothing.
    Idle,
}

/// A pose in the public units: x mm, y mm, heading degrees.
pub type PoseMm = [f64; 3];

/// One robot.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotEntry {
    /// Unique name.
    pub name: String,
    /// The line of its `name` key, for errors found later (e.g. overlapping bodies).
    pub line: usize,
    /// Model.
    pub model: Model,
    /// Start pose.
    pub pose: PoseMm,
    /// Program.
    pub program: Program,
    /// The Steerer's path, mm; its corners are rounded to 2 m arcs when the program is built
    /// (`mobot_circuits::Path::rounded`), and a corner too sharp for that is an error naming
    /// the point.
    pub path: Option<Vec<[f64; 2]>>,
    /// The legs of a Pusher/Steerer plan (`pusher-steerer`), each a path for the centre of the
    /// robot that steers it, mm, rounded as `path` is.
    pub plan: Option<Vec<Vec<[f64; 2]>>>,
    /// Its program's other parameters (`[robot.params]`), each checked to belong to the program.
    pub params: Params,
}

/// Which way a push-track slides along the face (`slide = "left"` or `"right"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SlideEntry {
    /// Toward the robot's left.
    Left,
    /// Toward its right.
    Right,
}

/// Which role a `pusher-steerer` robot starts in (`role = "pusher"` or `"steerer"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RoleEntry {
    /// Pushes first; steers legs 1, 3, ...
    Pusher,
    /// Steers first: legs 0, 2, ...
    Steerer,
}

/// A program's parameters from `[robot.params]`, in the public units. Every key is optional (the
/// program's defaults fill the rest); a key that the robot's program does not take is an error
/// ([`Program::params`] lists which it takes).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Params {
    /// Pushing speed, mm/s.
    pub vel: Option<f64>,
    /// Pushing acceleration, mm/s².
    pub accel: Option<f64>,
    /// The push's force limit (`'torque`), the robot's torque units.
    pub torque: Option<f64>,
    /// Speed of align's approach onto the face, mm/s.
    pub approach_vel: Option<f64>,
    /// Align's rotation speed, °/s.
    pub rotate_vel: Option<f64>,
    /// Longest approach before align gives up finding a face, mm.
    pub reach: Option<f64>,
    /// After align squares up, push along the new heading this far, mm (align only; 0: none).
    pub push: Option<f64>,
    /// Push-track's angle between the line of pushing and the face normal, degrees.
    pub angle: Option<f64>,
    /// Which way push-track slides along the face.
    pub slide: Option<SlideEntry>,
    /// 2Mθ's step along the face, mm.
    pub step: Option<f64>,
    /// 2Mθ's `approx=?` tolerance, degrees.
    pub tolerance: Option<f64>,
    /// 2Mθ's first push read actively (`TwoMThetaParams::fine`: square to the face by the
    /// bracket sensor, a short push, θ read again at rest).
    pub fine: Option<bool>,
    /// ASYNC-ONLINE's `retrack`: how far the object may turn the heading off the pushing angle
    /// before the push re-aims, degrees (0: the report's push-track, heading held).
    pub retrack: Option<f64>,
    /// The role a `pusher-steerer` robot starts in.
    pub role: Option<RoleEntry>,
}

impl Program {
    /// Its name in a scenario file.
    pub fn name(self) -> &'static str {
        match self {
            Program::Align => "align",
            Program::PushTrack => "push-track",
            Program::TwoMTheta => "two-m-theta",
            Program::AsyncOnline => "async-online",
            Program::Pusher => "pusher",
            Program::Steerer => "steerer",
            Program::PusherSteerer => "pusher-steerer",
            Program::Idle => "idle",
        }
    }

    /// The `[robot.params]` keys it takes.
    pub fn params(self) -> &'static [&'static str] {
        match self {
            Program::Align => &[
                "approach_vel",
                "rotate_vel",
                "reach",
                "push",
                "vel",
                "torque",
            ],
            Program::PushTrack => &[
                "angle",
                "slide",
                "vel",
                "accel",
                "torque",
                "approach_vel",
                "rotate_vel",
            ],
            Program::TwoMTheta => &["vel", "accel", "torque", "step", "tolerance", "fine"],
            Program::Pusher => &["vel", "accel", "torque"],
            Program::Steerer => &["path"],
            Program::PusherSteerer => &["role", "plan"],
            Program::AsyncOnline => &["retrack"],
            Program::Idle => &[],
        }
    }
}

/// An object's shape.
#[derive(Clone, Debug, PartialEq)]
pub enum ShapeEntry {
    /// A box `size = [width, depth]` mm.
    Box {
        /// Width and depth, mm.
        size: [f64; 2],
    },
    /// The couch preset.
    Couch,
    /// The file-cabinet preset.
    FileCabinet,
    /// A polygon, points in the object's frame, mm.
    Polygon {
        /// Its vertices, in order.
        points: Vec<[f64; 2]>,
    },
}

/// One object.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectEntry {
    /// Unique name.
    pub name: String,
    /// The line of its `name` key, for errors found later (e.g. overlapping bodies).
    pub line: usize,
    /// Shape.
    pub shape: ShapeEntry,
    /// Start pose.
    pub pose: PoseMm,
    /// Mass, kg.
    pub mass: f64,
    /// Object-floor friction coefficient (the world's `floor_friction` when not given).
    pub friction: f64,
    /// Object-robot friction coefficient.
    pub surface_friction: f64,
    /// Centre of friction offset from the shape's centroid, mm.
    pub cof: [f64; 2],
}

/// A fixed wall.
#[derive(Clone, Debug, PartialEq)]
pub struct WallEntry {
    /// Unique name.
    pub name: String,
    /// The line of its `name` key, for errors found later (e.g. overlapping bodies).
    pub line: usize,
    /// One end, mm.
    pub start: [f64; 2],
    /// The other end, mm.
    pub end: [f64; 2],
    /// Thickness, mm.
    pub thickness: f64,
}

/// What success means; every condition given must hold.
#[derive(Clone, Debug, PartialEq)]
pub struct Goal {
    /// The object the conditions are about.
    pub object: Option<String>,
    /// It turned at least this many degrees (either way).
    pub turned: Option<f64>,
    /// It reached `[x, y]` within `tolerance` mm.
    pub reach: Option<[f64; 3]>,
    /// It followed `path` within `tolerance_mm`.
    pub follow: Option<Follow>,
    /// Simulated seconds allowed.
    pub timeout: f64,
}

/// A path to follow.
#[derive(Clone, Debug, PartialEq)]
pub struct Follow {
    /// The path, mm.
    pub path: Vec<[f64; 2]>,
    /// Largest allowed cross-track error, mm.
    pub tolerance_mm: f64,
}

/// The `[world]` table.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldEntry {
    /// Physics rate, Hz.
    pub physics_hz: f64,
    /// Control rate, Hz; divides the physics rate.
    pub control_hz: f64,
    /// Default floor friction.
    pub floor_friction: f64,
}

impl Default for WorldEntry {
    fn default() -> Self {
        WorldEntry {
            physics_hz: 1000.0,
            control_hz: 100.0,
            floor_friction: 0.5,
        }
    }
}

/// A whole scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The file it was read from (or the name given to [`parse`]).
    pub file: String,
    /// Name.
    pub name: String,
    /// What it shows.
    pub description: String,
    /// Seed of every random stream.
    pub seed: u64,
    /// World settings.
    pub world: WorldEntry,
    /// Robots, in file order.
    pub robots: Vec<RobotEntry>,
    /// Objects, in file order.
    pub objects: Vec<ObjectEntry>,
    /// Walls, in file order.
    pub walls: Vec<WallEntry>,
    /// The goal, if any.
    pub goal: Option<Goal>,
}

/// A mistake in a scenario file: where it is and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    /// The file (or the name the text was given under).
    pub file: String,
    /// 1-based line; 0 when the file could not be read at all.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// The key, as a path (`object[1].mass`); empty when there is none.
    pub key: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (self.line, self.key.is_empty()) {
            (0, _) => write!(f, "{}: {}", self.file, self.message),
            (_, true) => write!(
                f,
                "{}:{}:{}: {}",
                self.file, self.line, self.column, self.message
            ),
            (_, false) => {
                write!(
                    f,
                    "{}:{}:{}: `{}`: {}",
                    self.file, self.line, self.column, self.key, self.message
                )
            }
        }
    }
}

impl std::error::Error for ScenarioError {}

/// Reads and checks the scenario file at `path`.
pub fn load(path: &Path) -> Result<Scenario, ScenarioError> {
    parse(&path.display().to_string(), &read(path)?)
}

/// The text of the scenario file at `path`; a file larger than [`limits::MAX_FILE_BYTES`] is
/// refused after reading no more than that.
pub fn read(path: &Path) -> Result<String, ScenarioError> {
    use std::io::Read;
    let whole = |message: String| ScenarioError {
        file: path.display().to_string(),
        line: 0,
        column: 0,
        key: String::new(),
        message,
    };
    let cannot = |e: std::io::Error| whole(format!("cannot read the scenario file: {e}"));
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .map_err(cannot)?
        .take(limits::MAX_FILE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(cannot)?;
    limits::file_size(bytes.len()).map_err(whole)?;
    String::from_utf8(bytes)
        .map_err(|e| cannot(std::io::Error::new(std::io::ErrorKind::InvalidData, e)))
}

/// Parses and checks scenario `text`; `file` names it in errors.
pub fn parse(file: &str, text: &str) -> Result<Scenario, ScenarioError> {
    if let Err(message) = limits::file_size(text.len()) {
        return Err(ScenarioError {
            file: file.to_string(),
            line: 0,
            column: 0,
            key: String::new(),
            message,
        });
    }
    let raw: raw::Scenario = toml::from_str(text).map_err(|e| {
        let span = e.span().unwrap_or(0..0);
        Source { file, text }.error(span, e.message().trim_end())
    })?;
    Check {
        src: Source { file, text },
        newlines: text.match_indices('\n').map(|(i, _)| i).collect(),
    }
    .scenario(raw)
}
