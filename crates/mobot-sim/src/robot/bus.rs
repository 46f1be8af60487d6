//! [`SimBus`]: the handle through which a robot program drives a simulated robot's modules.
//!
//! # Commands and time
//!
//! The [`SimBus`] and the world share the robot's module state. Commands written through the bus
//! take effect from the next physics step; readings (status, bumpers, odometry, clock) are the
//! values sampled at the end of the last physics step. The clock is simulated time.

use core::convert::Infallible;
use std::sync::{Arc, Mutex};

use mobot_core::bus::{
    Axis, AxisStatus, BumperMask, BumperRing, BumperShape, Buttons, Clock, Color, Direction, Drive,
    ErrorType, Leds, Odometry, Param, Pose as CorePose, SonarRing, Wheelbase,
};
use mobot_core::units::{ButtonId, Degrees, Instant, LedId, Millimetres, SonarId, SwitchId};

use super::module::{RobotModule, lock};
use super::servo::{Mode, MotorReading};
use super::spec::RobotSpec;
use crate::world::BodyId;

/// A handle on one simulated robot's modules: implements every mobot-core bus trait, so
/// `mobot_core::Robot::new(bus)` runs a robot program on the simulated robot. Clones share the
/// same robot. Nothing on it can fail (`Error = Infallible`).
#[derive(Clone, Debug)]
pub struct SimBus {
    module: Arc<Mutex<RobotModule>>,
    body: BodyId,
}

impl SimBus {
    pub(crate) fn new(module: Arc<Mutex<RobotModule>>, body: BodyId) -> Self {
        Self { module, body }
    }

    /// The robot's body in the world (its ground truth is `world.pose(body)`).
    pub fn body(&self) -> BodyId {
        self.body
    }

    /// The robot's spec.
    pub fn spec(&self) -> RobotSpec {
        lock(&self.module).spec.clone()
    }

    /// Fault injection: the wheelbase processor resets (footnote 10). It forgets every
    /// parameter (it falls back to [`RobotSpec::power_on`]: for the presets, speeds of 0, so it
    /// will not move until the parameters are written again), both axes stop at once, and
    /// `reset_count` goes up.
    pub fn inject_module_reset(&self) {
        lock(&self.module).reset_module();
    }

    /// The value the module holds for `param` (`None` if never written or forgotten).
    pub fn param(&self, param: Param) -> Option<f32> {
        lock(&self.module).params[param.index()]
    }

    /// The researcher's finger: holds button `id` down (`true`) or releases it.
    pub fn set_button(&self, id: ButtonId, pressed: bool) {
        if id.0 < 32 {
            let mut m = lock(&self.module);
            if pressed {
                m.buttons |= 1 << id.0;
            } else {
                m.buttons &= !(1 << id.0);
            }
        }
    }

    /// The colour LED `id` shows (`Off` for an LED that does not exist).
    pub fn led(&self, id: LedId) -> Color {
        lock(&self.module)
            .leds
            .get(id.0 as usize)
            .copied()
            .unwrap_or(Color::Off)
    }

    /// What `axis`'s motor did in the last physics step.
    pub fn motor(&self, axis: Axis) -> MotorReading {
        let m = lock(&self.module);
        let mut r = m.axes[axis.index()].motor;
        r.effort_units = r.effort * m.units_per_si(axis).1;
        r
    }

    /// The encoder scale factors (1 + error) of translation and rotation drawn for this robot.
    pub fn encoder_scale(&self) -> [f64; 2] {
        lock(&self.module).scale
    }
}

impl ErrorType for SimBus {
    type Error = Infallible;
}

