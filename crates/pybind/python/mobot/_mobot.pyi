"""Type stubs of the native module ``mobot._mobot`` (kept by hand, checked by mypy.stubtest)."""

from os import PathLike
from typing import Any, Callable, Literal, Mapping, Sequence, TypeAlias, final

import numpy as np
import numpy.typing as npt

__all__ = ["World", "Robot", "Tolerate", "Object", "Status", "RunResult", "scenarios"]

_Pose: TypeAlias = tuple[float, float, float]

@final
class Status:
    """A motion's status at one control tick."""

    @property
    def motion(self) -> str: ...
    @property
    def distance(self) -> float: ...
    @property
    def velocity(self) -> float: ...
    @property
    def time(self) -> float: ...
    @property
    def stalled(self) -> bool: ...
    @property
    def done(self) -> bool: ...
    @property
    def bumpers(self) -> int: ...
    @property
    def theta(self) -> float | None: ...
    @property
    def ticks(self) -> int: ...

@final
class Tolerate:
    """The context manager of ``Robot.tolerate_impediments()``."""

    def __enter__(self) -> None: ...
    def __exit__(self, *_exc: object) -> bool: ...

@final
class Robot:
    """A robot of a world."""

    @property
    def name(self) -> str: ...
    @property
    def pose(self) -> _Pose: ...
    def translate(
        self,
        *,
        by: float | None = None,
        vel: float | None = None,
        accel: float | None = None,
        dir: float | None = None,
        torque: float | None = None,
        until: Callable[[Status], Any] | None = None,
        on_exit: Literal["stop", "continue"] | None = None,
        compliant: float | None = None,
    ) -> Any: ...
    def rotate(
        self,
        *,
        by: float | None = None,
        vel: float | None = None,
        accel: float | None = None,
        dir: float | None = None,
        torque: float | None = None,
        until: Callable[[Status], Any] | None = None,
        on_exit: Literal["stop", "continue"] | None = None,
        compliant: float | None = None,
    ) -> Any: ...
    def set_default(self, key: str, value: float) -> None: ...
    def get_default(self, key: str) -> float: ...
    def stop(self) -> None: ...
    def read_bumpers(self) -> int: ...
    @property
    def bumper_count(self) -> int: ...
    def read_sonar(self, i: int) -> float | None: ...
    @property
    def sonar_count(self) -> int: ...
    def odometry(self) -> _Pose: ...
    def measure_theta(self) -> float | None: ...
    def tolerate_impediments(self) -> Tolerate: ...
    @property
    def impediment_handler(self) -> Callable[[Robot, Status], Any] | None: ...
    @impediment_handler.setter
    def impediment_handler(self, f: Callable[[Robot, Status], Any] | None) -> None: ...
    def bus_stats(self) -> dict[str, int]: ...
    def write_cache(self) -> int: ...
    @property
    def cache_enabled(self) -> bool: ...
    @cache_enabled.setter
    def cache_enabled(self, on: bool) -> None: ...
    def set_button_action(self, i: int, thunk: Callable[[], Any] | None) -> None: ...
    def press_button(self, i: int) -> None: ...
    def set_led(self, i: int, color: str) -> None: ...
    def led(self, i: int) -> str: ...
    def spawn(self, f: Callable[[Robot], Any]) -> None: ...
    def sleep(self, seconds: float) -> None: ...
    def _circuit(
        self,
        name: str,
        *,
        path: Sequence[tuple[float, float]] | None = None,
        corner_radius: float | None = None,
        slid: str = "left",
        from_normal: float = 0.0,
        params: Mapping[str, Any] | None = None,
    ) -> Any: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class Object:
    """A piece of furniture in a world."""

    @property
    def name(self) -> str: ...
    @property
    def pose(self) -> _Pose: ...
    @property
    def turned(self) -> float: ...
    @property
    def velocity(self) -> _Pose: ...
    def __eq__(self, value: object, /) -> bool: ...
    def __hash__(self) -> int: ...

@final
class RunResult:
    """The result of ``World.run``."""

    @property
    def reason(self) -> Literal["until", "strayed", "timeout", "finished"]: ...
    @property
    def time(self) -> float: ...
    @property
    def events(self) -> list[dict[str, Any]]: ...
    @property
    def trajectories(self) -> dict[str, npt.NDArray[np.float64]]: ...

@final
class World:
    """A simulated floor with robots, objects and walls.

    Every argument is checked as a scenario file's value is (the same checks, in Rust), and a
    bad one raises ``InvalidArgument`` (a ``ValueError``) naming it: positions within ±16,000 mm
    of the origin on each axis (the range tests prove the physics right in; a body that moves
    more than 4,000 mm beyond it ends the run with ``SimulationError``), headings within ±3,600°,
    ``physics_hz`` 10 to 100,000, ``control_hz`` 10 up to ``physics_hz`` and dividing it, masses
    0.001 to 10,000 kg, sizes 1 to 100,000 mm, friction 0 to 5, polygons of at most 256 points,
    at most 1,000 bodies, ``seed`` 0 to 2**64 - 1; a body that overlaps another at the start is
    refused.
    """

    def __new__(
        cls,
        *,
        seed: int = 0,
        physics_hz: float = 1000.0,
        control_hz: float = 100.0,
        floor_friction: float = 0.5,
    ) -> World: ...
    @staticmethod
    def load(path: str | PathLike[str], seed: int | None = None) -> World: ...
    @staticmethod
    def scenario(name: str, seed: int | None = None) -> World: ...
    def add_robot(
        self,
        name: str,
        *,
        model: str = "tommy",
        x: float = 0.0,
        y: float = 0.0,
        heading: float = 0.0,
    ) -> Robot: ...
    def add_object(
        self,
        name: str,
        *,
        shape: str = "box",
        x: float = 0.0,
        y: float = 0.0,
        heading: float = 0.0,
        mass: float = 10.0,
        friction: float | None = None,
        surface_friction: float = 0.3,
        cof: tuple[float, float] | None = None,
        width: float | None = None,
        depth: float | None = None,
        points: Sequence[tuple[float, float]] | None = None,
    ) -> Object: ...
    def add_wall(
        self,
        name: str,
        *,
        start: tuple[float, float],
        end: tuple[float, float],
        thickness: float = 100.0,
    ) -> None: ...
    @property
    def robots(self) -> list[Robot]: ...
    @property
    def objects(self) -> list[Object]: ...
    def robot(self, name: str) -> Robot: ...
    def object(self, name: str) -> Object: ...
    @property
    def time(self) -> float: ...
    def reset_module(self, robot: str, module: str) -> None: ...
    def step(self, n: int = 1) -> None: ...
    def run(
        self,
        programs: Mapping[str | Robot, Callable[[Robot], Any]] | None = None,
        *,
        until: Callable[[World], Any] | None = None,
        timeout: float | None = None,
        record: str | PathLike[str] | None = None,
    ) -> RunResult: ...

CORNER_RADIUS: float
"""The radius, mm, to which the Steerer's path corners are rounded (``mobot.protocols.steerer``)."""

def scenarios() -> list[str]:
    """The names of the built-in scenarios."""

def _check_params(name: str, params: Mapping[str, Any] | None = None) -> None:
    """Checks the settings of circuit `name` as ``Robot._circuit`` would, without running it."""

def _derive_seed(seed: int, index: int) -> int:
    """The seed of item `index` of a run seeded with `seed` (see ``mobot.sample_seeds``)."""
