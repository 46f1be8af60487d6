//! The lockstep loop: a world and the cores of its robots. At every control tick each robot's
//! tasks are polled once, robot by robot in insertion order; the motor commands they wrote take
//! effect from the next physics step; then the world advances `physics_hz / control_hz` steps.
//! The runner also observes what no robot can: contact changes, and which impediments were
//! collisions (section 6.3).

use std::future::Future;
use std::pin::Pin;
use std::rc::Rc;
use std::task::{Context, Poll, Waker};

use mobot_core::Robot;
use mobot_core::events::{CollisionDetector, Event};
use mobot_core::tasks::{Task, TaskExit, TaskOutput};
use mobot_core::units::Seconds;

use crate::error::SimError;
use crate::load::Loaded;
use crate::robot::{RobotSpec, SimBus};
use crate::world::{BodyId, Pose, World};

/// An impediment is a collision when it follows a positive contact change by at most this long.
pub const COLLISION_WINDOW: Seconds = Seconds(0.3);

/// A robot's index in its runner, in insertion order.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct RobotId(pub usize);

/// A task of a robot and, once it ended, how.
type TaskSlot = (Pin<Box<dyn Task>>, Option<TaskExit>);

struct Slot {
    name: String,
    body: BodyId,
    core: Rc<Robot<SimBus>>,
    tasks: Vec<TaskSlot>,
    collisions: CollisionDetector,
}

/// What happened, with who and when: the log a recorder reads.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Logged {
    /// The robot.
    pub robot: RobotId,
    /// What.
    pub event: Event,
}

/// A world and its robots' cores, stepped in lockstep.
pub struct Runner {
    world: World,
    robots: Vec<Slot>,
    steps_per_tick: u64,
    ticks: u64,
    log: Vec<Logged>,
}

impl Runner {
    /// A runner over `world` ticking the cores at `control_hz`, which must divide the physics
    /// rate (both within [`crate::limits::rates`]).
    pub fn new(world: World, control_hz: f64) -> Result<Self, SimError> {
        let steps_per_tick = crate::limits::rates(world.config().physics_hz, control_hz)
            .map_err(|(what, reason)| SimError::InvalidArgument { what, reason })?;
        // The cores read the bumpers at each tick: sample them on the step before it.
        let mut world = world;
        world.sample_bumpers_every(steps_per_tick);
        Ok(Runner {
            world,
            robots: Vec::new(),
            steps_per_tick,
            ticks: 0,
            log: Vec::new(),
        })
    }

    /// A runner over a loaded scenario's world and robots (their programs are not spawned: the
    /// built-in programs live in `mobot-circuits`).
    pub fn from_loaded(loaded: Loaded) -> Result<Self, SimError> {
        let mut r = Runner::new(loaded.world, loaded.control_hz)?;
        for lr in loaded.robots {
            r.adopt(lr.name, lr.body, lr.bus);
        }
        Ok(r)
    }

    /// Adds a robot to the world and gives it a core.
    pub fn add_robot(
        &mut self,
        name: &str,
        spec: &RobotSpec,
        pose: Pose,
    ) -> Result<RobotId, SimError> {
        let (body, bus) = self.world.add_robot(name, spec, pose)?;
        Ok(self.adopt(name.to_string(), body, bus))
    }

    fn adopt(&mut self, name: String, body: BodyId, bus: SimBus) -> RobotId {
        self.robots.push(Slot {
            name,
            body,
            core: Rc::new(Robot::new(bus)),
            tasks: Vec::new(),
            collisions: CollisionDetector::new(COLLISION_WINDOW),
        });
        RobotId(self.robots.len() - 1)
    }

    /// Starts `program(robot)` as a task of `robot`, polled from the next tick on, after its
    /// other tasks.
    pub fn spawn<F, Fut>(&mut self, robot: RobotId, program: F) -> Result<(), SimError>
    where
        F: FnOnce(Rc<Robot<SimBus>>) -> Fut,
        Fut: Future + 'static,
        Fut::Output: TaskOutput,
    {
        let slot = self.slot_mut(robot)?;
        let task: Pin<Box<dyn Task>> = Box::pin(program(slot.core.clone()));
        slot.tasks.push((task, None));
        Ok(())
    }

