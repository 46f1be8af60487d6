//! Bumper switches read whatever is within their travel, however many things crowd the ring: a
//! short wall in front of chosen switches closes exactly those switches, both when a few
//! colliders are near (rays cast at the near ones) and when more than the near-list holds (a
//! full query per ray).

use mobot_core::bus::BumperRing;
use mobot_sim::{Pose, RobotSpec, WallSpec, World, WorldConfig};

/// The bumper mask of a TOMMY at the origin with a 40 mm wall across each switch in `pressed`,
/// its face halfway along the switch's travel.
fn mask_with_walls_at(pressed: &[usize]) -> u32 {
    let mut w = World::new(WorldConfig::default()).unwrap();
    let spec = RobotSpec::tommy();
    for &k in pressed {
        let sw = &spec.switches[k];
        let thickness = 0.01;
        let d = sw.direction;
        let reach = sw.travel / 2.0 + thickness / 2.0;
        let c = [sw.base[0] + d[0] * reach, sw.base[1] + d[1] * reach];
        let t = [-d[1] * 0.02, d[0] * 0.02];
        let wall = WallSpec {
            start: [c[0] - t[0], c[1] - t[1]],
            end: [c[0] + t[0], c[1] + t[1]],
            thickness,
            friction: 0.5,
        };
        w.add_wall(&format!("wall{k}"), &wall).unwrap();
    }
    let pose = Pose {
        x: 0.0,
        y: 0.0,
        theta: 0.0,
    };
    let (_, mut bus) = w.add_robot("tommy", &spec, pose).unwrap();
    w.step_n(10).unwrap();
    bus.read_bumpers().unwrap().0
}

fn bits(switches: &[usize]) -> u32 {
    switches.iter().fold(0, |m, &k| m | (1 << k))
}

#[test]
fn a_few_walls_close_exactly_their_switches() {
    for pressed in [vec![0], vec![0, 5, 7], vec![2, 3, 9, 11]] {
        assert_eq!(
            mask_with_walls_at(&pressed),
            bits(&pressed),
            "walls at {pressed:?}"
        );
    }
}

#[test]
fn a_crowd_of_walls_closes_exactly_their_switches() {
    let n = RobotSpec::tommy().switches.len();
    let all: Vec<usize> = (0..n).collect();
    assert_eq!(
        mask_with_walls_at(&all),
        bits(&all),
        "a wall at every switch"
    );
    let all_but_3: Vec<usize> = (0..n).filter(|&k| k != 3).collect();
    assert_eq!(
        mask_with_walls_at(&all_but_3),
        bits(&all_but_3),
        "a wall at every switch but 3"
    );
}
