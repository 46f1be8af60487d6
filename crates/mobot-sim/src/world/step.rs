//! One physics step, and running the world for a number of steps or a time.

use rapier2d_f64::math::Vector as RVec;

use super::{BodyId, World, finite_nonneg, small_angle};
use crate::error::{BlowUp, BlowUpCause, SimError};

impl World {
    /// Advances the world by one physics step.
    ///
    /// Order: blow-up check → floor friction for every object (insertion order) → rapier's step
    /// (contacts, integration) → blow-up check → bookkeeping. After a blow-up the world keeps
    /// returning the same error: it never continues from a corrupt state.
    pub fn step(&mut self) -> Result<(), SimError> {
        if let Some(b) = &self.poisoned {
            return Err(SimError::BlowUp(b.clone()));
        }
        // What the last step left was checked after it; only outside changes need a look.
        if self.dirty {
            if let Some(b) = self.check_state(true) {
                self.poisoned = Some(b.clone());
                return Err(SimError::BlowUp(b));
            }
            self.dirty = false;
        }
        let dt = self.dt;
        let g = self.config.gravity;
        let params = self.config.friction;
        for b in self.bodies.iter_mut() {
            let Some(fr) = b.friction.as_mut() else {
                continue;
            };
            fr.advance_drift(dt);
            let rb = &mut self.physics.bodies[b.handle];
            let r = rb.rotation();
            let (c, s) = (r.cos(), r.sin());
            let v = rb.linvel();
            let (vx, vy, w) = (v.x, v.y, rb.angvel());
            // Body frame: rotate world vectors by −θ.
            let to_body = |x: f64, y: f64| [c * x + s * y, -s * x + c * y];
            let lin = to_body(vx, vy);
            let v_n = [lin[0], lin[1], w];
            let fb = to_body(b.force[0], b.force[1]);
            // The load includes what the contacts pushed last step (they push again this step,
            // after friction, in rapier's solve): friction is solved against external and
            // contact load together and the expected contact impulse taken back out, so a push
            // through a contact inside the limit surface leaves the body at rest instead of
            // creeping by F·dt/m a step.
            let cl = to_body(b.contact_dv[0], b.contact_dv[1]);
            let contact = [cl[0], cl[1], b.contact_dv[2]];
            let v_star = [
                v_n[0] + dt * fb[0] / b.mass + contact[0],
                v_n[1] + dt * fb[1] / b.mass + contact[1],
                v_n[2] + dt * b.torque / b.inertia + contact[2],
            ];
            let solved = fr.solve(v_n, v_star, dt, g, &params);
            let out = [
                solved[0] - contact[0],
                solved[1] - contact[1],
                solved[2] - contact[2],
            ];
            let wl = [c * out[0] - s * out[1], s * out[0] + c * out[1]];
            if out != v_n {
                rb.set_linvel(RVec::from(wl), true);
                rb.set_angvel(out[2], true);
            }
            let (lv, av) = (rb.linvel(), rb.angvel());
            b.v_before = [lv.x, lv.y, av];
        }
        for b in self.bodies.iter_mut() {
            let Some(module) = &b.robot else {
                continue;
            };
            let mut m = module.lock().unwrap_or_else(|e| e.into_inner());
            let rb = &mut self.physics.bodies[b.handle];
            let r = rb.rotation();
            let heading = [r.cos(), r.sin()];
            let v = rb.linvel();
            let vel = [v.x, v.y, rb.angvel()];
            let ext = [b.force[0], b.force[1], b.torque];
            let out = m.actuate(heading, vel, ext, b.contact_dv, dt, g);
            rb.set_linvel(RVec::from([out[0], out[1]]), true);
            rb.set_angvel(out[2], true);
            let lv = rb.linvel();
            b.v_before = [lv.x, lv.y, rb.angvel()];
        }
        self.physics.step();
        self.steps += 1;
        self.time = self.steps as f64 * dt;
        let quarantined = self.physics.quarantine().bodies().first().copied();
        if let Some(h) = quarantined {
            let i = self.bodies.iter().position(|b| b.handle == h).unwrap_or(0);
            let b = BlowUp {
                body: BodyId(i),
                name: self.bodies[i].name.clone(),
                step: self.steps,
                cause: BlowUpCause::Quarantined,
            };
            self.poisoned = Some(b.clone());
            return Err(SimError::BlowUp(b));
        }
        if let Some(b) = self.check_state(false) {
            self.poisoned = Some(b.clone());
            return Err(SimError::BlowUp(b));
        }
        for b in self.bodies.iter_mut() {
            // What the contacts added to the velocity in this step: an object's floor friction
            // and a robot's wheel grip and tread scrub are solved against it in the next.
            if b.robot.is_some() || b.friction.is_some() {
                let rb = &self.physics.bodies[b.handle];
                let (lv, av) = (rb.linvel(), rb.angvel());
                let after = [lv.x, lv.y, av];
                b.contact_dv = [
                    after[0] - b.v_before[0],
                    after[1] - b.v_before[1],
                    after[2] - b.v_before[2],
                ];
            }
            let r = self.physics.bodies[b.handle].rotation();
            let now = [r.cos(), r.sin()];
            let (c0, s0) = (b.last_rot[0], b.last_rot[1]);
            // Relative rotation since the last step, always small, so atan2 is unambiguous.
            b.turned += small_angle(now[1] * c0 - now[0] * s0, now[0] * c0 + now[1] * s0);
            b.last_rot = now;
        }
        self.sense_robots_from(0, self.bodies.len(), false);
        Ok(())
    }

    /// Steps `n` times, stopping at the first error.
    pub fn step_n(&mut self, n: u64) -> Result<(), SimError> {
        for _ in 0..n {
            self.step()?;
        }
        Ok(())
    }

    /// Steps for (the nearest whole number of steps to) `seconds` of simulated time.
    pub fn run_for(&mut self, seconds: f64) -> Result<(), SimError> {
        finite_nonneg("seconds", seconds)?;
        let n = libm::round(seconds / self.dt) as u64;
        self.step_n(n)
    }
}
