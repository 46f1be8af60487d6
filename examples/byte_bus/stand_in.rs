//! The stand-in base's body and world, which a real robot would not need: a disc-shaped
//! synchro-drive base whose two axes follow trapezoidal velocity profiles, a ring of radial
//! bumper plungers and a sonar ring, in front of a box too heavy to move. Kinematic only: the
//! base never penetrates the box; an axis held back by it stalls.

use std::f32::consts::PI;

use mobot_core::bus::{Axis, Direction, Drive};

/// The body's radius, mm (TOMMY's 305 mm across).
pub const RADIUS: f32 = 152.5;
/// Bumper switches, evenly round the ring; switch `i` at bearing `−180° + (i + ½)·360°/n`.
pub const SWITCHES: usize = 12;
/// Plunger travel δ, mm: `R (1/cos(π/n + 3°) − 1)`, so a closed front pair means |θ| ≤ 3°.
pub const TRAVEL: f32 = 7.85;
/// Sonar units, evenly round, unit 0 facing forward.
pub const SONARS: usize = 12;
/// Sonar range limits, mm from the rim.
pub const SONAR_RANGE: (f32, f32) = (150.0, 6000.0);
/// A held-back axis stalls after this long, s (the module's impediment detector).
pub const STALL_AFTER: f32 = 0.05;

/// The angle the front pair closes within: `acos(R/(R + δ)) − π/n`, degrees.
pub fn align_bound() -> f32 {
    ((RADIUS / (RADIUS + TRAVEL)).acos() - PI / SWITCHES as f32).to_degrees()
}

/// Bearing of switch `i`, degrees.
pub fn switch_bearing(i: usize) -> f32 {
    -180.0 + (i as f32 + 0.5) * 360.0 / SWITCHES as f32
}

/// Bearing of sonar `i`, degrees.
pub fn sonar_bearing(i: usize) -> f32 {
    let b = i as f32 * 360.0 / SONARS as f32;
    if b > 180.0 { b - 360.0 } else { b }
}

/// An axis-aligned box, mm.
#[derive(Clone, Copy, Debug)]
pub struct FixedBox {
    /// Its lower-left corner.
    pub min: [f32; 2],
    /// Its upper-right corner.
    pub max: [f32; 2],
}

impl FixedBox {
    /// Distance from `p` to the box (0 inside).
    pub fn distance(&self, p: [f32; 2]) -> f32 {
        let dx = (self.min[0] - p[0]).max(p[0] - self.max[0]).max(0.0);
        let dy = (self.min[1] - p[1]).max(p[1] - self.max[1]).max(0.0);
        dx.hypot(dy)
    }

    /// Where a ray from `p` along the unit vector `u` enters the box, if it does (slab test).
    pub fn ray(&self, p: [f32; 2], u: [f32; 2]) -> Option<f32> {
        let (mut near, mut far) = (0.0f32, f32::INFINITY);
        for k in 0..2 {
            if u[k].abs() < 1e-9 {
                if p[k] < self.min[k] || p[k] > self.max[k] {
                    return None;
                }
                continue;
            }
            let (a, b) = ((self.min[k] - p[k]) / u[k], (self.max[k] - p[k]) / u[k]);
            near = near.max(a.min(b));
            far = far.min(a.max(b));
        }
        (near <= far).then_some(near)
    }
}

/// One axis's servo, in axis units (mm or degrees).
#[derive(Clone, Copy, Debug, Default)]
pub struct ServoAxis {
    /// What it was last told; `None` once stopped.
    pub drive: Option<Drive>,
    /// Travel since the last start.
    pub position: f32,
    /// Velocity now.
    pub velocity: f32,
    /// The impediment detector fired (and stopped the motor).
    pub stalled: bool,
    /// A distance move completed.
    pub done: bool,
    /// Speed, acceleration, torque limit as written (NaN until written).
    pub params: [f32; 3],
    held_back: f32,
}

impl ServoAxis {
    /// Starts a motion.
    pub fn start(&mut self, drive: Drive) {
        *self = ServoAxis {
            drive: Some(drive),
            params: self.params,
            velocity: self.velocity,
            ..ServoAxis::default()
        };
    }

    /// The velocity it wants now.
    fn target(&mut self) -> f32 {
        let [speed, accel, _] = self.params;
        match self.drive {
            Some(Drive::Velocity(Direction::Forward)) => speed,
            Some(Drive::Velocity(Direction::Reverse)) => -speed,
            Some(Drive::Distance(d)) => {
                let left = d - self.position;
                if left.abs() < 0.01 {
                    self.done = true;
                    self.drive = None;
                    return 0.0;
                }
                left.signum() * speed.min((2.0 * accel * left.abs()).sqrt())
            }
            Some(Drive::Compliant) | None => 0.0,
        }
    }

