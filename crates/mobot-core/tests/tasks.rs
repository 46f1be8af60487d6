//! Lightweight tasks: fixed order, sleeping, pollers, signals and locks, button actions,
//! parallel composition, capacity.

mod common;

use core::cell::Cell;
use core::pin::pin;

use common::{advance, mock, robot};
use mobot_core::bus::{Axis, BumperMask, Color};
use mobot_core::mock::MockBus;
use mobot_core::tasks::{Either, Full, Lock, Signal, TaskState, join, race};
use mobot_core::units::{ButtonId, LedId, Seconds};
use mobot_core::{MotionError, Outcome, Robot, Tasks};

/// The control loop: advance the world, then poll every task once.
fn run<const N: usize>(
    r: &Robot<MockBus>,
    tasks: &mut Tasks<'_, N>,
    ticks: u32,
    mut between: impl FnMut(u32),
) {
    for tick in 0..ticks {
        if tick > 0 {
            advance(r);
        }
        between(tick);
        tasks.tick();
    }
}

#[test]
fn tasks_are_polled_once_per_tick_in_a_fixed_order() {
    let r = robot();
    let log = Cell::new([0u8; 12]);
    let len = Cell::new(0usize);
    let record = |id: u8| {
        let mut l = log.get();
        if len.get() < l.len() {
            l[len.get()] = id;
            len.set(len.get() + 1);
            log.set(l);
        }
    };
    let worker = |id: u8| {
        let (r, record) = (&r, &record);
        async move {
            for _ in 0..4 {
                record(id);
                r.next_tick().await;
            }
        }
    };
    let (mut a, mut b, mut c) = (pin!(worker(1)), pin!(worker(2)), pin!(worker(3)));
    let mut tasks: Tasks<'_, 3> = Tasks::new();
    tasks.spawn(a.as_mut()).unwrap();
    tasks.spawn(b.as_mut()).unwrap();
    tasks.spawn(c.as_mut()).unwrap();
    run(&r, &mut tasks, 4, |_| {});
    assert_eq!(log.get(), [1, 2, 3, 1, 2, 3, 1, 2, 3, 1, 2, 3]);
}

#[test]
fn capacity_overflow_is_an_error_not_a_panic() {
    let r = robot();
    let (mut a, mut b, mut c) = (
        pin!(r.sleep(Seconds(1.0))),
        pin!(r.sleep(Seconds(1.0))),
        pin!(r.sleep(Seconds(1.0))),
    );
    let mut tasks: Tasks<'_, 2> = Tasks::new();
    assert!(tasks.spawn(a.as_mut()).is_ok());
    assert!(tasks.spawn(b.as_mut()).is_ok());
    assert_eq!(tasks.spawn(c.as_mut()).err(), Some(Full { capacity: 2 }));
    assert_eq!(tasks.running(), 2);
}

#[test]
fn a_finished_slot_can_be_reaped_and_reused() {
    let r = robot();
    let mut a = pin!(r.sleep(Seconds(0.05)));
    let mut b = pin!(r.sleep(Seconds(0.05)));
    let mut tasks: Tasks<'_, 1> = Tasks::new();
    let id = tasks.spawn(a.as_mut()).unwrap();
    run(&r, &mut tasks, 10, |_| {});
    assert_eq!(tasks.state(id), Some(TaskState::Finished(Ok(()))));
    assert_eq!(tasks.reap(id), Some(Ok(())));
    assert!(tasks.spawn(b.as_mut()).is_ok());
}

#[test]
fn sleep_waits_on_the_robot_clock() {
    let r = robot();
    let (ticks, out) = common::finish(&r, pin!(r.sleep(Seconds(0.5))), 1000).unwrap();
    assert_eq!(out, Ok(()));
    assert_eq!(ticks, 50, "0.5 s at 100 Hz");
}

