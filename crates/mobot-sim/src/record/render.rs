//! A picture of a recording, readable without Foxglove: the objects' outlines at intervals
//! lettered (a), (b), ... as in Figure 11, the robots' tracks, the events marked, a legend and a
//! scale bar ([`draw`](super::draw)). Optionally in an object's own frame, as Figure 6b draws the
//! robots' motions.
//!
//! The recording is read as a stream ([`render_file`], [`render_stream`]) and what is kept of it
//! is bounded whatever its length: the first `/scene` (who is what), the poses of the bodies it
//! names at up to [`MAX_SAMPLES`] `/tf` samples, and up to [`MAX_EVENTS`] marked events, each
//! decimated evenly over the whole run when there are more (every other one dropped, and the
//! stride doubled, each time the cap is reached; the last sample is always kept). The legend's
//! event counts are of every event. A recording with fewer `/tf` samples than the cap (at the
//! default 10 Hz, runs up to about 400 s) is drawn from all of them.
//!
//! SVG, written by hand; `.png` too with the crate's `png` feature (the same SVG rasterised by
//! resvg, pure Rust). Other extensions are refused with an error naming the file.

use std::collections::BTreeMap;
use std::path::Path;

use serde_json::Value;

use super::decimate::Decimated;
use super::draw::{self, Body, Event, P, Picture, Scene, marker};
use super::{MessageStream, RecordError, RecordedMessage, Recording, io_error};

/// The most `/tf` samples a picture keeps (decimated evenly beyond).
pub const MAX_SAMPLES: usize = 4096;

/// The most marked events a picture places (decimated evenly beyond; all are counted).
pub const MAX_EVENTS: usize = 4096;

/// How to draw.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderOptions {
    /// How many times the objects and robots are drawn along the run (at least 2).
    pub snapshots: usize,
    /// Width of the map, pixels (the legend is beside it).
    pub width_px: f64,
    /// Draw everything in this object's frame (Figure 6b) instead of the world's.
    pub object_frame: Option<String>,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            snapshots: 8,
            width_px: 900.0,
            object_frame: None,
        }
    }
}

/// Draws `rec` into `out` (`.svg` or `.png`) with the default options.
pub fn render(rec: &Recording, out: &Path) -> Result<(), RecordError> {
    render_with(rec, out, &RenderOptions::default())
}

/// Draws `rec` into `out` (`.svg` or `.png`).
pub fn render_with(
    rec: &Recording,
    out: &Path,
    options: &RenderOptions,
) -> Result<(), RecordError> {
    let png = picture_kind(out)?;
    let svg = render_svg(rec, options).map_err(|reason| RecordError::Corrupt {
        file: out.display().to_string(),
        reason,
    })?;
    write_picture(out, svg, png)
}

/// Reads the recording at `recording` as a stream and draws it into `out` (`.svg` or `.png`).
pub fn render_file(
    recording: &Path,
    out: &Path,
    options: &RenderOptions,
) -> Result<(), RecordError> {
    picture_kind(out)?;
    render_stream(MessageStream::open(recording)?, out, options)
}

/// Draws the recording read from `stream` into `out` (`.svg` or `.png`), holding a bounded part
/// of it; a damaged recording is the stream's error.
pub fn render_stream(
    mut stream: MessageStream<'_>,
    out: &Path,
    options: &RenderOptions,
) -> Result<(), RecordError> {
    let png = picture_kind(out)?;
    let mut c = Collector::new(options);
    while let Some(m) = stream.next_message()? {
        c.take(&m);
    }
    let truncated = stream.truncated().map(|t| t.reason.clone());
    // What the recording lacks is said of the recording (and where it is cut, if it is).
    let lacks = |reason: String| match stream.truncated() {
        Some(t) => stream.corrupt(format!(
            "{reason} (the file is cut off after {} bytes: {})",
            t.valid_bytes, t.reason
        )),
        None => stream.corrupt(reason),
    };
    let pic = c
        .finish(stream.meta(), truncated, options)
        .map_err(|e| match e {
            Cannot::Lacks(r) => lacks(r),
            Cannot::NoFrame(reason) => RecordError::Corrupt {
                file: out.display().to_string(),
                reason,
            },
        })?;
    let svg = draw::svg(&pic, options).map_err(lacks)?;
    write_picture(out, svg, png)
}

/// The SVG text of a picture of `rec`; `Err` says what the recording lacks.
pub fn render_svg(rec: &Recording, options: &RenderOptions) -> Result<String, String> {
    let mut c = Collector::new(options);
    for m in &rec.messages {
        c.take(m);
    }
    let truncated = rec.truncated.as_ref().map(|t| t.reason.clone());
    let pic = c
        .finish(&rec.meta, truncated, options)
        .map_err(Cannot::reason)?;
    draw::svg(&pic, options)
}

