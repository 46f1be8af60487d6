//! `mobot resources [--json] [--seed S] [CIRCUIT...]`: the resource table of the report's
//! information invariants (sensors read, bits communicated, retained state, computation per
//! tick), measured by running each circuit in its scene on a counting bus (see
//! `mobot_supermodularity::resources` for exactly what is counted).

use clap::Args;
use mobot_supermodularity::resources::{self, Resources};
use serde_json::{Value, json};

use super::Failure;
use super::out::{out, say};

/// The arguments of `mobot resources`.
#[derive(Args, Debug)]
pub struct ResourcesArgs {
    /// Only these circuits (default: all of them).
    pub circuits: Vec<String>,
    /// The scenes' seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print the table as JSON: an object with a `circuits` array, one row per circuit.
    #[arg(long)]
    pub json: bool,
}

/// Measures and prints.
pub fn resources(args: &ResourcesArgs) -> Result<(), Failure> {
    let rows: Vec<Resources> = if args.circuits.is_empty() {
        resources::measure_all(args.seed)
    } else {
        // Check every name before running anything.
        for name in &args.circuits {
            super::graph::find(name)?;
        }
        args.circuits
            .iter()
            .map(|n| resources::measure(n, args.seed).map_err(|e| Failure::BadInput(e.to_string())))
            .collect::<Result<_, _>>()?
    };
    if args.json {
        let rows: Vec<Value> = rows.iter().map(row).collect();
        say!("{}", json!({ "seed": args.seed, "circuits": rows }));
    } else {
        out(format_args!("{}", resources::table(&rows)));
    }
    Ok(())
}

fn row(r: &Resources) -> Value {
    let names = |s: mobot_circuits::graph::CapabilitySet| -> Vec<&str> {
        s.iter().map(|c| c.name()).collect()
    };
    json!({
        "circuit": r.circuit,
        "sensors": names(r.sensors),
        "actuators": names(r.actuators),
        "bits": r.bits,
        "bits_per_second": r.bits_per_second,
        "state_bytes": r.state_bytes,
        "calls_per_tick": { "mean": r.calls.mean, "max": r.calls.max },
        "predicates_per_tick": { "mean": r.predicates.mean, "max": r.predicates.max },
        "robot_ticks": r.ticks,
        "robots": r.robots,
        "sim_time_s": r.seconds,
    })
}
