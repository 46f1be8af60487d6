//! The `(steer)` experiments (report section 5.3, Figure 11): a 600 mm × 800 mm, 20 kg box
//! (μ_s = 0.5: 98 N of floor friction, μ_c = 0.3 against the robots) between two TOMMYs. The
//! front robot faces the box's leading face and runs [`steerer`] (the `(steer)` circuit with a
//! path for its own centre, from its own odometry); the rear one runs [`pusher`] (align ∥
//! prim-push, no path). Every run has the robots' seeded encoder noise.
//!
//! - **90° arc** (`ninety_degree_arc_recovers_from_a_poor_placement`): 200 mm straight, a 2.5 m
//!   radius left arc through 90°, 1.2 m straight. The Pusher starts 50-120 mm off the middle of
//!   the trailing face (left on even seeds, right on odd ones) with ±1° of heading: when it is on
//!   the left, its push may first turn the box the wrong way (clockwise), as in Figure 11 (b)-(c).
//!   Success: the Steerer reaches the path's end within 150 s and the box's faces end within 10°
//!   of perpendicular to the path (box heading within 10° of 90°). Asserted: 19 of 20 succeed;
//!   of the left placements at least half turn the box the wrong way first and every one that
//!   does recovers; by its own odometry the Steerer is never more than pure pursuit's
//!   L²/2R = 32 mm off the path (by ground truth more: its dead reckoning drifts).
//! - **Far placement** (`ninety_degree_arc_recovers_from_a_far_placement`): the same arc with
//!   the Pusher 120-200 mm off the middle of the 800 mm face. The box turns the wrong way first
//!   and the Steerer rolls along the leading face toward the path's side, which turns the box
//!   back; it fails when the Steerer rolls off the end of the face first (see the `steer` module
//!   docs: the moment balance sets how far off the Pusher may be for a given brake, 135 mm at
//!   the default 50 N). Asserted: every placement within that recovers, and 17 of 20 overall.
//! - **Free compliance** (`a_free_rolling_steerer_does_not_steer`): the same arc with the
//!   translation axis left `Drive::Compliant` (no resistance at all) and the Pusher centred: the
//!   Steerer follows its path, but a robot that resists nothing along its heading can push the
//!   box only across its heading, and the box goes on roughly straight. Asserted: none succeeds.
//!   This is why [`Compliance::Brake`] is the default.
//! - **15.24 m (50 ft) path** (`fifty_foot_curving_path`, 10 seeds, see [`SEEDS_50_FT`]): left 60°
//!   (R 3 m), right 90° (R 2.5 m), left 60° (R 3 m) with straights between, Pusher within ±50 mm
//!   of the middle. Cross-track error of the Steerer's and the box's centres, ground truth,
//!   sampled every 0.25 s. The error is the Steerer's dead reckoning (0.5°/√m of heading
//!   drift): it follows the path it believes it is on to within pure pursuit's 32 mm. Asserted:
//!   at most one failure; the box centre within 700 mm of the path, its RMS 160 mm on average.
//! - **An S of waypoints** (`an_s_of_waypoints_is_followed_with_its_corners_rounded`, 10
//!   seeds): four waypoints, corners of 34° left then right, 7 m, through [`Path::rounded`] at
//!   the 2 m [`CORNER_RADIUS`]; the same waypoints unrounded are run beside it and printed.
//!   Success: the path's end within 200 s, the box centre within 400 mm of the path, the faces
//!   within 10°. Asserted: at most one failure.
//! - **Random S family** (`random_s_paths_with_boxes_from_the_envelope`, 40 draws): an S of
//!   waypoints with corners of 15-40° each way, and a box from the report's envelope (see
//!   [`envelope_box`]), the same success. Failures are counted by kind (stalled, strayed,
//!   turned). Asserted: 90 % succeed.
//!
//! Rerun: `cargo test -p mobot-circuits --test steer -- --nocapture`.
//! The figures are in `EXPERIMENTS.md`; the assertions below are the claims its rows state.

