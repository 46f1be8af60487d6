//! The JSON Schemas embedded in a recording: Foxglove's well-known message types (the fields of
//! `foxglove.SceneUpdate`, `foxglove.FrameTransforms` and `foxglove.Log` as Foxglove documents
//! them, so its panels decode them) and mobot's own typed channels.
//!
//! Built from small pieces (a time, a vector, a pose, a colour) the way Foxglove's own schemas
//! are generated; the recorder's tests check every recorded message against the schema embedded
//! beside it, with the reference `jsonschema` validator (scripts/check_recording.py).

use serde_json::{Value, json};

/// Schema name of the 3D scene channel.
pub const SCENE_UPDATE: &str = "foxglove.SceneUpdate";
/// Schema name of the frame-transform channel.
pub const FRAME_TRANSFORMS: &str = "foxglove.FrameTransforms";
/// Schema name of the log channel.
pub const LOG: &str = "foxglove.Log";
/// Schema name of the typed event channel.
pub const EVENT: &str = "mobot.Event";
/// Schema name of a robot's sensor samples.
pub const SENSORS: &str = "mobot.Sensors";
/// Schema name of a robot's motion starts and ends.
pub const MOTION: &str = "mobot.Motion";
/// Schema name of a robot's bus statistics.
pub const BUS_STATS: &str = "mobot.BusStats";
/// Schema name of an object's pose and cumulative rotation.
pub const OBJECT_POSE: &str = "mobot.ObjectPose";

/// The event kinds of `mobot.Event` (mobot-core's `Event::name`, plus the simulator's own).
pub const EVENT_KINDS: [&str; 10] = [
    "motion_start",
    "motion_end",
    "impediment",
    "contact_change",
    "contact_break",
    "collision",
    "cache_write_out",
    "button",
    "blow_up",
    "recording",
];

/// Every schema a recording embeds: (name, JSON Schema text), in a fixed order. Built once.
pub fn all() -> &'static [(&'static str, String)] {
    static ALL: std::sync::OnceLock<Vec<(&'static str, String)>> = std::sync::OnceLock::new();
    ALL.get_or_init(build)
}

fn build() -> Vec<(&'static str, String)> {
    [
        (SCENE_UPDATE, scene_update()),
        (FRAME_TRANSFORMS, frame_transforms()),
        (LOG, log()),
        (EVENT, event()),
        (SENSORS, sensors()),
        (MOTION, motion()),
        (BUS_STATS, bus_stats()),
        (OBJECT_POSE, object_pose()),
    ]
    .into_iter()
    .map(|(name, v)| (name, v.to_string()))
    .collect()
}

fn number(description: &str) -> Value {
    json!({"type": "number", "description": description})
}

fn string(description: &str) -> Value {
    json!({"type": "string", "description": description})
}

fn boolean(description: &str) -> Value {
    json!({"type": "boolean", "description": description})
}

fn uint(description: &str) -> Value {
    json!({"type": "integer", "minimum": 0, "description": description})
}

fn array(items: Value, description: &str) -> Value {
    json!({"type": "array", "items": items, "description": description})
}

/// An object schema: `title`, properties in order, all of them required.
fn record(title: &str, description: &str, props: &[(&str, Value)]) -> Value {
    let mut properties = serde_json::Map::new();
    for (k, v) in props {
        properties.insert((*k).to_string(), v.clone());
    }
    let required: Vec<&str> = props.iter().map(|(k, _)| *k).collect();
    json!({
        "title": title,
        "description": description,
        "type": "object",
        "properties": properties,
        "required": required,
    })
}

/// An object schema of mobot's own: like [`record`], and no other keys allowed.
fn strict(title: &str, description: &str, props: &[(&str, Value)]) -> Value {
    let mut v = record(title, description, props);
    v["additionalProperties"] = json!(false);
    v
}

fn enumeration(title: &str, description: &str, cases: &[(&str, i64, &str)]) -> Value {
    let one_of: Vec<Value> = cases
        .iter()
        .map(|(t, c, d)| json!({"title": t, "const": c, "description": d}))
        .collect();
    json!({"title": title, "description": description, "oneOf": one_of})
}

fn time(description: &str) -> Value {
    json!({
        "type": "object",
        "title": "time",
        "properties": {
            "sec": {"type": "integer", "minimum": 0},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999},
        },
        "description": description,
    })
}

