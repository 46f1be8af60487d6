//! `(graze)`, section 5.2:
//!
//! > When an impediment is encountered, the robot executes a guarded move near-parallel to, but
//! > towards the face of the object, effectively *grazing* the object. Graze terminates when the
//! > robot recontacts the object or when it detects that it has traveled past the end of the
//! > face. Hence, graze terminates in (I) reacquiring the object at a contact with a longer
//! > moment arm, or (II) missing altogether. (I) is detected with a guarded move. (II) is
//! > detected using a sonar-based wall/corner detection algorithm of \[JR93\]. When (II) occurs,
//! > the robot executes (**spin**).
//!
//! [`graze`] starts where a push-track stalled: in contact, its heading `from_normal` degrees off
//! the face normal toward the side it slides to. It turns square to the face, backs off by
//! [`back_off`](GrazeParams::back_off), turns to run along the face, and makes the guarded move
//! in two legs: [`skim`](GrazeParams::skim) mm parallel to the face, then on at
//! [`angle`](GrazeParams::angle) toward it. Both legs end
//!
//! - on any switch closing: (I), [`Grazed::Recontact`], the contact now further along the face
//!   in the slide direction, i.e. further from the middle (a longer lever arm);
//! - on the corner detector: (II), [`Grazed::PassedEnd`]. The sonar unit that looks across at
//!   the face (the one nearest [`sonar_bearing`](GrazeParams::sonar_bearing) on the face's side)
//!   has seen it at a range of at least [`near`](GrazeParams::near), and then loses the echo or
//!   reads more than [`jump`](GrazeParams::jump) beyond the nearest range it has read: the face
//!   has ended beside the robot. Below `near` a lost echo is only the sonar's minimum range (the
//!   robot has closed in), not a corner;
//!
//! and the second leg also ends, with (II), on having gone [`overshoot`](GrazeParams::overshoot)
//! times as far as a face that went on would have needed for recontact. That is the corner
//! detector of a robot without sonar (CAMEL), and of one whose sonar was too close to the face
//! to see it end.
//!
//! Where the next graze starts from after a recontact, [`off_normal`] reads from the bumpers:
//! on a ring the contact's bearing; on a blade, which touches with its end at any angle beyond
//! a few degrees, only a square contact can be read (section 7's transformation of the sensor).
//!
//! Nothing here knows the object's size: the settings alone fix how far along the face one
//! graze moves the robot: `skim + (back_off − δ) / tan(angle)`, δ being the switches' travel
//! (7.8 mm on TOMMY): 300 + 192 / tan 30° ≈ 633 mm with the defaults. The standoff is the
//! back-off because the robot backs off square to the face.
//!
//! Why there is a parallel leg, and what the beam sees past the end: docs/notes/graze.md.

use mobot_core::bus::{BumperMask, BumperShape, Bus, Direction, SonarRing};
use mobot_core::units::SonarId;
use mobot_core::{MotionError, MotionStatus, Outcome, Robot};

use crate::contact::{BumperLayout, wrap};
use crate::push_track::Slide;

/// The settings of `graze`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GrazeParams {
    /// How far to back away from the face (square to it) before grazing, mm: the standoff.
    pub back_off: f32,
    /// The parallel leg, mm (0: none).
    pub skim: f32,
    /// The angle at which the second leg converges on the face, degrees ("near-parallel").
    pub angle: f32,
    /// Speed of the graze and of the back-off, mm/s.
    pub vel: f32,
    /// Turning speed, °/s.
    pub rotate_vel: f32,
    /// The graze gives up (passed the end) after this many times the distance at which it would
    /// have met a face that went on.
    pub overshoot: f32,
    /// Sonar ranges below this, mm, are too close to trust a lost echo as a corner.
    pub near: f32,
    /// A range this much longer than the nearest one read, mm, means the face has ended.
    pub jump: f32,
    /// Consecutive corner readings (one per control tick) before the corner counts.
    pub corner_ticks: u32,
    /// Which sonar unit watches the face: the one nearest this bearing from the heading on the
    /// face's side, degrees (90: square across).
    pub sonar_bearing: f32,
}

impl Default for GrazeParams {
    fn default() -> Self {
        GrazeParams {
            back_off: 200.0,
            skim: 300.0,
            angle: 30.0,
            vel: 100.0,
            rotate_vel: 60.0,
            overshoot: 1.5,
            near: 170.0,
            jump: 40.0,
            corner_ticks: 3,
            sonar_bearing: 90.0,
        }
    }
}

/// How a graze ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Grazed {
    /// (I): touching the object again, further along the face.
    Recontact,
    /// (II): the face ended before the robot met it again (sonar corner, or gone too far).
    PassedEnd,
}

/// The \[JR93\]-style corner detector on one sonar unit: the face was seen, then lost.
#[derive(Clone, Copy, Debug)]
struct Corner {
    unit: Option<SonarId>,
    /// The last echo's range.
    last: Option<f32>,
    /// The nearest echo's range.
    nearest: f32,
    run: u32,
}

