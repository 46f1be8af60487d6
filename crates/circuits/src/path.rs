//! A [`Path`] for the Steerer (section 5.3, property 4: "the robot knows a path that it is
//! supposed to follow"): a polyline in millimetres in any fixed frame, with the arc length to
//! each point, fixed capacity ([`MAX_PATH_POINTS`]), no allocation.
//!
//! # Corners
//!
//! Users give paths as a few waypoints; the Pusher/Steerer pair cannot follow a polyline's
//! corner: the box, a robot length behind the Steerer, cuts it and strays. [`Path::rounded`]
//! replaces each corner by a circular arc of a given radius, tangent to both segments, sampled
//! every [`ARC_STEP`] mm; [`CORNER_RADIUS`] is the tightest bend the pair is tested on (the
//! back-and-fill arcs, 2 m). A bend already as gentle as that arc is left as drawn, so a path
//! drawn smooth (sampled from arcs of at least the radius) is unchanged: it turns so little
//! that it lies within 5 mm of the arc, and over segments long enough for the radius (the
//! circle through their midpoints is at least 0.9 of it). A corner whose arc does not fit
//! between its neighbours' arcs on the segments beside it is refused
//! ([`PathError::CornerTooTight`], naming the point): the pair cannot follow it, and moving it
//! silently would follow some other path. Scenario files' paths are rounded this way.

/// Most points a [`Path`] holds.
pub const MAX_PATH_POINTS: usize = 256;

/// The corner radius [`Path::rounded`] is given for scenario files' paths, mm.
pub const CORNER_RADIUS: f32 = 2000.0;

/// Longest chord of a rounded corner's arc, mm (its sagitta at a 2 m radius is 2.5 mm).
pub const ARC_STEP: f32 = 200.0;

/// A bend is left as drawn when it lies within this of the arc that would round it, mm...
const GENTLE_DEVIATION: f32 = 5.0;

