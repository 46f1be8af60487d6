//! Floor (support) friction from a pressure distribution (MECHANICS.md §1).
//!
//! A body rests on the floor at a set of support points `r_i` with weights `w_i` (the share of the
//! body's weight each point carries, `Σ w_i = 1`). Point `i` can exert a Coulomb friction force of
//! at most `μ_s·m·g·w_i`, opposing its own velocity. Summed over the points this gives the exact
//! (discretised) limit surface of Goyal, Ruina & Papadopoulos — not the separate force and torque
//! clamp that MECHANICS.md warns about.
//!
//! # The solve, and how it is split with rapier's contact solve
//!
//! Each physics step, before rapier's step, [`FloorFriction::solve`] turns the body's incoming
//! twist `v_n` (the velocity rapier's last contact solve produced, i.e. the one positions moved
//! with) plus external loads `v* = v_n + dt·M⁻¹·F_ext` into the twist handed to rapier, which then
//! solves contacts (pusher ↔ object, object ↔ wall) and integrates positions. Three regimes:
//!
//! * **Sliding fast** (`v*ᵀ M v* > κ · dt · H(v*)`, with `H(v) = Σ μ m g w_i |u_i(v)|` the power
//!   sliding friction would dissipate): the friction impulse is the full sliding wrench evaluated
//!   at `v_n`, applied explicitly. At a steady push the fixed point of "friction at `v_n`, then
//!   contacts" is exactly the quasi-static condition: the twist the body moves with satisfies the
//!   contact constraints and its own friction wrench is balanced by the contact forces. (An
//!   implicit friction solve here would balance the friction of the *pre-contact* twist, which
//!   differs from the real one by `μ g dt` — a 15 % error at 30 mm/s and 1 kHz.) Explicit Coulomb
//!   friction is a gradient step on the dissipation, stable while the speed is several times
//!   `μ_s·g·dt` (≈ 5 mm/s at μ = 0.5 and 1 kHz).
//! * **Slow or at rest**: a projected Gauss–Seidel solve of the per-point impulses, each clamped
//!   to its disc of radius `μ_s·m·g·w_i·dt`, warm-started from the previous step (so a steady load
//!   is held with no iterations at all). This is the implicit (maximum-dissipation) step: if the
//!   load lies inside the limit surface the body's point velocities vanish and the twist is set to
//!   exactly zero (**sticking is exact**: no creep); otherwise the body slides with the implicit
//!   twist, which is stable at any speed.
//! * **Nothing acting** (`v* = 0` exactly): nothing to do.
//!
//! The consequence: quasi-static twists are exact (to the support discretisation) for pushes
//! faster than about `4·μ_s·g·dt`; slower pushes are still stable and still stop exactly, but their
//! twist is biased toward the inertial one. Raise the physics rate for slower pushes.

use crate::rng::SeededStream;
use wide::f32x4;

/// Euclidean norm. `sqrt` is correctly rounded (IEEE 754), so this is as deterministic as
/// `libm::hypot` and much cheaper in the per-point loops; the magnitudes here cannot overflow.
#[inline]
fn norm(v: [f64; 2]) -> f64 {
    (v[0] * v[0] + v[1] * v[1]).sqrt()
}

/// Support points and their pressure weights, in the body's own frame (metres).
///
/// The base distribution is uniform over the footprint (a cell-centred grid, each point carrying its
/// cell's area). A centre-of-friction offset is realised by exponentially tilting the weights,
/// `w_i ∝ a_i · exp(α · (r_i − r̄))`, with `α` solved by Newton's method so the weighted centroid
/// is exactly the requested centre of friction. The exponential tilt keeps every weight positive
/// and reaches any point strictly inside the footprint's convex hull (for small offsets it is the
/// familiar linear tilt).
#[derive(Clone, Debug)]
pub struct Support {
    points: Vec<[f64; 2]>,
    area: Vec<f64>,
    weights: Vec<f64>,
    centroid: [f64; 2],
    cof: [f64; 2],
    alpha: [f64; 2],
}

