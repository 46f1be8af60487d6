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
//! A translation axis that resists nothing along the heading can exert no force along it, so
//! through a frictional point contact (μ_c = 0.3) it can push the object only across its own
//! heading, which the face's friction cone allows only when the wheels point within atan μ_c of
//! *along* the face. A free-rolling Steerer whose wheels point roughly along the object's travel
//! is therefore simply pushed out of the way and steers nothing ([`Compliance::Free`],
//! `Drive::Compliant`: in tests/steer.rs it follows its path while the box goes on nearly
//! straight, 0/20 runs turning it through the 90° arc).
//!
//! What steers is a drive train that resists being back-driven ([`Compliance::Brake`], the
//! default): the translation axis holds still but yields to any push above a small force
//! (50 N). That force, applied where the Steerer sits on the leading face, turns the object
//! toward the side the Steerer has rolled to, as a tow bar turns a trailer, and the face's
//! friction drags the front that way too. The wheels choose where the Steerer rolls, so the
//! leading face follows the path while the Pusher keeps pushing square to the trailing face.
//! The price is that the Pusher must push the object's floor friction plus the brake (see
//! below).
//!
//! # How strong a brake: a poorly placed Pusher (Figure 11)
//!
//! A Pusher `y_p` off the middle of the trailing face, pushing with force `P` (the floor
//! friction `F` plus the brake `N`), turns the object the wrong way with a moment `y_p·P`. The
//! Steerer answers only by where it sits: rolled `y_s` along the leading face it turns the object
//! back with `y_s·N` (and a little more through the face's friction). It can roll at most half the
//! face before it rolls off the end and steers nothing, so the pair recovers only while
//! `y_p·(F + N) < (w/2)·N`, i.e. `y_p < (w/2)·N/(F + N)`. For the 800 mm face of the standard box
//! (98 N of floor friction) a 40 N brake allows `y_p` up to 116 mm, 50 N up to 135 mm, 60 N up
//! to 152 mm; the floor's resistance to turning the box adds some margin beyond each. Measured
//! in tests/steer.rs with the Pusher 120-200 mm off the middle: 9/20 at 40 N (every failure is
//! the Steerer rolling off the end of the leading face while the box turns the wrong way),
//! 19/20 at 50 N, 20/20 at 60 N. The brake is the Pusher's to pay: it must push `F + N` within
//! its own force limit, and at 60 N a Pusher that has just traded roles in a back-and-fill
//! (tests/pusher_steerer.rs) stalls for good in 9/20 runs. 50 N is the default: with TOMMY's
//! 180 N, objects of up to about 130 N of floor friction.
//!
//! The robot never commands a speed, so it is compliant in the sense of property 5. Both kinds
//! are the core's `'compliant` motion keyword, run in parallel with the heading servo:
//! `r.translate().compliant(50.0)` (the brake: the axis stopped at a low torque limit, which
//! yields at that limit without an impediment, a stopped axis does not stall) or
//! `.compliant(0.0)` (free). The motion claims the translation axis while steering and puts its
//! `'torque` back when steering ends.
//!
//! # The path and the robot's frame
//!
//! A [`Path`] is a polyline in millimetres in any fixed frame (a scenario's world frame).
//! [`SteerParams::start`] is where the robot stood in that frame when its odometry read zero: the
//! robot is told where it was placed, and dead-reckons from there. Everything else comes from its
//! own encoders.

use core::convert::Infallible;

use mobot_core::bus::{Axis, Bus, Drive, Param, Pose, Wheelbase};
use mobot_core::tasks::{Either, race};
use mobot_core::units::{Degrees, Millimetres};
use mobot_core::{ArgError, MotionError, OnExit, Problem, Robot};

use crate::contact::wrap;

/// Most points a [`Path`] holds.
pub const MAX_PATH_POINTS: usize = 256;

/// A path: a polyline of at least two points, millimetres, no alloc (fixed capacity).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Path {
    points: [[f32; 2]; MAX_PATH_POINTS],
    /// Arc length from the first point to each point, mm.
    along: [f32; MAX_PATH_POINTS],
    len: usize,
}

/// Why a list of points is not a [`Path`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PathError {
    /// Fewer than two points.
    TooFew {
        /// How many were given.
        len: usize,
    },
    /// More than [`MAX_PATH_POINTS`].
    TooMany {
        /// How many were given.
        len: usize,
    },
    /// A coordinate is NaN or infinite.
    NotFinite {
        /// The point's index.
        index: usize,
    },
    /// A point repeats the one before it (a segment of zero length has no direction).
    Repeated {
        /// The point's index.
        index: usize,
    },
}

impl core::fmt::Display for PathError {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match *self {
            PathError::TooFew { len } => write!(f, "a path needs at least 2 points, got {len}"),
            PathError::TooMany { len } => {
                write!(
                    f,
                    "a path holds at most {MAX_PATH_POINTS} points, got {len}"
                )
            }
            PathError::NotFinite { index } => {
                write!(f, "path point {index} has a NaN or infinite coordinate")
            }
            PathError::Repeated { index } => {
                write!(f, "path point {index} repeats point {}", index - 1)
            }
        }
    }
}

