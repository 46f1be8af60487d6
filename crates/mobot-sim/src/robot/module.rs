//! A robot's modules as the world steps them: the wheels' and servos' impulses each physics
//! step ([`RobotModule::actuate`]), then the sensors ([`RobotModule::sense`]).
//!
//! # Encoders, odometry, axis status
//!
//! The axes' `position` and `velocity` come from the encoders, as on the real motion controller:
//! each physics step the true travel along the heading `Δs` and the true turn `Δθ` are read with
//! a per-robot scale error (drawn once), and random-walk noise with the variance of the travel is
//! added once per [`EncoderNoise::period`](super::EncoderNoise::period); the result is integrated. A `'by` move
//! therefore stops when the *encoders* say it covered the distance; ground truth is the world's
//! [`World::pose`](crate::World::pose). Encoders see no sideways slip.
//!
//! # Bumpers and sonar
//!
//! Once per [`RobotSpec::bumper_period`](super::RobotSpec::bumper_period) (on the physics step that ends it) each switch ray-casts
//! its stroke (rapier scene query, the robot's own body excluded) and is closed if anything lies
//! on it. Each sonar unit, in turn within its ring's period, casts [`SonarSpec::beam_rays`](super::SonarSpec::beam_rays) rays
//! across its beam and reads the nearest hit beyond its minimum range, with Gaussian range
//! noise; other units keep their last reading.

use std::sync::{Mutex, MutexGuard};

use mobot_core::bus::{Axis, BumperMask, Color, Param, ParamKind};
use mobot_core::units::Instant;

use super::servo::{AxisState, Mode, servo};
use super::spec::RobotSpec;
use crate::rng::SeededStream;

/// A robot's modules: what the world and the robot's [`SimBus`] share.
#[derive(Debug)]
pub(crate) struct RobotModule {
    pub(crate) spec: RobotSpec,
    pub(super) params: [Option<f32>; Param::COUNT],
    pub(super) resets: u32,
    pub(super) axes: [AxisState; 2],
    pub(super) bumpers: BumperMask,
    pub(super) sonar: Vec<Option<f64>>,
    pub(super) now: Instant,
    pub(super) buttons: u32,
    pub(super) leds: Vec<Color>,
    /// Dead-reckoned pose: x, y (m), heading (rad, unwrapped).
    pub(super) odometry: [f64; 3],
    /// Encoder scale factors (1 + error) of translation and rotation.
    pub(super) scale: [f64; 2],
    pub(super) encoder_rng: SeededStream,
    pub(super) sonar_rng: SeededStream,
    /// Ground truth at the last sample: x, y (m), unwrapped rotation since insertion (rad).
    pub(super) last_truth: [f64; 3],
    /// The heading at insertion (rad), to which the unwrapped rotation is added.
    pub(super) heading0: f64,
    /// |travel| and |turn| since the last draw of the encoders' random walks, and the time.
    pub(super) walk_pending: [f64; 3],
}

/// Per-robot stream labels (the robot's body index is mixed in).
const ENCODER_STREAM: u64 = 0x0E4C_0000_0000_0000;
const SONAR_STREAM: u64 = 0x050A_0000_0000_0000;

pub(super) fn lock(m: &Mutex<RobotModule>) -> MutexGuard<'_, RobotModule> {
    // A panic while holding the lock cannot leave the plain-data state half-updated in a way
    // that matters more than the panic itself; keep going.
    m.lock().unwrap_or_else(|e| e.into_inner())
}

impl RobotModule {
    /// `truth` is the pose at insertion: x, y (m), heading (rad).
    pub(crate) fn new(
        spec: RobotSpec,
        seed: u64,
        index: usize,
        truth: [f64; 3],
        now: Instant,
    ) -> Self {
        let mut encoder_rng = SeededStream::derive(seed, ENCODER_STREAM ^ index as u64);
        let sonar_rng = SeededStream::derive(seed, SONAR_STREAM ^ index as u64);
        let sigma = spec.encoder_noise.scale_sigma;
        let scale = [
            1.0 + sigma * encoder_rng.gaussian(),
            1.0 + sigma * encoder_rng.gaussian(),
        ];
        Self {
            params: [None; Param::COUNT],
            resets: 0,
            axes: [AxisState::default(); 2],
            bumpers: BumperMask::NONE,
            sonar: vec![None; spec.sonar.units.len()],
            now,
            buttons: 0,
            leds: vec![Color::Off; spec.leds as usize],
            odometry: [0.0; 3],
            scale,
            encoder_rng,
            sonar_rng,
            last_truth: [truth[0], truth[1], 0.0],
            heading0: truth[2],
            walk_pending: [0.0; 3],
            spec,
        }
    }

