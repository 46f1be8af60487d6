//! `(steer)`, section 5.3: the Steerer's circuit. "The robot knows a path that it is supposed to
//! follow" (property 4), "the robot is translationally compliant (it controls the heading of its
//! wheels, but does not control their rate of rotation)" (property 5), and "the robot moves
//! forward as a result of being pushed by the object" (property 6).
//!
//! [`steer`] leaves the translation axis compliant and runs only a heading servo: each
//! [`retarget_ticks`](SteerParams::retarget_ticks) control ticks it reads its own odometry, finds
//! where it is along the [`Path`], and turns its wheels toward the point
//! [`lookahead`](SteerParams::lookahead) further on (pure pursuit). It never commands a speed: it
//! moves only as fast as the object pushes it, and where its wheels point.
//!
//! # Which way the Steerer faces
//!
//! The Steerer faces the object it steers, its front bumpers on the object's leading face, and
//! is pushed *backward* along its heading: its heading is the direction of travel plus 180°
//! ("forward" in property 6 is forward along the path). A synchro drive steers as well backward
//! as forward, and facing the object is what makes role trading (section 5.3.2) a change of
//! program only: the same front bumpers push when the robot is the Pusher, and neither robot
//! turns or moves to another face to reverse the system's direction.
//!
//! # How a compliant robot steers an object
//!
//! A free-rolling Steerer ([`Compliance::Free`]) can push the object only across its own
//! heading, and is simply pushed out of the way. What steers is a drive train that resists
//! being back-driven ([`Compliance::Brake`], the default): the translation axis holds still but
//! yields to any push above a small force ([`SteerParams::compliance`], 50 N), and that force,
//! applied where the Steerer sits on the leading face, turns the object toward the side it has
//! rolled to, as a tow bar turns a trailer. The Pusher pays for the brake: it must push the
//! object's floor friction plus the brake within its own force limit. A Pusher `y_p` off the
//! middle of the trailing face is recovered only while `y_p·(F + N) < (w/2)·N` (floor friction
//! `F`, brake `N`, face width `w`); why 50 N, and what 40 and 60 N did: docs/notes/steer.md.
//!
//! Both kinds are the core's `'compliant` motion keyword, run in parallel with the heading
//! servo: `r.translate().compliant(50.0)` (the brake) or `.compliant(0.0)` (free). The robot
//! never commands a speed, so it is compliant in the sense of property 5.
//!
//! # The path and the robot's frame
//!
//! A [`Path`] is a polyline in millimetres in any fixed frame (a scenario's world frame). The
//! pair follows bends of 2 m radius and more; give waypoints through [`Path::rounded`], which
//! turns their corners into such arcs or says which corner it cannot.
//! [`SteerParams::start`] is where the robot stood in that frame when its odometry read zero: the
//! robot is told where it was placed, and dead-reckons from there. Everything else comes from its
//! own encoders.

use core::convert::Infallible;

use mobot_core::bus::{Axis, Bus, Drive, Param, Pose, Wheelbase};
use mobot_core::tasks::{Either, race};
use mobot_core::units::{Degrees, Millimetres};
use mobot_core::{ArgError, MotionError, OnExit, Problem, Robot};

use crate::contact::wrap;
pub use crate::path::{Located, MAX_PATH_POINTS, Path, PathError};

/// `value`, if finite.
pub(crate) fn finite(name: &'static str, value: f32) -> Result<f32, ArgError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(ArgError {
            name,
            problem: Problem::NotFinite,
            value,
        })
    }
}

/// `value`, if finite and positive.
pub(crate) fn positive(name: &'static str, value: f32) -> Result<f32, ArgError> {
    if finite(name, value)? > 0.0 {
        Ok(value)
    } else {
        Err(ArgError {
            name,
            problem: Problem::NotPositive,
            value,
        })
    }
}