mod common;
mod pusher_steerer_scene;

use std::cell::Cell;
use std::rc::Rc;

use mobot_circuits::{
    CORNER_RADIUS, Compliance, Path, PathError, PusherParams, PusherSteererParams, Rng, Role,
    SteerParams, pusher, pusher_steerer, steer, steerer,
};
use mobot_core::testing::run_until_ready;
use mobot_core::units::Seconds;
use mobot_core::{ArgError, MotionError};
use mobot_sim::{Pose, STANDARD_GRAVITY};
use pusher_steerer_scene::*;

type Never = core::convert::Infallible;

/// What one run measured.
#[derive(Clone, Copy, Debug)]
struct Run {
    seed: u64,
    /// The Pusher's start offset from the middle of the face, mm (+ left).
    offset: f64,
    /// The Steerer reached the end of its path.
    finished: bool,
    /// Box heading at the end, degrees.
    heading: f64,
    /// Path direction at the end, degrees.
    path_dir: f64,
    /// Largest clockwise (wrong-way) box rotation in the first 20 s, degrees.
    wrong_way: f64,
    /// Steerer centre's |cross-track|: max, RMS, mm.
    steerer_ct: (f64, f64),
    /// Box centre's |cross-track|: max, RMS, mm.
    box_ct: (f64, f64),
    /// The Steerer's own (odometric) largest |cross-track|, mm: its control error, without its
    /// dead-reckoning drift.
    believed_ct: f64,
    /// Simulated seconds.
    time: f64,
    /// Largest |sideways position| of the Steerer's and the Pusher's centres on their faces,
    /// box frame, mm (half the face is 400 mm on the standard box).
    front_slide: f64,
    rear_slide: f64,
}

impl Run {
    fn face_error(&self) -> f64 {
        wrap(self.heading - self.path_dir).abs()
    }
}

/// One Pusher/Steerer run along `path` (for the front robot's centre).
fn run_path(
    seed: u64,
    b: BoxSpec,
    offset: f64,
    compliance: Compliance,
    path: Path,
    limit: f64,
) -> Run {
    let mut pick = Rng::new(seed ^ 0x5_7EE2);
    let dth = pick.uniform(-1.0, 1.0) as f64;
    let mut s = scene(seed, b, offset, dth);
    let sp = SteerParams {
        start: s.front_start,
        compliance,
        ..SteerParams::default()
    };
    let done = Rc::new(Cell::new(None));
    let flag = done.clone();
    s.run
        .spawn(s.front, move |r| async move {
            let steered = steerer(&r, &path, &sp).await?;
            flag.set(Some(steered.max_cross));
            Ok::<(), MotionError<Never>>(())
        })
        .unwrap();
    s.run
        .spawn(s.rear, move |r| async move {
            let p = PusherParams {
                seed,
                ..PusherParams::default()
            };
            pusher(&r, &p).await.map(|_| ())
        })
        .unwrap();
    let tr = trace(&mut s, 0.25, limit, |_, _| done.get().is_some());
    let last = tr.last().unwrap();
    let end = path.locate(mm(last.boxed));
    // For diagnosis: MOBOT_STEER_TRACE=1 prints every run every 2 s.
    if std::env::var_os("MOBOT_STEER_TRACE").is_some() {
        for x in tr.iter().step_by(8) {
            println!(
                "trace seed {seed:2} t {:5.1}: box ({:5.0}, {:5.0}) {:6.1}°, steerer on face {:+4.0} mm \
                 heading {:6.1}°, pusher on face {:+4.0} mm gap {:4.0} mm heading {:6.1}°",
                x.t,
                x.boxed.x * 1000.0,
                x.boxed.y * 1000.0,
                x.boxed.theta.to_degrees(),
                box_frame(x.boxed, x.front)[1],
                x.front.theta.to_degrees(),
                box_frame(x.boxed, x.rear)[1],
                -box_frame(x.boxed, x.rear)[0] - (b.depth / 2.0 + R) * 1000.0,
                x.rear.theta.to_degrees(),
            );
        }
    }
    let slide = |f: fn(&Sample) -> Pose| {
        tr.iter()
            .map(|x| box_frame(x.boxed, f(x))[1].abs())
            .fold(0.0, f64::max)
    };
    Run {
        front_slide: slide(|x| x.front),
        rear_slide: slide(|x| x.rear),
        seed,
        offset: offset * 1000.0,
        finished: done.get().is_some(),
        believed_ct: done.get().map_or(f64::NAN, |c| c as f64),
        heading: last.boxed.theta.to_degrees(),
        path_dir: path.direction_at(end.along) as f64,
        wrong_way: tr
            .iter()
            .take_while(|x| x.t < 20.0)
            .map(|x| -x.boxed.theta.to_degrees())
            .fold(0.0, f64::max),
        steerer_ct: cross_track(&path, tr.iter().map(|x| mm(x.front))),
        box_ct: cross_track(&path, tr.iter().map(|x| mm(x.boxed))),
        time: last.t,
    }
}

