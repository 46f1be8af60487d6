//! Footnote 2's alternative to 2Mθ against 2Mθ itself, on 2Mθ's experiment
//! (tests/two_m_theta.rs, the same scene and success criterion, seeds 0-19): two TOMMYs push a
//! 1200 mm × 600 mm, 20 kg box 3 m along +x, centre of friction offset by up to ±240 mm, each
//! robot force-limited at 70 N. The communicating pair exchanges, over an in-memory link, how
//! far each point of contact has advanced along its held line of pushing, and steps toward the
//! lagging robot when the difference changes; 2Mθ reads the change of θ on its own bumpers and
//! sends nothing.
//!
//! What is asserted is what is robust: the communicating pair succeeds in at least 70 % of the
//! runs and sends bits in every run. 2Mθ is given no link at all, so that it sends nothing is
//! how it is built, not something measured. Both rates and the bits are printed.
//!
//! Rerun: `cargo test -p mobot-circuits --test two_m_communicating -- --nocapture`.
//! The figures are in `EXPERIMENTS.md`; the assertions below are the claims its rows state.

mod common;

mod two_m_scene;

use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::rc::Rc;

use mobot_circuits::{
    Link, MESSAGE_BITS, Message, TwoMCommunicatingParams, TwoMThetaParams, two_m_communicating,
    two_m_theta,
};

use two_m_scene::{Run, all_runs, print_runs, push_params, push_straight, scene};

const SEEDS: u64 = 20;

/// Messages on their way one way.
type Queue = Rc<RefCell<VecDeque<Message>>>;

/// One end of an in-memory link: a queue each way, shared by the two robots' tasks.
struct MemoryLink {
    outbox: Queue,
    inbox: Queue,
    bits: Rc<Cell<u64>>,
}

impl Link for MemoryLink {
    fn send(&mut self, message: &Message) -> bool {
        let mut q = self.outbox.borrow_mut();
        if q.len() >= 64 {
            return false;
        }
        q.push_back(*message);
        self.bits.set(self.bits.get() + MESSAGE_BITS);
        true
    }
    fn receive(&mut self) -> Option<Message> {
        self.inbox.borrow_mut().pop_front()
    }
    fn bits_sent(&self) -> u64 {
        self.bits.get()
    }
}

fn link_pair(bits: &Rc<Cell<u64>>) -> (MemoryLink, MemoryLink) {
    let (a, b): (Queue, Queue) = (Rc::default(), Rc::default());
    (
        MemoryLink {
            outbox: a.clone(),
            inbox: b.clone(),
            bits: bits.clone(),
        },
        MemoryLink {
            outbox: b,
            inbox: a,
            bits: bits.clone(),
        },
    )
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Policy {
    TwoMTheta,
    Communicating,
}

/// Seed `seed`'s 2Mθ scene with both robots running `policy`; the communicating pair talks over
/// an in-memory link.
fn run(seed: u64, policy: Policy) -> Run {
    let mut s = scene(seed);
    let shifts = Rc::new(Cell::new(0u32));
    let bits = Rc::new(Cell::new(0u64));
    let (a, b) = link_pair(&bits);
    let mut ends = [Some(a), Some(b)];
    for (k, (id, place)) in s.robots.into_iter().enumerate() {
        let count = shifts.clone();
        let base = TwoMThetaParams {
            push: push_params(),
            ..TwoMThetaParams::default()
        };
        match policy {
            Policy::TwoMTheta => s
                .run
                .spawn(id, move |r| async move {
                    two_m_theta(&r, &base, |_| count.set(count.get() + 1)).await
                })
                .unwrap(),
            Policy::Communicating => {
                let mut link = ends[k].take().unwrap();
                s.run
                    .spawn(id, move |r| async move {
                        let p = TwoMCommunicatingParams {
                            base,
                            ..TwoMCommunicatingParams::default()
                        };
                        two_m_communicating(&r, &mut link, place, &p, |_| {
                            count.set(count.get() + 1)
                        })
                        .await
                    })
                    .unwrap()
            }
        }
    }
    push_straight(seed, s, &shifts, &bits)
}

fn summarise(name: &str, runs: &[Run]) -> usize {
    print_runs(name, runs);
    let ok = runs.iter().filter(|r| r.ok()).count();
    let bits: u64 = runs.iter().map(|r| r.bits).sum();
    let secs: f64 = runs.iter().map(|r| r.time).sum();
    println!(
        "{name}: {ok}/{} succeed; {bits} bits sent in all ({:.0} bit/s of simulated time)",
        runs.len(),
        bits as f64 / secs
    );
    ok
}

#[test]
fn exchanging_contact_advances_pushes_straight_and_costs_bits() {
    let [silent, talking]: [Vec<Run>; 2] =
        all_runs(&[Policy::TwoMTheta, Policy::Communicating], SEEDS, run)
            .try_into()
            .unwrap();
    let a = summarise("2Mθ", &silent);
    let b = summarise("2M-communicating", &talking);
    let n = talking.len();
    let bits: u64 = talking.iter().map(|r| r.bits).sum();
    common::experiment(
        "2M communicating (footnote 2) on 2Mθ's scenes",
        n,
        b,
        &format!(
            "2Mθ's bounds; {} bits a run on average (2Mθ on the same seeds, which has no link: {a}/{n})",
            bits / n as u64
        ),
        "footnote 2: the robots could exchange sensed torques instead of using task dynamics",
    );
    assert!(
        b * 10 >= 7 * n,
        "communicating: {b}/{n} succeeded (2Mθ: {a}/{n})"
    );
    assert!(
        talking.iter().all(|r| r.bits > 0),
        "every communicating run sends bits"
    );
}
