//! Resource accounting in the sense of the report's information invariants (section 3,
//! \[Don95\]): for each circuit, what it senses, what it communicates, what it remembers and how
//! much it computes, measured by running it in the simulator, not declared.
//!
//! Each circuit runs in a short seeded scene of its own ([`measure`]) on a robot whose bus is a
//! [`CountingBus`] over the simulator's, and, for the communicating variant, over a
//! [`MemoryLink`] pair. The figures:
//!
//! - **sensors** and **actuators**: the bus capabilities ([`Capability`]) called at least once
//!   while the circuit ran, including the calls mobot-core's motions make on its behalf (every
//!   motion reads its axis's encoder, the bumpers and the clock at every tick, Figure 13). Not
//!   counted as sensing: the wheelbase's reset counter (module health, read by the write-through
//!   cache) and the bus's fixed geometry (switch and sonar counts and bearings).
//! - **bits**: bits sent over a link by all the scene's robots, and per second of simulated
//!   time. Zero for every protocol of the report: none has a link.
//! - **state**: `core::mem::size_of_val` of the circuit's future (the `async fn` called with its
//!   arguments, before its first poll), in bytes: the state machine that is everything kept
//!   across control ticks (the locals live at its largest suspension point, its arguments, the
//!   references it holds). Not counted: the robot's core (bus handle, write-through cache,
//!   defaults, event log), shared by every circuit, and the bytes of the arguments' referents
//!   (parameters, the path), which are the circuit's configuration, not its state.
//! - **computation per tick**: bus calls (after the write-through cache, so the calls that
//!   reach the modules; link sends and receives included) and predicate evaluations per control
//!   tick of one robot, mean and max over the ticks it ran. A predicate evaluation is one
//!   motion's combined termination predicate (the system's stall and done checks ORed with the
//!   circuit's `'until`, Figure 13), which mobot-core evaluates once per active motion per tick,
//!   right after reading that motion's axis status; it is counted as those status reads. No wall
//!   time: the figures are counts, the same on any machine.

use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::convert::Infallible;
use std::fmt;
use std::future::Future;
use std::rc::Rc;

use mobot_circuits::graph::{Capability, CapabilitySet, CircuitGraph, VertexKind};
use mobot_circuits::link::{Link, MESSAGE_BITS, Message};
use mobot_circuits::{
    AlignParams, AsyncOnlineParams, GrazeParams, Path, PushParams, PushTrackParams, PusherParams,
    PusherSteererParams, Rng, Role, Shift, Slide, SpinParams, SteerParams, TwoMCommunicatingParams,
    TwoMThetaParams, align, async_online, graze, prim_push, push_track, pusher, pusher_steerer,
    spin, spr, steer, steerer, two_m_communicating, two_m_theta,
};
use mobot_core::bus::{
    Axis, AxisStatus, BumperMask, BumperRing, BumperShape, Buttons, Clock, Color, Drive, ErrorType,
    Leds, Odometry, Param, Pose as CorePose, SonarRing, Wheelbase,
};
use mobot_core::units::{ButtonId, Degrees, Instant, LedId, Millimetres, SonarId, SwitchId};
use mobot_core::{MotionError, MotionStatus, Robot};
use mobot_sim::runner::{RobotId, Runner};
use mobot_sim::{
    COUCH_SIZE, ObjectSpec, Pose, ROBOT_DIAMETER, RobotSpec, Shape, SimBus, World, WorldConfig,
};

/// A bus that counts every call it forwards to `inner`, per capability.
///
/// Counting can be paused ([`CountingBus::set_counting`]), so a scene can bring a robot to
/// where a circuit starts (e.g. push-track to the end of a face before spin) without counting
/// that part.
#[derive(Debug)]
pub struct CountingBus<B> {
    inner: B,
    counting: bool,
    calls: [u64; Capability::COUNT],
    health: u64,
    geometry: Cell<u64>,
}

impl<B> CountingBus<B> {
    /// Counts the calls to `inner`, from now on.
    pub fn new(inner: B) -> Self {
        CountingBus {
            inner,
            counting: true,
            calls: [0; Capability::COUNT],
            health: 0,
            geometry: Cell::new(0),
        }
    }