/// `value`, if finite and not negative.
pub(crate) fn at_least_zero(name: &'static str, value: f32) -> Result<f32, ArgError> {
    if finite(name, value)? >= 0.0 {
        Ok(value)
    } else {
        Err(ArgError {
            name,
            problem: Problem::Negative,
            value,
        })
    }
}

/// How the translation axis is left while steering.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Compliance {
    /// The axis holds still but yields to any push above `torque` (translate-torque units): the
    /// force a back-driven drive train resists with. The default, 50 (why: docs/notes/steer.md,
    /// "How strong a brake").
    Brake {
        /// The force it yields at.
        torque: f32,
    },
    /// `Drive::Compliant`: no resistance at all (a free-rolling robot).
    Free,
}

/// The settings of `steer`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SteerParams {
    /// Where the robot stood in the path's frame when its odometry read zero (x, y mm, heading
    /// degrees).
    pub start: Pose,
    /// How the translation axis yields.
    pub compliance: Compliance,
    /// Pure pursuit's lookahead along the path, mm.
    pub lookahead: f32,
    /// The heading servo re-aims every this many control ticks.
    pub retarget_ticks: u32,
    /// Largest turning speed, °/s.
    pub rotate_vel: f32,
    /// Turning acceleration, °/s².
    pub rotate_accel: f32,
    /// The path is done once the robot is within this much of its end (along the path), mm.
    pub end_tolerance: f32,
    /// Segments searched ahead of the last one when locating the robot on the path (progress is
    /// monotone, so a path that comes back near itself is followed in order).
    pub window: usize,
}

impl Default for SteerParams {
    fn default() -> Self {
        SteerParams {
            start: Pose::default(),
            compliance: Compliance::Brake { torque: 50.0 },
            lookahead: 400.0,
            retarget_ticks: 5,
            rotate_vel: 45.0,
            rotate_accel: 180.0,
            end_tolerance: 20.0,
            window: 8,
        }
    }
}

impl SteerParams {
    /// Checks every setting: a bad one is an error naming it.
    pub fn check(&self) -> Result<(), ArgError> {
        let Pose { x, y, heading } = self.start;
        finite("start.x", x.0)?;
        finite("start.y", y.0)?;
        finite("start.heading", heading.0)?;
        positive("lookahead", self.lookahead)?;
        positive("rotate_vel", self.rotate_vel)?;
        positive("rotate_accel", self.rotate_accel)?;
        at_least_zero("end_tolerance", self.end_tolerance)?;
        if let Compliance::Brake { torque } = self.compliance {
            positive("compliance.torque", torque)?;
        }
        Ok(())
    }

    /// The robot's pose in the path's frame, from its odometry.
    pub fn in_path_frame(&self, odometry: Pose) -> Pose {
        let h = self.start.heading.0.to_radians();
        let (s, c) = (libm::sinf(h), libm::cosf(h));
        let (ox, oy) = (odometry.x.0, odometry.y.0);
        Pose {
            x: Millimetres(self.start.x.0 + c * ox - s * oy),
            y: Millimetres(self.start.y.0 + s * ox + c * oy),
            heading: Degrees(self.start.heading.0 + odometry.heading.0),
        }
    }
}

/// How a steer ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Steered {
    /// The robot's pose at the end, path frame, as its odometry has it.
    pub pose: Pose,
    /// Its largest distance from the path on the way, as its odometry has it, mm.
    pub max_cross: f32,
}

impl Compliance {
    /// The level of the core's `'compliant` keyword: the force it yields at, 0 for free.
    pub fn level(self) -> f32 {
        match self {
            Compliance::Brake { torque } => torque,
            Compliance::Free => 0.0,
        }
    }
}

