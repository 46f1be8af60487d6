"""Bad input raises at the call, and a failing program or predicate leaves the world usable."""

from __future__ import annotations

import _thread
import math
import signal
import threading
import traceback

import pytest

import mobot


def world():
    w = mobot.World(seed=0)
    return w, w.add_robot("lily", model="lily")


def test_unknown_keyword_is_a_type_error() -> None:
    w, r = world()
    with pytest.raises(TypeError):
        r.translate(speed=3)  # type: ignore[call-arg]
    with pytest.raises(TypeError):
        w.add_robot("x", colour="red")  # type: ignore[call-arg]
    with pytest.raises(TypeError):
        mobot.World(sead=1)  # type: ignore[call-arg]


@pytest.mark.parametrize("name", ["vel", "accel", "torque"])
@pytest.mark.parametrize("value", [math.nan, math.inf, -math.inf, -300.0, 0.0])
def test_bad_speeds_are_value_errors_naming_the_argument(name: str, value: float) -> None:
    w, r = world()
    for motion in (r.translate, r.rotate):
        with pytest.raises(ValueError, match=name) as e:
            motion(**{name: value})
        assert isinstance(e.value, mobot.MobotError)
        assert e.value.argument == name
    assert r.pose == (0.0, 0.0, 0.0) and w.time == 0.0  # nothing moved


def test_other_bad_arguments() -> None:
    w, r = world()
    with pytest.raises(ValueError, match="by"):
        r.translate(by=math.nan)
    with pytest.raises(ValueError, match="dir"):
        r.translate(dir=0)
    with pytest.raises(ValueError, match="on_exit"):
        r.translate(on_exit="explode")
    with pytest.raises(ValueError, match="until"):
        r.translate(until=3)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="seconds"):
        r.sleep(-1)
    with pytest.raises(ValueError, match="key"):
        r.set_default("speed", 3)
    with pytest.raises(ValueError, match="vel"):
        r.set_default("vel", -1)
    with pytest.raises(ValueError, match="color"):
        r.set_led(0, "mauve")
    with pytest.raises(ValueError, match="i"):
        r.read_sonar(99)


def test_unknown_model_and_shape_are_value_errors() -> None:
    w, r = world()
    with pytest.raises(ValueError, match="model") as e:
        w.add_robot("x", model="r2d2")
    assert isinstance(e.value, mobot.InvalidArgument)
    with pytest.raises(ValueError, match="shape"):
        w.add_object("o", shape="sofa")
    with pytest.raises(ValueError, match="width"):
        w.add_object("o", shape="box", depth=100)
    with pytest.raises(ValueError, match="mass"):
        w.add_object("o", shape="couch", mass=-1)
    with pytest.raises(ValueError, match="x"):
        w.add_robot("y", x=math.nan)
    with pytest.raises(ValueError, match="name"):
        w.add_robot("lily")  # taken


def test_missing_names_are_key_errors() -> None:
    w, r = world()
    with pytest.raises(KeyError, match="nobody"):
        w.robot("nobody")
    with pytest.raises(KeyError, match="couch"):
        w.object("couch")
    with pytest.raises(KeyError):
        w.run({"nobody": lambda r: None})


def failing_predicate(status: mobot.Status) -> bool:
    if status.distance > 100:
        raise ZeroDivisionError("from the predicate")
    return False


def test_a_predicate_that_raises_stops_the_robot_and_comes_out_of_run() -> None:
    w, r = world()
    with pytest.raises(ZeroDivisionError, match="from the predicate") as e:
        w.run({"lily": lambda r: r.translate(until=failing_predicate)}, timeout=30)
    # the original traceback: it shows the predicate's own line
    frames = [f.name for f in traceback.extract_tb(e.value.__traceback__)]
    assert "failing_predicate" in frames
    x = r.pose[0]
    assert 100 < x < 200
    w.step(200)
    x2 = r.pose[0]
    # stopped: it decelerates at 225 mm/s² from ~212 mm/s (~100 mm more), then stays
    assert x2 - x < 115
    w.step(100)
    assert r.pose[0] == pytest.approx(x2, abs=0.5)
    # and the world is usable for the next call
    res = w.run({"lily": lambda r: r.translate(by=200)})
    assert res.reason == "finished"


def test_a_program_that_raises_stops_the_run_and_the_others() -> None:
    w, r = world()
    tommy = w.add_robot("tommy", y=1000)

    def bad(robot: mobot.Robot) -> None:
        robot.translate(by=100)
        raise RuntimeError("program failed")

    def forever(robot: mobot.Robot) -> None:
        while True:
            robot.rotate(by=90)

    with pytest.raises(RuntimeError, match="program failed") as e:
        w.run({"lily": bad, "tommy": forever})
    assert "bad" in [f.name for f in traceback.extract_tb(e.value.__traceback__)]
    t = w.time
    assert t < 5
    res = w.run({"tommy": lambda r: r.rotate(by=45)})
    assert res.reason == "finished"


def test_ctrl_c_during_run_stops_cleanly() -> None:
    # A terminal's Ctrl-C reaches Python's default handler; a job started in the background
    # (as CI may start this suite) inherits SIGINT ignored, and interrupt_main then does nothing.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        _ctrl_c_during_run_stops_cleanly()
    finally:
        signal.signal(signal.SIGINT, previous)