    /// Starts (`true`) or pauses counting.
    pub fn set_counting(&mut self, on: bool) {
        self.counting = on;
    }

    /// Whether it counts now.
    pub fn counting(&self) -> bool {
        self.counting
    }

    /// Calls to capability `c` so far.
    pub fn calls(&self, c: Capability) -> u64 {
        self.calls[c.index()]
    }

    /// Every capability called at least once.
    pub fn used(&self) -> CapabilitySet {
        Capability::ALL
            .into_iter()
            .filter(|c| self.calls(*c) > 0)
            .fold(CapabilitySet::EMPTY, CapabilitySet::with)
    }

    /// Every call that reached the bus: capabilities, reset-counter reads and geometry queries.
    pub fn total_calls(&self) -> u64 {
        self.calls.iter().sum::<u64>() + self.health + self.geometry.get()
    }

    /// Axis-status reads: one per motion predicate evaluation.
    pub fn status_reads(&self) -> u64 {
        self.calls(Capability::TranslationEncoder) + self.calls(Capability::RotationEncoder)
    }

    /// The bus it counts for.
    pub fn inner(&self) -> &B {
        &self.inner
    }

    fn count(&mut self, c: Capability) {
        if self.counting {
            self.calls[c.index()] += 1;
        }
    }

    fn count_geometry(&self) {
        if self.counting {
            self.geometry.set(self.geometry.get() + 1);
        }
    }
}

fn servo(axis: Axis) -> Capability {
    match axis {
        Axis::Translation => Capability::TranslationServo,
        Axis::Rotation => Capability::RotationServo,
    }
}

impl<B: ErrorType> ErrorType for CountingBus<B> {
    type Error = B::Error;
}

impl<B: Wheelbase> Wheelbase for CountingBus<B> {
    fn write_param(&mut self, param: Param, value: f32) -> Result<(), B::Error> {
        self.count(servo(param.axis));
        self.inner.write_param(param, value)
    }
    fn start(&mut self, axis: Axis, drive: Drive) -> Result<(), B::Error> {
        self.count(servo(axis));
        self.inner.start(axis, drive)
    }
    fn stop(&mut self, axis: Axis) -> Result<(), B::Error> {
        self.count(servo(axis));
        self.inner.stop(axis)
    }
    fn status(&mut self, axis: Axis) -> Result<AxisStatus, B::Error> {
        self.count(match axis {
            Axis::Translation => Capability::TranslationEncoder,
            Axis::Rotation => Capability::RotationEncoder,
        });
        self.inner.status(axis)
    }
    fn reset_count(&mut self) -> Result<u32, B::Error> {
        if self.counting {
            self.health += 1;
        }
        self.inner.reset_count()
    }
}

impl<B: BumperRing> BumperRing for CountingBus<B> {
    fn switch_count(&self) -> u8 {
        self.count_geometry();
        self.inner.switch_count()
    }
    fn switch_bearing(&self, id: SwitchId) -> Degrees {
        self.count_geometry();
        self.inner.switch_bearing(id)
    }
    fn bumper_shape(&self) -> BumperShape {
        self.count_geometry();
        self.inner.bumper_shape()
    }
    fn read_bumpers(&mut self) -> Result<BumperMask, B::Error> {
        self.count(Capability::Bumpers);
        self.inner.read_bumpers()
    }
}

impl<B: SonarRing> SonarRing for CountingBus<B> {
    fn sonar_count(&self) -> u8 {
        self.count_geometry();
        self.inner.sonar_count()
    }
    fn sonar_bearing(&self, id: SonarId) -> Degrees {
        self.count_geometry();
        self.inner.sonar_bearing(id)
    }
    fn read_sonar(&mut self, id: SonarId) -> Result<Option<Millimetres>, B::Error> {
        self.count(Capability::Sonar);
        self.inner.read_sonar(id)
    }
}

impl<B: Odometry> Odometry for CountingBus<B> {
    fn odometry(&mut self) -> Result<CorePose, B::Error> {
        self.count(Capability::Odometry);
        self.inner.odometry()
    }
}

