//! Protocol ASYNC-ONLINE (section 5.2): reorienting a large object by any number of robots,
//! "on-line, does not rely on *a priori* geometric models, is SPMD, asynchronous, and requires no
//! communication between the agents". Each robot runs, for ever:
//!
//! > 1. (**push-track**) until contact break or impediment
//! > 2. if contact break then (**spin**)
//! > 3. if impediment then (**graze**)
//! >
//! > [...] When (II) occurs [graze missed the face altogether], the robot executes (**spin**).
//!
//! [`async_online`] is that loop, one `.await` after another; it sees only its own robot.
//!
//! - **One sense of rotation.** Every robot slides the same way along whatever face it is on
//!   ([`PushTrackParams::slide`], left by default), so each imparts torque of the same sign and
//!   the object turns clockwise. On the first half of a long face the push turns it the wrong
//!   way, so the push-track carries section 5.2.1's "independent sensor": it also ends when the
//!   contact's bearing comes within [`cone`](AsyncOnlineParams::cone) of the heading, and the
//!   robot grazes on toward the middle of the face.
//! - **Tracking the face.** When the bumpers read the heading
//!   [`retrack`](AsyncOnlineParams::retrack) (20°) further off the normal than the pushing angle,
//!   the robot turns back to the pushing angle and pushes on ("the robots try to maintain the
//!   push-tracking state"); `retrack = 0` is the report's held heading.
//! - **Where a spin lands.** The spin turns back to at most
//!   [`clear_angle`](AsyncOnlineParams::clear_angle) off the old normal (from
//!   [`Pushed::off_normal`]) before it clears the corner, so it lands along the next face, not on
//!   its corner. A spin that finds no face is followed by a search: by sonar
//!   ([`seek`](crate::seek::seek)), or by touch toward where the robot last pushed
//!   ([`seek_toward`]) on a robot without sonar.
//! - **When the object comes back.** A recontact less than
//!   [`regraze_along`](AsyncOnlineParams::regraze_along) along the face is not the end of a
//!   graze: it grazes again, at most [`regraze`](AsyncOnlineParams::regraze) times (two robots
//!   pushing against each other from opposite faces otherwise alternate for good).
//! - **Speeds.** The defaults are quicker than the circuits' own (push 120 mm/s, turns 45°/s, no
//!   centring sweep in align), because a couch takes many minutes to turn three times.
//!
//! Why each of these, with the mechanics behind them: docs/notes/async-online.md.
//! tests/async_online.rs, tests/async_online_family.rs and tests/portability.rs measure it
//! (EXPERIMENTS.md says what each asserts).
//!
//! # Stopping
//!
//! The protocol never ends by itself: [`async_online`] returns only on a bus or argument error.
//! To stop a robot, race the program against a condition or a sleep
//! ([`race`](mobot_core::tasks::race)): the dropped motion stops its axes. The robots do not
//! depend on each other, so the others carry on.

use core::cell::Cell;
use core::convert::Infallible;

use mobot_core::bus::Bus;
use mobot_core::{MotionError, MotionStatus, Outcome, Robot};

use crate::align::{AlignParams, Aligned, align};
use crate::contact::BumperLayout;
use crate::graze::{self, GrazeParams, Grazed, graze};
use crate::prim_push::{PushParams, prim_push};
use crate::push_track::{PushTrackParams, Tracked, pushing_angle, turn_to_push};
use crate::rng::Rng;
use crate::seek::SeekParams;
use crate::spin::{SpinParams, spin};
use crate::touch_search::{LastContact, seek_toward};