    /// The velocity after `dt` s, by the acceleration limit.
    fn ramp(&mut self, dt: f32) -> f32 {
        let target = self.target();
        let step = self.params[1] * dt;
        self.velocity += (target - self.velocity).clamp(-step, step);
        self.velocity
    }
}

/// The base and its world.
pub struct StandIn {
    /// Centre, mm, and heading, degrees, in the world.
    pub pose: [f32; 3],
    /// Where it was switched on (odometry's origin).
    pub origin: [f32; 3],
    /// Translation and rotation.
    pub axes: [ServoAxis; 2],
    /// The box in front of it.
    pub obstacle: FixedBox,
    /// Microseconds since power-on.
    pub time_us: u64,
    /// LED colours (codes).
    pub leds: [u8; 2],
}

impl StandIn {
    /// A base at `pose` before `obstacle`, its parameters unset.
    pub fn new(pose: [f32; 3], obstacle: FixedBox) -> StandIn {
        let mut axes = [ServoAxis::default(); 2];
        for a in &mut axes {
            a.params = [f32::NAN; 3];
        }
        StandIn {
            pose,
            origin: pose,
            axes,
            obstacle,
            time_us: 0,
            leds: [0; 2],
        }
    }

    /// Advances time by `dt` seconds in 1 ms steps.
    pub fn advance(&mut self, dt: f32) {
        let steps = (dt / 0.001).round().max(1.0) as u32;
        for _ in 0..steps {
            self.step(dt / steps as f32);
        }
        self.time_us += (dt * 1e6).round() as u64;
    }

    fn step(&mut self, dt: f32) {
        let [x, y, h] = self.pose;
        let t = &mut self.axes[Axis::Translation.index()];
        if t.params.iter().all(|p| p.is_finite()) {
            let v = t.ramp(dt);
            let (s, c) = h.to_radians().sin_cos();
            let next = [x + v * dt * c, y + v * dt * s];
            if self.obstacle.distance(next) >= RADIUS {
                self.pose[0] = next[0];
                self.pose[1] = next[1];
                t.position += v * dt;
                t.held_back = 0.0;
            } else {
                // The box holds it: the motor pushes on, the speed cannot be kept.
                t.velocity = 0.0;
                if t.drive.is_some() && t.target() != 0.0 {
                    t.held_back += dt;
                    if t.held_back >= STALL_AFTER {
                        t.stalled = true;
                        t.drive = None;
                    }
                }
            }
        }
        let r = &mut self.axes[Axis::Rotation.index()];
        if r.params.iter().all(|p| p.is_finite()) {
            // A disc turning in place never meets the box.
            let w = r.ramp(dt);
            r.position += w * dt;
            self.pose[2] += w * dt;
        }
    }

    /// The switches compressed: a plunger is pressed when the box lies on its stroke, from the
    /// rim out to `RADIUS + TRAVEL`.
    pub fn bumpers(&self) -> u32 {
        let mut mask = 0;
        for i in 0..SWITCHES {
            let (s, c) = (self.pose[2] + switch_bearing(i)).to_radians().sin_cos();
            let pressed = (0..=8).any(|k| {
                let d = RADIUS + TRAVEL * k as f32 / 8.0;
                self.obstacle
                    .distance([self.pose[0] + d * c, self.pose[1] + d * s])
                    == 0.0
            });
            if pressed {
                mask |= 1 << i;
            }
        }
        mask
    }

    /// Sonar `i`'s range from the rim, mm, or `None` (no echo within its limits).
    pub fn sonar(&self, i: usize) -> Option<f32> {
        let (s, c) = (self.pose[2] + sonar_bearing(i)).to_radians().sin_cos();
        let hit = self.obstacle.ray([self.pose[0], self.pose[1]], [c, s])? - RADIUS;
        (SONAR_RANGE.0..=SONAR_RANGE.1)
            .contains(&hit)
            .then_some(hit)
    }

    /// The pose since power-on (exact: this stand-in's encoders do not slip).
    pub fn odometry(&self) -> [f32; 3] {
        let [x0, y0, h0] = self.origin;
        let (s, c) = h0.to_radians().sin_cos();
        let (dx, dy) = (self.pose[0] - x0, self.pose[1] - y0);
        [c * dx + s * dy, -s * dx + c * dy, self.pose[2] - h0]
    }
}
