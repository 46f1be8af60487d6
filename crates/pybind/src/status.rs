//! The status object a predicate and an impediment see (section 6.2.1: "the current knowledge of
//! the status of the motion").

use pyo3::prelude::*;

use mobot_circuits::BumperLayout;
use mobot_core::MotionStatus;

/// A motion's status at one control tick.
#[pyclass(module = "mobot._mobot", frozen, get_all)]
pub struct Status {
    /// `"translate"` or `"rotate"`.
    pub motion: &'static str,
    /// Signed travel since the motion started (mm, or degrees for `rotate`).
    pub distance: f64,
    /// Signed velocity now (mm/s, or degrees/s).
    pub velocity: f64,
    /// Seconds since the motion started.
    pub time: f64,
    /// The impediment detector fired (`impediment?`).
    pub stalled: bool,
    /// A `by` move completed (`stopped?`).
    pub done: bool,
    /// The bumper switches compressed now (bit i = switch i).
    pub bumpers: u32,
    /// The relative orientation of the contacted face from the bumpers (degrees, 0 = square
    /// ahead, positive when its normal lies to the left), `None` without contact.
    pub theta: Option<f64>,
    /// How many times the predicate was evaluated before this one.
    pub ticks: u32,
}

impl Status {
    /// The Python view of `s` on a robot with bumpers laid out as `layout`.
    pub(crate) fn new(s: &MotionStatus, layout: &BumperLayout) -> Status {
        Status {
            motion: s.motion.name(),
            distance: f64::from(s.distance),
            velocity: f64::from(s.velocity),
            time: f64::from(s.time.0),
            stalled: s.stalled,
            done: s.done,
            bumpers: s.bumpers.0,
            theta: layout.contact_bearing(s.bumpers).map(|d| f64::from(d.0)),
            ticks: s.ticks,
        }
    }
}

#[pymethods]
impl Status {
    fn __repr__(&self) -> String {
        let theta = self
            .theta
            .map_or_else(|| "None".to_string(), |t| format!("{t:.2}"));
        format!(
            "Status(motion={:?}, distance={:.2}, velocity={:.2}, time={:.3}, stalled={}, done={}, bumpers={:#x}, theta={theta}, ticks={})",
            self.motion,
            self.distance,
            self.velocity,
            self.time,
            if self.stalled { "True" } else { "False" },
            if self.done { "True" } else { "False" },
            self.bumpers,
            self.ticks
        )
    }
}
