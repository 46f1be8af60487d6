"""A sweep: `(align)` from seeded random poses, one sample per task (issue 7, "Scale").

Each sample's config carries its seed (``mobot.sample_seeds(run_seed, n)[i]``), and the sample
draws its pose from that seed alone, so the results are the same run here, on a local process
pool, or on a Dask cluster (``client.get_executor()``)::

    python3 crates/pybind/examples/sweep_align.py            # 16 samples on 2 local processes

Success, as issue 7 specifies it for align: the circuit says "square" and the robot ends square
to the face, |θ| within ``THETA_BOUND`` degrees.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import random
from typing import Any

import mobot

#: Largest |θ| (degrees) between the robot's heading and the face normal that counts as
#: square: TOMMY's both-front-switches-closed window is ±3°, and align ends inside it.
THETA_BOUND = 4.0


def align_sample(config: dict[str, Any]) -> dict[str, Any]:
    """One sample: a TOMMY facing a crate's face from a random relative pose, then `(align)`.
    Must be a module-level function: a process pool pickles it by name."""
    seed = config["seed"]
    rng = random.Random(seed)
    heading = rng.uniform(-config.get("max_heading", 30.0), config.get("max_heading", 30.0))
    offset = rng.uniform(-150.0, 150.0)  # along the face, mm
    w = mobot.World(seed=seed)
    r = w.add_robot("tommy", model="tommy", y=offset, heading=heading)
    crate = w.add_object("crate", shape="box", width=600, depth=600, x=700, mass=10)
    outcome = mobot.circuits.align(r)
    theta = (r.pose[2] - crate.pose[2] + 180.0) % 360.0 - 180.0  # face normal is the crate's x
    return {
        "seed": seed,
        "outcome": outcome,
        "theta": theta,
        "success": outcome == "square" and abs(theta) <= THETA_BOUND,
    }


def configs(run_seed: int, n: int) -> list[dict[str, Any]]:
    """The configs of a sweep of `n` samples seeded with `run_seed`."""
    return [{"seed": s} for s in mobot.sample_seeds(run_seed, n)]


def main() -> None:
    ctx = multiprocessing.get_context("spawn")
    with cf.ProcessPoolExecutor(2, mp_context=ctx) as pool:
        results = mobot.sweep(align_sample, configs(0, 16), executor=pool)
    ok = sum(r["success"] for r in results)
    print(f"align: {ok}/{len(results)} samples square within {THETA_BOUND}°")


if __name__ == "__main__":
    main()