impl<B: Buttons> Buttons for CountingBus<B> {
    fn button_count(&self) -> u8 {
        self.count_geometry();
        self.inner.button_count()
    }
    fn is_pressed(&mut self, id: ButtonId) -> Result<bool, B::Error> {
        self.count(Capability::Buttons);
        self.inner.is_pressed(id)
    }
}

impl<B: Leds> Leds for CountingBus<B> {
    fn led_count(&self) -> u8 {
        self.count_geometry();
        self.inner.led_count()
    }
    fn set_led(&mut self, id: LedId, color: Color) -> Result<(), B::Error> {
        self.count(Capability::Leds);
        self.inner.set_led(id, color)
    }
}

impl<B: Clock> Clock for CountingBus<B> {
    fn now(&mut self) -> Result<Instant, B::Error> {
        self.count(Capability::Clock);
        self.inner.now()
    }
}

/// What one end of a [`MemoryLink`] has done.
#[derive(Debug, Default)]
pub struct LinkCounter {
    /// Messages the link took from this end.
    pub sent: Cell<u64>,
    /// Messages this end received.
    pub received: Cell<u64>,
    /// `receive` calls (with or without a message).
    pub receives: Cell<u64>,
    /// `send` calls (taken or dropped).
    pub sends: Cell<u64>,
}

impl LinkCounter {
    /// Bits sent from this end.
    pub fn bits(&self) -> u64 {
        self.sent.get() * MESSAGE_BITS
    }

    /// Send and receive calls.
    pub fn calls(&self) -> u64 {
        self.sends.get() + self.receives.get()
    }

    /// The link capabilities used.
    pub fn used(&self) -> CapabilitySet {
        let mut s = CapabilitySet::EMPTY;
        if self.sends.get() > 0 {
            s = s.with(Capability::LinkSend);
        }
        if self.receives.get() > 0 {
            s = s.with(Capability::LinkReceive);
        }
        s
    }
}

/// One end of an in-memory link between two robots of one simulation: a queue each way,
/// shared by the two robots' tasks (the runner polls them in turn on one thread), delivering a
/// message from the next poll of the partner on, in order; a full queue drops the message.
#[derive(Debug)]
pub struct MemoryLink {
    outbox: Rc<RefCell<VecDeque<Message>>>,
    inbox: Rc<RefCell<VecDeque<Message>>>,
    capacity: usize,
    counter: Rc<LinkCounter>,
}

impl MemoryLink {
    /// Two connected ends, each queue holding at most `capacity` messages.
    pub fn pair(capacity: usize) -> (MemoryLink, MemoryLink) {
        let (a, b) = (Rc::default(), Rc::default());
        let end = |outbox: &Rc<RefCell<VecDeque<Message>>>, inbox: &Rc<_>| MemoryLink {
            outbox: outbox.clone(),
            inbox: Rc::clone(inbox),
            capacity,
            counter: Rc::default(),
        };
        (end(&a, &b), end(&b, &a))
    }

    /// This end's counter (shared: it stays readable after the end moves into a task).
    pub fn counter(&self) -> Rc<LinkCounter> {
        self.counter.clone()
    }
}

impl Link for MemoryLink {
    fn send(&mut self, message: &Message) -> bool {
        let c = &self.counter;
        c.sends.set(c.sends.get() + 1);
        let mut q = self.outbox.borrow_mut();
        if q.len() >= self.capacity {
            return false;
        }
        q.push_back(*message);
        c.sent.set(c.sent.get() + 1);
        true
    }

    fn receive(&mut self) -> Option<Message> {
        let c = &self.counter;
        c.receives.set(c.receives.get() + 1);
        let m = self.inbox.borrow_mut().pop_front();
        if m.is_some() {
            c.received.set(c.received.get() + 1);
        }
        m
    }

    fn bits_sent(&self) -> u64 {
        self.counter.bits()
    }
}

/// A mean and a maximum over control ticks.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PerTick {
    /// Mean per tick.
    pub mean: f64,
    /// Most in one tick.
    pub max: u64,
}

