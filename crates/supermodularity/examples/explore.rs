//! Prints every sample of one circuit's measurement: `cargo run -p mobot-supermodularity
//! --example explore -- CIRCUIT [SAMPLES] [JOBS] [MODELS] [SEED]`.

use std::time::Instant;

use mobot_supermodularity::measure::{Options, measure};
use mobot_supermodularity::model::Models;
use mobot_supermodularity::spaces::Circuit;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let circuit: Circuit = args
        .first()
        .map_or("align", String::as_str)
        .parse()
        .unwrap();
    let samples = args.get(1).map_or(12, |s| s.parse().unwrap());
    let jobs = args.get(2).map_or(2, |s| s.parse().unwrap());
    let models: Models = args.get(3).map_or("any", String::as_str).parse().unwrap();
    let seed = args.get(4).map_or(0, |s| s.parse().unwrap());
    let t = Instant::now();
    let m = measure(
        circuit,
        &Options {
            samples,
            jobs,
            seed,
            models,
        },
    )
    .unwrap();
    let wall = t.elapsed().as_secs_f64();
    for s in &m.samples {
        println!(
            "{:3} {:5} {} {}",
            s.index,
            s.model,
            if s.trial.success { "ok  " } else { "FAIL" },
            s.trial.detail
        );
    }
    println!("{circuit}: {:?}", m.estimate);
    for (model, e) in &m.per_model {
        println!(
            "  {model}: {}/{} [{:.3}, {:.3}]",
            e.successes, e.trials, e.low, e.high
        );
    }
    println!(
        "{wall:.1} s wall, {:.2} samples/s on {jobs} jobs",
        samples as f64 / wall
    );
}
