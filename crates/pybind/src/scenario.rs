//! The scenario a world came from (`World.scenario`, `World.load`): its robots' own programs
//! and its goal, which `w.run()` without programs runs as `mobot run` does, and its text and
//! seed, which a recording of such a run embeds so that `mobot replay --verify` can re-run it.

use mobot_sim::programs;
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::scenario::Scenario;
use mobot_sim::session::{DEFAULT_TIMEOUT, FollowStatus, GoalStatus, distance_to_path};
use mobot_sim::{BodyId, SimError};

/// Where a world came from.
pub(crate) struct Origin {
    pub(crate) scenario: Scenario,
    /// The file's text.
    pub(crate) text: String,
    /// The seed the world was loaded with (the file's, or the override).
    pub(crate) seed: u64,
    /// The scenario's programs were started (by a run without programs of its own): they are
    /// the world's from then on, and go on at its later ticks.
    pub(crate) started: bool,
    /// Something was added or injected by hand since loading.
    pub(crate) changed: bool,
}

impl Origin {
    /// Starts the robots' own programs, once, each seeded as `mobot run` seeds it.
    pub(crate) fn start_programs(&mut self, runner: &mut Runner) -> Result<(), String> {
        if self.started {
            return Ok(());
        }
        for (i, entry) in self.scenario.robots.iter().enumerate() {
            programs::spawn(
                runner,
                RobotId(i),
                entry,
                programs::robot_seed(self.seed, i),
            )
            .map_err(|e| format!("robot {:?}: {e}", entry.name))?;
        }
        self.started = true;
        Ok(())
    }

    /// The goal's time limit, simulated seconds from the start.
    pub(crate) fn timeout(&self) -> f64 {
        self.scenario
            .goal
            .as_ref()
            .map_or(DEFAULT_TIMEOUT, |g| g.timeout)
    }

    /// The goal, checked against `runner`'s world (`None` without a goal).
    pub(crate) fn goal(&self, runner: &Runner) -> Result<Option<Goal>, SimError> {
        let Some(g) = &self.scenario.goal else {
            return Ok(None);
        };
        let object = g.object.clone().unwrap_or_default();
        let body = runner.world().find(&object)?;
        let mut goal = Goal {
            object,
            body,
            turned: g.turned,
            reach: g
                .reach
                .map(|r| ([r[0] / 1000.0, r[1] / 1000.0], r[2] / 1000.0)),
            follow: g.follow.as_ref().map(|f| {
                let path = f
                    .path
                    .iter()
                    .map(|p| [p[0] / 1000.0, p[1] / 1000.0])
                    .collect();
                (path, f.tolerance_mm / 1000.0)
            }),
            worst: 0.0,
        };
        goal.observe(runner);
        Ok(Some(goal))
    }

    /// Whether a recording of a run from now can embed the scenario: the world is as loaded.
    pub(crate) fn pristine(&self, runner: &Runner) -> bool {
        !self.changed && runner.ticks() == 0
    }
}

/// A scenario's goal during a run (the conditions of `mobot_sim::session`, in metres).
pub(crate) struct Goal {
    object: String,
    body: BodyId,
    turned: Option<f64>,
    reach: Option<([f64; 2], f64)>,
    follow: Option<(Vec<[f64; 2]>, f64)>,
    /// The largest distance from the follow path so far, metres.
    worst: f64,
}

impl Goal {
    /// After every tick: the follow corridor's worst distance.
    pub(crate) fn observe(&mut self, runner: &Runner) {
        if let (Some((path, _)), Ok(p)) = (&self.follow, runner.world().pose(self.body)) {
            self.worst = self.worst.max(distance_to_path([p.x, p.y], path));
        }
    }

    /// "until" once met, "strayed" once it cannot be.
    pub(crate) fn check(&self, runner: &Runner) -> Option<&'static str> {
        let world = runner.world();
        let p = world.pose(self.body).ok()?;
        let at = [p.x, p.y];
        let dist = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
        let status = GoalStatus {
            object: self.object.clone(),
            turned: self.turned.map(|need| {
                (
                    world.turned(self.body).unwrap_or(0.0).to_degrees().abs(),
                    need,
                )
            }),
            reach: self
                .reach
                .map(|(t, tol)| (1000.0 * dist(at, t), 1000.0 * tol)),
            follow: self.follow.as_ref().map(|(path, tol)| FollowStatus {
                cross_track: 1000.0 * distance_to_path(at, path),
                worst: 1000.0 * self.worst,
                to_end: 1000.0 * dist(at, path[path.len() - 1]),
                tolerance: 1000.0 * tol,
            }),
        };
        if status.met() {
            Some("until")
        } else if status.lost() {
            Some("strayed")
        } else {
            None
        }
    }
}
