//! A run of a scenario: the file (or a built-in) loaded with an optional seed override, every
//! robot's program spawned, the world stepped tick by tick, and the `[goal]` checked after each
//! tick. A run stops when the goal is met (`until`), when it can no longer be met (`strayed`: the
//! object left a `follow` corridor), when its time is up (`timeout`), when every program has
//! ended (`finished`), or when the caller's per-tick hook asks it to (`interrupted`). The
//! [`Summary`] holds everything `mobot run` reports.
//!
//! The goal's conditions, all of which must hold (API.md, "Scenario files"):
//!
//! - `turned = D`: the object's cumulative rotation is at least D degrees, either way;
//! - `reach = [x, y, tol]`: its reference point is within `tol` mm of (x, y);
//! - `follow = { path, tolerance_mm }`: its reference point has stayed within `tolerance_mm` of
//!   the path (a polyline) at every tick since the start, and is now within `tolerance_mm` of the
//!   path's last point.

use std::collections::BTreeMap;
use std::fmt;
use std::ops::ControlFlow;
use std::path::Path;
use std::time::{Duration, Instant};

use mobot_core::cache::BusStats;
use mobot_core::events::Event;

use crate::builtin;
use crate::error::SimError;
use crate::load;
use crate::programs;
use crate::runner::{RobotId, Runner};
use crate::scenario::{self, Follow, Scenario, ScenarioError};
use crate::world::{BodyId, Pose};

/// The time a scenario's file allows a run: its goal's timeout, or [`DEFAULT_TIMEOUT`].
fn own_timeout(scenario: &Scenario) -> f64 {
    scenario
        .goal
        .as_ref()
        .map_or(DEFAULT_TIMEOUT, |g| g.timeout)
}

/// The timeout of a scenario without a goal, simulated seconds.
pub const DEFAULT_TIMEOUT: f64 = 600.0;

/// Why a run stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Reason {
    /// The goal was met.
    Until,
    /// The goal can no longer be met: the object left the `follow` corridor.
    Strayed,
    /// The time allowed ran out.
    Timeout,
    /// Every program ended (or there were none).
    Finished,
    /// The per-tick hook stopped the run (e.g. Ctrl-C).
    Interrupted,
}

impl Reason {
    /// Its name in summaries: `until`, `strayed`, `timeout`, `finished`, `interrupted`.
    pub fn name(self) -> &'static str {
        match self {
            Reason::Until => "until",
            Reason::Strayed => "strayed",
            Reason::Timeout => "timeout",
            Reason::Finished => "finished",
            Reason::Interrupted => "interrupted",
        }
    }
}

impl fmt::Display for Reason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// How far the goal's conditions are, now. Distances mm, angles degrees.
#[derive(Clone, Debug, PartialEq)]
pub struct GoalStatus {
    /// The object the goal is about.
    pub object: String,
    /// `turned`: (how far it has turned, either way; how far it must).
    pub turned: Option<(f64, f64)>,
    /// `reach`: (its distance from the target; the tolerance).
    pub reach: Option<(f64, f64)>,
    /// `follow`: how it is following the path.
    pub follow: Option<FollowStatus>,
}

/// How an object is following a `follow` path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FollowStatus {
    /// Its distance from the path now, mm.
    pub cross_track: f64,
    /// The largest distance from the path so far, mm.
    pub worst: f64,
    /// Its distance from the path's last point, mm.
    pub to_end: f64,
    /// The tolerance, mm.
    pub tolerance: f64,
}

impl FollowStatus {
    /// Whether it has strayed out of the corridor at some tick.
    pub fn strayed(&self) -> bool {
        self.worst > self.tolerance
    }
}

impl GoalStatus {
    /// Whether every condition holds.
    pub fn met(&self) -> bool {
        self.turned.is_none_or(|(t, need)| t >= need)
            && self.reach.is_none_or(|(d, tol)| d <= tol)
            && self
                .follow
                .is_none_or(|f| !f.strayed() && f.to_end <= f.tolerance)
    }

