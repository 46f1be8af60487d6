//! The communicating variant of Protocol 2Mθ (section 5.1, footnote 2): "an alternative to
//! using task dynamics is to use explicit communication. The robots could exchange the sensed
//! torque at their points of contact to determine the best contact point on the face of the
//! object" ([DJR93, DJR94a]).
//!
//! # What is exchanged
//!
//! The bus has no torque sensor, so each robot exchanges what it *can* sense about its point of
//! contact: how far that point has advanced, its odometry projected on the line of pushing held
//! since the start. Two points of one rigid face `d` apart advance by amounts that differ by
//! `d · sin(turn)` when the face turns, so the pair of readings tells which way the object is
//! turning, as the change of θ does in 2Mθ, at the odometry's resolution instead of the bumper
//! ring's; the cure is [`two_m_theta`](mod@super::two_m_theta)'s: both step toward the lagging
//! robot.
//!
//! # The program
//!
//! Each robot: push along the held heading ([`prim_push`]), and every
//! [`period`](TwoMCommunicatingParams::period) ticks send a [`Reading`] (pushing or stepping,
//! how many steps it has begun, its advance); read the partner's. While both are pushing,
//! `turn = right's advance − left's advance` (positive: the object turns counter-clockwise); its
//! value when both were first pushing after the last step is the reference, and when it has
//! moved from the reference by more than [`threshold`](TwoMCommunicatingParams::threshold) mm
//! for [`settle`](TwoMCommunicatingParams::settle) readings in a row the push ends and the robot
//! [`shift`]s: left if the turn is counter-clockwise, right if clockwise (2Mθ's rule). A push
//! that stalls at the force limit and is made again keeps its reference: the stall is the
//! lagging robot at its limit, the very thing being watched.
//!
//! A robot that hears that its partner has begun a step it has not made itself makes the same
//! step, so the pair keeps together.
//!
//! The link costs [`MESSAGE_BITS`] per message at 100 Hz / `period` while pushing, plus one per
//! step; each robot must know whether it is the left or the right one ([`Shift`] as a place).
//! What the readings tell and why, what else it costs that 2Mθ does not, and why a step is
//! followed: docs/notes/two-m-communicating.md.
//!
//! [`prim_push`]: crate::prim_push::prim_push
//! [`MESSAGE_BITS`]: crate::link::MESSAGE_BITS

use core::convert::Infallible;

use mobot_core::bus::{Bus, Pose};
use mobot_core::{MotionError, MotionStatus, Outcome, Robot};

use crate::align::approach;
use crate::contact::measure_theta;
use crate::link::{Link, Message};
use crate::prim_push::prim_push;
use crate::protocols::two_m_theta::{Shift, TwoMThetaParams, shift};

/// The settings of the communicating variant.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoMCommunicatingParams {
    /// The push, the shift and the approach: 2Mθ's (its θ tolerance and grace are not used).
    pub base: TwoMThetaParams,
    /// Send a reading every this many control ticks while pushing.
    pub period: u32,
    /// How far the difference of the two advances must move from its reference before the
    /// pair reacts, mm.
    pub threshold: f32,
    /// How many consecutive readings beyond the threshold end the push.
    pub settle: u32,
}

impl Default for TwoMCommunicatingParams {
    /// 2Mθ's defaults; a reading every 5 ticks (20 Hz at 100 Hz); 15 mm (1.4° over 600 mm,
    /// above the two robots' relative odometry drift over a few metres); 3 readings.
    fn default() -> Self {
        TwoMCommunicatingParams {
            base: TwoMThetaParams::default(),
            period: 5,
            threshold: 15.0,
            settle: 3,
        }
    }
}

/// What a robot is doing, as it tells its partner.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum State {
    /// Pushing: its advance can be compared.
    Pushing,
    /// Away, stepping along the face to this side.
    Shifting(Shift),
}

/// What one robot tells the other.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Reading {
    /// What it is doing.
    pub state: State,
    /// How many steps it has begun so far (wrapping): a partner that has begun fewer follows
    /// the step.
    pub shifts: u8,
    /// How far its point of contact has advanced along its held line of pushing since the
    /// start, mm.
    pub advance: i16,
}