/// `p` in the frame of the box at `b` (x along its travel, y to its left), mm.
fn box_frame(b: Pose, p: Pose) -> [f64; 2] {
    let (dx, dy) = (p.x - b.x, p.y - b.y);
    let (s, c) = b.theta.sin_cos();
    [(dx * c + dy * s) * 1000.0, (-dx * s + dy * c) * 1000.0]
}

/// The 90° arc for a front robot starting at `x0` mm on the x axis, heading +x.
fn arc_path(x0: f64) -> Path {
    PathBuilder::new([x0, 0.0], 0.0, 100.0)
        .straight(200.0)
        .arc(2500.0, 90.0)
        .straight(1200.0)
        .path()
}

fn front_x(b: BoxSpec) -> f64 {
    (b.depth / 2.0 + R + 0.0005) * 1000.0
}

/// A seeded poor placement: 50-120 mm off the middle, left on even seeds, right on odd ones.
fn poor_offset(seed: u64) -> f64 {
    let mag = Rng::new(seed ^ 0xF_1611).uniform(0.05, 0.12) as f64;
    if seed % 2 == 0 { mag } else { -mag }
}

fn print(name: &str, r: &Run, ok: bool) {
    println!(
        "{name} seed {:2}: offset {:+5.0} mm -> {} in {:5.1} s, box heading {:6.1}° (path {:5.1}°, \
         face error {:4.1}°), wrong-way turn {:4.1}°, cross-track steerer max {:5.0} rms {:4.0} mm \
         (odometry: max {:4.0}), box max {:5.0} rms {:4.0} mm; slides on the faces: steerer \
         {:3.0} mm, pusher {:3.0} mm{}",
        r.seed,
        r.offset,
        if r.finished { "end" } else { "no end" },
        r.time,
        r.heading,
        r.path_dir,
        r.face_error(),
        r.wrong_way,
        r.steerer_ct.0,
        r.steerer_ct.1,
        r.believed_ct,
        r.box_ct.0,
        r.box_ct.1,
        r.front_slide,
        r.rear_slide,
        if ok { "" } else { "  FAIL" }
    );
}

const SEEDS: u64 = 20;

