//! [`CountingBus`], the bus every measured robot runs on: it forwards each call to the
//! simulator's bus and counts it per capability, which is where a circuit's sensors, actuators
//! and bus calls per tick come from. Reset-counter reads and geometry queries are counted apart
//! (they reach the bus but are not sensing).

use std::cell::Cell;

use mobot_circuits::graph::{Capability, CapabilitySet};
use mobot_core::bus::{
    Axis, AxisStatus, BumperMask, BumperRing, BumperShape, Buttons, Clock, Color, Drive, ErrorType,
    Leds, Odometry, Param, Pose as CorePose, SonarRing, Wheelbase,
};
use mobot_core::units::{ButtonId, Degrees, Instant, LedId, Millimetres, SonarId, SwitchId};

/// A bus that counts every call it forwards to `inner`, per capability.
///
/// Counting can be paused ([`CountingBus::set_counting`]), so a scene can bring a robot to
/// where a circuit starts (e.g. push-track to the end of a face before spin) without counting
/// that part.
#[derive(Debug)]
pub struct CountingBus<B> {
    inner: B,
    counting: bool,
    calls: [u64; Capability::COUNT],
    health: u64,
    geometry: Cell<u64>,
}

impl<B> CountingBus<B> {
    /// Counts the calls to `inner`, from now on.
    pub fn new(inner: B) -> Self {
        CountingBus {
            inner,
            counting: true,
            calls: [0; Capability::COUNT],
            health: 0,
            geometry: Cell::new(0),
        }
    }

    /// Starts (`true`) or pauses counting.
    pub fn set_counting(&mut self, on: bool) {
        self.counting = on;
    }

    /// Whether it counts now.
    pub fn counting(&self) -> bool {
        self.counting
    }

    /// Calls to capability `c` so far.
    pub fn calls(&self, c: Capability) -> u64 {
        self.calls[c.index()]
    }

    /// Every capability called at least once.
    pub fn used(&self) -> CapabilitySet {
        Capability::ALL
            .into_iter()
            .filter(|c| self.calls(*c) > 0)
            .fold(CapabilitySet::EMPTY, CapabilitySet::with)
    }

    /// Every call that reached the bus: capabilities, reset-counter reads and geometry queries.
    pub fn total_calls(&self) -> u64 {
        self.calls.iter().sum::<u64>() + self.health + self.geometry.get()
    }

    /// Axis-status reads: one per motion predicate evaluation.
    pub fn status_reads(&self) -> u64 {
        self.calls(Capability::TranslationEncoder) + self.calls(Capability::RotationEncoder)
    }

    /// The bus it counts for.
    pub fn inner(&self) -> &B {
        &self.inner
    }

    fn count(&mut self, c: Capability) {
        if self.counting {
            self.calls[c.index()] += 1;
        }
    }

    fn count_geometry(&self) {
        if self.counting {
            self.geometry.set(self.geometry.get() + 1);
        }
    }
}

fn servo(axis: Axis) -> Capability {
    match axis {
        Axis::Translation => Capability::TranslationServo,
        Axis::Rotation => Capability::RotationServo,
    }
}

impl<B: ErrorType> ErrorType for CountingBus<B> {
    type Error = B::Error;
}

impl<B: Wheelbase> Wheelbase for CountingBus<B> {
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), B::Error> {
        self.count(servo(param.axis));
        self.inner.write_param(param, value)
    }
    fn start(&mut self, axis: Axis, drive: Drive) -> Result<(), B::Error> {
        self.count(servo(axis));
        self.inner.start(axis, drive)
    }
    fn stop(&mut self, axis: Axis) -> Result<(), B::Error> {
        self.count(servo(axis));
        self.inner.stop(axis)
    }
    fn status(&mut self, axis: Axis) -> Result<AxisStatus, B::Error> {
        self.count(match axis {
            Axis::Translation => Capability::TranslationEncoder,
            Axis::Rotation => Capability::RotationEncoder,
        });
        self.inner.status(axis)
    }
    fn reset_count(&mut self) -> Result<u32, B::Error> {
        if self.counting {
            self.health += 1;
        }
        self.inner.reset_count()
    }
}

impl<B: BumperRing> BumperRing for CountingBus<B> {
    fn switch_count(&self) -> u8 {
        self.count_geometry();
        self.inner.switch_count()
    }
    fn switch_bearing(&self, id: SwitchId) -> Degrees {
        self.count_geometry();
        self.inner.switch_bearing(id)
    }
    fn bumper_shape(&self) -> BumperShape {
        self.count_geometry();
        self.inner.bumper_shape()
    }
    fn read_bumpers(&mut self) -> Result<BumperMask, B::Error> {
        self.count(Capability::Bumpers);
        self.inner.read_bumpers()
    }
}

impl<B: SonarRing> SonarRing for CountingBus<B> {
    fn sonar_count(&self) -> u8 {
        self.count_geometry();
        self.inner.sonar_count()
    }
    fn sonar_bearing(&self, id: SonarId) -> Degrees {
        self.count_geometry();
        self.inner.sonar_bearing(id)
    }
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, B::Error> {
        self.count(Capability::Sonar);
        self.inner.read_sonar(id)
    }
}

impl<B: Odometry> Odometry for CountingBus<B> {
    fn odometry(&mut self) -> Result<CorePose, B::Error> {
        self.count(Capability::Odometry);
        self.inner.odometry()
    }
}

impl<B: Buttons> Buttons for CountingBus<B> {
    fn button_count(&self) -> u8 {
        self.count_geometry();
        self.inner.button_count()
    }
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, B::Error> {
        self.count(Capability::Buttons);
        self.inner.is_pressed(id)
    }
}

impl<B: Leds> Leds for CountingBus<B> {
    fn led_count(&self) -> u8 {
        self.count_geometry();
        self.inner.led_count()
    }
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), B::Error> {
        self.count(Capability::Leds);
        self.inner.set_led(id, color)
    }
}

impl<B: Clock> Clock for CountingBus<B> {
    fn now(&mut self) -> Result<Instant, B::Error> {
        self.count(Capability::Clock);
        self.inner.now()
    }
}
