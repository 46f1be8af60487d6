//! `mobot graph CIRCUIT [--dot FILE] [--svg FILE]`: a circuit's graph (report section 3:
//! sensors, computations and actuators as vertices, data paths as edges), as DOT on stdout, or
//! written to a DOT and/or an SVG file.

use std::path::{Path, PathBuf};

use clap::Args;
use mobot_circuits::graph::CircuitGraph;
use mobot_supermodularity::graph_svg;

use super::Failure;
use super::out::{note, out};

/// The arguments of `mobot graph`.
#[derive(Args, Debug)]
pub struct GraphArgs {
    /// The circuit (align, prim-push, push-track, spr, spin, graze, steer, two-m-theta,
    /// async-online, pusher, steerer, pusher-steerer, two-m-communicating).
    pub circuit: String,
    /// Write the graph in Graphviz DOT to this file.
    #[arg(long, value_name = "FILE")]
    pub dot: Option<PathBuf>,
    /// Write the graph as an SVG picture to this file.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

/// The graph called `name`, or bad input naming the circuits there are.
pub fn find(name: &str) -> Result<&'static CircuitGraph, Failure> {
    CircuitGraph::by_name(name).ok_or_else(|| {
        let names: Vec<&str> = CircuitGraph::names().collect();
        Failure::BadInput(format!(
            "unknown circuit `{name}`; the circuits are: {}",
            names.join(", ")
        ))
    })
}

/// Prints or writes the graph.
pub fn graph(args: &GraphArgs) -> Result<(), Failure> {
    let g = find(&args.circuit)?;
    let mut dot = String::new();
    g.write_dot(&mut dot)
        .expect("writing to a String cannot fail");
    if args.dot.is_none() && args.svg.is_none() {
        out(format_args!("{dot}"));
        return Ok(());
    }
    if let Some(path) = &args.dot {
        write(path, &dot)?;
    }
    if let Some(path) = &args.svg {
        write(path, &graph_svg::svg(g))?;
    }
    Ok(())
}

fn write(path: &Path, text: &str) -> Result<(), Failure> {
    std::fs::write(path, text)
        .map_err(|e| Failure::BadInput(format!("cannot write {}: {e}", path.display())))?;
    note!("wrote {}", path.display());
    Ok(())
}
