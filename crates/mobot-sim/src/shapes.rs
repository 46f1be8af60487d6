//! Object footprints: geometry, mass properties and support-point sampling (SI units, body frame).

use crate::friction::Support;

/// Robot diameter the furniture presets are scaled to (TOMMY/LILY ≈ 12 in), metres.
pub const ROBOT_DIAMETER: f64 = 0.305;

/// Couch preset: six robot diameters long (the report's largest object, 6 × 305 mm = 1830 mm) and
/// 760 mm deep, a typical three-seater.
pub const COUCH_SIZE: [f64; 2] = [6.0 * ROBOT_DIAMETER, 0.760];

/// File-cabinet preset: a two-drawer lateral cabinet seen from above, 460 mm wide × 710 mm deep.
pub const FILE_CABINET_SIZE: [f64; 2] = [0.460, 0.710];

/// Default number of support points per body.
///
/// A 14 × 14 cell-centred grid on a square (the count is kept for other aspect ratios, with
/// near-square cells). The midpoint rule's error is O(h²) away from the centre of rotation: the
/// discrete friction wrench is within 0.41 % of the limit of the continuous §1 integral over a
/// spread of rotation centres (test `support_discretisation`, 0.18 % at 20 × 20), and the
/// simulated §3 sticking twists are within 0.16 % of the exact ones (test
/// `sticking_push_matches_exact_twist`; 0.10 % at 20 × 20), far inside the 3 % asked. The floor
/// friction is the largest cost of a step with furniture in it (benches/sim_step), and 400 points
/// cost twice what 196 do for no visible gain.
pub const DEFAULT_SUPPORT_POINTS: usize = 196;

/// The footprint of an object, in the object's own frame (metres).
#[derive(Clone, Debug, PartialEq)]
pub enum Shape {
    /// A rectangle centred on the frame origin: `width` along x, `depth` along y.
    Box {
        /// Extent along the object's x axis, metres.
        width: f64,
        /// Extent along the object's y axis, metres.
        depth: f64,
    },
    /// The couch preset ([`COUCH_SIZE`]), long axis along x.
    Couch,
    /// The file-cabinet preset ([`FILE_CABINET_SIZE`]).
    FileCabinet,
    /// A simple polygon (convex or concave, either winding, no self-intersections); its points
    /// are in the object's frame.
    Polygon {
        /// The vertices, in order.
        points: Vec<[f64; 2]>,
    },
}

impl Shape {
    /// The polygon outline, counter-clockwise.
    pub fn outline(&self) -> Vec<[f64; 2]> {
        let rect = |w: f64, d: f64| {
            let (hx, hy) = (w / 2.0, d / 2.0);
            vec![[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]]
        };
        match self {
            Shape::Box { width, depth } => rect(*width, *depth),
            Shape::Couch => rect(COUCH_SIZE[0], COUCH_SIZE[1]),
            Shape::FileCabinet => rect(FILE_CABINET_SIZE[0], FILE_CABINET_SIZE[1]),
            Shape::Polygon { points } => {
                let mut p = points.clone();
                if signed_area(&p) < 0.0 {
                    p.reverse();
                }
                p
            }
        }
    }

    /// Rectangle dimensions, if the shape is a rectangle centred on its frame.
    pub fn rectangle(&self) -> Option<[f64; 2]> {
        match self {
            Shape::Box { width, depth } => Some([*width, *depth]),
            Shape::Couch => Some(COUCH_SIZE),
            Shape::FileCabinet => Some(FILE_CABINET_SIZE),
            Shape::Polygon { .. } => None,
        }
    }

