//! Scenario files (TOML, the schema of API.md): what a world holds at the start and what counts
//! as success. Values are in the public units (mm, degrees, kg, seconds).
//!
//! A mistake is an error that names the file, the line and column, and the key (`robot[2].mass`),
//! never a silently ignored key, extra array element or clamped value. The ranges (the world's:
//! positions within ±16 m of the origin; rates, masses, sizes, counts, file size) and their
//! checks are [`crate::limits`]'s, shared with the Python package.

use std::collections::HashSet;
use std::fmt;
use std::ops::Range;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use crate::limits::{self, Exact, SIZE};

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

/// The file being read, to turn byte spans into lines, columns and keys.
#[derive(Clone, Copy)]
struct Source<'a> {
    file: &'a str,
    text: &'a str,
}

impl Source<'_> {
    fn error(&self, span: Range<usize>, message: impl Into<String>) -> ScenarioError {
        let at = span.start.min(self.text.len());
        let before = &self.text[..at];
        let line = before.matches('\n').count() + 1;
        let column = before.rfind('\n').map_or(at, |nl| at - nl - 1) + 1;
        ScenarioError {
            file: self.file.to_string(),
            line,
            column,
            key: key_path_at(self.text, at),
            message: message.into(),
        }
    }
}

/// The dotted key at byte `at`: the table header in force there (with the index of an array of
/// tables, `robot[1]`) and the key on that line, if the line is `key = value`.
fn key_path_at(text: &str, at: usize) -> String {
    let mut header = String::new();
    let mut counts: Vec<(String, usize)> = Vec::new();
    let mut key = String::new();
    let mut offset = 0;
    // Brackets still open from earlier lines: inside a multi-line array no line is a header.
    let mut depth: i32 = 0;
    for line in text.split_inclusive('\n') {
        let end = offset + line.len();
        let t = line.trim();
        let in_value = depth > 0;
        depth += bracket_balance(line);
        if in_value {
            // A continuation line of a value: keep the key of the line that opened it.
        } else if let Some(name) = t.strip_prefix("[[").and_then(|r| r.split("]]").next()) {
            let name = name.trim().to_string();
            let n = match counts.iter_mut().find(|(k, _)| *k == name) {
                Some((_, n)) => {
                    *n += 1;
                    *n
                }
                None => {
                    counts.push((name.clone(), 0));
                    0
                }
            };
            header = format!("{name}[{n}]");
        } else if let Some(name) = t.strip_prefix('[').and_then(|r| r.split(']').next()) {
            // A sub-table of the last array element (`[robot.params]`) keeps the element's index.
            let name = name.trim();
            header = match name.split_once('.') {
                Some((parent, child)) => match counts.iter().find(|(k, _)| k == parent) {
                    Some((_, n)) => format!("{parent}[{n}].{child}"),
                    None => name.to_string(),
                },
                None => name.to_string(),
            };
        }
        if !in_value && !t.starts_with('[') {
            if let Some((k, _)) = t.split_once('=') {
                key = k.trim().trim_matches('"').to_string();
            }
        } else if !in_value {
            key.clear();
        }
        if at < end || end == text.len() {
            break;
        }
        offset = end;
    }
    match (header.is_empty(), key.is_empty()) {
        (true, _) => key,
        (false, true) => header,
        (false, false) => format!("{header}.{key}"),
    }
}

/// `[` minus `]` on `line` outside strings and comments (table headers balance to zero).
fn bracket_balance(line: &str) -> i32 {
    let (mut n, mut in_string) = (0, false);
    for c in line.chars() {
        match c {
            '"' => in_string = !in_string,
            '#' if !in_string => break,
            '[' if !in_string => n += 1,
            ']' if !in_string => n -= 1,
            _ => {}
        }
    }
    n
}

