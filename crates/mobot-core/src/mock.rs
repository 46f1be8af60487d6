//! A mock robot bus for tests and benchmarks of code written against the core (in the spirit of
//! embedded-hal-mock): a wheelbase whose axes move with simple trapezoidal kinematics, that can be
//! blocked to stall and reset to forget its parameters, and sensors that the test sets.
//!
//! Time moves only when the test calls [`MockBus::advance`].

use core::convert::Infallible;

use crate::bus::{
    Axis, AxisStatus, BumperMask, BumperRing, BumperShape, Buttons, Clock, Color, Direction, Drive,
    ErrorType, Leds, Odometry, Param, ParamKind, Pose, SonarRing, Wheelbase,
};
use crate::units::{ButtonId, Degrees, Instant, LedId, Millimetres, Seconds, SonarId, SwitchId};

/// Bumper switches of the mock: a ring of 8, 45° apart; switches 3 and 4 are the front pair.
pub const MOCK_SWITCHES: u8 = 8;
/// Sonar units of the mock: 8, 45° apart, unit 0 facing forward.
pub const MOCK_SONARS: u8 = 8;
/// Buttons of the mock.
pub const MOCK_BUTTONS: u8 = 3;
/// LEDs of the mock.
pub const MOCK_LEDS: u8 = 3;

/// One simulated axis.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
///
/// Report: footnote 7 (the impediment processor).
pub struct MockAxis {
    /// Travel since the last start.
    pub position: f32,
    /// Velocity now.
    pub velocity: f32,
    /// What it was told at the last start; `None` when stopped.
    pub drive: Option<Drive>,
    /// The stall detector fired.
    pub stalled: bool,
    /// A distance move completed.
    pub done: bool,
    /// Stall when the travel since the next start reaches this (an obstacle).
    pub blocked_at: Option<f32>,
    /// Velocity imposed from outside while compliant.
    pub pushed: f32,
}

/// The mock bus.
#[derive(Clone, Debug)]
///
/// Report: section 6.2.2.
pub struct MockBus {
    now: Instant,
    params: [Option<f32>; Param::COUNT],
    writes: [u32; Param::COUNT],
    axes: [MockAxis; 2],
    starts: u32,
    stops: u32,
    resets: u32,
    /// The bumper switches compressed now.
    pub bumpers: BumperMask,
    /// Each sonar's reading (mm), `None` for no echo.
    pub sonar: [Option<f32>; MOCK_SONARS as usize],
    /// Buttons held down, bit `i` for button `i`.
    pub buttons: u32,
    /// Each LED's colour.
    pub leds: [Color; MOCK_LEDS as usize],
    /// The odometry pose reported.
    pub pose: Pose,
}

impl Default for MockBus {
    fn default() -> Self {
        Self::new()
    }
}

impl MockBus {
    /// A mock at time zero, stopped, with no parameters set.
    pub const fn new() -> Self {
        MockBus {
            now: Instant(0),
            params: [None; Param::COUNT],
            writes: [0; Param::COUNT],
            axes: [MockAxis {
                position: 0.0,
                velocity: 0.0,
                drive: None,
                stalled: false,
                done: false,
                blocked_at: None,
                pushed: 0.0,
            }; 2],
            starts: 0,
            stops: 0,
            resets: 0,
            bumpers: BumperMask::NONE,
            sonar: [None; MOCK_SONARS as usize],
            buttons: 0,
            leds: [Color::Off; MOCK_LEDS as usize],
            pose: Pose {
                x: Millimetres(0.0),
                y: Millimetres(0.0),
                heading: Degrees(0.0),
            },
        }
    }

    /// The value the module holds for `param` (`None` if never set or forgotten in a reset).
    pub fn param(&self, param: Param) -> Option<f32> {
        self.params[param.index()]
    }

    /// How many times `param` was written to the module.
    pub fn writes(&self, param: Param) -> u32 {
        self.writes[param.index()]
    }

