//! Protocol 2Mθ (section 5.1, Figures 2, 4 and 12): two robots push an object in a straight line
//! without communicating. Both run the same program:
//!
//! ```scheme
//! (define (2-M-theta)
//!   (let ((initial-angle (measure-theta)))
//!     (let repeat ()
//!       (if (positive?
//!            (push 'until
//!                  (lambda (theta)
//!                    (if (not (approx=? theta initial-angle))
//!                        (sign (- theta initial-angle))
//!                        #f))))
//!           (translate-left)
//!           (translate-right))
//!       (repeat))))
//! ```
//!
//! [`two_m_theta`] is that program: θ₀ ← [`measure_theta`]; repeat: [`prim_push`] until θ(t) is
//! not approximately θ₀, the predicate's value (the sign of θ(t) − θ₀) being the push's result;
//! then [`shift`] left if it is positive, else right.
//!
//! - θ is the bearing of the contact on the bumper ring, read with the heading *held* (the
//!   fixed line of pushing), so θ(t) − θ₀ is how far the object has turned (Figure 4). On a
//!   12-switch ring it reads 0 until the face has turned about 3°, then ±15°;
//!   [`tolerance`](TwoMThetaParams::tolerance) (5°) is `approx=?`.
//! - A positive departure (the object turns counter-clockwise: its centre of friction has moved
//!   left of what the pair can hold) sends both robots **left**, towards it, as the two-finger
//!   strategy does; both see the same sign, so they step the same way without talking.
//! - With the heading held a shift does not make θ read θ₀ again, so the departure that caused
//!   it is carried into the pushes after it ([`grace`](TwoMThetaParams::grace),
//!   [`rearm`](TwoMThetaParams::rearm)); only a fresh departure ends a push.
//! - With [`fine`](TwoMThetaParams::fine) (the experiment sets it; off by default) the first
//!   push is short and read actively ([`bracket_theta`], about 0.1°), so the pair steps at ~1.4°
//!   of turn instead of ~4°; every push after it is read from the ring, as Figure 12's loop.
//! - translate-left/right on a synchro drive is [`shift`]: back off, turn 90°, step
//!   [`step`](TwoMThetaParams::step) along the face, turn back, [`approach`]. No re-align: that
//!   would throw away the line θ₀ was measured against.
//! - A stalled push (the partner is away shifting, or the two pushes are out of step) is an
//!   impediment, and the robot pushes again after a random wait below
//!   [`stall_backoff`](TwoMThetaParams::stall_backoff), drawn from its own
//!   [`seed`](TwoMThetaParams::seed).
//!
//! Why each of these, which centre-of-friction offsets a pair can hold at all (within
//! `d (F/f − ½)` of its midpoint), and the ring loop's limits: docs/notes/two-m-theta.md.
//! tests/two_m_theta.rs and tests/two_m_theta_family.rs measure it (EXPERIMENTS.md).
//!
//! [`measure_theta`]: crate::contact::measure_theta
//! [`bracket_theta`]: crate::bracket::bracket_theta
//! [`prim_push`]: crate::prim_push::prim_push
//! [`approach`]: crate::align::approach

use core::convert::Infallible;

use mobot_core::bus::{Bus, Direction};
use mobot_core::units::Seconds;
use mobot_core::{MotionError, MotionStatus, Outcome, Robot};

use crate::align::{AlignParams, approach};
use crate::bracket::{BracketParams, bracket_theta, bracket_window};
use crate::contact::{BumperLayout, measure_theta, wrap};
use crate::prim_push::{PushParams, prim_push};
use crate::rng::Rng;

/// Which way a robot steps along the face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shift {
    /// To the robot's left (counter-clockwise of its heading).
    Left,
    /// To its right.
    Right,
}

