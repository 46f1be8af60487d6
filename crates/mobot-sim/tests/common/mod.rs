//! Shared helpers for the mechanics tests: the "exact" quasi-static solution of MECHANICS.md §1
//! for a uniform rectangle (computed here from the integral, never pasted), and measurement of a
//! pushed object's twist in a simulated world.
#![allow(
    dead_code,
    clippy::excessive_precision,
    clippy::too_many_arguments,
    clippy::needless_range_loop
)]

use mobot_sim::{BodyId, GRIPPY, ObjectSpec, Pose, PusherSpec, Shape, World, WorldConfig};

/// Composite 8-point Gauss–Legendre quadrature of `f` over [a, b] with `panels` panels.
pub fn gauss(f: &dyn Fn(f64) -> f64, a: f64, b: f64, panels: usize) -> f64 {
    const X: [f64; 4] = [
        0.1834346424956498,
        0.5255324099163290,
        0.7966664774136267,
        0.9602898564975363,
    ];
    const W: [f64; 4] = [
        0.3626837833783620,
        0.3137066458778873,
        0.2223810344533745,
        0.1012285362903763,
    ];
    let h = (b - a) / panels as f64;
    let mut s = 0.0;
    for k in 0..panels {
        let m = a + (k as f64 + 0.5) * h;
        for i in 0..4 {
            s += W[i] * (f(m - 0.5 * h * X[i]) + f(m + 0.5 * h * X[i]));
        }
    }
    s * 0.5 * h
}

/// ∫ over [a, b], split at 0 where the integrands have their kink.
fn integral(f: &dyn Fn(f64) -> f64, a: f64, b: f64) -> f64 {
    if a < 0.0 && b > 0.0 {
        gauss(f, a, 0.0, 200) + gauss(f, 0.0, b, 200)
    } else {
        gauss(f, a, b, 400)
    }
}

/// For the rectangle [x1, x2] × [y1, y2] (coordinates relative to a point r0), the integrals
/// Ix = ∫∫ x/ρ, Iy = ∫∫ y/ρ, Iρ = ∫∫ ρ, with ρ = √(x² + y²): the inner integral analytically,
/// the outer one numerically.
pub fn rect_moments(x1: f64, x2: f64, y1: f64, y2: f64) -> (f64, f64, f64) {
    let ix = integral(
        &|y: f64| (x2 * x2 + y * y).sqrt() - (x1 * x1 + y * y).sqrt(),
        y1,
        y2,
    );
    let iy = integral(
        &|x: f64| (x * x + y2 * y2).sqrt() - (x * x + y1 * y1).sqrt(),
        x1,
        x2,
    );
    // ∫ ρ dx = ½ [x ρ + y² asinh(x/|y|)]
    let prim = |x: f64, y: f64| {
        let r = (x * x + y * y).sqrt();
        if y == 0.0 {
            0.5 * x * x.abs()
        } else {
            0.5 * (x * r + y * y * (x / y.abs()).asinh())
        }
    };
    let irho = integral(&|y: f64| prim(x2, y) - prim(x1, y), y1, y2);
    (ix, iy, irho)
}

/// The sliding friction wrench (per unit μ·pressure) of the uniform rectangle a × b centred at the
/// origin rotating with sign `s` about r0: force F and moment about r0.
fn wrench_about(a: f64, b: f64, r0: [f64; 2], s: f64) -> ([f64; 2], f64) {
    let (ix, iy, irho) = rect_moments(
        -a / 2.0 - r0[0],
        a / 2.0 - r0[0],
        -b / 2.0 - r0[1],
        b / 2.0 - r0[1],
    );
    // û = s·perp(d)/|d|, perp(d) = (−d_y, d_x); friction opposes û.
    let f = [s * iy, -s * ix];
    (f, -s * irho)
}

/// The continuous sliding friction wrench (F_x, F_y, τ about the centre) of a uniform rectangle of
/// mass m on floor friction μ moving with twist (v_x, v_y, ω) of its centre (ω ≠ 0).
pub fn continuous_wrench(a: f64, b: f64, mu: f64, m: f64, g: f64, v: [f64; 3]) -> [f64; 3] {
    let r0 = [-v[1] / v[2], v[0] / v[2]];
    let (f, m0) = wrench_about(a, b, r0, v[2].signum());
    let k = mu * m * g / (a * b);
    let f = [k * f[0], k * f[1]];
    [f[0], f[1], k * m0 + r0[0] * f[1] - r0[1] * f[0]]
}

