"""Figure 13 of the report: the translate examples, in Python.

Each row of the figure is one program run on LILY; the table printed shows what the motion
returned, how far the robot went (ground truth) and its top speed. Run:

    python crates/pybind/examples/figure_13.py
"""

from __future__ import annotations

import math
from typing import Any, Callable

import numpy as np

import mobot

#: Figure 13's *threshold*: stop when sonar 2 sees something nearer than this (mm).
THRESHOLD = 500.0


def scene(wall_at: float | None = None, left_wall_from: float | None = None, seed: int = 0):
    """LILY at the origin facing +x; optionally a wall across her path at x = `wall_at` and a
    wall on her left (y = 400 mm) from x = `left_wall_from` on."""
    w = mobot.World(seed=seed)
    r = w.add_robot("lily", model="lily")
    if wall_at is not None:
        w.add_wall("ahead", start=(wall_at, -1500), end=(wall_at, 1500), thickness=100)
    if left_wall_from is not None:
        w.add_wall("left", start=(left_wall_from, 400), end=(5000, 400), thickness=100)
    return w, r


def translate(r: mobot.Robot) -> Any:
    # (translate): indeterminate distance, default velocity, ends on (impediment?)
    with r.tolerate_impediments():
        return r.translate()


def translate_by(r: mobot.Robot) -> Any:
    # (translate 'by 750)
    return r.translate(by=750)


def translate_vel(r: mobot.Robot) -> Any:
    # (translate 'vel 220)
    with r.tolerate_impediments():
        return r.translate(vel=220)


def translate_by_vel(r: mobot.Robot) -> Any:
    # (translate 'by 2000 'vel 400)
    return r.translate(by=2000, vel=400)


def translate_until_bumpers(r: mobot.Robot) -> Any:
    # (translate 'until (lambda (status) (not (zero? (read-bumpers)))))
    return r.translate(until=lambda status: r.read_bumpers() != 0)


def translate_until_sonar(r: mobot.Robot) -> Any:
    # (translate 'until (lambda (status) (> *threshold* (read-sonar 2))) 'by 640 'vel 450)
    return r.translate(
        until=lambda status: THRESHOLD > (r.read_sonar(2) or math.inf), by=640, vel=450
    )


#: The rows: (what the figure prints, the scene, the program).
ROWS: list[tuple[str, dict[str, float], Callable[[mobot.Robot], Any]]] = [
    ("(translate)", {"wall_at": 1500}, translate),
    ("(translate 'by 750)", {}, translate_by),
    ("(translate 'vel 220)", {"wall_at": 1500}, translate_vel),
    ("(translate 'by 2000 'vel 400)", {}, translate_by_vel),
    ("(translate 'until (not (zero? (read-bumpers))))", {"wall_at": 1500}, translate_until_bumpers),
    ("(translate 'until (> *threshold* (read-sonar 2)) 'by 640 'vel 450)", {}, translate_until_sonar),
    (
        "  ... with a wall on the left from x = 100 mm",
        {"left_wall_from": 100},
        translate_until_sonar,
    ),
]


def top_speed(track: np.ndarray, window: float = 0.1) -> float:
    """The largest speed (mm/s) over `window` seconds of a trajectory (rows t, x, y, heading)."""
    n = max(1, int(round(window / float(track[1, 0] - track[0, 0]))))
    d = np.hypot(track[n:, 1] - track[:-n, 1], track[n:, 2] - track[:-n, 2])
    return float(d.max() / (track[n, 0] - track[0, 0]))


def run_row(scene_args: dict[str, float], program: Callable[[mobot.Robot], Any], seed: int = 0):
    """Runs one row; returns (the motion's result, distance travelled mm, top speed mm/s)."""
    w, r = scene(seed=seed, **scene_args)
    out: dict[str, Any] = {}

    def prog(robot: mobot.Robot) -> None:
        out["result"] = program(robot)

    res = w.run({"lily": prog}, timeout=60)
    track = res.trajectories["lily"]
    return out["result"], float(track[-1, 1] - track[0, 1]), top_speed(track)


def main() -> None:
    print(f"{'example':70} {'returned':>11} {'distance':>9} {'top speed':>10}")
    for label, scene_args, program in ROWS:
        result, distance, speed = run_row(scene_args, program)
        print(f"{label:70} {result!r:>11} {distance:7.0f}mm {speed:6.0f}mm/s")


if __name__ == "__main__":
    main()
