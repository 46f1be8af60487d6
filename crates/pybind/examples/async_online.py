"""Protocol ASYNC-ONLINE (report section 5.2) written in Python, every predicate a Python
function run each control tick. Each robot, for ever:

    1. (push-track) until contact break or impediment
    2. if contact break then (spin)
    3. if impediment then (graze)

A port of mobot-circuits' protocol (crates/circuits/src/protocols/async_online.rs, whose docs
say why each step is as it is) with the same settings, for the ring robots (TOMMY, LILY): their
switch i sits at bearing -180 + (i + 1/2) 360/n and sonar unit i at i 360/n. Run the built-in
couch-reorient scene with it, and the same scene with the Rust protocol:

    python crates/pybind/examples/async_online.py [simulated seconds]
"""

from __future__ import annotations

import math
import random
import sys
import time

import mobot

# AsyncOnlineParams::default(): quicker than the circuits' own defaults.
APPROACH_VEL, ROTATE_VEL, PRESS, REACH = 120.0, 45.0, 12.0, 1500.0
TRIES, REACQUIRES, BACK_OFF, REACQUIRE_TURN = 4, 4, 60.0, 30.0
TRACK_ANGLE, BREAK_TICKS = 35.0, 5
PUSH_VEL, PUSH_ACCEL, PUSH_TORQUE = 120.0, 300.0, 180.0
CONE, CONE_TICKS = 20.0, 5
SPIN_CLEAR, SPIN_RETRY_TURN, SPIN_RETRIES, SPIN_REACH = 400.0, 30.0, 2, 450.0
GRAZE_BACK_OFF, GRAZE_ANGLE, GRAZE_VEL, GRAZE_ROTATE_VEL, GRAZE_OVERSHOOT = 150.0, 30.0, 150.0, 90.0, 1.5
SONAR_NEAR, SONAR_JUMP, CORNER_TICKS = 170.0, 40.0, 3
CLEAR_ANGLE, SEEK, SEEK_WAIT, SEEK_REACH, SEEK_SPREAD = 40.0, 3, 0.6, 2500.0, 1000.0


def wrap(deg: float) -> float:
    """An angle in (-180, 180]."""
    d = math.fmod(deg, 360.0)
    if d > 180.0:
        d -= 360.0
    elif d <= -180.0:
        d += 360.0
    return d


class Layout:
    """The bumper ring: each switch's bearing, and the front pair (the switches nearest the
    heading on each side), as mobot-circuits' BumperLayout reads them."""

    def __init__(self, r: mobot.Robot):
        n = r.bumper_count
        self.bearings = [-180.0 + (i + 0.5) * 360.0 / n for i in range(n)]
        left = [i for i, b in enumerate(self.bearings) if b >= 0]
        right = [i for i, b in enumerate(self.bearings) if b < 0]
        self.front = (1 << min(left, key=lambda i: self.bearings[i])) | (
            1 << max(right, key=lambda i: self.bearings[i])
        )

    def front_pressed(self, mask: int) -> bool:
        return mask & self.front == self.front

    def bearing(self, mask: int) -> float | None:
        """The circular mean of the pressed switches' bearings: the face normal's direction."""
        pressed = [b for i, b in enumerate(self.bearings) if mask >> i & 1]
        if not pressed:
            return None
        sx = sum(math.cos(math.radians(b)) for b in pressed)
        sy = sum(math.sin(math.radians(b)) for b in pressed)
        return math.degrees(math.atan2(sy, sx))


def turn(r: mobot.Robot, by: float, vel: float) -> object:
    with r.tolerate_impediments():
        return r.rotate(by=by, vel=vel)


def move(r: mobot.Robot, by: float, vel: float, **kw) -> object:
    with r.tolerate_impediments():
        return r.translate(by=by, vel=vel, **kw)