    /// How many times an axis was started.
    pub fn starts(&self) -> u32 {
        self.starts
    }

    /// How many times an axis was stopped.
    pub fn stops(&self) -> u32 {
        self.stops
    }

    /// The state of `axis`.
    pub fn axis(&self, axis: Axis) -> &MockAxis {
        &self.axes[axis.index()]
    }

    /// The state of `axis`, to block it or push it.
    pub fn axis_mut(&mut self, axis: Axis) -> &mut MockAxis {
        &mut self.axes[axis.index()]
    }

    /// Grabs the robot (Figure 17 Example 2): the axis stalls at once if moving.
    pub fn grab(&mut self, axis: Axis) {
        let a = &mut self.axes[axis.index()];
        if a.drive.is_some() {
            a.stalled = true;
            a.drive = None;
            a.velocity = 0.0;
        }
    }

    /// The wheelbase processor resets: it forgets every parameter and stops (footnote 10).
    pub fn reset_module(&mut self) {
        self.params = [None; Param::COUNT];
        self.resets += 1;
        for a in &mut self.axes {
            a.drive = None;
            a.velocity = 0.0;
        }
    }

    /// Advances time by `dt` and moves the axes. A NaN or negative `dt` is ignored.
    pub fn advance(&mut self, dt: Seconds) {
        if !dt.0.is_finite() || dt.0 < 0.0 {
            return;
        }
        self.now = self.now + dt;
        for axis in Axis::ALL {
            let speed = self.params[Param::new(axis, ParamKind::Speed).index()].unwrap_or(0.0);
            let accel = self.params[Param::new(axis, ParamKind::Accel).index()].unwrap_or(0.0);
            step_axis(&mut self.axes[axis.index()], speed, accel, dt.0);
        }
    }
}

/// Trapezoidal motion: accelerate toward the speed, and for a distance move decelerate so as to
/// stop on the target.
fn step_axis(a: &mut MockAxis, speed: f32, accel: f32, dt: f32) {
    let desired = match a.drive {
        None => 0.0,
        Some(Drive::Compliant) => {
            a.velocity = a.pushed;
            a.position += a.pushed * dt;
            return;
        }
        Some(Drive::Velocity(dir)) => dir.sign() * speed,
        Some(Drive::Distance(target)) => {
            let remaining = target - a.position;
            let braking = sqrt(2.0 * accel * remaining.abs());
            // Never faster than the speed; the braking floor keeps the last step from stalling.
            remaining.signum() * speed.min(braking.max(accel * dt))
        }
    };
    let dv = (desired - a.velocity).clamp(-accel * dt, accel * dt);
    a.velocity += dv;
    let next = a.position + a.velocity * dt;
    if let Some(Drive::Distance(target)) = a.drive {
        if (target - a.position) * (target - next) <= 0.0 {
            a.position = target;
            a.velocity = 0.0;
            a.done = true;
            a.drive = None;
            return;
        }
    }
    if let Some(block) = a.blocked_at {
        if a.drive.is_some() && (block - a.position) * (block - next) <= 0.0 && a.velocity != 0.0 {
            a.position = block;
            a.velocity = 0.0;
            a.stalled = true;
            a.drive = None;
            return;
        }
    }
    a.position = next;
}

/// Square root by Newton's method: the core avoids `std` and `libm` both.
fn sqrt(x: f32) -> f32 {
    if x <= 0.0 {
        return 0.0;
    }
    let mut r = if x > 1.0 { x } else { 1.0 };
    for _ in 0..20 {
        r = 0.5 * (r + x / r);
    }
    r
}

impl ErrorType for MockBus {
    type Error = Infallible;
}

