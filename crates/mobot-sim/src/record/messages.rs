//! What a recording's messages are and how each is written as JSON: the typed messages of
//! mobot's channels and of Foxglove's `/tf` and `/log`, with the fields their [`schema`]s name,
//! and the conversions they need (log times, stamps, yaw as a quaternion, the names of motion
//! ends and axes, Foxglove's log levels). The ones written every tick or at the scene rate
//! write their own JSON, serde_json's text byte for byte; the others go through serde. The
//! [`Recorder`] fills them in and writes them.
//!
//! [`schema`]: super::schema
//! [`Recorder`]: super::Recorder

use mobot_core::bus::Axis;
use mobot_core::events::EndKind;
use serde::Serialize;

use super::json::{Out, WriteJson};

pub(super) fn ns(seconds: f64) -> u64 {
    if seconds.is_finite() && seconds > 0.0 {
        libm::round(seconds * 1e9) as u64
    } else {
        0
    }
}

#[derive(Serialize)]
pub(super) struct Time {
    sec: u64,
    nsec: u64,
}

pub(super) fn stamp(t_ns: u64) -> Time {
    Time {
        sec: t_ns / 1_000_000_000,
        nsec: t_ns % 1_000_000_000,
    }
}

#[derive(Serialize)]
pub(super) struct Vec3 {
    pub(super) x: f64,
    pub(super) y: f64,
    pub(super) z: f64,
}

#[derive(Serialize)]
pub(super) struct Quat {
    x: f64,
    y: f64,
    z: f64,
    w: f64,
}

pub(super) fn yaw(theta: f64) -> Quat {
    let (s, c) = libm::sincos(theta / 2.0);
    Quat {
        x: 0.0,
        y: 0.0,
        z: s,
        w: c,
    }
}

#[derive(Serialize)]
pub(super) struct Transform<'a> {
    pub(super) timestamp: Time,
    pub(super) parent_frame_id: &'a str,
    pub(super) child_frame_id: &'a str,
    pub(super) translation: Vec3,
    pub(super) rotation: Quat,
}

#[derive(Serialize)]
pub(super) struct Transforms<'a> {
    pub(super) transforms: Vec<Transform<'a>>,
}

#[derive(Serialize)]
pub(super) struct Log<'a> {
    pub(super) timestamp: Time,
    pub(super) level: u8,
    pub(super) message: &'a str,
    pub(super) name: &'a str,
    pub(super) file: &'a str,
    pub(super) line: u32,
}

#[derive(Serialize)]
pub(super) struct EventMsg<'a> {
    pub(super) timestamp: Time,
    pub(super) robot: &'a str,
    pub(super) kind: &'a str,
    pub(super) severity: &'a str,
    pub(super) x_mm: f64,
    pub(super) y_mm: f64,
    pub(super) motion: Option<&'a str>,
    pub(super) axis: Option<&'a str>,
    pub(super) end: Option<&'a str>,
    pub(super) before: Option<u8>,
    pub(super) after: Option<u8>,
    pub(super) distance: Option<f32>,
    pub(super) written: Option<u8>,
    pub(super) button: Option<u8>,
    pub(super) message: &'a str,
}

#[derive(Serialize)]
pub(super) struct Motor {
    pub(super) effort: f32,
    pub(super) effort_units: f32,
    pub(super) saturated: bool,
    pub(super) saturated_for_s: f32,
}

#[derive(Serialize)]
pub(super) struct OdometryMsg {
    pub(super) x_mm: f32,
    pub(super) y_mm: f32,
    pub(super) heading_deg: f32,
}

#[derive(Serialize)]
pub(super) struct Sensors<'a> {
    pub(super) timestamp: Time,
    pub(super) robot: &'a str,
    pub(super) bumpers: u32,
    pub(super) sonar_mm: &'a [Option<f32>],
    pub(super) odometry: OdometryMsg,
    pub(super) translation: Motor,
    pub(super) rotation: Motor,
}

#[derive(Serialize)]
pub(super) struct MotionMsg<'a> {
    pub(super) timestamp: Time,
    pub(super) robot: &'a str,
    pub(super) motion: &'a str,
    pub(super) phase: &'a str,
    pub(super) result: Option<&'a str>,
}

#[derive(Serialize)]
pub(super) struct BusStatsMsg<'a> {
    pub(super) timestamp: Time,
    pub(super) robot: &'a str,
    pub(super) writes_sent: u64,
    pub(super) writes_skipped: u64,
    pub(super) reads: u64,
    pub(super) events_dropped: u32,
    pub(super) cache_enabled: bool,
}