def _ctrl_c_during_run_stops_cleanly() -> None:
    w, r = world()

    def forever(robot: mobot.Robot) -> None:
        while True:
            robot.rotate(by=90)

    def busy(robot: mobot.Robot) -> None:
        while True:  # pure Python, never waits
            pass

    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            w.run({"lily": forever})
    finally:
        timer.cancel()
    timer = threading.Timer(0.5, _thread.interrupt_main)
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            w.run({"lily": busy})
    finally:
        timer.cancel()
    assert threading.active_count() < 5  # the program threads ended
    res = w.run({"lily": lambda r: r.translate(by=100)})
    assert res.reason == "finished"


def test_a_motion_inside_a_predicate_is_an_error() -> None:
    w, r = world()
    with pytest.raises(mobot.MobotError, match="predicate"):
        w.run({"lily": lambda r: r.translate(until=lambda s: r.translate(by=1))})


def test_a_bad_compliance_level_is_an_error_naming_it() -> None:
    w = mobot.World(seed=0)
    r = w.add_robot("lily", model="lily")
    for bad in (-1.0, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="compliant"):
            r.translate(compliant=bad)
        with pytest.raises(ValueError, match="compliant"):
            r.rotate(compliant=bad)
    assert r.pose == pytest.approx((0.0, 0.0, 0.0))


# Parity with scenario files: the very checks of mobot_sim::limits, naming the argument.


def invalid(argument: str, *, match: str = ""):
    """`pytest.raises` for an InvalidArgument (a ValueError) naming `argument`."""

    class Check:
        def __enter__(self):
            self.ctx = pytest.raises(mobot.InvalidArgument, match=match or None)
            self.info = self.ctx.__enter__()
            return self.info

        def __exit__(self, *exc):
            handled = self.ctx.__exit__(*exc)
            assert isinstance(self.info.value, ValueError)
            assert self.info.value.argument == argument, self.info.value
            assert f"`{argument}`" in str(self.info.value)
            return handled

    return Check()


def test_positions_beyond_the_world_range_are_refused_as_in_a_file() -> None:
    w = mobot.World()
    with invalid("x", match="valid range"):
        w.add_robot("far", x=1e9)
    with invalid("y", match="valid range"):
        w.add_object("crate", width=100, depth=100, y=-20_000)
    with invalid("start", match="valid range"):
        w.add_wall("wall", start=(-17_000, 0), end=(0, 0))
    with invalid("heading"):
        w.add_robot("spun", heading=1e30)
    assert w.robots == [] and w.objects == []


def test_overlapping_bodies_are_refused_as_in_a_file() -> None:
    w = mobot.World()
    w.add_object("crate", width=600, depth=600)
    with invalid("x", match="`lily` overlaps `crate`"):
        w.add_robot("lily", model="lily", x=100)
    with invalid("x", match="`box` overlaps `crate`"):
        w.add_object("box", width=600, depth=600, x=300)
    with invalid("start", match="overlaps `crate`"):
        w.add_wall("wall", start=(-1000, 0), end=(1000, 0))
    assert [o.name for o in w.objects] == ["crate"] and w.robots == []
    w.add_robot("lily", model="lily", x=1000)  # clear of it: fine, and the name is free


def test_masses_sizes_and_friction_are_bounded_as_in_a_file() -> None:
    w = mobot.World()
    with invalid("mass", match="between 0.001 and 10000"):
        w.add_object("heavy", width=100, depth=100, mass=1e308)
    with invalid("width", match="between 1 and 100000"):
        w.add_object("thin", width=0.1, depth=100)
    with invalid("friction", match="between 0 and 5"):
        w.add_object("sticky", width=100, depth=100, friction=9)
    with invalid("points", match="at most 256"):
        w.add_object("round", shape="polygon", points=[(math.cos(a / 100), math.sin(a / 100)) for a in range(1000)])
    with invalid("thickness"):
        w.add_wall("wall", start=(0, 0), end=(1000, 0), thickness=1e9)


@pytest.mark.parametrize(
    ("kwargs", "argument"),
    [
        ({"physics_hz": 1e6}, "physics_hz"),
        ({"control_hz": 1e-300}, "control_hz"),
        ({"control_hz": 0.001}, "control_hz"),
        ({"control_hz": 300}, "control_hz"),
        ({"floor_friction": 1e30}, "floor_friction"),
    ],
)
def test_world_rates_are_bounded_as_in_a_file(kwargs: dict, argument: str) -> None:
    with invalid(argument):
        mobot.World(**kwargs)


@pytest.mark.parametrize("seed", [-1, 2**64])
def test_a_seed_out_of_range_names_seed(seed: int) -> None:
    with invalid("seed", match="0 to 2"):
        mobot.World(seed=seed)
    with invalid("seed"):
        mobot.World.scenario("align", seed=seed)
    with pytest.raises(TypeError, match="seed"):
        mobot.World(seed="1")  # type: ignore[arg-type]


def test_a_motion_inside_an_inline_motions_predicate_is_refused() -> None:
    w, r = world()
    seen = []

    def until(status):
        try:
            r.rotate(by=10)
        except mobot.MobotError as e:
            seen.append(e)
        return True

    assert r.translate(by=100, until=until) is True
    assert len(seen) == 1 and "inside a predicate" in str(seen[0])
    assert w.time < 0.1  # the nested motion did not advance the world


def test_spawn_outside_a_run_is_an_error() -> None:
    w, r = world()
    with pytest.raises(mobot.MobotError, match="spawn"):
        r.spawn(lambda robot: None)
    assert w.run({"lily": lambda robot: None}).reason == "finished"