impl Wheelbase for MockBus {
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), Infallible> {
        self.params[param.index()] = Some(value);
        self.writes[param.index()] += 1;
        Ok(())
    }

    fn start(&mut self, axis: Axis, drive: Drive) -> Result<(), Infallible> {
        let a = &mut self.axes[axis.index()];
        a.position = 0.0;
        a.stalled = false;
        a.done = matches!(drive, Drive::Distance(d) if d == 0.0);
        a.drive = if a.done { None } else { Some(drive) };
        self.starts += 1;
        Ok(())
    }

    fn stop(&mut self, axis: Axis) -> Result<(), Infallible> {
        let a = &mut self.axes[axis.index()];
        a.drive = None;
        a.velocity = 0.0;
        self.stops += 1;
        Ok(())
    }

    fn status(&mut self, axis: Axis) -> Result<AxisStatus, Infallible> {
        let a = &self.axes[axis.index()];
        Ok(AxisStatus {
            position: a.position,
            velocity: a.velocity,
            stalled: a.stalled,
            done: a.done,
        })
    }

    fn reset_count(&mut self) -> Result<u32, Infallible> {
        Ok(self.resets)
    }
}

impl BumperRing for MockBus {
    fn switch_count(&self) -> u8 {
        MOCK_SWITCHES
    }
    fn switch_bearing(&self, id: SwitchId) -> Degrees {
        Degrees(-157.5 + 45.0 * id.0 as f32)
    }
    fn bumper_shape(&self) -> BumperShape {
        BumperShape::Ring
    }
    fn read_bumpers(&mut self) -> Result<BumperMask, Infallible> {
        Ok(self.bumpers)
    }
}

impl SonarRing for MockBus {
    fn sonar_count(&self) -> u8 {
        MOCK_SONARS
    }
    fn sonar_bearing(&self, id: SonarId) -> Degrees {
        Degrees(45.0 * id.0 as f32)
    }
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, Infallible> {
        Ok(self
            .sonar
            .get(id.0 as usize)
            .copied()
            .flatten()
            .map(Millimetres))
    }
}

impl Odometry for MockBus {
    fn odometry(&mut self) -> Result<Pose, Infallible> {
        Ok(self.pose)
    }
}

impl Buttons for MockBus {
    fn button_count(&self) -> u8 {
        MOCK_BUTTONS
    }
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, Infallible> {
        Ok(id.0 < 32 && self.buttons & (1 << id.0) != 0)
    }
}

impl Leds for MockBus {
    fn led_count(&self) -> u8 {
        MOCK_LEDS
    }
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), Infallible> {
        if let Some(led) = self.leds.get_mut(id.0 as usize) {
            *led = color;
        }
        Ok(())
    }
}

impl Clock for MockBus {
    fn now(&mut self) -> Result<Instant, Infallible> {
        Ok(self.now)
    }
}

/// `'dir` as the mock reads it back, for tests.
///
/// Report: Figure 14 (`'dir`).
pub fn direction_of(drive: Drive) -> Option<Direction> {
    match drive {
        Drive::Velocity(d) => Some(d),
        Drive::Distance(d) if d < 0.0 => Some(Direction::Reverse),
        Drive::Distance(_) => Some(Direction::Forward),
        Drive::Compliant => None,
    }
}

/// A bus call that [`FaultyBus`] can make fail.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: section 6.2.2.
pub enum Call {
    /// `write_param`.
    WriteParam,
    /// `start`.
    Start,
    /// `stop`.
    Stop,
    /// `status`.
    Status,
    /// `reset_count`.
    ResetCount,
    /// `read_bumpers`.
    ReadBumpers,
    /// `read_sonar`.
    ReadSonar,
    /// `odometry`.
    Odometry,
    /// `is_pressed`.
    IsPressed,
    /// `set_led`.
    SetLed,
    /// `now`.
    Now,
}

/// A bus that fails on demand: wraps another (usually the [`MockBus`]) and makes the next call
/// of a chosen kind fail with a chosen [`ErrorKind`] as a real robot's
/// serial link times out. Its error type is `ErrorKind` itself.
#[derive(Clone, Debug)]
///
/// Report: section 6.2.2 and footnote 10.
pub struct FaultyBus<B> {
    /// The bus behind.
    pub inner: B,
    fault: Option<(Call, crate::bus::ErrorKind)>,
}

