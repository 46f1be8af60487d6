//! Loading a [`Scenario`] into a [`World`]: the public units (mm, degrees) become SI, each robot
//! gets its bus, and bodies that overlap at the start are an error naming the two.

use crate::limits;
use crate::robot::{RobotSpec, SimBus};
use crate::scenario::{Model, Program, Scenario, ScenarioError, ShapeEntry};
use crate::shapes::Shape;
use crate::world::{BodyId, ObjectSpec, Pose, WallSpec, World, WorldConfig};

/// Two bodies may touch at the start but not interpenetrate by more than this, metres.
pub const OVERLAP_TOLERANCE: f64 = 0.001;

/// A robot of a loaded scenario: what it is and what it runs.
#[derive(Clone, Debug)]
pub struct LoadedRobot {
    /// Its name.
    pub name: String,
    /// Its model.
    pub model: Model,
    /// The built-in program it runs.
    pub program: Program,
    /// The Steerer's path, metres.
    pub path: Option<Vec<[f64; 2]>>,
    /// Its body.
    pub body: BodyId,
    /// Its bus, for `mobot_core::Robot::new`.
    pub bus: SimBus,
}

/// A scenario in a world, ready to run.
#[derive(Debug)]
pub struct Loaded {
    /// The world, at time zero.
    pub world: World,
    /// Its robots, in file order.
    pub robots: Vec<LoadedRobot>,
    /// Control ticks per second.
    pub control_hz: f64,
}

fn mm(v: f64) -> f64 {
    v / 1000.0
}

fn pose(p: [f64; 3]) -> Pose {
    Pose {
        x: mm(p[0]),
        y: mm(p[1]),
        theta: p[2].to_radians(),
    }
}

/// The robot preset of `model`.
pub fn preset(model: Model) -> RobotSpec {
    match model {
        Model::Tommy => RobotSpec::tommy(),
        Model::Lily => RobotSpec::lily(),
        Model::Camel => RobotSpec::camel(),
        Model::Pusher => RobotSpec::pusher(),
    }
}

/// Builds the world of `scenario` with `seed` (the file's when `None`).
pub fn load(scenario: &Scenario, seed: Option<u64>) -> Result<Loaded, ScenarioError> {
    let at = |line: usize, key: String, message: String| ScenarioError {
        file: scenario.file.clone(),
        line,
        column: 1,
        key,
        message,
    };
    let config = WorldConfig {
        physics_hz: scenario.world.physics_hz,
        seed: seed.unwrap_or(scenario.seed),
        ..WorldConfig::default()
    };
    let mut world = World::new(config).map_err(|e| at(1, "world".into(), e.to_string()))?;
    // Where each body came from, by body index, for the overlap error.
    let mut origin: Vec<(usize, String)> = Vec::new();
    // Each body is checked against those before it as it is added: the first in file order to
    // overlap an earlier one is named.
    let overlap = |world: &World, id: BodyId, origin: &[(usize, String)]| match limits::overlap(
        world,
        id.0,
        world,
        id,
        OVERLAP_TOLERANCE,
    ) {
        Ok(None) => Ok(()),
        Ok(Some((a, depth))) => {
            let (line, key) = origin.get(id.0).cloned().unwrap_or((1, String::new()));
            let (na, nb) = (world.name(a).unwrap_or("?"), world.name(id).unwrap_or("?"));
            Err(at(line, key, overlap_message(na, nb, depth)))
        }
        Err(e) => Err(at(1, String::new(), e.to_string())),
    };
    for (i, o) in scenario.objects.iter().enumerate() {
        let shape = match &o.shape {
            ShapeEntry::Box { size } => Shape::Box {
                width: mm(size[0]),
                depth: mm(size[1]),
            },
            ShapeEntry::Couch => Shape::Couch,
            ShapeEntry::FileCabinet => Shape::FileCabinet,
            ShapeEntry::Polygon { points } => Shape::Polygon {
                points: points.iter().map(|p| [mm(p[0]), mm(p[1])]).collect(),
            },
        };
        let mut spec = ObjectSpec::new(shape, o.mass);
        spec.floor_friction = o.friction;
        spec.surface_friction = o.surface_friction;
        spec.cof_offset = [mm(o.cof[0]), mm(o.cof[1])];
        let id = world
            .add_object(&o.name, &spec, pose(o.pose))
            .map_err(|e| at(o.line, format!("object[{i}]"), e.to_string()))?;
        origin.push((o.line, format!("object[{i}]")));
        overlap(&world, id, &origin)?;
    }
    for (i, w) in scenario.walls.iter().enumerate() {
        let spec = WallSpec {
            start: [mm(w.start[0]), mm(w.start[1])],
            end: [mm(w.end[0]), mm(w.end[1])],
            thickness: mm(w.thickness),
            friction: 0.5,
        };
        let id = world
            .add_wall(&w.name, &spec)
            .map_err(|e| at(w.line, format!("wall[{i}]"), e.to_string()))?;
        origin.push((w.line, format!("wall[{i}]")));
        overlap(&world, id, &origin)?;
    }
    let mut robots = Vec::new();
    for (i, r) in scenario.robots.iter().enumerate() {
        let (body, bus) = world
            .add_robot(&r.name, &preset(r.model), pose(r.pose))
            .map_err(|e| at(r.line, format!("robot[{i}]"), e.to_string()))?;
        origin.push((r.line, format!("robot[{i}]")));
        overlap(&world, body, &origin)?;
        robots.push(LoadedRobot {
            name: r.name.clone(),
            model: r.model,
            program: r.program,
            path: r
                .path
                .as_ref()
                .map(|p| p.iter().map(|q| [mm(q[0]), mm(q[1])]).collect()),
            body,
            bus,
        });
    }
    Ok(Loaded {
        world,
        robots,
        control_hz: scenario.world.control_hz,
    })
}

/// "`b` overlaps `a` by … mm at the start" (`depth` in metres).
pub fn overlap_message(a: &str, b: &str, depth: f64) -> String {
    format!(
        "`{b}` overlaps `{a}` by {:.1} mm at the start",
        depth * 1000.0
    )
}
