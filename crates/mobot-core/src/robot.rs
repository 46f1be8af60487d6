//! One robot's core: its bus behind the write-through cache, its defaults table, its impediment
//! handler and its event log. Every task of the robot shares it by `&Robot`; a motion or a read
//! borrows the bus only for the duration of the call, never across a tick.

use core::cell::{Cell, RefCell};
use core::future::Future;

use crate::bus::{
    Axis, BumperMask, BumperRing, Bus, Buttons, Clock, Color, Leds, Odometry, Pose, SonarRing,
    Wheelbase,
};
use crate::cache::{BusStats, Cache};
use crate::defaults::{DefaultKey, Defaults};
use crate::error::ArgError;
use crate::events::{Event, EventQueue};
use crate::impediment::{self, Handled, ImpedimentHandler, Tolerate};
use crate::motion::{Motion, MotionKind, MotionStatus};
use crate::predicate::NoUntil;
use crate::tasks::{self, NextTick, Sleep, TaskExit, TaskOutput};
use crate::units::{ButtonId, Instant, LedId, Millimetres, Seconds, SonarId};

/// How many events a robot keeps until someone takes them.
pub const EVENT_CAPACITY: usize = 32;

/// A robot: the handle every program, predicate and circuit uses.
///
/// Report: section 6 (MOBOT SCHEME's robot-side environment).
pub struct Robot<B: Bus> {
    bus: RefCell<Cache<B>>,
    defaults: Cell<Defaults>,
    handler: Cell<ImpedimentHandler>,
    tolerating: Cell<u16>,
    busy: [Cell<bool>; 2],
    events: RefCell<EventQueue<EVENT_CAPACITY>>,
}

impl<B: Bus> Robot<B> {
    /// A robot on `bus`, with the cache enabled, Figure 14's defaults and the default
    /// impediment handler.
    pub fn new(bus: B) -> Self {
        Robot {
            bus: RefCell::new(Cache::new(bus)),
            defaults: Cell::new(Defaults::FIGURE_14),
            handler: Cell::new(impediment::raise),
            tolerating: Cell::new(0),
            busy: [Cell::new(false), Cell::new(false)],
            events: RefCell::new(EventQueue::new()),
        }
    }

