//! The robot model as an axis of configuration space: the same circuit code relocated from
//! TOMMY to LILY (mechanically similar, other constants) and CAMEL (treads and a flat blade of
//! bumpers, footnote 3), as mobot-sim's presets model them.

use std::fmt;
use std::str::FromStr;

use mobot_sim::{Chassis, RobotSpec, ring_align_angle};

/// One of the report's robots.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Model {
    /// TOMMY, the synchro-drive disc the circuits were written on.
    Tommy,
    /// LILY, TOMMY's sister: heavier, a lower gear ratio.
    Lily,
    /// CAMEL, treaded, its bumpers on a line.
    Camel,
}

impl Model {
    /// Every model, in the report's order.
    pub const ALL: [Model; 3] = [Model::Tommy, Model::Lily, Model::Camel];

    /// The lower-case name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Model::Tommy => "tommy",
            Model::Lily => "lily",
            Model::Camel => "camel",
        }
    }

    /// mobot-sim's preset.
    pub fn spec(self) -> RobotSpec {
        match self {
            Model::Tommy => RobotSpec::tommy(),
            Model::Lily => RobotSpec::lily(),
            Model::Camel => RobotSpec::camel(),
        }
    }

    /// How far the robot's outline reaches toward a face it heads at `approach` radians off the
    /// face's inward normal, metres: where its centre must stand for the outline to clear it.
    pub fn reach_toward(self, approach: f64) -> f64 {
        match self.spec().chassis {
            Chassis::Disc { radius } => radius,
            Chassis::Rectangle { length, width } => {
                length / 2.0 * approach.cos().abs() + width / 2.0 * approach.sin().abs()
            }
        }
    }

    /// The largest |θ| at which the pair align squares on can both be closed, radians (the
    /// bound of Figure 8's "accurate to within three degrees"): the ring's front pair
    /// (`ring_align_angle`) or the blade's end pair `w` apart, atan(δ/w).
    pub fn align_bound(self) -> f64 {
        let spec = self.spec();
        let travel = spec.switches[0].travel;
        match spec.chassis {
            Chassis::Disc { radius } => ring_align_angle(radius, spec.switches.len(), travel),
            Chassis::Rectangle { .. } => {
                let ys = spec.switches.iter().map(|s| s.base[1]);
                let w =
                    ys.clone().fold(f64::NEG_INFINITY, f64::max) - ys.fold(f64::INFINITY, f64::min);
                (travel / w).atan()
            }
        }
    }
}

impl fmt::Display for Model {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Model::Tommy => "TOMMY",
            Model::Lily => "LILY",
            Model::Camel => "CAMEL",
        })
    }
}

/// Which models a measurement relocates the circuit to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Models {
    /// One model only.
    One(Model),
    /// The ring robots, TOMMY and LILY (those the report ran its reorientation experiments on).
    Ring,
    /// TOMMY, LILY and CAMEL.
    Any,
}

impl Models {
    /// The command-line names, for messages.
    pub const NAMES: &'static str = "tommy, lily, camel, ring (tommy and lily), any";

    /// The models in the set.
    pub fn members(self) -> &'static [Model] {
        match self {
            Models::One(Model::Tommy) => &[Model::Tommy],
            Models::One(Model::Lily) => &[Model::Lily],
            Models::One(Model::Camel) => &[Model::Camel],
            Models::Ring => &[Model::Tommy, Model::Lily],
            Models::Any => &Model::ALL,
        }
    }

    /// The model of sample `index`: the members in turn (stratified, so every model gets the
    /// same number of samples, give or take one, and its fraction is estimated as well as the
    /// others').
    pub fn for_sample(self, index: u64) -> Model {
        let m = self.members();
        m[(index % m.len() as u64) as usize]
    }

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Models::One(m) => m.name(),
            Models::Ring => "ring",
            Models::Any => "any",
        }
    }
}

impl FromStr for Models {
    type Err = String;

    fn from_str(s: &str) -> Result<Self, String> {
        Ok(match s.to_ascii_lowercase().as_str() {
            "tommy" => Models::One(Model::Tommy),
            "lily" => Models::One(Model::Lily),
            "camel" => Models::One(Model::Camel),
            "ring" => Models::Ring,
            "any" => Models::Any,
            _ => {
                return Err(format!(
                    "unknown model `{s}`: expected one of {}",
                    Models::NAMES
                ));
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_model_aligns_to_within_about_three_degrees() {
        for m in Model::ALL {
            let b = m.align_bound().to_degrees();
            assert!((2.5..3.5).contains(&b), "{m}: {b}");
        }
    }

    #[test]
    fn samples_take_the_models_in_turn() {
        let got: Vec<Model> = (0..4).map(|i| Models::Any.for_sample(i)).collect();
        assert_eq!(got, [Model::Tommy, Model::Lily, Model::Camel, Model::Tommy]);
        assert_eq!("Ring".parse::<Models>(), Ok(Models::Ring));
        assert!(
            "puma"
                .parse::<Models>()
                .unwrap_err()
                .contains("tommy, lily, camel")
        );
    }
}