impl Support {
    /// A support from points and their (positive) area weights; uniform pressure.
    pub fn new(points: Vec<[f64; 2]>, area: Vec<f64>) -> Result<Self, String> {
        if points.is_empty() || points.len() != area.len() {
            return Err("a support needs at least one point and one weight per point".into());
        }
        if area.iter().any(|a| !(a.is_finite() && *a > 0.0)) {
            return Err("support weights must be finite and positive".into());
        }
        if points
            .iter()
            .any(|p| !(p[0].is_finite() && p[1].is_finite()))
        {
            return Err("support points must be finite".into());
        }
        let total: f64 = area.iter().sum();
        let area: Vec<f64> = area.iter().map(|a| a / total).collect();
        let mut c = [0.0; 2];
        for (p, a) in points.iter().zip(&area) {
            c[0] += a * p[0];
            c[1] += a * p[1];
        }
        Ok(Self {
            weights: area.clone(),
            points,
            area,
            centroid: c,
            cof: c,
            alpha: [0.0; 2],
        })
    }

    /// The support points, body frame.
    pub fn points(&self) -> &[[f64; 2]] {
        &self.points
    }

    /// The current pressure weights (sum 1), in the order of [`Support::points`].
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The centroid of the footprint (the centre of friction under uniform pressure).
    pub fn centroid(&self) -> [f64; 2] {
        self.centroid
    }

    /// The current centre of friction (weighted centroid of the support), body frame.
    pub fn centre_of_friction(&self) -> [f64; 2] {
        self.cof
    }

    /// The current centre-of-friction offset from the footprint centroid.
    pub fn offset(&self) -> [f64; 2] {
        [
            self.cof[0] - self.centroid[0],
            self.cof[1] - self.centroid[1],
        ]
    }

    /// The largest distance from the centre of friction to a support point (Peshkin's `a`).
    pub fn radius_about_cof(&self) -> f64 {
        let c = self.cof;
        self.points
            .iter()
            .map(|p| libm::hypot(p[0] - c[0], p[1] - c[1]))
            .fold(0.0, f64::max)
    }

