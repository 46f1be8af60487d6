//! [`Path::rounded`]: a corner becomes an arc of the given radius tangent to both segments (its
//! geometry checked against the formulas: tangent length r·tan(φ/2), length r·φ), a path drawn
//! smooth is left as drawn, and a corner too sharp for its segments is refused naming its point.

use mobot_circuits::{ARC_STEP, CORNER_RADIUS, Path, PathError};

fn dist(a: [f32; 2], b: [f32; 2]) -> f64 {
    ((b[0] as f64 - a[0] as f64).powi(2) + (b[1] as f64 - a[1] as f64).powi(2)).sqrt()
}

/// Checks that `points` lie on the circle about `centre` of `radius` (within 0.05 mm)
/// with chords of at most [`ARC_STEP`].
fn assert_on_arc(points: &[[f32; 2]], centre: [f32; 2], radius: f64) {
    for (i, p) in points.iter().enumerate() {
        let r = dist(centre, *p);
        assert!(
            (r - radius).abs() < 0.05,
            "point {i} {p:?} is {r} mm from the centre"
        );
    }
    for w in points.windows(2) {
        assert!(dist(w[0], w[1]) <= ARC_STEP as f64 + 0.01, "chord {w:?}");
    }
}

#[test]
fn a_right_angle_becomes_a_quarter_circle_tangent_to_both_legs() {
    let r = 2000.0;
    let path = Path::rounded(&[[0.0, 0.0], [5000.0, 0.0], [5000.0, 5000.0]], r).unwrap();
    let pts = path.points();
    // Tangent length r·tan(45°) = r: the arc runs from (3000, 0) to (5000, 2000) about
    // (3000, 2000), and the legs are kept straight up to it.
    assert_eq!(pts[0], [0.0, 0.0]);
    assert!(dist(pts[1], [3000.0, 0.0]) < 0.05, "{:?}", pts[1]);
    assert_eq!(*pts.last().unwrap(), [5000.0, 5000.0]);
    let end = pts.len() - 2;
    assert!(dist(pts[end], [5000.0, 2000.0]) < 0.05, "{:?}", pts[end]);
    assert_on_arc(&pts[1..=end], [3000.0, 2000.0], r as f64);
    // Sampled arcs are a little shorter than the arc: 3000 + πr/2 + 3000 less each chord's
    // shortfall, bounded by the chord count times (arc − chord) of one chord.
    let exact = 6000.0 + std::f64::consts::FRAC_PI_2 * r as f64;
    let chords = (end - 1) as f64;
    let theta = std::f64::consts::FRAC_PI_2 / chords;
    let shortfall = chords * (r as f64 * theta - 2.0 * r as f64 * (theta / 2.0).sin());
    assert!((path.length() as f64 - (exact - shortfall)).abs() < 0.1);
    // Rounding a rounded path changes nothing.
    assert_eq!(Path::rounded(pts, r), Ok(path));
    // The direction turns smoothly: no chord turns more than one chord's angle from the last.
    for w in pts.windows(3) {
        let a = (w[1][1] - w[0][1]).atan2(w[1][0] - w[0][0]);
        let b = (w[2][1] - w[1][1]).atan2(w[2][0] - w[1][0]);
        assert!(((b - a) as f64).abs() <= theta + 1e-4, "kink at {:?}", w[1]);
    }
}

#[test]
fn an_s_of_opposite_corners_bends_each_way_about_its_own_side() {
    let r = CORNER_RADIUS;
    let turn = 34f32.to_radians();
    let p1 = [2000.0, 0.0];
    let p2 = [p1[0] + 2500.0 * turn.cos(), 2500.0 * turn.sin()];
    let p3 = [p2[0] + 2500.0, p2[1]];
    let path = Path::rounded(&[[0.0, 0.0], p1, p2, p3], r).unwrap();
    let t = r * (turn / 2.0).tan();
    // First corner turns left: its centre is r to the left of the first leg, at x = 2000 − t.
    let c1 = [p1[0] - t, r];
    // Second turns right: its centre is r to the right of the last leg, at x = p2.x + t.
    let c2 = [p2[0] + t, p2[1] - r];
    let pts = path.points();
    let on = |c: [f32; 2]| {
        pts.iter()
            .filter(|p| (dist(c, **p) - r as f64).abs() < 0.05)
            .count()
    };
    let steps = (r * turn / ARC_STEP).ceil() as usize;
    assert_eq!(on(c1), steps + 1, "{pts:?}");
    assert_eq!(on(c2), steps + 1, "{pts:?}");
    assert_eq!(pts.len(), 2 + 2 * (steps + 1));
    // The path still ends where it was told to, heading where its last leg heads.
    assert_eq!(*pts.last().unwrap(), p3);
    assert!(path.direction_at(path.length()).abs() < 1e-3);
}