#[test]
fn ninety_degree_arc_recovers_from_a_poor_placement() {
    let runs = in_parallel(SEEDS, |seed| {
        let b = BoxSpec::STANDARD;
        let brake = SteerParams::default().compliance;
        run_path(
            seed,
            b,
            poor_offset(seed),
            brake,
            arc_path(front_x(b)),
            150.0,
        )
    });
    let ok = |r: &Run| r.finished && r.face_error() <= 10.0;
    for r in &runs {
        print("arc", r, ok(r));
    }
    let n_ok = runs.iter().filter(|r| ok(r)).count();
    let left: Vec<&Run> = runs.iter().filter(|r| r.offset > 0.0).collect();
    let wrong = left.iter().filter(|r| r.wrong_way >= 1.0).count();
    // Figure 11 (b)-(d): turned the wrong way first, and recovered.
    let recovered = left.iter().filter(|r| r.wrong_way >= 1.0 && ok(r)).count();
    println!(
        "90° arc: {n_ok}/{} succeed; Pusher on the left: {wrong}/{} first turn the box the wrong \
         way (by up to {:.1}°) and recover",
        runs.len(),
        left.len(),
        left.iter().map(|r| r.wrong_way).fold(0.0, f64::max)
    );
    common::experiment(
        "Pusher/Steerer, 90° arc, Pusher poorly placed",
        runs.len(),
        n_ok,
        &format!(
            "faces within 10° of perpendicular to the path at its end; with the Pusher on the left {recovered}/{} turned the box the wrong way first and recovered (asserted: at least half, and every one that turned the wrong way recovered)",
            left.len()
        ),
        "section 5.3, Figure 11: the pair recovers from a poor initial placement",
    );
    // Allow one failure of 20.
    assert!(n_ok + 1 >= runs.len(), "{n_ok}/{} succeeded", runs.len());
    // By its own odometry the Steerer tracks the arc as pure pursuit does: it cuts inside a curve
    // of radius R by L²/2R (L its lookahead), 32 mm here, and by no more.
    let l = SteerParams::default().lookahead as f64;
    let cut = l * l / (2.0 * 2500.0);
    for r in &runs {
        assert!(
            (r.believed_ct - cut).abs() <= 3.0,
            "seed {}: odometric cross-track {:.1} mm, pure pursuit's L²/2R = {cut:.1} mm",
            r.seed,
            r.believed_ct
        );
    }
    // Figure 11 (b)-(d): the poor placement does turn the box the wrong way first, and the pair
    // recovers.
    assert!(
        recovered * 2 >= left.len() && recovered == wrong,
        "{recovered}/{} turned the wrong way first and recovered ({wrong} turned the wrong way)",
        left.len()
    );
}

/// A far placement: 120-200 mm off the middle (of a 400 mm half face), left on even seeds.
fn far_offset(seed: u64) -> f64 {
    let mag = Rng::new(seed ^ 0xFA_1611).uniform(0.12, 0.2) as f64;
    if seed % 2 == 0 { mag } else { -mag }
}

#[test]
fn ninety_degree_arc_recovers_from_a_far_placement() {
    let runs = in_parallel(SEEDS, |seed| {
        let b = BoxSpec::STANDARD;
        let brake = SteerParams::default().compliance;
        run_path(
            seed,
            b,
            far_offset(seed),
            brake,
            arc_path(front_x(b)),
            150.0,
        )
    });
    let ok = |r: &Run| r.finished && r.face_error() <= 10.0;
    for r in &runs {
        print("far", r, ok(r));
    }
    let n_ok = runs.iter().filter(|r| ok(r)).count();
    // The steer module's moment balance: the Steerer turns the box back only while the Pusher
    // is less than (w/2)·N/(F + N) off the middle (N the brake, F the floor friction).
    let b = BoxSpec::STANDARD;
    let Compliance::Brake { torque } = SteerParams::default().compliance else {
        panic!("the default compliance is a brake");
    };
    let (brake, floor) = (torque as f64, b.floor_friction * b.mass * STANDARD_GRAVITY);
    let within = 1000.0 * b.width / 2.0 * brake / (floor + brake);
    let inside: Vec<&Run> = runs.iter().filter(|r| r.offset.abs() <= within).collect();
    let inside_ok = inside.iter().filter(|r| ok(r)).count();
    println!(
        "90° arc, Pusher 120-200 mm off the middle: {n_ok}/{} succeed; {inside_ok}/{} within the moment balance's {within:.0} mm",
        runs.len(),
        inside.len()
    );
    common::experiment(
        "Pusher/Steerer, 90° arc, Pusher 120-200 mm off the middle",
        runs.len(),
        n_ok,
        &format!(
            "faces within 10° of perpendicular to the path at its end; every placement within the moment balance's {within:.0} mm recovered (asserted, and at least 17 in 20 overall)"
        ),
        "section 5.3, Figure 11: the pair recovers from a poor initial placement",
    );
    assert_eq!(inside_ok, inside.len(), "within {within:.0} mm");
    assert!(
        n_ok * 20 >= 17 * runs.len(),
        "{n_ok}/{} succeeded",
        runs.len()
    );
}

