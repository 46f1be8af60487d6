//! Action cues (section 6.2.3): "when the appropriate button is pressed, the associated function
//! is executed in its own thread, concurrently with whatever other threads are running".

use core::future::Future;

use super::{TaskExit, TaskOutput};
use crate::bus::{Bus, Error};
use crate::error::MotionError;
use crate::events::Event;
use crate::robot::Robot;
use crate::units::ButtonId;

/// A task that waits for `button` to go down and then runs `thunk()` to its end, again and
/// again. A press while the thunk runs is ignored. The task ends only if the thunk or a button
/// read fails, with that fault.
///
/// Report: section 6.2.3 (`set-button-action!`).
pub async fn button_action<B, F, Fut>(robot: &Robot<B>, button: ButtonId, mut thunk: F) -> TaskExit
where
    B: Bus,
    F: FnMut() -> Fut,
    Fut: Future,
    Fut::Output: TaskOutput,
{
    let mut was_down = true; // a button held at start is not a press
    loop {
        let down = robot
            .is_pressed(button)
            .map_err(|e| MotionError::Bus(e.kind()))?;
        if down && !was_down {
            let at = robot.now().map_err(|e| MotionError::Bus(e.kind()))?;
            robot.emit(Event::ButtonPressed { at, button });
            thunk().await.into_exit()?;
        }
        was_down = down;
        robot.next_tick().await;
    }
}