    /// Moves the centre of friction to `centroid + offset` by tilting the pressure weights.
    ///
    /// Errors when the offset is not reachable (outside, or too close to the edge of, the
    /// footprint's hull, where the weights would have to concentrate on a handful of points).
    pub fn set_offset(&mut self, offset: [f64; 2]) -> Result<(), String> {
        if !(offset[0].is_finite() && offset[1].is_finite()) {
            return Err("centre-of-friction offset must be finite".into());
        }
        if offset == [0.0, 0.0] {
            self.weights.clone_from(&self.area);
            self.cof = self.centroid;
            self.alpha = [0.0; 2];
            return Ok(());
        }
        // Newton on the convex function ψ(α) = ln Σ a_i e^{α·d_i} − α·o, whose gradient is the
        // tilted mean of d minus o and whose Hessian is the tilted covariance of d. Warm-started
        // from the previous α because drift moves the offset in small steps.
        let c = self.centroid;
        let d: Vec<[f64; 2]> = self
            .points
            .iter()
            .map(|p| [p[0] - c[0], p[1] - c[1]])
            .collect();
        let scale = d
            .iter()
            .map(|v| libm::hypot(v[0], v[1]))
            .fold(0.0, f64::max)
            .max(1e-12);
        let mut alpha = self.alpha;
        let mut w = vec![0.0; d.len()];
        let eval = |alpha: [f64; 2], w: &mut [f64]| -> ([f64; 2], [[f64; 2]; 2], f64) {
            // Shift the exponent by its maximum so nothing overflows.
            let mut emax = f64::NEG_INFINITY;
            for v in &d {
                emax = emax.max(alpha[0] * v[0] + alpha[1] * v[1]);
            }
            let mut z = 0.0;
            for (i, v) in d.iter().enumerate() {
                w[i] = self.area[i] * libm::exp(alpha[0] * v[0] + alpha[1] * v[1] - emax);
                z += w[i];
            }
            let mut m = [0.0; 2];
            for (wi, v) in w.iter_mut().zip(&d) {
                *wi /= z;
                m[0] += *wi * v[0];
                m[1] += *wi * v[1];
            }
            let mut h = [[0.0; 2]; 2];
            for (wi, v) in w.iter().zip(&d) {
                let e = [v[0] - m[0], v[1] - m[1]];
                h[0][0] += wi * e[0] * e[0];
                h[0][1] += wi * e[0] * e[1];
                h[1][1] += wi * e[1] * e[1];
            }
            h[1][0] = h[0][1];
            let psi = libm::log(z) + emax - (alpha[0] * offset[0] + alpha[1] * offset[1]);
            (m, h, psi)
        };
        let (mut m, mut h, mut psi) = eval(alpha, &mut w);
        for _ in 0..100 {
            let g = [m[0] - offset[0], m[1] - offset[1]];
            // 1e-9 of the size (a nanometre on a metre-sized body): ψ's round-off floor is lower.
            if libm::hypot(g[0], g[1]) <= 1e-9 * scale {
                self.weights = w;
                self.alpha = alpha;
                self.cof = [c[0] + m[0], c[1] + m[1]];
                return Ok(());
            }
            let det = h[0][0] * h[1][1] - h[0][1] * h[1][0];
            let step = if det > 1e-30 * scale.powi(4) {
                [
                    (h[1][1] * g[0] - h[0][1] * g[1]) / det,
                    (h[0][0] * g[1] - h[1][0] * g[0]) / det,
                ]
            } else {
                // Degenerate support (all points on a line): plain gradient step.
                [g[0] / (scale * scale), g[1] / (scale * scale)]
            };
            let mut t = 1.0;
            let mut accepted = false;
            // Strict decrease only: at the round-off floor the search stops instead of spinning.
            for _ in 0..30 {
                let trial = [alpha[0] - t * step[0], alpha[1] - t * step[1]];
                let (m2, h2, psi2) = eval(trial, &mut w);
                if psi2 < psi {
                    alpha = trial;
                    m = m2;
                    h = h2;
                    psi = psi2;
                    accepted = true;
                    break;
                }
                t *= 0.5;
            }
            if !accepted {
                break;
            }
            // An offset near the hull needs huge α: refuse rather than put the whole body on a
            // few points.
            if libm::hypot(alpha[0], alpha[1]) * scale > 60.0 {
                break;
            }
        }
        // Stalled (round-off in ψ near the optimum, or α growing without bound): accept a
        // point that is still within 0.1 µm·(size/m) of the target, else fail.
        let (m, _, _) = eval(alpha, &mut w);
        let g = [m[0] - offset[0], m[1] - offset[1]];
        if libm::hypot(g[0], g[1]) <= 1e-7 * scale
            && libm::hypot(alpha[0], alpha[1]) * scale <= 60.0
        {
            self.weights = w;
            self.alpha = alpha;
            self.cof = [c[0] + m[0], c[1] + m[1]];
            return Ok(());
        }
        // Restore the previous weights: the request failed.
        let (_m, _h, _psi) = eval(self.alpha, &mut w);
        self.weights = w;
        Err(format!(
            "centre-of-friction offset ({:.4}, {:.4}) m is not reachable inside the footprint",
            offset[0], offset[1]
        ))
    }
}