#[derive(Serialize)]
pub(super) struct ObjectPoseMsg<'a> {
    pub(super) timestamp: Time,
    pub(super) object: &'a str,
    pub(super) x_mm: f64,
    pub(super) y_mm: f64,
    pub(super) heading_deg: f64,
    pub(super) turned_deg: f64,
    pub(super) vx_mm_s: f64,
    pub(super) vy_mm_s: f64,
    pub(super) omega_deg_s: f64,
}

// The messages written every tick or at the scene rate write their own JSON (the same text
// serde_json writes: the unit tests compare them).

impl WriteJson for Time {
    fn write_json(&self, o: &mut Out<'_>) {
        o.raw("{\"sec\":");
        o.u64(self.sec);
        o.raw(",\"nsec\":");
        o.u64(self.nsec);
        o.raw("}");
    }
}

impl WriteJson for Motor {
    fn write_json(&self, o: &mut Out<'_>) {
        o.raw("{\"effort\":");
        o.f32(self.effort);
        o.raw(",\"effort_units\":");
        o.f32(self.effort_units);
        o.raw(",\"saturated\":");
        o.bool(self.saturated);
        o.raw(",\"saturated_for_s\":");
        o.f32(self.saturated_for_s);
        o.raw("}");
    }
}

impl WriteJson for Sensors<'_> {
    fn write_json(&self, o: &mut Out<'_>) {
        o.raw("{\"timestamp\":");
        self.timestamp.write_json(o);
        o.raw(",\"robot\":");
        o.str(self.robot);
        o.raw(",\"bumpers\":");
        o.u64(u64::from(self.bumpers));
        o.raw(",\"sonar_mm\":[");
        for (i, r) in self.sonar_mm.iter().enumerate() {
            if i > 0 {
                o.raw(",");
            }
            o.opt_f32(*r);
        }
        o.raw("],\"odometry\":{\"x_mm\":");
        o.f32(self.odometry.x_mm);
        o.raw(",\"y_mm\":");
        o.f32(self.odometry.y_mm);
        o.raw(",\"heading_deg\":");
        o.f32(self.odometry.heading_deg);
        o.raw("},\"translation\":");
        self.translation.write_json(o);
        o.raw(",\"rotation\":");
        self.rotation.write_json(o);
        o.raw("}");
    }
}

impl WriteJson for Vec3 {
    fn write_json(&self, o: &mut Out<'_>) {
        o.raw("{\"x\":");
        o.f64(self.x);
        o.raw(",\"y\":");
        o.f64(self.y);
        o.raw(",\"z\":");
        o.f64(self.z);
        o.raw("}");
    }
}

impl WriteJson for Quat {
    fn write_json(&self, o: &mut Out<'_>) {
        o.raw("{\"x\":");
        o.f64(self.x);
        o.raw(",\"y\":");
        o.f64(self.y);
        o.raw(",\"z\":");
        o.f64(self.z);
        o.raw(",\"w\":");
        o.f64(self.w);
        o.raw("}");
    }
}

impl WriteJson for Transforms<'_> {
    fn write_json(&self, o: &mut Out<'_>) {
        o.raw("{\"transforms\":[");
        for (i, t) in self.transforms.iter().enumerate() {
            if i > 0 {
                o.raw(",");
            }
            o.raw("{\"timestamp\":");
            t.timestamp.write_json(o);
            o.raw(",\"parent_frame_id\":");
            o.str(t.parent_frame_id);
            o.raw(",\"child_frame_id\":");
            o.str(t.child_frame_id);
            o.raw(",\"translation\":");
            t.translation.write_json(o);
            o.raw(",\"rotation\":");
            t.rotation.write_json(o);
            o.raw("}");
        }
        o.raw("]}");
    }
}

impl WriteJson for BusStatsMsg<'_> {
    fn write_json(&self, o: &mut Out<'_>) {
        o.raw("{\"timestamp\":");
        self.timestamp.write_json(o);
        o.raw(",\"robot\":");
        o.str(self.robot);
        o.raw(",\"writes_sent\":");
        o.u64(self.writes_sent);
        o.raw(",\"writes_skipped\":");
        o.u64(self.writes_skipped);
        o.raw(",\"reads\":");
        o.u64(self.reads);
        o.raw(",\"events_dropped\":");
        o.u64(u64::from(self.events_dropped));
        o.raw(",\"cache_enabled\":");
        o.bool(self.cache_enabled);
        o.raw("}");
    }
}

impl WriteJson for ObjectPoseMsg<'_> {
    fn write_json(&self, o: &mut Out<'_>) {
        o.raw("{\"timestamp\":");
        self.timestamp.write_json(o);
        o.raw(",\"object\":");
        o.str(self.object);
        for (key, v) in [
            (",\"x_mm\":", self.x_mm),
            (",\"y_mm\":", self.y_mm),
            (",\"heading_deg\":", self.heading_deg),
            (",\"turned_deg\":", self.turned_deg),
            (",\"vx_mm_s\":", self.vx_mm_s),
            (",\"vy_mm_s\":", self.vy_mm_s),
            (",\"omega_deg_s\":", self.omega_deg_s),
        ] {
            o.raw(key);
            o.f64(v);
        }
        o.raw("}");
    }
}

