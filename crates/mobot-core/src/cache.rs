//! The write-through cache of wheelbase parameters (section 6.2.2, Figures 15-16).
//!
//! "Almost always the parameters remain the same through many successive motions", so a write
//! reaches the module only when the value changed. The cache is itself a bus, transparent to the
//! code above and below it, and removable ([`Cache::set_enabled`]) "in the event that we decide
//! not to trust the remote processor to retain its state". When the wheelbase is seen to have
//! reset, every cached value is written out again before the next motion starts, and a warning
//! is raised (footnote 10).

use core::fmt;

use crate::bus::{
    Axis, AxisStatus, BumperMask, BumperRing, BumperShape, Buttons, Clock, Color, Drive, ErrorType,
    Leds, Odometry, Param, Pose, SonarRing, Wheelbase,
};
use crate::units::{ButtonId, Degrees, Instant, LedId, Millimetres, SonarId, SwitchId};

/// How many bus calls went out and how many the cache saved.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
///
/// Report: section 6.2.2 (the case study of tuning a control library).
pub struct BusStats {
    /// Parameter writes sent to the module.
    pub writes_sent: u64,
    /// Parameter writes the cache answered itself because the value had not changed.
    pub writes_skipped: u64,
    /// Reads that went to the bus (axis status, sensors, reset count; the clock is local).
    pub reads: u64,
}

/// Reading a parameter that was never set (Figure 15: "Cache error: the referenced value has not
/// been set").
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Unset(pub Param);

impl fmt::Display for Unset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "cache error: {:?} {:?} has not been set",
            self.0.axis, self.0.kind
        )
    }
}

/// Why the cache wrote every value out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: Figure 15 (`write-cache`) and footnote 10.
pub enum WriteOut {
    /// [`Cache::write_all`] was called (Figure 16's `write-wb-state`).
    Forced,
    /// The module reset (its reset count went from `from` to `to`): a warning.
    ModuleReset {
        /// The reset count last seen.
        from: u32,
        /// The reset count now.
        to: u32,
    },
}

/// A completed write-out: why, and how many values went to the module.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
///
/// Report: footnote 10.
pub struct WriteOutReport {
    /// Why.
    pub reason: WriteOut,
    /// How many parameters were written.
    pub written: u8,
}

/// The write-through cache over a bus `B`.
#[derive(Debug)]
///
/// Report: Figures 15-16.
pub struct Cache<B> {
    inner: B,
    table: [Option<f32>; Param::COUNT],
    enabled: bool,
    stats: BusStats,
    resets_seen: Option<u32>,
    last_write_out: Option<WriteOutReport>,
}

impl<B> Cache<B> {
    /// An empty, enabled cache in front of `inner`.
    pub const fn new(inner: B) -> Cache<B> {
        Cache {
            inner,
            table: [None; Param::COUNT],
            enabled: true,
            stats: BusStats {
                writes_sent: 0,
                writes_skipped: 0,
                reads: 0,
            },
            resets_seen: None,
            last_write_out: None,
        }
    }

    /// The bus behind the cache.
    pub fn inner(&self) -> &B {
        &self.inner
    }

    /// The bus behind the cache, mutably (writes made here bypass the cache).
    pub fn inner_mut(&mut self) -> &mut B {
        &mut self.inner
    }

    /// Removes the cache for good, giving the bus back.
    pub fn into_inner(self) -> B {
        self.inner
    }

    /// Whether unchanged writes are skipped.
    pub fn enabled(&self) -> bool {
        self.enabled
    }

    /// Turns skipping on or off. While off, every write goes to the module; the table still
    /// follows the values, so turning it back on stays correct.
    pub fn set_enabled(&mut self, enabled: bool) {
        self.enabled = enabled;
    }

    /// The value last written for `param` (Figure 15's get-value thunk).
    pub fn cached(&self, param: Param) -> Result<f32, Unset> {
        self.table[param.index()].ok_or(Unset(param))
    }

    /// Bus call counts so far.
    pub fn stats(&self) -> BusStats {
        self.stats
    }

    /// The last write-out not yet taken, so the robot can report it as an event.
    pub fn take_write_out(&mut self) -> Option<WriteOutReport> {
        self.last_write_out.take()
    }
}

