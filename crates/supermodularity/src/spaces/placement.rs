//! Where a sample's robot starts before a box, as the align, push-track and prim-push spaces
//! draw it: any face, the heading aimed at a point along it, some degrees off its normal, some
//! clearance away; and with probability one half a second robot of the same model in contact,
//! square, on another face, running the same circuit.

use mobot_sim::Pose;
use mobot_sim::runner::{RobotId, Runner};

use crate::model::Model;
use crate::scene::{self, Contact};
use crate::seed::Draw;

/// One robot's start before a box (and the second robot's, if any).
#[derive(Clone, Debug, PartialEq)]
pub struct Placement {
    /// Which face (see [`scene`]).
    pub face: usize,
    /// Where the heading meets the face, metres along it to the robot's left of its middle.
    pub aim: f64,
    /// Heading off the face's inward normal, radians.
    pub approach: f64,
    /// Clearance between the robot's outline and the face, metres.
    pub gap: f64,
    /// A second robot, in contact square to another face.
    pub other: Option<Contact>,
}

impl Placement {
    /// Draws, in this order: the face, the aim (uniform along it less half a robot width at each
    /// end), the approach (uniform within ±`approach_deg`), the gap (uniform in `gap`, metres),
    /// then with probability 1/2 the second robot.
    pub fn draw(
        d: &mut Draw,
        size: [f64; 2],
        model: Model,
        approach_deg: f64,
        gap: (f64, f64),
    ) -> Self {
        let face = d.below(4) as usize;
        let half = scene::faces(size)[face].half;
        let margin = model.reach_toward(std::f64::consts::FRAC_PI_2);
        let aim = d.uniform(-(half - margin), half - margin);
        let approach = d.uniform(-approach_deg, approach_deg).to_radians();
        let gap = d.uniform(gap.0, gap.1);
        let mut place = Placement {
            face,
            aim,
            approach,
            gap,
            other: None,
        };
        if d.chance(0.5) {
            let p = place.start(size, model);
            place.other = scene::draw_contacts(d, size, model, 1, &[[p.x, p.y]])
                .into_iter()
                .next();
        }
        place
    }

    /// The robot's starting pose (object frame = world frame: the box starts at the origin).
    pub fn start(&self, size: [f64; 2], model: Model) -> Pose {
        let standoff = model.reach_toward(self.approach) + self.gap;
        let along = self.aim - standoff * self.approach.tan();
        scene::faces(size)[self.face].robot_pose(along, standoff, self.approach)
    }

    /// Adds the second robot, if there is one, in contact and square to its face.
    pub fn add_other(&self, run: &mut Runner, size: [f64; 2], model: Model) -> Option<RobotId> {
        Some(scene::add_at_contact(
            run,
            "other",
            size,
            model,
            self.other?,
        ))
    }

    /// For a sample's detail line: "face F aim A m from B° gap G m".
    pub fn describe(&self) -> String {
        format!(
            "face {} aim {:+.3} m from {:+.1}° gap {:.3} m",
            self.face,
            self.aim,
            self.approach.to_degrees(),
            self.gap
        )
    }

    /// ", with another" when there is a second robot.
    pub fn with_other(&self) -> &'static str {
        if self.other.is_some() {
            ", with another"
        } else {
            ""
        }
    }
}
