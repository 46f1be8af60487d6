//! Figure 10, measured: "(prim-push) is not supermodular, (push-track) is often supermodular,
//! and (align) and ASYNC-ONLINE are always supermodular". Each circuit's fraction of its space
//! (see `spaces`) at its default sample count, seed 0, the default models (TOMMY and LILY in
//! turn); asserted: prim-push's 95 % interval lies entirely below push-track's, push-track's
//! entirely below align's and ASYNC-ONLINE's, and those two are near complete (estimate ≥ 0.9).

use mobot_supermodularity::measure::{DEFAULT_MODELS, Measurement, Options, measure};
use mobot_supermodularity::spaces::Circuit;

#[test]
fn the_partial_order_of_figure_10() {
    let jobs = std::thread::available_parallelism().map_or(2, |n| n.get().min(2));
    let ms: Vec<Measurement> = Circuit::FIGURE_10
        .iter()
        .map(|&c| {
            let options = Options {
                samples: c.default_samples(),
                jobs,
                seed: 0,
                models: DEFAULT_MODELS,
            };
            measure(c, &options).unwrap()
        })
        .collect();
    for m in &ms {
        for s in &m.samples {
            if !s.trial.success {
                println!(
                    "{} sample {} ({}) failed: {}",
                    m.circuit, s.index, s.model, s.trial.detail
                );
            }
        }
        let e = &m.estimate;
        println!(
            "{}: {}/{} = {:.3} [{:.3}, {:.3}]; {}",
            m.circuit,
            e.successes,
            e.trials,
            e.fraction,
            e.low,
            e.high,
            m.per_model
                .iter()
                .map(|(model, e)| format!("{model} {}/{}", e.successes, e.trials))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let [prim_push, push_track, align, async_online] = [0, 1, 2, 3].map(|i| &ms[i].estimate);
    assert!(
        prim_push.below(push_track),
        "prim-push {prim_push:?} not below push-track {push_track:?}"
    );
    assert!(
        push_track.below(align),
        "push-track {push_track:?} not below align {align:?}"
    );
    assert!(
        push_track.below(async_online),
        "push-track {push_track:?} not below ASYNC-ONLINE {async_online:?}"
    );
    assert!(
        align.fraction >= 0.9,
        "align is not near complete: {align:?}"
    );
    assert!(
        async_online.fraction >= 0.9,
        "ASYNC-ONLINE is not near complete: {async_online:?}"
    );
}