impl Wheelbase for SimBus {
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), Infallible> {
        lock(&self.module).params[param.index()] = Some(value);
        Ok(())
    }

    fn start(&mut self, axis: Axis, drive: Drive) -> Result<(), Infallible> {
        let mut m = lock(&self.module);
        let per_si = m.units_per_si(axis).0;
        let a = &mut m.axes[axis.index()];
        a.position = 0.0;
        a.stalled = false;
        a.done = false;
        a.motor.saturated_for = 0.0;
        a.mode = match drive {
            Drive::Velocity(Direction::Forward) => Mode::Velocity(1.0),
            Drive::Velocity(Direction::Reverse) => Mode::Velocity(-1.0),
            Drive::Distance(d) if d == 0.0 || !d.is_finite() => {
                a.done = true;
                Mode::Hold
            }
            Drive::Distance(d) => Mode::Distance(d as f64 / per_si),
            // Both axes can be left free (the synchro-drive's steering is back-drivable too).
            Drive::Compliant => Mode::Compliant,
        };
        Ok(())
    }

    fn stop(&mut self, axis: Axis) -> Result<(), Infallible> {
        lock(&self.module).axes[axis.index()].mode = Mode::Hold;
        Ok(())
    }

    fn status(&mut self, axis: Axis) -> Result<AxisStatus, Infallible> {
        let m = lock(&self.module);
        let per_si = m.units_per_si(axis).0;
        let a = &m.axes[axis.index()];
        Ok(AxisStatus {
            position: (a.position * per_si) as f32,
            velocity: (a.velocity * per_si) as f32,
            stalled: a.stalled,
            done: a.done,
        })
    }

    fn reset_count(&mut self) -> Result<u32, Infallible> {
        Ok(lock(&self.module).resets)
    }
}

impl BumperRing for SimBus {
    fn switch_count(&self) -> u8 {
        lock(&self.module).spec.switches.len() as u8
    }
    fn switch_bearing(&self, id: SwitchId) -> Degrees {
        let m = lock(&self.module);
        Degrees(
            m.spec
                .switches
                .get(id.0 as usize)
                .map_or(0.0, |s| s.bearing.to_degrees() as f32),
        )
    }
    fn bumper_shape(&self) -> BumperShape {
        // Switches that all push the same way sit on a line: a blade.
        let m = lock(&self.module);
        let d0 = m.spec.switches.first().map_or([1.0, 0.0], |s| s.direction);
        let parallel = m
            .spec
            .switches
            .iter()
            .all(|s| s.direction[0] * d0[0] + s.direction[1] * d0[1] > 0.9999);
        if parallel && m.spec.switches.len() > 1 {
            BumperShape::Blade
        } else {
            BumperShape::Ring
        }
    }
    fn read_bumpers(&mut self) -> Result<BumperMask, Infallible> {
        Ok(lock(&self.module).bumpers)
    }
}

impl SonarRing for SimBus {
    fn sonar_count(&self) -> u8 {
        lock(&self.module).spec.sonar.units.len() as u8
    }
    fn sonar_bearing(&self, id: SonarId) -> Degrees {
        let m = lock(&self.module);
        Degrees(
            m.spec
                .sonar
                .units
                .get(id.0 as usize)
                .map_or(0.0, |u| u.bearing.to_degrees() as f32),
        )
    }
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, Infallible> {
        let m = lock(&self.module);
        Ok(m.sonar
            .get(id.0 as usize)
            .copied()
            .flatten()
            .map(|r| Millimetres((r * 1e3) as f32)))
    }
}

impl Odometry for SimBus {
    fn odometry(&mut self) -> Result<CorePose, Infallible> {
        let [x, y, th] = lock(&self.module).odometry;
        Ok(CorePose {
            x: Millimetres((x * 1e3) as f32),
            y: Millimetres((y * 1e3) as f32),
            heading: Degrees(th.to_degrees() as f32),
        })
    }
}

impl Buttons for SimBus {
    fn button_count(&self) -> u8 {
        lock(&self.module).spec.buttons
    }
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, Infallible> {
        Ok(id.0 < 32 && lock(&self.module).buttons & (1 << id.0) != 0)
    }
}

impl Leds for SimBus {
    fn led_count(&self) -> u8 {
        lock(&self.module).spec.leds
    }
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), Infallible> {
        if let Some(led) = lock(&self.module).leds.get_mut(id.0 as usize) {
            *led = color;
        }
        Ok(())
    }
}

impl Clock for SimBus {
    fn now(&mut self) -> Result<Instant, Infallible> {
        Ok(lock(&self.module).now)
    }
}
