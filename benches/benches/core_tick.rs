//! `core_tick`: one control tick of a robot core on the mock bus: a program pushing with a
//! motion whose termination predicate composes three predicates, a bumper poller and a button
//! action, all behind the write-through cache. After criterion's estimate it prints the median and
//! p99 of 200,000 single ticks timed one by one (see BENCHMARKS.md).

use std::hint::black_box;
use std::pin::pin;
use std::time::Instant;

use criterion::Criterion;
use mobot_core::mock::MockBus;
use mobot_core::testing::Workload;
use mobot_core::{Robot, Tasks};

/// Builds the robot's three tasks (the standard workload) and hands a tick function to `f`.
fn with_core(f: impl FnOnce(&Robot<MockBus>, &mut dyn FnMut(u32))) {
    let robot = Robot::new(MockBus::new());
    let work = Workload::default();
    let mut program = pin!(work.program(&robot));
    let mut poller = pin!(work.poller(&robot));
    let mut action = pin!(work.action(&robot));
    let mut tasks: Tasks<'_, 3> = Tasks::new();
    tasks.spawn(program.as_mut()).expect("capacity 3");
    tasks.spawn(poller.as_mut()).expect("capacity 3");
    tasks.spawn(action.as_mut()).expect("capacity 3");
    let r = &robot;
    let mut tick = |n: u32| {
        Workload::world_step(r, n);
        black_box(tasks.tick());
        while r.pop_event().is_some() {}
    };
    f(r, &mut tick);
}

fn criterion_benches(c: &mut Criterion) {
    with_core(|_, tick| {
        let mut n = 0u32;
        c.bench_function("core_tick", |b| {
            b.iter(|| {
                n = n.wrapping_add(1);
                tick(n)
            })
        });
    });
    // The mock world's own share of `core_tick`, to subtract.
    with_core(|r, _| {
        let mut n = 0u32;
        c.bench_function("core_tick/mock_world_only", |b| {
            b.iter(|| {
                n = n.wrapping_add(1);
                Workload::world_step(r, n)
            })
        });
    });
}

/// Median and p99 of single ticks, each timed on its own, less the timer's own median cost.
fn percentiles() {
    const N: usize = 200_000;
    let timer_cost = {
        let mut v: Vec<u64> = (0..10_000)
            .map(|_| {
                let t = Instant::now();
                black_box(());
                t.elapsed().as_nanos() as u64
            })
            .collect();
        v.sort_unstable();
        v[v.len() / 2]
    };
    with_core(|_, tick| {
        for n in 0..10_000 {
            tick(n); // warm up
        }
        let mut v: Vec<u64> = (0..N as u32)
            .map(|n| {
                let t = Instant::now();
                tick(n + 10_000);
                (t.elapsed().as_nanos() as u64).saturating_sub(timer_cost)
            })
            .collect();
        v.sort_unstable();
        let pct = |p: f64| v[((N as f64 * p) as usize).min(N - 1)];
        println!(
            "core_tick single ticks (n = {N}, timer cost {timer_cost} ns subtracted): median {} ns, p99 {} ns, p99.9 {} ns, max {} ns",
            pct(0.5),
            pct(0.99),
            pct(0.999),
            v[N - 1]
        );
    });
}

fn main() {
    let mut c = Criterion::default().configure_from_args();
    criterion_benches(&mut c);
    c.final_summary();
    // `cargo bench` passes --bench; `cargo test --benches` (one quick run each) does not.
    if std::env::args().any(|a| a == "--bench") {
        percentiles();
    }
}
