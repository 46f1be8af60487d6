//! `(steer)`'s space: the Steerer's circuit on its own terms, a compliant robot keeping to a path
//! while an object pushed by a Pusher pushes it, on paths of other curvatures and from other
//! places on the leading face.
//!
//! # Relocation
//!
//! `(steer)` (section 5.3, properties 4-6) turns only its wheels, toward a point further on along
//! its path, from its own odometry, and moves only as it is pushed: it does nothing without an
//! object pushed into it, so it is measured in the Pusher/Steerer scene (see
//! [`super::pusher_steerer`]), with the Pusher kept near where tests/steer.rs puts it (within
//! ±30 mm of the middle, ±2°) and what the Steerer meets relocated: where it stands on the
//! leading face (within ±100 mm of the middle: its path starts where it stands); the path, an arc
//! of radius 1.5-3.5 m through 20-60° to either side between a 200 mm and a 300 mm straight
//! (pure pursuit cuts inside an arc of radius R by L²/2R, 23-53 mm with its 400 mm lookahead);
//! the box (600 × 800 mm as the experiment's, 10-20 kg on μ_s 0.3-0.5, μ_c 0.1-0.9, centre of
//! friction within a quarter side); the model, both robots the same.
//!
//! # Specification
//!
//! The steer reaches the end of its path within the time allowed (the path's length at 60 mm/s
//! plus 20 s), and the Steerer's centre (world truth, sampled every 0.1 s) stays within a robot
//! radius (152.5 mm) of the path throughout: the cross-track bound. Its own odometry always puts
//! it within pure pursuit's cut (tests/steer.rs); the truth adds its dead-reckoning drift and
//! whatever the box does to it.
//!
//! # Measured
//!
//! `mobot supermodularity steer` measures it; past figures are in
//! docs/notes/supermodularity-history.md. The bound is loose on purpose: on tests/steer.rs's longer
//! paths the dead-reckoning drift alone grows past it, and these shorter paths (kept short for the
//! cost of a sample) leave it little room to grow.

use mobot_sim::ROBOT_DIAMETER;

use crate::model::Model;
use crate::scene::Surface;
use crate::seed::Draw;
use crate::spaces::Trial;
use crate::spaces::pusher_steerer::{Pair, draw_arc};

/// The cross-track bound, metres: a robot radius.
pub const MAX_CROSS: f64 = ROBOT_DIAMETER / 2.0;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 40;

/// The space in words.
pub const SPACE: &str = "the Pusher/Steerer scene: a 600 x 800 mm box, 10-20 kg on mu_s \
0.3-0.5, mu_c 0.1-0.9, centre of friction within a quarter side; the Steerer facing the leading \
face within 100 mm of its middle, its path 200 mm straight, an arc of radius 1.5-3.5 m through \
20-60 deg to either side, 300 mm straight; the Pusher within 30 mm of the middle of the trailing \
face, within 2 deg of square";

/// The specification in words.
pub const SPEC: &str = "the steer reaches the end of its path in time (length at 60 mm/s + 20 \
s) and the Steerer's centre stays within a robot radius (152 mm) of the path throughout";

/// Draws the configuration of the sample seeded `seed`.
pub fn draw(seed: u64, model: Model) -> Pair {
    let mut d = Draw::new(seed);
    let size = [0.6, 0.8];
    let surface = Surface {
        mass: d.uniform(10.0, 20.0),
        floor_friction: d.uniform(0.3, 0.5),
        surface_friction: d.uniform(0.1, 0.9),
        cof_offset: [
            d.uniform(-0.25, 0.25) * size[0],
            d.uniform(-0.25, 0.25) * size[1],
        ],
    };
    let steerer_y = d.uniform(-0.1, 0.1);
    let pusher = (
        d.uniform(-0.03, 0.03),
        d.uniform(-2.0, 2.0).to_radians(),
        0.0005,
    );
    let arc = draw_arc(&mut d, (1.5, 3.5), (20.0, 60.0), 0.3);
    Pair {
        seed,
        model,
        surface,
        size,
        steerer_y,
        pusher,
        arc,
        told_off: 0.0,
    }
}

/// Draws, runs and judges the sample seeded `seed`.
pub fn sample(seed: u64, model: Model) -> Trial {
    let pair = draw(seed, model);
    let ran = pair.run();
    Trial {
        success: ran.finished && ran.steerer_cross <= MAX_CROSS,
        value: ran.steerer_cross * 1000.0,
        detail: pair.describe(&ran),
    }
}