/// The file as serde reads it: every key known, spans kept for the values that get checked.
mod raw {
    use super::{Model, Program, RoleEntry, SlideEntry, Spanned};
    use crate::limits::Exact;
    use serde::Deserialize;

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct Scenario {
        pub name: Spanned<String>,
        #[serde(default)]
        pub description: String,
        #[serde(default)]
        pub seed: Option<Spanned<i64>>,
        #[serde(default)]
        pub world: Option<World>,
        #[serde(default)]
        pub robot: Vec<Robot>,
        #[serde(default)]
        pub object: Vec<Object>,
        #[serde(default)]
        pub wall: Vec<Wall>,
        #[serde(default)]
        pub goal: Option<Spanned<Goal>>,
    }

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct World {
        pub physics_hz: Option<Spanned<f64>>,
        pub control_hz: Option<Spanned<f64>>,
        pub floor_friction: Option<Spanned<f64>>,
    }

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct Robot {
        pub name: Spanned<String>,
        pub model: Model,
        pub pose: Spanned<Exact<3>>,
        #[serde(default = "idle")]
        pub program: Spanned<Program>,
        #[serde(default)]
        pub params: Option<Spanned<Params>>,
    }

    fn idle() -> Spanned<Program> {
        Spanned::new(0..0, Program::Idle)
    }

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct Params {
        pub path: Option<Spanned<Vec<Exact<2>>>>,
        pub vel: Option<Spanned<f64>>,
        pub accel: Option<Spanned<f64>>,
        pub torque: Option<Spanned<f64>>,
        pub approach_vel: Option<Spanned<f64>>,
        pub rotate_vel: Option<Spanned<f64>>,
        pub reach: Option<Spanned<f64>>,
        pub push: Option<Spanned<f64>>,
        pub angle: Option<Spanned<f64>>,
        pub slide: Option<Spanned<SlideEntry>>,
        pub step: Option<Spanned<f64>>,
        pub tolerance: Option<Spanned<f64>>,
        pub fine: Option<Spanned<bool>>,
        pub retrack: Option<Spanned<f64>>,
        pub role: Option<Spanned<RoleEntry>>,
        pub plan: Option<Spanned<Vec<Vec<Exact<2>>>>>,
    }

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct Object {
        pub name: Spanned<String>,
        pub shape: Spanned<String>,
        pub size: Option<Spanned<Exact<2>>>,
        pub points: Option<Spanned<Vec<Exact<2>>>>,
        pub pose: Spanned<Exact<3>>,
        pub mass: Spanned<f64>,
        pub friction: Option<Spanned<f64>>,
        pub surface_friction: Option<Spanned<f64>>,
        pub cof: Option<Spanned<Exact<2>>>,
    }

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct Wall {
        pub name: Spanned<String>,
        pub start: Spanned<Exact<2>>,
        pub end: Spanned<Exact<2>>,
        pub thickness: Option<Spanned<f64>>,
    }

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct Goal {
        pub object: Option<Spanned<String>>,
        pub turned: Option<Spanned<f64>>,
        pub reach: Option<Spanned<Exact<3>>>,
        pub follow: Option<Spanned<Follow>>,
        pub timeout: Option<Spanned<f64>>,
    }

    #[derive(Deserialize)]
    #[serde(deny_unknown_fields)]
    pub struct Follow {
        pub path: Spanned<Vec<Exact<2>>>,
        pub tolerance_mm: Spanned<f64>,
    }
}

/// The checks beyond types: finite and positive numbers, unique names, shapes with the keys they
/// need, goals that name an object of the file.
struct Check<'a> {
    src: Source<'a>,
    /// Byte offsets of the text's line ends.
    newlines: Vec<usize>,
}

/// Program speeds, mm/s: TOMMY's drive tops out well below 2 m/s.
const MAX_SPEED: f64 = 2000.0;
/// Program accelerations, mm/s².
const MAX_ACCEL: f64 = 10_000.0;
/// Program force limits (`'torque`), in the robot's torque units (its default is 180).
const MAX_TORQUE: f64 = 1000.0;
/// Program turning speeds, °/s.
const MAX_TURN_RATE: f64 = 720.0;

