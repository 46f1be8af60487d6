"""Figure 12 of the report: Protocol 2Mθ, straight-line pushing by two robots that do not
communicate, in Python. Both robots execute the same program:

    (define (1-M-theta)
      (let ((initial-angle (measure-theta)))
        (let repeat ()
          (if (positive?
               (push 'until
                 (lambda (theta)
                   (if (not (approx=? theta initial-angle))
                       (sign (- theta initial-angle))
                       #f))))
              (translate-left)
              (translate-right))
          (repeat))))

The predicate's value (the sign of the change of θ) is the motion's result. Run:

    python crates/pybind/examples/figure_12.py
"""

from __future__ import annotations

from typing import Any

import mobot

#: approx=?: θ counts as unchanged within this many degrees.
TOLERANCE = 5.0


def approx_eq(a: float, b: float) -> bool:
    return abs(a - b) <= TOLERANCE


def sign(x: float) -> int:
    return (x > 0) - (x < 0)


def push(r: mobot.Robot, until: Any) -> Any:
    """Push the face at the robot's default speed; an impediment (the partner is away) is
    trapped."""
    with r.tolerate_impediments():
        return r.translate(until=until)


def approach(r: mobot.Robot) -> Any:
    """Forward until the bumpers touch the face (at most 300 mm)."""
    with r.tolerate_impediments():
        return r.translate(vel=120, until=lambda s: r.read_bumpers() != 0 or s.distance > 300)


def translate_sideways(r: mobot.Robot, turn: float) -> None:
    """translate-left/right for a robot that drives only along its heading: back off, turn,
    step along the face, turn back and approach the face again."""
    with r.tolerate_impediments():
        r.translate(by=40, dir=-1, vel=200)
        r.rotate(by=turn, vel=90, accel=180)
        r.translate(by=100, vel=200)
        r.rotate(by=-turn, vel=90, accel=180)
    approach(r)


def translate_left(r: mobot.Robot) -> None:
    translate_sideways(r, 90)


def translate_right(r: mobot.Robot) -> None:
    translate_sideways(r, -90)


def one_m_theta(r: mobot.Robot, log: list[Any] | None = None) -> None:
    approach(r)
    initial_angle = r.measure_theta() or 0.0
    while True:
        result = push(
            r,
            until=lambda status: (
                sign(status.theta - initial_angle)
                if status.theta is not None and not approx_eq(status.theta, initial_angle)
                else False
            ),
        )
        if log is not None:
            log.append((r.name, result))
        if result == "impediment":
            continue
        if result > 0:
            translate_left(r)
        else:
            translate_right(r)


def scene(seed: int = 0, cof: tuple[float, float] = (0.0, 0.0)):
    """A 1200 mm wide, 500 mm deep box, 10 kg (centre of friction `cof` off its centre), and
    two robots behind it facing +x."""
    w = mobot.World(seed=seed)
    w.add_object(
        "box", shape="box", width=500, depth=1200, x=600, y=0, mass=10, friction=0.4, cof=cof
    )
    # Two robots that do not push at the same speed: the box turns, and θ tells them.
    w.add_robot("tommy", model="tommy", x=0, y=350).set_default("vel", 150)
    w.add_robot("lily", model="lily", x=0, y=-350).set_default("vel", 100)
    return w


def run(seed: int = 0, seconds: float = 40.0):
    """Runs Protocol 2Mθ for `seconds`; returns the world, the run's result and the log of
    push results."""
    w = scene(seed)
    log: list[Any] = []
    program = lambda r: one_m_theta(r, log)  # noqa: E731
    result = w.run({"tommy": program, "lily": program}, timeout=seconds)
    return w, result, log


def main() -> None:
    w, result, log = run()
    x, y, heading = w.object("box").pose
    print(f"after {result.time:.0f} s: box at x={x:.0f} mm, y={y:.0f} mm, heading {heading:.1f}°")
    shifts = [r for r in log if r[1] in (1, -1)]
    print(f"{len(log)} pushes, {len(shifts)} ended by a change of θ: {shifts[:8]}")


if __name__ == "__main__":
    main()
