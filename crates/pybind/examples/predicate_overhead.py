"""How much a Python `until` predicate costs per control tick beyond the function itself
(the issue's goal: under 1 µs). 30 robots spin slowly for 10 simulated seconds, once with a
predicate that always says "go on" and once without; the difference per call, less the cost of
calling the same function from Python, is the binding's overhead. Run:

    python crates/pybind/examples/predicate_overhead.py
"""

import time

import mobot

N, T = 30, 10.0
def world():
    w = mobot.World(seed=0)
    for i in range(N):
        w.add_robot(f"r{i}", model="pusher", x=(i % 6) * 1000, y=(i // 6) * 1000)
    return w
def never(s): return False
def prog_pred(r): r.rotate(vel=10, until=never)
def prog_none(r): r.rotate(vel=10)
best: dict[str, float] = {}
for k in range(4):
    for name, prog in (("pred", prog_pred), ("none", prog_none)):
        w = world()
        t = time.perf_counter()
        res = w.run({f"r{i}": prog for i in range(N)}, timeout=T)
        dt = time.perf_counter() - t
        best[name] = min(best.get(name, 1e9), dt)
ticks = int(T * 100)
st = object(); t = time.perf_counter()
for i in range(100000): never(st)
f = (time.perf_counter() - t) / 100000
per = (best["pred"] - best["none"]) / (ticks * N)
print(f"run with predicates {best['pred']:.3f} s, without {best['none']:.3f} s; "
      f"per predicate call {per*1e6:.3f} us, of which the Python function {f*1e6:.3f} us -> overhead {(per-f)*1e6:.3f} us")