#[test]
fn a_free_rolling_steerer_does_not_steer() {
    let runs = in_parallel(SEEDS, |seed| {
        let b = BoxSpec::STANDARD;
        run_path(seed, b, 0.0, Compliance::Free, arc_path(front_x(b)), 100.0)
    });
    let ok = |r: &Run| r.finished && r.face_error() <= 10.0;
    for r in &runs {
        print("free", r, ok(r));
    }
    let n_ok = runs.iter().filter(|r| ok(r)).count();
    let mean = runs.iter().map(|r| r.heading).sum::<f64>() / runs.len() as f64;
    println!(
        "free compliance: {n_ok}/{} succeed; mean box heading at the end {mean:.1}° (the path \
         turns 90°)",
        runs.len()
    );
    assert_eq!(n_ok, 0);
    assert!(mean.abs() < 30.0, "mean heading {mean:.1}°");
}

/// Seeds of the 15.24 m run: each is 190 simulated seconds, so it runs half the seeds of the
/// others to keep this file near a minute of wall time.
const SEEDS_50_FT: u64 = 10;

/// The 15.24 m path.
fn fifty_feet(x0: f64) -> Path {
    let pb = PathBuilder::new([x0, 0.0], 0.0, 100.0)
        .straight(500.0)
        .arc(3000.0, 60.0)
        .straight(1500.0)
        .arc(2500.0, -90.0)
        .straight(1000.0)
        .arc(3000.0, 60.0);
    let so_far = pb.path().length() as f64;
    pb.straight(15240.0 - so_far).path()
}

#[test]
fn fifty_foot_curving_path() {
    let runs = in_parallel(SEEDS_50_FT, |seed| {
        let b = BoxSpec::STANDARD;
        let offset = Rng::new(seed ^ 0x50F7).uniform(-0.05, 0.05) as f64;
        let path = fifty_feet(front_x(b));
        assert!((path.length() - 15240.0).abs() < 1.0);
        let brake = SteerParams::default().compliance;
        run_path(seed, b, offset, brake, path, 300.0)
    });
    let ok = |r: &Run| r.finished && r.face_error() <= 10.0;
    for r in &runs {
        print("50 ft", r, ok(r));
    }
    let n_ok = runs.iter().filter(|r| ok(r)).count();
    let worst = |f: fn(&Run) -> f64| runs.iter().map(f).fold(0.0, f64::max);
    let mean = |f: fn(&Run) -> f64| runs.iter().map(f).sum::<f64>() / runs.len() as f64;
    println!(
        "15.24 m: {n_ok}/{} succeed; cross-track, Steerer: max {:.0} mm (worst run), RMS {:.0} mm \
         mean, by its own odometry max {:.0} mm; box centre: max {:.0} mm, RMS {:.0} mm mean; \
         time {:.0}-{:.0} s",
        runs.len(),
        worst(|r| r.steerer_ct.0),
        mean(|r| r.steerer_ct.1),
        worst(|r| r.believed_ct),
        worst(|r| r.box_ct.0),
        mean(|r| r.box_ct.1),
        runs.iter().map(|r| r.time).fold(f64::INFINITY, f64::min),
        worst(|r| r.time),
    );
    common::experiment(
        "Pusher/Steerer, 15.24 m (50 ft) curving path",
        runs.len(),
        n_ok,
        &format!(
            "cross-track: Steerer max {:.0} mm, box centre max {:.0} mm, RMS {:.0} mm",
            worst(|r| r.steerer_ct.0),
            worst(|r| r.box_ct.0),
            mean(|r| r.box_ct.1)
        ),
        "section 5.3: steering a box along a path (the report's runs: 50 ft)",
    );
    assert!(n_ok + 1 >= runs.len(), "{n_ok}/{} succeeded", runs.len());
    // The box centre's cross-track: at most 700 mm in any run, its RMS at most 160 mm on average.
    assert!(worst(|r| r.box_ct.0) <= 700.0);
    assert!(mean(|r| r.box_ct.1) <= 160.0);
}