/// One circuit's resources, as measured in its scene.
#[derive(Clone, Debug, PartialEq)]
pub struct Resources {
    /// The circuit's name.
    pub circuit: &'static str,
    /// Sensing capabilities it called.
    pub sensors: CapabilitySet,
    /// Acting capabilities it called.
    pub actuators: CapabilitySet,
    /// Bits sent over links by all the scene's robots.
    pub bits: u64,
    /// The same per second of simulated time the circuit ran.
    pub bits_per_second: f64,
    /// `size_of_val` of one robot's circuit future, bytes (the largest, if robots differ).
    pub state_bytes: usize,
    /// Bus and link calls per control tick of one robot.
    pub calls: PerTick,
    /// Motion predicate evaluations per control tick of one robot.
    pub predicates: PerTick,
    /// Robot-ticks measured (ticks while counting, summed over the measured robots).
    pub ticks: u64,
    /// How many robots ran it.
    pub robots: usize,
    /// Simulated seconds the scene ran.
    pub seconds: f64,
}

/// A circuit name that is not one of [`CircuitGraph::names`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UnknownCircuit(pub String);

impl fmt::Display for UnknownCircuit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "unknown circuit `{}`; the circuits are: ", self.0)?;
        for (i, n) in CircuitGraph::names().enumerate() {
            if i > 0 {
                f.write_str(", ")?;
            }
            f.write_str(n)?;
        }
        Ok(())
    }
}

impl std::error::Error for UnknownCircuit {}

/// A robot program's core on a counting bus.
pub type Counted = Robot<CountingBus<SimBus>>;

type Done = Result<(), MotionError<Infallible>>;

/// One measured robot: its core, its link end's counter, its future's size.
struct Probe {
    id: RobotId,
    robot: Rc<Counted>,
    link: Option<Rc<LinkCounter>>,
    state: Rc<Cell<usize>>,
    last_calls: u64,
    last_status: u64,
}

impl Probe {
    fn totals(&self) -> (u64, u64) {
        let link = self.link.as_ref().map_or(0, |l| l.calls());
        self.robot
            .with_bus(|b| (b.inner().total_calls() + link, b.inner().status_reads()))
    }

    fn used(&self) -> CapabilitySet {
        let link = self
            .link
            .as_ref()
            .map_or(CapabilitySet::EMPTY, |l| l.used());
        self.robot.with_bus(|b| b.inner().used()).union(link)
    }

    fn counting(&self) -> bool {
        self.robot.with_bus(|b| b.inner().counting())
    }
}

/// Records the size of a circuit's future, then hands it on to be awaited.
fn sized<F: Future>(future: F, into: &Cell<usize>) -> F {
    into.set(std::mem::size_of_val(&future));
    future
}

/// A scene being measured: the runner, its measured robots, and how long it may run.
struct Scene {
    run: Runner,
    probes: Vec<Probe>,
    limit: f64,
}

impl Scene {
    fn new(seed: u64, limit: f64) -> Scene {
        let world = World::new(WorldConfig {
            seed,
            ..WorldConfig::default()
        })
        .expect("the default world config is valid");
        Scene {
            run: Runner::new(world, CONTROL_HZ).expect("100 Hz divides the physics rate"),
            probes: Vec::new(),
            limit,
        }
    }

    fn add_box(&mut self, size: [f64; 2], mass: f64, pose: Pose) {
        let spec = ObjectSpec::new(
            Shape::Box {
                width: size[0],
                depth: size[1],
            },
            mass,
        );
        self.add_object(&spec, pose);
    }

    fn add_object(&mut self, spec: &ObjectSpec, pose: Pose) {
        self.run
            .world_mut()
            .add_object("object", spec, pose)
            .expect("the scene's object fits");
    }

    fn add_robot(&mut self, pose: Pose) -> RobotId {
        let n = self.run.robots().count();
        self.run
            .add_robot(&format!("tommy{n}"), &RobotSpec::tommy(), pose)
            .expect("the scene's robot fits")
    }

    /// Runs `program` on `id` over a counting bus, measured; `link` is its link end's counter.
    fn spawn<F, Fut>(&mut self, id: RobotId, link: Option<Rc<LinkCounter>>, program: F)
    where
        F: FnOnce(Rc<Counted>, Rc<Cell<usize>>) -> Fut,
        Fut: Future<Output = Done> + 'static,
    {
        let bus = self
            .run
            .core(id)
            .expect("the robot exists")
            .with_bus(|c| c.inner().clone());
        let robot = Rc::new(Robot::new(CountingBus::new(bus)));
        let state = Rc::new(Cell::new(0));
        let fut = program(robot.clone(), state.clone());
        self.run.spawn(id, move |_| fut).expect("the robot exists");
        self.probes.push(Probe {
            id,
            robot,
            link,
            state,
            last_calls: 0,
            last_status: 0,
        });
    }

