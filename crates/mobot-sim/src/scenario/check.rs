//! The checks beyond types: finite and positive numbers in their ranges, unique names, shapes
//! with the keys they need, goals that name an object of the file.

use std::collections::HashSet;
use std::ops::Range;

use toml::Spanned;

use super::source::Source;
use super::{
    Follow, Goal, ObjectEntry, Params, Program, RobotEntry, Scenario, ScenarioError, ShapeEntry,
    WallEntry, WorldEntry, raw,
};
use crate::limits::{self, Exact, SIZE};

/// The checks beyond types: finite and positive numbers, unique names, shapes with the keys they
/// need, goals that name an object of the file.
pub(super) struct Check<'a> {
    pub(super) src: Source<'a>,
    /// Byte offsets of the text's line ends.
    pub(super) newlines: Vec<usize>,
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

    pub(super) fn scenario(&self, raw: raw::Scenario) -> Result<Scenario, ScenarioError> {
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