/// How the centre of friction wanders: an Ornstein–Uhlenbeck process around its nominal offset,
/// drawn from the body's own seeded stream and applied every `interval` seconds.
///
/// Real friction varies across a floor and with wear (Yu et al., "More than a million ways to be
/// pushed"); a protocol that only works at one centre of friction is not robust.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CofDrift {
    /// Stationary standard deviation of each offset coordinate, metres.
    pub sigma: f64,
    /// Correlation time, seconds (how quickly the offset forgets where it was).
    pub tau: f64,
    /// Update period, seconds (re-weighting 400 points is cheap, but not free at 1 kHz).
    pub interval: f64,
    /// Hard bound on the distance of the drifting offset from its nominal value, metres.
    pub limit: f64,
}

impl Default for CofDrift {
    fn default() -> Self {
        Self {
            sigma: 0.02,
            tau: 5.0,
            interval: 0.05,
            limit: 0.06,
        }
    }
}

/// Which branch of the friction solve ran on a step (for diagnostics and tests).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrictionRegime {
    /// Nothing moved and nothing pushed.
    Idle,
    /// The body is held: its twist was set to exactly zero.
    Stick,
    /// Slow sliding, implicit (projected Gauss–Seidel) step.
    SlideImplicit,
    /// Fast sliding, explicit sliding wrench.
    SlideExplicit,
}

/// Tuning of the friction solve. The defaults are what the mechanics tests were run with.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrictionSolverParams {
    /// Explicit-branch threshold `κ` (see the module docs): sliding is treated explicitly when the
    /// kinetic energy term exceeds `κ` times one step's dissipation. `κ ≥ 1` is required for the
    /// sticking test to stay exact; larger values are more stable and less accurate at low speed.
    pub kappa: f64,
    /// Maximum Gauss–Seidel sweeps per step in the slow branch.
    pub max_sweeps: usize,
    /// A body is declared stuck when no support point moves faster than this, m/s.
    pub stick_speed: f64,
}

impl Default for FrictionSolverParams {
    fn default() -> Self {
        Self {
            kappa: 2.0,
            max_sweeps: 60,
            stick_speed: 1e-7,
        }
    }
}

/// The support points (relative to the centre of mass) and weights in f32, padded with
/// zero-weight points to whole SIMD lanes of four.
#[derive(Clone, Debug, Default)]
struct FastSupport {
    x: Vec<f32>,
    y: Vec<f32>,
    w: Vec<f32>,
    /// The farthest point from the centre of mass, metres.
    reach: f64,
    /// The centre of friction `c = Σ wᵢ rᵢ`, relative to the centre of mass, metres.
    cof: [f64; 2],
    /// `J = Σ wᵢ |rᵢ − c|²`, m².
    spread: f64,
    /// `max |rᵢ − c|` over the weighted points, metres.
    radius: f64,
}

/// The floor-friction state of one body: its support, coefficient and warm-start impulses.
#[derive(Clone, Debug)]
pub struct FloorFriction {
    support: Support,
    nominal_offset: [f64; 2],
    mu: f64,
    mass: f64,
    inertia: f64,
    com: [f64; 2],
    /// Support points relative to the centre of mass, body frame.
    rel: Vec<[f64; 2]>,
    /// Inverse of each point's 2×2 effective-mass matrix `K_i = J_i M⁻¹ J_iᵀ`, as (xx, xy, yy).
    kinv: Vec<[f64; 3]>,
    /// Per-point impulses from the last slow-branch solve, body frame (warm start).
    warm: Vec<[f64; 2]>,
    /// `warm` is all zeros (fast sliding clears it every step; skip rewriting it).
    warm_zero: bool,
    /// The support in f32 lanes for the fast-sliding wrench.
    fast: FastSupport,
    drift: Option<(CofDrift, SeededStream, f64)>,
    /// Drifting part of the offset (relative to the nominal offset).
    drift_offset: [f64; 2],
    last_regime: FrictionRegime,
}