/// The settings of Protocol 2Mθ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoMThetaParams {
    /// The push.
    pub push: PushParams,
    /// `approx=?`: θ(t) counts as θ₀ within this many degrees.
    pub tolerance: f32,
    /// How many consecutive ticks θ(t) must differ from θ₀ before the push ends (contact
    /// transients: while a robot presses onto the face one switch closes before the other).
    pub settle: u32,
    /// How far a push goes on while θ(t) still differs from θ₀ the same way as when it began
    /// (the departure that caused the last shift) before that departure ends it, mm. Default
    /// `f32::INFINITY`: only a fresh departure ends a push (why, and what finite values did:
    /// docs/notes/two-m-theta.md, "The sign convention" and "Limits of the ring loop").
    pub grace: f32,
    /// How far a push must go with θ(t) reading θ₀ again before a later departure counts as
    /// fresh, mm (a robot pressing onto a face turned just past the threshold reads θ₀ for a
    /// moment without the face having come back).
    pub rearm: f32,
    /// How far a shift backs off the face before turning, mm.
    pub back_off: f32,
    /// How far a shift steps along the face, mm (the first step; see
    /// [`halve_on_reversal`](TwoMThetaParams::halve_on_reversal)).
    pub step: f32,
    /// Whether the step halves each time a shift goes the other way from the last one (a
    /// binary search for the pair's window), down to [`min_step`](TwoMThetaParams::min_step).
    pub halve_on_reversal: bool,
    /// The smallest step the halving comes down to, mm.
    pub min_step: f32,
    /// Turning speed of a shift, °/s.
    pub turn_vel: f32,
    /// Turning acceleration of a shift, °/s².
    pub turn_accel: f32,
    /// Speed of a shift's back-off and step, mm/s.
    pub move_vel: f32,
    /// The approach back onto the face (its speed, press and reach).
    pub approach: AlignParams,
    /// Whether the first push is read actively ([`bracket_theta`], to a fraction of a degree:
    /// see the module docs) before Figure 12's loop on the ring. Off by default: the
    /// experiment (tests/two_m_theta.rs) runs both; with it on, the ring loop can hunt after
    /// the first step (past runs of the `push-straight` built-in: docs/notes/circuits-history.md).
    pub fine: bool,
    /// The active reading's sweep.
    pub bracket: BracketParams,
    /// How many short pushes read actively begin the run.
    pub probes: u32,
    /// How far each of them pushes, mm.
    pub probe_push: f32,
    /// How long the robot waits after each before reading θ, s (its partner's push ends too).
    pub probe_wait: f32,
    /// `approx=?` for the active reading: a turn of more than this many degrees during a
    /// short push is a departure.
    pub fine_tolerance: f32,
    /// After a push stalls, the robot waits a random time in `[0, stall_backoff)` s before it
    /// pushes again (`0`: at once): docs/notes/two-m-theta.md, "Impediments".
    pub stall_backoff: f32,
    /// The robot's own seed for that wait: partners need different seeds.
    pub seed: u64,
}

impl Default for TwoMThetaParams {
    fn default() -> Self {
        TwoMThetaParams {
            push: PushParams::default(),
            tolerance: 5.0,
            settle: 3,
            grace: f32::INFINITY,
            rearm: 20.0,
            back_off: 40.0,
            step: 150.0,
            halve_on_reversal: false,
            min_step: 30.0,
            turn_vel: 90.0,
            turn_accel: 180.0,
            move_vel: 200.0,
            approach: AlignParams {
                reach: 300.0,
                ..AlignParams::default()
            },
            fine: false,
            bracket: BracketParams::default(),
            probes: 1,
            probe_push: 15.0,
            probe_wait: 1.0,
            fine_tolerance: 0.5,
            stall_backoff: 0.15,
            seed: 0,
        }
    }
}

/// translate-left / translate-right for a robot that translates only along its heading: back
/// off, turn 90° toward `side`, step, turn back, and approach the face again with the original
/// heading (no re-align). Returns whether the approach touched the face.
pub async fn shift<B: Bus>(
    r: &Robot<B>,
    p: &TwoMThetaParams,
    side: Shift,
) -> Result<bool, MotionError<B::Error>> {
    let turn = match side {
        Shift::Left => 90.0,
        Shift::Right => -90.0,
    };
    r.tolerate_impediments(
        r.translate()
            .by(p.back_off)
            .dir(Direction::Reverse)
            .vel(p.move_vel),
    )
    .await?;
    r.tolerate_impediments(r.rotate().by(turn).vel(p.turn_vel).accel(p.turn_accel))
        .await?;
    r.tolerate_impediments(r.translate().by(p.step).vel(p.move_vel))
        .await?;
    r.tolerate_impediments(r.rotate().by(-turn).vel(p.turn_vel).accel(p.turn_accel))
        .await?;
    approach(r, &p.approach).await
}