    /// Checks the shape is usable: finite positive extents, a simple polygon with area.
    pub fn validate(&self) -> Result<(), String> {
        if let Some([w, d]) = self.rectangle() {
            if !(w.is_finite() && d.is_finite() && w > 0.0 && d > 0.0) {
                return Err(format!(
                    "box size must be finite and positive, got {w} × {d}"
                ));
            }
            return Ok(());
        }
        let p = self.outline();
        if p.len() < 3 {
            return Err("a polygon needs at least 3 points".into());
        }
        if p.iter().any(|q| !(q[0].is_finite() && q[1].is_finite())) {
            return Err("polygon points must be finite".into());
        }
        if signed_area(&p).abs() < 1e-10 {
            return Err("polygon has no area".into());
        }
        let n = p.len();
        for i in 0..n {
            for j in i + 1..n {
                // Adjacent edges share a vertex; skip them.
                if j == i + 1 || (i == 0 && j == n - 1) {
                    continue;
                }
                if segments_cross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]) {
                    return Err("polygon edges intersect (not a simple polygon)".into());
                }
            }
        }
        Ok(())
    }

    /// Area (m²), centroid (body frame) and polar second moment of area about the centroid (m⁴),
    /// by the shoelace formulas (valid for concave simple polygons too).
    pub fn area_properties(&self) -> (f64, [f64; 2], f64) {
        let p = self.outline();
        let n = p.len();
        let (mut a, mut cx, mut cy, mut jx, mut jy) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for i in 0..n {
            let (x0, y0) = (p[i][0], p[i][1]);
            let (x1, y1) = (p[(i + 1) % n][0], p[(i + 1) % n][1]);
            let cr = x0 * y1 - x1 * y0;
            a += cr;
            cx += (x0 + x1) * cr;
            cy += (y0 + y1) * cr;
            jx += (y0 * y0 + y0 * y1 + y1 * y1) * cr;
            jy += (x0 * x0 + x0 * x1 + x1 * x1) * cr;
        }
        a *= 0.5;
        cx /= 6.0 * a;
        cy /= 6.0 * a;
        // Second moments about the origin, then shifted to the centroid.
        let j0 = (jx + jy) / 12.0;
        let j = j0 - a * (cx * cx + cy * cy);
        (a, [cx, cy], j)
    }

    /// Whether the outline is convex.
    pub fn is_convex(&self) -> bool {
        let p = self.outline();
        let n = p.len();
        (0..n).all(|i| cross3(p[i], p[(i + 1) % n], p[(i + 2) % n]) >= -1e-15)
    }

    /// Convex pieces covering the polygon (itself if convex, else ear-clipped triangles).
    pub fn convex_pieces(&self) -> Vec<Vec<[f64; 2]>> {
        if self.is_convex() {
            return vec![self.outline()];
        }
        ear_clip(&self.outline())
    }

    /// The uniform-pressure support: about `n` points on a cell-centred grid, each carrying its
    /// cell's area. Rectangles get an exact `n_x × n_y` tiling with near-square cells (so a thin
    /// rod gets points along its length, never fewer than one across); polygons keep the grid
    /// cells whose centres fall inside, refining the grid until at least `n` are inside.
    pub fn support(&self, n: usize) -> Result<Support, String> {
        let n = n.max(1);
        if let Some([w, d]) = self.rectangle() {
            let nx = (libm::sqrt(n as f64 * w / d)).round().max(1.0) as usize;
            let ny = ((n as f64 / nx as f64).round().max(1.0)) as usize;
            let (hx, hy) = (w / nx as f64, d / ny as f64);
            let mut pts = Vec::with_capacity(nx * ny);
            for j in 0..ny {
                for i in 0..nx {
                    pts.push([
                        -w / 2.0 + (i as f64 + 0.5) * hx,
                        -d / 2.0 + (j as f64 + 0.5) * hy,
                    ]);
                }
            }
            let area = vec![hx * hy; pts.len()];
            return Support::new(pts, area);
        }
        let p = self.outline();
        let (area, _, _) = self.area_properties();
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        for q in &p {
            for k in 0..2 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
        let mut h = libm::sqrt(area / n as f64);
        for _ in 0..40 {
            let nx = ((hi[0] - lo[0]) / h).ceil().max(1.0) as usize;
            let ny = ((hi[1] - lo[1]) / h).ceil().max(1.0) as usize;
            // Centre the grid on the bounding box so symmetric shapes get symmetric points.
            let ox = lo[0] + 0.5 * ((hi[0] - lo[0]) - nx as f64 * h);
            let oy = lo[1] + 0.5 * ((hi[1] - lo[1]) - ny as f64 * h);
            let mut pts = Vec::new();
            for j in 0..ny {
                for i in 0..nx {
                    let c = [ox + (i as f64 + 0.5) * h, oy + (j as f64 + 0.5) * h];
                    if point_in_polygon(c, &p) {
                        pts.push(c);
                    }
                }
            }
            if pts.len() >= n {
                let a = vec![h * h; pts.len()];
                return Support::new(pts, a);
            }
            h /= 1.1;
        }
        Err("could not sample support points inside the polygon".into())
    }
}

fn signed_area(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1])
        .sum::<f64>()
        * 0.5
}

fn cross3(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

fn segments_cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let d1 = cross3(c, d, a);
    let d2 = cross3(c, d, b);
    let d3 = cross3(a, b, c);
    let d4 = cross3(a, b, d);
    ((d1 > 0.0) != (d2 > 0.0))
        && ((d3 > 0.0) != (d4 > 0.0))
        && d1 != 0.0
        && d2 != 0.0
        && d3 != 0.0
        && d4 != 0.0
}

