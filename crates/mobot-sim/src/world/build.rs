//! Adding bodies to the world: objects (with their floor friction), walls, pushers and robots,
//! each checked before anything is inserted.

use std::sync::{Arc, Mutex};

use rapier2d_f64::math::{Pose as RPose, Vector as RVec};
use rapier2d_f64::prelude::*;

use super::{
    Body, BodyId, BodyKind, ObjectSpec, Pose, PusherSpec, SenseSchedule, WallSpec, World,
    check_pose, finite_nonneg, finite_pos, finite2, invalid,
};
use crate::error::SimError;
use crate::friction::FloorFriction;
use crate::rng::SeededStream;
use crate::robot::{Chassis, RobotModule, RobotSpec, SimBus};

impl World {
    pub(super) fn check_name(&self, name: &str) -> Result<(), SimError> {
        if name.is_empty() {
            return Err(invalid("name", "must not be empty"));
        }
        if self.bodies.iter().any(|b| b.name == name) {
            return Err(SimError::DuplicateName(name.to_string()));
        }
        Ok(())
    }

    #[allow(clippy::too_many_arguments)] // private constructor of one record
    pub(super) fn push_body(
        &mut self,
        name: &str,
        kind: BodyKind,
        handle: RigidBodyHandle,
        friction: Option<FloorFriction>,
        mass: f64,
        inertia: f64,
        com: [f64; 2],
    ) -> BodyId {
        let rot = *self.physics.bodies[handle].rotation();
        self.bodies.push(Body {
            name: name.to_string(),
            kind,
            handle,
            friction,
            mass,
            inertia,
            com,
            force: [0.0; 2],
            torque: 0.0,
            turned: 0.0,
            last_rot: [rot.cos(), rot.sin()],
            robot: None,
            schedule: SenseSchedule::default(),
            outline: Vec::new(),
            v_before: [0.0; 3],
            contact_dv: [0.0; 3],
        });
        BodyId(self.bodies.len() - 1)
    }

