//! Reading and setting the bodies' state between steps: poses, velocities, external forces,
//! floor friction and contacts.

use rapier2d_f64::math::{Pose as RPose, Vector as RVec};
use rapier2d_f64::prelude::*;

use super::{Body, BodyId, BodyKind, Pose, Twist, World, check_pose, invalid};
use crate::error::SimError;
use crate::friction::{FloorFriction, FrictionRegime};

impl World {
    /// Commands a pusher's velocity (m/s, world frame); it keeps it until told otherwise.
    pub fn set_pusher_velocity(&mut self, id: BodyId, v: [f64; 2]) -> Result<(), SimError> {
        self.dirty = true;
        let b = self.body(id)?;
        if b.kind != BodyKind::Pusher {
            return Err(SimError::WrongKind {
                body: id,
                expected: "pusher",
            });
        }
        let h = b.handle;
        // Not validated here on purpose: a non-finite command is caught by `step` as a blow-up.
        self.physics.bodies[h].set_linvel(RVec::from(v), true);
        Ok(())
    }

    /// The pose of a body's reference point (the frame its shape is given in).
    pub fn pose(&self, id: BodyId) -> Result<Pose, SimError> {
        let rb = &self.physics.bodies[self.body(id)?.handle];
        let t = rb.translation();
        let r = rb.rotation();
        Ok(Pose {
            x: t.x,
            y: t.y,
            theta: libm::atan2(r.sin(), r.cos()),
        })
    }

    /// The footprint of a body in its own frame (metres, counter-clockwise): an object's shape, a
    /// wall's rectangle; empty for robots and pushers (their outline is their spec's).
    pub fn outline(&self, id: BodyId) -> Result<&[[f64; 2]], SimError> {
        Ok(&self.body(id)?.outline)
    }

    /// Cumulative signed rotation since the body was added, radians (unwrapped).
    pub fn turned(&self, id: BodyId) -> Result<f64, SimError> {
        Ok(self.body(id)?.turned)
    }

    /// Velocity of the body's reference point and its angular velocity (world frame).
    pub fn velocity(&self, id: BodyId) -> Result<Twist, SimError> {
        let b = self.body(id)?;
        let rb = &self.physics.bodies[b.handle];
        let v = rb.linvel();
        let w = rb.angvel();
        // rapier's linvel is the centre of mass's; shift it to the reference point.
        let d = self.com_offset_world(b, rb);
        Ok(Twist {
            vx: v.x + w * d[1],
            vy: v.y - w * d[0],
            omega: w,
        })
    }

    pub(super) fn com_offset_world(&self, b: &Body, rb: &RigidBody) -> [f64; 2] {
        let r = rb.rotation();
        let (c, s) = (r.cos(), r.sin());
        [c * b.com[0] - s * b.com[1], s * b.com[0] + c * b.com[1]]
    }

    /// Sets a body's velocity (reference point, world frame). Not validated: a non-finite or absurd
    /// value is caught by the next [`World::step`] as a blow-up, like any other corrupt state.
    pub fn set_velocity(&mut self, id: BodyId, v: Twist) -> Result<(), SimError> {
        self.dirty = true;
        let b = self.body(id)?;
        let rb = &self.physics.bodies[b.handle];
        let d = self.com_offset_world(b, rb);
        let lin = [v.vx - v.omega * d[1], v.vy + v.omega * d[0]];
        let h = b.handle;
        let rb = &mut self.physics.bodies[h];
        rb.set_linvel(RVec::from(lin), true);
        rb.set_angvel(v.omega, true);
        Ok(())
    }

    /// Teleports a body (pose of its reference point). Its held friction impulses are forgotten.
    pub fn set_pose(&mut self, id: BodyId, pose: Pose) -> Result<(), SimError> {
        self.dirty = true;
        check_pose(pose)?;
        let b = self.body(id)?;
        let h = b.handle;
        self.physics.bodies[h]
            .set_position(RPose::new(RVec::from([pose.x, pose.y]), pose.theta), true);
        let r = *self.physics.bodies[h].rotation();
        let b = self.body_mut(id)?;
        let now = [r.cos(), r.sin()];
        let (c0, s0) = (b.last_rot[0], b.last_rot[1]);
        // The body did turn: the unwrapped rotation takes the teleport's turn too.
        b.turned += libm::atan2(now[1] * c0 - now[0] * s0, now[0] * c0 + now[1] * s0);
        b.last_rot = now;
        b.contact_dv = [0.0; 3];
        if let Some(f) = b.friction.as_mut() {
            f.forget_held_impulses();
        }
        // A robot's encoders see motion, not teleports: re-anchor them at the new pose.
        if let Some(m) = &b.robot {
            let turned = b.turned;
            m.lock()
                .unwrap_or_else(|e| e.into_inner())
                .reanchor([pose.x, pose.y, turned], pose.theta - turned);
        }
        Ok(())
    }

