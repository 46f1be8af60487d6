//! The SVG of a picture of a recording, written by hand from what [`render`](super::render)
//! kept of it: the objects' outlines at the snapshots lettered (a), (b), ... as in Figure 11, the
//! tracks, the events marked, a legend (the counts are of every marked event, kept or not)
//! and a scale bar. Walls are drawn but do not stretch the picture (they are clipped to the
//! bodies' extent); in an object's frame they are left out.

use std::collections::BTreeMap;
use std::fmt::Write as _;

use super::render::RenderOptions;
use super::scene::ROBOT_COLOURS;

/// A planar pose, millimetres and radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct P {
    pub(super) x: f64,
    pub(super) y: f64,
    pub(super) th: f64,
}

impl P {
    pub(super) fn apply(&self, q: [f64; 2]) -> [f64; 2] {
        let (s, c) = libm::sincos(self.th);
        [self.x + c * q[0] - s * q[1], self.y + s * q[0] + c * q[1]]
    }

    /// `self` seen from frame `f`.
    pub(super) fn relative_to(&self, f: &P) -> P {
        let (s, c) = libm::sincos(f.th);
        let (dx, dy) = (self.x - f.x, self.y - f.y);
        P {
            x: c * dx + s * dy,
            y: -s * dx + c * dy,
            th: self.th - f.th,
        }
    }
}

/// A body's shape in its own frame, mm.
pub(super) enum Body {
    Object(Vec<[f64; 2]>),
    Disc(f64),
    Rect(f64, f64),
}

/// A marked event where it happened (in the picture's frame).
pub(super) struct Event {
    pub(super) kind: String,
    pub(super) at: [f64; 2],
}

/// Who is what: the recording's first `/scene`.
#[derive(Default)]
pub(super) struct Scene {
    pub(super) bodies: BTreeMap<String, Body>,
    pub(super) robots: Vec<String>,
    pub(super) objects: Vec<String>,
    pub(super) walls: Vec<Vec<[f64; 2]>>,
}