impl FloorFriction {
    /// Floor friction for a body of `mass` kg and rotational `inertia` kg·m² about its centre of
    /// mass `com` (body frame), resting on `support` with coefficient `mu`.
    pub fn new(support: Support, mu: f64, mass: f64, inertia: f64, com: [f64; 2]) -> Self {
        let rel: Vec<[f64; 2]> = support
            .points()
            .iter()
            .map(|p| [p[0] - com[0], p[1] - com[1]])
            .collect();
        let kinv = rel
            .iter()
            .map(|r| {
                // u = v + ω × r  ⇒  K = I/m + (1/I)·[y², −xy; −xy, x²]
                let (x, y) = (r[0], r[1]);
                let a = 1.0 / mass + y * y / inertia;
                let b = -x * y / inertia;
                let c = 1.0 / mass + x * x / inertia;
                let det = a * c - b * b;
                [c / det, -b / det, a / det]
            })
            .collect();
        let n = rel.len();
        let nominal_offset = support.offset();
        let mut f = Self {
            support,
            nominal_offset,
            mu,
            mass,
            inertia,
            com,
            rel,
            kinv,
            warm: vec![[0.0; 2]; n],
            warm_zero: true,
            fast: FastSupport::default(),
            drift: None,
            drift_offset: [0.0; 2],
            last_regime: FrictionRegime::Idle,
        };
        f.refresh_fast();
        f
    }

    /// Rebuilds the f32 copy of the support after its weights changed.
    fn refresh_fast(&mut self) {
        let n = self.rel.len().div_ceil(4) * 4;
        let fast = &mut self.fast;
        fast.x.clear();
        fast.y.clear();
        fast.w.clear();
        for (r, w) in self.rel.iter().zip(&self.support.weights) {
            fast.x.push(r[0] as f32);
            fast.y.push(r[1] as f32);
            fast.w.push(*w as f32);
        }
        fast.x.resize(n, 0.0);
        fast.y.resize(n, 0.0);
        fast.w.resize(n, 0.0);
        fast.reach = self.rel.iter().map(|r| norm(*r)).fold(0.0, f64::max);
        let weights = &self.support.weights;
        let total: f64 = weights.iter().sum();
        let c = self
            .rel
            .iter()
            .zip(weights)
            .fold([0.0; 2], |c, (r, w)| [c[0] + w * r[0], c[1] + w * r[1]]);
        let c = [c[0] / total, c[1] / total];
        let d = |r: &[f64; 2]| norm([r[0] - c[0], r[1] - c[1]]);
        fast.cof = c;
        fast.spread = self
            .rel
            .iter()
            .zip(weights)
            .map(|(r, w)| w * d(r).powi(2))
            .sum::<f64>()
            / total;
        fast.radius = self
            .rel
            .iter()
            .zip(weights)
            .filter(|(_, w)| **w > 0.0)
            .map(|(r, _)| d(r))
            .fold(0.0, f64::max);
    }

    /// The support distribution.
    pub fn support(&self) -> &Support {
        &self.support
    }

    /// The floor friction coefficient μ_s.
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// The body's centre of mass, body frame.
    pub fn centre_of_mass(&self) -> [f64; 2] {
        self.com
    }

    /// The regime of the last solve.
    pub fn last_regime(&self) -> FrictionRegime {
        self.last_regime
    }

    /// `f_max = μ_s m g`: the largest friction force (pure translation), newtons.
    pub fn max_force(&self, g: f64) -> f64 {
        self.mu * self.mass * g
    }

    /// The largest friction torque about the centre of friction (pure rotation about it), N·m:
    /// `μ_s m g Σ w_i |r_i − c|` (§2's `m_max` for the discretised support).
    pub fn max_torque(&self, g: f64) -> f64 {
        let c = self.support.cof;
        let s: f64 = self
            .support
            .points
            .iter()
            .zip(&self.support.weights)
            .map(|(p, w)| w * libm::hypot(p[0] - c[0], p[1] - c[1]))
            .sum();
        self.mu * self.mass * g * s
    }

    /// Starts the centre of friction drifting, drawing from `stream`.
    pub fn set_drift(&mut self, drift: CofDrift, stream: SeededStream) {
        self.drift = Some((drift, stream, 0.0));
    }

