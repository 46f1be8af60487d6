//! Writing a recording: one [`Recorder`] per run, fed after every control tick.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Seek, SeekFrom, Write};
use std::path::Path;

use mobot_core::bus::{Axis, BumperRing, Odometry, SonarRing};
use mobot_core::cache::WriteOut;
use mobot_core::events::{Event, Severity};
use mobot_core::units::SonarId;
use serde::Serialize;
use serde_json::Value;

use super::json::{SceneText, scene_json};
use super::messages::{
    BusStatsMsg, ERROR, EventMsg, INFO, Log, MotionMsg, Motor, ObjectPoseMsg, OdometryMsg, Sensors,
    Transform, Transforms, Vec3, WARNING, all_finite, axis_name, encode, end_name, ns, stamp, yaw,
};
use super::scene::static_scene;
use super::{LIBRARY, METADATA_NAME, PROFILE, RecordError, RecordingMeta, io_error, schema};
use crate::error::SimError;
use crate::robot::SimBus;
use crate::runner::{Logged, RobotId, Runner};
use crate::world::{BodyId, BodyKind};

/// How often the recorder samples; the defaults keep a recording's cost a few per cent of the
/// run's.
#[derive(Clone, Debug, PartialEq)]
pub struct RecordOptions {
    /// Sensors are sampled every this many control ticks (1: every tick; 0: never).
    pub sensors_every: u32,
    /// Frame transforms, object poses and bus statistics per simulated second.
    pub scene_hz: f64,
    /// The whole scene (`/scene`) is sent again every this many simulated seconds, so a player
    /// that seeks finds it close by.
    pub scene_refresh_s: f64,
    /// Target size of an MCAP chunk, bytes: a file cut off loses at most its last chunk (0: no
    /// chunks, every record written as it comes, for a stream read as it is written).
    pub chunk_size: u64,
}

impl Default for RecordOptions {
    fn default() -> Self {
        RecordOptions {
            sensors_every: 1,
            scene_hz: 10.0,
            scene_refresh_s: 1.0,
            chunk_size: 256 * 1024,
        }
    }
}

/// What a finished recording holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RecordStats {
    /// Messages written.
    pub messages: u64,
    /// Size of the file, bytes.
    pub bytes: u64,
    /// Simulated time of the last sample, seconds.
    pub sim_time_s: f64,
}

struct RobotChannels {
    id: RobotId,
    name: String,
    body: BodyId,
    bus: SimBus,
    sensors: u16,
    motion: u16,
    stats: u16,
    /// The sonar ranges of the sample being written (kept to spare an allocation a tick).
    sonar: Vec<Option<f32>>,
}

struct ObjectChannel {
    body: BodyId,
    name: String,
    pose: u16,
}

/// Records a run into an MCAP file. Create it after the world is built, call
/// [`record_tick`](Recorder::record_tick) after every [`Runner::tick`], and
/// [`finish`](Recorder::finish) at the end (dropping it finishes the file too).
pub struct Recorder<W: Write + Seek> {
    writer: Option<mcap::Writer<W>>,
    file: String,
    options: RecordOptions,
    scene: u16,
    tf: u16,
    log: u16,
    events: u16,
    robots: Vec<RobotChannels>,
    objects: Vec<ObjectChannel>,
    /// The static part of the scene (walls, floor, outlines), built once.
    scene_entities: Vec<Value>,
    /// The scene's text, made once (`None`: it is serialised afresh every time).
    scene_text: Option<SceneText>,
    log_cursor: usize,
    ticks: u64,
    next_sample_ns: u64,
    next_refresh_ns: u64,
    now_ns: u64,
    sequence: u32,
    messages: u64,
    buf: Vec<u8>,
}

impl Recorder<BufWriter<File>> {
    /// Records into a new file at `path` (replacing one that is there).
    pub fn create(path: &Path, meta: &RecordingMeta, runner: &Runner) -> Result<Self, RecordError> {
        Self::create_with(path, meta, runner, RecordOptions::default())
    }