/// The settings of ASYNC-ONLINE.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AsyncOnlineParams {
    /// The push-track (its `slide` is the sense of rotation: left turns the object clockwise).
    pub track: PushTrackParams,
    /// The friction-cone sensor: a push-track also ends when the contact's bearing has come
    /// within this many degrees of the heading (the face has turned the wrong way until the
    /// push lies nearly inside the friction cone), and the robot grazes on as after an
    /// impediment. `0` turns the sensor off (the report's three-line loop).
    pub cone: f32,
    /// Ticks the bearing must stay inside `cone` before the sensor fires.
    pub cone_ticks: u32,
    /// The spin after a contact break. Its `turn` is replaced by a right angle plus the
    /// heading's angle off the face normal as the bumpers last read it, at most
    /// [`clear_angle`](AsyncOnlineParams::clear_angle) (the robot first turns back to that), since
    /// the object has usually turned under the held heading since the push began.
    pub spin: SpinParams,
    /// The graze after an impediment.
    pub graze: GrazeParams,
    /// A graze whose recontact took the robot less than this far along the face, mm, is
    /// repeated: the object came back to the robot (see [`regraze`](AsyncOnlineParams::regraze)).
    pub regraze_along: f32,
    /// At most this many repeats of one graze (`0`: the report's single graze).
    pub regraze: u32,
    /// The largest angle off the old face's normal at which a spin clears the corner, degrees.
    pub clear_angle: f32,
    /// When a spin finds nothing: search by sonar ([`seek`](crate::seek::seek), which turns to
    /// the nearest extended surface and approaches it; without sonar by touch, [`seek_toward`]),
    /// at most this many times before trying the spin's search again.
    pub seek: u32,
    /// How long the search stands still at each stop so that every sonar unit has pinged, s.
    pub seek_wait: f32,
    /// The longest approach toward a sonar echo, mm.
    pub seek_reach: f32,
    /// The search chooses among the echoes within this many mm of the nearest.
    pub seek_spread: f32,
    /// Stops of the search's scan, each turned 1/`seek_scans` of the units' spacing (1: the
    /// ring's own bearings only); see [`SeekParams::scans`].
    pub seek_scans: u32,
    /// Full width of one sonar beam, degrees; see [`SeekParams::beam`].
    pub seek_beam: f32,
    /// The least lateral extent of a sonar surface taken for the object, mm (above a robot's
    /// diameter, so that a robot standing still is not); see [`SeekParams::extent`].
    pub seek_extent: f32,
    /// The largest range step between adjacent bearings of one sonar surface, mm; see
    /// [`SeekParams::join`].
    pub seek_join: f32,
    /// How much nearer than the sonar surface either side of it something narrow must echo to
    /// be taken for a robot standing in front of it, mm; see [`SeekParams::bump`].
    pub seek_bump: f32,
    /// Track the face: when the bumpers read the heading this many degrees further off the face
    /// normal than the push-track angle (the object has turned under the held heading), the
    /// push pauses, the robot turns back to the push-track angle in place, and pushes on
    /// (section 5.2: "the robots try to maintain the push-tracking state"). `0` holds the
    /// heading for the whole push (the report's push-track).
    pub retrack: f32,
    /// Seed of the robot's own random choices (align's reacquire); give each robot its own.
    pub seed: u64,
}

impl AsyncOnlineParams {
    /// The sonar search these settings describe (its turns twice the spin's align speed, its
    /// approach the spin's align).
    pub fn search(&self) -> SeekParams {
        SeekParams {
            wait: self.seek_wait,
            scans: self.seek_scans,
            beam: self.seek_beam,
            extent: self.seek_extent,
            join: self.seek_join,
            bump: self.seek_bump,
            spread: self.seek_spread,
            reach: self.seek_reach,
            rotate_vel: self.spin.align.rotate_vel * 2.0,
            align: self.spin.align,
            ..SeekParams::default()
        }
    }
}