/// Everything drawn.
pub(super) struct Picture {
    pub(super) scene: Scene,
    /// (log time, the bodies' poses in the picture's frame), in order.
    pub(super) samples: Vec<(u64, BTreeMap<String, P>)>,
    pub(super) events: Vec<Event>,
    /// Every marked event of the recording, by kind.
    pub(super) counts: BTreeMap<String, usize>,
    pub(super) title: String,
    pub(super) seed: u64,
    pub(super) end_s: f64,
    /// Why the file is cut off, if it is.
    pub(super) truncated: Option<String>,
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

pub(super) fn marker(kind: &str) -> Option<(&'static str, &'static str)> {
    // (label, colour) of the event kinds the picture marks.
    Some(match kind {
        "impediment" => ("impediment", "#d62728"),
        "collision" => ("collision", "#8b0000"),
        "contact_change" => ("contact made", "#2ca02c"),
        "contact_break" => ("contact broken", "#ff7f0e"),
        "cache_write_out" => ("cache write-out", "#9467bd"),
        "blow_up" => ("blow-up", "#000000"),
        _ => return None,
    })
}

fn draw_marker(svg: &mut String, kind: &str, x: f64, y: f64) {
    let Some((_, c)) = marker(kind) else { return };
    let _ = match kind {
        "impediment" => write!(
            svg,
            r#"<path d="M{:.1} {:.1}l8 8m0 -8l-8 8" stroke="{c}" stroke-width="2"/>"#,
            x - 4.0,
            y - 4.0
        ),
        "collision" => write!(svg, r#"<circle cx="{x:.1}" cy="{y:.1}" r="5" fill="{c}"/>"#),
        "contact_change" => write!(
            svg,
            r#"<circle cx="{x:.1}" cy="{y:.1}" r="2.5" fill="{c}"/>"#
        ),
        "contact_break" => write!(
            svg,
            r#"<circle cx="{x:.1}" cy="{y:.1}" r="3.5" fill="none" stroke="{c}" stroke-width="1.5"/>"#
        ),
        "cache_write_out" => write!(
            svg,
            r#"<rect x="{:.1}" y="{:.1}" width="8" height="8" fill="{c}"/>"#,
            x - 4.0,
            y - 4.0
        ),
        _ => write!(
            svg,
            r#"<path d="M{:.1} {:.1}l14 14m0 -14l-14 14" stroke="{c}" stroke-width="3"/>"#,
            x - 7.0,
            y - 7.0
        ),
    };
}

fn colour(i: usize) -> String {
    let c = ROBOT_COLOURS[i % ROBOT_COLOURS.len()];
    format!(
        "#{:02x}{:02x}{:02x}",
        (c[0] * 255.0).round() as u8,
        (c[1] * 255.0).round() as u8,
        (c[2] * 255.0).round() as u8
    )
}

/// A round scale-bar length (1, 2 or 5 × 10ⁿ mm) near `target` mm.
fn nice(target: f64) -> f64 {
    let p = libm::pow(10.0, libm::floor(libm::log10(target.max(1.0))));
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|k| k * p)
        .rfind(|&v| v <= target)
        .unwrap_or(p)
}

/// The legend's width beside the map, pixels.
const LEGEND_W: f64 = 260.0;

/// The SVG text of `pic`; `Err` when it has nothing to draw.
pub(super) fn svg(pic: &Picture, options: &RenderOptions) -> Result<String, String> {
    let picks = snapshot_picks(pic.samples.len(), options.snapshots);
    let Some((lo, hi)) = extent(pic) else {
        return Err("nothing to draw: no finite pose".into());
    };
    let map = Map::new(lo, hi, options.width_px);
    let mut svg = String::new();
    open_page(&mut svg, &map, pic, picks.len());
    if options.object_frame.is_none() {
        walls(&mut svg, &map, &pic.scene.walls);
    }
    object_snapshots(&mut svg, &map, pic, &picks);
    object_tracks(&mut svg, &map, pic);
    for (ri, name) in pic.scene.robots.iter().enumerate() {
        robot(&mut svg, &map, pic, &picks, ri, name);
    }
    event_markers(&mut svg, &map, &pic.events);
    svg.push_str("</g>");
    scale_bar(&mut svg, &map);
    legend(&mut svg, &map, pic, options, &picks);
    svg.push_str("</svg>\n");
    Ok(svg)
}

/// The samples drawn as snapshots: `wanted` (at least 2, at most one per sample), evenly spaced.
fn snapshot_picks(samples: usize, wanted: usize) -> Vec<usize> {
    let k = wanted.max(2).min(samples.max(1));
    (0..k)
        .map(|i| {
            if k == 1 {
                0
            } else {
                (i * (samples - 1) + (k - 1) / 2) / (k - 1)
            }
        })
        .collect()
}

/// The letter of the `j`th snapshot: (a), (b), ...
fn letter(j: usize) -> char {
    "abcdefghijklmnopqrstuvwxyz"
        .chars()
        .nth(j % 26)
        .unwrap_or('?')
}

impl Scene {
    /// The outline of body `name` at `p` (a disc's bounding corners; a point if unknown).
    fn outline(&self, name: &str, p: &P) -> Vec<[f64; 2]> {
        match self.bodies.get(name) {
            Some(Body::Object(pts)) => pts.iter().map(|q| p.apply(*q)).collect(),
            Some(Body::Rect(l, w)) => [
                [-l / 2.0, -w / 2.0],
                [l / 2.0, -w / 2.0],
                [l / 2.0, w / 2.0],
                [-l / 2.0, w / 2.0],
            ]
            .iter()
            .map(|q| p.apply(*q))
            .collect(),
            Some(Body::Disc(r)) => vec![[p.x - r, p.y - r], [p.x + r, p.y + r]],
            None => vec![[p.x, p.y]],
        }
    }
}

/// The lowest and highest corners of every body's outline in every sample and of every event's
/// place; `None` when none is finite. Walls are drawn but do not stretch the picture: they are
/// clipped to this.
fn extent(pic: &Picture) -> Option<([f64; 2], [f64; 2])> {
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let mut grow = |q: [f64; 2]| {
        if q[0].is_finite() && q[1].is_finite() {
            for d in 0..2 {
                lo[d] = lo[d].min(q[d]);
                hi[d] = hi[d].max(q[d]);
            }
        }
    };
    for (_, poses) in pic.samples.iter() {
        for (name, p) in poses {
            for q in pic.scene.outline(name, p) {
                grow(q);
            }
        }
    }
    for e in pic.events.iter() {
        grow(e.at);
    }
    lo[0].is_finite().then_some((lo, hi))
}

/// The map: the extent, padded, scaled to the page (y up in mm, down in pixels).
struct Map {
    /// The left edge, mm.
    x0: f64,
    /// The top edge, mm.
    y1: f64,
    /// The width shown, mm.
    wmm: f64,
    /// Pixels per mm.
    s: f64,
    /// The map's width, pixels.
    map_w: f64,
    /// The map's height, pixels.
    map_h: f64,
}

impl Map {
    fn new(lo: [f64; 2], hi: [f64; 2], width_px: f64) -> Map {
        let pad = 0.05 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(500.0);
        let (x0, y1) = (lo[0] - pad, hi[1] + pad);
        let (wmm, hmm) = (hi[0] - lo[0] + 2.0 * pad, hi[1] - lo[1] + 2.0 * pad);
        let map_w = width_px.max(200.0);
        let s = map_w / wmm;
        let map_h = (hmm * s).max(120.0);
        Map {
            x0,
            y1,
            wmm,
            s,
            map_w,
            map_h,
        }
    }