    pub(super) fn param_si(&self, axis: Axis, kind: ParamKind) -> f64 {
        let i = Param::new(axis, kind).index();
        let raw = self.params[i].unwrap_or(self.spec.power_on[i]) as f64;
        let raw = if raw.is_finite() { raw.abs() } else { 0.0 };
        match (axis, kind) {
            (Axis::Translation, ParamKind::Torque) => raw * self.spec.newtons_per_unit,
            (Axis::Rotation, ParamKind::Torque) => raw * self.spec.newton_metres_per_unit,
            (Axis::Translation, _) => raw * 1e-3,
            (Axis::Rotation, _) => raw.to_radians(),
        }
    }

    pub(super) fn units_per_si(&self, axis: Axis) -> (f64, f64) {
        // (status units per SI unit, torque units per SI effort)
        match axis {
            Axis::Translation => (1e3, 1.0 / self.spec.newtons_per_unit),
            Axis::Rotation => (
                180.0 / core::f64::consts::PI,
                1.0 / self.spec.newton_metres_per_unit,
            ),
        }
    }

    /// One physics step of the wheels and servos. `heading` is (cos θ, sin θ); `vel` the body's
    /// (vx, vy, ω) now; `ext` an external force and torque acting on it; `contact` what the
    /// contacts added to (vx, vy, ω) in the last step (they add it again in this step's solve,
    /// after these impulses). Returns the velocity after the wheels' and motors' impulses.
    pub(crate) fn actuate(
        &mut self,
        heading: [f64; 2],
        vel: [f64; 3],
        ext: [f64; 3],
        contact: [f64; 3],
        dt: f64,
        g: f64,
    ) -> [f64; 3] {
        let (c, s) = (heading[0], heading[1]);
        let m = self.spec.mass;
        let inertia = self.spec.inertia;
        let vx = vel[0] + dt * ext[0] / m;
        let vy = vel[1] + dt * ext[1] / m;
        let w = vel[2] + dt * ext[2] / inertia;
        // Robot frame: along the heading and to its left.
        let v_along = c * vx + s * vy;
        let v_side = -s * vx + c * vy;
        // Sideways: the wheels hold up to their friction limit, against the motion and the
        // contacts' push together (the contacts add `contact_side` again in this step's solve,
        // after this impulse), as an object's floor friction is solved: a side load the grip
        // can hold leaves the robot still. (Against the motion alone, such a load crept the
        // robot sideways by F·dt/m a step.)
        let contact_side = -s * contact[0] + c * contact[1];
        let j_max = self.spec.wheel_grip * m * g * dt;
        let j_side = (-m * (v_side + contact_side)).clamp(-j_max, j_max);
        let v_side = v_side + j_side / m;
        let debounce = self.spec.stall_debounce;
        let mut out = [0.0; 2];
        for (i, axis) in Axis::ALL.into_iter().enumerate() {
            let speed = self.param_si(axis, ParamKind::Speed);
            let accel = self.param_si(axis, ParamKind::Accel);
            let limit = self.param_si(axis, ParamKind::Torque);
            let (v, inertia, scale) = match axis {
                Axis::Translation => (v_along, m, self.scale[0]),
                Axis::Rotation => (w, inertia, self.scale[1]),
            };
            // The servo regulates what its encoder measures.
            let measured = v * scale;
            let effort = servo(
                &mut self.axes[i],
                speed,
                accel,
                limit,
                measured,
                inertia,
                dt,
                debounce,
            );
            out[i] = v + dt * effort / inertia;
        }
        let (v_along, mut w) = (out[0], out[1]);
        // Turning: the treads' scrub is Coulomb friction up to `turn_scrub` against the motor's
        // torque and the contacts' together (the contacts add `contact[2]` again in this
        // step's solve, after these impulses), as an object's floor friction is solved: a
        // contact torque the scrub can hold leaves the heading still. (Against the spin before
        // the contacts only, such a torque crept the heading by τ·dt/I a step, unseen by the
        // servo.) A ring robot has no scrub and turns freely.
        let k_max = self.spec.turn_scrub * dt;
        if k_max > 0.0 {
            w += (-inertia * (w + contact[2])).clamp(-k_max, k_max) / inertia;
        }
        [c * v_along - s * v_side, s * v_along + c * v_side, w]
    }