impl Reading {
    /// The reading as a message: the state (0 pushing, 1 shifting left, 2 shifting right), the
    /// step count, the advance (little-endian).
    pub fn encode(self) -> Message {
        let state = match self.state {
            State::Pushing => 0,
            State::Shifting(Shift::Left) => 1,
            State::Shifting(Shift::Right) => 2,
        };
        let [lo, hi] = self.advance.to_le_bytes();
        [state, self.shifts, lo, hi]
    }

    /// A message as a reading; `None` for a state byte that means nothing.
    pub fn decode(m: &Message) -> Option<Reading> {
        let state = match m[0] {
            0 => State::Pushing,
            1 => State::Shifting(Shift::Left),
            2 => State::Shifting(Shift::Right),
            _ => return None,
        };
        Some(Reading {
            state,
            shifts: m[1],
            advance: i16::from_le_bytes([m[2], m[3]]),
        })
    }
}

/// The line of pushing held since the start, and how far along it the robot is.
#[derive(Clone, Copy, Debug)]
struct Line {
    origin: Pose,
    cos: f32,
    sin: f32,
}

impl Line {
    fn new(origin: Pose) -> Line {
        let h = origin.heading.0.to_radians();
        Line {
            origin,
            cos: libm::cosf(h),
            sin: libm::sinf(h),
        }
    }

    /// The advance of `here` along the line, mm, saturated to an `i16`.
    fn advance(&self, here: Pose) -> i16 {
        let a = (here.x.0 - self.origin.x.0) * self.cos + (here.y.0 - self.origin.y.0) * self.sin;
        libm::roundf(a).clamp(i16::MIN as f32, i16::MAX as f32) as i16
    }
}

/// The push's `'until` state, kept across pushes that stall and restart (a stall is the
/// pusher at its force limit, the very situation being watched): the partner's last reading, the
/// reference turn, the run of readings beyond the threshold, the steps begun.
struct Comparison {
    place: Shift,
    threshold: f32,
    settle: u32,
    partner: Option<Reading>,
    reference: Option<i32>,
    run: u32,
    shifts: u8,
    follow: Option<Shift>,
}

impl Comparison {
    fn new(place: Shift, p: &TwoMCommunicatingParams) -> Self {
        Comparison {
            place,
            threshold: p.threshold,
            settle: p.settle.max(1),
            partner: None,
            reference: None,
            run: 0,
            shifts: 0,
            follow: None,
        }
    }

    /// Takes in a reading of the partner's. A step the partner has begun and this robot has
    /// not is one to follow.
    fn hear(&mut self, q: Reading) {
        if let State::Shifting(side) = q.state {
            if (q.shifts.wrapping_sub(self.shifts) as i8) > 0 {
                self.follow = Some(side);
            }
        }
        self.partner = Some(q);
    }

    /// This robot begins a step: a new reference once both push again.
    fn stepped(&mut self) {
        self.shifts = self.shifts.wrapping_add(1);
        self.follow = None;
        self.reference = None;
        self.run = 0;
    }

    /// With a fresh pair of readings: `Some(side)` to end the push and shift to `side`.
    fn check(&mut self, mine: i16) -> Option<Shift> {
        if let Some(side) = self.follow {
            return Some(side);
        }
        let Some(partner) = self.partner.filter(|q| q.state == State::Pushing) else {
            // The partner is away: nothing to compare, and its return starts a new reference.
            self.reference = None;
            self.run = 0;
            return None;
        };
        // Counter-clockwise is positive: the right-hand point of the face advances more.
        let turn = match self.place {
            Shift::Left => i32::from(partner.advance) - i32::from(mine),
            Shift::Right => i32::from(mine) - i32::from(partner.advance),
        };
        let change = turn - *self.reference.get_or_insert(turn);
        if (change.unsigned_abs() as f32) <= self.threshold {
            self.run = 0;
            return None;
        }
        self.run += 1;
        (self.run >= self.settle).then_some(if change > 0 {
            Shift::Left
        } else {
            Shift::Right
        })
    }
}