    /// Ticks until every task ended or the time limit, sampling each counting robot's calls per
    /// tick.
    fn measure(mut self, circuit: &'static str) -> Resources {
        let (mut calls, mut preds, mut ticks) = (Samples::default(), Samples::default(), 0u64);
        let mut counted_seconds = 0.0;
        // Until every measured robot's program ended (the others may go on for ever), or the
        // time limit.
        while self.run.world().time() < self.limit
            && !self.probes.iter().all(|p| ended(&self.run, p.id))
        {
            // A robot counts this tick if it counted at its start or end and is still running.
            let run = &self.run;
            let counting: Vec<bool> = self
                .probes
                .iter()
                .map(|p| p.counting() && !ended(run, p.id))
                .collect();
            self.run.tick().expect("the simulation steps");
            let mut any = false;
            for (p, was) in self.probes.iter_mut().zip(counting) {
                let (c, s) = p.totals();
                if was || (p.counting() && !ended(&self.run, p.id)) {
                    calls.add(c - p.last_calls);
                    preds.add(s - p.last_status);
                    ticks += 1;
                    any = true;
                }
                (p.last_calls, p.last_status) = (c, s);
            }
            if any {
                counted_seconds += 1.0 / CONTROL_HZ;
            }
        }
        let used = self
            .probes
            .iter()
            .fold(CapabilitySet::EMPTY, |s, p| s.union(p.used()));
        let bits: u64 = self
            .probes
            .iter()
            .filter_map(|p| p.link.as_ref())
            .map(|l| l.bits())
            .sum();
        Resources {
            circuit,
            sensors: used.of_kind(VertexKind::Sensor),
            actuators: used.of_kind(VertexKind::Actuator),
            bits,
            bits_per_second: if counted_seconds > 0.0 {
                bits as f64 / counted_seconds
            } else {
                0.0
            },
            state_bytes: self.probes.iter().map(|p| p.state.get()).max().unwrap_or(0),
            calls: calls.per_tick(),
            predicates: preds.per_tick(),
            ticks,
            robots: self.probes.len(),
            seconds: self.run.world().time(),
        }
    }
}

/// The scenes' control rate, Hz.
const CONTROL_HZ: f64 = 100.0;

/// Whether the measured task of `id` (its last) has ended.
fn ended(run: &Runner, id: RobotId) -> bool {
    run.exits(id)
        .ok()
        .and_then(|e| e.last().copied())
        .is_some_and(|e| e.is_some())
}

#[derive(Default)]
struct Samples {
    sum: u64,
    n: u64,
    max: u64,
}

impl Samples {
    fn add(&mut self, x: u64) {
        self.sum += x;
        self.n += 1;
        self.max = self.max.max(x);
    }

    fn per_tick(&self) -> PerTick {
        PerTick {
            mean: if self.n == 0 {
                0.0
            } else {
                self.sum as f64 / self.n as f64
            },
            max: self.max,
        }
    }
}

const R: f64 = ROBOT_DIAMETER / 2.0;

/// Square against the rear face (at x = −depth/2) of a box at the origin, `y` along it.
fn behind(depth: f64, y: f64) -> Pose {
    Pose {
        x: -depth / 2.0 - R - 0.0005,
        y,
        theta: 0.0,
    }
}

fn pause(r: &Counted) {
    r.with_bus(|c| c.inner_mut().set_counting(false));
}

fn resume(r: &Counted) {
    r.with_bus(|c| c.inner_mut().set_counting(true));
}

/// 2Mθ's experiment (crates/circuits/tests/two_m_theta.rs): a 1200 mm face, 20 kg, two robots
/// ±300 mm off its middle, centre of friction `cof` m to their left.
fn two_m_scene(seed: u64, cof: f64, limit: f64) -> (Scene, [RobotId; 2]) {
    let mut s = Scene::new(seed, limit);
    let mut spec = ObjectSpec::new(
        Shape::Box {
            width: 0.6,
            depth: 1.2,
        },
        20.0,
    );
    spec.floor_friction = 0.5;
    spec.cof_offset = [0.0, cof];
    s.add_object(&spec, Pose::default());
    let left = s.add_robot(behind(0.6, 0.3));
    let right = s.add_robot(behind(0.6, -0.3));
    (s, [left, right])
}