impl Corner {
    /// Whether the face has ended beside the robot, from this tick's reading.
    fn passed(&mut self, reading: Option<f32>, p: &GrazeParams) -> bool {
        let lost = match (self.last, reading) {
            // Seen far enough away to be trusted, now gone or much farther: a corner.
            (Some(last), None) => last >= p.near,
            (Some(_), Some(now)) => now > self.nearest + p.jump,
            (None, _) => false,
        };
        if lost {
            self.run += 1;
            return self.run >= p.corner_ticks.max(1);
        }
        self.run = 0;
        if let Some(now) = reading {
            self.last = reading;
            self.nearest = self.nearest.min(now);
        }
        false
    }
}

/// The heading's angle off the face normal toward `slid`, degrees, as the bumpers `pressed`
/// read it after a recontact (where the next graze starts from), or `None` when they cannot
/// tell. On a ring the contact's bearing is the normal's. On a blade it is not: a blade at an
/// angle touches with its end switch whatever the angle beyond a few degrees, so the bearing
/// reads that switch's (36.9° on CAMEL) where the graze met the face at 60°; only the blade's
/// two ends closed together say it is square (0°). When they cannot tell, the caller's
/// estimate stands (after a graze: the angle it converged at).
pub fn off_normal(layout: &BumperLayout, pressed: BumperMask, slid: Slide) -> Option<f32> {
    let side = slid.sign();
    match layout.shape() {
        BumperShape::Ring => layout.contact_bearing(pressed).map(|b| -side * b.0),
        BumperShape::Blade => layout.front_pair_pressed(pressed).then_some(0.0),
    }
}

/// The sonar unit nearest `bearing` from the heading (`None` without sonar).
fn sonar_near<B: Bus>(r: &Robot<B>, bearing: f32) -> Option<SonarId> {
    r.with_bus(|bus| {
        let n = bus.sonar_count();
        (0..n).map(SonarId).min_by(|a, b| {
            let off = |id: SonarId| libm::fabsf(wrap(bus.sonar_bearing(id).0 - bearing));
            off(*a).total_cmp(&off(*b))
        })
    })
}

/// `(graze)` from a stalled push-track that was sliding toward `slid`, its heading `from_normal`
/// degrees off the face normal toward that side.
pub async fn graze<B: Bus>(
    r: &Robot<B>,
    slid: Slide,
    from_normal: f32,
    p: &GrazeParams,
) -> Result<Grazed, MotionError<B::Error>> {
    // Turning toward the slide side is counter-clockwise when sliding left; the face is then on
    // the robot's right.
    let toward = slid.sign();
    let turn = |by: f32| r.tolerate_impediments(r.rotate().by(by).vel(p.rotate_vel));
    // Square to the face, back off, and turn to run along it.
    turn(-toward * from_normal).await?;
    r.tolerate_impediments(
        r.translate()
            .by(p.back_off)
            .dir(Direction::Reverse)
            .vel(p.vel),
    )
    .await?;
    turn(toward * 90.0).await?;
    let mut corner = Corner {
        unit: sonar_near(r, -toward * p.sonar_bearing),
        last: None,
        nearest: f32::INFINITY,
        run: 0,
    };
    if p.skim > 0.0 {
        if let Some(ended) = guarded(r, p.skim, p, &mut corner).await? {
            return Ok(ended);
        }
    }
    turn(-toward * p.angle).await?;
    let reach = p.overshoot * p.back_off / libm::sinf(p.angle.to_radians()).max(1e-3);
    Ok(guarded(r, reach, p, &mut corner)
        .await?
        .unwrap_or(Grazed::PassedEnd))
}

/// One leg of the graze: forward by `by` until a switch closes or the corner detector fires.
/// `None` when it went the whole way.
async fn guarded<B: Bus>(
    r: &Robot<B>,
    by: f32,
    p: &GrazeParams,
    corner: &mut Corner,
) -> Result<Option<Grazed>, MotionError<B::Error>> {
    let mut failed = None;
    let ended = r
        .tolerate_impediments(r.translate().by(by).vel(p.vel).until(|s: &MotionStatus| {
            if !s.bumpers.is_empty() {
                return Some(Grazed::Recontact);
            }
            let unit = corner.unit?;
            match r.read_sonar(unit) {
                Ok(range) => corner
                    .passed(range.map(|m| m.0), p)
                    .then_some(Grazed::PassedEnd),
                Err(e) => {
                    failed = Some(e);
                    Some(Grazed::PassedEnd)
                }
            }
        }))
        .await?;
    if let Some(e) = failed {
        return Err(MotionError::Bus(e));
    }
    Ok(match ended {
        Outcome::Until(g) => Some(g),
        Outcome::Completed => None,
        // Stopped by something: if it is touching, that is a contact, else it is lost.
        _ if !r.read_bumpers()?.is_empty() => Some(Grazed::Recontact),
        _ => Some(Grazed::PassedEnd),
    })
}