/// Even–odd point-in-polygon test.
pub(crate) fn point_in_polygon(q: [f64; 2], p: &[[f64; 2]]) -> bool {
    let n = p.len();
    let mut inside = false;
    let mut j = n - 1;
    for i in 0..n {
        let (a, b) = (p[i], p[j]);
        if (a[1] > q[1]) != (b[1] > q[1]) {
            let x = a[0] + (q[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            if q[0] < x {
                inside = !inside;
            }
        }
        j = i;
    }
    inside
}

/// Ear-clipping triangulation of a simple counter-clockwise polygon (O(n³), fine for furniture).
fn ear_clip(p: &[[f64; 2]]) -> Vec<Vec<[f64; 2]>> {
    let mut idx: Vec<usize> = (0..p.len()).collect();
    let mut tris = Vec::new();
    while idx.len() > 3 {
        let m = idx.len();
        let mut clipped = false;
        for k in 0..m {
            let (ia, ib, ic) = (idx[(k + m - 1) % m], idx[k], idx[(k + 1) % m]);
            let (a, b, c) = (p[ia], p[ib], p[ic]);
            if cross3(a, b, c) <= 1e-15 {
                continue; // reflex or degenerate corner
            }
            let blocked = idx.iter().any(|&j| {
                j != ia && j != ib && j != ic && {
                    let q = p[j];
                    cross3(a, b, q) >= 0.0 && cross3(b, c, q) >= 0.0 && cross3(c, a, q) >= 0.0
                }
            });
            if blocked {
                continue;
            }
            tris.push(vec![a, b, c]);
            idx.remove(k);
            clipped = true;
            break;
        }
        if !clipped {
            // Numerically stuck (collinear runs): drop the flattest vertex and go on.
            let m = idx.len();
            let k = (0..m)
                .min_by(|&x, &y| {
                    let fx = cross3(p[idx[(x + m - 1) % m]], p[idx[x]], p[idx[(x + 1) % m]]).abs();
                    let fy = cross3(p[idx[(y + m - 1) % m]], p[idx[y]], p[idx[(y + 1) % m]]).abs();
                    fx.total_cmp(&fy)
                })
                .unwrap_or(0);
            idx.remove(k);
        }
    }
    if idx.len() == 3 && cross3(p[idx[0]], p[idx[1]], p[idx[2]]) > 1e-15 {
        tris.push(vec![p[idx[0]], p[idx[1]], p[idx[2]]]);
    }
    tris
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rectangle_area_properties() {
        let s = Shape::Box {
            width: 2.0,
            depth: 1.0,
        };
        let (a, c, j) = s.area_properties();
        assert!((a - 2.0).abs() < 1e-12);
        assert!(c[0].abs() < 1e-12 && c[1].abs() < 1e-12);
        // J = A (w² + d²) / 12
        assert!((j - 2.0 * 5.0 / 12.0).abs() < 1e-12);
    }

    #[test]
    fn concave_polygon_support_and_pieces() {
        // An L shape: area 3 (unit squares).
        let l = Shape::Polygon {
            points: vec![
                [0.0, 0.0],
                [2.0, 0.0],
                [2.0, 1.0],
                [1.0, 1.0],
                [1.0, 2.0],
                [0.0, 2.0],
            ],
        };
        l.validate().unwrap();
        assert!(!l.is_convex());
        let (a, c, _) = l.area_properties();
        assert!((a - 3.0).abs() < 1e-12);
        assert!((c[0] - 5.0 / 6.0).abs() < 1e-12 && (c[1] - 5.0 / 6.0).abs() < 1e-12);
        let pieces = l.convex_pieces();
        let sum: f64 = pieces.iter().map(|t| signed_area(t)).sum();
        assert!((sum - 3.0).abs() < 1e-12);
        let s = l.support(400).unwrap();
        assert!(s.points().len() >= 400);
        assert!(
            s.points()
                .iter()
                .all(|q| point_in_polygon(*q, &l.outline()))
        );
        let cc = s.centroid();
        assert!((cc[0] - 5.0 / 6.0).abs() < 0.02 && (cc[1] - 5.0 / 6.0).abs() < 0.02);
    }

    #[test]
    fn self_intersecting_polygon_rejected() {
        let bow = Shape::Polygon {
            points: vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]],
        };
        assert!(bow.validate().is_err());
    }

    #[test]
    fn rod_grid_has_points_along_its_length() {
        let s = Shape::Box {
            width: 0.01,
            depth: 1.0,
        }
        .support(400)
        .unwrap();
        assert!(s.points().len() >= 200);
    }

    #[test]
    fn tilted_support_hits_requested_cof() {
        let mut s = Shape::Box {
            width: 1.0,
            depth: 0.6,
        }
        .support(400)
        .unwrap();
        s.set_offset([0.2, -0.1]).unwrap();
        let c = s.centre_of_friction();
        let mut m = [0.0; 2];
        for (p, w) in s.points().iter().zip(s.weights()) {
            m[0] += w * p[0];
            m[1] += w * p[1];
        }
        assert!(
            (m[0] - 0.2).abs() < 1e-9 && (m[1] + 0.1).abs() < 1e-9,
            "{m:?} {c:?}"
        );
        assert!(s.weights().iter().all(|w| *w > 0.0));
        assert!(s.set_offset([0.6, 0.0]).is_err());
    }
}

#[cfg(test)]
mod offset_tests {
    use super::*;
    #[test]
    fn moderate_offsets_reachable() {
        let mut s = Shape::Box {
            width: 0.83,
            depth: 0.5,
        }
        .support(400)
        .unwrap();
        s.set_offset([0.1221, 0.0330]).unwrap();
        let mut s = Shape::Box {
            width: 0.83,
            depth: 0.5,
        }
        .support(400)
        .unwrap();
        s.set_offset([-0.3, 0.2]).unwrap();
    }
}