/// The push's `'until` predicate: Figure 12's `(if (not (approx=? theta initial-angle)) (sign
/// (- theta initial-angle)) #f)`, with the refinements described in the module docs (a
/// departure must last [`settle`](TwoMThetaParams::settle) ticks; the one that caused the last
/// shift is carried and given [`grace`](TwoMThetaParams::grace) mm to correct itself, until θ
/// has read θ₀ again for [`rearm`](TwoMThetaParams::rearm) mm).
#[derive(Clone, Copy, Debug)]
pub struct Departure {
    layout: BumperLayout,
    theta0: f32,
    tolerance: f32,
    grace: f32,
    settle: u32,
    carried: i8,
    run: u32,
    rearm: f32,
    back_since: Option<f32>,
}

impl Departure {
    /// The predicate of one push against `theta0`, `carried` being the sign of the departure
    /// still standing when it begins (the one that caused the last shift, 0 for none).
    pub fn new(layout: BumperLayout, theta0: f32, p: &TwoMThetaParams, carried: i8) -> Self {
        Departure {
            layout,
            theta0,
            tolerance: p.tolerance,
            grace: p.grace,
            settle: p.settle.max(1),
            carried,
            run: 0,
            rearm: p.rearm,
            back_since: None,
        }
    }

    /// The departure still standing: 0 once the push has read θ₀ again.
    pub fn carried(&self) -> i8 {
        self.carried
    }

    /// The sign of θ − θ₀: 0 when `approx=?`.
    fn sign(&self, theta: f32) -> i8 {
        let change = theta - self.theta0;
        if libm::fabsf(change) <= self.tolerance {
            0
        } else if change > 0.0 {
            1
        } else {
            -1
        }
    }

    /// `Some(sign of θ(t) − θ₀)` to end the push, `None` to go on.
    pub fn check(&mut self, s: &MotionStatus) -> Option<i8> {
        let Some(theta) = self.layout.contact_bearing(s.bumpers) else {
            self.run = 0;
            return None;
        };
        let sign = self.sign(theta.0);
        if sign == 0 {
            // Back to θ₀ for `rearm` mm of pushing (not while the robot presses onto a face
            // turned just past the threshold, which closes both front switches for a moment):
            // any later departure is a fresh one.
            let since = *self.back_since.get_or_insert(s.distance);
            if libm::fabsf(s.distance - since) >= self.rearm {
                self.carried = 0;
            }
            self.run = 0;
            return None;
        }
        self.back_since = None;
        if sign == self.carried && libm::fabsf(s.distance) < self.grace {
            self.run = 0;
            return None;
        }
        self.run += 1;
        (self.run >= self.settle).then_some(sign)
    }
}

/// Protocol 2Mθ (Figure 12), for ever. `on_shift` is told of every translate-left/right (for
/// logs and experiments; pass `|_| {}`). Returns only on a bus or argument error.
pub async fn two_m_theta<B: Bus>(
    r: &Robot<B>,
    p: &TwoMThetaParams,
    on_shift: impl FnMut(Shift),
) -> Result<Infallible, MotionError<B::Error>> {
    // Figure 12 starts in contact; a robot that is not yet touching presses onto the face first.
    if measure_theta(r)?.is_none() {
        approach(r, &p.approach).await?;
    }
    if p.fine {
        two_m_theta_fine(r, p, on_shift).await
    } else {
        ring_loop(r, p, Steps::new(p), on_shift).await
    }
}

/// θ₀ ← (measure-theta) from the ring, then Figure 12's loop for ever: push until θ(t) is not
/// approximately θ₀ ([`Departure`]), shift by its sign, repeat.
async fn ring_loop<B: Bus>(
    r: &Robot<B>,
    p: &TwoMThetaParams,
    mut steps: Steps,
    mut on_shift: impl FnMut(Shift),
) -> Result<Infallible, MotionError<B::Error>> {
    let layout = BumperLayout::of_robot(r);
    // Without contact, the face is taken to be square ahead.
    let theta0 = measure_theta(r)?.map_or(0.0, |d| d.0);
    let mut carried = 0;
    let mut backoff = Rng::new(p.seed);
    loop {
        let mut departure = Departure::new(layout, theta0, p, carried);
        let pushed = prim_push(r, &p.push, |s: &MotionStatus| departure.check(s)).await?;
        carried = departure.carried();
        if let Outcome::Until(sign) = pushed {
            carried = sign;
        }
        let side = match pushed {
            Outcome::Until(sign) if sign > 0 => Shift::Left,
            Outcome::Until(_) => Shift::Right,
            // Stalled at the force limit (the partner is away, or the pair's pushes are out of
            // step): the object has not moved, so push again, after a random wait.
            _ => {
                if p.stall_backoff > 0.0 {
                    let wait = backoff.uniform(0.0, p.stall_backoff);
                    r.sleep(Seconds(wait)).await?;
                }
                continue;
            }
        };
        on_shift(side);
        shift(r, &steps.next(side), side).await?;
    }
}