    /// Whether it can no longer be met.
    pub fn lost(&self) -> bool {
        self.follow.is_some_and(|f| f.strayed())
    }
}

/// An object at the end of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct ObjectSummary {
    /// Its name.
    pub name: String,
    /// Its pose (x mm, y mm, heading degrees in (-180, 180]).
    pub pose: [f64; 3],
    /// Cumulative signed rotation since the start, degrees.
    pub turned: f64,
    /// Straight-line distance from its start position, mm.
    pub distance: f64,
}

/// A robot at the end of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct RobotSummary {
    /// Its name.
    pub name: String,
    /// Its pose (x mm, y mm, heading degrees).
    pub pose: [f64; 3],
    /// Impediments its stall detector raised.
    pub impediments: u64,
    /// Its bus traffic and what the write-through cache saved.
    pub bus: BusStats,
}

/// Everything a run reports.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    /// The scenario's name.
    pub scenario: String,
    /// The seed the run used.
    pub seed: u64,
    /// Whether the goal was met (true for a scenario without a goal that was not interrupted).
    pub success: bool,
    /// Why it stopped.
    pub reason: Reason,
    /// Simulated time, seconds.
    pub sim_time_s: f64,
    /// Wall-clock time spent stepping, seconds.
    pub wall_time_s: f64,
    /// Simulated seconds per wall-clock second.
    pub realtime_factor: f64,
    /// Control ticks run.
    pub ticks: u64,
    /// Objects, in file order.
    pub objects: Vec<ObjectSummary>,
    /// Robots, in file order.
    pub robots: Vec<RobotSummary>,
    /// Events by kind ([`Event::name`]), in name order; `impediment`, `contact_break` and
    /// `collision` are always there.
    pub events: Vec<(&'static str, u64)>,
    /// The goal's conditions at the end, if the scenario has a goal.
    pub goal: Option<GoalStatus>,
}

/// Where a session's scenario comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Source {
    /// The name errors give it: the file's path, or `builtin:NAME`.
    pub file: String,
    /// The scenario file's text.
    pub text: String,
}

impl Source {
    /// The built-in scenario `name`, or an error listing the names there are.
    pub fn builtin(name: &str) -> Result<Source, ScenarioError> {
        match builtin::builtin(name) {
            Some(b) => Ok(Source {
                file: format!("builtin:{}", b.name),
                text: b.toml.to_string(),
            }),
            None => Err(whole_file(
                name,
                format!(
                    "no built-in scenario is named `{name}` (built-ins: {})",
                    builtin::names()
                ),
            )),
        }
    }

    /// The scenario file at `path`.
    pub fn file(path: &Path) -> Result<Source, ScenarioError> {
        let file = path.display().to_string();
        let text = scenario::read(path)?;
        Ok(Source { file, text })
    }

    /// `spec` as `mobot run` takes it: a built-in's name, or else a file's path.
    pub fn open(spec: &str) -> Result<Source, ScenarioError> {
        if builtin::builtin(spec).is_some() {
            return Source::builtin(spec);
        }
        let path = Path::new(spec);
        let looks_like_a_file = spec.ends_with(".toml") || spec.contains(['/', '\\']);
        if !path.exists() && !looks_like_a_file {
            return Err(whole_file(
                spec,
                format!(
                    "no built-in scenario or file is named `{spec}` (built-ins: {})",
                    builtin::names()
                ),
            ));
        }
        Source::file(path)
    }
}

fn whole_file(file: &str, message: String) -> ScenarioError {
    ScenarioError {
        file: file.to_string(),
        line: 0,
        column: 0,
        key: String::new(),
        message,
    }
}

/// The goal, resolved against the world.
#[derive(Clone, Debug)]
struct GoalCheck {
    object: String,
    body: BodyId,
    turned: Option<f64>,
    /// Target and tolerance, metres.
    reach: Option<([f64; 2], f64)>,
    /// Path and tolerance, metres.
    follow: Option<(Vec<[f64; 2]>, f64)>,
    /// Largest distance from the follow path so far, metres.
    worst: f64,
}