/// The exact quasi-static twist (§1) of the uniform rectangle a × b (centre of friction at its
/// centre) pushed with a sticking contact at `rc` whose velocity is the unit vector `p` (body
/// frame). Returns (v_x, v_y, ω) of the centre per unit pusher advance, and the ratio
/// |tangential/normal| of the contact force along the face normal `n` (into the body).
pub fn exact_sticking(a: f64, b: f64, rc: [f64; 2], p: [f64; 2], n: [f64; 2]) -> ([f64; 3], f64) {
    // Twists whose contact point moves with p: rotation at ω = 1/h about r0 = rc + h·perp(p).
    let perp = [-p[1], p[0]];
    let torque_at_contact = |h: f64| {
        let r0 = [rc[0] + h * perp[0], rc[1] + h * perp[1]];
        let s = h.signum();
        let (f, m0) = wrench_about(a, b, r0, s);
        // Moment about rc = moment about r0 + (r0 − rc) × F.
        let d = [h * perp[0], h * perp[1]];
        m0 + d[0] * f[1] - d[1] * f[0]
    };
    // Bracket the root on a log grid of |h| for both signs, then bisect.
    let mut grid: Vec<f64> = (0..=240)
        .map(|k| 1e-3 * 10f64.powf(k as f64 / 40.0))
        .collect();
    let neg: Vec<f64> = grid.iter().rev().map(|h| -h).collect();
    let mut hs = neg;
    hs.append(&mut grid);
    let mut root = None;
    for w in hs.windows(2) {
        let (h0, h1) = (w[0], w[1]);
        if h0 < 0.0 && h1 > 0.0 {
            continue;
        }
        let (t0, t1) = (torque_at_contact(h0), torque_at_contact(h1));
        if t0 == 0.0 || t0.signum() != t1.signum() {
            let (mut lo, mut hi, mut tlo) = (h0, h1, t0);
            for _ in 0..80 {
                let mid = 0.5 * (lo + hi);
                let tm = torque_at_contact(mid);
                if tm.signum() == tlo.signum() {
                    lo = mid;
                    tlo = tm;
                } else {
                    hi = mid;
                }
            }
            root = Some(0.5 * (lo + hi));
            break;
        }
    }
    let h = root.expect("no quasi-static sticking solution found");
    let w = 1.0 / h;
    let r0 = [rc[0] + h * perp[0], rc[1] + h * perp[1]];
    // Velocity of the centre: ω × (0 − r0).
    let v = [w * r0[1], -w * r0[0]];
    let (f, _) = wrench_about(a, b, r0, h.signum());
    // Contact force balances friction: −F.
    let fc = [-f[0], -f[1]];
    let fn_ = fc[0] * n[0] + fc[1] * n[1];
    let ft = -fc[0] * n[1] + fc[1] * n[0];
    ([v[0], v[1], w], (ft / fn_).abs())
}

/// §2's c(a, b) for the uniform rectangle.
pub fn c_rect(a: f64, b: f64) -> f64 {
    let d = (a * a + b * b).sqrt();
    (2.0 * d + (a * a / b) * ((b + d) / a).ln() + (b * b / a) * ((a + d) / b).ln()) / 12.0
}

/// A world at `hz` with one rectangular object at the origin and a pusher touching (1 mm gap) its
/// face x = −a/2 at lateral offset `e`.
pub struct PushRig {
    pub world: World,
    pub object: BodyId,
    pub pusher: BodyId,
    pub radius: f64,
}

pub fn push_rig(a: f64, b: f64, e: f64, mass: f64, mu_s: f64, mu_c: f64, hz: f64) -> PushRig {
    let mut world = World::new(WorldConfig {
        physics_hz: hz,
        ..WorldConfig::default()
    })
    .unwrap();
    let mut spec = ObjectSpec::new(Shape::Box { width: a, depth: b }, mass);
    spec.floor_friction = mu_s;
    spec.surface_friction = GRIPPY;
    let object = world.add_object("box", &spec, Pose::default()).unwrap();
    let radius = 0.02;
    let pusher = world
        .add_pusher(
            "pusher",
            &PusherSpec {
                radius,
                friction: mu_c,
            },
            [-a / 2.0 - radius - 0.001, e],
        )
        .unwrap();
    PushRig {
        world,
        object,
        pusher,
        radius,
    }
}

/// A snapshot for measuring twists: object reference pose (unwrapped angle) and pusher position.
#[derive(Clone, Copy, Debug)]
pub struct Snap {
    pub obj: [f64; 2],
    pub theta: f64,
    pub pusher: [f64; 2],
}

pub fn snap(w: &World, obj: BodyId, pusher: BodyId) -> Snap {
    let p = w.pose(obj).unwrap();
    let q = w.pose(pusher).unwrap();
    Snap {
        obj: [p.x, p.y],
        theta: w.turned(obj).unwrap(),
        pusher: [q.x, q.y],
    }
}