def approach(r: mobot.Robot, reach: float) -> bool:
    """Forward until a switch closes, then press on; whether it touched anything."""
    with r.tolerate_impediments():
        touched = r.translate(by=reach, vel=APPROACH_VEL,
                              until=lambda s: "touched" if s.bumpers else None)
    if touched not in ("touched", "impediment"):
        return False
    move(r, PRESS, APPROACH_VEL)
    return r.read_bumpers() != 0


def align(r: mobot.Robot, layout: Layout, rng: random.Random) -> bool:
    """(align), Figure 8: rotate toward the pressed side until both front switches close; after
    TRIES failed rotations reacquire at random. Whether it squared up."""
    rotations = reacquires = failed = 0
    while True:
        pressed = r.read_bumpers()
        if layout.front_pressed(pressed):
            return True
        bearing = layout.bearing(pressed)
        if bearing is None:
            if not approach(r, REACH):
                return False
        else:
            with r.tolerate_impediments():
                out = r.rotate(by=bearing, vel=ROTATE_VEL,
                               until=lambda s: "square" if layout.front_pressed(s.bumpers) else None)
            rotations += 1
            if out != "square":
                failed += 1
            if not layout.front_pressed(r.read_bumpers()):
                move(r, PRESS, APPROACH_VEL)
        if failed >= TRIES:
            if reacquires >= REACQUIRES:
                return False
            move(r, BACK_OFF, APPROACH_VEL, dir=-1)
            turn(r, rng.uniform(-REACQUIRE_TURN, REACQUIRE_TURN), ROTATE_VEL)
            approach(r, REACH)
            reacquires, failed = reacquires + 1, 0


def push_track(r: mobot.Robot, layout: Layout, rng: random.Random) -> tuple[str, float]:
    """(push-track) = (align) ; (prim-push) at TRACK_ANGLE to the face, sliding left, with the
    friction-cone sensor. Returns how it ended ("break" or "impediment") and the heading's angle
    off the face normal as the bumpers last read it."""
    if not align(r, layout, rng):
        return "break", TRACK_ANGLE
    turn(r, TRACK_ANGLE, ROTATE_VEL)
    state = {"open": 0, "inside": 0, "off": TRACK_ANGLE}

    def watch(s: mobot.Status) -> str | None:
        state["open"] = state["open"] + 1 if s.bumpers == 0 else 0
        if state["open"] >= BREAK_TICKS:
            return "break"
        b = layout.bearing(s.bumpers)
        off = None if b is None else -b
        if off is not None and off < 80.0:
            state["off"] = max(off, TRACK_ANGLE)
        state["inside"] = state["inside"] + 1 if off is not None and abs(off) < CONE else 0
        return "cone" if state["inside"] >= CONE_TICKS else None

    with r.tolerate_impediments():
        ended = r.translate(dir=1, vel=PUSH_VEL, accel=PUSH_ACCEL, torque=PUSH_TORQUE, until=watch)
    return ("break" if ended == "break" else "impediment"), state["off"]


def spin(r: mobot.Robot, off_normal: float, layout: Layout, rng: random.Random) -> bool:
    """(spin) round the end of the face (clockwise, after sliding left), then a sonar search if
    it found nothing. Whether it touches the object again."""
    clear_off = min(off_normal, CLEAR_ANGLE)
    if off_normal > clear_off:
        turn(r, -(off_normal - clear_off), ROTATE_VEL * 2)
    move(r, SPIN_CLEAR, APPROACH_VEL)
    turn(r, -(90.0 + clear_off), ROTATE_VEL * 2)
    found = False
    for _ in range(SPIN_RETRIES + 1):
        if approach(r, SPIN_REACH):
            found = True
            break
        turn(r, -SPIN_RETRY_TURN, ROTATE_VEL * 2)
    for _ in range(SEEK):
        if found:
            break
        found = seek(r, rng)
    return found