    /// Where the point `q` (mm) is on the page.
    fn px(&self, q: [f64; 2]) -> (f64, f64) {
        (((q[0] - self.x0) * self.s), ((self.y1 - q[1]) * self.s))
    }

    /// `pts` as an SVG `points` list.
    fn points(&self, pts: &[[f64; 2]]) -> String {
        pts.iter()
            .map(|q| {
                let (x, y) = self.px(*q);
                format!("{x:.1},{y:.1}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// The page, white and tall enough for the legend of `snapshots` snapshots; the map's background;
/// and the start of the group clipped to the map.
fn open_page(svg: &mut String, map: &Map, pic: &Picture, snapshots: usize) {
    let Map { map_w, map_h, .. } = *map;
    let legend_lines = 8 + pic.scene.robots.len() + pic.scene.objects.len() + snapshots;
    let height = map_h.max(30.0 + 17.0 * legend_lines as f64);
    let _ = write!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{:.0}" height="{:.0}" viewBox="0 0 {:.0} {:.0}" font-family="sans-serif" font-size="12">"#,
        map_w + LEGEND_W,
        height,
        map_w + LEGEND_W,
        height
    );
    let _ = write!(
        svg,
        r##"<rect width="100%" height="100%" fill="#ffffff"/><rect width="{map_w:.0}" height="{map_h:.0}" fill="#f4f3ee"/>"##
    );
    let _ = write!(
        svg,
        r#"<clipPath id="map"><rect width="{map_w:.0}" height="{map_h:.0}"/></clipPath><g clip-path="url(#map)">"#
    );
}

/// The walls, filled grey.
fn walls(svg: &mut String, map: &Map, walls: &[Vec<[f64; 2]>]) {
    for w in walls.iter() {
        let _ = write!(
            svg,
            r##"<polygon points="{}" fill="#595959"/>"##,
            map.points(w)
        );
    }
}

/// The objects at each snapshot, later ones darker, lettered at their origins.
fn object_snapshots(svg: &mut String, map: &Map, pic: &Picture, picks: &[usize]) {
    let k = picks.len();
    for (j, &i) in picks.iter().enumerate() {
        let (_, poses) = &pic.samples[i];
        let opacity = 0.06 + 0.3 * j as f64 / (k - 1).max(1) as f64;
        for name in pic.scene.objects.iter() {
            let Some(p) = poses.get(name) else { continue };
            let _ = write!(
                svg,
                r##"<polygon points="{}" fill="#8c5729" fill-opacity="{opacity:.2}" stroke="#8c5729" stroke-width="1.2"/>"##,
                map.points(&pic.scene.outline(name, p))
            );
            let (x, y) = map.px([p.x, p.y]);
            let _ = write!(
                svg,
                r##"<text x="{:.1}" y="{:.1}" fill="#5a3515" text-anchor="middle">({})</text>"##,
                x,
                y + 4.0,
                letter(j)
            );
        }
    }
}

/// Where body `name` is in every sample that has it.
fn track(pic: &Picture, name: &str) -> Vec<[f64; 2]> {
    pic.samples
        .iter()
        .filter_map(|(_, poses)| poses.get(name).map(|p| [p.x, p.y]))
        .collect()
}

/// Each object's origin's track, dashed.
fn object_tracks(svg: &mut String, map: &Map, pic: &Picture) {
    for name in pic.scene.objects.iter() {
        let _ = write!(
            svg,
            r##"<polyline points="{}" fill="none" stroke="#8c5729" stroke-width="1" stroke-dasharray="4 3"/>"##,
            map.points(&track(pic, name))
        );
    }
}

/// Robot `name` (the `ri`th) in its colour: its track, then its body at each snapshot.
fn robot(svg: &mut String, map: &Map, pic: &Picture, picks: &[usize], ri: usize, name: &str) {
    let c = colour(ri);
    let _ = write!(
        svg,
        r#"<polyline points="{}" fill="none" stroke="{c}" stroke-width="1.6" stroke-opacity="0.85"/>"#,
        map.points(&track(pic, name))
    );
    for (j, &i) in picks.iter().enumerate() {
        let Some(p) = pic.samples[i].1.get(name) else {
            continue;
        };
        let last = j + 1 == picks.len();
        let fill = if last { c.as_str() } else { "none" };
        robot_at(svg, map, &pic.scene, name, p, &c, fill);
    }
}

/// Robot `name` at `p`: its disc or rectangle, and a line from its centre to its front.
fn robot_at(svg: &mut String, map: &Map, scene: &Scene, name: &str, p: &P, c: &str, fill: &str) {
    let (cx, cy) = map.px([p.x, p.y]);
    let front = match scene.bodies.get(name) {
        Some(Body::Disc(r)) => {
            let _ = write!(
                svg,
                r#"<circle cx="{cx:.1}" cy="{cy:.1}" r="{:.1}" fill="{fill}" fill-opacity="0.5" stroke="{c}" stroke-width="1"/>"#,
                r * map.s
            );
            *r
        }
        Some(Body::Rect(l, _)) => {
            let _ = write!(
                svg,
                r#"<polygon points="{}" fill="{fill}" fill-opacity="0.5" stroke="{c}" stroke-width="1"/>"#,
                map.points(&scene.outline(name, p))
            );
            l / 2.0
        }
        _ => 150.0,
    };
    let (hx, hy) = map.px(p.apply([front, 0.0]));
    let _ = write!(
        svg,
        r#"<line x1="{cx:.1}" y1="{cy:.1}" x2="{hx:.1}" y2="{hy:.1}" stroke="{c}" stroke-width="1.5"/>"#
    );
}

/// The marked events where they happened.
fn event_markers(svg: &mut String, map: &Map, events: &[Event]) {
    for e in events.iter() {
        let (x, y) = map.px(e.at);
        draw_marker(svg, &e.kind, x, y);
    }
}

/// A round length's bar at the map's bottom left, labelled.
fn scale_bar(svg: &mut String, map: &Map) {
    let bar = nice(map.wmm / 5.0);
    let (bx, by) = (12.0, map.map_h - 14.0);
    let label = if bar >= 1000.0 {
        format!("{} m", bar / 1000.0)
    } else {
        format!("{bar} mm")
    };
    let _ = write!(
        svg,
        r##"<path d="M{bx} {:.1}v6h{:.1}v-6" fill="none" stroke="#000" stroke-width="1.5"/><text x="{:.1}" y="{:.1}" text-anchor="middle">{label}</text>"##,
        by - 6.0,
        bar * map.s,
        bx + bar * map.s / 2.0,
        by - 9.0
    );
}

/// The legend's lines of text, one under the other, each with room for a key on its left.
struct Legend<'a> {
    svg: &'a mut String,
    /// The left edge of the keys.
    lx: f64,
    /// The next line's baseline.
    ly: f64,
}

impl Legend<'_> {
    /// Writes `text` as the next line and returns its baseline.
    fn line(&mut self, text: &str, bold: bool) -> f64 {
        let weight = if bold { r#" font-weight="bold""# } else { "" };
        let _ = write!(
            self.svg,
            r#"<text x="{:.1}" y="{:.1}"{weight}>{}</text>"#,
            self.lx + 22.0,
            self.ly,
            esc(text)
        );
        let y = self.ly;
        self.ly += 17.0;
        y
    }
}

/// Beside the map: the title, the seed and the time, the frame, who is who, the marked events'
/// counts, the snapshots' times, and whether the recording is cut off.
fn legend(svg: &mut String, map: &Map, pic: &Picture, options: &RenderOptions, picks: &[usize]) {
    let mut legend = Legend {
        svg,
        lx: map.map_w + 14.0,
        ly: 22.0,
    };
    legend.line(&pic.title, true);
    legend.line(
        &format!("seed {}, {:.1} s simulated", pic.seed, pic.end_s),
        false,
    );
    let frame_note = match &options.object_frame {
        Some(o) => format!("in the frame of {o}"),
        None => "world frame, x right, y up".to_string(),
    };
    legend.line(&frame_note, false);
    legend_bodies(&mut legend, &pic.scene);
    legend_events(&mut legend, &pic.counts);
    legend.line("snapshots:", false);
    for (j, &i) in picks.iter().enumerate() {
        let t = pic.samples[i].0 as f64 * 1e-9;
        legend.line(&format!("({}) t = {t:.1} s", letter(j)), false);
    }
    if let Some(t) = &pic.truncated {
        legend.line(&format!("TRUNCATED: {t}"), true);
    }
}

/// Each robot with a line of its colour, each object with a swatch of brown.
fn legend_bodies(legend: &mut Legend<'_>, scene: &Scene) {
    let lx = legend.lx;
    for (ri, name) in scene.robots.iter().enumerate() {
        let y = legend.line(&format!("robot {name}"), false);
        let _ = write!(
            legend.svg,
            r#"<line x1="{lx:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{}" stroke-width="3"/>"#,
            y - 4.0,
            lx + 16.0,
            y - 4.0,
            colour(ri)
        );
    }
    for name in scene.objects.iter() {
        let y = legend.line(&format!("object {name} (origin dashed)"), false);
        let _ = write!(
            legend.svg,
            r##"<rect x="{lx:.1}" y="{:.1}" width="16" height="9" fill="#8c5729" fill-opacity="0.3" stroke="#8c5729"/>"##,
            y - 9.0
        );
    }
}

/// Each kind of marked event with its marker and how many there were.
fn legend_events(legend: &mut Legend<'_>, counts: &BTreeMap<String, usize>) {
    for (kind, n) in counts {
        let (label, _) = marker(kind).unwrap_or(("", ""));
        let y = legend.line(&format!("{label} ({n})"), false);
        draw_marker(legend.svg, kind, legend.lx + 8.0, y - 4.0);
    }
}