    /// Adds a piece of furniture at `pose` (pose of the shape's frame origin).
    pub fn add_object(
        &mut self,
        name: &str,
        spec: &ObjectSpec,
        pose: Pose,
    ) -> Result<BodyId, SimError> {
        self.dirty = true;
        self.check_name(name)?;
        spec.shape.validate().map_err(|r| invalid("shape", r))?;
        let mass = finite_pos("mass", spec.mass)?;
        let mu_s = finite_nonneg("floor_friction", spec.floor_friction)?;
        let mu_c = finite_nonneg("surface_friction", spec.surface_friction)?;
        finite2("cof_offset", spec.cof_offset)?;
        if spec.support_points == 0 {
            return Err(invalid("support_points", "must be at least 1"));
        }
        check_pose(pose)?;
        if let Some(d) = spec.cof_drift {
            finite_nonneg("cof_drift.sigma", d.sigma)?;
            finite_pos("cof_drift.tau", d.tau)?;
            finite_pos("cof_drift.interval", d.interval)?;
            finite_nonneg("cof_drift.limit", d.limit)?;
        }
        // Uniform density: inertia from the footprint's polar moment, centre of mass at its
        // centroid. The centre of friction is separate (floor pressure × μ may be uneven).
        let (area, com, polar) = spec.shape.area_properties();
        let inertia = mass * polar / area;
        let mut support = spec
            .shape
            .support(spec.support_points)
            .map_err(|r| invalid("shape", r))?;
        support
            .set_offset(spec.cof_offset)
            .map_err(|r| invalid("cof_offset", r))?;
        let mut friction = FloorFriction::new(support, mu_s, mass, inertia, com);
        if let Some(d) = spec.cof_drift {
            let stream = SeededStream::derive(
                self.config.seed,
                0x00C0_F000_0000_0000 ^ self.bodies.len() as u64,
            );
            friction.set_drift(d, stream);
        }

        let rb = RigidBodyBuilder::dynamic()
            .pose(RPose::new(RVec::from([pose.x, pose.y]), pose.theta))
            // Sleeping would freeze a body our friction solve is holding; keep everything awake.
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(RVec::from(com), mass, inertia))
            .build();
        let handle = self.physics.bodies.insert(rb);
        for piece in spec.shape.convex_pieces() {
            let pts: Vec<RVec> = piece.iter().map(|p| RVec::from(*p)).collect();
            let c = ColliderBuilder::convex_hull(&pts)
                .ok_or_else(|| invalid("shape", "degenerate convex piece"))?;
            self.attach(handle, c, mu_c);
        }
        let id = self.push_body(
            name,
            BodyKind::Object,
            handle,
            Some(friction),
            mass,
            inertia,
            com,
        );
        self.bodies[id.0].outline = spec.shape.outline();
        Ok(id)
    }

    /// Adds a fixed wall.
    pub fn add_wall(&mut self, name: &str, spec: &WallSpec) -> Result<BodyId, SimError> {
        self.dirty = true;
        self.check_name(name)?;
        let a = finite2("start", spec.start)?;
        let b = finite2("end", spec.end)?;
        let t = finite_pos("thickness", spec.thickness)?;
        let mu = finite_nonneg("friction", spec.friction)?;
        let len = libm::hypot(b[0] - a[0], b[1] - a[1]);
        if len.is_nan() || len <= 0.0 {
            return Err(invalid("end", "a wall needs distinct start and end"));
        }
        let angle = libm::atan2(b[1] - a[1], b[0] - a[0]);
        let mid = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        let rb = RigidBodyBuilder::fixed()
            .pose(RPose::new(RVec::from(mid), angle))
            .build();
        let handle = self.physics.bodies.insert(rb);
        self.attach(handle, ColliderBuilder::cuboid(len / 2.0, t / 2.0), mu);
        let id = self.push_body(name, BodyKind::Wall, handle, None, 0.0, 0.0, [0.0; 2]);
        let (hx, hy) = (len / 2.0, t / 2.0);
        self.bodies[id.0].outline = vec![[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]];
        Ok(id)
    }

    /// Gives body `handle` a collider with surface friction `mu` under the world's one contact
    /// rule (crate docs): μ of a contact is the smaller of its two surfaces' (`Min`), no bounce.
    /// Density 0: a body's mass properties are set on the body itself.
    pub(super) fn attach(&mut self, handle: RigidBodyHandle, collider: ColliderBuilder, mu: f64) {
        let c = collider
            .density(0.0)
            .friction(mu)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0)
            .restitution_combine_rule(CoefficientCombineRule::Min)
            .build();
        self.physics
            .colliders
            .insert_with_parent(c, handle, &mut self.physics.bodies);
    }

    /// Adds a pusher probe at `position`, at rest.
    pub fn add_pusher(
        &mut self,
        name: &str,
        spec: &PusherSpec,
        position: [f64; 2],
    ) -> Result<BodyId, SimError> {
        self.dirty = true;
        self.check_name(name)?;
        let r = finite_pos("radius", spec.radius)?;
        let mu = finite_nonneg("friction", spec.friction)?;
        finite2("position", position)?;
        // Velocity-based kinematic: infinite mass, follows its commanded velocity whatever the load.
        let rb = RigidBodyBuilder::kinematic_velocity_based()
            .translation(RVec::from(position))
            .can_sleep(false)
            .build();
        let handle = self.physics.bodies.insert(rb);
        self.attach(handle, ColliderBuilder::ball(r), mu);
        Ok(self.push_body(name, BodyKind::Pusher, handle, None, 0.0, 0.0, [0.0; 2]))
    }

    /// Adds a robot at `pose` (centre and heading) and returns its body and a [`SimBus`] handle
    /// on its modules (clone it for more handles). Its noise streams derive from the world's
    /// seed and the robot's place among the robots.
    pub fn add_robot(
        &mut self,
        name: &str,
        spec: &RobotSpec,
        pose: Pose,
    ) -> Result<(BodyId, SimBus), SimError> {
        self.dirty = true;
        self.check_name(name)?;
        spec.validate().map_err(|r| invalid("robot spec", r))?;
        check_pose(pose)?;
        let rb = RigidBodyBuilder::dynamic()
            .pose(RPose::new(RVec::from([pose.x, pose.y]), pose.theta))
            .can_sleep(false)
            .additional_mass_properties(MassProperties::new(RVec::ZERO, spec.mass, spec.inertia))
            .build();
        let handle = self.physics.bodies.insert(rb);
        let c = match spec.chassis {
            Chassis::Disc { radius } => ColliderBuilder::ball(radius),
            Chassis::Rectangle { length, width } => {
                ColliderBuilder::cuboid(length / 2.0, width / 2.0)
            }
        };
        self.attach(handle, c, spec.surface_friction);
        // Noise streams follow the robot's place among the robots, so adding an object or a wall
        // does not change any robot's noise.
        let robot_index = self.bodies.iter().filter(|b| b.robot.is_some()).count();
        let module = RobotModule::new(
            spec.clone(),
            self.config.seed,
            robot_index,
            [pose.x, pose.y, pose.theta],
            self.instant(),
        );
        let module = Arc::new(Mutex::new(module));
        let id = self.push_body(
            name,
            BodyKind::Robot,
            handle,
            None,
            spec.mass,
            spec.inertia,
            [0.0; 2],
        );
        self.bodies[id.0].robot = Some(module.clone());
        self.bodies[id.0].schedule = SenseSchedule::new(spec, self.dt);
        // First sample, so the bus reads sensible values before the first step (the broad phase
        // only knows colliders after a step, so the bumpers and sonar read nothing yet).
        self.sense_robots_from(id.0, id.0 + 1, true);
        Ok((id, SimBus::new(module, id)))
    }

    /// Another handle on robot `id`'s modules.
    pub fn robot_bus(&self, id: BodyId) -> Result<SimBus, SimError> {
        let b = self.body(id)?;
        match &b.robot {
            Some(m) => Ok(SimBus::new(m.clone(), id)),
            None => Err(SimError::WrongKind {
                body: id,
                expected: "robot",
            }),
        }
    }
}