    /// `(translate ...)`: a motion along the heading; add keywords, then await it.
    pub fn translate(&self) -> Motion<'_, B, NoUntil> {
        Motion::new(self, MotionKind::Translate)
    }

    /// `(rotate ...)`: a turn in place; add keywords, then await it.
    pub fn rotate(&self) -> Motion<'_, B, NoUntil> {
        Motion::new(self, MotionKind::Rotate)
    }

    /// `(set-default! key value)`; a rejected value leaves the table unchanged.
    pub fn set_default(&self, key: DefaultKey, value: f32) -> Result<(), ArgError> {
        let mut d = self.defaults.get();
        d.set(key, value)?;
        self.defaults.set(d);
        Ok(())
    }

    /// `(get-default key)`.
    pub fn get_default(&self, key: DefaultKey) -> f32 {
        self.defaults.get().get(key)
    }

    /// The whole defaults table.
    pub fn defaults(&self) -> Defaults {
        self.defaults.get()
    }

    /// `(stop)`: halts both axes.
    pub fn stop(&self) -> Result<(), B::Error> {
        self.with_bus(|bus| {
            bus.stop(Axis::Translation)?;
            bus.stop(Axis::Rotation)
        })
    }

    /// `(read-bumpers)`.
    pub fn read_bumpers(&self) -> Result<BumperMask, B::Error> {
        self.with_bus(|bus| bus.read_bumpers())
    }

    /// `(read-sonar i)`: the range of sonar `id`, `None` without an echo.
    pub fn read_sonar(&self, id: SonarId) -> Result<Option<Millimetres>, B::Error> {
        self.with_bus(|bus| bus.read_sonar(id))
    }

    /// The dead-reckoned pose.
    pub fn odometry(&self) -> Result<Pose, B::Error> {
        self.with_bus(|bus| bus.odometry())
    }

    /// The robot's clock.
    pub fn now(&self) -> Result<Instant, B::Error> {
        self.with_bus(|bus| bus.now())
    }

    /// Whether button `id` is held down.
    pub fn is_pressed(&self, id: ButtonId) -> Result<bool, B::Error> {
        self.with_bus(|bus| bus.is_pressed(id))
    }

    /// Lights LED `id`.
    pub fn set_led(&self, id: LedId, color: Color) -> Result<(), B::Error> {
        self.with_bus(|bus| bus.set_led(id, color))
    }

    /// Waits `duration` of the robot's clock.
    pub fn sleep(&self, duration: Seconds) -> Sleep<'_, B> {
        Sleep::new(self, duration)
    }

    /// Waits for the next control tick.
    pub fn next_tick(&self) -> NextTick {
        NextTick::new()
    }

    /// `(tolerate-impediments body)`: inside `body`, an impediment makes the motion return
    /// `Outcome::Impediment` instead of failing (Figure 17 Example 3).
    pub fn tolerate_impediments<F: Future>(&self, body: F) -> Tolerate<'_, F> {
        impediment::tolerate_impediments(&self.tolerating, body)
    }

    /// Replaces the impediment handler; `None` restores the default (stop and raise).
    pub fn set_impediment_handler(&self, handler: Option<ImpedimentHandler>) {
        self.handler.set(handler.unwrap_or(impediment::raise));
    }

    /// `(set-button-action! button thunk)`: a task that runs `thunk` each time `button` is
    /// pressed (section 6.2.3). Spawn it like any other task.
    pub fn set_button_action<'r, F, Fut>(
        &'r self,
        button: ButtonId,
        thunk: F,
    ) -> impl Future<Output = TaskExit> + 'r
    where
        F: FnMut() -> Fut + 'r,
        Fut: Future + 'r,
        Fut::Output: TaskOutput,
    {
        tasks::button_action(self, button, thunk)
    }

    /// What the cache saved so far.
    pub fn bus_stats(&self) -> BusStats {
        self.bus.borrow().stats()
    }

    /// Forces the cached parameters out to the modules (Figure 16's `write-wb-state`).
    pub fn write_cache(&self) -> Result<u8, B::Error> {
        let n = self.with_bus(|bus| bus.write_all())?;
        self.report_write_out();
        Ok(n)
    }

    /// Whether the write-through cache is in use.
    pub fn cache_enabled(&self) -> bool {
        self.bus.borrow().enabled()
    }

    /// Removes (`false`) or restores (`true`) the write-through cache.
    pub fn set_cache_enabled(&self, enabled: bool) {
        self.bus.borrow_mut().set_enabled(enabled);
    }

    /// Runs `f` with the bus (behind its cache). The escape hatch for bus calls the robot does not
    /// wrap; `f` must not call back into this robot.
    pub fn with_bus<R>(&self, f: impl FnOnce(&mut Cache<B>) -> R) -> R {
        f(&mut self.bus.borrow_mut())
    }

    /// Takes the oldest event from the robot's log.
    pub fn pop_event(&self) -> Option<Event> {
        self.events.borrow_mut().pop()
    }

    /// How many events were dropped because the log was full.
    pub fn events_dropped(&self) -> u32 {
        self.events.borrow().dropped()
    }

    /// Adds an event to the robot's log.
    pub fn emit(&self, event: Event) {
        self.events.borrow_mut().push(event);
    }

    /// Whether a motion drives `axis` now.
    pub fn is_busy(&self, axis: Axis) -> bool {
        self.busy[axis.index()].get()
    }

    pub(crate) fn claim(&self, axis: Axis) -> bool {
        !self.busy[axis.index()].replace(true)
    }

    pub(crate) fn release(&self, axis: Axis) {
        self.busy[axis.index()].set(false);
    }

    /// Tolerance wins over the handler: the report's macro replaces the handler for its body.
    pub(crate) fn impediment_policy(&self, status: &MotionStatus) -> Handled {
        if self.tolerating.get() > 0 {
            Handled::Tolerate
        } else {
            (self.handler.get())(status)
        }
    }

    /// Logs a write-out the cache made (after a module reset, it is the footnote-10 warning).
    pub(crate) fn report_write_out(&self) {
        let report = self.bus.borrow_mut().take_write_out();
        if let Some(report) = report {
            let at = self.now().unwrap_or_default();
            self.emit(Event::CacheWriteOut { at, report });
        }
    }
}
