"""Sweeps: one sample per task on any ``concurrent.futures.Executor`` (issue 7, "Scale").

A sample is ``fn(config)``, and its result depends only on its config: the config carries the
sample's seed (see :func:`sample_seeds`), so a sweep gives the same results in this process, on
a local process pool or on a Dask cluster, with any number of workers.
"""

from __future__ import annotations

import concurrent.futures as cf
import pickle
import sys
from typing import Any, Callable, Iterable, Protocol, Sequence, TypeVar

from ._errors import MobotError
from ._mobot import _derive_seed

__all__ = ["SampleError", "sample_seeds", "sweep"]

class _HasExecutor(Protocol):
    """A Dask ``Client``'s shape: it makes a ``concurrent.futures.Executor``."""

    def get_executor(self) -> cf.Executor: ...


C = TypeVar("C")
R = TypeVar("R")


class SampleError(MobotError):
    """A sample of :func:`sweep` raised. ``.index`` is its position in ``configs``,
    ``.config`` its config; the sample's own exception is ``__cause__`` (with its traceback,
    the worker's where the executor keeps it)."""

    def __init__(self, index: int, config: Any, error: BaseException) -> None:
        super().__init__(
            f"sample {index} (config {config!r}) raised {type(error).__name__}: {error}"
        )
        self.index = index
        self.config = config


def sample_seeds(seed: int, n: int) -> list[int]:
    """The seeds of samples ``0..n`` of a sweep seeded with `seed`: one SplitMix64 step of
    (seed, index), as the Rust side derives a robot's seed from a run's, so neighbouring
    samples land far apart and sample i's seed does not depend on `n` or on the workers."""
    if n < 0:
        raise ValueError(f"n: must be zero or more, got {n}")
    return [_derive_seed(seed, i) for i in range(n)]


def sweep(
    fn: Callable[[C], R],
    configs: Iterable[C],
    executor: cf.Executor | _HasExecutor | None = None,
) -> list[R]:
    """Runs ``fn(config)`` once per config, each as one task of `executor`, and returns the
    results in the order of `configs`.

    `executor` is any ``concurrent.futures.Executor``: ``None`` runs the samples here, in
    order; a ``ProcessPoolExecutor`` runs them on local processes; a Dask cluster's
    ``client.get_executor()`` (or the ``Client`` itself) runs them on its workers; anything
    else is a ``TypeError``. The samples must be deterministic
    (the config carries the seed, e.g. ``sample_seeds(run_seed, n)[i]``), so every executor
    gives the same results.

    If a sample raises, the samples not started are cancelled, those running are let finish,
    and :class:`SampleError` is raised for the failed sample of lowest index, naming it and
    its config. On a process pool `fn` and the configs are pickled: `fn` must then be a
    module-level function (not a lambda or a nested function), and a ``TypeError`` says so.
    """
    items: Sequence[C] = list(configs)
    executor = _as_executor(executor)
    if executor is None:
        results: list[R] = []
        for i, config in enumerate(items):
            try:
                results.append(fn(config))
            except Exception as e:
                raise SampleError(i, config, e) from e
        return results
    if isinstance(executor, cf.ProcessPoolExecutor):
        _check_picklable(fn, items)
    extra = _submit_options(executor)
    try:
        futures = [executor.submit(fn, config, **extra) for config in items]
    except (pickle.PicklingError, TypeError, AttributeError) as e:
        if "pickle" not in str(e).lower():
            raise
        raise TypeError(_unpicklable(fn, e)) from e
    try:
        cf.wait(futures, return_when=cf.FIRST_EXCEPTION)
    finally:
        # A failure (or Ctrl-C) cancels what has not started; what runs is let finish, so
        # the executor is left clean for the next sweep.
        if not all(f.done() and not f.cancelled() and f.exception() is None for f in futures):
            for f in futures:
                f.cancel()
            cf.wait(futures)
    for i, f in enumerate(futures):
        if f.cancelled():
            continue
        error = f.exception()
        if error is not None:
            raise SampleError(i, items[i], error) from error
    return [f.result() for f in futures]


def _as_executor(executor: Any) -> cf.Executor | None:
    """`executor` as a ``concurrent.futures.Executor``: a Dask ``Client`` (whose ``submit``
    returns Dask's own futures) becomes its ``client.get_executor()``; anything else that is not
    an Executor is a ``TypeError`` saying what to pass."""
    if executor is None or isinstance(executor, cf.Executor):
        return executor
    get_executor = getattr(executor, "get_executor", None)
    if callable(get_executor):
        converted = get_executor()
        if isinstance(converted, cf.Executor):
            return converted
    raise TypeError(
        f"mobot.sweep: executor must be a concurrent.futures.Executor, got "
        f"{type(executor).__name__}; for a Dask cluster pass client.get_executor() (or the "
        "Client itself)"
    )


def _submit_options(executor: cf.Executor) -> dict[str, Any]:
    """What `executor.submit` is told besides `fn` and its config."""
    dask = sys.modules.get("distributed.cfexecutor")  # imported if the executor is Dask's
    if dask is not None and isinstance(executor, dask.ClientExecutor):
        # Dask names a pure task by its function and arguments: a sample submitted again right
        # after a failed sweep cancelled it would get the cancelled task. One task per sample.
        return {"pure": False}
    return {}


def _check_picklable(fn: Any, items: Sequence[Any]) -> None:
    """A process pool pickles `fn` and each config; say which one cannot be, at the call."""
    try:
        pickle.dumps(fn)
    except Exception as e:
        raise TypeError(_unpicklable(fn, e)) from e
    for i, config in enumerate(items):
        try:
            pickle.dumps(config)
        except Exception as e:
            raise TypeError(
                f"mobot.sweep: config {i} ({config!r}) cannot be pickled to send to a process "
                f"pool ({e}); make configs plain data (numbers, strings, tuples, dicts)"
            ) from e


def _unpicklable(fn: Any, e: BaseException) -> str:
    name = getattr(fn, "__qualname__", repr(fn))
    return (
        f"mobot.sweep: fn {name!r} cannot be pickled to send to the executor's workers ({e}); "
        "a process pool needs a function defined at the top level of a module, not a lambda "
        "or a nested function"
    )