    /// Samples the sensors after a physics step: encoders (from the true motion since the last
    /// sample), odometry, bumper switches, sonar readings, clock. `truth` is x, y (m) and the
    /// unwrapped rotation since insertion (rad).
    pub(crate) fn sense(
        &mut self,
        truth: [f64; 3],
        dt: f64,
        now: Instant,
        bumpers: BumperMask,
        sonar: &[(usize, Option<f64>)],
    ) {
        let [x0, y0, t0] = self.last_truth;
        let [x1, y1, t1] = truth;
        let mid = self.heading0 + 0.5 * (t0 + t1);
        let (sin_mid, cos_mid) = libm::sincos(mid);
        let ds = (x1 - x0) * cos_mid + (y1 - y0) * sin_mid;
        let dth = t1 - t0;
        let n = self.spec.encoder_noise;
        let mut ds_enc = ds * self.scale[0];
        let mut dth_enc = dth * self.scale[1];
        // The random walks, drawn once per `period` with the variance of the travel in it.
        let p = &mut self.walk_pending;
        p[0] += ds.abs();
        p[1] += dth.abs();
        p[2] += dt;
        if p[2] >= n.period - 0.5 * dt {
            let noisy = n.translation_walk != 0.0 || n.rotation_walk != 0.0 || n.drift_walk != 0.0;
            if noisy {
                let (g1, g2, g3) = (
                    self.encoder_rng.gaussian(),
                    self.encoder_rng.gaussian(),
                    self.encoder_rng.gaussian(),
                );
                ds_enc += n.translation_walk * libm::sqrt(p[0]) * g1;
                dth_enc +=
                    n.rotation_walk * libm::sqrt(p[1]) * g2 + n.drift_walk * libm::sqrt(p[0]) * g3;
            }
            *p = [0.0; 3];
        }
        self.last_truth = truth;
        let [ox, oy, oth] = self.odometry;
        let (sin_h, cos_h) = libm::sincos(oth + 0.5 * dth_enc);
        self.odometry = [ox + ds_enc * cos_h, oy + ds_enc * sin_h, oth + dth_enc];
        for (i, (d, v)) in [
            (ds_enc, ds / dt * self.scale[0]),
            (dth_enc, dth / dt * self.scale[1]),
        ]
        .into_iter()
        .enumerate()
        {
            let a = &mut self.axes[i];
            a.position += d;
            a.velocity = v;
            if let Mode::Distance(target) = a.mode {
                if (target - a.position) * target.signum() <= 0.0 {
                    a.done = true;
                    a.mode = Mode::Hold;
                    a.v_ref = 0.0;
                    a.bias = 0.0;
                }
            }
        }
        self.bumpers = bumpers;
        for &(i, r) in sonar {
            let noisy = r.map(|r| r * (1.0 + self.spec.sonar.noise * self.sonar_rng.gaussian()));
            if let Some(slot) = self.sonar.get_mut(i) {
                *slot = noisy;
            }
        }
        self.now = now;
    }

    /// Makes `truth` (x, y, unwrapped rotation) the encoders' reference after a teleport, the
    /// unwrapped rotation counting from `heading0`.
    pub(crate) fn reanchor(&mut self, truth: [f64; 3], heading0: f64) {
        self.last_truth = truth;
        self.heading0 = heading0;
    }

    /// The bumper switches as last sampled.
    pub(crate) fn bumpers(&self) -> BumperMask {
        self.bumpers
    }

    pub(super) fn reset_module(&mut self) {
        self.params = [None; Param::COUNT];
        self.resets += 1;
        for a in &mut self.axes {
            a.mode = Mode::Hold;
            a.v_ref = 0.0;
            a.bias = 0.0;
        }
    }

    pub(crate) fn hash_into(&self, h: &mut impl FnMut(u64)) {
        for a in &self.axes {
            for x in [
                a.position,
                a.velocity,
                a.v_ref,
                a.bias,
                a.motor.effort,
                a.motor.saturated_for,
            ] {
                h(x.to_bits());
            }
            let (tag, arg) = match a.mode {
                Mode::Hold => (0, 0.0),
                Mode::Velocity(s) => (1, s),
                Mode::Distance(d) => (2, d),
                Mode::Compliant => (3, 0.0),
            };
            h(tag);
            h(arg.to_bits());
            h(u64::from(a.stalled) | u64::from(a.done) << 1);
        }
        for p in self.params {
            h(p.map_or(u64::MAX, |v| u64::from(v.to_bits())));
        }
        h(u64::from(self.resets));
        for x in self.scale.into_iter().chain(self.last_truth) {
            h(x.to_bits());
        }
        for r in &self.sonar {
            h(r.map_or(u64::MAX, f64::to_bits));
        }
        for c in &self.leds {
            h(*c as u64);
        }
        h(u64::from(self.buttons));
        for x in self.odometry {
            h(x.to_bits());
        }
        h(self.bumpers.0 as u64);
        h(self.encoder_rng.state());
        for x in self.walk_pending {
            h(x.to_bits());
        }
        h(self.sonar_rng.state());
    }
}