#[test]
fn a_bumper_poller_updates_a_variable_the_program_reads() {
    // Section 6.2.3: "a function which, when a bumper button is pressed, simply updates a global
    // dynamic variable. The polling process then reads this variable."
    let r = robot();
    let bumpers = Cell::new(BumperMask::NONE);
    let mut poller = pin!(async {
        loop {
            bumpers.set(r.read_bumpers()?);
            r.next_tick().await;
        }
        #[allow(unreachable_code)]
        Ok::<(), core::convert::Infallible>(())
    });
    let mut program = pin!(async { r.translate().until(|_| !bumpers.get().is_empty()).await });
    let mut tasks: Tasks<'_, 2> = Tasks::new();
    tasks.spawn(poller.as_mut()).unwrap();
    let prog = tasks.spawn(program.as_mut()).unwrap();
    run(&r, &mut tasks, 300, |t| {
        if t == 120 {
            mock(&r, |m| m.bumpers = BumperMask(0b1000));
        }
    });
    assert_eq!(tasks.state(prog), Some(TaskState::Finished(Ok(()))));
    let pos = mock(&r, |m| m.axis(Axis::Translation).position);
    // The poller runs before the program in each tick, so the program stops in the tick the
    // switch closed, 1.2 s in, still accelerating at Figure 14's 225 mm/s²: x = a t² / 2.
    let expected = 0.5 * 225.0 * 1.2f32 * 1.2;
    assert!(
        (pos - expected).abs() < 3.0,
        "stopped at {pos}, expected {expected}"
    );
}

#[test]
fn a_signal_hands_a_value_between_tasks() {
    let r = robot();
    let sig: Signal<u32> = Signal::new();
    let got = Cell::new(None);
    let mut sender = pin!(async {
        r.sleep(Seconds(0.3)).await?;
        sig.signal(7);
        Ok::<(), MotionError<core::convert::Infallible>>(())
    });
    let mut receiver = pin!(async { got.set(Some((sig.wait().await, r.now().unwrap()))) });
    let mut tasks: Tasks<'_, 2> = Tasks::new();
    tasks.spawn(receiver.as_mut()).unwrap();
    tasks.spawn(sender.as_mut()).unwrap();
    run(&r, &mut tasks, 100, |_| {});
    let (v, at) = got.get().expect("received");
    assert_eq!(v, 7);
    // The receiver runs before the sender in each tick, so it sees the value one tick later.
    assert_eq!(at.0, 310_000);
}

#[test]
fn a_lock_makes_the_second_task_wait() {
    let r = robot();
    let lock = Lock::new(0u32);
    let b_got_it_at = Cell::new(None);
    let mut a = pin!(async {
        let mut g = lock.lock().await;
        *g += 1;
        r.sleep(Seconds(0.2)).await?;
        drop(g);
        Ok::<(), MotionError<core::convert::Infallible>>(())
    });
    let mut b = pin!(async {
        r.next_tick().await;
        let mut g = lock.lock().await;
        *g += 10;
        b_got_it_at.set(Some(r.now().unwrap()));
    });
    let mut tasks: Tasks<'_, 2> = Tasks::new();
    tasks.spawn(a.as_mut()).unwrap();
    tasks.spawn(b.as_mut()).unwrap();
    run(&r, &mut tasks, 50, |_| {});
    assert_eq!(*lock.try_lock().unwrap(), 11);
    assert!(
        b_got_it_at.get().unwrap().0 >= 200_000,
        "B waited for A's 0.2 s: {:?}",
        b_got_it_at.get()
    );
}

#[test]
fn a_button_action_runs_its_thunk_as_its_own_task() {
    let r = robot();
    let runs = Cell::new(0);
    let mut program = pin!(async { r.translate().by(1000.0).await });
    let mut action = pin!(r.set_button_action(ButtonId(1), || {
        let (r, runs) = (&r, &runs);
        async move {
            runs.set(runs.get() + 1);
            r.set_led(LedId(0), Color::Red)?;
            r.sleep(Seconds(0.2)).await?;
            Ok::<(), MotionError<core::convert::Infallible>>(r.set_led(LedId(0), Color::Off)?)
        }
    }));
    let mut tasks: Tasks<'_, 2> = Tasks::new();
    let prog = tasks.spawn(program.as_mut()).unwrap();
    let act = tasks.spawn(action.as_mut()).unwrap();
    let mut led_at_tick_110 = Color::Off;
    let mut runs_after_first_hold = 0;
    run(&r, &mut tasks, 600, |t| match t {
        // Held for 0.6 s, three times as long as the thunk: one press, one run.
        100 => mock(&r, |m| m.buttons = 0b10),
        110 => led_at_tick_110 = mock(&r, |m| m.leds[0]),
        160 => mock(&r, |m| m.buttons = 0),
        300 => {
            runs_after_first_hold = runs.get();
            mock(&r, |m| m.buttons = 0b10)
        }
        305 => mock(&r, |m| m.buttons = 0),
        _ => {}
    });
    assert_eq!(
        led_at_tick_110,
        Color::Red,
        "the thunk ran while the program moved"
    );
    assert_eq!(
        runs_after_first_hold, 1,
        "a held button is one press (edge, not level)"
    );
    assert_eq!(runs.get(), 2, "the second press ran it again");
    assert_eq!(mock(&r, |m| m.leds[0]), Color::Off, "and it finished");
    assert_eq!(
        tasks.state(prog),
        Some(TaskState::Finished(Ok(()))),
        "the program was not disturbed"
    );
    assert_eq!(
        tasks.state(act),
        Some(TaskState::Running),
        "the action waits for the next press"
    );
}