impl<B: Wheelbase> Cache<B> {
    /// Forces every cached value out to the module (Figure 15's `write-cache`).
    pub fn write_all(&mut self) -> Result<u8, B::Error> {
        let written = self.write_out()?;
        self.last_write_out = Some(WriteOutReport {
            reason: WriteOut::Forced,
            written,
        });
        Ok(written)
    }

    /// Asks the module whether it reset since last seen; if so, writes every value out again and
    /// records a [`WriteOut::ModuleReset`] warning. Returns whether it had reset.
    pub fn check_reset(&mut self) -> Result<bool, B::Error> {
        let now = self.inner.reset_count()?;
        self.stats.reads += 1;
        match self.resets_seen {
            Some(from) if from != now => {
                // The new count is recorded only once the write-out succeeded, so a failed one is
                // retried at the next look.
                let written = self.write_out()?;
                self.resets_seen = Some(now);
                self.last_write_out = Some(WriteOutReport {
                    reason: WriteOut::ModuleReset { from, to: now },
                    written,
                });
                Ok(true)
            }
            Some(_) => Ok(false),
            None => {
                self.resets_seen = Some(now);
                Ok(false)
            }
        }
    }

    fn write_out(&mut self) -> Result<u8, B::Error> {
        let mut written = 0;
        for param in Param::ALL {
            if let Some(value) = self.table[param.index()] {
                self.inner.write_param(param, value)?;
                self.stats.writes_sent += 1;
                written += 1;
            }
        }
        Ok(written)
    }
}

impl<B: ErrorType> ErrorType for Cache<B> {
    type Error = B::Error;
}

impl<B: Wheelbase> Wheelbase for Cache<B> {
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), B::Error> {
        if self.resets_seen.is_none() {
            // The baseline reset count, taken before the first value reaches the module.
            self.resets_seen = Some(self.inner.reset_count()?);
            self.stats.reads += 1;
        }
        let slot = &mut self.table[param.index()];
        if self.enabled && *slot == Some(value) {
            self.stats.writes_skipped += 1;
            return Ok(());
        }
        self.inner.write_param(param, value)?;
        *slot = Some(value);
        self.stats.writes_sent += 1;
        Ok(())
    }

    /// Checks for a module reset first, so the module has its parameters back before it moves.
    fn start(&mut self, axis: Axis, drive: Drive) -> Result<(), B::Error> {
        self.check_reset()?;
        self.inner.start(axis, drive)
    }

    fn stop(&mut self, axis: Axis) -> Result<(), B::Error> {
        self.inner.stop(axis)
    }

    fn status(&mut self, axis: Axis) -> Result<AxisStatus, B::Error> {
        self.stats.reads += 1;
        self.inner.status(axis)
    }

    fn reset_count(&mut self) -> Result<u32, B::Error> {
        self.stats.reads += 1;
        self.inner.reset_count()
    }
}

impl<B: BumperRing> BumperRing for Cache<B> {
    fn switch_count(&self) -> u8 {
        self.inner.switch_count()
    }
    fn switch_bearing(&self, id: SwitchId) -> Degrees {
        self.inner.switch_bearing(id)
    }
    fn bumper_shape(&self) -> BumperShape {
        self.inner.bumper_shape()
    }
    fn read_bumpers(&mut self) -> Result<BumperMask, B::Error> {
        self.stats.reads += 1;
        self.inner.read_bumpers()
    }
}

impl<B: SonarRing> SonarRing for Cache<B> {
    fn sonar_count(&self) -> u8 {
        self.inner.sonar_count()
    }
    fn sonar_bearing(&self, id: SonarId) -> Degrees {
        self.inner.sonar_bearing(id)
    }
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, B::Error> {
        self.stats.reads += 1;
        self.inner.read_sonar(id)
    }
}

impl<B: Odometry> Odometry for Cache<B> {
    fn odometry(&mut self) -> Result<Pose, B::Error> {
        self.stats.reads += 1;
        self.inner.odometry()
    }
}

impl<B: Buttons> Buttons for Cache<B> {
    fn button_count(&self) -> u8 {
        self.inner.button_count()
    }
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, B::Error> {
        self.stats.reads += 1;
        self.inner.is_pressed(id)
    }
}

impl<B: Leds> Leds for Cache<B> {
    fn led_count(&self) -> u8 {
        self.inner.led_count()
    }
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), B::Error> {
        self.inner.set_led(id, color)
    }
}

impl<B: Clock> Clock for Cache<B> {
    fn now(&mut self) -> Result<Instant, B::Error> {
        self.inner.now()
    }
}