/// Seeds of the S of waypoints.
const SEEDS_S: u64 = 10;

/// An S given as a user gives it, four waypoints for the front robot's centre from `x0` mm:
/// 2 m straight, a 34° left corner, 2.5 m, a 34° right corner, 2.5 m.
fn s_of_waypoints(x0: f64) -> Vec<[f32; 2]> {
    let turn = 34f64.to_radians();
    let p1 = [x0 + 2000.0, 0.0];
    let p2 = [p1[0] + 2500.0 * turn.cos(), 2500.0 * turn.sin()];
    let p3 = [p2[0] + 2500.0, p2[1]];
    [[x0, 0.0], p1, p2, p3]
        .iter()
        .map(|p| [p[0] as f32, p[1] as f32])
        .collect()
}

#[test]
fn an_s_of_waypoints_is_followed_with_its_corners_rounded() {
    // Even jobs follow the rounded path, odd ones the same seed's waypoints as drawn.
    let runs = in_parallel(2 * SEEDS_S, |i| {
        let (seed, b) = (i / 2, BoxSpec::STANDARD);
        let waypoints = s_of_waypoints(front_x(b));
        let path = if i % 2 == 0 {
            Path::rounded(&waypoints, CORNER_RADIUS).unwrap()
        } else {
            Path::new(&waypoints).unwrap()
        };
        let offset = Rng::new(seed ^ 0x5_C0A7).uniform(-0.05, 0.05) as f64;
        let brake = SteerParams::default().compliance;
        run_path(seed, b, offset, brake, path, 200.0)
    });
    let ok = |r: &Run| r.finished && r.face_error() <= 10.0 && r.box_ct.0 <= 400.0;
    let with: Vec<&Run> = runs.iter().step_by(2).collect();
    let without: Vec<&Run> = runs.iter().skip(1).step_by(2).collect();
    for r in &with {
        print("S rounded", r, ok(r));
    }
    for r in &without {
        print("S as drawn", r, ok(r));
    }
    let n_ok = with.iter().filter(|r| ok(r)).count();
    let n_drawn = without.iter().filter(|r| ok(r)).count();
    let worst = with.iter().map(|r| r.box_ct.0).fold(0.0, f64::max);
    println!(
        "S of waypoints: rounded to {CORNER_RADIUS} mm {n_ok}/{} succeed (box centre max {worst:.0} \
         mm off the path); as drawn {n_drawn}/{}",
        with.len(),
        without.len()
    );
    common::experiment(
        "Pusher/Steerer, an S of four waypoints (34° corners both ways, 7 m), corners rounded to 2 m",
        with.len(),
        n_ok,
        &format!(
            "box centre within 400 mm of the path (max {worst:.0} mm), faces within 10° at the end; the same waypoints unrounded: {n_drawn}/{} (measured, not asserted)",
            without.len()
        ),
        "section 5.3: steering a box along a path",
    );
    assert!(n_ok + 1 >= with.len(), "{n_ok}/{} succeeded", with.len());
}