impl<B> FaultyBus<B> {
    /// A bus that fails nothing yet.
    pub const fn new(inner: B) -> Self {
        FaultyBus { inner, fault: None }
    }

    /// Makes the next `call` fail with `kind` (once).
    pub fn fail_next(&mut self, call: Call, kind: crate::bus::ErrorKind) {
        self.fault = Some((call, kind));
    }

    /// Whether the armed fault has not fired yet.
    pub fn armed(&self) -> bool {
        self.fault.is_some()
    }

    fn check(&mut self, call: Call) -> Result<(), crate::bus::ErrorKind> {
        match self.fault {
            Some((c, kind)) if c == call => {
                self.fault = None;
                Err(kind)
            }
            _ => Ok(()),
        }
    }
}

use crate::bus::{Error as BusError, ErrorKind};

fn kind<E: BusError>(e: E) -> ErrorKind {
    e.kind()
}

impl<B> ErrorType for FaultyBus<B> {
    type Error = ErrorKind;
}

impl<B: Wheelbase> Wheelbase for FaultyBus<B> {
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), ErrorKind> {
        self.check(Call::WriteParam)?;
        self.inner.write_param(param, value).map_err(kind)
    }
    fn start(&mut self, axis: Axis, drive: Drive) -> Result<(), ErrorKind> {
        self.check(Call::Start)?;
        self.inner.start(axis, drive).map_err(kind)
    }
    fn stop(&mut self, axis: Axis) -> Result<(), ErrorKind> {
        self.check(Call::Stop)?;
        self.inner.stop(axis).map_err(kind)
    }
    fn status(&mut self, axis: Axis) -> Result<AxisStatus, ErrorKind> {
        self.check(Call::Status)?;
        self.inner.status(axis).map_err(kind)
    }
    fn reset_count(&mut self) -> Result<u32, ErrorKind> {
        self.check(Call::ResetCount)?;
        self.inner.reset_count().map_err(kind)
    }
}

impl<B: BumperRing> BumperRing for FaultyBus<B> {
    fn switch_count(&self) -> u8 {
        self.inner.switch_count()
    }
    fn switch_bearing(&self, id: SwitchId) -> Degrees {
        self.inner.switch_bearing(id)
    }
    fn bumper_shape(&self) -> BumperShape {
        self.inner.bumper_shape()
    }
    fn read_bumpers(&mut self) -> Result<BumperMask, ErrorKind> {
        self.check(Call::ReadBumpers)?;
        self.inner.read_bumpers().map_err(kind)
    }
}

impl<B: SonarRing> SonarRing for FaultyBus<B> {
    fn sonar_count(&self) -> u8 {
        self.inner.sonar_count()
    }
    fn sonar_bearing(&self, id: SonarId) -> Degrees {
        self.inner.sonar_bearing(id)
    }
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, ErrorKind> {
        self.check(Call::ReadSonar)?;
        self.inner.read_sonar(id).map_err(kind)
    }
}

impl<B: Odometry> Odometry for FaultyBus<B> {
    fn odometry(&mut self) -> Result<Pose, ErrorKind> {
        self.check(Call::Odometry)?;
        self.inner.odometry().map_err(kind)
    }
}

impl<B: Buttons> Buttons for FaultyBus<B> {
    fn button_count(&self) -> u8 {
        self.inner.button_count()
    }
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, ErrorKind> {
        self.check(Call::IsPressed)?;
        self.inner.is_pressed(id).map_err(kind)
    }
}

impl<B: Leds> Leds for FaultyBus<B> {
    fn led_count(&self) -> u8 {
        self.inner.led_count()
    }
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), ErrorKind> {
        self.check(Call::SetLed)?;
        self.inner.set_led(id, color).map_err(kind)
    }
}

impl<B: Clock> Clock for FaultyBus<B> {
    fn now(&mut self) -> Result<Instant, ErrorKind> {
        self.check(Call::Now)?;
        self.inner.now().map_err(kind)
    }
}
