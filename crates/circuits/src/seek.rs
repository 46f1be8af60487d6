//! `(seek)`: finding the object again by sonar when a spin found no face, as section 5.2 finds
//! the end of a face: "(II) is detected using a sonar-based wall/corner detection algorithm of
//! \[JR93\]". What makes a wall a wall to a sonar ring is that it is *extended*: it echoes on
//! several adjacent beams at ranges that run on from one beam to the next, where a robot, a
//! disc a third of a metre across, echoes on one or two.
//!
//! The search stands still until every unit has pinged, turns a fraction of the units' spacing
//! and pings again ([`SeekParams::scans`] stops: 24 bearings 15° apart for TOMMY's eight units,
//! whose 25° beams leave 20° gaps between them at one stop), then groups the readings into
//! surfaces: runs of adjacent bearings whose ranges differ by at most [`SeekParams::join`]. A
//! surface's lateral extent is at least its nearest range times the angle its run spans less
//! one beam width (each end beam may see it only at its edge); a robot can never show more than
//! its diameter, so a surface of at least [`SeekParams::extent`] is the object. The robot turns
//! to one of that surface's inner bearings (not an end one, which may see only its edge or
//! whatever stands beside it) and approaches it.
//!
//! Why it matters: another robot standing still near the object is often the nearest echo, and
//! the first version of this search, which turned to the nearest echoes, latched onto it: with
//! one of two robots halted, the other found the halted one, pushed it for two seconds, slid
//! off, spun into nothing and searched again, for minutes (tests/async_online.rs, tests/seek.rs).
//! When no surface is extended (the object far away, or seen end-on), the search falls back to
//! that: it turns to one of the echoes within [`SeekParams::spread`] of the nearest, at random.

use mobot_core::bus::{Bus, SonarRing};
use mobot_core::units::{Seconds, SonarId};
use mobot_core::{MotionError, Robot};

use crate::align::{AlignParams, approach};
use crate::contact::wrap;
use crate::rng::Rng;

/// The most sonar units the search reads.
const MAX_UNITS: usize = 32;
/// The most stops of one scan.
const MAX_SCANS: usize = 4;
/// The most readings one scan holds.
const MAX_READINGS: usize = MAX_UNITS * MAX_SCANS;

/// The settings of `seek`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SeekParams {
    /// How long to stand still at each stop so that every unit has pinged, s.
    pub wait: f32,
    /// Stops of one scan, each turned 1/`scans` of the units' spacing from the last (1: one
    /// reading per unit; at most 4).
    pub scans: u32,
    /// Full width of one sonar beam, degrees (the Polaroid 6500's main lobe is about 25°).
    pub beam: f32,
    /// The least lateral extent of a surface that is taken for the object, mm (above a robot's
    /// diameter).
    pub extent: f32,
    /// The largest range step between the readings of adjacent bearings on one surface, mm.
    pub join: f32,
    /// Something narrower than [`extent`](SeekParams::extent) whose echoes are nearer than the
    /// surface's on either side by at least this, mm, stands in front of the surface (another
    /// robot at the object's face): the search does not turn to it.
    pub bump: f32,
    /// Among the candidate bearings, those whose echo is within this many mm of the nearest.
    pub spread: f32,
    /// The longest approach toward an echo, mm.
    pub reach: f32,
    /// Rotation speed of the scan's turns and the turn toward the echo, °/s.
    pub rotate_vel: f32,
    /// The approach (its `approach_vel` and `press`; its reach is the echo's range plus 400 mm,
    /// at most [`reach`](SeekParams::reach)).
    pub align: AlignParams,
    /// Without sonar ([`seek_by_touch`](crate::touch_search::seek_by_touch)): how far along
    /// the last contact's face normal from the robot's position then the search aims, mm (the
    /// robot's front and some way into the object).
    pub touch_depth: f32,
    /// Without sonar: how far back along the face toward its middle the search aims, mm.
    pub touch_back: f32,
    /// Without sonar: how much further each approach goes than the point aimed at, mm.
    pub touch_beyond: f32,
    /// Without sonar: the fan's step, degrees (each further approach aims this much further
    /// off the point, alternately either side).
    pub touch_fan: f32,
    /// Without sonar: further approaches after the first misses.
    pub touch_tries: u32,
}

impl Default for SeekParams {
    fn default() -> Self {
        SeekParams {
            wait: 0.6,
            scans: 3,
            beam: 25.0,
            extent: 400.0,
            join: 500.0,
            bump: 150.0,
            spread: 1000.0,
            reach: 2500.0,
            rotate_vel: 90.0,
            align: AlignParams {
                approach_vel: 120.0,
                ..AlignParams::default()
            },
            touch_depth: 600.0,
            touch_back: 400.0,
            touch_beyond: 300.0,
            touch_fan: 30.0,
            touch_tries: 2,
        }
    }
}