fn duration(description: &str) -> Value {
    json!({
        "type": "object",
        "title": "duration",
        "properties": {
            "sec": {"type": "integer"},
            "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999},
        },
        "description": description,
    })
}

fn xyz(title: &str, description: &str, what: &str) -> Value {
    record(
        title,
        description,
        &[
            ("x", number(&format!("x coordinate {what}"))),
            ("y", number(&format!("y coordinate {what}"))),
            ("z", number(&format!("z coordinate {what}"))),
        ],
    )
}

fn vector3(description: &str) -> Value {
    xyz("foxglove.Vector3", description, "length")
}

fn point3() -> Value {
    xyz(
        "foxglove.Point3",
        "A point representing a position in 3D space",
        "position",
    )
}

fn quaternion(description: &str) -> Value {
    record(
        "foxglove.Quaternion",
        description,
        &[
            ("x", number("x value")),
            ("y", number("y value")),
            ("z", number("z value")),
            ("w", number("w value")),
        ],
    )
}

fn pose(description: &str) -> Value {
    record(
        "foxglove.Pose",
        description,
        &[
            ("position", vector3("Point denoting position in 3D space")),
            (
                "orientation",
                quaternion("Quaternion denoting orientation in 3D space"),
            ),
        ],
    )
}

fn color(description: &str) -> Value {
    record(
        "foxglove.Color",
        description,
        &[
            ("r", number("Red value between 0 and 1")),
            ("g", number("Green value between 0 and 1")),
            ("b", number("Blue value between 0 and 1")),
            ("a", number("Alpha value between 0 and 1")),
        ],
    )
}

fn indices() -> Value {
    array(
        json!({"type": "integer", "minimum": 0}),
        "Indices into the `points` and `colors` attribute arrays",
    )
}

/// `foxglove.SceneEntity`: an entity's header fields, then one array per primitive kind.
fn scene_entity() -> Value {
    record(
        "foxglove.SceneEntity",
        "A visual element in a 3D scene. An entity may be composed of multiple primitives which all share the same frame of reference.",
        &[
            ("timestamp", time("Timestamp of the entity")),
            ("frame_id", string("Frame of reference")),
            (
                "id",
                string(
                    "Identifier for the entity. A entity will replace any prior entity on the same topic with the same `id`.",
                ),
            ),
            (
                "lifetime",
                duration(
                    "Length of time (relative to `timestamp`) after which the entity should be automatically removed. Zero value indicates the entity should remain visible until it is replaced or deleted.",
                ),
            ),
            (
                "frame_locked",
                boolean(
                    "Whether the entity should keep its location in the fixed frame (false) or follow the frame specified in `frame_id` as it moves relative to the fixed frame (true)",
                ),
            ),
            (
                "metadata",
                array(
                    key_value_pair(),
                    "Additional user-provided metadata associated with the entity. Keys must be unique.",
                ),
            ),
            ("arrows", array(arrow(), "Arrow primitives")),
            ("cubes", array(cube(), "Cube primitives")),
            ("spheres", array(sphere(), "Sphere primitives")),
            ("cylinders", array(cylinder(), "Cylinder primitives")),
            ("lines", array(line(), "Line primitives")),
            (
                "triangles",
                array(triangle_list(), "Triangle list primitives"),
            ),
            ("texts", array(text(), "Text primitives")),
            ("models", array(model(), "Model primitives")),
        ],
    )
}

/// `foxglove.KeyValuePair`: an entity's metadata entry.
fn key_value_pair() -> Value {
    record(
        "foxglove.KeyValuePair",
        "A key with its associated value",
        &[("key", string("Key")), ("value", string("Value"))],
    )
}

/// `foxglove.ArrowPrimitive`.
fn arrow() -> Value {
    record(
        "foxglove.ArrowPrimitive",
        "A primitive representing an arrow",
        &[
            (
                "pose",
                pose("Position of the arrow's tail and orientation of the arrow"),
            ),
            ("shaft_length", number("Length of the arrow shaft")),
            ("shaft_diameter", number("Diameter of the arrow shaft")),
            ("head_length", number("Length of the arrow head")),
            ("head_diameter", number("Diameter of the arrow head")),
            ("color", color("Color of the arrow")),
        ],
    )
}

/// `foxglove.CubePrimitive`.
fn cube() -> Value {
    record(
        "foxglove.CubePrimitive",
        "A primitive representing a cube or rectangular prism",
        &[
            (
                "pose",
                pose("Position of the center of the cube and orientation of the cube"),
            ),
            ("size", vector3("Size of the cube along each axis")),
            ("color", color("Color of the cube")),
        ],
    )
}

