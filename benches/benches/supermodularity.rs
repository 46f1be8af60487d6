//! `supermodularity`: a fixed batch of align samples (its configuration space, seed 0, TOMMY
//! and LILY in turn) measured with 1 and 2 jobs side by side (see BENCHMARKS.md). Throughput is
//! samples per second; the 1 → 2 job ratio is the scaling.

use criterion::{BenchmarkId, Criterion, Throughput};
use mobot_supermodularity::measure::{DEFAULT_MODELS, Options, measure};
use mobot_supermodularity::spaces::Circuit;

/// Samples per batch: even, so two jobs split it evenly if the samples cost the same.
const BATCH: u64 = 4;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("supermodularity/align");
    g.sample_size(10);
    g.throughput(Throughput::Elements(BATCH));
    for jobs in [1usize, 2] {
        let options = Options {
            samples: BATCH,
            jobs,
            seed: 0,
            models: DEFAULT_MODELS,
        };
        g.bench_function(BenchmarkId::new("jobs", jobs), |b| {
            b.iter(|| measure(Circuit::Align, &options).expect("valid options"))
        });
    }
    g.finish();
}

criterion::criterion_group!(benches, bench);
criterion::criterion_main!(benches);