/// Whether `out` is to be a PNG (else an SVG); another extension is an error naming it.
fn picture_kind(out: &Path) -> Result<bool, RecordError> {
    let ext = out
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    match ext.as_deref() {
        Some("svg") => Ok(false),
        Some("png") if cfg!(feature = "png") => Ok(true),
        other => {
            let formats = if cfg!(feature = "png") {
                ".svg or .png"
            } else {
                ".svg (PNG needs mobot-sim's `png` feature)"
            };
            Err(RecordError::UnsupportedFormat {
                file: out.display().to_string(),
                reason: format!(
                    "cannot draw a `{}` file: give a {formats} name",
                    other.unwrap_or("")
                ),
            })
        }
    }
}

fn write_picture(out: &Path, svg: String, png: bool) -> Result<(), RecordError> {
    let bytes = if png {
        rasterise(&svg).map_err(|reason| RecordError::UnsupportedFormat {
            file: out.display().to_string(),
            reason: format!("cannot rasterise the picture: {reason}"),
        })?
    } else {
        svg.into_bytes()
    };
    std::fs::write(out, bytes).map_err(|e| io_error(out, e))
}

/// The SVG as a PNG (resvg, the system's fonts for the labels).
#[cfg(feature = "png")]
fn rasterise(svg: &str) -> Result<Vec<u8>, String> {
    use resvg::{tiny_skia, usvg};
    let mut opt = usvg::Options::default();
    let db = opt.fontdb_mut();
    db.load_system_fonts();
    // `sans-serif` means Arial to fontdb: point it at a sans face this system has.
    let mut families: Vec<String> = db
        .faces()
        .flat_map(|f| f.families.iter().map(|(name, _)| name.clone()))
        .collect();
    families.sort();
    let preferred = [
        "DejaVu Sans",
        "Liberation Sans",
        "Noto Sans",
        "Arial",
        "Helvetica",
    ];
    let sans = preferred
        .iter()
        .find(|p| families.iter().any(|f| f == *p))
        .map(|p| p.to_string())
        .or_else(|| families.first().cloned());
    if let Some(sans) = sans {
        db.set_sans_serif_family(sans.clone());
        opt.font_family = sans;
    }
    let tree = usvg::Tree::from_str(svg, &opt).map_err(|e| e.to_string())?;
    let size = tree.size().to_int_size();
    let mut pixmap =
        tiny_skia::Pixmap::new(size.width(), size.height()).ok_or("the picture is empty")?;
    resvg::render(&tree, tiny_skia::Transform::default(), &mut pixmap.as_mut());
    pixmap.encode_png().map_err(|e| e.to_string())
}

#[cfg(not(feature = "png"))]
fn rasterise(_svg: &str) -> Result<Vec<u8>, String> {
    Err("PNG needs mobot-sim's `png` feature".into())
}

fn num(v: &Value, path: &[&str]) -> Option<f64> {
    let mut v = v;
    for k in path {
        v = v.get(*k)?;
    }
    v.as_f64()
}

/// A pose message's (position, orientation) as a planar pose in mm.
fn pose_of(v: &Value) -> Option<P> {
    let x = num(v, &["position", "x"])? * 1e3;
    let y = num(v, &["position", "y"])? * 1e3;
    let z = num(v, &["orientation", "z"])?;
    let w = num(v, &["orientation", "w"])?;
    Some(P {
        x,
        y,
        th: 2.0 * libm::atan2(z, w),
    })
}

/// Who is what, from a `/scene` message.
fn scene_of(data: &Value) -> Scene {
    let mut s = Scene::default();
    for e in data["entities"].as_array().into_iter().flatten() {
        let kind = e["metadata"][0]["value"].as_str().unwrap_or("");
        let frame = e["frame_id"].as_str().unwrap_or("").to_string();
        match kind {
            "wall" => {
                let c = &e["cubes"][0];
                if let (Some(p), Some(w), Some(d)) = (
                    pose_of(&c["pose"]),
                    num(c, &["size", "x"]),
                    num(c, &["size", "y"]),
                ) {
                    let (hx, hy) = (w * 500.0, d * 500.0);
                    s.walls.push(
                        [[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]]
                            .iter()
                            .map(|q| p.apply(*q))
                            .collect(),
                    );
                }
            }
            "object" => {
                let pts: Vec<[f64; 2]> = e["lines"][0]["points"]
                    .as_array()
                    .into_iter()
                    .flatten()
                    .filter_map(|p| Some([p["x"].as_f64()? * 1e3, p["y"].as_f64()? * 1e3]))
                    .collect();
                s.objects.push(frame.clone());
                s.bodies.insert(frame, Body::Object(pts));
            }
            "robot" => {
                let body = if let Some(d) = num(&e["cylinders"][0], &["size", "x"]) {
                    Body::Disc(d * 500.0)
                } else {
                    let c = &e["cubes"][0];
                    Body::Rect(
                        num(c, &["size", "x"]).unwrap_or(0.3) * 1e3,
                        num(c, &["size", "y"]).unwrap_or(0.3) * 1e3,
                    )
                };
                s.robots.push(frame.clone());
                s.bodies.insert(frame, body);
            }
            _ => {}
        }
    }
    s
}

