//! `mobot run --json`: the summary as one JSON object, keys in API.md's order (objects and
//! robots in file order, events in name order).

use serde::Serialize;
use serde::ser::{SerializeMap, Serializer};

use mobot_sim::session::Summary;

#[derive(Serialize)]
struct Run<'a> {
    scenario: &'a str,
    seed: u64,
    success: bool,
    reason: &'static str,
    sim_time_s: f64,
    wall_time_s: f64,
    realtime_factor: f64,
    objects: Named<Object>,
    robots: Named<Robot>,
    events: Named<u64>,
}

#[derive(Serialize)]
struct Object {
    pose: [f64; 3],
    turned: f64,
    distance: f64,
}

#[derive(Serialize)]
struct Robot {
    pose: [f64; 3],
    impediments: u64,
    bus: Bus,
}

#[derive(Serialize)]
struct Bus {
    writes_sent: u64,
    writes_skipped: u64,
    reads: u64,
}

/// A JSON object whose keys keep this order.
struct Named<T>(Vec<(String, T)>);

impl<T: Serialize> Serialize for Named<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

/// The summary as API.md's JSON object, on one line.
pub fn summary(s: &Summary) -> String {
    let run = Run {
        scenario: &s.scenario,
        seed: s.seed,
        success: s.success,
        reason: s.reason.name(),
        sim_time_s: s.sim_time_s,
        wall_time_s: s.wall_time_s,
        realtime_factor: s.realtime_factor,
        objects: Named(
            s.objects
                .iter()
                .map(|o| {
                    let v = Object {
                        pose: o.pose,
                        turned: o.turned,
                        distance: o.distance,
                    };
                    (o.name.clone(), v)
                })
                .collect(),
        ),
        robots: Named(
            s.robots
                .iter()
                .map(|r| {
                    let v = Robot {
                        pose: r.pose,
                        impediments: r.impediments,
                        bus: Bus {
                            writes_sent: r.bus.writes_sent,
                            writes_skipped: r.bus.writes_skipped,
                            reads: r.bus.reads,
                        },
                    };
                    (r.name.clone(), v)
                })
                .collect(),
        ),
        events: Named(s.events.iter().map(|(k, n)| (k.to_string(), *n)).collect()),
    };
    // Only non-finite numbers could fail, and serde_json writes those as null.
    serde_json::to_string(&run).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
}