/// Puts `msg`'s JSON in `buf` (replacing what was there).
pub(super) fn encode(buf: &mut Vec<u8>, msg: &impl WriteJson) {
    buf.clear();
    msg.write_json(&mut Out(buf));
}

pub(super) fn end_name(end: EndKind) -> &'static str {
    match end {
        EndKind::Until => "until",
        EndKind::Completed => "completed",
        EndKind::Impediment => "impediment",
        EndKind::Error => "error",
        EndKind::Cancelled => "cancelled",
    }
}

pub(super) fn axis_name(axis: Axis) -> &'static str {
    match axis {
        Axis::Translation => "translation",
        Axis::Rotation => "rotation",
    }
}

/// Foxglove's log levels.
pub(super) const INFO: u8 = 2;
pub(super) const WARNING: u8 = 3;
pub(super) const ERROR: u8 = 4;

pub(super) fn all_finite(xs: &[f64]) -> bool {
    xs.iter().all(|x| x.is_finite())
}

#[cfg(test)]
mod tests {
    //! The hand-written JSON is serde_json's text, byte for byte, for ordinary values and the
    //! awkward ones (non-finite, tiny and huge numbers, names that need escaping).

    use super::*;

    fn same<T: Serialize + WriteJson>(msg: &T) {
        let mut ours = Vec::new();
        encode(&mut ours, msg);
        let theirs = serde_json::to_vec(msg).unwrap();
        assert_eq!(
            String::from_utf8_lossy(&ours),
            String::from_utf8_lossy(&theirs)
        );
    }

    const NAMES: [&str; 4] = ["lily", "", "a \"quoted\" \\ name", "tab\there\u{1}é"];
    const F32S: [f32; 8] = [
        0.0,
        -0.0,
        1.4454446e-8,
        3.7151206,
        -123456.79,
        f32::MAX,
        f32::NAN,
        f32::NEG_INFINITY,
    ];
    const F64S: [f64; 8] = [
        0.0,
        -0.0,
        1e-300,
        0.4000000059604645,
        -533.48708152771,
        1e21,
        f64::INFINITY,
        f64::NAN,
    ];

    #[test]
    fn sensors_are_written_as_serde_json_writes_them() {
        for (i, name) in NAMES.iter().enumerate() {
            for (j, &x) in F32S.iter().enumerate() {
                let sonar: Vec<Option<f32>> =
                    (0..i + j).map(|k| (k % 2 == 0).then_some(x)).collect();
                let motor = |s| Motor {
                    effort: x,
                    effort_units: -x,
                    saturated: s,
                    saturated_for_s: x * 0.5,
                };
                same(&Sensors {
                    timestamp: stamp(1_000_000_000 * i as u64 + j as u64),
                    robot: name,
                    bumpers: u32::MAX >> j,
                    sonar_mm: &sonar,
                    odometry: OdometryMsg {
                        x_mm: x,
                        y_mm: F32S[(j + 1) % F32S.len()],
                        heading_deg: F32S[(j + 3) % F32S.len()],
                    },
                    translation: motor(true),
                    rotation: motor(false),
                });
            }
        }
    }

    #[test]
    fn transforms_poses_and_bus_statistics_are_written_as_serde_json_writes_them() {
        for (i, name) in NAMES.iter().enumerate() {
            for (j, &x) in F64S.iter().enumerate() {
                let y = F64S[(j + 1) % F64S.len()];
                let t = stamp(u64::MAX / (1 + j as u64));
                let transform = |child| Transform {
                    timestamp: stamp(u64::MAX / (1 + j as u64)),
                    parent_frame_id: "world",
                    child_frame_id: child,
                    translation: Vec3 { x, y, z: 0.0 },
                    rotation: yaw(x),
                };
                same(&Transforms {
                    transforms: (0..i).map(|_| transform(name)).collect(),
                });
                same(&ObjectPoseMsg {
                    timestamp: t,
                    object: name,
                    x_mm: x,
                    y_mm: y,
                    heading_deg: -x,
                    turned_deg: x * 3.0,
                    vx_mm_s: y * 1e3,
                    vy_mm_s: x / 7.0,
                    omega_deg_s: y,
                });
                same(&BusStatsMsg {
                    timestamp: stamp(j as u64),
                    robot: name,
                    writes_sent: u64::MAX >> j,
                    writes_skipped: j as u64,
                    reads: 0,
                    events_dropped: u32::MAX,
                    cache_enabled: j % 2 == 0,
                });
            }
        }
    }
}