impl Default for AsyncOnlineParams {
    fn default() -> Self {
        // Quicker than the circuits' defaults: no centring sweep in align (the push-track
        // angle need not be exact), faster turns and moves.
        let align = AlignParams {
            approach_vel: 120.0,
            rotate_vel: 45.0,
            centre: false,
            ..AlignParams::default()
        };
        AsyncOnlineParams {
            track: PushTrackParams {
                push: PushParams {
                    vel: 120.0,
                    ..PushParams::default()
                },
                align,
                ..PushTrackParams::default()
            },
            cone: 20.0,
            cone_ticks: 5,
            spin: SpinParams {
                clear: 400.0,
                retries: 2,
                align: AlignParams {
                    reach: 450.0,
                    ..align
                },
                ..SpinParams::default()
            },
            // A shorter graze than the circuit's default: no parallel leg, 246 mm along the face
            // instead of 633 (the couch's short face is 760 mm). At this standoff the sonar is
            // inside its minimum range, so the distance limit detects the end.
            graze: GrazeParams {
                back_off: 150.0,
                skim: 0.0,
                angle: 30.0,
                vel: 150.0,
                rotate_vel: 90.0,
                ..GrazeParams::default()
            },
            // Half of the 246 mm one graze moves along a face that stays put.
            regraze_along: 120.0,
            regraze: 3,
            clear_angle: 40.0,
            seek: 3,
            seek_wait: 0.6,
            seek_reach: 2500.0,
            seek_spread: 1000.0,
            seek_scans: 3,
            seek_beam: 25.0,
            seek_extent: 400.0,
            seek_join: 500.0,
            seek_bump: 150.0,
            retrack: 20.0,
            seed: 0,
        }
    }
}

/// What a robot just did, for logs and experiments.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AsyncStep {
    /// A push-track ended so.
    Tracked(Tracked),
    /// A push-track was ended by the friction-cone sensor.
    InsideCone,
    /// A push-track found no face to push: its align could not square up to what it touched
    /// (another robot: a disc never closes both front switches; or a corner) or found nothing
    /// within reach. It ends as a contact break, and the robot spins.
    Unaligned,
    /// A spin ended; whether it reacquired contact.
    Spun(bool),
    /// A graze ended so.
    Grazed(Grazed),
    /// A sonar search ended; whether it found the object.
    Sought(bool),
}

/// Protocol ASYNC-ONLINE on one robot, for ever (the program a scenario registers as
/// `"async-online"`). Returns only on a bus or argument error.
pub async fn async_online<B: Bus>(
    r: &Robot<B>,
    p: &AsyncOnlineParams,
) -> Result<Infallible, MotionError<B::Error>> {
    async_online_observed(r, p, |_| {}).await
}

/// [`async_online`], telling `on_step` of every push-track, spin and graze.
pub async fn async_online_observed<B: Bus>(
    r: &Robot<B>,
    p: &AsyncOnlineParams,
    mut on_step: impl FnMut(AsyncStep),
) -> Result<Infallible, MotionError<B::Error>> {
    let mut rng = Rng::new(p.seed);
    // Where the robot last pushed the object (a robot without sonar searches there).
    let mut last = None;
    loop {
        // 1. (push-track) until contact break or impediment
        let pushed = push_track_sensing(r, p, &mut rng).await?;
        if pushed.aligned {
            last = Some(LastContact::new(
                r.odometry()?,
                pushed.off_normal,
                p.track.slide,
            ));
        }
        on_step(match pushed.ended {
            _ if !pushed.aligned => AsyncStep::Unaligned,
            Some(tracked) => AsyncStep::Tracked(tracked),
            None => AsyncStep::InsideCone,
        });
        match pushed.ended {
            // 2. if contact break then (spin)
            Some(Tracked::ContactBreak) => {
                spin_round(r, p, pushed.off_normal, &mut last, &mut rng, &mut on_step).await?
            }
            // 3. if impediment then (graze); when it misses the face altogether, (spin)
            _ => {
                let grazed = graze_along(r, p, pushed.off_normal, &mut on_step).await?;
                if grazed == Grazed::PassedEnd {
                    // The graze ends running along the face, converging at its angle.
                    let off = 90.0 - p.graze.angle;
                    spin_round(r, p, off, &mut last, &mut rng, &mut on_step).await?;
                }
            }
        }
    }
}