/// θ now, from the line of pushing (`line`, an odometry heading), read actively
/// ([`bracket_theta`]); `None` when it cannot be (no contact, or the face beyond the sweep).
async fn read_theta<B: Bus>(
    r: &Robot<B>,
    p: &TwoMThetaParams,
    line: f32,
) -> Result<Option<f32>, MotionError<B::Error>> {
    let off = wrap(r.odometry()?.heading.0 - line);
    Ok(bracket_theta(r, &p.bracket).await?.map(|b| off + b.0))
}

/// 2Mθ whose first pushes are short and read actively: square to the face by
/// [`bracket_window`], then [`probes`](TwoMThetaParams::probes) times push
/// [`probe_push`](TwoMThetaParams::probe_push) mm, wait
/// [`probe_wait`](TwoMThetaParams::probe_wait) s, and read θ by [`bracket_theta`] with the
/// object at rest; a turn of more than [`fine_tolerance`](TwoMThetaParams::fine_tolerance)
/// during that push is a departure, and the robot shifts by its sign. Then the ring's loop for
/// the rest of the way.
async fn two_m_theta_fine<B: Bus>(
    r: &Robot<B>,
    p: &TwoMThetaParams,
    mut on_shift: impl FnMut(Shift),
) -> Result<Infallible, MotionError<B::Error>> {
    // Square to the face to a fraction of a degree: the line of pushing is then the face
    // normal, and the ring's window (±3°) is centred on it for both robots alike.
    if let Some(window) = bracket_window(r, &p.bracket).await? {
        turn_by(r, p, window.normal.0).await?;
    }
    let line = r.odometry()?.heading.0;
    let mut before = 0.0;
    let mut steps = Steps::new(p);
    for _ in 0..p.probes {
        prim_push(r, &p.push, |s: &MotionStatus| s.distance >= p.probe_push).await?;
        // The partner's push ends too (or has stalled): read the object at rest.
        r.sleep(Seconds(p.probe_wait)).await?;
        let Some(theta) = read_theta(r, p, line).await? else {
            break;
        };
        let turned = theta - before;
        before = theta;
        if libm::fabsf(turned) > p.fine_tolerance {
            let side = if turned > 0.0 {
                Shift::Left
            } else {
                Shift::Right
            };
            on_shift(side);
            shift(r, &steps.next(side), side).await?;
            // The shift comes back to the line up to its encoder's noise; the reading after
            // the next push is made from where it is.
            before = match read_theta(r, p, line).await? {
                Some(theta) => theta,
                None => break,
            };
        }
        turn_by(r, p, wrap(line - r.odometry()?.heading.0)).await?;
    }
    ring_loop(r, p, steps, on_shift).await
}

/// The steps of successive shifts: [`step`](TwoMThetaParams::step), halved on each reversal
/// when [`halve_on_reversal`](TwoMThetaParams::halve_on_reversal) is set.
struct Steps {
    params: TwoMThetaParams,
    last: Option<Shift>,
    step: f32,
}

impl Steps {
    fn new(p: &TwoMThetaParams) -> Self {
        Steps {
            params: *p,
            last: None,
            step: p.step,
        }
    }

    /// The settings of the next shift, to `side`.
    fn next(&mut self, side: Shift) -> TwoMThetaParams {
        let p = &self.params;
        if p.halve_on_reversal && self.last.is_some_and(|l| l != side) {
            self.step = (0.5 * self.step).max(p.min_step.min(p.step));
        }
        self.last = Some(side);
        TwoMThetaParams {
            step: self.step,
            ..*p
        }
    }
}

/// Turns by `by` degrees at the active reading's speed (nothing for a turn too small to matter).
async fn turn_by<B: Bus>(
    r: &Robot<B>,
    p: &TwoMThetaParams,
    by: f32,
) -> Result<(), MotionError<B::Error>> {
    if libm::fabsf(by) > 0.05 {
        r.tolerate_impediments(r.rotate().by(by).vel(p.bracket.vel).accel(p.bracket.accel))
            .await?;
    }
    Ok(())
}