/// Draws of the S family.
const FAMILY_DRAWS: u64 = 40;

/// A box from the report's envelope, drawn from `g`: 0.4-1.2 m deep, faces 0.5-1.83 m (six robot
/// diameters), 10-30 kg (twice TOMMY), μ_s 0.3-0.5 but at most the 130 N of floor friction the
/// default brake leaves the Pusher room for (see the `steer` module docs), centre of friction up
/// to 20 % of the depth and of the face off the middle.
fn envelope_box(g: &mut Rng) -> BoxSpec {
    let mut u = |a: f64, b: f64| g.uniform(a as f32, b as f32) as f64;
    let (depth, width, mass) = (u(0.4, 1.2), u(0.5, 1.83), u(10.0, 30.0));
    let floor_friction = u(0.3, 0.5).min(130.0 / (mass * STANDARD_GRAVITY));
    let cof = [u(-0.2, 0.2) * depth, u(-0.2, 0.2) * width];
    BoxSpec {
        depth,
        width,
        mass,
        floor_friction,
        cof,
    }
}

/// An S of four waypoints drawn from `g` for a front robot starting at `x0` mm: 1-2 m
/// straight, a corner of 15-40° (left on even draws), 2-3 m, the opposite corner, 1.5-2.5 m.
fn random_s(g: &mut Rng, x0: f64, left: bool) -> Vec<[f32; 2]> {
    let mut u = |a: f64, b: f64| g.uniform(a as f32, b as f32) as f64;
    let (first, turn, leg, last) = (
        u(1000.0, 2000.0),
        u(15.0, 40.0).to_radians() * if left { 1.0 } else { -1.0 },
        u(2000.0, 3000.0),
        u(1500.0, 2500.0),
    );
    let p1 = [x0 + first, 0.0];
    let p2 = [p1[0] + leg * turn.cos(), leg * turn.sin()];
    let p3 = [p2[0] + last, p2[1]];
    [[x0, 0.0], p1, p2, p3]
        .iter()
        .map(|p| [p[0] as f32, p[1] as f32])
        .collect()
}

#[test]
fn random_s_paths_with_boxes_from_the_envelope() {
    let runs = in_parallel(FAMILY_DRAWS, |seed| {
        let mut g = Rng::new(seed ^ 0xFA_3117);
        let b = envelope_box(&mut g);
        let path = Path::rounded(&random_s(&mut g, front_x(b), seed % 2 == 0), CORNER_RADIUS);
        let path = path.unwrap();
        let offset = g.uniform(-0.05, 0.05) as f64;
        let brake = SteerParams::default().compliance;
        // 50 mm/s on average, and 40 s to spare.
        let limit = 40.0 + path.length() as f64 / 50.0;
        (b, run_path(seed, b, offset, brake, path, limit))
    });
    let stalled = |r: &Run| !r.finished;
    let strayed = |r: &Run| r.box_ct.0 > 400.0;
    let turned = |r: &Run| r.face_error() > 10.0;
    let ok = |r: &Run| !stalled(r) && !strayed(r) && !turned(r);
    for (b, r) in &runs {
        println!(
            "S family box {:.2} × {:.2} m, {:.0} kg, {:.0} N of floor friction, centre of friction \
             ({:+.0}, {:+.0}) mm",
            b.depth,
            b.width,
            b.mass,
            b.floor_friction * b.mass * STANDARD_GRAVITY,
            b.cof[0] * 1000.0,
            b.cof[1] * 1000.0
        );
        print("S family", r, ok(r));
    }
    let count = |f: &dyn Fn(&Run) -> bool| runs.iter().filter(|(_, r)| f(r)).count();
    let n_ok = count(&ok);
    let kinds = format!(
        "failures: {} stalled (the Steerer short of the path's end), {} strayed (box centre more \
         than 400 mm off the path), {} turned (faces more than 10° off at the end)",
        count(&stalled),
        count(&|r: &Run| !stalled(r) && strayed(r)),
        count(&|r: &Run| !stalled(r) && !strayed(r) && turned(r)),
    );
    println!("S family: {n_ok}/{} succeed; {kinds}", runs.len());
    common::experiment(
        "Pusher/Steerer, random S of waypoints (15-40° corners rounded to 2 m), boxes from the envelope (up to 1.83 m faces, 30 kg, 130 N, centre of friction 20 % off)",
        runs.len(),
        n_ok,
        &format!("{kinds} (asserted: 90 %)"),
        "section 5.3: steering a box along a path",
    );
    assert!(
        n_ok * 10 >= runs.len() * 9,
        "{n_ok}/{} succeeded",
        runs.len()
    );
}