fn two_m_push() -> PushParams {
    PushParams {
        vel: 80.0,
        accel: 100.0,
        torque: 70.0,
    }
}

/// Measures `circuit`'s resources in its scene, seeded by `seed`.
pub fn measure(circuit: &str, seed: u64) -> Result<Resources, UnknownCircuit> {
    let graph = CircuitGraph::by_name(circuit).ok_or_else(|| UnknownCircuit(circuit.into()))?;
    let name = graph.name;
    let scene = match name {
        // From 30° off the normal of a face it cannot move, 300 mm away (tests/align.rs).
        "align" => {
            let mut s = Scene::new(seed, 30.0);
            s.add_box([0.6, 1.5], 200.0, Pose::default());
            let id = s.add_robot(Pose {
                x: -0.3 - 0.3 - R,
                y: 0.1,
                theta: 30f64.to_radians(),
            });
            s.spawn(id, None, move |r, state| async move {
                let mut rng = Rng::new(seed);
                let p = AlignParams::default();
                sized(align(&r, &p, &mut rng), &state).await?;
                Ok(())
            });
            s
        }
        // Square behind a 20 kg box, push it 500 mm.
        "prim-push" => {
            let mut s = Scene::new(seed, 20.0);
            s.add_box([0.6, 1.2], 20.0, Pose::default());
            let id = s.add_robot(behind(0.6, 0.0));
            s.spawn(id, None, move |r, state| async move {
                let p = PushParams::default();
                let until = |st: &MotionStatus| st.distance >= 500.0;
                sized(prim_push(&r, &p, until), &state).await?;
                Ok(())
            });
            s
        }
        // Off the middle (Figure 5), so the face turns and align's rotation servo works.
        "spr" => {
            let mut s = Scene::new(seed, 20.0);
            s.add_box([0.6, 1.2], 20.0, Pose::default());
            let id = s.add_robot(behind(0.6, 0.25));
            s.spawn(id, None, move |r, state| async move {
                let (p, a) = (PushParams::default(), AlignParams::default());
                let until = |st: &MotionStatus| st.distance >= 800.0;
                sized(spr(&r, &p, &a, until), &state).await?;
                Ok(())
            });
            s
        }
        // One push-track along the rear face of a 20 kg box (tests/spin.rs's scene).
        "push-track" => {
            let mut s = Scene::new(seed, 60.0);
            s.add_box([0.6, 1.2], 20.0, Pose::default());
            let id = s.add_robot(behind(0.6, 0.0));
            s.spawn(id, None, move |r, state| async move {
                let mut rng = Rng::new(seed);
                let p = PushTrackParams::default();
                sized(push_track(&r, &p, &mut rng), &state).await?;
                Ok(())
            });
            s
        }
        // Push-track to the end of the face (not counted), then spin (counted).
        "spin" => {
            let mut s = Scene::new(seed, 90.0);
            s.add_box([0.6, 1.2], 20.0, Pose::default());
            let id = s.add_robot(behind(0.6, 0.3));
            s.spawn(id, None, move |r, state| async move {
                let mut rng = Rng::new(seed);
                let (t, p) = (PushTrackParams::default(), SpinParams::default());
                pause(&r);
                push_track(&r, &t, &mut rng).await?;
                resume(&r);
                sized(spin(&r, Slide::Left, &p), &state).await?;
                Ok(())
            });
            s
        }
        // Push-track into a 500 kg box until the impediment (not counted), then graze
        // (tests/graze.rs's scene).
        "graze" => {
            let mut s = Scene::new(seed, 90.0);
            s.add_box([0.6, 2.0], 500.0, Pose::default());
            let id = s.add_robot(behind(0.6, -0.3));
            s.spawn(id, None, move |r, state| async move {
                let mut rng = Rng::new(seed);
                let (t, p) = (PushTrackParams::default(), GrazeParams::default());
                pause(&r);
                push_track(&r, &t, &mut rng).await?;
                resume(&r);
                sized(graze(&r, t.slide, t.angle, &p), &state).await?;
                Ok(())
            });
            s
        }
        // A Steerer on the leading face and a Pusher (measured for "pusher") on the trailing
        // face of a 20 kg box (tests/pusher_steerer_scene), 1.5 m straight.
        "steer" | "steerer" | "pusher" => {
            let mut s = Scene::new(seed, if name == "pusher" { 20.0 } else { 40.0 });
            let mut spec = ObjectSpec::new(
                Shape::Box {
                    width: 0.6,
                    depth: 0.8,
                },
                20.0,
            );
            spec.floor_friction = 0.5;
            s.add_object(&spec, Pose::default());
            let x = 0.3 + R + 0.0005;
            let front = s.add_robot(Pose {
                x,
                y: 0.0,
                theta: std::f64::consts::PI,
            });
            // 60 mm off the middle and 8° off square, so its align turns (tests/steer.rs places
            // it 50-120 mm off).
            let rear = s.add_robot(Pose {
                theta: 8f64.to_radians(),
                ..behind(0.6, 0.06)
            });
            let start = CorePose {
                x: Millimetres((x * 1000.0) as f32),
                y: Millimetres(0.0),
                heading: Degrees(180.0),
            };
            let x0 = start.x.0;
            let path = Path::new(&[[x0, 0.0], [x0 + 1500.0, 0.0]]).expect("two points");
            let sp = SteerParams {
                start,
                ..SteerParams::default()
            };
            let pp = PusherParams {
                seed,
                ..PusherParams::default()
            };
            let steering = move |r: Rc<Counted>, state: Rc<Cell<usize>>| async move {
                if name == "steer" {
                    sized(steer(&r, &path, &sp), &state).await?;
                } else {
                    sized(steerer(&r, &path, &sp), &state).await?;
                }
                Ok(())
            };
            let pushing = move |r: Rc<Counted>, state: Rc<Cell<usize>>| async move {
                sized(pusher(&r, &pp), &state).await?;
                Ok(())
            };
            if name == "pusher" {
                s.spawn(rear, None, pushing);
                // The Steerer runs unmeasured, on the simulator's own core.
                s.run
                    .spawn(front, move |r| async move {
                        steerer(&r, &path, &sp).await.map(|_| ())
                    })
                    .expect("the robot exists");
            } else {
                s.spawn(front, None, steering);
                s.run
                    .spawn(
                        rear,
                        move |r| async move { pusher(&r, &pp).await.map(|_| ()) },
                    )
                    .expect("the robot exists");
            }
            s
        }
        // One leg of role trading: the Steerer steers 1 m, holds, pushes; the Pusher stalls,
        // yields, is pushed back and takes the Steerer's role; both measured.
        "pusher-steerer" => {
            let mut s = Scene::new(seed, 60.0);
            let mut spec = ObjectSpec::new(
                Shape::Box {
                    width: 0.6,
                    depth: 0.8,
                },
                20.0,
            );
            spec.floor_friction = 0.5;
            s.add_object(&spec, Pose::default());
            let x = 0.3 + R + 0.0005;
            let front = s.add_robot(Pose {
                x,
                y: 0.0,
                theta: std::f64::consts::PI,
            });
            let rear = s.add_robot(behind(0.6, 0.0));
            let x0 = (x * 1000.0) as f32;
            let plan = [Path::new(&[[x0, 0.0], [x0 + 1000.0, 0.0]]).expect("two points")];
            for (id, at, first) in [
                (front, [x0, 180.0], Role::Steerer),
                (rear, [-x0, 0.0], Role::Pusher),
            ] {
                let p = PusherSteererParams {
                    steer: SteerParams {
                        start: CorePose {
                            x: Millimetres(at[0]),
                            y: Millimetres(0.0),
                            heading: Degrees(at[1]),
                        },
                        ..SteerParams::default()
                    },
                    pusher: PusherParams {
                        seed,
                        ..PusherParams::default()
                    },
                    ..PusherSteererParams::default()
                };
                s.spawn(id, None, move |r, state| async move {
                    sized(pusher_steerer(&r, &plan, first, &p), &state).await?;
                    Ok(())
                });
            }
            s
        }
        // 2Mθ's experiment, centre of friction 180 mm left (beyond the pair's window, so the
        // robots step), 30 s.
        "two-m-theta" => {
            let (mut s, ids) = two_m_scene(seed, 0.18, 30.0);
            for (i, id) in ids.into_iter().enumerate() {
                s.spawn(id, None, move |r, state| async move {
                    let p = TwoMThetaParams {
                        push: two_m_push(),
                        seed: mobot_sim::programs::robot_seed(seed, i),
                        ..TwoMThetaParams::default()
                    };
                    sized(two_m_theta(&r, &p, |_| {}), &state).await?;
                    Ok(())
                });
            }
            s
        }
        // The same scene, the robots talking over an in-memory link.
        "two-m-communicating" => {
            let (mut s, [left, right]) = two_m_scene(seed, 0.18, 30.0);
            let (a, b) = MemoryLink::pair(64);
            for (id, mut link, place) in [(left, a, Shift::Left), (right, b, Shift::Right)] {
                let counter = link.counter();
                s.spawn(id, Some(counter), move |r, state| async move {
                    let p = TwoMCommunicatingParams {
                        base: TwoMThetaParams {
                            push: two_m_push(),
                            ..TwoMThetaParams::default()
                        },
                        ..TwoMCommunicatingParams::default()
                    };
                    sized(
                        two_m_communicating(&r, &mut link, place, &p, |_| {}),
                        &state,
                    )
                    .await?;
                    Ok(())
                });
            }
            s
        }
        // Two robots on opposite long faces of the couch, 40 s.
        "async-online" => {
            let mut s = Scene::new(seed, 40.0);
            s.add_object(&ObjectSpec::new(Shape::Couch, 25.0), Pose::default());
            let off = COUCH_SIZE[1] / 2.0 + R + 0.001;
            let a = s.add_robot(Pose {
                x: -0.4,
                y: -off,
                theta: 90f64.to_radians(),
            });
            let b = s.add_robot(Pose {
                x: 0.4,
                y: off,
                theta: -90f64.to_radians(),
            });
            for (i, id) in [a, b].into_iter().enumerate() {
                s.spawn(id, None, move |r, state| async move {
                    let p = AsyncOnlineParams {
                        seed: seed.wrapping_mul(31).wrapping_add(i as u64),
                        ..AsyncOnlineParams::default()
                    };
                    sized(async_online(&r, &p), &state).await?;
                    Ok(())
                });
            }
            s
        }
        _ => unreachable!("every graph has a scene: {name}"),
    };
    Ok(scene.measure(name))
}

