"""mobot: robot programs in Python on a simulated floor, after the 1996 Cornell report's
MOBOT SCHEME.

Programs are plain blocking functions ``program(robot)``; ``World.run`` runs one per robot,
concurrently and in lockstep. A motion call blocks its program while the world advances, and the
world advances only while every program waits on a motion or a sleep, so a seeded run is the
same every time::

    import mobot

    w = mobot.World(seed=0)
    lily = w.add_robot("lily", model="lily")
    w.add_object("box", shape="box", width=400, depth=400, x=800, mass=5)

    def program(r):
        # Figure 17, Example 1: move until the bumpers detect a collision
        return r.translate(until=lambda s: r.read_bumpers() != 0)

    result = w.run({"lily": program}, timeout=30)

Many seeded samples run as one task each on any ``concurrent.futures.Executor`` (a process pool,
a Dask cluster) with :func:`sweep`, the same results whichever runs them.
"""

from __future__ import annotations

from ._errors import (
    AxisBusy,
    Cancelled,
    Impediment,
    InvalidArgument,
    MobotError,
    ModuleReset,
    SimulationError,
    UnknownName,
)
from ._mobot import Object, Robot, RunResult, Status, Tolerate, World, scenarios
from ._sweep import SampleError, sample_seeds, sweep
from . import circuits, protocols

__all__ = [
    "AxisBusy",
    "Cancelled",
    "Impediment",
    "InvalidArgument",
    "MobotError",
    "ModuleReset",
    "Object",
    "Robot",
    "RunResult",
    "SampleError",
    "SimulationError",
    "Status",
    "Tolerate",
    "UnknownName",
    "World",
    "circuits",
    "protocols",
    "sample_seeds",
    "scenarios",
    "sweep",
    "MODELS",
    "SHAPES",
]

#: The robot models ``World.add_robot`` knows.
MODELS = ("tommy", "lily", "camel", "pusher")
#: The object shapes ``World.add_object`` knows.
SHAPES = ("box", "couch", "file-cabinet", "polygon")
