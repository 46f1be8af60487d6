"""ASYNC-ONLINE written in Python (examples/async_online.py, every predicate a Python function)
turns the couch the protocol's way, like the Rust protocol."""

from __future__ import annotations

import async_online as proto
import mobot


def turned_in(seconds: float, seed: int) -> float:
    w = mobot.World.scenario("couch-reorient", seed=seed)
    w.run({r.name: (lambda r, i=i: proto.async_online(r, seed=i)) for i, r in enumerate(w.robots)},
          timeout=seconds)
    return w.object("couch").turned


def test_the_python_protocol_turns_the_couch_clockwise() -> None:
    # Two seeds, 120 simulated s each (the Rust protocol with the heading held, as this port
    # does, turns it 1.6-2 degrees a second).
    turns = [turned_in(120.0, seed) for seed in (0, 1)]
    print(f"ASYNC-ONLINE in Python, 120 s: couch turned {turns} degrees")
    assert all(t < -60.0 for t in turns), turns


def test_the_ring_layout_matches_the_robot() -> None:
    w = mobot.World(seed=0)
    r = w.add_robot("tommy", model="tommy")
    layout = proto.Layout(r)
    assert len(layout.bearings) == r.bumper_count
    # The front pair straddles the heading, one each side, nearest to it.
    front = [i for i in range(r.bumper_count) if layout.front >> i & 1]
    assert len(front) == 2
    assert sorted(abs(layout.bearings[i]) for i in front) == [180.0 / r.bumper_count] * 2
    assert abs(layout.bearing(layout.front)) < 1e-9