def seek(r: mobot.Robot, rng: random.Random) -> bool:
    """Stand still until every sonar has pinged, turn to one of the nearest echoes, approach."""
    r.sleep(SEEK_WAIT)
    n = r.sonar_count
    echoes = [r.read_sonar(i) for i in range(n)]
    seen = [e for e in echoes if e is not None]
    if not seen:
        return False
    near = [i for i, e in enumerate(echoes) if e is not None and e <= min(seen) + SEEK_SPREAD]
    unit = near[rng.randrange(len(near))]
    turn(r, wrap(unit * 360.0 / n), ROTATE_VEL * 2)
    return approach(r, min(echoes[unit] + 400.0, SEEK_REACH))


def graze(r: mobot.Robot, from_normal: float) -> str:
    """(graze) after an impediment: square to the face, back off, turn along it and converge at
    GRAZE_ANGLE; "recontact" further along, or "passed" the end (sonar corner or distance)."""
    turn(r, -from_normal, GRAZE_ROTATE_VEL)
    move(r, GRAZE_BACK_OFF, GRAZE_VEL, dir=-1)
    turn(r, 90.0, GRAZE_ROTATE_VEL)
    # The face is on the right: the sonar unit nearest -90 degrees watches it.
    n = r.sonar_count
    unit = min(range(n), key=lambda i: abs(wrap(i * 360.0 / n + 90.0))) if n else None
    corner = {"last": None, "nearest": math.inf, "run": 0}

    def watch(s: mobot.Status) -> str | None:
        if s.bumpers:
            return "recontact"
        if unit is None:
            return None
        now = r.read_sonar(unit)
        last = corner["last"]
        lost = (last is not None and now is None and last >= SONAR_NEAR) or (
            last is not None and now is not None and now > corner["nearest"] + SONAR_JUMP
        )
        if lost:
            corner["run"] += 1
            return "passed" if corner["run"] >= CORNER_TICKS else None
        corner["run"] = 0
        if now is not None:
            corner["last"] = now
            corner["nearest"] = min(corner["nearest"], now)
        return None

    turn(r, -GRAZE_ANGLE, GRAZE_ROTATE_VEL)
    reach = GRAZE_OVERSHOOT * GRAZE_BACK_OFF / math.sin(math.radians(GRAZE_ANGLE))
    with r.tolerate_impediments():
        ended = r.translate(by=reach, vel=GRAZE_VEL, until=watch)
    if ended in ("recontact", "passed"):
        return ended
    if ended == "impediment" and r.read_bumpers():
        return "recontact"
    return "passed"


def async_online(r: mobot.Robot, seed: int = 0) -> None:
    """ASYNC-ONLINE on one robot, for ever."""
    layout, rng = Layout(r), random.Random(seed)
    while True:
        ended, off_normal = push_track(r, layout, rng)
        if ended == "break":
            spin(r, off_normal, layout, rng)
        elif graze(r, off_normal) == "passed":
            spin(r, 90.0 - GRAZE_ANGLE, layout, rng)


def main() -> None:
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 120.0
    per_second = {}
    for name, program in (
        ("Python", lambda seed: (lambda r: async_online(r, seed))),
        ("Rust", lambda seed: mobot.protocols.async_online),
    ):
        w = mobot.World.scenario("couch-reorient", seed=0)
        programs = {r.name: program(i) for i, r in enumerate(w.robots)}
        wall, cpu0 = time.perf_counter(), time.process_time()
        w.run(programs, until=lambda w: w.object("couch").turned <= -1080, timeout=seconds)
        wall, cpu = time.perf_counter() - wall, time.process_time() - cpu0
        per_second[name] = cpu / w.time
        print(f"{name}: the couch turned {w.object('couch').turned:+.0f} degrees in {w.time:.0f} "
              f"simulated s; {per_second[name] * 1e3:.2f} ms of CPU time per simulated second "
              f"({wall:.2f} s of wall time in all)")
    ratio = per_second["Python"] / per_second["Rust"]
    print(f"ASYNC-ONLINE in Python costs {ratio:.2f}x the Rust protocol's CPU time per simulated "
          "second (goal: at most 3x)")


if __name__ == "__main__":
    main()
