//! The core never allocates: a counting global allocator watches 100,000 ticks of a robot core
//! running a motion with three composed predicates, the write-through cache and three tasks.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::pin::pin;

use mobot_core::bus::{BumperMask, Color};
use mobot_core::mock::MockBus;
use mobot_core::units::{ButtonId, LedId, Seconds, SonarId};
use mobot_core::{or, MotionStatus, Robot, Tasks};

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
    let bumpers = Cell::new(BumperMask::NONE);
    let (motions, presses) = (Cell::new(0u32), Cell::new(0u32));
    let r = &robot;

    // Task 1, the program: push until the bumpers touch, sonar 2 sees something near, or 200 mm.
    let mut program = pin!(async {
        loop {
            let until = or(
                |_: &MotionStatus| !bumpers.get().is_empty(),
                or(
                    |_: &MotionStatus| r.read_sonar(SonarId(2)).ok().flatten().is_some_and(|d| d.0 < 300.0),
                    |s: &MotionStatus| s.distance > 200.0,
                ),
            );
            let _ = r.translate().vel(400.0).until(until).await?;
            motions.set(motions.get() + 1);
        }
        #[allow(unreachable_code)]
        Ok::<(), mobot_core::MotionError<core::convert::Infallible>>(())
    });
    // Task 2, the bumper poller.
    let mut poller = pin!(async {
        loop {
            bumpers.set(r.read_bumpers()?);
            r.next_tick().await;
        }
        #[allow(unreachable_code)]
        Ok::<(), core::convert::Infallible>(())
    });
    // Task 3, a button action.
    let mut action = pin!(r.set_button_action(ButtonId(0), || async {
        presses.set(presses.get() + 1);
        r.set_led(LedId(1), Color::Green)?;
        r.sleep(Seconds(0.05)).await
    }));

    let mut tasks: Tasks<'_, 3> = Tasks::new();
    tasks.spawn(program.as_mut()).unwrap();
    tasks.spawn(poller.as_mut()).unwrap();
    tasks.spawn(action.as_mut()).unwrap();

    let n = allocations_in(|| {
        for tick in 0..100_000u32 {
            robot.with_bus(|b| {
                let m = b.inner_mut();
                m.advance(Seconds(0.01));
                m.bumpers = if tick % 97 < 3 { BumperMask(1 << 3) } else { BumperMask::NONE };
                m.sonar[2] = Some(if tick % 131 < 2 { 250.0 } else { 2000.0 });
                m.buttons = u32::from(tick % 500 < 5);
            });
            tasks.tick();
            while robot.pop_event().is_some() {}
        }
    });
    assert_eq!(n, 0, "the core allocated {n} times");
    // And it did the work: many motions ended by each predicate, the button acted.
    assert!(motions.get() > 1000, "{} motions", motions.get());
    assert!(presses.get() >= 150, "{} presses", presses.get());
    assert_eq!(tasks.running(), 3);
    let stats = robot.bus_stats();
    assert!(stats.writes_skipped > stats.writes_sent * 100, "{stats:?}");
}