    /// [`create`](Self::create) with sampling options.
    pub fn create_with(
        path: &Path,
        meta: &RecordingMeta,
        runner: &Runner,
        options: RecordOptions,
    ) -> Result<Self, RecordError> {
        let file = File::create(path).map_err(|e| io_error(path, e))?;
        let mut r = Recorder::with_options(BufWriter::new(file), meta, runner, options)?;
        r.file = path.display().to_string();
        Ok(r)
    }
}

impl<W: Write + Seek> Recorder<W> {
    /// Starts a recording on `w`: header, metadata, schemas, channels, the static scene and a
    /// first sample of the world as it is.
    pub fn new(w: W, meta: &RecordingMeta, runner: &Runner) -> Result<Self, RecordError> {
        Self::with_options(w, meta, runner, RecordOptions::default())
    }

    /// [`new`](Self::new) with sampling options.
    pub fn with_options(
        w: W,
        meta: &RecordingMeta,
        runner: &Runner,
        options: RecordOptions,
    ) -> Result<Self, RecordError> {
        let file = "<stream>".to_string();
        let mcap_err = |source| RecordError::Mcap {
            file: "<stream>".into(),
            source,
        };
        if !(options.scene_hz.is_finite() && options.scene_hz > 0.0) {
            return Err(SimError::InvalidArgument {
                what: "scene_hz",
                reason: format!("must be finite and positive, got {}", options.scene_hz),
            }
            .into());
        }
        let opts = mcap::WriteOptions::new()
            .compression(None)
            .profile(PROFILE)
            .library(LIBRARY)
            .use_chunks(options.chunk_size > 0)
            .chunk_size(Some(options.chunk_size.max(1024)));
        let mut writer = opts.create(w).map_err(mcap_err)?;
        // The metadata first, outside any chunk: a file cut off anywhere later still says what
        // it is a recording of.
        let mut m = BTreeMap::new();
        m.insert("format".to_string(), super::FORMAT.to_string());
        m.insert("scenario_name".to_string(), meta.scenario_name.clone());
        m.insert("scenario_toml".to_string(), meta.scenario_toml.clone());
        m.insert("seed".to_string(), meta.seed.to_string());
        m.insert("mobot_version".to_string(), meta.mobot_version.clone());
        writer
            .write_metadata(&mcap::records::Metadata {
                name: METADATA_NAME.to_string(),
                metadata: m,
            })
            .map_err(mcap_err)?;
        let mut ids = BTreeMap::new();
        for (name, text) in schema::all() {
            let name = *name;
            let id = writer
                .add_schema(name, "jsonschema", text.as_bytes())
                .map_err(mcap_err)?;
            ids.insert(name, id);
        }
        let none = BTreeMap::new();
        let mut channel = |topic: &str, schema_name: &str| {
            writer
                .add_channel(ids[schema_name], topic, "json", &none)
                .map_err(mcap_err)
        };
        let scene = channel("/scene", schema::SCENE_UPDATE)?;
        let tf = channel("/tf", schema::FRAME_TRANSFORMS)?;
        let log = channel("/log", schema::LOG)?;
        let events = channel("/events", schema::EVENT)?;
        let world = runner.world();
        let mut robots = Vec::new();
        for id in runner.robots() {
            let body = runner.body(id)?;
            let name = world.name(body)?.to_string();
            robots.push(RobotChannels {
                id,
                body,
                bus: world.robot_bus(body)?,
                sensors: channel(&format!("/robot/{name}/sensors"), schema::SENSORS)?,
                motion: channel(&format!("/robot/{name}/motion"), schema::MOTION)?,
                stats: channel(&format!("/robot/{name}/bus"), schema::BUS_STATS)?,
                sonar: Vec::new(),
                name,
            });
        }
        let mut objects = Vec::new();
        for body in world.body_ids() {
            if world.kind(body)? == BodyKind::Object {
                let name = world.name(body)?.to_string();
                objects.push(ObjectChannel {
                    body,
                    pose: channel(&format!("/object/{name}/pose"), schema::OBJECT_POSE)?,
                    name,
                });
            }
        }
        let scene_entities = static_scene(world)?;
        let scene_text = SceneText::new(&scene_entities);
        let mut r = Recorder {
            writer: Some(writer),
            file,
            options,
            scene,
            tf,
            log,
            events,
            robots,
            objects,
            scene_entities,
            scene_text,
            log_cursor: 0,
            ticks: 0,
            next_sample_ns: 0,
            next_refresh_ns: 0,
            now_ns: ns(world.time()),
            sequence: 0,
            messages: 0,
            buf: Vec::with_capacity(1024),
        };
        r.sample(runner, true)?;
        // End the first chunk here: schemas, channels and the scene survive any cut later on.
        r.writer_mut()?.flush().map_err(|e| r.mcap_error(e))?;
        Ok(r)
    }

