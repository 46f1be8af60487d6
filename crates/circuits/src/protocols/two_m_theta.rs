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
//! then [`shift`] left if it is positive, else right. With [`fine`](TwoMThetaParams::fine) set
//! (the experiment sets it; the default is off, see the field) its first push is read with the
//! finer, active θ of [`bracket`](mod@crate::bracket) (see "The first push, read actively"
//! below); every push after it is read from the ring, as Figure 12's loop.
//!
//! # What θ is, and its resolution
//!
//! θ is the bearing of the contact on the bumper ring ([`measure_theta`]): the direction of the
//! face's inward normal seen from the robot's heading, positive when it lies to the robot's left
//! (counter-clockwise). The robot pushes with its heading *held* (prim-push leaves the rotation
//! axis stopped, and a shift turns by +90° and back by −90° on the same encoder, so it comes back
//! to the same heading up to encoder noise): the heading is the fixed line of pushing, and θ(t) −
//! θ₀ is how far the object has turned since the start, as Figure 4 draws it. A disc touches a
//! flat face at one point, on the ray of the face normal; TOMMY's front pair (±15°) stays closed
//! only while that ray is within atan(0.052) ≈ 2.98° of the heading, so on a 12-switch ring θ
//! reads 0 until the face has turned by about 3°, then jumps to ±15° (one front switch alone).
//! **The servo's resolution is therefore ~3° of object rotation**; `approx=?` is
//! [`TwoMThetaParams::tolerance`] (5°: anything below half the 15° jump).
//!
//! # The sign convention, and why it straightens the object
//!
//! Push along +x with the robots' headings. If the object turns counter-clockwise, its face
//! normal turns counter-clockwise with it: to the robots' left, θ(t) − θ₀ > 0. Two pushers that
//! are both in contact and both pushing fix the object's rotation by their speeds (MECHANICS.md
//! §4), so a steady turn means that one of them has reached its force limit (prim-push's
//! `'torque`) and the other is winning: the object turns counter-clockwise about the stalled
//! pusher when the pushing force lies to the *right* of the centre of friction, i.e. the centre
//! of friction has moved left of what the pair can hold. The cure is the two-finger strategy's
//! ("if τ < 0 move the fingers to the right; else, move the fingers to the left"): both robots
//! move **left**, towards the centre of friction, so the positive sign means translate-left, as
//! Figure 12 says; clockwise (negative) means translate-right. Both robots see the same sign,
//! because the face turns the same for both, so they shift the same way without talking.
//!
//! Because the heading is held, a shift does not make θ read θ₀ again: the robot comes back
//! to the face with its original heading, and while the object is still turned by more than
//! ~3° the same departure is still there. Read literally, "push until θ(t) ≠ θ₀" would then end
//! every push at its first tick and the robots would walk off the face. So the departure that
//! caused the last shift is *carried* into the pushes after it and does not end them (unless a
//! push has gone [`grace`](TwoMThetaParams::grace) mm, by default never): only a *fresh*
//! departure does, one after θ has read θ₀ again for [`rearm`](TwoMThetaParams::rearm) mm of
//! pushing. The carried sign is the robot's memory of its last shift, not a fresh reading when
//! the push begins: a robot pressing back onto a face turned just past the ~3° threshold closes
//! both front switches for a moment (the ring gives a little), reads θ₀ for ~0.2 s, and with
//! the start reading as the reference it took the next +15° for a fresh departure and stepped a
//! second time, alone, while its partner turned the box away (seed 4 of the experiment; the
//! `rearm` distance is what tells that flicker from a real return).
//!
//! The sequence is therefore: the object turns by ~3°, both robots step toward the centre of
//! friction, the pair now straddles it (both forces within the limit) and the object stops
//! turning, at the heading it had reached; if a later push turns it back through θ₀ and ~3°
//! beyond, the robots step the other way. The object's line of travel is the held headings',
//! +x, and its heading is held where the reaction left it: the ~3° resolution plus what it
//! turned while the robots reacted, plus what it creeps afterwards. The creep is the robots'
//! unequal progress (their encoders' scale errors, 0.3 % each), either way, and the ring cannot
//! see it, since it reads +15° from ~3° to ~28°. That is why the first push is read actively
//! (see below): a lower held angle leaves room for the creep.
//!
//! # What the physics allows: which offsets can be held at all
//!
//! Two pushers `d` apart, each limited to `F`, on an object of floor friction `f = μ m g`, hold
//! it straight only while its centre of friction lies within `w = d (F/f − ½)` of their
//! midpoint (moment balance of two forces on one face). In the experiment (d = 600 mm,
//! F = 70 N, f = 98 N) w ≈ 129 mm; effectively ~122 mm (SPR starts to fail there). The midpoint
//! can go as far as the contacts can along the 1200 mm face, |midpoint| < 600 − 300 mm (less a
//! margin for the contact to stay clear of the corner), so every offset up to |cof| ≈ 400 mm
//! (a third of the face) can be held straight, the whole ±20 % (±240 mm) among them. Turning a
//! box *back* needs more: the pair's window must lie wholly past the centre of friction,
//! midpoint beyond cof + w, which the face allows only for |cof| ≲ 300 − 129 ≈ 170 mm. So for
//! larger offsets a turn, once made, can only be stopped, not undone: the protocol has to stop
//! it at the first step, near the 3° threshold.
//!
//! # The first push, read actively
//!
//! The ring's ~3° is what the ring loop's failures come from. When the centre of friction lies
//! beyond the pair's window the box turns as soon as it moves, fast (one robot is stalled at its
//! force limit and the other turns the box about it), and the two robots see the ring open at
//! slightly different angles (their headings differ by their start jitter), so the first to step
//! leaves the other turning the box alone. With the ring alone the box is held a little past the
//! ring's ~3° after the first step, and its creep afterwards (either way, the robots' encoder
//! scale errors) can take it past 5°. For the larger offsets that creep cannot be undone (see
//! above: the pair's window cannot be moved past the centre of friction), only a lower held
//! angle helps.
//!
//! So, read with align as the report's orientation sensor ("the relative orientation sensor is
//! implemented by using the circuit (align)"), actively: [`bracket_window`] sweeps the front
//! pair's window edge to edge and takes its middle, the face normal to about 0.1° (tests/
//! bracket.rs measures it against the world's truth). Each robot first squares its heading to
//! that normal (so the line of pushing is the normal, and the ring's window is centred on it for
//! both robots alike); then its first push is short,
//! [`probe_push`](TwoMThetaParams::probe_push) (15 mm, in which the box turns by at most 15/600
//! rad ≈ 1.4°), it waits [`probe_wait`](TwoMThetaParams::probe_wait) (1 s: its partner's push
//! has ended or stalled too, and the box is at rest), and reads θ again by [`bracket_theta`]. A
//! change beyond [`fine_tolerance`](TwoMThetaParams::fine_tolerance) (0.5°) is the departure,
//! and the robot shifts by its sign; both read the same box at rest, so both shift, at ~1.4°
//! instead of ~4°. Then Figure 12's loop on the ring, unchanged. That is
//! [`probes`](TwoMThetaParams::probes) = 1.
//!
//! tests/two_m_theta.rs measures 2Mθ against SPR on 80 seeds (`scripts/experiments` writes the
//! current figures to EXPERIMENTS.md); past figures and what was tried are in
//! docs/notes/circuits-history.md.
//!
//! # Limits of the ring loop
//!
//! If one step does not bring the centre of friction inside the pair's window, the object keeps
//! turning and, with the default infinite grace, the push never ends (the box turns away). A
//! finite grace makes the robots step again on a persisting departure, but a box held straight
//! at 4° is a persisting departure too, so the robots hunt across the window. The robots also
//! read the departure at slightly different object angles (their held headings differ by up to
//! 2° from their start jitter), so sometimes only one of them steps, and the other, pushing
//! alone, turns the box on. What remains after the active first push is that hunting, when a
//! run's offset puts the pair near the edge of its window after the first step.
//!
//! # translate-left/right on a synchro drive
//!
//! TOMMY translates only along its heading, so a sideways step along the face is [`shift`]:
//! back off by [`back_off`](TwoMThetaParams::back_off) (so the step does not drag along the face),
//! rotate 90° toward the side, translate [`step`](TwoMThetaParams::step), rotate back by 90°,
//! then [`approach`] (forward until a switch closes, then press by the bumper travel). It does
//! *not* re-align: aligning would turn the robot's heading onto the turned face and throw away the
//! reference that θ₀ was measured against (that is SPR, which has no reference).
//!
//! The step: one step moves the pair's midpoint by [`step`](TwoMThetaParams::step), so a step
//! below `2w` cannot jump over the window, and one step stops the turn for every offset from
//! the window's edge (`w`) to `w + step`. For the experiment's ±20 % (offsets beyond the window
//! run from ~122 mm to 240 mm) one step does it if it is at least 240 − 122 = 118 mm and at most
//! 2 × 122 = 244 mm; the default 150 mm lies in between (32 mm spare at 240 mm). The robots know
//! none of these numbers, so it is a parameter.
//!
//! # Impediments
//!
//! When one robot is away shifting, the other cannot translate the object alone (at the
//! experiment's force limit); its push stalls, which is an impediment, and the protocol pushes
//! again (the object is quasi-static and the partner will be back). A lone off-centre pusher can
//! still *turn* the object with less than f, so the object may turn a little while one robot is
//! away; nothing in the protocol prevents that.
//!
//! The two can also stall each other. A push ramps its speed up, and of two velocity servos
//! pushing one object the one whose ramp is ahead carries all of it; if that is more than its
//! limit it stalls before the other's ramp catches up, and pushing again at once puts the other
//! ahead in its turn. So after a stall a robot waits a random time below
//! [`stall_backoff`](TwoMThetaParams::stall_backoff) (drawn from its own
//! [`seed`](TwoMThetaParams::seed)) before it pushes again, as Ethernet settles contention
//! without communication: sooner or later the two pushes start close enough together.
//!
//! [`measure_theta`]: crate::contact::measure_theta
//! [`bracket_window`]: crate::bracket::bracket_window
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
    /// `f32::INFINITY`: only a fresh departure ends a push (see the module docs for why, and for
    /// what finite values did in the experiment).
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
    /// pushes again (`0`: at once). See "Impediments" in the module docs.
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