/// Every circuit's resources, in [`CircuitGraph::names`] order.
pub fn measure_all(seed: u64) -> Vec<Resources> {
    CircuitGraph::names()
        .map(|n| measure(n, seed).expect("every name has a scene"))
        .collect()
}

/// The capabilities' names, comma-separated ("-" for none).
pub fn names(set: CapabilitySet) -> String {
    let v: Vec<&str> = set.iter().map(Capability::name).collect();
    if v.is_empty() {
        "-".into()
    } else {
        v.join(", ")
    }
}

/// The table, one row per circuit, as text.
pub fn table(rows: &[Resources]) -> String {
    use std::fmt::Write;
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{:<20} {:>6} {:>8} {:>6} {:>13} {:>13}  sensors read | actuators driven",
        "circuit", "bits", "bit/s", "state", "calls/tick", "preds/tick"
    );
    let _ = writeln!(
        out,
        "{:<20} {:>6} {:>8} {:>6} {:>13} {:>13}",
        "", "", "", "bytes", "mean (max)", "mean (max)"
    );
    for r in rows {
        let _ = writeln!(
            out,
            "{:<20} {:>6} {:>8.1} {:>6} {:>7.2} ({:>3}) {:>7.2} ({:>3})  {} | {}",
            r.circuit,
            r.bits,
            r.bits_per_second,
            r.state_bytes,
            r.calls.mean,
            r.calls.max,
            r.predicates.mean,
            r.predicates.max,
            names(r.sensors),
            names(r.actuators)
        );
    }
    out
}