    fn mcap_error(&self, source: mcap::McapError) -> RecordError {
        RecordError::Mcap {
            file: self.file.clone(),
            source,
        }
    }

    fn writer_mut(&mut self) -> Result<&mut mcap::Writer<W>, RecordError> {
        let file = self.file.clone();
        self.writer.as_mut().ok_or(RecordError::Corrupt {
            file,
            reason: "the recording was already finished".into(),
        })
    }

    /// Serialises `msg` and writes it on `channel` at `t_ns`.
    fn put<T: Serialize>(&mut self, channel: u16, t_ns: u64, msg: &T) -> Result<(), RecordError> {
        self.buf.clear();
        serde_json::to_writer(&mut self.buf, msg).map_err(|e| RecordError::Corrupt {
            file: self.file.clone(),
            reason: format!("cannot encode a message: {e}"),
        })?;
        self.write_buf(channel, t_ns)
    }

    /// Writes the message in `self.buf` on `channel`, logged at `t_ns` or at the time of the
    /// tick being recorded if that is later: an event a core stamped during the tick is logged
    /// with the tick (its `timestamp` keeps the core's time), so log times never go back and a
    /// tick's messages share one log time.
    fn write_buf(&mut self, channel: u16, t_ns: u64) -> Result<(), RecordError> {
        let t_ns = t_ns.max(self.now_ns);
        let header = mcap::records::MessageHeader {
            channel_id: channel,
            sequence: self.sequence,
            log_time: t_ns,
            publish_time: t_ns,
        };
        self.sequence = self.sequence.wrapping_add(1);
        let buf = std::mem::take(&mut self.buf);
        let result = self.writer_mut()?.write_to_known_channel(&header, &buf);
        self.buf = buf;
        result.map_err(|e| self.mcap_error(e))?;
        self.messages += 1;
        Ok(())
    }

    /// Records what happened in the last tick: the runner's new log entries, then the samples
    /// that are due. Call it after every [`Runner::tick`] (calling [`Runner::take_log`] while
    /// recording loses the entries it takes).
    pub fn record_tick(&mut self, runner: &Runner) -> Result<(), RecordError> {
        self.now_ns = ns(runner.world().time());
        self.ticks += 1;
        let log = runner.log();
        if log.len() < self.log_cursor {
            self.log_cursor = 0;
        }
        let new: Vec<Logged> = log[self.log_cursor..].to_vec();
        self.log_cursor = log.len();
        for entry in &new {
            self.record_event(runner, entry)?;
        }
        if self.options.sensors_every > 0 && self.ticks % u64::from(self.options.sensors_every) == 0
        {
            self.sample_sensors()?;
        }
        self.sample(runner, false)
    }

    /// Records a failure of the run (e.g. the physics blew up) as an error in `/log` and
    /// `/events`, so the file says why it ends. The recording can still be finished.
    pub fn record_error(&mut self, runner: &Runner, error: &SimError) -> Result<(), RecordError> {
        let t = ns(runner.world().time()).max(self.now_ns);
        let (who, x, y) = match error {
            SimError::BlowUp(b) => {
                let p = runner.world().pose(b.body).ok();
                let p = p.filter(|p| all_finite(&[p.x, p.y]));
                (
                    b.name.clone(),
                    p.map_or(0.0, |p| p.x * 1e3),
                    p.map_or(0.0, |p| p.y * 1e3),
                )
            }
            _ => (String::new(), 0.0, 0.0),
        };
        let text = format!("run failed: {error}");
        self.write_event(t, &who, "blow_up", "error", ERROR, (x, y), &text, |_| {})
    }

