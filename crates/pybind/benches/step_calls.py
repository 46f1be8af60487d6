"""The cost of one ``w.step()`` call, as instructions (callgrind counts do not move with the
machine's load, unlike wall time). Run each mode under callgrind and subtract (BENCHMARKS.md,
"Python")::

    valgrind --tool=callgrind python3 crates/pybind/benches/step_calls.py MODE

Modes, on an empty floor, N = 20000 control ticks:
  per-call   N calls of ``w.step()``
  batched    one ``w.step(N)``
  py-calls   ``w.step(N)`` plus N calls of an empty Python function in the same loop
  none       only the world built
(per-call − py-calls) / N is the binding's cost per call beyond a Python function call.
"""

import sys

import mobot

N = 20000
mode = sys.argv[1]
w = mobot.World(seed=0)
if mode == "per-call":
    for _ in range(N):
        w.step()
elif mode == "batched":
    w.step(N)
elif mode == "py-calls":
    f = lambda: None  # noqa: E731
    for _ in range(N):
        f()
    w.step(N)
elif mode != "none":
    raise SystemExit(f"unknown mode {mode!r}: per-call, batched, py-calls or none")
