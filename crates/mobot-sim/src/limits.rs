//! The ranges the world is valid in, and the one check of each value against its range: the
//! scenario loader ([`crate::scenario`], errors naming the key and line) and the Python package
//! (errors naming the argument) both call these functions, so a value one accepts the other
//! accepts too.
//!
//! What the ranges are and why:
//! - **Positions** ([`MAX_COORDINATE`]): every body's reference point (a robot's centre, an
//!   object's frame origin), wall ends, path points and goal points lie within ±16 m of the
//!   origin on each axis at the start, and within [`RUN_MARGIN`] more during a run (a body
//!   beyond it ends the run with [`crate::BlowUpCause::OutOfRange`], [`check_world`]). The
//!   physics runs in f64 (the cores' odometry starts at zero where each robot starts);
//!   `tests/world_range.rs` runs the built-in path following, two-robot push and two-robot
//!   reorientation moved to the edge of this range and gets their outcome at home
//!   (docs/notes/world-range.md has the measurements behind the choice).
//! - **Headings** ([`MAX_HEADING`]): ten turns either way.
//! - **Rates** ([`rates`]): physics 10 Hz to 100 kHz; control 10 Hz up to the physics rate,
//!   which it must divide. A run stops at the first control tick at or after its timeout, so the
//!   slowest control rate bounds how far past it a run can go (0.1 s).
//! - **Masses, sizes, friction, timeouts**: [`MASS`], [`SIZE`], [`FRICTION`], [`TIMEOUT`].
//! - **Counts and file size**: at most [`MAX_BODIES`] robots, objects and walls together, at
//!   most [`MAX_POLYGON_POINTS`] points in a polygon, [`MAX_PATH_POINTS`] in a path, and
//!   scenario files of at most [`MAX_FILE_BYTES`] (checked before parsing, so a huge file cannot
//!   exhaust memory).

use rapier2d_f64::parry::bounding_volume::BoundingVolume;

use crate::error::{BlowUp, BlowUpCause, SimError};
use crate::world::{BodyId, BodyKind, World};

/// A closed range of a number, with what the number is (for the message).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    /// Smallest allowed value.
    pub lo: f64,
    /// Largest allowed value.
    pub hi: f64,
    /// What the number is, e.g. "kilograms".
    pub what: &'static str,
}

impl Range {
    /// `x` if it is finite and in the range, else why not.
    pub fn check(&self, x: f64) -> Result<f64, String> {
        if !x.is_finite() {
            return Err(format!("must be a finite number, got {x}"));
        }
        if (self.lo..=self.hi).contains(&x) {
            Ok(x)
        } else {
            Err(format!(
                "must be between {} and {} ({}), got {x}",
                self.lo, self.hi, self.what
            ))
        }
    }
}

/// Largest coordinate of a position, mm, on either axis (the world's valid range).
pub const MAX_COORDINATE: f64 = 16_000.0;
/// How far beyond [`MAX_COORDINATE`] a body may move during a run, mm (something placed at the
/// edge must be able to move: robots reorienting a couch there circle more than 1 m past
/// its centre); beyond it the run ends ([`check_world`]).
pub const RUN_MARGIN: f64 = 4000.0;
/// Largest heading, degrees, either way (ten turns).
pub const MAX_HEADING: f64 = 3600.0;
/// Physics steps per second.
pub const PHYSICS_HZ: Range = Range {
    lo: 10.0,
    hi: 100_000.0,
    what: "physics steps per second",
};
/// Control ticks per second (also: must divide the physics rate, see [`rates`]).
pub const CONTROL_HZ: Range = Range {
    lo: 10.0,
    hi: 100_000.0,
    what: "control ticks per second",
};
/// Masses, kg: from a gram to ten tonnes.
pub const MASS: Range = Range {
    lo: 0.001,
    hi: 10_000.0,
    what: "kilograms",
};
/// Friction coefficients: rubber on concrete is about 1; above 5 is no floor or surface.
pub const FRICTION: Range = Range {
    lo: 0.0,
    hi: 5.0,
    what: "a friction coefficient",
};
/// Sizes (box sides, wall thickness), mm: 1 mm to 100 m.
pub const SIZE: Range = Range {
    lo: 1.0,
    hi: 100_000.0,
    what: "millimetres",
};
/// Goal timeouts, simulated seconds (up to a day).
pub const TIMEOUT: Range = Range {
    lo: 0.001,
    hi: 86_400.0,
    what: "simulated seconds",
};
/// Most robots, objects and walls in one world.
pub const MAX_BODIES: usize = 1000;
/// Most vertices of a polygon (ear clipping a concave one is cubic in the count).
pub const MAX_POLYGON_POINTS: usize = 256;
/// Most points of a path (a goal's or a Steerer's).
pub const MAX_PATH_POINTS: usize = 100_000;
/// Largest scenario file, bytes (4 MiB).
pub const MAX_FILE_BYTES: usize = 4 << 20;