    /// Writes one event to `/log` and `/events`; `fill` sets its kind's fields.
    #[allow(clippy::too_many_arguments)] // one event's fields, kept flat
    fn write_event(
        &mut self,
        t: u64,
        robot: &str,
        kind: &str,
        severity: &str,
        level: u8,
        at_mm: (f64, f64),
        text: &str,
        fill: impl FnOnce(&mut EventMsg<'_>),
    ) -> Result<(), RecordError> {
        let name = if robot.is_empty() { "world" } else { robot };
        self.put(
            self.log,
            t,
            &Log {
                timestamp: stamp(t),
                level,
                message: text,
                name,
                file: "",
                line: 0,
            },
        )?;
        let mut e = EventMsg {
            timestamp: stamp(t),
            robot,
            kind,
            severity,
            x_mm: at_mm.0,
            y_mm: at_mm.1,
            motion: None,
            axis: None,
            end: None,
            before: None,
            after: None,
            distance: None,
            written: None,
            button: None,
            message: text,
        };
        fill(&mut e);
        self.put(self.events, t, &e)
    }

    fn record_event(&mut self, runner: &Runner, entry: &Logged) -> Result<(), RecordError> {
        let Some(k) = self.robots.iter().position(|r| r.id == entry.robot) else {
            return Ok(());
        };
        let robot = self.robots[k].name.clone();
        let p = runner.world().pose(self.robots[k].body)?;
        let at_mm = if all_finite(&[p.x, p.y]) {
            (p.x * 1e3, p.y * 1e3)
        } else {
            (0.0, 0.0)
        };
        let ev = entry.event;
        let (t, level, severity) = {
            let at = match ev {
                Event::MotionStarted { at, .. }
                | Event::MotionEnded { at, .. }
                | Event::Impediment { at, .. }
                | Event::ContactChange { at, .. }
                | Event::Collision { at, .. }
                | Event::CacheWriteOut { at, .. }
                | Event::ButtonPressed { at, .. } => at,
            };
            match ev.severity() {
                Severity::Info => (at.0 * 1000, INFO, "info"),
                Severity::Warning => (at.0 * 1000, WARNING, "warning"),
            }
        };
        let kind = ev.name();
        match ev {
            Event::MotionStarted { motion, .. } => {
                let text = format!("{robot}: {} started", motion.name());
                self.write_event(t, &robot, kind, severity, level, at_mm, &text, |e| {
                    e.motion = Some(motion.name())
                })?;
                let ch = self.robots[k].motion;
                self.put(
                    ch,
                    t,
                    &MotionMsg {
                        timestamp: stamp(t),
                        robot: &robot,
                        motion: motion.name(),
                        phase: "start",
                        result: None,
                    },
                )
            }
            Event::MotionEnded { motion, end, .. } => {
                let text = format!("{robot}: {} ended ({})", motion.name(), end_name(end));
                self.write_event(t, &robot, kind, severity, level, at_mm, &text, |e| {
                    e.motion = Some(motion.name());
                    e.end = Some(end_name(end));
                })?;
                let ch = self.robots[k].motion;
                self.put(
                    ch,
                    t,
                    &MotionMsg {
                        timestamp: stamp(t),
                        robot: &robot,
                        motion: motion.name(),
                        phase: "end",
                        result: Some(end_name(end)),
                    },
                )
            }
            Event::Impediment { status, .. } => {
                let m = status.motion;
                let text = format!(
                    "{robot}: impediment during {} after {:.1} {} in {:.2} s",
                    m.name(),
                    status.distance,
                    m.unit(),
                    status.time.0
                );
                self.write_event(t, &robot, kind, severity, level, at_mm, &text, |e| {
                    e.motion = Some(m.name());
                    e.distance = Some(status.distance);
                })
            }
            Event::ContactChange { before, after, .. } => {
                let what = if after < before {
                    "contact broken"
                } else {
                    "contact made"
                };
                let text = format!("{robot}: {what} ({before} -> {after} surfaces)");
                self.write_event(t, &robot, kind, severity, level, at_mm, &text, |e| {
                    e.before = Some(before);
                    e.after = Some(after);
                })
            }
            Event::Collision { axis, .. } => {
                let text = format!("{robot}: collision ({} axis stalled)", axis_name(axis));
                self.write_event(t, &robot, kind, severity, level, at_mm, &text, |e| {
                    e.axis = Some(axis_name(axis))
                })
            }
            Event::CacheWriteOut { report, .. } => {
                let why = match report.reason {
                    WriteOut::Forced => "forced".to_string(),
                    WriteOut::ModuleReset { from, to } => {
                        format!("wheelbase module reset (reset count {from} -> {to})")
                    }
                };
                let text = format!(
                    "{robot}: cache write-out, {why}: {} parameters written",
                    report.written
                );
                self.write_event(t, &robot, kind, severity, level, at_mm, &text, |e| {
                    e.written = Some(report.written)
                })
            }
            Event::ButtonPressed { button, .. } => {
                let text = format!("{robot}: button {} pressed", button.0);
                self.write_event(t, &robot, kind, severity, level, at_mm, &text, |e| {
                    e.button = Some(button.0)
                })
            }
        }
    }

    fn sample_sensors(&mut self) -> Result<(), RecordError> {
        let t = self.now_ns;
        for k in 0..self.robots.len() {
            let r = &mut self.robots[k];
            let bus = &mut r.bus;
            let Ok(bumpers) = bus.read_bumpers();
            r.sonar.clear();
            for i in 0..bus.sonar_count() {
                let Ok(range) = bus.read_sonar(SonarId(i));
                r.sonar.push(range.map(|m| m.0).filter(|m| m.is_finite()));
            }
            let Ok(odo) = bus.odometry();
            let motor = |axis| {
                let m = bus.motor(axis);
                // f32, as the bus reports its readings: half the digits in the file.
                Motor {
                    effort: m.effort as f32,
                    effort_units: m.effort_units as f32,
                    saturated: m.saturated,
                    saturated_for_s: m.saturated_for as f32,
                }
            };
            let (tr, rot) = (motor(Axis::Translation), motor(Axis::Rotation));
            let numbers = [
                f64::from(odo.x.0),
                f64::from(odo.y.0),
                f64::from(odo.heading.0),
                f64::from(tr.effort),
                f64::from(tr.effort_units),
                f64::from(rot.effort),
                f64::from(rot.effort_units),
            ];
            if !all_finite(&numbers) {
                continue;
            }
            let msg = Sensors {
                timestamp: stamp(t),
                robot: &r.name,
                bumpers: bumpers.0,
                sonar_mm: &r.sonar,
                odometry: OdometryMsg {
                    x_mm: odo.x.0,
                    y_mm: odo.y.0,
                    heading_deg: odo.heading.0,
                },
                translation: tr,
                rotation: rot,
            };
            encode(&mut self.buf, &msg);
            let ch = r.sensors;
            self.write_buf(ch, t)?;
        }
        Ok(())
    }

    /// The scene-rate samples (and the whole scene when it is due); `force` samples now.
    fn sample(&mut self, runner: &Runner, force: bool) -> Result<(), RecordError> {
        let t = self.now_ns;
        if force || t >= self.next_refresh_ns {
            match &self.scene_text {
                Some(text) => {
                    self.buf.clear();
                    text.write(&mut self.buf, t);
                }
                None => self.buf = scene_json(&self.scene_entities, t),
            }
            self.write_buf(self.scene, t)?;
            let period = ns(self.options.scene_refresh_s).max(1);
            while self.next_refresh_ns <= t {
                self.next_refresh_ns += period;
            }
        }
        if !(force || t >= self.next_sample_ns) {
            return Ok(());
        }
        let period = ns(1.0 / self.options.scene_hz).max(1);
        while self.next_sample_ns <= t {
            self.next_sample_ns += period;
        }
        let world = runner.world();
        let frames = (self.objects.iter().map(|o| (o.body, &o.name)))
            .chain(self.robots.iter().map(|r| (r.body, &r.name)));
        let mut transforms = Vec::new();
        for (body, name) in frames {
            let p = world.pose(body)?;
            if !all_finite(&[p.x, p.y, p.theta]) {
                continue;
            }
            transforms.push(Transform {
                timestamp: stamp(t),
                parent_frame_id: "world",
                child_frame_id: name,
                translation: Vec3 {
                    x: p.x,
                    y: p.y,
                    z: 0.0,
                },
                rotation: yaw(p.theta),
            });
        }
        encode(&mut self.buf, &Transforms { transforms });
        self.write_buf(self.tf, t)?;
        for k in 0..self.objects.len() {
            let (body, ch) = (self.objects[k].body, self.objects[k].pose);
            let p = world.pose(body)?;
            let v = world.velocity(body)?;
            let turned = world.turned(body)?;
            let numbers = [p.x, p.y, p.theta, turned, v.vx, v.vy, v.omega];
            if !all_finite(&numbers) {
                continue;
            }
            let msg = ObjectPoseMsg {
                timestamp: stamp(t),
                object: &self.objects[k].name,
                x_mm: p.x * 1e3,
                y_mm: p.y * 1e3,
                heading_deg: p.theta.to_degrees(),
                turned_deg: turned.to_degrees(),
                vx_mm_s: v.vx * 1e3,
                vy_mm_s: v.vy * 1e3,
                omega_deg_s: v.omega.to_degrees(),
            };
            encode(&mut self.buf, &msg);
            self.write_buf(ch, t)?;
        }
        for k in 0..self.robots.len() {
            let (id, ch) = (self.robots[k].id, self.robots[k].stats);
            let core = runner.core(id)?;
            let s = core.bus_stats();
            let msg = BusStatsMsg {
                timestamp: stamp(t),
                robot: &self.robots[k].name,
                writes_sent: s.writes_sent,
                writes_skipped: s.writes_skipped,
                reads: s.reads,
                events_dropped: core.events_dropped(),
                cache_enabled: core.cache_enabled(),
            };
            encode(&mut self.buf, &msg);
            self.write_buf(ch, t)?;
        }
        Ok(())
    }

    /// Messages written so far.
    pub fn messages(&self) -> u64 {
        self.messages
    }

    /// Ends the file: the last chunk, the summary (indexes, statistics) and the footer.
    pub fn finish(mut self) -> Result<RecordStats, RecordError> {
        self.finish_inner()
    }

    fn finish_inner(&mut self) -> Result<RecordStats, RecordError> {
        let Some(mut writer) = self.writer.take() else {
            return Err(RecordError::Corrupt {
                file: self.file.clone(),
                reason: "the recording was already finished".into(),
            });
        };
        writer.finish().map_err(|e| self.mcap_error(e))?;
        let mut w = writer.into_inner();
        let io = |source| RecordError::Io {
            file: self.file.clone(),
            source,
        };
        w.flush().map_err(io)?;
        let bytes = w.seek(SeekFrom::End(0)).map_err(io)?;
        w.flush().map_err(io)?;
        Ok(RecordStats {
            messages: self.messages,
            bytes,
            sim_time_s: self.now_ns as f64 * 1e-9,
        })
    }
}

impl<W: Write + Seek> Drop for Recorder<W> {
    /// Finishes a recording that was not finished (an error returned early, a panic
    /// unwinding), after saying so in `/log`; errors here have nowhere to go and are dropped.
    fn drop(&mut self) {
        if self.writer.is_none() {
            return;
        }
        let why = if std::thread::panicking() {
            "recording ended by a panic"
        } else {
            "recording ended without finish() (the run stopped early)"
        };
        let t = self.now_ns;
        let _ = self.write_event(
            t,
            "",
            "recording",
            "warning",
            WARNING,
            (0.0, 0.0),
            why,
            |_| {},
        );
        let _ = self.finish_inner();
    }
}

#[cfg(test)]
mod tests {
    //! The scene's text made once is the text serde_json writes for it afresh.

    use super::*;

    #[test]
    fn the_scene_made_once_is_the_scene_serialised_afresh() {
        let toml = crate::builtin::builtin("couch-reorient").unwrap().toml;
        let session = crate::session::Session::from_text("couch.toml", toml, Some(0)).unwrap();
        let entities = static_scene(session.runner().world()).unwrap();
        assert!(entities.len() >= 3, "floor, couch and two robots");
        let text = SceneText::new(&entities).expect("the scene's text cuts cleanly");
        for t in [0, 1, 999_999_999, 1_000_000_000, 493_120_000_000, u64::MAX] {
            let mut ours = Vec::new();
            text.write(&mut ours, t);
            assert_eq!(
                String::from_utf8_lossy(&ours),
                String::from_utf8_lossy(&scene_json(&entities, t))
            );
        }
    }
}
