"""The exceptions of mobot: one tree under :class:`MobotError`."""

from __future__ import annotations

from typing import Any


class MobotError(Exception):
    """Root of every error mobot raises (but :class:`Cancelled`)."""


class InvalidArgument(MobotError, ValueError):
    """A bad argument (NaN, infinite or negative speed, unknown model or shape, ...).

    The message names the argument; ``.argument`` holds its name.
    """

    def __init__(self, message: str, argument: str | None = None) -> None:
        super().__init__(message)
        self.argument = argument


class UnknownName(MobotError, KeyError):
    """No robot, object or module of that name."""

    def __str__(self) -> str:  # KeyError would quote the whole message
        return str(self.args[0]) if self.args else ""


class Impediment(MobotError):
    """The impediment detector fired and nothing trapped it (report Figure 17, Example 2).

    The robot's motors were stopped. ``.robot`` is the robot's name, ``.motion`` is
    ``"translate"`` or ``"rotate"`` and ``.status`` the motion's last status.
    """

    def __init__(self, message: str, robot: str, motion: str, status: Any) -> None:
        super().__init__(message)
        self.robot = robot
        self.motion = motion
        self.status = status


class ModuleReset(MobotError):
    """The wheelbase reset during a motion (footnote 10): the cache wrote its parameters back,
    but the motion did not complete. ``.robot``, ``.motion`` and ``.status`` as for
    :class:`Impediment`."""

    def __init__(self, message: str, robot: str, motion: str, status: Any) -> None:
        super().__init__(message)
        self.robot = robot
        self.motion = motion
        self.status = status


class AxisBusy(MobotError):
    """Another motion of the same robot already drives that axis."""


class SimulationError(MobotError):
    """The physics blew up, or the world was used in a way it cannot be (e.g. from a thread
    that is neither its own nor one of its programs')."""


class Cancelled(BaseException):
    """Raised inside a program when its run is being stopped (another program failed, Ctrl-C,
    or the run ended). Not a :class:`MobotError`: like ``KeyboardInterrupt`` it should not be
    caught by ``except Exception``."""
