//! A mock robot bus for tests and benchmarks of code written against the core (in the spirit of
//! embedded-hal-mock): a wheelbase whose axes move with simple trapezoidal kinematics, that can be
//! blocked to stall and reset to forget its parameters, and sensors that the test sets.
//!
//! Time moves only when the test calls [`MockBus::advance`].

use core::convert::Infallible;

use crate::bus::{
    Axis, AxisStatus, BumperMask, BumperRing, Buttons, Clock, Color, Direction, Drive, ErrorType, Leds, Odometry, Param,
    ParamKind, Pose, SonarRing, Wheelbase,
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
            axes: [MockAxis { position: 0.0, velocity: 0.0, drive: None, stalled: false, done: false, blocked_at: None, pushed: 0.0 }; 2],
            starts: 0,
            stops: 0,
            resets: 0,
            bumpers: BumperMask::NONE,
            sonar: [None; MOCK_SONARS as usize],
            buttons: 0,
            leds: [Color::Off; MOCK_LEDS as usize],
            pose: Pose { x: Millimetres(0.0), y: Millimetres(0.0), heading: Degrees(0.0) },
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

    /// Advances time by `dt` and moves the axes.
    pub fn advance(&mut self, dt: Seconds) {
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
            remaining.signum() * speed.min(braking).max(accel * dt)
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
        Ok(AxisStatus { position: a.position, velocity: a.velocity, stalled: a.stalled, done: a.done })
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
        Ok(self.sonar.get(id.0 as usize).copied().flatten().map(Millimetres))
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
pub fn direction_of(drive: Drive) -> Option<Direction> {
    match drive {
        Drive::Velocity(d) => Some(d),
        Drive::Distance(d) if d < 0.0 => Some(Direction::Reverse),
        Drive::Distance(_) => Some(Direction::Forward),
        Drive::Compliant => None,
    }
}