/// The message for a parameter the program does not take.
fn not_taken(key: &str, program: Program) -> String {
    match program.params() {
        [] => format!(
            "`{key}` is not a parameter of {}: it takes none",
            program.name()
        ),
        takes => format!(
            "`{key}` is not a parameter of {} (it takes: {})",
            program.name(),
            takes.join(", ")
        ),
    }
}

/// Default object-robot friction when a file gives none.
const DEFAULT_SURFACE_FRICTION: f64 = 0.3;
/// Default wall thickness, mm.
const DEFAULT_WALL_THICKNESS: f64 = 100.0;
/// Default goal timeout, simulated seconds.
const DEFAULT_TIMEOUT: f64 = 600.0;

impl Check<'_> {
    /// The 1-based line of `v` (by binary search: a file of many bodies asks once per body).
    fn line<T>(&self, v: &Spanned<T>) -> usize {
        self.newlines.partition_point(|&n| n < v.span().start) + 1
    }

    fn fail<T>(&self, span: Range<usize>, message: impl Into<String>) -> Result<T, ScenarioError> {
        Err(self.src.error(span, message))
    }

    fn finite(&self, v: &Spanned<f64>) -> Result<f64, ScenarioError> {
        let x = *v.get_ref();
        if x.is_finite() {
            Ok(x)
        } else {
            self.fail(v.span(), format!("must be a finite number, got {x}"))
        }
    }

    fn positive(&self, v: &Spanned<f64>) -> Result<f64, ScenarioError> {
        let x = self.finite(v)?;
        if x > 0.0 {
            Ok(x)
        } else {
            self.fail(v.span(), format!("must be positive, got {x}"))
        }
    }

    /// A value in `range`.
    fn within(&self, v: &Spanned<f64>, range: limits::Range) -> Result<f64, ScenarioError> {
        self.checked(v, |x| range.check(*x))
    }

    /// `v` checked by `check` (a function of [`limits`]), the error at `v`.
    fn checked<T, U>(
        &self,
        v: &Spanned<T>,
        check: impl FnOnce(&T) -> Result<U, String>,
    ) -> Result<U, ScenarioError> {
        check(v.get_ref()).or_else(|m| self.fail(v.span(), m))
    }

    /// A path of at least `least` points, each in the world's range.
    fn path(
        &self,
        v: &Spanned<Vec<Exact<2>>>,
        least: usize,
    ) -> Result<Vec<[f64; 2]>, ScenarioError> {
        let p = limits::points(v.get_ref());
        self.checked(v, |_| limits::path(&p, least))?;
        Ok(p)
    }

    fn name(
        &self,
        v: &Spanned<String>,
        seen: &mut HashSet<String>,
    ) -> Result<String, ScenarioError> {
        let n = v.get_ref().trim();
        if n.is_empty() {
            return self.fail(v.span(), "must not be empty");
        }
        if !seen.insert(n.to_string()) {
            return self.fail(v.span(), format!("the name `{n}` is used twice"));
        }
        Ok(n.to_string())
    }

    fn scenario(&self, raw: raw::Scenario) -> Result<Scenario, ScenarioError> {
        let name = raw.name.get_ref().trim().to_string();
        if name.is_empty() {
            return self.fail(raw.name.span(), "must not be empty");
        }
        let seed = match &raw.seed {
            None => 0,
            Some(s) if *s.get_ref() >= 0 => *s.get_ref() as u64,
            Some(s) => {
                return self.fail(
                    s.span(),
                    format!("must be zero or more, got {}", s.get_ref()),
                );
            }
        };
        let world = self.world(raw.world)?;
        let bodies = raw.robot.iter().map(|r| &r.name);
        let bodies = bodies.chain(raw.object.iter().map(|o| &o.name));
        if let Some((n, name)) = bodies
            .chain(raw.wall.iter().map(|w| &w.name))
            .enumerate()
            .nth(limits::MAX_BODIES)
        {
            let count = raw.robot.len() + raw.object.len() + raw.wall.len();
            self.checked(name, |_| limits::body_count(count.max(n + 1)))?;
        }
        let mut names = HashSet::new();
        let robots = raw
            .robot
            .iter()
            .map(|r| self.robot(r, &mut names))
            .collect::<Result<Vec<_>, _>>()?;
        let objects = raw
            .object
            .iter()
            .map(|o| self.object(o, world.floor_friction, &mut names))
            .collect::<Result<Vec<_>, _>>()?;
        let walls = raw
            .wall
            .iter()
            .map(|w| self.wall(w, &mut names))
            .collect::<Result<Vec<_>, _>>()?;
        let goal = match &raw.goal {
            Some(g) => Some(self.goal(g, &objects)?),
            None => None,
        };
        Ok(Scenario {
            file: self.src.file.to_string(),
            name,
            description: raw.description,
            seed,
            world,
            robots,
            objects,
            walls,
            goal,
        })
    }

    fn world(&self, raw: Option<raw::World>) -> Result<WorldEntry, ScenarioError> {
        let mut w = WorldEntry::default();
        let Some(raw) = raw else { return Ok(w) };
        if let Some(v) = &raw.physics_hz {
            w.physics_hz = self.finite(v)?;
        }
        if let Some(v) = &raw.control_hz {
            w.control_hz = self.finite(v)?;
        }
        if let Some(v) = &raw.floor_friction {
            w.floor_friction = self.within(v, limits::FRICTION)?;
        }
        if let Err((what, message)) = limits::rates(w.physics_hz, w.control_hz) {
            let span = match what {
                "physics_hz" => raw.physics_hz.as_ref(),
                _ => raw.control_hz.as_ref().or(raw.physics_hz.as_ref()),
            };
            return self.fail(span.map_or(0..0, Spanned::span), message);
        }
        Ok(w)
    }

    fn robot(
        &self,
        r: &raw::Robot,
        names: &mut HashSet<String>,
    ) -> Result<RobotEntry, ScenarioError> {
        let name = self.name(&r.name, names)?;
        let pose = self.checked(&r.pose, |p| limits::pose(p.0))?;
        let program = *r.program.get_ref();
        let path = match (&r.params, program) {
            (Some(p), Program::Steerer) => match &p.get_ref().path {
                Some(path) => Some(self.path(path, 2)?),
                None => return self.fail(p.span(), "the steerer needs `path = [[x, y], ...]`"),
            },
            (None, Program::Steerer) => {
                return self.fail(
                    r.program.span(),
                    "the steerer needs `[robot.params]` with `path = [[x, y], ...]`",
                );
            }
            (Some(p), _) if p.get_ref().path.is_some() => {
                return self.fail(p.span(), "`path` is a parameter of the steerer only");
            }
            _ => None,
        };
        let plan = match (&r.params, program) {
            (Some(p), Program::PusherSteerer) => {
                let raw = p.get_ref();
                let (Some(plan), Some(_)) = (&raw.plan, &raw.role) else {
                    return self.fail(
                        p.span(),
                        "pusher-steerer needs `role = \"pusher\"` or `\"steerer\"` and \
                         `plan = [[[x, y], ...], ...]` (one path per leg)",
                    );
                };
                let legs = plan.get_ref();
                if legs.is_empty() {
                    return self.fail(plan.span(), "the plan needs at least one leg");
                }
                let mut out = Vec::new();
                for leg in legs {
                    let leg = Spanned::new(plan.span(), leg.clone());
                    out.push(self.path(&leg, 2)?);
                }
                Some(out)
            }
            (None, Program::PusherSteerer) => {
                return self.fail(
                    r.program.span(),
                    "pusher-steerer needs `[robot.params]` with `role` and `plan`",
                );
            }
            (Some(p), _) if p.get_ref().plan.is_some() => {
                return self.fail(p.span(), "`plan` is a parameter of pusher-steerer only");
            }
            _ => None,
        };
        let params = match &r.params {
            Some(p) => self.params(p.get_ref(), program)?,
            None => Params::default(),
        };
        Ok(RobotEntry {
            name,
            line: self.line(&r.name),
            model: r.model,
            pose,
            program,
            path,
            plan,
            params,
        })
    }

    /// The numeric and named parameters of `[robot.params]`: each must be one `program` takes,
    /// and within its range. (`path` is checked by the caller.)
    fn params(&self, p: &raw::Params, program: Program) -> Result<Params, ScenarioError> {
        let takes = program.params();
        let num = |key: &str, v: &Option<Spanned<f64>>, lo: f64, hi: f64, what| match v {
            None => Ok(None),
            Some(v) if !takes.contains(&key) => self.fail(v.span(), not_taken(key, program)),
            Some(v) => self.within(v, limits::Range { lo, hi, what }).map(Some),
        };
        let slide = match &p.slide {
            Some(s) if !takes.contains(&"slide") => {
                return self.fail(s.span(), not_taken("slide", program));
            }
            s => s.as_ref().map(|s| *s.get_ref()),
        };
        let fine = match &p.fine {
            Some(f) if !takes.contains(&"fine") => {
                return self.fail(f.span(), not_taken("fine", program));
            }
            f => f.as_ref().map(|f| *f.get_ref()),
        };
        let role = match &p.role {
            Some(r) if !takes.contains(&"role") => {
                return self.fail(r.span(), not_taken("role", program));
            }
            r => r.as_ref().map(|r| *r.get_ref()),
        };
        Ok(Params {
            vel: num("vel", &p.vel, 1.0, MAX_SPEED, "mm/s")?,
            accel: num("accel", &p.accel, 1.0, MAX_ACCEL, "mm/s²")?,
            torque: num(
                "torque",
                &p.torque,
                1.0,
                MAX_TORQUE,
                "the robot's torque units",
            )?,
            approach_vel: num("approach_vel", &p.approach_vel, 1.0, MAX_SPEED, "mm/s")?,
            rotate_vel: num("rotate_vel", &p.rotate_vel, 0.1, MAX_TURN_RATE, "°/s")?,
            reach: num("reach", &p.reach, 1.0, SIZE.hi, "millimetres")?,
            push: num("push", &p.push, 0.0, SIZE.hi, "millimetres")?,
            angle: num("angle", &p.angle, 0.0, 89.0, "degrees off the face normal")?,
            slide,
            step: num("step", &p.step, 1.0, SIZE.hi, "millimetres")?,
            tolerance: num("tolerance", &p.tolerance, 0.1, 90.0, "degrees")?,
            fine,
            retrack: num("retrack", &p.retrack, 0.0, 80.0, "degrees")?,
            role,
        })
    }

    fn object(
        &self,
        o: &raw::Object,
        floor_friction: f64,
        names: &mut HashSet<String>,
    ) -> Result<ObjectEntry, ScenarioError> {
        let name = self.name(&o.name, names)?;
        let shape = match o.shape.get_ref().as_str() {
            "box" => match &o.size {
                Some(size) => {
                    let s = self.checked(size, |s| limits::box_size(s.0))?;
                    ShapeEntry::Box { size: s }
                }
                None => return self.fail(o.shape.span(), "a box needs `size = [width, depth]`"),
            },
            "couch" => ShapeEntry::Couch,
            "file-cabinet" => ShapeEntry::FileCabinet,
            "polygon" => match &o.points {
                Some(points) => {
                    let p = limits::points(points.get_ref());
                    self.checked(points, |_| limits::polygon(&p))?;
                    if polygon_area(&p).abs() < 1.0 {
                        return self
                            .fail(points.span(), "the polygon has no area (points on a line?)");
                    }
                    ShapeEntry::Polygon { points: p }
                }
                None => {
                    return self.fail(o.shape.span(), "a polygon needs `points = [[x, y], ...]`");
                }
            },
            other => {
                return self.fail(
                    o.shape.span(),
                    format!(
                        "unknown shape `{other}`, expected one of box, couch, file-cabinet, polygon"
                    ),
                );
            }
        };
        if let (Some(size), false) = (&o.size, matches!(shape, ShapeEntry::Box { .. })) {
            return self.fail(size.span(), "`size` is for boxes only");
        }
        if let (Some(points), false) = (&o.points, matches!(shape, ShapeEntry::Polygon { .. })) {
            return self.fail(points.span(), "`points` is for polygons only");
        }
        Ok(ObjectEntry {
            name,
            line: self.line(&o.name),
            shape,
            pose: self.checked(&o.pose, |p| limits::pose(p.0))?,
            mass: self.within(&o.mass, limits::MASS)?,
            friction: match &o.friction {
                Some(f) => self.within(f, limits::FRICTION)?,
                None => floor_friction,
            },
            surface_friction: match &o.surface_friction {
                Some(f) => self.within(f, limits::FRICTION)?,
                None => DEFAULT_SURFACE_FRICTION,
            },
            cof: match &o.cof {
                Some(c) => self.checked(c, |c| limits::offset(c.0))?,
                None => [0.0, 0.0],
            },
        })
    }

    fn wall(&self, w: &raw::Wall, names: &mut HashSet<String>) -> Result<WallEntry, ScenarioError> {
        let name = self.name(&w.name, names)?;
        let start = self.checked(&w.start, |p| limits::position(p.0))?;
        let end = self.checked(&w.end, |p| limits::position(p.0))?;
        self.checked(&w.end, |_| limits::wall_ends(start, end))?;
        let thickness = match &w.thickness {
            Some(t) => self.within(t, limits::SIZE)?,
            None => DEFAULT_WALL_THICKNESS,
        };
        Ok(WallEntry {
            name,
            line: self.line(&w.name),
            start,
            end,
            thickness,
        })
    }

    fn goal(&self, g: &Spanned<raw::Goal>, objects: &[ObjectEntry]) -> Result<Goal, ScenarioError> {
        let raw = g.get_ref();
        let object = match &raw.object {
            Some(o) if objects.iter().any(|x| &x.name == o.get_ref()) => Some(o.get_ref().clone()),
            Some(o) => return self.fail(o.span(), format!("no object is named `{}`", o.get_ref())),
            None => None,
        };
        let needs_object = raw.turned.is_some() || raw.reach.is_some() || raw.follow.is_some();
        if !needs_object {
            return self.fail(
                g.span(),
                "a goal needs at least one of `turned`, `reach` or `follow`",
            );
        }
        if object.is_none() {
            return self.fail(
                g.span(),
                "the goal needs `object = \"name\"`: which object must turn, reach or follow",
            );
        }
        let reach = match &raw.reach {
            Some(r) => {
                let v = self.checked(r, |r| limits::position([r.0[0], r.0[1]]).map(|_| r.0))?;
                if !(v[2].is_finite() && v[2] > 0.0) {
                    return self.fail(
                        r.span(),
                        format!(
                            "the tolerance (third value) must be a finite number above 0, got {}",
                            v[2]
                        ),
                    );
                }
                Some(v)
            }
            None => None,
        };
        let follow = match &raw.follow {
            Some(f) => {
                let f = f.get_ref();
                Some(Follow {
                    path: self.path(&f.path, 2)?,
                    tolerance_mm: self.positive(&f.tolerance_mm)?,
                })
            }
            None => None,
        };
        Ok(Goal {
            object,
            turned: match &raw.turned {
                Some(t) => Some(self.positive(t)?),
                None => None,
            },
            reach,
            follow,
            timeout: match &raw.timeout {
                Some(t) => self.within(t, limits::TIMEOUT)?,
                None => DEFAULT_TIMEOUT,
            },
        })
    }
}

/// Signed area (shoelace), mm².
fn polygon_area(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1])
        .sum::<f64>()
        / 2.0
}
