"""The report's protocols, run from Rust (mobot-circuits): each is a program ``program(robot)``
for ``World.run`` that runs for ever (the Steerer ends at its path's end)."""

from __future__ import annotations

from typing import Any, Callable, Sequence

from ._mobot import Robot

__all__ = ["two_m_theta", "async_online", "pusher", "steerer"]


def two_m_theta(r: Robot) -> None:
    """Protocol 2Mθ (Figure 12): straight-line pushing without communication."""
    r._circuit("two-m-theta")


def async_online(r: Robot) -> None:
    """ASYNC-ONLINE: reorienting an object by push-track, spin and graze."""
    r._circuit("async-online")


def pusher(r: Robot) -> None:
    """The Pusher of Pusher/Steerer: align, then align ∥ prim-push, for ever."""
    r._circuit("pusher")


def steerer(path: Sequence[tuple[float, float]]) -> Callable[[Robot], Any]:
    """The Steerer of Pusher/Steerer, following `path` (mm): returns its program."""
    points = list(path)

    def program(r: Robot) -> Any:
        return r._circuit("steer", path=points)

    return program
