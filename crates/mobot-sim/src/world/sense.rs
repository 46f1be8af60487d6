//! Sampling each robot's sensors after a physics step: the bumper switches (ray casts along each
//! stroke) and the sonar units, on the robot's own schedule in physics steps.

use mobot_core::bus::BumperMask;
use rapier2d_f64::math::Vector as RVec;
use rapier2d_f64::prelude::*;

use super::World;
use crate::robot::RobotSpec;

/// When a robot's sensors sample, in physics steps: its spec's periods divided by the step
/// length once (when the robot is added or the rate changes) instead of at every step.
#[derive(Clone, Debug, Default)]
pub(super) struct SenseSchedule {
    /// The bumpers are sampled on steps that are a multiple of this (unless the world says).
    pub(super) bumper_steps: u64,
    /// The sonar ring's period.
    pub(super) sonar_period_steps: u64,
    /// Sonar unit `k` pings on the steps whose remainder modulo the period is `sonar_slots[k]`.
    pub(super) sonar_slots: Vec<u64>,
}

impl SenseSchedule {
    pub(super) fn new(spec: &RobotSpec, dt: f64) -> Self {
        let sonar = &spec.sonar;
        let n = sonar.units.len();
        let period_steps = libm::round(sonar.period / dt).max(1.0) as u64;
        Self {
            bumper_steps: libm::round(spec.bumper_period / dt).max(1.0) as u64,
            sonar_period_steps: period_steps,
            sonar_slots: (0..n)
                .map(|k| (k as u64 * period_steps) / n.max(1) as u64)
                .collect(),
        }
    }
}

impl World {
    /// Samples the sensors of robots in `bodies[from..to]` after a step; `all` samples the
    /// bumpers whatever their period.
    pub(super) fn sense_robots_from(&self, from: usize, to: usize, all: bool) {
        let now = self.instant();
        let dt = self.dt;
        let steps = self.steps;
        for b in &self.bodies[from..to] {
            let Some(module) = &b.robot else { continue };
            let mut m = module.lock().unwrap_or_else(|e| e.into_inner());
            let rb = &self.physics.bodies[b.handle];
            let t = rb.translation();
            let (tx, ty) = (t.x, t.y);
            let r = rb.rotation();
            let (c, s) = (r.cos(), r.sin());
            let to_world = |p: [f64; 2]| [tx + c * p[0] - s * p[1], ty + s * p[0] + c * p[1]];
            let rot = |d: [f64; 2]| [c * d[0] - s * d[1], s * d[0] + c * d[1]];
            let filter = QueryFilter::default()
                .exclude_rigid_body(b.handle)
                .exclude_sensors();
            let schedule = &b.schedule;
            let bumper_steps = self.bumper_steps.unwrap_or(schedule.bumper_steps);
            let mask = if all || steps % bumper_steps == 0 {
                self.bumper_mask(&m.spec, &to_world, &rot, filter)
            } else {
                m.bumpers()
            };
            // Sonar: unit k pings when the step count passes its slot in the ring's period.
            let sonar = &m.spec.sonar;
            let phase = steps % schedule.sonar_period_steps;
            let mut pings: Vec<(usize, Option<f64>)> = Vec::new();
            for (k, (u, &slot)) in sonar.units.iter().zip(&schedule.sonar_slots).enumerate() {
                if phase != slot {
                    continue;
                }
                // The nearest echo across the beam.
                let rays = sonar.beam_rays.max(1);
                let hit = (0..rays)
                    .filter_map(|j| {
                        let f = if rays == 1 {
                            0.0
                        } else {
                            j as f64 / (rays - 1) as f64 - 0.5
                        };
                        let bearing = u.bearing + f * sonar.beam_width;
                        let (sb, cb) = (libm::sin(bearing), libm::cos(bearing));
                        let ray =
                            Ray::new(RVec::from(to_world(u.origin)), RVec::from(rot([cb, sb])));
                        self.physics
                            .cast_ray(&ray, sonar.max_range, true, filter)
                            .map(|(_, toi)| toi)
                            // Echoes inside the blanking range are lost, not the ones behind.
                            .filter(|&r| r >= sonar.min_range)
                    })
                    .fold(None, |best: Option<f64>, r| {
                        Some(best.map_or(r, |b| b.min(r)))
                    });
                pings.push((k, hit));
            }
            m.sense([tx, ty, b.turned], dt, now, mask, &pings);
        }
    }

