//! The progress bar of `mobot run`: simulated time against the time allowed, with the goal's
//! progress beside it. Shown only when stderr is a terminal and neither --quiet nor --json.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

use mobot_sim::session::{GoalStatus, Session};

/// Redraw at most every this many control ticks (0.1 s of simulated time at 100 Hz).
const EVERY_TICKS: u64 = 10;

/// A progress bar, or nothing.
pub struct Progress {
    bar: Option<ProgressBar>,
}

impl Progress {
    /// A bar for `session` if `wanted` and stderr is a terminal.
    pub fn new(session: &Session, wanted: bool) -> Progress {
        if !(wanted && std::io::stderr().is_terminal()) {
            return Progress { bar: None };
        }
        let bar = ProgressBar::new(millis(session.timeout()));
        let style = ProgressStyle::with_template("{prefix} [{bar:30}] {msg} ({elapsed} wall)")
            .map(|s| s.progress_chars("=> "))
            .unwrap_or_else(|_| ProgressStyle::default_bar());
        bar.set_style(style);
        bar.set_prefix(super::out::escaped(&session.scenario().name));
        Progress { bar: Some(bar) }
    }

    /// Shows where `session` is.
    pub fn tick(&self, session: &Session) {
        let Some(bar) = &self.bar else { return };
        if session.runner().ticks() % EVERY_TICKS != 0 && session.stopped().is_none() {
            return;
        }
        bar.set_position(millis(session.time()));
        let goal = session
            .goal_status()
            .map(|g| goal_line(&g))
            .unwrap_or_default();
        bar.set_message(format!(
            "{:.1}/{:.0} s simulated{goal}",
            session.time(),
            session.timeout()
        ));
    }

    /// Removes the bar.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

fn millis(seconds: f64) -> u64 {
    (seconds * 1000.0).max(0.0) as u64
}

/// The goal's progress, short: "; turned 350/1080°".
fn goal_line(g: &GoalStatus) -> String {
    let mut s = String::new();
    if let Some((t, need)) = g.turned {
        s += &format!("; turned {t:.0}/{need:.0}°");
    }
    if let Some((d, tol)) = g.reach {
        s += &format!("; {d:.0} mm from the target (within {tol:.0})");
    }
    if let Some(f) = g.follow {
        s += &format!(
            "; {:.0} mm off the path, {:.0} mm from its end",
            f.cross_track, f.to_end
        );
    }
    s
}
