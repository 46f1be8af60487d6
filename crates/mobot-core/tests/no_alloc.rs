//! The core never allocates: a counting global allocator watches 100,000 ticks of a robot core
//! running a motion with three composed predicates, the write-through cache and three tasks.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::pin::pin;

use mobot_core::mock::MockBus;
use mobot_core::testing::Workload;
use mobot_core::{Robot, Tasks};

struct Counting;

thread_local! {
    // Const-initialised without a destructor, so reading them never allocates.
    static ARMED: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

#[allow(unsafe_code)]
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if ARMED.try_with(Cell::get).unwrap_or(false) {
            let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        }
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if ARMED.try_with(Cell::get).unwrap_or(false) {
            let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// Counts the allocations this thread makes inside `f`.
fn allocations_in(f: impl FnOnce()) -> u64 {
    ALLOCATIONS.with(|n| n.set(0));
    ARMED.with(|a| a.set(true));
    f();
    ARMED.with(|a| a.set(false));
    ALLOCATIONS.with(Cell::get)
}

#[test]
fn the_counter_sees_allocations() {
    // The control: without it, zero below could mean a blind counter.
    let n = allocations_in(|| drop(std::hint::black_box(vec![1u8; 64])));
    assert!(n >= 1);
}

#[test]
fn a_hundred_thousand_ticks_allocate_nothing() {
    let robot = Robot::new(MockBus::new());
    let work = Workload::default();
    let mut program = pin!(work.program(&robot));
    let mut poller = pin!(work.poller(&robot));
    let mut action = pin!(work.action(&robot));
    let mut tasks: Tasks<'_, 3> = Tasks::new();
    tasks.spawn(program.as_mut()).unwrap();
    tasks.spawn(poller.as_mut()).unwrap();
    tasks.spawn(action.as_mut()).unwrap();

    let n = allocations_in(|| {
        for tick in 0..100_000u32 {
            Workload::world_step(&robot, tick);
            tasks.tick();
            while robot.pop_event().is_some() {}
        }
    });
    assert_eq!(n, 0, "the core allocated {n} times");
    // And it did the work: many motions ended by each predicate, the button acted.
    assert!(work.motions.get() > 1000, "{} motions", work.motions.get());
    assert!(work.presses.get() >= 150, "{} presses", work.presses.get());
    assert_eq!(tasks.running(), 3);
    let stats = robot.bus_stats();
    assert!(stats.writes_skipped > stats.writes_sent * 100, "{stats:?}");
}

#[test]
fn compliant_motions_allocate_nothing() {
    let robot = Robot::new(MockBus::new());
    let mut ended = 0u32;
    let n = allocations_in(|| {
        for i in 0..1000u32 {
            // Braked and free in turn, each ended by its predicate after a few ticks.
            let level = if i % 2 == 0 { 40.0 } else { 0.0 };
            let m = robot
                .translate()
                .compliant(level)
                .until(|s: &mobot_core::MotionStatus| s.ticks >= 3);
            let mut m = pin!(m);
            for _ in 0..10 {
                robot.with_bus(|b| b.inner_mut().advance(mobot_core::units::Seconds(0.01)));
                let waker = std::task::Waker::noop();
                let mut cx = std::task::Context::from_waker(waker);
                if std::future::Future::poll(m.as_mut(), &mut cx).is_ready() {
                    ended += 1;
                    break;
                }
            }
            while robot.pop_event().is_some() {}
        }
    });
    assert_eq!(n, 0, "the core allocated {n} times");
    assert_eq!(ended, 1000);
}