/// One sonar reading of a scan: the beam's bearing relative to the heading at the end of the
/// scan (degrees, in (−180, 180]) and its echo's range, mm.
#[derive(Clone, Copy, Debug, Default)]
struct Reading {
    bearing: f32,
    range: Option<f32>,
}

/// `(seek)`: scans the sonar ring, turns toward the nearest extended surface (or, when there is
/// none, one of the nearest echoes) and approaches it. Returns whether it touched anything.
pub async fn seek<B: Bus>(
    r: &Robot<B>,
    p: &SeekParams,
    rng: &mut Rng,
) -> Result<bool, MotionError<B::Error>> {
    let (readings, count) = scan(r, p).await?;
    let readings = &readings[..count];
    let Some(k) = surface_bearing(readings, p, rng).or_else(|| nearest_bearing(readings, p, rng))
    else {
        return Ok(false);
    };
    let Reading { bearing, range } = readings[k];
    r.tolerate_impediments(r.rotate().by(bearing).vel(p.rotate_vel))
        .await?;
    let toward = AlignParams {
        reach: (range.unwrap_or(0.0) + 400.0).min(p.reach),
        ..p.align
    };
    approach(r, &toward).await
}

/// Stands still at each stop until every unit has pinged, turning between stops; returns the
/// readings sorted by bearing relative to the final heading, and how many there are.
async fn scan<B: Bus>(
    r: &Robot<B>,
    p: &SeekParams,
) -> Result<([Reading; MAX_READINGS], usize), MotionError<B::Error>> {
    let n = (r.with_bus(|bus| bus.sonar_count()) as usize).min(MAX_UNITS);
    let scans = (p.scans as usize).clamp(1, MAX_SCANS);
    let step = if n == 0 {
        0.0
    } else {
        360.0 / (n * scans) as f32
    };
    let mut readings = [Reading::default(); MAX_READINGS];
    let mut count = 0;
    for stop in 0..scans {
        if stop > 0 {
            r.tolerate_impediments(r.rotate().by(step).vel(p.rotate_vel))
                .await?;
        }
        r.sleep(Seconds(p.wait)).await?;
        let heading = r.odometry()?.heading.0;
        for unit in 0..n {
            let id = SonarId(unit as u8);
            readings[count] = Reading {
                // In the odometry frame for now.
                bearing: heading + r.with_bus(|bus| bus.sonar_bearing(id)).0,
                range: r.read_sonar(id)?.map(|m| m.0),
            };
            count += 1;
        }
        if n == 0 {
            break;
        }
    }
    let now = r.odometry()?.heading.0;
    for reading in &mut readings[..count] {
        reading.bearing = wrap(reading.bearing - now);
    }
    readings[..count].sort_unstable_by(|a, b| a.bearing.total_cmp(&b.bearing));
    Ok((readings, count))
}

/// The nearest extended surface's inner bearings: one of those within `spread` of its nearest
/// echo, at random.
fn surface_bearing(readings: &[Reading], p: &SeekParams, rng: &mut Rng) -> Option<usize> {
    let n = readings.len();
    if n < 3 {
        return None;
    }
    // Adjacent in bearing (the wrap-around included: the last reading is next to the first),
    // both echoing, and close in range.
    let spacing = 360.0 / n as f32;
    let joined = |i: usize| {
        let (a, b) = (readings[i], readings[(i + 1) % n]);
        let gap = libm::fabsf(wrap(b.bearing - a.bearing));
        match (a.range, b.range) {
            (Some(x), Some(y)) => gap <= 1.5 * spacing && libm::fabsf(x - y) <= p.join,
            _ => false,
        }
    };
    // Start the walk at a reading not joined to the one before it (if every reading is joined
    // to the next, the whole ring is one surface: the robot is in a corner, start anywhere).
    let start = (0..n).find(|&i| !joined((i + n - 1) % n)).unwrap_or(0);
    let mut candidates = [0usize; MAX_READINGS];
    let (mut found, mut nearest) = (0, f32::INFINITY);
    let mut i = 0;
    while i < n {
        // The run of readings joined one to the next from `start + i`.
        let first = (start + i) % n;
        if readings[first].range.is_none() {
            i += 1;
            continue;
        }
        let mut len = 1;
        while len < n && joined((first + len - 1) % n) {
            len += 1;
        }
        i += len;
        let at = |j: usize| readings[(first + j) % n];
        let closest = (0..len)
            .filter_map(|j| at(j).range)
            .fold(f32::INFINITY, f32::min);
        let span = (1..len)
            .map(|j| libm::fabsf(wrap(at(j).bearing - at(j - 1).bearing)))
            .sum::<f32>();
        // At least this wide: every beam of the run meets it, but the end ones maybe only at
        // their outer edge.
        let extent = 2.0 * closest * libm::sinf(((span - p.beam).max(0.0) / 2.0).to_radians());
        if len < 3 || extent < p.extent || closest > nearest + p.spread {
            continue;
        }
        let mut in_front = [false; MAX_READINGS];
        mark_in_front(readings, first, len, p, &mut in_front);
        for (j, _) in in_front
            .iter()
            .enumerate()
            .take(len - 1)
            .skip(1)
            .filter(|(_, standing)| !**standing)
        {
            let k = (first + j) % n;
            nearest = nearest.min(readings[k].range.unwrap_or(f32::INFINITY));
            candidates[found] = k;
            found += 1;
        }
    }
    // Only the inner bearings within `spread` of the nearest surface's nearest echo.
    let near = |k: &usize| readings[*k].range.is_some_and(|d| d <= nearest + p.spread);
    let inner = candidates[..found].iter().filter(|k| near(k)).count();
    if inner == 0 {
        return None;
    }
    let pick = (rng.next_u64() % inner as u64) as usize;
    candidates[..found]
        .iter()
        .copied()
        .filter(|k| near(k))
        .nth(pick)
}