/// A coordinate of a position, mm.
pub fn coordinate(x: f64) -> Result<f64, String> {
    if !x.is_finite() {
        return Err(format!("must be a finite number, got {x}"));
    }
    if x.abs() <= MAX_COORDINATE {
        Ok(x)
    } else {
        Err(format!(
            "must be within ±{MAX_COORDINATE} mm of the origin (the world's valid range), got {x}"
        ))
    }
}

/// A position `[x, y]`, mm.
pub fn position(p: [f64; 2]) -> Result<[f64; 2], String> {
    coordinate(p[0])?;
    coordinate(p[1])?;
    Ok(p)
}

/// A heading, degrees.
pub fn heading(deg: f64) -> Result<f64, String> {
    if !deg.is_finite() {
        return Err(format!("must be a finite number, got {deg}"));
    }
    if deg.abs() <= MAX_HEADING {
        Ok(deg)
    } else {
        Err(format!(
            "a heading must be within ±{MAX_HEADING} degrees, got {deg}"
        ))
    }
}

/// A pose `[x mm, y mm, heading degrees]`.
pub fn pose(p: [f64; 3]) -> Result<[f64; 3], String> {
    position([p[0], p[1]])?;
    heading(p[2])?;
    Ok(p)
}

/// An offset in a body's own frame (a centre of friction, a polygon's vertex), mm.
pub fn offset(p: [f64; 2]) -> Result<[f64; 2], String> {
    for x in p {
        if !x.is_finite() {
            return Err(format!("must be a finite number, got {x}"));
        }
        if x.abs() > SIZE.hi {
            return Err(format!(
                "must be within ±{} mm of the body's origin, got {x}",
                SIZE.hi
            ));
        }
    }
    Ok(p)
}

/// The physics and control rates; the physics steps per control tick. `Err` names the rate
/// that is wrong (`"physics_hz"` or `"control_hz"`) and why.
pub fn rates(physics_hz: f64, control_hz: f64) -> Result<u64, (&'static str, String)> {
    PHYSICS_HZ
        .check(physics_hz)
        .map_err(|m| ("physics_hz", m))?;
    CONTROL_HZ
        .check(control_hz)
        .map_err(|m| ("control_hz", m))?;
    let ratio = physics_hz / control_hz;
    if ratio < 1.0 || (ratio - ratio.round()).abs() > 1e-9 {
        return Err((
            "control_hz",
            format!(
                "the control rate ({control_hz} Hz) must divide the physics rate ({physics_hz} Hz)"
            ),
        ));
    }
    Ok(ratio.round() as u64)
}

/// A path of at least `least` points, each a position in range, going somewhere.
pub fn path(points: &[[f64; 2]], least: usize) -> Result<(), String> {
    if points.len() < least {
        return Err(format!(
            "needs at least {least} points, got {}",
            points.len()
        ));
    }
    if points.len() > MAX_PATH_POINTS {
        return Err(format!(
            "has {} points; a path may have at most {MAX_PATH_POINTS}",
            points.len()
        ));
    }
    for (i, p) in points.iter().enumerate() {
        position(*p).map_err(|m| format!("point {i}: {m}"))?;
    }
    let length: f64 = points
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .sum();
    if points.len() >= 2 && length < SIZE.lo {
        return Err(format!(
            "the path has no length (its points are all the same): it must go at least {} mm",
            SIZE.lo
        ));
    }
    Ok(())
}

/// A box's width and depth, mm.
pub fn box_size(s: [f64; 2]) -> Result<[f64; 2], String> {
    if s.iter().any(|x| !x.is_finite()) {
        return Err(format!("width and depth must be finite numbers, got {s:?}"));
    }
    if s.iter().any(|x| !(SIZE.lo..=SIZE.hi).contains(x)) {
        return Err(format!(
            "width and depth must be between {} and {} mm, got {s:?}",
            SIZE.lo, SIZE.hi
        ));
    }
    if s[0].max(s[1]) > 1000.0 * s[0].min(s[1]) {
        return Err(format!(
            "a box at most 1000 times longer than wide, got {s:?}"
        ));
    }
    Ok(s)
}

/// A wall's ends, mm: apart by at least the smallest size.
pub fn wall_ends(start: [f64; 2], end: [f64; 2]) -> Result<(), String> {
    if (end[0] - start[0]).hypot(end[1] - start[1]) < SIZE.lo {
        return Err(format!(
            "a wall's ends must be at least {} mm apart",
            SIZE.lo
        ));
    }
    Ok(())
}

/// A polygon's vertices, in its object's frame, mm.
pub fn polygon(points: &[[f64; 2]]) -> Result<(), String> {
    if points.len() < 3 {
        return Err(format!("needs at least 3 points, got {}", points.len()));
    }
    if points.len() > MAX_POLYGON_POINTS {
        return Err(format!(
            "has {} points; a polygon may have at most {MAX_POLYGON_POINTS} (its convex pieces \
             and floor support are computed from every vertex)",
            points.len()
        ));
    }
    for (i, p) in points.iter().enumerate() {
        offset(*p).map_err(|m| format!("point {i}: {m}"))?;
    }
    Ok(())
}