#[test]
fn a_button_held_when_the_action_is_set_is_not_a_press() {
    let r = robot();
    mock(&r, |m| m.buttons = 0b1);
    let runs = Cell::new(0);
    let mut action = pin!(r.set_button_action(ButtonId(0), || async { runs.set(runs.get() + 1) }));
    let mut tasks: Tasks<'_, 1> = Tasks::new();
    tasks.spawn(action.as_mut()).unwrap();
    let mut runs_while_held = None;
    run(&r, &mut tasks, 100, |t| match t {
        50 => {
            runs_while_held = Some(runs.get());
            mock(&r, |m| m.buttons = 0)
        }
        60 => mock(&r, |m| m.buttons = 0b1),
        _ => {}
    });
    assert_eq!(runs_while_held, Some(0));
    assert_eq!(runs.get(), 1, "released and pressed again: a press");
}

#[test]
fn join_runs_translation_and_rotation_in_parallel() {
    // SPR = align ∥ prim-push: the two axes are decoupled.
    let r = robot();
    let both = join(r.translate().by(300.0), r.rotate().by(30.0).vel(10.0));
    let (ticks, (t, o)) = common::finish(&r, pin!(both), 2000).unwrap();
    assert_eq!((t, o), (Ok(Outcome::Completed), Ok(Outcome::Completed)));
    // In parallel: the whole took about as long as the slower (3 s), not the sum.
    assert!(ticks < 400, "{ticks}");
}

#[test]
fn race_drops_the_loser_and_a_dropped_motion_stops_its_axis() {
    let r = robot();
    let out = common::finish(&r, pin!(race(r.translate(), r.sleep(Seconds(0.5)))), 1000)
        .unwrap()
        .1;
    assert!(matches!(out, Either::Right(Ok(()))));
    assert_eq!(
        mock(&r, |m| m.axis(Axis::Translation).drive),
        None,
        "the cancelled translate stopped"
    );
    assert!(!r.is_busy(Axis::Translation), "and released its axis");
}

#[test]
fn two_motions_on_one_axis_is_an_error_for_the_second() {
    let r = robot();
    let out = common::finish(
        &r,
        pin!(join(r.translate().by(100.0), r.translate().by(50.0))),
        1000,
    )
    .unwrap()
    .1;
    assert_eq!(out.0, Ok(Outcome::Completed));
    assert_eq!(out.1, Err(MotionError::AxisBusy(Axis::Translation)));
}

#[test]
fn a_loop_of_motions_ended_at_once_still_yields_every_tick() {
    // Bounded time per tick: a motion takes at least one tick even when its predicate holds at
    // once, so a program looping on such motions cannot starve the other tasks.
    let r = robot();
    let motions = Cell::new(0u32);
    let mut program = pin!(async {
        loop {
            let _ = r.translate().until(|_| true).await;
            motions.set(motions.get() + 1);
        }
    });
    let mut cx = core::task::Context::from_waker(core::task::Waker::noop());
    for _ in 0..10 {
        assert!(program.as_mut().poll(&mut cx).is_pending());
    }
    // Tick 0 starts the first motion; every later tick ends one and starts the next.
    assert_eq!(motions.get(), 9, "one motion per tick, never more");
}