/// `(graze)` from a heading `off_normal` degrees off the face normal, again (at most
/// [`regraze`](AsyncOnlineParams::regraze) times) while a recontact has not taken the robot
/// [`regraze_along`](AsyncOnlineParams::regraze_along) along the face: the object came back to
/// the robot while it backed off and turned (another robot pushed it there), so the contact is
/// the one the push was impeded at, not one with a longer lever arm
/// (docs/notes/async-online.md, "When the object comes back").
async fn graze_along<B: Bus>(
    r: &Robot<B>,
    p: &AsyncOnlineParams,
    off_normal: f32,
    on_step: &mut impl FnMut(AsyncStep),
) -> Result<Grazed, MotionError<B::Error>> {
    let side = p.track.slide.sign();
    let layout = BumperLayout::of_robot(r);
    let mut from_normal = off_normal;
    let mut attempt = 0;
    loop {
        let start = r.odometry()?;
        let grazed = graze(r, p.track.slide, from_normal, &p.graze).await?;
        on_step(AsyncStep::Grazed(grazed));
        if grazed == Grazed::PassedEnd || attempt >= p.regraze {
            return Ok(grazed);
        }
        // How far the robot went along the face toward the slide side (odometry: the
        // tangent is the normal turned a right angle toward that side).
        let end = r.odometry()?;
        let tangent = (start.heading.0 + side * (90.0 - from_normal)).to_radians();
        let along = (end.x.0 - start.x.0) * libm::cosf(tangent)
            + (end.y.0 - start.y.0) * libm::sinf(tangent);
        if along >= p.regraze_along {
            return Ok(grazed);
        }
        // Graze again from this contact, at the angle the bumpers read (else converging's).
        from_normal = graze::off_normal(&layout, r.read_bumpers()?, p.track.slide)
            .unwrap_or(90.0 - p.graze.angle)
            .clamp(0.0, 90.0);
        attempt += 1;
    }
}

/// `(spin)` round the end of the face, from a heading `off_normal` degrees off its normal toward
/// the slide side, then [`seek_toward`] until the object is found again
/// (docs/notes/async-online.md, "Where a spin lands").
async fn spin_round<B: Bus>(
    r: &Robot<B>,
    p: &AsyncOnlineParams,
    off_normal: f32,
    last: &mut Option<LastContact>,
    rng: &mut Rng,
    on_step: &mut impl FnMut(AsyncStep),
) -> Result<(), MotionError<B::Error>> {
    // Go round the corner at no more than `clear_angle` off the old face's normal (a heading
    // the object has turned far off the normal would clear the corner sideways, along the old
    // face, and come back to the corner), then turn square to the next face.
    let clear_off = off_normal.min(p.clear_angle);
    let side = p.track.slide.sign();
    if off_normal > clear_off {
        r.tolerate_impediments(
            r.rotate()
                .by(-side * (off_normal - clear_off))
                .vel(p.spin.align.rotate_vel * 2.0),
        )
        .await?;
    }
    let around = SpinParams {
        turn: 90.0 + clear_off,
        ..p.spin
    };
    let mut found = spin(r, p.track.slide, &around).await?;
    on_step(AsyncStep::Spun(found));
    // Lost (the object moved off while the robot went round): find it again by sonar.
    for _ in 0..p.seek {
        if found {
            break;
        }
        found = seek_toward(r, &p.search(), last.as_ref(), rng).await?;
        on_step(AsyncStep::Sought(found));
    }
    if found {
        *last = Some(LastContact::ahead(r.odometry()?));
    }
    Ok(())
}

/// Why the sensing push's predicate stopped it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Ended {
    /// Every switch open for `break_ticks`.
    Break,
    /// The contact's bearing inside the friction-cone sensor's angle.
    InsideCone,
    /// The heading `retrack` further off the face normal than the pushing angle.
    Turned,
}

