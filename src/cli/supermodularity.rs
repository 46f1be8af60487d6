//! `mobot supermodularity CIRCUIT|all`: the fraction of a circuit's configuration space in which
//! it functions correctly (report section 3), with its 95 % Wilson interval and the split per
//! robot model; `all` measures every circuit and protocol with a space (Figure 10's four first)
//! and can draw their partial order.

use std::path::PathBuf;
use std::time::Instant;

use clap::Args;
use serde_json::{Value, json};

use mobot_supermodularity::measure::{Measurement, Options, measure};
use mobot_supermodularity::model::Models;
use mobot_supermodularity::order;
use mobot_supermodularity::spaces::Circuit;
use mobot_supermodularity::wilson::Estimate;

use super::Failure;
use super::out::say;

/// The arguments of `mobot supermodularity`.
#[derive(Args, Debug)]
pub struct SupermodularityArgs {
    /// The circuit: prim-push, push-track, align, async-online, spr, graze, spin, steer,
    /// two-m-theta, two-m-communicating, pusher-steerer, or all (every one, Figure 10's first).
    pub circuit: String,
    /// Samples per circuit (default: each circuit's own, enough to separate Figure 10).
    #[arg(long, value_name = "N", value_parser = at_least_one)]
    pub samples: Option<u64>,
    /// Threads running samples (default: the machine's cores). The result does not depend on it.
    #[arg(long, value_name = "J", value_parser = at_least_one)]
    pub jobs: Option<u64>,
    /// The run seed; sample i is seeded from it and i alone.
    #[arg(long, value_name = "S", default_value_t = 0)]
    pub seed: u64,
    /// The robot models the circuit is relocated to: tommy, lily, camel, ring (tommy and lily),
    /// any.
    #[arg(long, value_name = "M", default_value = "ring", value_parser = models)]
    pub model: Models,
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Draw the partial order with the intervals (.svg).
    #[arg(long, value_name = "OUT.svg")]
    pub picture: Option<PathBuf>,
}

fn at_least_one(s: &str) -> Result<u64, String> {
    match s.parse::<u64>() {
        Ok(0) => Err("must be at least 1".into()),
        Ok(n) => Ok(n),
        Err(e) => Err(format!("not a whole number: {e}")),
    }
}

fn models(s: &str) -> Result<Models, String> {
    s.parse()
}

fn interval(e: &Estimate) -> Value {
    json!({
        "samples": e.trials,
        "successes": e.successes,
        "fraction": e.fraction,
        "interval": [e.low, e.high],
    })
}

/// One circuit's result as JSON.
fn to_json(m: &Measurement, wall: f64) -> Value {
    let mut v = interval(&m.estimate);
    let o = v.as_object_mut().expect("an object");
    o.insert("circuit".into(), json!(m.circuit.name()));
    o.insert("seed".into(), json!(m.options.seed));
    o.insert("jobs".into(), json!(m.options.jobs));
    o.insert("model".into(), json!(m.options.models.name()));
    o.insert(
        "per_model".into(),
        m.per_model
            .iter()
            .map(|(model, e)| {
                let mut v = interval(e);
                v["model"] = json!(model.name());
                v
            })
            .collect(),
    );
    o.insert("space".into(), json!(m.circuit.space()));
    o.insert("spec".into(), json!(m.circuit.spec()));
    o.insert("wall_time_s".into(), json!(wall));
    o.insert(
        "samples_per_s".into(),
        json!(m.estimate.trials as f64 / wall),
    );
    v
}

fn print_text(m: &Measurement, wall: f64) {
    let e = &m.estimate;
    say!(
        "{}: {}/{} functioned correctly, fraction {:.3}, 95% Wilson interval [{:.3}, {:.3}]",
        m.circuit,
        e.successes,
        e.trials,
        e.fraction,
        e.low,
        e.high
    );
    for (model, e) in &m.per_model {
        say!(
            "  {model}: {}/{}, {:.3} [{:.3}, {:.3}]",
            e.successes,
            e.trials,
            e.fraction,
            e.low,
            e.high
        );
    }
    say!("  space: {}", m.circuit.space());
    say!("  spec: {}", m.circuit.spec());
    say!(
        "  {:.1} s wall, {:.2} samples/s on {} jobs (seed {}, models {})",
        wall,
        e.trials as f64 / wall,
        m.options.jobs,
        m.options.seed,
        m.options.models.name()
    );
}

/// Runs the command.
pub fn supermodularity(args: &SupermodularityArgs) -> Result<(), Failure> {
    let circuits: Vec<Circuit> = if args.circuit == "all" {
        Circuit::ALL.to_vec()
    } else {
        vec![args.circuit.parse().map_err(Failure::BadInput)?]
    };
    let jobs = match args.jobs {
        Some(j) => j as usize,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let mut results = Vec::new();
    for &circuit in &circuits {
        let options = Options {
            samples: args.samples.unwrap_or(circuit.default_samples()),
            jobs,
            seed: args.seed,
            models: args.model,
        };
        let start = Instant::now();
        let m = measure(circuit, &options).map_err(|e| Failure::BadInput(e.to_string()))?;
        let wall = start.elapsed().as_secs_f64();
        if !args.json {
            print_text(&m, wall);
        }
        results.push((m, wall));
    }
    let ms: Vec<Measurement> = results.iter().map(|(m, _)| m.clone()).collect();
    let pairs = order::covering_pairs(&ms);
    if args.json {
        let v = if results.len() == 1 {
            to_json(&results[0].0, results[0].1)
        } else {
            json!({
                "circuits": results.iter().map(|(m, w)| to_json(m, *w)).collect::<Vec<_>>(),
                "order": pairs.iter().map(|&(a, b)| json!([ms[a].circuit.name(), ms[b].circuit.name()])).collect::<Vec<_>>(),
            })
        };
        say!("{v}");
    } else if results.len() > 1 {
        say!("partial order (non-overlapping 95% intervals; lower < higher):");
        if pairs.is_empty() {
            say!("  none: every pair of intervals overlaps (more samples narrow them)");
        }
        for &(a, b) in &pairs {
            say!("  {} < {}", ms[a].circuit, ms[b].circuit);
        }
    }
    if let Some(path) = &args.picture {
        std::fs::write(path, order::svg(&ms)).map_err(|e| {
            Failure::BadInput(format!("{}: cannot write the picture: {e}", path.display()))
        })?;
    }
    Ok(())
}
