"""Figure 17 of the report: three examples of impediment handling, at the REPL.

A motion called from the world's own thread outside a run advances the world until it ends,
as the report's `Lily>` prompt did. Run:

    python crates/pybind/examples/figure_17.py
"""

from __future__ import annotations

from typing import Any

import mobot


def scene(seed: int = 0):
    """LILY at the origin facing a wall 1 m ahead."""
    w = mobot.World(seed=seed)
    lily = w.add_robot("lily", model="lily")
    w.add_wall("wall", start=(1000, -1500), end=(1000, 1500), thickness=100)
    return w, lily


def example_1(lily: mobot.Robot) -> Any:
    """Move until the bumpers detect a collision."""
    return lily.translate(until=lambda s: lily.read_bumpers() != 0)


def example_2(lily: mobot.Robot) -> mobot.Impediment:
    """Move forever, monitoring the motor current against a threshold: the wall stalls the
    motors, the default handler stops them and raises (the report's debugger)."""
    try:
        lily.translate()
    except mobot.Impediment as e:
        return e
    raise AssertionError("the wall did not stop LILY")


def example_3(lily: mobot.Robot) -> Any:
    """Expected collisions can be trapped: the motion returns "impediment"."""
    with lily.tolerate_impediments():
        return lily.translate()


def main() -> None:
    print("Lily> (translate 'until (lambda (s) (not (zero? (read-bumpers)))))")
    print(example_1(scene()[1]))
    print("Lily> (translate)")
    e = example_2(scene()[1])
    print(f"Error: Impediment\n      {e.motion}\n      {e.status.distance:.0f}")
    print("Lily> (tolerate-impediments (translate))")
    print(repr(example_3(scene()[1])))


if __name__ == "__main__":
    main()