/// How many bodies a world may hold: `n` is the count with the new ones.
pub fn body_count(n: usize) -> Result<usize, String> {
    if n <= MAX_BODIES {
        Ok(n)
    } else {
        Err(format!(
            "{n} robots, objects and walls: a world holds at most {MAX_BODIES}"
        ))
    }
}

/// A scenario file's size, bytes.
pub fn file_size(bytes: usize) -> Result<(), String> {
    if bytes <= MAX_FILE_BYTES {
        Ok(())
    } else {
        Err(format!(
            "the file is larger than {MAX_FILE_BYTES} bytes ({} MiB), the most a scenario file \
             may have",
            MAX_FILE_BYTES >> 20
        ))
    }
}

/// Every moving body of `world` within the valid range; else the first one outside it, as a
/// blow-up (the run ends rather than go on where the physics is not valid).
pub fn check_world(world: &World) -> Result<(), SimError> {
    for id in world.body_ids() {
        if world.kind(id)? == BodyKind::Wall {
            continue;
        }
        let p = world.pose(id)?;
        let (x, y) = (p.x * 1000.0, p.y * 1000.0);
        let limit = MAX_COORDINATE + RUN_MARGIN;
        if x.abs() > limit || y.abs() > limit {
            return Err(SimError::BlowUp(BlowUp {
                body: id,
                name: world.name(id)?.to_string(),
                step: world.steps(),
                cause: BlowUpCause::OutOfRange {
                    x_mm: x,
                    y_mm: y,
                    limit_mm: limit,
                },
            }));
        }
    }
    Ok(())
}

/// The deepest overlap, if deeper than `tolerance` metres, of body `new` of `probe` with any of
/// the first `before` bodies of `world` (walls may meet walls): the check that refuses a start
/// in which bodies interpenetrate. The loader adds a body and checks it against those before it
/// (`probe` is `world`); the Python package first builds the body alone in a scratch world
/// (`probe`), so that a refused body is never added.
pub fn overlap(
    world: &World,
    before: usize,
    probe: &World,
    new: BodyId,
    tolerance: f64,
) -> Result<Option<(BodyId, f64)>, SimError> {
    let new_is_wall = probe.kind(new)? == BodyKind::Wall;
    let handles = |w: &World| -> Vec<_> { w.rapier().bodies.iter().map(|(h, _)| h).collect() };
    let (ours, theirs) = (handles(world), handles(probe));
    let probe_colliders: Vec<&rapier2d_f64::geometry::Collider> = probe.rapier().bodies
        [theirs[new.0]]
        .colliders()
        .iter()
        .map(|&c| &probe.rapier().colliders[c])
        .collect();
    let boxes: Vec<_> = probe_colliders.iter().map(|c| c.compute_aabb()).collect();
    for (i, &h) in ours.iter().enumerate().take(before) {
        let id = BodyId(i);
        if new_is_wall && world.kind(id)? == BodyKind::Wall {
            continue;
        }
        let mut deepest = 0.0f64;
        for &c in world.rapier().bodies[h].colliders() {
            let c = &world.rapier().colliders[c];
            let aabb = c.compute_aabb();
            for (p, b) in probe_colliders.iter().zip(&boxes) {
                if !aabb.intersects(b) {
                    continue;
                }
                let contact = rapier2d_f64::parry::query::contact(
                    c.position(),
                    c.shape(),
                    p.position(),
                    p.shape(),
                    0.0,
                );
                if let Ok(Some(k)) = contact {
                    deepest = deepest.max(-k.dist);
                }
            }
        }
        if deepest > tolerance {
            return Ok(Some((id, deepest)));
        }
    }
    Ok(None)
}

/// Exactly `N` numbers, as a scenario file gives a pose, a size or a point: toml's own reader of
/// a fixed-size array ignores the elements after the `N`th; this refuses them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Exact<const N: usize>(pub [f64; N]);

impl<'de, const N: usize> serde::Deserialize<'de> for Exact<N> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        use serde::de::{Error, IgnoredAny, SeqAccess, Visitor};
        struct Numbers<const N: usize>;
        impl<'de, const N: usize> Visitor<'de> for Numbers<N> {
            type Value = Exact<N>;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, "an array of length {N} (numbers)")
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Exact<N>, A::Error> {
                let mut out = [0.0; N];
                for (i, x) in out.iter_mut().enumerate() {
                    *x = seq
                        .next_element()?
                        .ok_or_else(|| Error::invalid_length(i, &self))?;
                }
                let mut n = N;
                while seq.next_element::<IgnoredAny>()?.is_some() {
                    n += 1;
                }
                if n > N {
                    return Err(Error::invalid_length(n, &self));
                }
                Ok(Exact(out))
            }
        }
        d.deserialize_seq(Numbers::<N>)
    }
}

/// The points of a list of [`Exact`] pairs.
pub fn points(v: &[Exact<2>]) -> Vec<[f64; 2]> {
    v.iter().map(|p| p.0).collect()
}
