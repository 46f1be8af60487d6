"""The report's protocols, run from Rust (mobot-circuits): each is a program ``program(robot)``
for ``World.run`` that runs for ever (the Steerer ends at its path's end).

``async_online`` and the others run with the Rust defaults; ``async_online_with(**settings)``
and the like return such a program with settings of your own, keywords named as the Rust
``*Params`` fields (nested ones as dicts), checked at that call::

    w.run({"lily": mobot.protocols.async_online_with(cone=0, track={"angle": 30})})

Each robot's random choices are seeded from the world's seed and the robot's place, as
``mobot run`` seeds a scenario's programs.
"""

from __future__ import annotations

from typing import Any, Callable, Sequence

from ._mobot import CORNER_RADIUS, Robot, _check_params

__all__ = [
    "two_m_theta",
    "two_m_theta_with",
    "async_online",
    "async_online_with",
    "pusher",
    "pusher_with",
    "steerer",
    "CORNER_RADIUS",
]

Program = Callable[[Robot], Any]


def _with(name: str, params: dict[str, Any]) -> Program:
    _check_params(name, params)

    def program(r: Robot) -> None:
        r._circuit(name, params=params)

    program.__name__ = program.__qualname__ = name.replace("-", "_")
    return program


def two_m_theta(r: Robot) -> None:
    """Protocol 2Mθ (Figure 12): straight-line pushing without communication."""
    r._circuit("two-m-theta")


def two_m_theta_with(**params: Any) -> Program:
    """Protocol 2Mθ with settings ``TwoMThetaParams`` (push={...}, tolerance, settle, grace,
    rearm, back_off, step, turn_vel, turn_accel, move_vel, approach={...}, halve_on_reversal,
    min_step, fine, bracket={vel, accel, reach}, probes, probe_push, probe_wait,
    fine_tolerance, stall_backoff); each robot's seed is its own, as for ``mobot run``."""
    return _with("two-m-theta", params)


def async_online(r: Robot) -> None:
    """ASYNC-ONLINE: reorienting an object by push-track, spin and graze."""
    r._circuit("async-online")


def async_online_with(**params: Any) -> Program:
    """ASYNC-ONLINE with settings ``AsyncOnlineParams`` (track={...}, cone, cone_ticks,
    spin={...}, graze={...}, regraze_along, regraze, clear_angle, seek, seek_wait, seek_reach, seek_spread, seek_scans,
    seek_beam, seek_extent, seek_join, seek_bump, retrack: 0 holds the heading for the whole push
    as the report's push-track does)."""
    return _with("async-online", params)


def pusher(r: Robot) -> None:
    """The Pusher of Pusher/Steerer: align, then align ∥ prim-push, for ever."""
    r._circuit("pusher")


def pusher_with(**params: Any) -> Program:
    """The Pusher with settings ``PusherParams`` (push={...}, align={...})."""
    return _with("pusher", params)


def steerer(
    path: Sequence[tuple[float, float]],
    corner_radius: float | None = CORNER_RADIUS,
    **params: Any,
) -> Program:
    """The Steerer of Pusher/Steerer, following `path` (mm), with settings ``SteerParams``
    (lookahead, retarget_ticks, rotate_vel, rotate_accel, end_tolerance, window): returns its
    program. As in scenario files, the path's corners are rounded to arcs of `corner_radius` mm
    (``mobot.protocols.CORNER_RADIUS``, 2 m: the tightest bend the pair is tested on), and a
    corner too sharp for that raises ``InvalidArgument`` naming its point when the program
    starts; ``corner_radius=None`` follows the points as drawn."""
    points = list(path)
    _check_params("steer", params)

    def program(r: Robot) -> Any:
        return r._circuit("steer", path=points, corner_radius=corner_radius, params=params)

    return program