#[test]
fn a_path_drawn_smooth_is_left_as_drawn() {
    // Arcs of the corner radius and more, sampled every 100 mm (as the built-in scenarios'
    // paths are, their points rounded to 0.1 mm), between straights.
    let mut points = vec![[0.0f32, 0.0]];
    let (mut x, mut y, mut h) = (0.0f64, 0.0f64, 0.0f64);
    for (radius, turn_deg) in [
        (f64::INFINITY, 0.0f64),
        (2000.0, 45.0),
        (3000.0, -90.0),
        (2500.0, 60.0),
    ] {
        let length: f64 = if radius.is_finite() {
            radius * turn_deg.to_radians().abs()
        } else {
            500.0
        };
        let n = (length / 100.0).ceil() as usize;
        let dh = if radius.is_finite() {
            turn_deg.to_radians() / n as f64
        } else {
            0.0
        };
        for _ in 0..n {
            let step = length / n as f64;
            // A chord of the arc: along the mean heading of its ends.
            let mid = h + dh / 2.0;
            let chord = if dh == 0.0 {
                step
            } else {
                2.0 * radius * (dh.abs() / 2.0).sin()
            };
            x += chord * mid.cos();
            y += chord * mid.sin();
            h += dh;
            points.push([
                ((x * 10.0).round() / 10.0) as f32,
                ((y * 10.0).round() / 10.0) as f32,
            ]);
        }
        // 300 mm straight after each arc.
        for _ in 0..3 {
            x += 100.0 * h.cos();
            y += 100.0 * h.sin();
            points.push([
                ((x * 10.0).round() / 10.0) as f32,
                ((y * 10.0).round() / 10.0) as f32,
            ]);
        }
    }
    let drawn = Path::new(&points).unwrap();
    assert_eq!(Path::rounded(&points, CORNER_RADIUS), Ok(drawn));
}

#[test]
fn a_corner_too_sharp_for_its_segments_is_refused_naming_it() {
    // A right angle needs 2 m of each leg at a 2 m radius; the second leg has 300 mm.
    let e = Path::rounded(&[[0.0, 0.0], [3000.0, 0.0], [3000.0, 300.0]], 2000.0);
    assert_eq!(
        e,
        Err(PathError::CornerTooTight {
            index: 1,
            turn_deg: 90,
            radius_mm: 2000
        })
    );
    let message = e.unwrap_err().to_string();
    assert!(message.contains("path point 1 turns 90°"), "{message}");
    assert!(message.contains("2000 mm radius"), "{message}");
    // Two corners that fit alone but not together on the 1 m between them: the sharper is named.
    let e = Path::rounded(
        &[
            [0.0, 0.0],
            [3000.0, 0.0],
            [3000.0, 1000.0],
            [6000.0, 1000.0],
        ],
        2000.0,
    );
    assert!(
        matches!(
            e,
            Err(PathError::CornerTooTight {
                turn_deg: 90 | -90,
                ..
            })
        ),
        "{e:?}"
    );
    // A bend drawn smooth but tighter than the radius (a quarter circle of 500 mm, a point every
    // ~50 mm, each turning only 5.6°) is not left as drawn: its points are too close to round.
    let tight: Vec<[f32; 2]> = (0..=16)
        .map(|k| {
            let a = std::f32::consts::FRAC_PI_2 * k as f32 / 16.0;
            [500.0 * a.sin(), 500.0 * (1.0 - a.cos())]
        })
        .collect();
    assert!(matches!(
        Path::rounded(&tight, 2000.0),
        Err(PathError::CornerTooTight { .. })
    ));
    assert!(Path::rounded(&tight, 400.0).is_ok());
    // Turning right back on itself cannot be rounded at all.
    let e = Path::rounded(&[[0.0, 0.0], [3000.0, 0.0], [0.0, 0.0]], 2000.0);
    assert!(
        matches!(
            e,
            Err(PathError::CornerTooTight {
                index: 1,
                turn_deg: 180 | -180,
                ..
            })
        ),
        "{e:?}"
    );
}

#[test]
fn rounding_checks_the_points_and_the_radius() {
    assert_eq!(
        Path::rounded(&[[0.0, 0.0]], 2000.0),
        Err(PathError::TooFew { len: 1 })
    );
    assert_eq!(
        Path::rounded(&[[0.0, 0.0], [0.0, 0.0]], 2000.0),
        Err(PathError::Repeated { index: 1 })
    );
    for bad in [0.0, -1.0, f32::NAN, f32::INFINITY] {
        assert_eq!(
            Path::rounded(&[[0.0, 0.0], [1.0, 0.0]], bad),
            Err(PathError::BadRadius)
        );
    }
    // 40 right-angle corners of a square wave, each arc 16 chords: more than a path holds.
    let mut wave = vec![[0.0f32, 0.0]];
    for k in 0..20 {
        let x = 5000.0 * (k + 1) as f32;
        let (low, high) = if k % 2 == 0 {
            (0.0, 5000.0)
        } else {
            (5000.0, 0.0)
        };
        wave.push([x, low]);
        wave.push([x, high]);
    }
    let e = Path::rounded(&wave, 2000.0);
    assert!(
        matches!(e, Err(PathError::TooManyRounded { len }) if len > 256),
        "{e:?}"
    );
    assert!(
        e.unwrap_err()
            .to_string()
            .contains("more than a path holds (256)")
    );
}