    /// Which of a robot's switches touch something: each switch is a ray of its travel. One
    /// broad-phase query finds the few colliders near the ring; the rays are cast at those
    /// alone (a query per ray walked the whole tree twelve times).
    pub(super) fn bumper_mask(
        &self,
        spec: &RobotSpec,
        to_world: &impl Fn([f64; 2]) -> [f64; 2],
        rot: &impl Fn([f64; 2]) -> [f64; 2],
        filter: QueryFilter<'_>,
    ) -> BumperMask {
        let rays = spec.switches.iter().map(|sw| {
            let o = to_world(sw.base);
            let d = rot(sw.direction);
            (Ray::new(RVec::from(o), RVec::from(d)), sw.travel)
        });
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for (ray, travel) in rays.clone() {
            for t in [0.0, travel] {
                let p = [ray.origin.x + t * ray.dir.x, ray.origin.y + t * ray.dir.y];
                lo = [lo[0].min(p[0]), lo[1].min(p[1])];
                hi = [hi[0].max(p[0]), hi[1].max(p[1])];
            }
        }
        if !(lo[0] <= hi[0] && lo[1] <= hi[1]) {
            return BumperMask::NONE; // no switches
        }
        // The tree holds the AABBs of the step's start; bodies move far less than this a step.
        const MARGIN: f64 = 0.05;
        let aabb = Aabb::new(
            RVec::from([lo[0] - MARGIN, lo[1] - MARGIN]),
            RVec::from([hi[0] + MARGIN, hi[1] + MARGIN]),
        );
        let query = self.physics.query_pipeline_with_filter(filter);
        let mut near: [Option<&Collider>; 8] = [None; 8];
        let mut count = 0;
        for (_, co) in query.intersect_aabb_conservative(aabb) {
            if count == near.len() {
                // A crowd: fall back to a full query per ray.
                return rays
                    .enumerate()
                    .filter(|(_, (ray, travel))| query.cast_ray(ray, *travel, true).is_some())
                    .fold(BumperMask::NONE, |m, (k, _)| BumperMask(m.0 | (1 << k)));
            }
            near[count] = Some(co);
            count += 1;
        }
        if count == 0 {
            return BumperMask::NONE;
        }
        // A convex shape lies behind the tangent line at its point nearest the robot's centre:
        // a switch whose whole travel stays in front of that line cannot touch it, and needs no
        // ray cast (most of the ring, when the robot presses one face).
        let centre = to_world([0.0, 0.0]);
        let mut tangent: [Option<([f64; 2], [f64; 2])>; 8] = [None; 8];
        for (t, co) in tangent.iter_mut().zip(near[..count].iter().flatten()) {
            if !co.shape().is_convex() {
                continue;
            }
            let proj = co
                .shape()
                .project_point(co.position(), RVec::from(centre), true);
            let c = [proj.point.x, proj.point.y];
            let n = [centre[0] - c[0], centre[1] - c[1]];
            let len = (n[0] * n[0] + n[1] * n[1]).sqrt();
            if !proj.is_inside && len > 1e-6 {
                *t = Some((c, [n[0] / len, n[1] / len]));
            }
        }
        /// Slack for rounding in the geometry: a switch this close to the tangent line is cast anyway.
        const SLACK: f64 = 1e-4;
        rays.enumerate()
            .filter(|(_, (ray, travel))| {
                near[..count].iter().flatten().zip(&tangent).any(|(co, t)| {
                    if let Some((c, n)) = t {
                        let o = [ray.origin.x - c[0], ray.origin.y - c[1]];
                        let ahead = o[0] * n[0] + o[1] * n[1];
                        let towards = -(ray.dir.x * n[0] + ray.dir.y * n[1]);
                        if ahead - travel * towards.max(0.0) > SLACK {
                            return false;
                        }
                    }
                    co.shape()
                        .cast_ray(co.position(), ray, *travel, true)
                        .is_some()
                })
            })
            .fold(BumperMask::NONE, |m, (k, _)| BumperMask(m.0 | (1 << k)))
    }
}