    /// One control tick: every robot's tasks once, then the physics steps of one control period.
    pub fn tick(&mut self) -> Result<(), SimError> {
        let mut cx = Context::from_waker(Waker::noop());
        for slot in &mut self.robots {
            for (task, exit) in slot.tasks.iter_mut() {
                if exit.is_none() {
                    if let Poll::Ready(e) = task.as_mut().poll_task(&mut cx) {
                        *exit = Some(e);
                    }
                }
            }
        }
        self.world.step_n(self.steps_per_tick)?;
        self.ticks += 1;
        // A body beyond the valid range ends the run instead of going on with physics that
        // no longer holds (a motion there might never end).
        crate::limits::check_world(&self.world)?;
        self.observe()
    }

    /// Drains every robot's events into the log, adding contact changes and collisions.
    fn observe(&mut self) -> Result<(), SimError> {
        let at = self.world.instant();
        for (i, slot) in self.robots.iter_mut().enumerate() {
            let robot = RobotId(i);
            let contacts = self.world.contact_count(slot.body)?;
            if let Some(change) = slot.collisions.contacts(at, contacts) {
                self.log.push(Logged {
                    robot,
                    event: change,
                });
            }
            while let Some(event) = slot.core.pop_event() {
                self.log.push(Logged { robot, event });
                if let Event::Impediment { at, status } = event {
                    if let Some(collision) = slot.collisions.impediment(at, status.motion.axis()) {
                        self.log.push(Logged {
                            robot,
                            event: collision,
                        });
                    }
                }
            }
        }
        Ok(())
    }

    /// Ticks until `seconds` of simulated time have passed, or every task has ended.
    pub fn run_for(&mut self, seconds: f64) -> Result<(), SimError> {
        let end = self.world.time() + seconds;
        while self.world.time() < end - 0.5 * self.world.dt() {
            self.tick()?;
            if self.finished() {
                break;
            }
        }
        Ok(())
    }

    /// Whether every spawned task has ended (true with no tasks).
    pub fn finished(&self) -> bool {
        self.robots
            .iter()
            .all(|s| s.tasks.iter().all(|(_, e)| e.is_some()))
    }

    /// How `robot`'s tasks ended, in spawn order (`None` while running).
    pub fn exits(&self, robot: RobotId) -> Result<Vec<Option<TaskExit>>, SimError> {
        Ok(self.slot(robot)?.tasks.iter().map(|(_, e)| *e).collect())
    }

    /// The world.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The world, to change it between ticks (e.g. push a robot by hand).
    pub fn world_mut(&mut self) -> &mut World {
        &mut self.world
    }

    /// `robot`'s core, the handle its programs use.
    pub fn core(&self, robot: RobotId) -> Result<&Rc<Robot<SimBus>>, SimError> {
        Ok(&self.slot(robot)?.core)
    }

    /// `robot`'s body in the world.
    pub fn body(&self, robot: RobotId) -> Result<BodyId, SimError> {
        Ok(self.slot(robot)?.body)
    }

    /// The robot called `name`.
    pub fn find(&self, name: &str) -> Result<RobotId, SimError> {
        self.robots
            .iter()
            .position(|s| s.name == name)
            .map(RobotId)
            .ok_or_else(|| SimError::InvalidArgument {
                what: "robot",
                reason: format!("no robot is named `{name}`"),
            })
    }

    /// Every robot, in order.
    pub fn robots(&self) -> impl Iterator<Item = RobotId> + '_ {
        (0..self.robots.len()).map(RobotId)
    }

    /// Control ticks so far.
    pub fn ticks(&self) -> u64 {
        self.ticks
    }

    /// Every event so far, in order.
    pub fn log(&self) -> &[Logged] {
        &self.log
    }

    /// Takes the events logged so far.
    pub fn take_log(&mut self) -> Vec<Logged> {
        std::mem::take(&mut self.log)
    }

    fn slot(&self, robot: RobotId) -> Result<&Slot, SimError> {
        self.robots.get(robot.0).ok_or_else(|| no_robot(robot))
    }

    fn slot_mut(&mut self, robot: RobotId) -> Result<&mut Slot, SimError> {
        self.robots.get_mut(robot.0).ok_or_else(|| no_robot(robot))
    }
}

fn no_robot(robot: RobotId) -> SimError {
    SimError::InvalidArgument {
        what: "robot",
        reason: format!("no robot {}", robot.0),
    }
}