#[test]
fn path_checks_its_points_and_locates_points() {
    assert_eq!(Path::new(&[[0.0, 0.0]]), Err(PathError::TooFew { len: 1 }));
    assert_eq!(
        Path::new(&[[0.0, 0.0], [f32::NAN, 1.0]]),
        Err(PathError::NotFinite { index: 1 })
    );
    assert_eq!(
        Path::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]]),
        Err(PathError::Repeated { index: 2 })
    );
    let many = vec![[0.0f32, 0.0]; 300];
    assert_eq!(Path::new(&many), Err(PathError::TooMany { len: 300 }));
    assert_eq!(
        PathError::NotFinite { index: 3 }.to_string(),
        "path point 3 has a NaN or infinite coordinate"
    );
    // An L: 1000 mm along +x, then 1000 mm along +y.
    let p = Path::new(&[[0.0, 0.0], [1000.0, 0.0], [1000.0, 1000.0]]).unwrap();
    assert_eq!(p.length(), 2000.0);
    let at = p.locate([400.0, 30.0]);
    assert_eq!((at.segment, at.along, at.cross), (0, 400.0, 30.0));
    let at = p.locate([1100.0, 500.0]);
    assert_eq!((at.segment, at.along, at.cross), (1, 1500.0, -100.0));
    // Past the end, the last segment goes straight on.
    assert_eq!(p.point_at(2500.0), [1000.0, 1500.0]);
    assert_eq!(p.direction_at(1500.0), 90.0);
    assert_eq!(p.reversed().points()[0], [1000.0, 1000.0]);
}

#[test]
fn bad_settings_are_errors_naming_them() {
    let robot = mobot_core::Robot::new(mobot_core::mock::MockBus::new());
    let path = Path::new(&[[0.0, 0.0], [1000.0, 0.0]]).unwrap();
    for (bad, name) in [
        (
            SteerParams {
                lookahead: f32::NAN,
                ..SteerParams::default()
            },
            "lookahead",
        ),
        (
            SteerParams {
                compliance: Compliance::Brake { torque: -1.0 },
                ..SteerParams::default()
            },
            "compliance.torque",
        ),
    ] {
        let mut fut = std::pin::pin!(steer(&robot, &path, &bad));
        let out = run_until_ready(&robot, fut.as_mut(), Seconds(0.01), 10);
        assert!(
            matches!(out, Some(Err(MotionError::Arg(ArgError { name: n, .. }))) if n == name),
            "{name}: {out:?}"
        );
    }
    let bad = PusherSteererParams {
        yield_time: -1.0,
        ..PusherSteererParams::default()
    };
    let plan = [path];
    let mut fut = std::pin::pin!(pusher_steerer(&robot, &plan, Role::Pusher, &bad));
    let out = run_until_ready(&robot, fut.as_mut(), Seconds(0.01), 10);
    assert!(
        matches!(
            out,
            Some(Err(MotionError::Arg(ArgError {
                name: "yield_time",
                ..
            })))
        ),
        "{out:?}"
    );
}
