"""mobot.sweep: one sample per task on any executor, the same results on each (issue 7)."""

from __future__ import annotations

import concurrent.futures as cf
import logging
import multiprocessing
from typing import Any, Iterator

import cloudpickle
import pytest
from distributed import Client, LocalCluster

import mobot
import sweep_align  # examples/, on the path through conftest
import sweep_samples
from sweep_samples import square_unless_three

N_SAMPLES = 6

# Dask's workers receive functions by cloudpickle; by value, they need not import these modules
# (a user's script or notebook is pickled so too). A process pool's spawned workers import them
# by name (they inherit this process's sys.path).
cloudpickle.register_pickle_by_value(sweep_align)
cloudpickle.register_pickle_by_value(sweep_samples)


@pytest.fixture(scope="module")
def pool() -> Iterator[cf.Executor]:
    # spawn, not fork: this process has threads (Dask's client) when the pool starts
    with cf.ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as p:
        yield p


@pytest.fixture(scope="module")
def dask_client() -> Iterator[Client]:
    """A real Dask distributed cluster: 2 worker processes on the loopback, started once."""
    with LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        host="127.0.0.1",
        dashboard_address=None,
        silence_logs=logging.ERROR,
    ) as cluster, Client(cluster) as client:
        yield client


@pytest.fixture(scope="module")
def dask(dask_client: Client) -> cf.Executor:
    return dask_client.get_executor()


@pytest.fixture(scope="module")
def here() -> list[dict[str, Any]]:
    """The sweep run in this process, in order: what every executor must reproduce."""
    return mobot.sweep(sweep_align.align_sample, sweep_align.configs(7, N_SAMPLES))


def test_sample_seeds_depend_on_the_run_seed_and_the_index_only() -> None:
    seeds = mobot.sample_seeds(7, 8)
    assert seeds == mobot.sample_seeds(7, 8)
    assert mobot.sample_seeds(7, 3) == seeds[:3]  # not on how many
    assert len(set(seeds)) == 8
    assert not set(seeds) & set(mobot.sample_seeds(8, 8))
    assert all(0 <= s < 2**64 for s in seeds)
    with pytest.raises(ValueError, match="n"):
        mobot.sample_seeds(7, -1)


def test_no_executor_runs_here_in_order() -> None:
    seen: list[int] = []

    def record(x: int) -> int:
        seen.append(x)
        return -x

    assert mobot.sweep(record, iter([3, 1, 2])) == [-3, -1, -2]
    assert seen == [3, 1, 2]
    assert mobot.sweep(record, []) == []


def test_the_align_sweep_is_mostly_square(here: list[dict[str, Any]]) -> None:
    # a sanity check of the sample, not a measurement: align is near complete (Figure 10)
    assert [r["seed"] for r in here] == mobot.sample_seeds(7, N_SAMPLES)
    assert sum(r["success"] for r in here) >= N_SAMPLES // 2
    assert len({r["theta"] for r in here}) == N_SAMPLES  # the poses differ


def test_a_process_pool_gives_the_same_results(here: list[Any], pool: cf.Executor) -> None:
    assert mobot.sweep(sweep_align.align_sample, sweep_align.configs(7, N_SAMPLES), pool) == here


def test_a_dask_cluster_gives_the_same_results(here: list[Any], dask: cf.Executor) -> None:
    assert mobot.sweep(sweep_align.align_sample, sweep_align.configs(7, N_SAMPLES), dask) == here


def test_a_dask_client_itself_gives_the_same_results(here: list[Any], dask_client: Client) -> None:
    # Client.submit returns Dask's own futures; sweep takes the client's executor for it.
    configs = sweep_align.configs(7, N_SAMPLES)
    assert mobot.sweep(sweep_align.align_sample, configs, dask_client) == here


def test_what_is_not_an_executor_is_a_type_error_saying_what_to_pass() -> None:
    class NotAnExecutor:
        def submit(self, fn: Any, *args: Any) -> None:
            raise AssertionError("must not be called")

    with pytest.raises(TypeError, match=r"client\.get_executor\(\)"):
        mobot.sweep(square_unless_three, range(2), NotAnExecutor())  # type: ignore[arg-type]


@pytest.mark.parametrize("where", ["here", "pool", "dask"])
def test_a_failed_sample_is_named_and_the_executor_stays_usable(
    where: str, request: pytest.FixtureRequest
) -> None:
    executor = None if where == "here" else request.getfixturevalue(where)
    with pytest.raises(mobot.SampleError, match=r"sample 3 \(config 3\).*three is not allowed") as e:
        mobot.sweep(square_unless_three, range(8), executor)
    assert (e.value.index, e.value.config) == (3, 3)
    assert isinstance(e.value.__cause__, ValueError)
    assert mobot.sweep(square_unless_three, [0, 1, 2], executor) == [0, 1, 4]


def test_a_process_pool_needs_a_picklable_function(pool: cf.Executor) -> None:
    with pytest.raises(TypeError, match="cannot be pickled.*top level of a module"):
        mobot.sweep(lambda x: x, [1], pool)
    with pytest.raises(TypeError, match="config 1"):
        mobot.sweep(square_unless_three, [1, lambda: 2], pool)  # type: ignore[arg-type]
