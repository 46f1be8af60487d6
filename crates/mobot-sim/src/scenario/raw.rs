//! The file as serde reads it: every key known, spans kept for the values that get checked.

use toml::Spanned;

use super::{Model, Program, RoleEntry, SlideEntry};
use crate::limits::Exact;
use serde::Deserialize;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    pub name: Spanned<String>,
    #[serde(default)]
    pub description: String,
    #[serde(default)]
    pub seed: Option<Spanned<i64>>,
    #[serde(default)]
    pub world: Option<World>,
    #[serde(default)]
    pub robot: Vec<Robot>,
    #[serde(default)]
    pub object: Vec<Object>,
    #[serde(default)]
    pub wall: Vec<Wall>,
    #[serde(default)]
    pub goal: Option<Spanned<Goal>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct World {
    pub physics_hz: Option<Spanned<f64>>,
    pub control_hz: Option<Spanned<f64>>,
    pub floor_friction: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Robot {
    pub name: Spanned<String>,
    pub model: Model,
    pub pose: Spanned<Exact<3>>,
    #[serde(default = "idle")]
    pub program: Spanned<Program>,
    #[serde(default)]
    pub params: Option<Spanned<Params>>,
}

fn idle() -> Spanned<Program> {
    Spanned::new(0..0, Program::Idle)
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    pub path: Option<Spanned<Vec<Exact<2>>>>,
    pub vel: Option<Spanned<f64>>,
    pub accel: Option<Spanned<f64>>,
    pub torque: Option<Spanned<f64>>,
    pub approach_vel: Option<Spanned<f64>>,
    pub rotate_vel: Option<Spanned<f64>>,
    pub reach: Option<Spanned<f64>>,
    pub push: Option<Spanned<f64>>,
    pub angle: Option<Spanned<f64>>,
    pub slide: Option<Spanned<SlideEntry>>,
    pub step: Option<Spanned<f64>>,
    pub tolerance: Option<Spanned<f64>>,
    pub fine: Option<Spanned<bool>>,
    pub retrack: Option<Spanned<f64>>,
    pub role: Option<Spanned<RoleEntry>>,
    pub plan: Option<Spanned<Vec<Vec<Exact<2>>>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Object {
    pub name: Spanned<String>,
    pub shape: Spanned<String>,
    pub size: Option<Spanned<Exact<2>>>,
    pub points: Option<Spanned<Vec<Exact<2>>>>,
    pub pose: Spanned<Exact<3>>,
    pub mass: Spanned<f64>,
    pub friction: Option<Spanned<f64>>,
    pub surface_friction: Option<Spanned<f64>>,
    pub cof: Option<Spanned<Exact<2>>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Wall {
    pub name: Spanned<String>,
    pub start: Spanned<Exact<2>>,
    pub end: Spanned<Exact<2>>,
    pub thickness: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Goal {
    pub object: Option<Spanned<String>>,
    pub turned: Option<Spanned<f64>>,
    pub reach: Option<Spanned<Exact<3>>>,
    pub follow: Option<Spanned<Follow>>,
    pub timeout: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Follow {
    pub path: Spanned<Vec<Exact<2>>>,
    pub tolerance_mm: Spanned<f64>,
}