/// Where a point lies relative to a path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Located {
    /// The segment of the nearest point (its start point's index).
    pub segment: usize,
    /// Arc length of the nearest point from the path's start, mm.
    pub along: f32,
    /// Signed distance from the path, mm: positive to the left of its direction.
    pub cross: f32,
}

impl Path {
    /// A path through `points` (mm), in order.
    pub fn new(points: &[[f32; 2]]) -> Result<Path, PathError> {
        let len = points.len();
        if len < 2 {
            return Err(PathError::TooFew { len });
        }
        if len > MAX_PATH_POINTS {
            return Err(PathError::TooMany { len });
        }
        let mut path = Path {
            points: [[0.0; 2]; MAX_PATH_POINTS],
            along: [0.0; MAX_PATH_POINTS],
            len,
        };
        for (i, p) in points.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(PathError::NotFinite { index: i });
            }
            path.points[i] = *p;
            if i > 0 {
                let d = dist(points[i - 1], *p);
                if d <= 0.0 {
                    return Err(PathError::Repeated { index: i });
                }
                path.along[i] = path.along[i - 1] + d;
            }
        }
        Ok(path)
    }

    /// The points, mm.
    pub fn points(&self) -> &[[f32; 2]] {
        &self.points[..self.len]
    }

    /// Total length, mm.
    pub fn length(&self) -> f32 {
        self.along[self.len - 1]
    }

    /// The same points in the opposite order.
    pub fn reversed(&self) -> Path {
        let mut pts = [[0.0; 2]; MAX_PATH_POINTS];
        for (i, p) in self.points().iter().rev().enumerate() {
            pts[i] = *p;
        }
        // Same points, so the checks that made `self` pass again.
        Path::new(&pts[..self.len]).unwrap_or(*self)
    }

    /// The point at arc length `s` (mm); before the start and past the end the first and last
    /// segments are extended straight on.
    pub fn point_at(&self, s: f32) -> [f32; 2] {
        let mut i = 0;
        while i + 2 < self.len && self.along[i + 1] < s {
            i += 1;
        }
        let (a, b) = (self.points[i], self.points[i + 1]);
        let t = (s - self.along[i]) / (self.along[i + 1] - self.along[i]);
        [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]
    }

    /// The direction of the path at arc length `s`, degrees.
    pub fn direction_at(&self, s: f32) -> f32 {
        let mut i = 0;
        while i + 2 < self.len && self.along[i + 1] < s {
            i += 1;
        }
        let (a, b) = (self.points[i], self.points[i + 1]);
        libm::atan2f(b[1] - a[1], b[0] - a[0]).to_degrees()
    }

    /// The nearest point of the path to `p`, searching every segment.
    pub fn locate(&self, p: [f32; 2]) -> Located {
        self.locate_from(p, 0, self.len)
    }

    /// The nearest point of segments `from .. from + window` (so that progress along a path that
    /// comes back near itself does not jump).
    pub fn locate_from(&self, p: [f32; 2], from: usize, window: usize) -> Located {
        let first = from.min(self.len - 2);
        let last = (first + window.max(1)).min(self.len - 1);
        let mut best = Located {
            segment: first,
            along: self.along[first],
            cross: 0.0,
        };
        let mut best_d = f32::INFINITY;
        for i in first..last {
            let (a, b) = (self.points[i], self.points[i + 1]);
            let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
            let l = self.along[i + 1] - self.along[i];
            let (dx, dy) = (p[0] - a[0], p[1] - a[1]);
            let mut t = (dx * ux + dy * uy) / (l * l);
            // Past the ends of the path, measure from the extended end segments.
            let lo = if i == 0 { f32::NEG_INFINITY } else { 0.0 };
            let hi = if i + 2 == self.len {
                f32::INFINITY
            } else {
                1.0
            };
            t = t.clamp(lo, hi);
            let (qx, qy) = (a[0] + t * ux, a[1] + t * uy);
            let d = libm::hypotf(p[0] - qx, p[1] - qy);
            if d < best_d {
                best_d = d;
                let side = ux * dy - uy * dx;
                best = Located {
                    segment: i,
                    along: self.along[i] + t * l,
                    cross: if side >= 0.0 { d } else { -d },
                };
            }
        }
        best
    }
}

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

fn dist(a: [f32; 2], b: [f32; 2]) -> f32 {
    libm::hypotf(b[0] - a[0], b[1] - a[1])
}

/// How the translation axis is left while steering.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Compliance {
    /// The axis holds still but yields to any push above `torque` (translate-torque units): the
    /// force a back-driven drive train resists with. The default, 50 (see the module docs for
    /// why).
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
