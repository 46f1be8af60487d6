//! The scene a recording draws (`/scene`): the world's static entities as Foxglove's
//! `SceneUpdate` wants them, made once per recording; and the robots' colours, which the
//! renderer shares.

use serde_json::{Value, json};

use super::RecordError;
use crate::robot::Chassis;
use crate::world::{BodyKind, World};

/// A colour of the scene, `[r, g, b, a]`.
fn rgba(c: [f64; 4]) -> Value {
    json!({"r": c[0], "g": c[1], "b": c[2], "a": c[3]})
}

/// Robot colours, by robot index (also the renderer's).
pub(crate) const ROBOT_COLOURS: [[f64; 3]; 6] = [
    [0.12, 0.47, 0.71],
    [0.84, 0.15, 0.16],
    [0.17, 0.63, 0.17],
    [0.58, 0.40, 0.74],
    [1.00, 0.50, 0.05],
    [0.09, 0.75, 0.81],
];

const OBJECT_COLOUR: [f64; 4] = [0.55, 0.34, 0.16, 1.0];
const WALL_COLOUR: [f64; 4] = [0.35, 0.35, 0.35, 1.0];
const FLOOR_COLOUR: [f64; 4] = [0.93, 0.93, 0.90, 1.0];

fn pose_value(x: f64, y: f64, z: f64, theta: f64) -> Value {
    let (s, c) = libm::sincos(theta / 2.0);
    json!({"position": {"x": x, "y": y, "z": z}, "orientation": {"x": 0.0, "y": 0.0, "z": s, "w": c}})
}

fn entity(id: &str, frame: &str, locked: bool, kind: &str) -> Value {
    json!({
        "timestamp": {"sec": 0, "nsec": 0},
        "frame_id": frame,
        "id": id,
        "lifetime": {"sec": 0, "nsec": 0},
        "frame_locked": locked,
        "metadata": [{"key": "kind", "value": kind}],
        "arrows": [], "cubes": [], "spheres": [], "cylinders": [], "lines": [],
        "triangles": [], "texts": [], "models": [],
    })
}

fn label(text: &str, x: f64, y: f64) -> Value {
    json!({
        "pose": pose_value(x, y, 0.1, 0.0),
        "billboard": true,
        "font_size": 14.0,
        "scale_invariant": true,
        "color": rgba([0.1, 0.1, 0.1, 1.0]),
        "text": text,
    })
}

/// The scene's static entities: floor, walls, object outlines, robot discs with heading marks.
/// Objects and robots are locked to their own frames (moved by `/tf`); walls and floor are in
/// `world`.
pub(super) fn static_scene(world: &World) -> Result<Vec<Value>, RecordError> {
    let mut out = Vec::new();
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let mut grow = |p: [f64; 2]| {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    };
    let mut robot_index = 0;
    let mut bodies = Vec::new();
    for id in world.body_ids() {
        let kind = world.kind(id)?;
        let name = world.name(id)?.to_string();
        let outline: Vec<[f64; 2]> = world.outline(id)?.to_vec();
        for p in &outline {
            grow(world.to_world(id, *p)?);
        }
        let pose = world.pose(id)?;
        grow([pose.x, pose.y]);
        bodies.push((id, kind, name, outline, pose));
    }
    for (id, kind, name, outline, pose) in bodies {
        match kind {
            BodyKind::Wall => {
                let mut e = entity(&format!("wall/{name}"), "world", false, "wall");
                let (a, b) = (outline[0], outline[2]);
                e["cubes"] = json!([{
                    "pose": pose_value(pose.x, pose.y, 0.025, pose.theta),
                    "size": {"x": b[0] - a[0], "y": b[1] - a[1], "z": 0.05},
                    "color": rgba(WALL_COLOUR),
                }]);
                out.push(e);
            }
            BodyKind::Object => {
                let mut e = entity(&format!("object/{name}"), &name, true, "object");
                let points: Vec<Value> = outline
                    .iter()
                    .map(|p| json!({"x": p[0], "y": p[1], "z": 0.0}))
                    .collect();
                e["lines"] = json!([{
                    "type": 1,
                    "pose": pose_value(0.0, 0.0, 0.0, 0.0),
                    "thickness": 0.015,
                    "scale_invariant": false,
                    "points": points,
                    "color": rgba(OBJECT_COLOUR),
                    "colors": [],
                    "indices": [],
                }]);
                e["texts"] = json!([label(&name, 0.0, 0.0)]);
                out.push(e);
            }
            BodyKind::Robot => {
                let spec = world.robot_bus(id)?.spec();
                let c = ROBOT_COLOURS[robot_index % ROBOT_COLOURS.len()];
                robot_index += 1;
                let colour = rgba([c[0], c[1], c[2], 0.8]);
                let mut e = entity(&format!("robot/{name}"), &name, true, "robot");
                let front = spec.chassis.front();
                match spec.chassis {
                    Chassis::Disc { radius } => {
                        e["cylinders"] = json!([{
                            "pose": pose_value(0.0, 0.0, 0.025, 0.0),
                            "size": {"x": 2.0 * radius, "y": 2.0 * radius, "z": 0.05},
                            "bottom_scale": 1.0,
                            "top_scale": 1.0,
                            "color": colour,
                        }]);
                        grow([pose.x - radius, pose.y - radius]);
                        grow([pose.x + radius, pose.y + radius]);
                    }
                    Chassis::Rectangle { length, width } => {
                        e["cubes"] = json!([{
                            "pose": pose_value(0.0, 0.0, 0.025, 0.0),
                            "size": {"x": length, "y": width, "z": 0.05},
                            "color": colour,
                        }]);
                        grow([pose.x - length, pose.y - length]);
                        grow([pose.x + length, pose.y + length]);
                    }
                }
                e["arrows"] = json!([{
                    "pose": pose_value(0.0, 0.0, 0.06, 0.0),
                    "shaft_length": 0.8 * front,
                    "shaft_diameter": 0.02,
                    "head_length": 0.35 * front,
                    "head_diameter": 0.06,
                    "color": rgba([0.05, 0.05, 0.05, 1.0]),
                }]);
                e["texts"] = json!([label(&name, 0.0, 0.0)]);
                out.push(e);
            }
            BodyKind::Pusher => {}
        }
    }
    if lo[0].is_finite() {
        // The floor: the bodies' extent and two metres around it.
        let (cx, cy) = ((lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0);
        let mut e = entity("floor", "world", false, "floor");
        e["cubes"] = json!([{
            "pose": pose_value(cx, cy, -0.005, 0.0),
            "size": {"x": hi[0] - lo[0] + 4.0, "y": hi[1] - lo[1] + 4.0, "z": 0.01},
            "color": rgba(FLOOR_COLOUR),
        }]);
        out.insert(0, e);
    }
    Ok(out)
}
