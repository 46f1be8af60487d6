//! The command line: arguments (clap), one module per command, and the exit codes of API.md:
//! 0 success, 1 the goal was not met (or a replay diverged), 2 bad input.

mod graph;
mod json;
mod out;
mod paths;
mod progress;
mod render;
mod replay;
mod resim;
mod resources;
mod run;
mod scenarios;
mod supermodularity;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Programming teams of mobile robots that move large objects together (after MOBOT SCHEME,
/// Cornell 1996).
#[derive(Parser, Debug)]
#[command(name = "mobot", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// List the built-in scenarios: one line each, its name and what it shows.
    Scenarios,
    /// Run a scenario (a built-in's name or a .toml file) and report whether its goal was met.
    Run(run::RunArgs),
    /// Read a recording; with --verify, re-simulate it and compare.
    Replay {
        /// The recording (.mcap).
        file: PathBuf,
        /// Re-run the recorded scenario and seed and compare every message; exit 1 at the first
        /// divergence.
        #[arg(long)]
        verify: bool,
    },
    /// Draw a picture of a recording.
    Render {
        /// The recording (.mcap).
        file: PathBuf,
        /// The picture to write (.svg or .png).
        #[arg(short = 'o', long = "output", value_name = "OUT.svg|OUT.png")]
        output: PathBuf,
    },
    /// A circuit's graph (sensors, computations, actuators, data paths): DOT on stdout, or
    /// --dot / --svg files.
    Graph(graph::GraphArgs),
    /// Each circuit's resources, measured: sensors read, bits communicated, retained state,
    /// computation per tick.
    Resources(resources::ResourcesArgs),
    /// Measure the fraction of a circuit's configuration space in which it functions correctly
    /// (report section 3, Figure 10), with its 95% Wilson interval.
    Supermodularity(supermodularity::SupermodularityArgs),
}

/// How a command failed, and so the exit status.
#[derive(Debug)]
pub enum Failure {
    /// Bad input (a scenario's mistake, a missing or foreign file): exit 2.
    BadInput(String),
    /// The goal was not met, a replay diverged, or the run failed: exit 1 (the message, if any,
    /// goes to stderr).
    Failed(Option<String>),
    /// Ctrl-C (or SIGTERM, or SIGHUP) stopped the run: exit 130, as shells report SIGINT.
    Interrupted,
}

/// Parses the arguments, runs the command, and turns its result into the exit status.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Scenarios => scenarios::list(),
        Command::Run(args) => run::run(&args),
        Command::Replay { file, verify } => replay::replay(&file, verify),
        Command::Render { file, output } => render::render(&file, &output),
        Command::Graph(args) => graph::graph(&args),
        Command::Resources(args) => resources::resources(&args),
        Command::Supermodularity(args) => supermodularity::supermodularity(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::BadInput(message)) => {
            out::status(format_args!("error: {}\n", out::escaped(&message)));
            ExitCode::from(2)
        }
        Err(Failure::Failed(message)) => {
            if let Some(m) = message {
                out::status(format_args!("{}\n", out::escaped(&m)));
            }
            ExitCode::from(1)
        }
        Err(Failure::Interrupted) => ExitCode::from(130),
    }
}