/// `foxglove.SpherePrimitive`.
fn sphere() -> Value {
    record(
        "foxglove.SpherePrimitive",
        "A primitive representing a sphere or ellipsoid",
        &[
            (
                "pose",
                pose("Position of the center of the sphere and orientation of the sphere"),
            ),
            (
                "size",
                vector3("Size (diameter) of the sphere along each axis"),
            ),
            ("color", color("Color of the sphere")),
        ],
    )
}

/// `foxglove.CylinderPrimitive`.
fn cylinder() -> Value {
    record(
        "foxglove.CylinderPrimitive",
        "A primitive representing a cylinder, elliptic cylinder, or truncated cone",
        &[
            (
                "pose",
                pose("Position of the center of the cylinder and orientation of the cylinder"),
            ),
            ("size", vector3("Size of the cylinder's bounding box")),
            (
                "bottom_scale",
                number("0-1, ratio of the diameter of the cylinder's bottom face"),
            ),
            (
                "top_scale",
                number("0-1, ratio of the diameter of the cylinder's top face"),
            ),
            ("color", color("Color of the cylinder")),
        ],
    )
}

/// `foxglove.LineType`: how a line primitive joins its points.
fn line_type() -> Value {
    enumeration(
        "foxglove.LineType",
        "Drawing primitive to use for lines",
        &[
            (
                "LINE_STRIP",
                0,
                "Connected line segments: 0-1, 1-2, ..., (n-1)-n",
            ),
            (
                "LINE_LOOP",
                1,
                "Closed polygon: 0-1, 1-2, ..., (n-1)-n, n-0",
            ),
            (
                "LINE_LIST",
                2,
                "Individual line segments: 0-1, 2-3, 4-5, ...",
            ),
        ],
    )
}

/// `foxglove.LinePrimitive`.
fn line() -> Value {
    record(
        "foxglove.LinePrimitive",
        "A primitive representing a series of points connected by lines",
        &[
            ("type", line_type()),
            ("pose", pose("Origin of lines relative to reference frame")),
            ("thickness", number("Line thickness")),
            (
                "scale_invariant",
                boolean("Whether `thickness` is in screen pixels (true) or world units (false)"),
            ),
            ("points", array(point3(), "Points along the line")),
            (
                "color",
                color("Solid color to use for the whole line. Ignored if `colors` is non-empty."),
            ),
            (
                "colors",
                array(
                    color("A color in RGBA format"),
                    "Per-point colors (if specified, must have the same length as `points`)",
                ),
            ),
            ("indices", indices()),
        ],
    )
}

/// `foxglove.TriangleListPrimitive`.
fn triangle_list() -> Value {
    record(
        "foxglove.TriangleListPrimitive",
        "A primitive representing a set of triangles or a surface tiled by triangles",
        &[
            (
                "pose",
                pose("Origin of triangles relative to reference frame"),
            ),
            (
                "points",
                array(
                    point3(),
                    "Vertices to use for triangles, interpreted as a list of triples",
                ),
            ),
            (
                "color",
                color("Solid color to use for the whole shape. Ignored if `colors` is non-empty."),
            ),
            (
                "colors",
                array(color("A color in RGBA format"), "Per-vertex colors"),
            ),
            ("indices", indices()),
        ],
    )
}

/// `foxglove.TextPrimitive`.
fn text() -> Value {
    record(
        "foxglove.TextPrimitive",
        "A primitive representing a text label",
        &[
            (
                "pose",
                pose("Position of the center of the text box and orientation of the text"),
            ),
            (
                "billboard",
                boolean(
                    "Whether the text should respect `pose.orientation` (false) or always face the camera (true)",
                ),
            ),
            (
                "font_size",
                number("Font size (height of one line of text)"),
            ),
            (
                "scale_invariant",
                boolean("Whether `font_size` is in screen pixels (true) or world units (false)"),
            ),
            ("color", color("Color of the text")),
            ("text", string("Text")),
        ],
    )
}