    /// Sets a persistent external force (N, world frame, acting at the centre of mass) and torque
    /// (N·m) on an object or a robot. On an object it is folded into the floor-friction solve, so
    /// a load inside the limit surface is held exactly; on a robot it acts before its wheels and
    /// servos do. Not validated here: non-finite values are caught by `step`.
    pub fn set_external_force(
        &mut self,
        id: BodyId,
        force: [f64; 2],
        torque: f64,
    ) -> Result<(), SimError> {
        self.dirty = true;
        let b = self.body_mut(id)?;
        if !matches!(b.kind, BodyKind::Object | BodyKind::Robot) {
            return Err(SimError::WrongKind {
                body: id,
                expected: "object or robot",
            });
        }
        b.force = force;
        b.torque = torque;
        Ok(())
    }

    /// The floor friction of an object (support, coefficient, limits).
    pub fn floor_friction(&self, id: BodyId) -> Result<&FloorFriction, SimError> {
        self.body(id)?.friction.as_ref().ok_or(SimError::WrongKind {
            body: id,
            expected: "object",
        })
    }

    /// Changes an object's nominal centre-of-friction offset (metres from its footprint centroid).
    pub fn set_cof_offset(&mut self, id: BodyId, offset: [f64; 2]) -> Result<(), SimError> {
        self.dirty = true;
        let b = self.body_mut(id)?;
        let f = b.friction.as_mut().ok_or(SimError::WrongKind {
            body: id,
            expected: "object",
        })?;
        f.set_offset(offset).map_err(|r| invalid("cof_offset", r))
    }

    /// The centre of friction of an object, world frame.
    pub fn centre_of_friction(&self, id: BodyId) -> Result<[f64; 2], SimError> {
        let c = self.floor_friction(id)?.support().centre_of_friction();
        self.to_world(id, c)
    }

    /// The centre of mass of a body, world frame.
    pub fn centre_of_mass(&self, id: BodyId) -> Result<[f64; 2], SimError> {
        let c = self.body(id)?.com;
        self.to_world(id, c)
    }

    /// Mass (kg) and rotational inertia about the centre of mass (kg·m²) of an object.
    pub fn mass_properties(&self, id: BodyId) -> Result<(f64, f64), SimError> {
        let b = self.body(id)?;
        Ok((b.mass, b.inertia))
    }

    /// A point given in a body's frame, in world coordinates.
    pub fn to_world(&self, id: BodyId, p: [f64; 2]) -> Result<[f64; 2], SimError> {
        let rb = &self.physics.bodies[self.body(id)?.handle];
        let t = rb.translation();
        let r = rb.rotation();
        let (c, s) = (r.cos(), r.sin());
        Ok([t.x + c * p[0] - s * p[1], t.y + s * p[0] + c * p[1]])
    }

    /// The regime the floor-friction solve used on an object in the last step.
    pub fn friction_regime(&self, id: BodyId) -> Result<FrictionRegime, SimError> {
        Ok(self.floor_friction(id)?.last_regime())
    }
    /// How many other bodies touch body `id` now (ground truth, from the last step's contacts):
    /// the count whose changes are section 6.3's contact changes.
    pub fn contact_count(&self, id: BodyId) -> Result<u8, SimError> {
        let b = self.body(id)?;
        let mut others: Vec<RigidBodyHandle> = Vec::new();
        for &c in self.physics.bodies[b.handle].colliders() {
            for pair in self.physics.narrow_phase.contact_pairs_with(c) {
                if !pair.has_any_active_contact() {
                    continue;
                }
                let other = if pair.collider1 == c {
                    pair.collider2
                } else {
                    pair.collider1
                };
                if let Some(h) = self.physics.colliders.get(other).and_then(|o| o.parent()) {
                    if h != b.handle && !others.contains(&h) {
                        others.push(h);
                    }
                }
            }
        }
        Ok(others.len().min(u8::MAX as usize) as u8)
    }

    /// Samples every robot's bumpers once per `steps` physics steps, on the last step of each
    /// period, whatever their `bumper_period` (the runner sets its control period here).
    pub fn sample_bumpers_every(&mut self, steps: u64) {
        self.bumper_steps = Some(steps.max(1));
    }

    /// Read-only access to the underlying rapier world (contacts, queries).
    pub fn rapier(&self) -> &PhysicsWorld {
        &self.physics
    }
}