    /// The drift stream's state, if drifting (for the world hash).
    pub fn drift_state(&self) -> Option<u64> {
        self.drift.as_ref().map(|d| d.1.state())
    }

    /// Changes the nominal centre-of-friction offset (from the footprint centroid).
    pub fn set_offset(&mut self, offset: [f64; 2]) -> Result<(), String> {
        let total = [
            offset[0] + self.drift_offset[0],
            offset[1] + self.drift_offset[1],
        ];
        self.support.set_offset(total)?;
        self.nominal_offset = offset;
        self.refresh_fast();
        Ok(())
    }

    /// Advances the drift by `dt` seconds (re-weighting when an update is due).
    pub fn advance_drift(&mut self, dt: f64) {
        let Some((spec, stream, clock)) = self.drift.as_mut() else {
            return;
        };
        *clock += dt;
        if *clock + 1e-12 < spec.interval {
            return;
        }
        let h = *clock;
        *clock = 0.0;
        // Exact OU transition over h: decay toward the nominal offset plus fresh noise.
        let decay = libm::exp(-h / spec.tau);
        let noise = spec.sigma * libm::sqrt((1.0 - decay * decay).max(0.0));
        let mut next = [
            self.drift_offset[0] * decay + noise * stream.gaussian(),
            self.drift_offset[1] * decay + noise * stream.gaussian(),
        ];
        let r = libm::hypot(next[0], next[1]);
        if r > spec.limit {
            next = [next[0] * spec.limit / r, next[1] * spec.limit / r];
        }
        let total = [
            self.nominal_offset[0] + next[0],
            self.nominal_offset[1] + next[1],
        ];
        // An unreachable drift target (body near its edge) keeps the previous distribution.
        if self.support.set_offset(total).is_ok() {
            self.drift_offset = next;
            self.refresh_fast();
        }
    }

    /// The sliding friction wrench `(F_x, F_y, τ)` (force in the body frame, torque about the
    /// centre of mass) for a body moving with twist `v = (v_x, v_y, ω)` of its centre of mass in
    /// its own frame: `−Σ μ m g w_i û_i`. Points with zero velocity contribute nothing (they are a
    /// set of measure zero in the continuum). Homogeneous of degree 0 in `v`.
    pub fn sliding_wrench(&self, v: [f64; 3], g: f64) -> [f64; 3] {
        let k = self.mu * self.mass * g;
        // The wrench is homogeneous of degree 0 in v: scale v to order one so the f32 pass below
        // neither underflows nor overflows.
        let scale = v[0].abs().max(v[1].abs()).max(v[2].abs() * self.fast.reach);
        if scale.is_nan() || scale <= 0.0 {
            return [0.0; 3];
        }
        let (vx, vy, om) = (
            (v[0] / scale) as f32,
            (v[1] / scale) as f32,
            (v[2] / scale) as f32,
        );
        // f32 in four SIMD lanes: 196 square roots and divisions a step are most of the cost of
        // fast sliding. Plain IEEE operations (no fused multiply-add, no approximate inverse) and
        // the lanes added in a fixed order: the same bits every run, on every x86-64 or ARM.
        let (vx, vy, om) = (f32x4::splat(vx), f32x4::splat(vy), f32x4::splat(om));
        // Keeps 0/0 away for a point at rest (which then adds exactly nothing); v is of order
        // one here, so it changes no other point's force.
        let tiny = f32x4::splat(1e-30);
        let mut acc = [f32x4::ZERO; 3];
        let fast = &self.fast;
        let lanes = |s: &[f32]| f32x4::new([s[0], s[1], s[2], s[3]]);
        let points = fast
            .x
            .chunks_exact(4)
            .zip(fast.y.chunks_exact(4))
            .zip(fast.w.chunks_exact(4));
        for ((x, y), w) in points {
            let (x, y, w) = (lanes(x), lanes(y), lanes(w));
            let (ux, uy) = (vx - om * y, vy + om * x);
            let c = w / (ux * ux + uy * uy + tiny).sqrt();
            let (fx, fy) = (-(c * ux), -(c * uy));
            acc[0] += fx;
            acc[1] += fy;
            acc[2] += x * fy - y * fx;
        }
        // The points are padded to whole lanes with zero weight.
        acc.map(|a| {
            let a = a.to_array();
            k * ((a[0] + a[1]) + (a[2] + a[3])) as f64
        })
    }