/// How a sensing push-track ended.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pushed {
    /// `Some` as [`push_track`](crate::push_track::push_track) ends; `None` when the
    /// friction-cone sensor ended it.
    pub ended: Option<Tracked>,
    /// The heading's angle off the face normal toward the slide side when the push ended, from
    /// the last bumper reading on the face (at least the push-track's angle), degrees.
    pub off_normal: f32,
    /// Whether align squared the robot up to a face (`false`: it ended as a contact break
    /// before pushing).
    pub aligned: bool,
}

/// `(push-track)` (= `(align)` ; `(prim-push)` at an angle to the face, as
/// [`push_track`](crate::push_track::push_track)) with section 5.2.1's independent sensor: the
/// push also ends when the contact's bearing comes within
/// [`cone`](AsyncOnlineParams::cone) of the heading; and tracking the face: when the object has
/// turned the heading [`retrack`](AsyncOnlineParams::retrack) past the pushing angle, the robot
/// turns back to it in place and the same push goes on.
pub async fn push_track_sensing<B: Bus>(
    r: &Robot<B>,
    p: &AsyncOnlineParams,
    rng: &mut Rng,
) -> Result<Pushed, MotionError<B::Error>> {
    let t = &p.track;
    let not_found = Pushed {
        ended: Some(Tracked::ContactBreak),
        off_normal: t.angle,
        aligned: false,
    };
    // (align): face the face, square.
    if align(r, &t.align, rng).await? == Aligned::Failed {
        return Ok(not_found);
    }
    let side = t.slide.sign();
    // Turn to the pushing angle (on a blade: back off ; rotate ; approach, section 7).
    if !turn_to_push(r, t).await? {
        return Ok(not_found);
    }
    // (prim-push), heading held, until contact break (every switch open for `break_ticks`) or
    // the push has come inside the cone; when the object has turned `retrack` under the held
    // heading, turn back to the pushing angle and push on. The face lies on the side away from
    // the slide: its normal's bearing is −side·off_normal. Bearings beyond 80° are the contact
    // rolling round the corner at the end, not the face.
    let layout = BumperLayout::of_robot(r);
    let angle = pushing_angle(&layout, t);
    let (mut open_for, mut inside_for) = (0, 0);
    let (turned_for, off_normal) = (Cell::new(0), Cell::new(angle));
    let ticks = p.cone_ticks.max(1);
    let mut watch = |s: &MotionStatus| {
        open_for = if s.bumpers.is_empty() {
            open_for + 1
        } else {
            0
        };
        if open_for >= t.break_ticks {
            return Some(Ended::Break);
        }
        let off = layout
            .contact_bearing(s.bumpers)
            .map(|b| -side * b.0)
            .filter(|o| *o < 80.0);
        if let Some(off) = off {
            off_normal.set(off.max(angle));
        }
        inside_for = if off.is_some_and(|o| libm::fabsf(o) < p.cone) {
            inside_for + 1
        } else {
            0
        };
        if p.cone > 0.0 && inside_for >= ticks {
            return Some(Ended::InsideCone);
        }
        let turned = p.retrack > 0.0 && off.is_some_and(|o| o >= angle + p.retrack);
        turned_for.set(if turned { turned_for.get() + 1 } else { 0 });
        (turned_for.get() >= ticks).then_some(Ended::Turned)
    };
    let ended = loop {
        match prim_push(r, &t.push, &mut watch).await? {
            Outcome::Until(Ended::Break) => break Some(Tracked::ContactBreak),
            Outcome::Until(Ended::InsideCone) => break None,
            Outcome::Until(Ended::Turned) => {
                // Back to the pushing angle off the face as the bumpers read it.
                let back = off_normal.get() - angle;
                r.tolerate_impediments(
                    r.rotate()
                        .by(-side * back)
                        .vel(p.spin.align.rotate_vel * 2.0),
                )
                .await?;
                off_normal.set(angle);
                turned_for.set(0);
            }
            _ => break Some(Tracked::Impediment),
        }
    };
    Ok(Pushed {
        ended,
        off_normal: off_normal.get(),
        aligned: true,
    })
}