/// `foxglove.ModelPrimitive`.
fn model() -> Value {
    record(
        "foxglove.ModelPrimitive",
        "A primitive representing a 3D model file loaded from an external URL or embedded data",
        &[
            ("pose", pose("Origin of model relative to reference frame")),
            (
                "scale",
                vector3("Scale factor to apply to the model along each axis"),
            ),
            (
                "color",
                color("Solid color to use for the whole model if `override_color` is true."),
            ),
            (
                "override_color",
                boolean(
                    "Whether to use the color specified in `color` instead of any materials embedded in the original model.",
                ),
            ),
            (
                "url",
                string("URL pointing to model file. One of `url` or `data` should be provided."),
            ),
            (
                "media_type",
                string(
                    "[Media type](https://developer.mozilla.org/en-US/docs/Web/HTTP/Basics_of_HTTP/MIME_types) of embedded model",
                ),
            ),
            (
                "data",
                json!({"type": "string", "contentEncoding": "base64", "description": "Embedded model. One of `url` or `data` should be provided."}),
            ),
        ],
    )
}

/// `foxglove.SceneUpdate`.
pub fn scene_update() -> Value {
    let deletion_type = enumeration(
        "foxglove.SceneEntityDeletionType",
        "Type of deletion action to perform",
        &[
            (
                "MATCHING_ID",
                0,
                "Delete the existing entity on the same topic that has the provided `id`",
            ),
            ("ALL", 1, "Delete all existing entities on the same topic"),
        ],
    );
    let deletion = record(
        "foxglove.SceneEntityDeletion",
        "Command to remove previously published entities",
        &[
            (
                "timestamp",
                time(
                    "Timestamp of the deletion. Only matching entities earlier than this timestamp will be deleted.",
                ),
            ),
            ("type", deletion_type),
            (
                "id",
                string("Identifier which must match if `type` is `MATCHING_ID`."),
            ),
        ],
    );
    record(
        SCENE_UPDATE,
        "An update to the entities displayed in a 3D scene",
        &[
            ("deletions", array(deletion, "Scene entities to delete")),
            (
                "entities",
                array(scene_entity(), "Scene entities to add or replace"),
            ),
        ],
    )
}

/// `foxglove.FrameTransforms`.
pub fn frame_transforms() -> Value {
    let transform = record(
        "foxglove.FrameTransform",
        "A transform between two reference frames in 3D space",
        &[
            ("timestamp", time("Timestamp of transform")),
            ("parent_frame_id", string("Name of the parent frame")),
            ("child_frame_id", string("Name of the child frame")),
            (
                "translation",
                vector3("Translation component of the transform"),
            ),
            (
                "rotation",
                quaternion("Rotation component of the transform"),
            ),
        ],
    );
    record(
        FRAME_TRANSFORMS,
        "An array of FrameTransform messages",
        &[("transforms", array(transform, "Array of transforms"))],
    )
}

/// `foxglove.Log`.
pub fn log() -> Value {
    let level = enumeration(
        "foxglove.LogLevel",
        "Log level",
        &[
            ("UNKNOWN", 0, "Unknown log level"),
            ("DEBUG", 1, "Debug log level"),
            ("INFO", 2, "Info log level"),
            ("WARNING", 3, "Warning log level"),
            ("ERROR", 4, "Error log level"),
            ("FATAL", 5, "Fatal log level"),
        ],
    );
    record(
        LOG,
        "A log message",
        &[
            ("timestamp", time("Timestamp of log message")),
            ("level", level),
            ("message", string("Log message")),
            ("name", string("Process or node name")),
            ("file", string("Filename")),
            ("line", uint("Line number in the file")),
        ],
    )
}

fn optional_number(description: &str) -> Value {
    json!({"type": ["number", "null"], "description": description})
}

fn optional_string(description: &str) -> Value {
    json!({"type": ["string", "null"], "description": description})
}

/// `mobot.Event`: one event of a robot (or of the world), typed.
pub fn event() -> Value {
    strict(
        EVENT,
        "Something that happened to a robot (section 6.3): the same events as /log, as data",
        &[
            ("timestamp", time("Simulated time of the event")),
            ("robot", string("The robot, or \"\" for the world")),
            (
                "kind",
                json!({"type": "string", "enum": EVENT_KINDS, "description": "What happened"}),
            ),
            (
                "severity",
                json!({"type": "string", "enum": ["info", "warning", "error"], "description": "How serious"}),
            ),
            ("x_mm", number("Where the robot was (ground truth), mm")),
            ("y_mm", number("Where the robot was (ground truth), mm")),
            (
                "motion",
                optional_string("translate or rotate, for motion and impediment events"),
            ),
            (
                "axis",
                optional_string("translation or rotation, for collisions"),
            ),
            (
                "end",
                optional_string(
                    "How a motion ended: until, completed, impediment, error, cancelled",
                ),
            ),
            (
                "before",
                json!({"type": ["integer", "null"], "minimum": 0, "description": "Contacts before a contact change"}),
            ),
            (
                "after",
                json!({"type": ["integer", "null"], "minimum": 0, "description": "Contacts after a contact change"}),
            ),
            (
                "distance",
                optional_number("Travel of the motion at an impediment (mm or degrees)"),
            ),
            (
                "written",
                json!({"type": ["integer", "null"], "minimum": 0, "description": "Parameters a cache write-out sent"}),
            ),
            (
                "button",
                json!({"type": ["integer", "null"], "minimum": 0, "description": "The button pressed"}),
            ),
            ("message", string("The event in words, as in /log")),
        ],
    )
}