    /// Sliding dissipation `H(v) = Σ μ m g w_i |u_i(v)|`, watts.
    fn dissipation(&self, v: [f64; 3], g: f64) -> f64 {
        let k = self.mu * self.mass * g;
        self.rel
            .iter()
            .zip(&self.support.weights)
            .map(|(r, w)| k * w * norm([v[0] - v[2] * r[1], v[1] + v[2] * r[0]]))
            .sum()
    }

    /// One step of floor friction (see the module docs). `v_n` is the incoming twist of the centre
    /// of mass in the body frame, `v_star` the same plus this step's external impulses; returns the
    /// twist to hand to rapier.
    pub fn solve(
        &mut self,
        v_n: [f64; 3],
        v_star: [f64; 3],
        dt: f64,
        g: f64,
        params: &FrictionSolverParams,
    ) -> [f64; 3] {
        if v_star == [0.0; 3] {
            // Nothing moves and nothing pushes: the held impulses are all zero now.
            self.forget_held_impulses();
            self.last_regime = FrictionRegime::Idle;
            return v_star;
        }
        let (m, inertia) = (self.mass, self.inertia);
        let ke2 =
            m * (v_star[0] * v_star[0] + v_star[1] * v_star[1]) + inertia * v_star[2] * v_star[2];
        // Fast sliding: explicit wrench at the twist the body actually moved with. While the body
        // keeps its direction, −F(dir)·v* is H(v*) (to within 1 %) and saves a second pass over
        // the support; when it turns, H(v*) is computed.
        let dir = if v_n != [0.0; 3] { v_n } else { v_star };
        let f = self.sliding_wrench(dir, g);
        let metric =
            |a: [f64; 3], b: [f64; 3]| m * (a[0] * b[0] + a[1] * b[1]) + inertia * a[2] * b[2];
        let aligned = metric(dir, v_star) >= 0.99 * (metric(dir, dir) * ke2).sqrt();
        let dissipated = if aligned {
            -(f[0] * v_star[0] + f[1] * v_star[1] + f[2] * v_star[2])
        } else {
            self.dissipation(v_star, g)
        };
        if ke2 > params.kappa * dt * dissipated {
            self.forget_held_impulses();
            self.last_regime = FrictionRegime::SlideExplicit;
            return [
                v_star[0] + dt * f[0] / m,
                v_star[1] + dt * f[1] / m,
                v_star[2] + dt * f[2] / inertia,
            ];
        }
        let cap_k = self.mu * m * g * dt;
        if self.try_stick(v_star, cap_k) {
            self.last_regime = FrictionRegime::Stick;
            return [0.0; 3];
        }
        // Slow branch: projected Gauss–Seidel on the per-point impulses, warm-started.
        self.warm_zero = false;
        let mut v = v_star;
        for ((r, w), l) in self
            .rel
            .iter()
            .zip(&self.support.weights)
            .zip(self.warm.iter_mut())
        {
            // The capacities may have changed (drift, dt): re-project the warm start.
            let cap = cap_k * w;
            let s = norm(*l);
            if s > cap {
                l[0] *= cap / s;
                l[1] *= cap / s;
            }
            v[0] += l[0] / m;
            v[1] += l[1] / m;
            v[2] += (r[0] * l[1] - r[1] * l[0]) / inertia;
        }
        let n = self.rel.len();
        let tol = 1e-9 * cap_k / n as f64;
        for sweep in 0..params.max_sweeps {
            let mut max_change = 0.0f64;
            // Alternate sweep direction so the ordering does not bias the impulse distribution.
            for k in 0..n {
                let i = if sweep % 2 == 0 { k } else { n - 1 - k };
                let r = self.rel[i];
                let ki = self.kinv[i];
                let u = [v[0] - v[2] * r[1], v[1] + v[2] * r[0]];
                let old = self.warm[i];
                let mut l = [
                    old[0] - (ki[0] * u[0] + ki[1] * u[1]),
                    old[1] - (ki[1] * u[0] + ki[2] * u[1]),
                ];
                let cap = cap_k * self.support.weights[i];
                let s = norm(l);
                if s > cap {
                    l[0] *= cap / s;
                    l[1] *= cap / s;
                }
                let d = [l[0] - old[0], l[1] - old[1]];
                self.warm[i] = l;
                v[0] += d[0] / m;
                v[1] += d[1] / m;
                v[2] += (r[0] * d[1] - r[1] * d[0]) / inertia;
                max_change = max_change.max(d[0].abs().max(d[1].abs()));
            }
            if max_change <= tol {
                break;
            }
        }
        let max_speed = self
            .rel
            .iter()
            .map(|r| norm([v[0] - v[2] * r[1], v[1] + v[2] * r[0]]))
            .fold(0.0, f64::max);
        if max_speed <= params.stick_speed {
            self.last_regime = FrictionRegime::Stick;
            [0.0; 3]
        } else {
            self.last_regime = FrictionRegime::SlideImplicit;
            v
        }
    }

