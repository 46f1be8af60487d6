//! The Monte Carlo estimate: draw samples of a circuit's space in parallel, judge each by its
//! specification, and estimate the fraction that functions correctly with a 95 % Wilson interval,
//! overall and per robot model.
//!
//! Sample `i` of a run seeded `s` is seeded [`sample_seed(s, i)`](crate::seed::sample_seed) and
//! its model is [`Models::for_sample(i)`](crate::model::Models::for_sample): nothing depends on
//! which thread runs it or how many there are, so `jobs` changes the wall time and nothing else.
//! The simulated world is not `Send` (its runner shares the robots' cores by `Rc`), so each task
//! builds its own from the seed.

use rayon::prelude::*;

use crate::model::{Model, Models};
use crate::seed::sample_seed;
use crate::spaces::{Circuit, Trial};
use crate::wilson::{Estimate, wilson95};

/// The models a measurement relocates to by default: the ring robots, TOMMY and LILY, on which
/// the report ran the reorientation experiments behind Figure 10. CAMEL is the relocation axis
/// measured on request (`Models::Any`, or `Models::One(Model::Camel)`): mobot-circuits ports
/// align to its blade but not push-track (see its `tests/portability.rs`).
pub const DEFAULT_MODELS: Models = Models::Ring;

/// What to measure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Options {
    /// Samples to draw (≥ 1).
    pub samples: u64,
    /// Threads to run them on (≥ 1).
    pub jobs: usize,
    /// The run seed.
    pub seed: u64,
    /// The robot models relocated to.
    pub models: Models,
}

/// One judged sample.
#[derive(Clone, Debug, PartialEq)]
pub struct Sample {
    /// Its index in the run.
    pub index: u64,
    /// Its seed.
    pub seed: u64,
    /// Its robot model.
    pub model: Model,
    /// What it measured.
    pub trial: Trial,
}

/// A circuit's measured fraction.
#[derive(Clone, Debug, PartialEq)]
pub struct Measurement {
    /// The circuit.
    pub circuit: Circuit,
    /// What was asked for.
    pub options: Options,
    /// Every sample, in index order.
    pub samples: Vec<Sample>,
    /// The fraction that functioned correctly, with its 95 % interval.
    pub estimate: Estimate,
    /// The same per model, in [`Models::members`] order.
    pub per_model: Vec<(Model, Estimate)>,
}

/// Why a measurement could not be made.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum MeasureError {
    /// `samples` was 0.
    NoSamples,
    /// `jobs` was 0.
    NoJobs,
    /// The thread pool could not be built.
    Pool(String),
}

impl std::fmt::Display for MeasureError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MeasureError::NoSamples => f.write_str("samples must be at least 1"),
            MeasureError::NoJobs => f.write_str("jobs must be at least 1"),
            MeasureError::Pool(e) => write!(f, "could not start the thread pool: {e}"),
        }
    }
}

impl std::error::Error for MeasureError {}

/// Runs sample `index` of `circuit` under `options` (on the calling thread).
pub fn sample(circuit: Circuit, options: &Options, index: u64) -> Sample {
    let seed = sample_seed(options.seed, index);
    let model = options.models.for_sample(index);
    Sample {
        index,
        seed,
        model,
        trial: circuit.sample(seed, model),
    }
}

/// Measures `circuit`: `options.samples` samples on a pool of `options.jobs` threads.
pub fn measure(circuit: Circuit, options: &Options) -> Result<Measurement, MeasureError> {
    if options.samples == 0 {
        return Err(MeasureError::NoSamples);
    }
    if options.jobs == 0 {
        return Err(MeasureError::NoJobs);
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(options.jobs)
        .build()
        .map_err(|e| MeasureError::Pool(e.to_string()))?;
    // One sample per task (`with_max_len(1)`): samples differ a lot in cost, so let idle
    // threads steal them one at a time. `collect` keeps index order.
    let indices: Vec<u64> = (0..options.samples).collect();
    let samples: Vec<Sample> = pool.install(|| {
        indices
            .into_par_iter()
            .with_max_len(1)
            .map(|i| sample(circuit, options, i))
            .collect()
    });
    Ok(summarise(circuit, *options, samples))
}

/// The estimates of a set of judged samples.
pub fn summarise(circuit: Circuit, options: Options, samples: Vec<Sample>) -> Measurement {
    let count = |model: Option<Model>| {
        let of = samples
            .iter()
            .filter(|s| model.is_none_or(|m| s.model == m));
        let (n, k) = of.fold((0, 0), |(n, k), s| (n + 1, k + s.trial.success as u64));
        wilson95(k, n)
    };
    let estimate = count(None).expect("at least one sample");
    let per_model = options
        .models
        .members()
        .iter()
        .filter_map(|&m| count(Some(m)).map(|e| (m, e)))
        .collect();
    Measurement {
        circuit,
        options,
        samples,
        estimate,
        per_model,
    }
}
