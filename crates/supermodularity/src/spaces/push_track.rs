//! `(push-track)`'s space: align's (the robot anywhere in front of any face of a box, heading at
//! it from up to 60° off its normal), then one push-track step: square up, turn 35° left of the
//! normal, push until the contact breaks or the box will not move.
//!
//! # Relocation
//!
//! "Unlike (prim-push), (push-track) is often supermodular. The reason is that when relocated,
//! (push-track) adapts to the local surface and chooses a pushing direction (by using (align))
//! that imparts the correct torque (see Figure 9) [...] This assumes that the robot slides. If
//! the robot does not slide, then (push-track) may not apply the correct torque. This only
//! happens when the friction between the robot and the object is such that no sliding is possible
//! on the object surface" (section 5.2.1). Relocating it is what relocating align is (it begins
//! with align, so its domain is align's: see [`super::align`]), with the object-robot friction μ_c
//! drawn from 0.1 to 0.9, so that part of the space (μ_c above tan 35° = 0.70) is the report's
//! no-slide region, and a second push-tracking robot on another face with probability one half.
//!
//! # Specification
//!
//! "The object turns the intended way by the intended amount in time": within 60 simulated
//! seconds the box has turned at least 5° clockwise (world truth), the sense a push-track sliding
//! left imparts once its lever arm has grown (Figure 9's B sliding to B').
//!
//! # Measured
//!
//! `mobot supermodularity push-track` measures it; past figures are in
//! docs/notes/supermodularity-history.md. Many failures turn the box the *wrong* way, from the
//! right half of a long face: there the normal force lies right of the centre of friction and
//! outweighs the drag, and the face turning under the held heading brings the push inside the
//! friction cone, so the robot stops sliding (the instability mobot-circuits' ASYNC-ONLINE docs
//! describe, and the case section 5.2.1's extra sensor is for); others end in an impediment, mostly
//! with a second robot pushing on another face. "Often supermodular".

use mobot_circuits::{PushTrackParams, Rng, push_track};

use crate::model::Model;
use crate::scene;
use crate::spaces::{Trial, align};

/// The box (align's).
pub const BOX: [f64; 2] = align::BOX;
/// Simulated seconds allowed.
pub const LIMIT: f64 = 60.0;
/// The intended amount, degrees clockwise.
pub const TURN_DEG: f64 = 5.0;
/// Samples by default.
pub const DEFAULT_SAMPLES: u64 = 100;

/// The space in words.
pub const SPACE: &str = "align's space (a 600 x 1200 mm box; the robot in front of any face, \
aim uniform along it less half a robot width at each end, -60..60 deg off the normal, 20-400 mm \
off; with probability 1/2 a second robot push-tracking on another face; mass 10-30 kg, floor mu_s \
0.3-0.6, mu_c 0.1-0.9 (above 0.70 the 35 deg push cannot slide), centre of friction within a \
quarter side)";

/// The specification in words.
pub const SPEC: &str = "within 60 s the box turns at least 5 deg clockwise (the sense a \
push-track sliding left imparts)";

/// One sample's configuration: align's placement, run as a push-track.
#[derive(Clone, Debug, PartialEq)]
pub struct Config(pub align::Config);

impl Config {
    /// Draws the configuration of the sample seeded `seed` (align's draw).
    pub fn draw(seed: u64, model: Model) -> Self {
        Config(align::Config::draw(seed, model))
    }

    /// Runs the sample and judges it.
    pub fn run(&self) -> Trial {
        let c = &self.0;
        let (mut run, object) = scene::world_with_box(c.seed, BOX, &c.surface);
        let robot = scene::add_robot(&mut run, "robot", c.model, c.start());
        let seed = c.seed;
        let end = scene::spawn_keeping(&mut run, robot, move |r| async move {
            push_track(
                &r,
                &PushTrackParams::default(),
                &mut Rng::new(seed ^ 0x7EAC),
            )
            .await
        });
        if let Some(other) = c.place.add_other(&mut run, BOX, c.model) {
            scene::spawn_keeping(&mut run, other, move |r| async move {
                push_track(
                    &r,
                    &PushTrackParams::default(),
                    &mut Rng::new(seed ^ 0x07E4),
                )
                .await
            });
        }
        run.run_for(LIMIT).expect("the simulation runs");
        let cw = scene::clockwise_deg(&run, object);
        Trial {
            success: cw >= TURN_DEG,
            value: cw,
            detail: format!(
                "{}, {} kg μs {:.2} μc {:.2}{}: {:?}, box turned {:+.1}° clockwise",
                c.place.describe(),
                c.surface.mass.round(),
                c.surface.floor_friction,
                c.surface.surface_friction,
                c.place.with_other(),
                end.get(),
                cw,
            ),
        }
    }
}