/// A scenario being run.
pub struct Session {
    scenario: Scenario,
    source: Source,
    seed: u64,
    runner: Runner,
    objects: Vec<(String, BodyId, Pose)>,
    goal: Option<GoalCheck>,
    timeout: f64,
    /// How far into the runner's log the counts below have read.
    seen: usize,
    events: BTreeMap<&'static str, u64>,
    impediments: Vec<u64>,
    wall: Duration,
    stopped: Option<Reason>,
}

impl Session {
    /// `spec` (a built-in's name or a file's path, see [`Source::open`]), seeded with `seed`
    /// (the file's when `None`).
    pub fn open(spec: &str, seed: Option<u64>) -> Result<Session, ScenarioError> {
        Session::new(Source::open(spec)?, seed)
    }

    /// The built-in scenario `name`.
    pub fn builtin(name: &str, seed: Option<u64>) -> Result<Session, ScenarioError> {
        Session::new(Source::builtin(name)?, seed)
    }

    /// The scenario file at `path`.
    pub fn file(path: &Path, seed: Option<u64>) -> Result<Session, ScenarioError> {
        Session::new(Source::file(path)?, seed)
    }

    /// A scenario from its text; errors name it `file`.
    pub fn from_text(file: &str, text: &str, seed: Option<u64>) -> Result<Session, ScenarioError> {
        Session::new(
            Source {
                file: file.to_string(),
                text: text.to_string(),
            },
            seed,
        )
    }

