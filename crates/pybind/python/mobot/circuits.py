"""The report's circuits, run from Rust (mobot-circuits) on a robot, with their default
parameters. Each blocks its program (or, at the prompt, advances the world) until the circuit
ends, and returns its outcome."""

from __future__ import annotations

from typing import Any, Literal, Sequence

from ._mobot import Robot

__all__ = ["align", "push_track", "spin", "graze", "prim_push", "steer"]


def align(r: Robot) -> str:
    """``(align)`` (Figure 8): square the front pair onto the face; "square" or "failed"."""
    return r._circuit("align")  # type: ignore[no-any-return]


def push_track(r: Robot) -> str:
    """``(push-track)`` = align ; prim-push at 35°: "contact_break" or "impediment"."""
    return r._circuit("push-track")  # type: ignore[no-any-return]


def spin(r: Robot, slid: Literal["left", "right"] = "left") -> bool:
    """``(spin)`` after sliding off a face toward `slid`: whether contact was reacquired."""
    return r._circuit("spin", slid=slid)  # type: ignore[no-any-return]


def graze(r: Robot, slid: Literal["left", "right"] = "left", from_normal: float = 0.0) -> str:
    """``(graze)`` from a stalled push-track that slid toward `slid`, `from_normal` degrees
    off the face normal: "recontact" or "passed_end"."""
    return r._circuit("graze", slid=slid, from_normal=from_normal)  # type: ignore[no-any-return]


def prim_push(r: Robot) -> str:
    """``(prim-push)``: push until the force limit stalls it ("impediment")."""
    return r._circuit("prim-push")  # type: ignore[no-any-return]


def steer(r: Robot, path: Sequence[tuple[float, float]]) -> dict[str, Any]:
    """``(steer path)``: follow `path` (mm) with the translation compliant; returns the end
    pose and the largest distance from the path."""
    return r._circuit("steer", path=list(path))  # type: ignore[no-any-return]