/// Leaves `r`'s translation yielding as `compliance` says (see [`Compliance`]), straight on the
/// bus, without claiming the axis: the caller must not drive translation meanwhile; [`hold`] or
/// any translate motion ends it. [`steer`] uses the core's motion instead,
/// `r.translate().compliant(compliance.level())`, which claims the axis and puts its torque back
/// when it ends.
pub fn comply<B: Bus>(r: &Robot<B>, compliance: Compliance) -> Result<(), B::Error> {
    r.with_bus(|bus| match compliance {
        Compliance::Free => bus.start(Axis::Translation, Drive::Compliant),
        Compliance::Brake { torque } => {
            bus.write_param(Param::TRANSLATE_TORQUE, torque)?;
            // A zero-distance move resets the axis's travel and leaves it holding still.
            bus.start(Axis::Translation, Drive::Distance(0.0))?;
            bus.stop(Axis::Translation)
        }
    })
}

/// Brakes the translation axis at `torque` (it holds still against anything up to that force).
pub async fn hold<B: Bus>(r: &Robot<B>, torque: f32) -> Result<(), MotionError<B::Error>> {
    r.tolerate_impediments(r.translate().by(0.0).torque(torque))
        .await?;
    Ok(())
}

/// `(steer path)`: follow `path` with translation compliant, turning only the wheels, until the
/// robot is within [`end_tolerance`](SteerParams::end_tolerance) of its end. Leaves the
/// translation axis braked at full torque (the defaults' `torque`) and the heading stopped.
pub async fn steer<B: Bus>(
    r: &Robot<B>,
    path: &Path,
    p: &SteerParams,
) -> Result<Steered, MotionError<B::Error>> {
    p.check().map_err(MotionError::Arg)?;
    if r.is_busy(Axis::Translation) {
        return Err(MotionError::AxisBusy(Axis::Translation));
    }
    // Property 5 in parallel with property 4: translation left compliant for as long as the
    // heading follows the path; the compliant motion ends (its torque put back) when that does.
    let steered = match race(comply_for_ever(r, p.compliance), follow(r, path, p)).await {
        Either::Left(e) => match e? {},
        Either::Right(out) => out?,
    };
    r.with_bus(|bus| bus.stop(Axis::Rotation))
        .map_err(MotionError::Bus)?;
    hold(r, r.get_default(mobot_core::DefaultKey::Torque)).await?;
    Ok(steered)
}

/// `translate 'compliant`, again after an impediment (a compliant axis stalls only if a module
/// says so; it has no speed to hold). Returns only on an error.
async fn comply_for_ever<B: Bus>(
    r: &Robot<B>,
    compliance: Compliance,
) -> Result<Infallible, MotionError<B::Error>> {
    loop {
        r.tolerate_impediments(r.translate().compliant(compliance.level()))
            .await?;
    }
}

/// The heading servo of [`steer`]: pure pursuit of `path` by the wheels' heading, until the end.
async fn follow<B: Bus>(
    r: &Robot<B>,
    path: &Path,
    p: &SteerParams,
) -> Result<Steered, MotionError<B::Error>> {
    let (mut segment, mut max_cross) = (0usize, 0.0f32);
    let pose = loop {
        let pose = p.in_path_frame(r.odometry().map_err(MotionError::Bus)?);
        let at = path.locate_from([pose.x.0, pose.y.0], segment, p.window);
        segment = at.segment;
        max_cross = max_cross.max(libm::fabsf(at.cross));
        if at.along >= path.length() - p.end_tolerance {
            break pose;
        }
        // Pure pursuit: aim the travel at the point `lookahead` further along.
        let aim = path.point_at(at.along + p.lookahead);
        let travel = libm::atan2f(aim[1] - pose.y.0, aim[0] - pose.x.0).to_degrees();
        // Facing the object, the robot travels backward: its heading is the travel plus 180°.
        let turn = wrap(travel + 180.0 - pose.heading.0);
        let n = p.retarget_ticks.max(1);
        r.tolerate_impediments(
            r.rotate()
                .by(turn)
                .vel(p.rotate_vel)
                .accel(p.rotate_accel)
                .on_exit(OnExit::Continue)
                .until(|s| s.ticks + 1 >= n),
        )
        .await?;
    };
    Ok(Steered { pose, max_cross })
}