/// The communicating 2M protocol, for ever, on the robot that stands at `place` of the pair
/// (facing the face). `on_shift` is told of every step (pass `|_| {}`). Returns only on a bus
/// or argument error.
pub async fn two_m_communicating<B: Bus, L: Link>(
    r: &Robot<B>,
    link: &mut L,
    place: Shift,
    p: &TwoMCommunicatingParams,
    mut on_shift: impl FnMut(Shift),
) -> Result<Infallible, MotionError<B::Error>> {
    if measure_theta(r)?.is_none() {
        approach(r, &p.base.approach).await?;
    }
    let line = Line::new(r.odometry()?);
    let period = p.period.max(1);
    let mut compare = Comparison::new(place, p);
    let mut ticks = 0u32;
    loop {
        let mut fault = None;
        let pushed = prim_push(r, &p.base.push, |_: &MotionStatus| {
            let mine = match r.odometry() {
                Ok(pose) => line.advance(pose),
                Err(e) => {
                    fault = Some(e);
                    return Some(None);
                }
            };
            if ticks % period == 0 {
                link.send(
                    &Reading {
                        state: State::Pushing,
                        shifts: compare.shifts,
                        advance: mine,
                    }
                    .encode(),
                );
            }
            ticks = ticks.wrapping_add(1);
            let mut fresh = false;
            while let Some(m) = link.receive() {
                if let Some(q) = Reading::decode(&m) {
                    compare.hear(q);
                    fresh = true;
                }
            }
            if fresh {
                compare.check(mine).map(Some)
            } else {
                None
            }
        })
        .await?;
        if let Some(e) = fault {
            return Err(MotionError::Bus(e));
        }
        let side = match pushed {
            Outcome::Until(Some(side)) => side,
            // Stalled at the force limit (the partner is away, or the pair is not enough yet):
            // push again, still comparing against the same reference.
            _ => continue,
        };
        on_shift(side);
        compare.stepped();
        let here = line.advance(r.odometry()?);
        link.send(
            &Reading {
                state: State::Shifting(side),
                shifts: compare.shifts,
                advance: here,
            }
            .encode(),
        );
        shift(r, &p.base, side).await?;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pushing(advance: i16) -> Reading {
        Reading {
            state: State::Pushing,
            shifts: 0,
            advance,
        }
    }

    #[test]
    fn a_reading_survives_its_message() {
        for r in [
            pushing(-1234),
            Reading {
                state: State::Shifting(Shift::Right),
                shifts: 255,
                advance: i16::MAX,
            },
        ] {
            assert_eq!(Reading::decode(&r.encode()), Some(r));
        }
        assert_eq!(Reading::decode(&[7, 0, 0, 0]), None);
    }

    #[test]
    fn the_pair_steps_toward_the_lagging_robot() {
        let p = TwoMCommunicatingParams {
            settle: 1,
            ..TwoMCommunicatingParams::default()
        };
        // The left robot lags by 20 mm more than at the reference: counter-clockwise, go left.
        let mut left = Comparison::new(Shift::Left, &p);
        left.hear(pushing(100));
        assert_eq!(left.check(100), None, "the reference");
        left.hear(pushing(130));
        assert_eq!(left.check(110), Some(Shift::Left));
        // The same scene read by the right robot.
        let mut right = Comparison::new(Shift::Right, &p);
        right.hear(pushing(100));
        assert_eq!(right.check(100), None);
        right.hear(pushing(110));
        assert_eq!(right.check(130), Some(Shift::Left));
        // A partner away is not compared, and its return takes a new reference.
        right.stepped();
        right.hear(Reading {
            state: State::Shifting(Shift::Left),
            shifts: 1,
            advance: 0,
        });
        assert_eq!(right.check(500), None, "both stepped: nothing to follow");
        right.hear(pushing(0));
        assert_eq!(right.check(500), None);
        assert_eq!(right.check(480), Some(Shift::Right));
    }

    #[test]
    fn a_robot_follows_a_step_it_has_not_made() {
        let p = TwoMCommunicatingParams::default();
        let mut c = Comparison::new(Shift::Left, &p);
        c.hear(pushing(0));
        assert_eq!(c.check(0), None);
        c.hear(Reading {
            state: State::Shifting(Shift::Right),
            shifts: 1,
            advance: 0,
        });
        assert_eq!(c.check(0), Some(Shift::Right));
        c.stepped();
        assert_eq!(c.check(0), None, "followed once");
    }
}