    /// Parses, loads and spawns `source`'s scenario.
    pub fn new(source: Source, seed: Option<u64>) -> Result<Session, ScenarioError> {
        let scenario = scenario::parse(&source.file, &source.text)?;
        let seed = seed.unwrap_or(scenario.seed);
        let loaded = load::load(&scenario, Some(seed))?;
        let at = |line: usize, key: String, message: String| ScenarioError {
            file: scenario.file.clone(),
            line,
            column: 1,
            key,
            message,
        };
        let mut runner =
            Runner::from_loaded(loaded).map_err(|e| at(1, "world".into(), e.to_string()))?;
        for (i, entry) in scenario.robots.iter().enumerate() {
            programs::spawn(
                &mut runner,
                RobotId(i),
                entry,
                programs::robot_seed(seed, i),
            )
            .map_err(|e| {
                let key = match e {
                    programs::ProgramError::Path(_) if entry.plan.is_some() => "params.plan",
                    programs::ProgramError::Path(_) => "params.path",
                    programs::ProgramError::Sim(_) => "program",
                };
                at(entry.line, format!("robot[{i}].{key}"), e.to_string())
            })?;
        }
        let world = runner.world();
        let mut objects = Vec::new();
        for o in &scenario.objects {
            let body = world
                .find(&o.name)
                .map_err(|e| at(o.line, "object".into(), e.to_string()))?;
            let start = world
                .pose(body)
                .map_err(|e| at(o.line, "object".into(), e.to_string()))?;
            objects.push((o.name.clone(), body, start));
        }
        let goal = match &scenario.goal {
            Some(g) => {
                // The checker guarantees the goal names an object of the file.
                let name = g.object.clone().unwrap_or_default();
                let body = objects
                    .iter()
                    .find(|(n, _, _)| *n == name)
                    .map(|(_, b, _)| *b)
                    .ok_or_else(|| at(1, "goal.object".into(), format!("no object `{name}`")))?;
                Some(GoalCheck {
                    object: name,
                    body,
                    turned: g.turned,
                    reach: g
                        .reach
                        .map(|r| ([r[0] / 1000.0, r[1] / 1000.0], r[2] / 1000.0)),
                    follow: g.follow.as_ref().map(|Follow { path, tolerance_mm }| {
                        (
                            path.iter()
                                .map(|p| [p[0] / 1000.0, p[1] / 1000.0])
                                .collect(),
                            tolerance_mm / 1000.0,
                        )
                    }),
                    worst: 0.0,
                })
            }
            None => None,
        };
        let timeout = own_timeout(&scenario);
        let mut s = Session {
            impediments: vec![0; scenario.robots.len()],
            scenario,
            source,
            seed,
            runner,
            objects,
            goal,
            timeout,
            seen: 0,
            events: BTreeMap::new(),
            wall: Duration::ZERO,
            stopped: None,
        };
        s.observe();
        Ok(s)
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// Where it came from (its file name and text: what a recording embeds).
    pub fn source(&self) -> &Source {
        &self.source
    }

    /// The seed of this run.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The runner: world, robots and event log.
    pub fn runner(&self) -> &Runner {
        &self.runner
    }

    /// The runner, to change the world or spawn more tasks between ticks (tests, bindings).
    pub fn runner_mut(&mut self) -> &mut Runner {
        &mut self.runner
    }

    /// Simulated seconds so far.
    pub fn time(&self) -> f64 {
        self.runner.world().time()
    }

    /// Simulated seconds the run is allowed.
    pub fn timeout(&self) -> f64 {
        self.timeout
    }

    /// Allows the run `seconds` of simulated time instead of the goal's timeout: at most that
    /// (the file's own limit), so that every run ends within the time its file allows.
    pub fn set_timeout(&mut self, seconds: f64) -> Result<(), SimError> {
        if !(seconds.is_finite() && seconds > 0.0) {
            return Err(SimError::InvalidArgument {
                what: "timeout",
                reason: format!("must be a positive number of seconds, got {seconds}"),
            });
        }
        let limit = own_timeout(&self.scenario);
        if seconds > limit {
            return Err(SimError::InvalidArgument {
                what: "timeout",
                reason: format!(
                    "{seconds} s is above the scenario's own limit, the {limit} s of {}'s \
                     goal.timeout",
                    self.scenario.file
                ),
            });
        }
        self.timeout = seconds;
        Ok(())
    }

    /// Why the run stopped, once it has.
    pub fn stopped(&self) -> Option<Reason> {
        self.stopped
    }

    /// The goal's conditions now (`None` without a goal).
    pub fn goal_status(&self) -> Option<GoalStatus> {
        let g = self.goal.as_ref()?;
        let world = self.runner.world();
        let pose = world.pose(g.body).ok()?;
        let at = [pose.x, pose.y];
        Some(GoalStatus {
            object: g.object.clone(),
            turned: g
                .turned
                .map(|need| (world.turned(g.body).unwrap_or(0.0).to_degrees().abs(), need)),
            reach: g
                .reach
                .map(|(target, tol)| (1000.0 * dist(at, target), 1000.0 * tol)),
            follow: g.follow.as_ref().map(|(path, tol)| FollowStatus {
                cross_track: 1000.0 * distance_to_path(at, path),
                worst: 1000.0 * g.worst,
                to_end: 1000.0 * dist(at, path[path.len() - 1]),
                tolerance: 1000.0 * tol,
            }),
        })
    }

    /// Reads the new events into the counts and the goal's follow corridor.
    fn observe(&mut self) {
        for logged in &self.runner.log()[self.seen..] {
            *self.events.entry(logged.event.name()).or_insert(0) += 1;
            if matches!(logged.event, Event::Impediment { .. }) {
                if let Some(n) = self.impediments.get_mut(logged.robot.0) {
                    *n += 1;
                }
            }
        }
        self.seen = self.runner.log().len();
        if let Some(g) = &mut self.goal {
            if let (Some((path, _)), Ok(pose)) = (&g.follow, self.runner.world().pose(g.body)) {
                g.worst = g.worst.max(distance_to_path([pose.x, pose.y], path));
            }
        }
    }

    /// Whether the run should stop now, and why.
    pub fn check(&self) -> Option<Reason> {
        if let Some(g) = self.goal_status() {
            if g.met() {
                return Some(Reason::Until);
            }
            if g.lost() {
                return Some(Reason::Strayed);
            }
        }
        if self.runner.finished() {
            return Some(Reason::Finished);
        }
        if self.time() >= self.timeout - 0.5 * self.runner.world().dt() {
            return Some(Reason::Timeout);
        }
        None
    }

    /// One control tick; returns why the run stops, if it does after this tick. A run that has
    /// stopped does not step again.
    pub fn step(&mut self) -> Result<Option<Reason>, SimError> {
        if self.stopped.is_some() {
            return Ok(self.stopped);
        }
        self.runner.tick()?;
        self.observe();
        self.stopped = self.check();
        Ok(self.stopped)
    }

    /// Runs to the end and summarises.
    pub fn run(&mut self) -> Result<Summary, SimError> {
        self.run_with(|_| ControlFlow::Continue(()))
    }

    /// Runs to the end, calling `on_tick` after every tick (for a recorder or a progress bar);
    /// `ControlFlow::Break` stops the run as `interrupted`.
    pub fn run_with(
        &mut self,
        mut on_tick: impl FnMut(&Session) -> ControlFlow<()>,
    ) -> Result<Summary, SimError> {
        let started = Instant::now();
        if self.stopped.is_none() {
            self.stopped = self.check();
        }
        let mut result = Ok(());
        while self.stopped.is_none() {
            if let Err(e) = self.step() {
                result = Err(e);
                break;
            }
            if on_tick(self).is_break() {
                self.stopped.get_or_insert(Reason::Interrupted);
            }
        }
        self.wall += started.elapsed();
        result.map(|()| self.summary())
    }

    /// The summary of the run so far (its reason `interrupted` if it has not stopped).
    pub fn summary(&self) -> Summary {
        let reason = self.stopped.unwrap_or(Reason::Interrupted);
        let world = self.runner.world();
        let goal = self.goal_status();
        let success = match &goal {
            Some(g) => g.met(),
            None => reason != Reason::Interrupted,
        };
        let objects = self
            .objects
            .iter()
            .map(|(name, body, start)| {
                let pose = world.pose(*body).unwrap_or(*start);
                ObjectSummary {
                    name: name.clone(),
                    pose: pose_mm(pose),
                    turned: world.turned(*body).unwrap_or(0.0).to_degrees(),
                    distance: 1000.0 * dist([pose.x, pose.y], [start.x, start.y]),
                }
            })
            .collect();
        let robots = self
            .runner
            .robots()
            .map(|id| {
                let pose = self
                    .runner
                    .body(id)
                    .and_then(|b| world.pose(b))
                    .unwrap_or_default();
                RobotSummary {
                    name: self.scenario.robots[id.0].name.clone(),
                    pose: pose_mm(pose),
                    impediments: self.impediments[id.0],
                    bus: self
                        .runner
                        .core(id)
                        .map(|c| c.bus_stats())
                        .unwrap_or_default(),
                }
            })
            .collect();
        let mut events = self.events.clone();
        for kind in ["impediment", "contact_break", "collision"] {
            events.entry(kind).or_insert(0);
        }
        let sim_time_s = self.time();
        let wall_time_s = self.wall.as_secs_f64();
        Summary {
            scenario: self.scenario.name.clone(),
            seed: self.seed,
            success,
            reason,
            sim_time_s,
            wall_time_s,
            realtime_factor: if wall_time_s > 0.0 {
                sim_time_s / wall_time_s
            } else {
                0.0
            },
            ticks: self.runner.ticks(),
            objects,
            robots,
            events: events.into_iter().collect(),
            goal,
        }
    }
}

fn pose_mm(p: Pose) -> [f64; 3] {
    [1000.0 * p.x, 1000.0 * p.y, p.theta.to_degrees()]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    libm::hypot(a[0] - b[0], a[1] - b[1])
}

/// The distance from `p` to the polyline `path` (at least one point).
pub fn distance_to_path(p: [f64; 2], path: &[[f64; 2]]) -> f64 {
    if path.len() == 1 {
        return dist(p, path[0]);
    }
    path.windows(2)
        .map(|w| {
            let (a, b) = (w[0], w[1]);
            let ab = [b[0] - a[0], b[1] - a[1]];
            let len2 = ab[0] * ab[0] + ab[1] * ab[1];
            let t = if len2 > 0.0 {
                (((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            dist(p, [a[0] + t * ab[0], a[1] + t * ab[1]])
        })
        .fold(f64::INFINITY, f64::min)
}