/// Marks (by position in the run) the readings of something standing in front of the surface
/// the run of `len` readings from `first` sees: a stretch of adjacent readings narrower than
/// [`extent`](SeekParams::extent), its echoes within [`bump`](SeekParams::bump) of each other
/// and all nearer by at least `bump` than the surface's on either side of it (on its one side,
/// at an end of the run). Another robot at the object's face is such a bump.
fn mark_in_front(
    readings: &[Reading],
    first: usize,
    len: usize,
    p: &SeekParams,
    in_front: &mut [bool; MAX_READINGS],
) {
    let n = readings.len();
    let range = |j: usize| readings[(first + j) % n].range.unwrap_or(f32::INFINITY);
    let bearing = |j: usize| readings[(first + j) % n].bearing;
    for i in 0..len {
        let mut farthest = 0.0f32;
        let mut closest = f32::INFINITY;
        for j in i..len {
            farthest = farthest.max(range(j));
            closest = closest.min(range(j));
            if i == 0 && j + 1 == len {
                break;
            }
            let span = libm::fabsf(wrap(bearing(j) - bearing(i)));
            let width = 2.0 * closest * libm::sinf(((span - p.beam).max(0.0) / 2.0).to_radians());
            // A disc's echoes lie within its radius of each other (`bump` is about a robot's).
            if width >= p.extent || farthest - closest > p.bump {
                break;
            }
            let before = (i > 0).then(|| range(i - 1));
            let after = (j + 1 < len).then(|| range(j + 1));
            let stands_out = |flank: Option<f32>| flank.is_none_or(|f| f >= farthest + p.bump);
            if stands_out(before) && stands_out(after) {
                in_front[i..=j].iter_mut().for_each(|x| *x = true);
            }
        }
    }
}

/// The fallback: one of the readings within `spread` of the nearest echo, at random (the nearest
/// may be another robot, standing still, and a robot that always chose it would never leave it).
fn nearest_bearing(readings: &[Reading], p: &SeekParams, rng: &mut Rng) -> Option<usize> {
    let nearest = readings.iter().filter_map(|e| e.range).reduce(f32::min)?;
    let near = |e: &&Reading| e.range.is_some_and(|d| d <= nearest + p.spread);
    let candidates = readings.iter().filter(near).count();
    let pick = (rng.next_u64() % candidates as u64) as usize;
    readings
        .iter()
        .enumerate()
        .filter(|(_, e)| near(e))
        .nth(pick)
        .map(|(k, _)| k)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Readings 15° apart from `from` degrees, `None` where the range is 0.
    fn ring(from: f32, ranges: &[f32]) -> [Reading; 24] {
        let mut out = [Reading::default(); 24];
        for (k, reading) in out.iter_mut().enumerate() {
            let range = ranges.get(k).copied().filter(|&r| r > 0.0);
            *reading = Reading {
                bearing: wrap(from + 15.0 * k as f32),
                range,
            };
        }
        out.sort_unstable_by(|a, b| a.bearing.total_cmp(&b.bearing));
        out
    }

    #[test]
    fn a_robot_in_front_of_a_face_is_a_bump_and_the_face_is_the_target() {
        // Seen from 1 m off a couch's long face with a robot standing at the face between:
        // the face at 73-148°, the robot's echoes at 88-118°.
        let readings = ring(73.0, &[864.0, 555.0, 557.0, 627.0, 1056.0, 1324.0]);
        let p = SeekParams::default();
        for seed in 0..20 {
            let k = surface_bearing(&readings, &p, &mut Rng::new(seed)).expect("a surface");
            assert_eq!(
                readings[k].range,
                Some(1056.0),
                "seed {seed}: {:?}",
                readings[k]
            );
        }
    }
}