/// `mobot.Sensors`: one sample of a robot's sensors and motors.
pub fn sensors() -> Value {
    let motor = strict(
        "mobot.Motor",
        "What an axis's motor did in the last physics step",
        &[
            ("effort", number("Force (N) or torque (N m) applied")),
            (
                "effort_units",
                number("The same in the report's torque units (Figure 14)"),
            ),
            ("saturated", boolean("At its torque limit")),
            (
                "saturated_for_s",
                number("How long it has been at its limit, seconds"),
            ),
        ],
    );
    strict(
        SENSORS,
        "A sample of a robot's sensors as its bus reads them, and its motors",
        &[
            ("timestamp", time("Simulated time of the sample")),
            ("robot", string("The robot")),
            ("bumpers", uint("Bumper switches closed, bit i = switch i")),
            (
                "sonar_mm",
                array(
                    json!({"type": ["number", "null"]}),
                    "Each sonar unit's last range, mm; null without an echo",
                ),
            ),
            (
                "odometry",
                strict(
                    "mobot.Odometry",
                    "The dead-reckoned pose from the robot's own encoders",
                    &[
                        ("x_mm", number("x, mm")),
                        ("y_mm", number("y, mm")),
                        ("heading_deg", number("heading, degrees")),
                    ],
                ),
            ),
            ("translation", motor.clone()),
            ("rotation", motor),
        ],
    )
}

/// `mobot.Motion`: a motion starting or ending.
pub fn motion() -> Value {
    strict(
        MOTION,
        "A motion of a robot starting or ending, and how it ended",
        &[
            ("timestamp", time("Simulated time")),
            ("robot", string("The robot")),
            (
                "motion",
                json!({"type": "string", "enum": ["translate", "rotate"], "description": "Which motion"}),
            ),
            (
                "phase",
                json!({"type": "string", "enum": ["start", "end"], "description": "Starting or ending"}),
            ),
            (
                "result",
                json!({"type": ["string", "null"], "enum": ["until", "completed", "impediment", "error", "cancelled", null], "description": "How it ended (null at the start)"}),
            ),
        ],
    )
}

/// `mobot.BusStats`: the write-through cache's counts (section 6.2.2).
pub fn bus_stats() -> Value {
    strict(
        BUS_STATS,
        "How many bus calls a robot's core made and how many its write-through cache saved",
        &[
            ("timestamp", time("Simulated time")),
            ("robot", string("The robot")),
            ("writes_sent", uint("Parameter writes sent to the module")),
            (
                "writes_skipped",
                uint("Parameter writes the cache answered itself"),
            ),
            ("reads", uint("Reads that went to the bus")),
            (
                "events_dropped",
                uint("Events lost because the robot's log was full"),
            ),
            ("cache_enabled", boolean("Whether the cache is in use")),
        ],
    )
}

/// `mobot.ObjectPose`: an object's pose and cumulative rotation.
pub fn object_pose() -> Value {
    strict(
        OBJECT_POSE,
        "An object's pose, velocity and cumulative rotation (ground truth)",
        &[
            ("timestamp", time("Simulated time")),
            ("object", string("The object")),
            ("x_mm", number("x of the shape's frame origin, mm")),
            ("y_mm", number("y of the shape's frame origin, mm")),
            ("heading_deg", number("heading, degrees in (-180, 180]")),
            (
                "turned_deg",
                number("cumulative signed rotation since it was added, degrees (unwrapped)"),
            ),
            ("vx_mm_s", number("velocity along x, mm/s")),
            ("vy_mm_s", number("velocity along y, mm/s")),
            ("omega_deg_s", number("angular velocity, degrees/s")),
        ],
    )
}
