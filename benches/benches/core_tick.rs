//! `core_tick`: one control tick of a robot core on the mock bus: a program pushing with a
//! motion whose termination predicate composes three predicates, a bumper poller and a button
//! action, all behind the write-through cache. After criterion's estimate it prints the median and
//! p99 of 200,000 single ticks timed one by one (see BENCHMARKS.md).

use std::cell::Cell;
use std::hint::black_box;
use std::pin::pin;
use std::time::Instant;

use criterion::Criterion;
use mobot_core::bus::{BumperMask, Color};
use mobot_core::mock::MockBus;
use mobot_core::units::{ButtonId, LedId, Seconds, SonarId};
use mobot_core::{or, MotionStatus, Robot, Tasks};

/// Changes the mock's sensors as a world would, so every predicate and the button do real work.
fn world_step(robot: &Robot<MockBus>, tick: u32) {
    robot.with_bus(|b| {
        let m = b.inner_mut();
        m.advance(Seconds(0.01));
        m.bumpers = if tick % 97 < 3 { BumperMask(1 << 3) } else { BumperMask::NONE };
        m.sonar[2] = Some(if tick % 131 < 2 { 250.0 } else { 2000.0 });
        m.buttons = u32::from(tick % 500 < 5);
    });
}

/// Builds the robot's three tasks and hands a tick function to `f`.
fn with_core(f: impl FnOnce(&Robot<MockBus>, &mut dyn FnMut(u32))) {
    let robot = Robot::new(MockBus::new());
    let r = &robot;
    let bumpers = Cell::new(BumperMask::NONE);
    let mut program = pin!(async {
        loop {
            let until = or(
                |_: &MotionStatus| !bumpers.get().is_empty(),
                or(
                    |_: &MotionStatus| r.read_sonar(SonarId(2)).ok().flatten().is_some_and(|d| d.0 < 300.0),
                    |s: &MotionStatus| s.distance > 200.0,
                ),
            );
            r.translate().vel(400.0).until(until).await?;
        }
        #[allow(unreachable_code)]
        Ok::<(), mobot_core::MotionError<core::convert::Infallible>>(())
    });
    let mut poller = pin!(async {
        loop {
            bumpers.set(r.read_bumpers()?);
            r.next_tick().await;
        }
        #[allow(unreachable_code)]
        Ok::<(), core::convert::Infallible>(())
    });
    let mut action = pin!(r.set_button_action(ButtonId(0), || async {
        r.set_led(LedId(1), Color::Green)?;
        r.sleep(Seconds(0.05)).await
    }));
    let mut tasks: Tasks<'_, 3> = Tasks::new();
    tasks.spawn(program.as_mut()).expect("capacity 3");
    tasks.spawn(poller.as_mut()).expect("capacity 3");
    tasks.spawn(action.as_mut()).expect("capacity 3");
    let mut tick = |n: u32| {
        world_step(r, n);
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
                world_step(r, n)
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
    percentiles();
}