    /// Whether friction can stop the body this step, decided directly instead of by sweeps: the
    /// impulse that stops it is `P = −m v*` and, about the centre of friction `c`, `L_c`; the
    /// per-point impulses `λᵢ = wᵢ (P + (L_c/J) perp(rᵢ − c))` add up to exactly that (Σ wᵢ (rᵢ −
    /// c) = 0), and each is within its disc when `|P| + |L_c| max|rᵢ − c| / J ≤ μ m g dt`. Then
    /// `v = 0` is the solution (the problem is strictly convex in `v`, so it is the only one):
    /// the held impulses become that distribution, the warm start of the next step. A load
    /// beyond this inner bound of the limit surface is left to the sweeps.
    fn try_stick(&mut self, v_star: [f64; 3], cap_k: f64) -> bool {
        let fast = &self.fast;
        if fast.spread.is_nan() || fast.spread <= 0.0 {
            return false;
        }
        let p = [-self.mass * v_star[0], -self.mass * v_star[1]];
        let c = fast.cof;
        let l_c = -self.inertia * v_star[2] - (c[0] * p[1] - c[1] * p[0]);
        // A hair inside the bound, so rounding never makes a point exceed its disc.
        if norm(p) + l_c.abs() * fast.radius / fast.spread > cap_k * (1.0 - 1e-9) {
            return false;
        }
        let k = l_c / fast.spread;
        let total: f64 = self.support.weights.iter().sum();
        for ((r, w), l) in self
            .rel
            .iter()
            .zip(&self.support.weights)
            .zip(self.warm.iter_mut())
        {
            let (w, d) = (w / total, [r[0] - c[0], r[1] - c[1]]);
            *l = [w * (p[0] - k * d[1]), w * (p[1] + k * d[0])];
        }
        self.warm_zero = false;
        true
    }

    /// Forgets the impulses held from the last step (after a teleport they mean nothing).
    pub fn forget_held_impulses(&mut self) {
        if !self.warm_zero {
            self.warm.iter_mut().for_each(|l| *l = [0.0; 2]);
            self.warm_zero = true;
        }
    }

    /// The warm-start impulses (for the world hash).
    pub(crate) fn warm_impulses(&self) -> &[[f64; 2]] {
        &self.warm
    }
}