/// Why there is no picture.
enum Cannot {
    /// The recording lacks what a picture needs.
    Lacks(String),
    /// The options name a frame the recording does not have.
    NoFrame(String),
}

impl Cannot {
    fn reason(self) -> String {
        match self {
            Cannot::Lacks(r) | Cannot::NoFrame(r) => r,
        }
    }
}

/// What a picture keeps of a recording read one message at a time.
struct Collector {
    frame: Option<String>,
    scene: Option<Scene>,
    /// Poses in the world frame, of the bodies the scene names.
    samples: Decimated<(u64, BTreeMap<String, P>)>,
    /// The frame object's latest pose (world frame), for placing events.
    frame_pose: Option<P>,
    events: Decimated<Event>,
    counts: BTreeMap<String, usize>,
    end: u64,
}

impl Collector {
    fn new(options: &RenderOptions) -> Self {
        Collector {
            frame: options.object_frame.clone(),
            scene: None,
            samples: Decimated::new(MAX_SAMPLES),
            frame_pose: None,
            events: Decimated::new(MAX_EVENTS),
            counts: BTreeMap::new(),
            end: 0,
        }
    }

    fn take(&mut self, m: &RecordedMessage) {
        self.end = self.end.max(m.log_time);
        match m.topic.as_str() {
            "/scene" if self.scene.is_none() => self.scene = Some(scene_of(&m.data)),
            "/tf" => {
                // Before the scene, nobody is known: mobot writes the scene first.
                let Some(scene) = &self.scene else { return };
                let mut poses = BTreeMap::new();
                for t in m.data["transforms"].as_array().into_iter().flatten() {
                    let name = t["child_frame_id"].as_str().unwrap_or("");
                    let Some((name, _)) = scene.bodies.get_key_value(name) else {
                        continue;
                    };
                    let p = P {
                        x: num(t, &["translation", "x"]).unwrap_or(0.0) * 1e3,
                        y: num(t, &["translation", "y"]).unwrap_or(0.0) * 1e3,
                        th: 2.0
                            * libm::atan2(
                                num(t, &["rotation", "z"]).unwrap_or(0.0),
                                num(t, &["rotation", "w"]).unwrap_or(1.0),
                            ),
                    };
                    poses.insert(name.clone(), p);
                }
                if let Some(f) = &self.frame {
                    self.frame_pose = poses.get(f).copied();
                }
                self.samples.push((m.log_time, poses));
            }
            "/events" => {
                let kind = m.data["kind"].as_str().unwrap_or("");
                if marker(kind).is_none() {
                    return;
                }
                *self.counts.entry(kind.to_string()).or_default() += 1;
                let w = P {
                    x: m.data["x_mm"].as_f64().unwrap_or(0.0),
                    y: m.data["y_mm"].as_f64().unwrap_or(0.0),
                    th: 0.0,
                };
                let p = self.frame_pose.map_or(w, |f| w.relative_to(&f));
                self.events.push(Event {
                    kind: kind.to_string(),
                    at: [p.x, p.y],
                });
            }
            _ => {}
        }
    }

    /// The picture of what was taken, in the frame the options name.
    fn finish(
        self,
        meta: &super::RecordingMeta,
        truncated: Option<String>,
        options: &RenderOptions,
    ) -> Result<Picture, Cannot> {
        let scene = self
            .scene
            .ok_or_else(|| Cannot::Lacks("the recording has no /scene message".into()))?;
        if self.samples.seen() == 0 {
            return Err(Cannot::Lacks("the recording has no /tf message".into()));
        }
        let mut samples = self.samples.into_vec();
        if let Some(name) = &options.object_frame {
            if !scene.objects.contains(name) {
                return Err(Cannot::NoFrame(format!(
                    "no object named `{name}` to draw in the frame of"
                )));
            }
            for (_, poses) in samples.iter_mut() {
                if let Some(f) = poses.get(name).copied() {
                    for p in poses.values_mut() {
                        *p = p.relative_to(&f);
                    }
                }
            }
        }
        let title = if meta.scenario_name.is_empty() {
            "mobot recording".to_string()
        } else {
            meta.scenario_name.clone()
        };
        Ok(Picture {
            scene,
            samples,
            events: self.events.into_vec(),
            counts: self.counts,
            title,
            seed: meta.seed,
            end_s: self.end as f64 * 1e-9,
            truncated,
        })
    }
}
