//! Checks on the world's state: the blow-up check around each step (a corrupt state is an error,
//! never continued from) and the state hash that guards determinism.

use super::{BodyId, BodyKind, World};
use crate::error::{BlowUp, BlowUpCause};

impl World {
    /// The first corrupt body state, if any.
    pub(super) fn check_state(&self, include_forces: bool) -> Option<BlowUp> {
        for (i, b) in self.bodies.iter().enumerate() {
            let rb = &self.physics.bodies[b.handle];
            let fail = |cause| {
                Some(BlowUp {
                    body: BodyId(i),
                    name: b.name.clone(),
                    step: self.steps,
                    cause,
                })
            };
            let t = rb.translation();
            let r = rb.rotation();
            let v = rb.linvel();
            let w = rb.angvel();
            if !(t.x.is_finite() && t.y.is_finite()) {
                return fail(BlowUpCause::NonFinite {
                    quantity: "position",
                });
            }
            if !(r.cos().is_finite() && r.sin().is_finite()) {
                return fail(BlowUpCause::NonFinite {
                    quantity: "rotation",
                });
            }
            if !(v.x.is_finite() && v.y.is_finite()) {
                return fail(BlowUpCause::NonFinite {
                    quantity: "linear velocity",
                });
            }
            if !w.is_finite() {
                return fail(BlowUpCause::NonFinite {
                    quantity: "angular velocity",
                });
            }
            if include_forces
                && !(b.force[0].is_finite() && b.force[1].is_finite() && b.torque.is_finite())
            {
                return fail(BlowUpCause::NonFinite {
                    quantity: "external force",
                });
            }
            // Squared: the check runs twice a step for every body, and hypot is costly.
            let (vx, vy) = (v.x, v.y);
            if vx * vx + vy * vy > self.config.max_speed * self.config.max_speed {
                return fail(BlowUpCause::RunawaySpeed {
                    speed: libm::hypot(vx, vy),
                    limit: self.config.max_speed,
                });
            }
            let spin = w.abs();
            // Also a blow-up: a quarter turn or more in one step, near where the unwrapped rotation
            // (`turned`) could no longer count.
            let spin_limit = self
                .config
                .max_angular_speed
                .min(0.5 * core::f64::consts::PI / self.dt);
            if spin > spin_limit {
                return fail(BlowUpCause::RunawaySpin {
                    spin,
                    limit: spin_limit,
                });
            }
            if !rb.is_enabled() && b.kind != BodyKind::Wall {
                return fail(BlowUpCause::Quarantined);
            }
        }
        None
    }

    /// A 64-bit FNV-1a hash of the world state: step count, then for every body in insertion
    /// order the raw bits of its position, rotation (cos, sin), linear and angular velocity and
    /// unwrapped rotation, plus each object's friction state (pressure weights, warm-start
    /// impulses, drift stream). Equal hashes ⇔ (with overwhelming probability) identical bits.
    pub fn state_hash(&self) -> u64 {
        let mut h = Fnv1a::new();
        h.u64(self.steps);
        for b in &self.bodies {
            let rb = &self.physics.bodies[b.handle];
            let t = rb.translation();
            let r = rb.rotation();
            let v = rb.linvel();
            for x in [t.x, t.y, r.cos(), r.sin(), v.x, v.y, rb.angvel()] {
                h.u64(x.to_bits());
            }
            h.u64(b.turned.to_bits());
            if let Some(f) = &b.friction {
                for w in f.support().weights() {
                    h.u64(w.to_bits());
                }
                for l in f.warm_impulses() {
                    h.u64(l[0].to_bits());
                    h.u64(l[1].to_bits());
                }
                h.u64(f.drift_state().unwrap_or(0));
            }
            if let Some(m) = &b.robot {
                let m = m.lock().unwrap_or_else(|e| e.into_inner());
                m.hash_into(&mut |x| h.u64(x));
            }
        }
        h.finish()
    }
}

/// 64-bit FNV-1a over little-endian bytes.
struct Fnv1a(u64);

impl Fnv1a {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
    fn u64(&mut self, x: u64) {
        for byte in x.to_le_bytes() {
            self.0 ^= byte as u64;
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    fn finish(&self) -> u64 {
        self.0
    }
}