/// The object's twist per unit pusher advance between two snapshots, in the object frame at the
/// middle of the window, plus the pusher's unit direction and its position in that frame.
pub struct Measured {
    pub twist: [f64; 3],
    pub pusher_dir: [f64; 2],
    pub pusher_pos: [f64; 2],
}

pub fn measure(s0: &Snap, s1: &Snap) -> Measured {
    let th = 0.5 * (s0.theta + s1.theta);
    let (c, s) = (th.cos(), th.sin());
    let to_body = |v: [f64; 2]| [c * v[0] + s * v[1], -s * v[0] + c * v[1]];
    let dp = [s1.pusher[0] - s0.pusher[0], s1.pusher[1] - s0.pusher[1]];
    let adv = (dp[0] * dp[0] + dp[1] * dp[1]).sqrt();
    let dob = to_body([s1.obj[0] - s0.obj[0], s1.obj[1] - s0.obj[1]]);
    let dir = to_body([dp[0] / adv, dp[1] / adv]);
    let mid_p = [
        0.5 * (s0.pusher[0] + s1.pusher[0]),
        0.5 * (s0.pusher[1] + s1.pusher[1]),
    ];
    let mid_o = [0.5 * (s0.obj[0] + s1.obj[0]), 0.5 * (s0.obj[1] + s1.obj[1])];
    let pos = to_body([mid_p[0] - mid_o[0], mid_p[1] - mid_o[1]]);
    Measured {
        twist: [dob[0] / adv, dob[1] / adv, (s1.theta - s0.theta) / adv],
        pusher_dir: dir,
        pusher_pos: pos,
    }
}

/// A rectangle a × b at the origin (heading 0) with centre-of-friction offset `cof`, and a pusher
/// of friction `mu_c` just off face x = −a/2 at offset `e`, moving along `dir` at `speed`.
pub fn oblique_rig(
    a: f64,
    b: f64,
    cof: [f64; 2],
    mu_s: f64,
    e: f64,
    mu_c: f64,
    dir: [f64; 2],
    speed: f64,
) -> PushRig {
    let mut world = World::new(WorldConfig::default()).unwrap();
    let mut spec = ObjectSpec::new(Shape::Box { width: a, depth: b }, 10.0);
    spec.floor_friction = mu_s;
    spec.surface_friction = GRIPPY;
    spec.cof_offset = cof;
    let object = world.add_object("box", &spec, Pose::default()).unwrap();
    let radius = 0.02;
    let gap = 0.0005;
    // Start so that the disc reaches the face at lateral offset e.
    let start = [-a / 2.0 - radius - gap, e - gap * dir[1] / dir[0]];
    let pusher = world
        .add_pusher(
            "pusher",
            &PusherSpec {
                radius,
                friction: mu_c,
            },
            start,
        )
        .unwrap();
    world
        .set_pusher_velocity(pusher, [speed * dir[0], speed * dir[1]])
        .unwrap();
    PushRig {
        world,
        object,
        pusher,
        radius,
    }
}

/// z-component of a × b.
pub fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

/// The pusher centre in the object's frame.
pub fn pusher_in_body(rig: &PushRig) -> [f64; 2] {
    let o = rig.world.pose(rig.object).unwrap();
    let p = rig.world.pose(rig.pusher).unwrap();
    let (c, s) = (o.theta.cos(), o.theta.sin());
    let d = [p.x - o.x, p.y - o.y];
    [c * d[0] + s * d[1], -s * d[0] + c * d[1]]
}

/// The lockstep loop by hand, for tests that drive one robot program on a bare [`World`]: poll
/// `fut` once per control tick (10 physics steps at 1 kHz) until it ends; panics if it has not
/// ended after `seconds` of simulated time.
pub fn run_to_end<F: std::future::Future>(
    w: &mut World,
    mut fut: std::pin::Pin<&mut F>,
    seconds: f64,
) -> F::Output {
    let mut cx = std::task::Context::from_waker(std::task::Waker::noop());
    let end = w.time() + seconds;
    loop {
        if let std::task::Poll::Ready(out) = fut.as_mut().poll(&mut cx) {
            return out;
        }
        assert!(w.time() < end, "the program did not end within {seconds} s");
        w.step_n(10).unwrap();
    }
}

/// A 100 mm thick wall along the line x = `x`, 2 m long, centred on y = 0.
pub fn wall_across_x(x: f64) -> mobot_sim::WallSpec {
    mobot_sim::WallSpec {
        start: [x, -1.0],
        end: [x, 1.0],
        thickness: 0.1,
        friction: 0.5,
    }
}
