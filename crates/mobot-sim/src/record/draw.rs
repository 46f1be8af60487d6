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

/// The SVG text of `pic`; `Err` when it has nothing to draw.
pub(super) fn svg(pic: &Picture, options: &RenderOptions) -> Result<String, String> {
    let Picture {
        scene,
        samples,
        events,
        counts,
        ..
    } = pic;
    let Scene {
        bodies,
        robots,
        objects,
        walls,
    } = scene;
    // The snapshots, evenly spaced over the samples.
    let k = options.snapshots.max(2).min(samples.len().max(1));
    let picks: Vec<usize> = (0..k)
        .map(|i| {
            if k == 1 {
                0
            } else {
                (i * (samples.len() - 1) + (k - 1) / 2) / (k - 1)
            }
        })
        .collect();
    // Everything drawn, for the bounds.
    let outline = |name: &str, p: &P| -> Vec<[f64; 2]> {
        match bodies.get(name) {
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
    };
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
    for (_, poses) in samples.iter() {
        for (name, p) in poses {
            for q in outline(name, p) {
                grow(q);
            }
        }
    }
    // Walls are drawn but do not stretch the picture: they are clipped to the bodies' extent.
    for e in events.iter() {
        grow(e.at);
    }
    if !lo[0].is_finite() {
        return Err("nothing to draw: no finite pose".into());
    }
    let pad = 0.05 * (hi[0] - lo[0]).max(hi[1] - lo[1]).max(500.0);
    let (x0, y1) = (lo[0] - pad, hi[1] + pad);
    let (wmm, hmm) = (hi[0] - lo[0] + 2.0 * pad, hi[1] - lo[1] + 2.0 * pad);
    let map_w = options.width_px.max(200.0);
    let s = map_w / wmm;
    let map_h = (hmm * s).max(120.0);
    let legend_w = 260.0;
    let legend_lines = 8 + robots.len() + objects.len() + k;
    let height = map_h.max(30.0 + 17.0 * legend_lines as f64);
    let px = |q: [f64; 2]| (((q[0] - x0) * s), ((y1 - q[1]) * s));
    let mut svg = String::new();
    let _ = write!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{:.0}" height="{:.0}" viewBox="0 0 {:.0} {:.0}" font-family="sans-serif" font-size="12">"#,
        map_w + legend_w,
        height,
        map_w + legend_w,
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
    let poly = |pts: &[[f64; 2]]| -> String {
        pts.iter()
            .map(|q| {
                let (x, y) = px(*q);
                format!("{x:.1},{y:.1}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    if options.object_frame.is_none() {
        for w in walls.iter() {
            let _ = write!(svg, r##"<polygon points="{}" fill="#595959"/>"##, poly(w));
        }
    }
    // Object snapshots, later ones darker, lettered.
    let letters = "abcdefghijklmnopqrstuvwxyz";
    for (j, &i) in picks.iter().enumerate() {
        let (_, poses) = &samples[i];
        let opacity = 0.06 + 0.3 * j as f64 / (k - 1).max(1) as f64;
        for name in objects.iter() {
            let Some(p) = poses.get(name) else { continue };
            let _ = write!(
                svg,
                r##"<polygon points="{}" fill="#8c5729" fill-opacity="{opacity:.2}" stroke="#8c5729" stroke-width="1.2"/>"##,
                poly(&outline(name, p))
            );
            let (x, y) = px([p.x, p.y]);
            let letter = letters.chars().nth(j % 26).unwrap_or('?');
            let _ = write!(
                svg,
                r##"<text x="{:.1}" y="{:.1}" fill="#5a3515" text-anchor="middle">({letter})</text>"##,
                x,
                y + 4.0
            );
        }
    }
    // Tracks.
    let track = |name: &str| -> Vec<[f64; 2]> {
        samples
            .iter()
            .filter_map(|(_, poses)| poses.get(name).map(|p| [p.x, p.y]))
            .collect()
    };
    for name in objects.iter() {
        let _ = write!(
            svg,
            r##"<polyline points="{}" fill="none" stroke="#8c5729" stroke-width="1" stroke-dasharray="4 3"/>"##,
            poly(&track(name))
        );
    }
    for (ri, name) in robots.iter().enumerate() {
        let c = colour(ri);
        let _ = write!(
            svg,
            r#"<polyline points="{}" fill="none" stroke="{c}" stroke-width="1.6" stroke-opacity="0.85"/>"#,
            poly(&track(name))
        );
        for (j, &i) in picks.iter().enumerate() {
            let Some(p) = samples[i].1.get(name) else {
                continue;
            };
            let last = j + 1 == picks.len();
            let fill = if last { c.as_str() } else { "none" };
            let (cx, cy) = px([p.x, p.y]);
            let front = match bodies.get(name) {
                Some(Body::Disc(r)) => {
                    let _ = write!(
                        svg,
                        r#"<circle cx="{cx:.1}" cy="{cy:.1}" r="{:.1}" fill="{fill}" fill-opacity="0.5" stroke="{c}" stroke-width="1"/>"#,
                        r * s
                    );
                    *r
                }
                Some(Body::Rect(l, _)) => {
                    let _ = write!(
                        svg,
                        r#"<polygon points="{}" fill="{fill}" fill-opacity="0.5" stroke="{c}" stroke-width="1"/>"#,
                        poly(&outline(name, p))
                    );
                    l / 2.0
                }
                _ => 150.0,
            };
            let (hx, hy) = px(p.apply([front, 0.0]));
            let _ = write!(
                svg,
                r#"<line x1="{cx:.1}" y1="{cy:.1}" x2="{hx:.1}" y2="{hy:.1}" stroke="{c}" stroke-width="1.5"/>"#
            );
        }
    }
    for e in events.iter() {
        let (x, y) = px(e.at);
        draw_marker(&mut svg, &e.kind, x, y);
    }
    svg.push_str("</g>");
    // Scale bar.
    let bar = nice(wmm / 5.0);
    let (bx, by) = (12.0, map_h - 14.0);
    let label = if bar >= 1000.0 {
        format!("{} m", bar / 1000.0)
    } else {
        format!("{bar} mm")
    };
    let _ = write!(
        svg,
        r##"<path d="M{bx} {:.1}v6h{:.1}v-6" fill="none" stroke="#000" stroke-width="1.5"/><text x="{:.1}" y="{:.1}" text-anchor="middle">{label}</text>"##,
        by - 6.0,
        bar * s,
        bx + bar * s / 2.0,
        by - 9.0
    );
    // Legend.
    let lx = map_w + 14.0;
    let mut ly = 22.0;
    let mut line = |svg: &mut String, text: &str, bold: bool| {
        let weight = if bold { r#" font-weight="bold""# } else { "" };
        let _ = write!(
            svg,
            r#"<text x="{:.1}" y="{ly:.1}"{weight}>{}</text>"#,
            lx + 22.0,
            esc(text)
        );
        ly += 17.0;
        ly - 17.0
    };
    line(&mut svg, &pic.title, true);
    line(
        &mut svg,
        &format!("seed {}, {:.1} s simulated", pic.seed, pic.end_s),
        false,
    );
    let frame_note = match &options.object_frame {
        Some(o) => format!("in the frame of {o}"),
        None => "world frame, x right, y up".to_string(),
    };
    line(&mut svg, &frame_note, false);
    for (ri, name) in robots.iter().enumerate() {
        let y = line(&mut svg, &format!("robot {name}"), false);
        let _ = write!(
            svg,
            r#"<line x1="{lx:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="{}" stroke-width="3"/>"#,
            y - 4.0,
            lx + 16.0,
            y - 4.0,
            colour(ri)
        );
    }
    for name in objects.iter() {
        let y = line(&mut svg, &format!("object {name} (origin dashed)"), false);
        let _ = write!(
            svg,
            r##"<rect x="{lx:.1}" y="{:.1}" width="16" height="9" fill="#8c5729" fill-opacity="0.3" stroke="#8c5729"/>"##,
            y - 9.0
        );
    }
    for (kind, n) in counts {
        let (label, _) = marker(kind).unwrap_or(("", ""));
        let y = line(&mut svg, &format!("{label} ({n})"), false);
        draw_marker(&mut svg, kind, lx + 8.0, y - 4.0);
    }
    line(&mut svg, "snapshots:", false);
    for (j, &i) in picks.iter().enumerate() {
        let letter = letters.chars().nth(j % 26).unwrap_or('?');
        line(
            &mut svg,
            &format!("({letter}) t = {:.1} s", samples[i].0 as f64 * 1e-9),
            false,
        );
    }
    if let Some(t) = &pic.truncated {
        line(&mut svg, &format!("TRUNCATED: {t}"), true);
    }
    svg.push_str("</svg>\n");
    Ok(svg)
}
