"""What Python costs (issue 6, "Speed"), measured side by side in one run; not a test.

1. ASYNC-ONLINE on the couch-reorient scenario for the same simulated time, wall time of:
   - ``rust-cli``: the scenario under ``mobot run`` (Rust only; its own ``wall_time_s``),
   - ``rust-in-python``: ``World.scenario("couch-reorient").run()``, the scenario's own Rust
     programs stepped by the binding's run loop,
   - ``rust-protocol``: ``mobot.protocols.async_online`` given to ``w.run`` as a program,
   - ``python-loop``: the protocol written in Python, the report's three-line loop calling
     the Rust circuits (push-track; spin on a contact break, graze on an impediment),
   - ``python-predicates``: the whole protocol in Python (``examples/async_online.py``, a port
     of the Rust one): every motion's predicate a Python function, run every control tick.
   The ratios to ``rust-cli`` are the figures (goal: at most 3x for the Python program).
2. ``w.step()``: one Python call per control tick against ``w.step(n)`` (one call for n ticks),
   on an empty floor (a cheap tick, so the call's cost shows) and on the couch
   world; the difference per call is the binding's cost per ``step()``.

The predicate overhead per tick is measured by ``examples/predicate_overhead.py``. Run (after
``pip install ./crates/pybind``; the ``mobot`` command from ``cargo build --bin mobot``)::

    python3 crates/pybind/benches/python_speed.py [--sim-seconds 60] [--repeat 3] [--mobot PATH]
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import shutil
import subprocess
import sys
import time
from typing import Callable

import mobot

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"
sys.path.insert(0, str(EXAMPLES))
import async_online  # noqa: E402  (examples/async_online.py)

SCENARIO = "couch-reorient"
REPO = pathlib.Path(__file__).resolve().parents[3]


def python_loop(r: mobot.Robot) -> None:
    """ASYNC-ONLINE as the report writes it: every robot, for ever, (push-track) until a
    contact break or an impediment; (spin) round the corner after a break, (graze) along the
    face after an impediment. Both robots slide left, so both turn the couch clockwise."""
    while True:
        if mobot.circuits.push_track(r, slide="left") == "contact_break":
            mobot.circuits.spin(r, slid="left")
        else:
            mobot.circuits.graze(r, slid="left")


def python_predicates(r: mobot.Robot) -> None:
    """ASYNC-ONLINE written in Python with Python predicates (examples/async_online.py), each
    robot with its own seed."""
    async_online.async_online(r, seed=sum(map(ord, r.name)))


def timed(run: Callable[[], object]) -> float:
    t = time.perf_counter()
    run()
    return time.perf_counter() - t


def rust_cli(cmd: str, seconds: float) -> tuple[float, float]:
    """Wall seconds (the command's own figure) and how far the couch turned."""
    out = subprocess.run(
        [cmd, "run", SCENARIO, "--timeout", str(seconds), "--json", "--quiet"],
        capture_output=True,
        text=True,
    )
    if out.returncode not in (0, 1):  # 1: goal not met in the time given
        raise SystemExit(f"mobot run failed: {out.stderr}")
    summary = json.loads(out.stdout)
    return float(summary["wall_time_s"]), float(summary["objects"]["couch"]["turned"])


def in_python(programs: Callable[[mobot.Robot], object] | None, seconds: float) -> tuple[float, float]:
    """Wall seconds of the run (building the world included, as in rust-cli) and how far the
    couch turned."""
    t = time.perf_counter()
    w = mobot.World.scenario(SCENARIO)
    if programs is None:
        w.run(timeout=seconds)
    else:
        w.run({r: programs for r in w.robots}, timeout=seconds)
    return time.perf_counter() - t, w.object("couch").turned


def step_cost(make: Callable[[], mobot.World], ticks: int) -> tuple[float, float]:
    """Seconds per tick of the world `make` builds: by one ``step()`` call each, and within
    one ``step(ticks)``."""
    w = make()

    def one_call_per_tick() -> None:
        for _ in range(ticks):
            w.step()

    one_by_one = timed(one_call_per_tick) / ticks
    w = make()
    batched = timed(lambda: w.step(ticks)) / ticks
    return one_by_one, batched


def empty_floor() -> mobot.World:
    """A world whose tick costs little (no robot), so that the call's own cost shows."""
    return mobot.World(seed=0)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sim-seconds", type=float, default=60.0)
    ap.add_argument("--repeat", type=int, default=3, help="best of this many runs each")
    ap.add_argument("--mobot", help="the mobot command (default: the workspace's debug build)")
    args = ap.parse_args()
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    cmd = args.mobot or shutil.which("mobot") or str(target / "debug" / "mobot")
    if not pathlib.Path(cmd).is_file():
        raise SystemExit(f"no mobot command at {cmd}: cargo build --bin mobot, or --mobot PATH")

    t = args.sim_seconds
    runs: dict[str, Callable[[], tuple[float, float]]] = {
        "rust-cli": lambda: rust_cli(cmd, t),
        "rust-in-python": lambda: in_python(None, t),
        "rust-protocol": lambda: in_python(mobot.protocols.async_online, t),
        "python-loop": lambda: in_python(python_loop, t),
        "python-predicates": lambda: in_python(python_predicates, t),
    }
    best = {name: float("inf") for name in runs}
    turned = {}
    for _ in range(args.repeat):  # interleaved, so a busy machine slows every kind alike
        for name, run in runs.items():
            wall, turned[name] = run()
            best[name] = min(best[name], wall)
    print(f"ASYNC-ONLINE, {SCENARIO}, {t:g} simulated s, best of {args.repeat}:")
    for name, wall in best.items():
        print(
            f"  {name:17} {wall:7.3f} s wall  {t / wall:7.1f}x real time  "
            f"{wall / best['rust-cli']:5.2f}x rust-cli   couch turned {turned[name]:7.1f} deg"
        )
    for label, make, ticks in (
        ("an empty floor", empty_floor, 20000),
        (SCENARIO, lambda: mobot.World.scenario(SCENARIO), 2000),
    ):
        pairs = [step_cost(make, ticks) for _ in range(args.repeat)]
        one, batched = min(p[0] for p in pairs), min(p[1] for p in pairs)
        print(
            f"w.step() on {label}: {one * 1e6:.1f} us per call of one tick; {batched * 1e6:.1f} us "
            f"per tick within w.step({ticks}); the call's own cost {(one - batched) * 1e6:.2f} us"
        )

if __name__ == "__main__":
    main()
