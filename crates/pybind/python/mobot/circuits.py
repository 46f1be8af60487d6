"""The report's circuits, run from Rust (mobot-circuits) on a robot. Each blocks its program
(or, at the prompt, advances the world) until the circuit ends, and returns its outcome.

Settings are keywords named as the Rust ``*Params`` fields (see the mobot-circuits docs), with
the Rust defaults for those not given; a nested settings struct is a dict of its fields::

    mobot.circuits.push_track(r, angle=20, slide="right", push={"vel": 120})

An unknown keyword is a ``TypeError`` naming it; a NaN, infinite or negative number a
``ValueError`` naming it (``push.vel`` when nested).
"""

from __future__ import annotations

from typing import Any, Literal, Sequence

from ._mobot import Robot

__all__ = ["align", "push_track", "spin", "graze", "prim_push", "steer"]


def align(r: Robot, **params: Any) -> str:
    """``(align)`` (Figure 8): square the front pair onto the face; "square" or "failed".
    Settings: ``AlignParams`` (approach_vel, press, rotate_vel, tries, reacquires, back_off,
    reacquire_turn, reach, centre, centre_vel, press_vel, press_torque)."""
    return r._circuit("align", params=params)  # type: ignore[no-any-return]


def push_track(r: Robot, **params: Any) -> str:
    """``(push-track)`` = align ; prim-push at `angle`°: "contact_break" or "impediment".
    Settings: ``PushTrackParams`` (angle, slide, break_ticks, clear, blade_margin, push={...},
    align={...})."""
    return r._circuit("push-track", params=params)  # type: ignore[no-any-return]


def spin(r: Robot, slid: Literal["left", "right"] = "left", **params: Any) -> bool:
    """``(spin)`` after sliding off a face toward `slid`: whether contact was reacquired.
    Settings: ``SpinParams`` (clear, turn, retry_turn, retries, align={...})."""
    return r._circuit("spin", slid=slid, params=params)  # type: ignore[no-any-return]


def graze(
    r: Robot, slid: Literal["left", "right"] = "left", from_normal: float = 0.0, **params: Any
) -> str:
    """``(graze)`` from a stalled push-track that slid toward `slid`, `from_normal` degrees
    off the face normal: "recontact" or "passed_end". Settings: ``GrazeParams`` (back_off,
    skim, angle, vel, rotate_vel, overshoot, near, jump, corner_ticks, sonar_bearing)."""
    return r._circuit(  # type: ignore[no-any-return]
        "graze", slid=slid, from_normal=from_normal, params=params
    )


def prim_push(r: Robot, **params: Any) -> str:
    """``(prim-push)``: push until the force limit stalls it ("impediment"). Settings:
    ``PushParams`` (vel, accel, torque)."""
    return r._circuit("prim-push", params=params)  # type: ignore[no-any-return]


def steer(r: Robot, path: Sequence[tuple[float, float]], **params: Any) -> dict[str, Any]:
    """``(steer path)``: follow `path` (mm) with the translation compliant; returns the end
    pose and the largest distance from the path. Settings: ``SteerParams`` (lookahead,
    retarget_ticks, rotate_vel, rotate_accel, end_tolerance, window)."""
    return r._circuit("steer", path=list(path), params=params)  # type: ignore[no-any-return]
