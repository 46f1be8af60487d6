//! `(seek)` for a robot without sonar (CAMEL, section 7): finding the object again by touch,
//! from where the robot last touched it. A sonar ring looks for the object
//! ([`seek`](mod@crate::seek)); a robot with only a bumper remembers it. When a push ends, the
//! protocol notes the robot's odometry and the face's normal there ([`LastContact`]); when a
//! spin then finds nothing, this search turns toward a point inside the object as it was then,
//! [`touch_depth`](SeekParams::touch_depth) along that normal and
//! [`touch_back`](SeekParams::touch_back) toward the middle of the face (the push ends at the
//! face's end, so the remembered point is near a corner, and a line aimed at the corner itself
//! misses it), and makes a guarded approach there. A line from outside an object to a point
//! inside it meets the object, so while the object has not moved much the first approach
//! touches it; when it misses (the object turned on under the other robots' pushes), the
//! search fans out: it backs up to where it began and aims again at the same point, off by
//! [`touch_fan`](SeekParams::touch_fan), then twice that the other way, and so on,
//! [`touch_tries`](SeekParams::touch_tries) times.
//!
//! After a push the protocol knows where along the face the robot was; after a spin or a
//! search that found the object, only that it met a face straight ahead
//! ([`LastContact::ahead`]: the search then aims along the heading it met it at).
//!
//! Before this, a CAMEL that lost the couch searched with a sonar it does not have, read
//! nothing, and drove off along its heading (align's approach reaches 1.5 m).
//! `tests/touch_search.rs` measures the search against that, and `tests/portability.rs` in
//! ASYNC-ONLINE; past figures are in docs/notes/circuits-history.md.

use mobot_core::bus::{Bus, Direction, Pose, SonarRing};
use mobot_core::{MotionError, Robot};

use crate::align::{AlignParams, approach};
use crate::contact::wrap;
use crate::push_track::Slide;
use crate::rng::Rng;
use crate::seek::{SeekParams, seek};

/// Where the robot last touched the object, in its odometry frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LastContact {
    /// The robot's position then, mm.
    pub at: [f32; 2],
    /// The direction of the face's normal into the object then, degrees (odometry frame).
    pub normal: f32,
    /// The direction along the face back toward its middle, degrees (away from the side the
    /// robot slid to), when known.
    pub middle: Option<f32>,
}

impl LastContact {
    /// The contact of a robot at `pose` whose heading is `off_normal` degrees off the face
    /// normal toward `slid`, the side it slides to (as push-track leaves it).
    pub fn new(pose: Pose, off_normal: f32, slid: Slide) -> LastContact {
        let side = slid.sign();
        // The normal lies away from the slide side of the heading; the middle a right angle
        // further round.
        let normal = wrap(pose.heading.0 - side * off_normal);
        LastContact {
            at: [pose.x.0, pose.y.0],
            normal,
            middle: Some(wrap(normal - side * 90.0)),
        }
    }

    /// The contact of a robot at `pose` that has just met a face straight ahead (after a spin
    /// or a search: where along the face is not known).
    pub fn ahead(pose: Pose) -> LastContact {
        LastContact {
            at: [pose.x.0, pose.y.0],
            normal: pose.heading.0,
            middle: None,
        }
    }

    /// The point the search aims at: `depth` along the normal and `back` toward the middle
    /// (when it is known).
    fn target(&self, depth: f32, back: f32) -> [f32; 2] {
        let n = self.normal.to_radians();
        let (mx, my) = match self.middle {
            Some(m) => (
                back * libm::cosf(m.to_radians()),
                back * libm::sinf(m.to_radians()),
            ),
            None => (0.0, 0.0),
        };
        [
            self.at[0] + depth * libm::cosf(n) + mx,
            self.at[1] + depth * libm::sinf(n) + my,
        ]
    }
}

/// `(seek)` on any robot: by sonar ([`seek`]) on a robot that has some, else by touch toward
/// where it last touched the object ([`seek_by_touch`]; nothing to go on without `last`: `false`).
/// Returns whether it touched anything.
pub async fn seek_toward<B: Bus>(
    r: &Robot<B>,
    p: &SeekParams,
    last: Option<&LastContact>,
    rng: &mut Rng,
) -> Result<bool, MotionError<B::Error>> {
    if r.with_bus(|bus| bus.sonar_count()) > 0 {
        return seek(r, p, rng).await;
    }
    match last {
        Some(last) => seek_by_touch(r, p, last).await,
        None => Ok(false),
    }
}

/// The search by touch toward `last` (see the module docs): returns whether it touched
/// anything.
pub async fn seek_by_touch<B: Bus>(
    r: &Robot<B>,
    p: &SeekParams,
    last: &LastContact,
) -> Result<bool, MotionError<B::Error>> {
    let target = last.target(p.touch_depth, p.touch_back);
    let start = r.odometry()?;
    for k in 0..=p.touch_tries {
        if k > 0 {
            // Back to where the search began, so the fan stays about the remembered point.
            let here = r.odometry()?;
            let gone = libm::hypotf(here.x.0 - start.x.0, here.y.0 - start.y.0);
            r.tolerate_impediments(
                r.translate()
                    .by(gone)
                    .dir(Direction::Reverse)
                    .vel(p.align.approach_vel),
            )
            .await?;
        }
        // 0, +fan, −2·fan, +3·fan, ...: alternately either side of the remembered point.
        let sign = if k % 2 == 1 { 1.0 } else { -1.0 };
        let off = sign * k as f32 * p.touch_fan;
        let here = if k > 0 { r.odometry()? } else { start };
        let (dx, dy) = (target[0] - here.x.0, target[1] - here.y.0);
        let bearing = libm::atan2f(dy, dx).to_degrees();
        r.tolerate_impediments(
            r.rotate()
                .by(wrap(bearing + off - here.heading.0))
                .vel(p.rotate_vel),
        )
        .await?;
        let toward = AlignParams {
            reach: (libm::hypotf(dx, dy) + p.touch_beyond).min(p.reach),
            ..p.align
        };
        if approach(r, &toward).await? {
            return Ok(true);
        }
    }
    Ok(false)
}

#[cfg(test)]
mod tests {
    use super::*;
    use mobot_core::units::{Degrees, Millimetres};

    #[test]
    fn the_target_lies_inside_the_face_back_toward_its_middle() {
        // Facing +y at 40° off the normal toward the left, so the heading is 130°: the face
        // normal is +y and the middle of the face lies toward +x (right of a robot facing +y).
        let pose = Pose {
            x: Millimetres(100.0),
            y: Millimetres(-50.0),
            heading: Degrees(130.0),
        };
        let last = LastContact::new(pose, 40.0, Slide::Left);
        assert!((last.normal - 90.0).abs() < 1e-4, "{last:?}");
        let [x, y] = last.target(600.0, 400.0);
        assert!(
            (x - 500.0).abs() < 1e-3 && (y - 550.0).abs() < 1e-3,
            "({x}, {y})"
        );
        let [x, y] = LastContact::ahead(pose).target(600.0, 400.0);
        let h = 130.0f32.to_radians();
        assert!((x - (100.0 + 600.0 * h.cos())).abs() < 1e-3, "{x}");
        assert!((y - (-50.0 + 600.0 * h.sin())).abs() < 1e-3, "{y}");
    }
}