/// ... and the circle through its segments' midpoints has at least this fraction of the radius
/// (a little under one, for points rounded to a tenth of a millimetre).
const GENTLE_RADIUS: f32 = 0.9;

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
    /// [`Path::rounded`]: the corner at a point cannot be rounded to the radius, the segments
    /// beside it being too short for its arc (and its neighbours').
    CornerTooTight {
        /// The corner's point.
        index: usize,
        /// How far the path turns there, whole degrees.
        turn_deg: i32,
        /// The radius asked for, whole mm.
        radius_mm: i32,
    },
    /// [`Path::rounded`]: the corners' arcs take the path past [`MAX_PATH_POINTS`].
    TooManyRounded {
        /// How many points the rounded path would have.
        len: usize,
    },
    /// [`Path::rounded`]: the radius is not a finite positive number.
    BadRadius,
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
            PathError::CornerTooTight {
                index,
                turn_deg,
                radius_mm,
            } => write!(
                f,
                "path point {index} turns {turn_deg}°, too sharply to be rounded to a \
                 {radius_mm} mm radius on the segments beside it: move the points beside it \
                 further away, or turn less there"
            ),
            PathError::TooManyRounded { len } => write!(
                f,
                "rounding the path's corners gives {len} points, more than a path holds \
                 ({MAX_PATH_POINTS}): give fewer corners"
            ),
            PathError::BadRadius => write!(f, "a corner radius must be finite and positive"),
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

    /// A path through `points` (mm) with each corner rounded to an arc of `radius` mm (see the
    /// module docs): the same start and end, the arcs tangent to the segments they join.
    pub fn rounded(points: &[[f32; 2]], radius: f32) -> Result<Path, PathError> {
        let given = Path::new(points)?;
        if !(radius.is_finite() && radius > 0.0) {
            return Err(PathError::BadRadius);
        }
        let n = given.len;
        // Each corner's turn (radians, + left) and tangent length (0: left as drawn).
        let mut turn = [0.0f32; MAX_PATH_POINTS];
        let mut tangent = [0.0f32; MAX_PATH_POINTS];
        for i in 1..n - 1 {
            let (a, b, c) = (given.points[i - 1], given.points[i], given.points[i + 1]);
            let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
            let (vx, vy) = (c[0] - b[0], c[1] - b[1]);
            turn[i] = libm::atan2f(ux * vy - uy * vx, ux * vx + uy * vy);
            let half = turn[i].abs() / 2.0;
            let deviation = radius * (1.0 / libm::cosf(half) - 1.0);
            let shorter =
                (given.along[i] - given.along[i - 1]).min(given.along[i + 1] - given.along[i]);
            let local_radius = shorter / (2.0 * libm::sinf(half));
            let gentle = (0.0..=GENTLE_DEVIATION).contains(&deviation)
                && local_radius >= GENTLE_RADIUS * radius;
            if !gentle {
                // Turning (nearly) back on itself has no tangent arc.
                let t = radius * libm::tanf(half);
                tangent[i] = if half < 0.499 * core::f32::consts::PI && t >= 0.0 {
                    t
                } else {
                    f32::INFINITY
                };
            }
        }
        // Each segment must hold the arcs of both its ends.
        for i in 0..n - 1 {
            let l = given.along[i + 1] - given.along[i];
            if tangent[i] + tangent[i + 1] > l {
                let index = if tangent[i] >= tangent[i + 1] {
                    i
                } else {
                    i + 1
                };
                return Err(PathError::CornerTooTight {
                    index,
                    turn_deg: libm::roundf(turn[index].to_degrees()) as i32,
                    radius_mm: libm::roundf(radius) as i32,
                });
            }
        }
        let mut out = [[0.0f32; 2]; MAX_PATH_POINTS];
        let mut len = 0;
        let mut push = |p: [f32; 2]| {
            if len < MAX_PATH_POINTS {
                out[len] = p;
            }
            len += 1;
        };
        push(given.points[0]);
        for i in 1..n - 1 {
            let p = given.points[i];
            if tangent[i] == 0.0 {
                push(p);
                continue;
            }
            let u = unit(given.points[i - 1], p);
            let v = unit(p, given.points[i + 1]);
            let t = tangent[i];
            let start = [p[0] - t * u[0], p[1] - t * u[1]];
            // The arc's centre is `radius` to the side it turns to.
            let side = if turn[i] > 0.0 { 1.0 } else { -1.0 };
            let centre = [
                start[0] - side * radius * u[1],
                start[1] + side * radius * u[0],
            ];
            let steps = libm::ceilf(radius * turn[i].abs() / ARC_STEP).max(1.0) as usize;
            let (r0x, r0y) = (start[0] - centre[0], start[1] - centre[1]);
            push(start);
            for k in 1..steps {
                let a = turn[i] * k as f32 / steps as f32;
                let (s, c) = (libm::sinf(a), libm::cosf(a));
                push([centre[0] + c * r0x - s * r0y, centre[1] + s * r0x + c * r0y]);
            }
            push([p[0] + t * v[0], p[1] + t * v[1]]);
        }
        push(given.points[n - 1]);
        if len > MAX_PATH_POINTS {
            return Err(PathError::TooManyRounded { len });
        }
        // An arc ending exactly where the next begins (both using all of a segment) would repeat
        // a point; drop the repeat.
        let mut kept = 0;
        for i in 0..len {
            if kept > 0 && dist(out[kept - 1], out[i]) <= 1e-3 {
                continue;
            }
            out[kept] = out[i];
            kept += 1;
        }
        Path::new(&out[..kept])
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

fn dist(a: [f32; 2], b: [f32; 2]) -> f32 {
    libm::hypotf(b[0] - a[0], b[1] - a[1])
}

/// The unit vector from `a` toward `b` (distinct points).
fn unit(a: [f32; 2], b: [f32; 2]) -> [f32; 2] {
    let d = dist(a, b);
    [(b[0] - a[0]) / d, (b[1] - a[1]) / d]
}
