//! The scenes of the circuits one robot runs alone against a box: align, prim-push, SPR,
//! push-track, spin and graze. Spin and graze start where a push-track ends, so their scenes run
//! push-track first with counting paused.

use mobot_circuits::{
    self as circuits, AlignParams, GrazeParams, PushParams, PushTrackParams, Rng, Slide, SpinParams,
};
use mobot_core::MotionStatus;
use mobot_sim::Pose;

use super::harness::{R, Scene, behind, pause, resume, sized};

/// From 30° off the normal of a face it cannot move, 300 mm away (tests/align.rs).
pub(super) fn align(seed: u64) -> Scene {
    let mut s = Scene::new(seed, 30.0);
    s.add_box([0.6, 1.5], 200.0, Pose::default());
    let id = s.add_robot(Pose {
        x: -0.3 - 0.3 - R,
        y: 0.1,
        theta: 30f64.to_radians(),
    });
    s.spawn(id, None, move |r, state| async move {
        let mut rng = Rng::new(seed);
        let p = AlignParams::default();
        sized(circuits::align(&r, &p, &mut rng), &state).await?;
        Ok(())
    });
    s
}

/// Square behind a 20 kg box, push it 500 mm.
pub(super) fn prim_push(seed: u64) -> Scene {
    let mut s = Scene::new(seed, 20.0);
    s.add_box([0.6, 1.2], 20.0, Pose::default());
    let id = s.add_robot(behind(0.6, 0.0));
    s.spawn(id, None, move |r, state| async move {
        let p = PushParams::default();
        let until = |st: &MotionStatus| st.distance >= 500.0;
        sized(circuits::prim_push(&r, &p, until), &state).await?;
        Ok(())
    });
    s
}

/// Off the middle (Figure 5), so the face turns and align's rotation servo works.
pub(super) fn spr(seed: u64) -> Scene {
    let mut s = Scene::new(seed, 20.0);
    s.add_box([0.6, 1.2], 20.0, Pose::default());
    let id = s.add_robot(behind(0.6, 0.25));
    s.spawn(id, None, move |r, state| async move {
        let (p, a) = (PushParams::default(), AlignParams::default());
        let until = |st: &MotionStatus| st.distance >= 800.0;
        sized(circuits::spr(&r, &p, &a, until), &state).await?;
        Ok(())
    });
    s
}

/// One push-track along the rear face of a 20 kg box (tests/spin.rs's scene).
pub(super) fn push_track(seed: u64) -> Scene {
    let mut s = Scene::new(seed, 60.0);
    s.add_box([0.6, 1.2], 20.0, Pose::default());
    let id = s.add_robot(behind(0.6, 0.0));
    s.spawn(id, None, move |r, state| async move {
        let mut rng = Rng::new(seed);
        let p = PushTrackParams::default();
        sized(circuits::push_track(&r, &p, &mut rng), &state).await?;
        Ok(())
    });
    s
}

/// Push-track to the end of the face (not counted), then spin (counted).
pub(super) fn spin(seed: u64) -> Scene {
    let mut s = Scene::new(seed, 90.0);
    s.add_box([0.6, 1.2], 20.0, Pose::default());
    let id = s.add_robot(behind(0.6, 0.3));
    s.spawn(id, None, move |r, state| async move {
        let mut rng = Rng::new(seed);
        let (t, p) = (PushTrackParams::default(), SpinParams::default());
        pause(&r);
        circuits::push_track(&r, &t, &mut rng).await?;
        resume(&r);
        sized(circuits::spin(&r, Slide::Left, &p), &state).await?;
        Ok(())
    });
    s
}

/// Push-track into a 500 kg box until the impediment (not counted), then graze
/// (tests/graze.rs's scene).
pub(super) fn graze(seed: u64) -> Scene {
    let mut s = Scene::new(seed, 90.0);
    s.add_box([0.6, 2.0], 500.0, Pose::default());
    let id = s.add_robot(behind(0.6, -0.3));
    s.spawn(id, None, move |r, state| async move {
        let mut rng = Rng::new(seed);
        let (t, p) = (PushTrackParams::default(), GrazeParams::default());
        pause(&r);
        circuits::push_track(&r, &t, &mut rng).await?;
        resume(&r);
        sized(circuits::graze(&r, t.slide, t.angle, &p), &state).await?;
        Ok(())
    });
    s
}
