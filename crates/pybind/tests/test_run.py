"""Programs run concurrently in lockstep: motions block their program while the world advances,
sleeps, spawned tasks and button actions are tasks too, and a seeded run repeats exactly."""

from __future__ import annotations

import pathlib

import numpy as np
import pytest

import mobot


def two_robots(seed: int = 0):
    w = mobot.World(seed=seed)
    lily = w.add_robot("lily", model="lily")
    tommy = w.add_robot("tommy", model="tommy", y=1000)
    return w, lily, tommy


def test_programs_run_concurrently() -> None:
    w, lily, tommy = two_robots()
    ends = {}

    def program(r: mobot.Robot) -> None:
        r.translate(by=600)
        ends[r.name] = w.time

    res = w.run({"lily": program, tommy: program})
    assert res.reason == "finished"
    # both moved at the same time: the run lasts one motion, not two
    assert ends["lily"] == pytest.approx(ends["tommy"], abs=0.02)
    assert res.time == pytest.approx(ends["lily"], abs=0.02)
    assert lily.pose[0] == pytest.approx(600, rel=0.01)
    assert tommy.pose[0] == pytest.approx(600, rel=0.01)


def test_sleep_waits_simulated_time() -> None:
    w, lily, _ = two_robots()
    times = []

    def program(r: mobot.Robot) -> None:
        times.append(w.time)
        r.sleep(1.5)
        times.append(w.time)
        r.sleep(0)  # one tick
        times.append(w.time)

    w.run({"lily": program})
    assert times[1] - times[0] == pytest.approx(1.5, abs=1e-9)
    assert times[2] - times[1] == pytest.approx(0.01, abs=1e-9)


def test_spawned_task_runs_alongside() -> None:
    w, lily, _ = two_robots()
    seen = []

    def watcher(r: mobot.Robot) -> None:
        while r.pose[0] < 300:
            r.sleep(0.1)
        seen.append(round(w.time, 2))
        r.set_led(0, "green")

    def program(r: mobot.Robot) -> None:
        r.spawn(watcher)
        r.translate(by=600)

    w.run({"lily": program})
    assert len(seen) == 1 and 1.0 < seen[0] < 2.5
    assert lily.led(0) == "green"


def test_button_action_runs_as_its_own_task() -> None:
    w, lily, _ = two_robots()
    calls = []

    def thunk() -> None:
        calls.append(w.time)
        lily.set_led(1, "red")
        lily.rotate(by=90)

    lily.set_button_action(0, thunk)

    def program(r: mobot.Robot) -> None:
        r.sleep(0.5)
        r.press_button(0)
        r.press_button(0)  # the same tick: one press
        r.translate(by=300)

    res = w.run({"lily": program}, timeout=20)
    # a run waits for an action that started, not for presses
    assert res.reason == "finished" and res.time < 5
    assert len(calls) == 1 and calls[0] == pytest.approx(0.51, abs=1e-6)
    assert lily.led(1) == "red"
    assert lily.pose[2] == pytest.approx(90, abs=2)
    assert any(e["kind"] == "button" and e["button"] == 0 for e in res.events)


def test_until_and_timeout_end_the_run() -> None:
    w, lily, _ = two_robots()

    def forever(r: mobot.Robot) -> None:
        while True:
            r.translate(by=100)

    res = w.run({"lily": forever}, until=lambda world: world.robot("lily").pose[0] > 350)
    assert res.reason == "until" and 350 < lily.pose[0] < 420
    t = w.time
    res = w.run({"lily": forever}, timeout=2.0)
    assert res.reason == "timeout" and res.time == pytest.approx(t + 2.0, abs=1e-6)
    res = w.run({})
    assert res.reason == "finished"


def test_results_as_arrays() -> None:
    w, lily, _ = two_robots()
    w.add_object("box", shape="box", width=400, depth=400, x=800, mass=5)
    res = w.run({"lily": lambda r: r.translate(by=900)}, timeout=30)
    assert set(res.trajectories) == {"lily", "tommy", "box"}
    a = res.trajectories["lily"]
    assert isinstance(a, np.ndarray) and a.dtype == np.float64 and a.shape[1] == 4
    assert np.allclose(np.diff(a[:, 0]), 0.01)
    assert a[-1, 1] == pytest.approx(lily.pose[0])
    box = res.trajectories["box"]
    assert box[-1, 1] > 850  # pushed
    assert box.shape == a.shape


def run_once(seed: int):
    w, lily, tommy = two_robots(seed)
    w.add_object("box", shape="box", width=400, depth=400, x=700, y=0, mass=8)
    results = []

    def pusher(r: mobot.Robot) -> None:
        with r.tolerate_impediments():
            results.append(r.translate(until=lambda s: s.theta if s.distance > 700 else None))

    def wanderer(r: mobot.Robot) -> None:
        for _ in range(3):
            r.rotate(by=60)
            results.append(r.odometry())
            r.translate(by=200)

    res = w.run({"tommy": wanderer, "lily": pusher}, timeout=20)
    return res, results


def test_two_runs_with_the_same_seed_are_identical() -> None:
    a, ra = run_once(7)
    b, rb = run_once(7)
    assert ra == rb
    assert a.events == b.events
    for name in a.trajectories:
        assert np.array_equal(a.trajectories[name], b.trajectories[name])
    c, rc = run_once(8)  # and the seed matters (encoder noise)
    assert rc != ra


def test_world_accessors() -> None:
    w, lily, tommy = two_robots()
    box = w.add_object("box", shape="box", width=300, depth=200, x=900, heading=90)
    w.add_object("couch", shape="couch", x=-2000)
    w.add_object("tri", shape="polygon", points=[(0, 0), (300, 0), (0, 300)], x=-500, y=900)
    w.add_wall("north", start=(-3000, 2000), end=(3000, 2000))
    assert [r.name for r in w.robots] == ["lily", "tommy"]
    assert [o.name for o in w.objects] == ["box", "couch", "tri"]
    assert w.robot("tommy") == tommy and hash(w.robot("tommy")) == hash(tommy)
    assert w.object("box") == box
    assert box.pose == pytest.approx((900, 0, 90))
    assert box.turned == 0 and box.velocity == (0, 0, 0)
    assert lily.bumper_count == 12 and lily.sonar_count == 8
    assert w.add_robot("camel", model="camel", x=-1000, y=-1000).sonar_count == 0
    assert lily.get_default("vel") == 300 and lily.get_default("rotate_vel") == 45
    lily.set_default("vel", 200)
    assert lily.get_default("vel") == 200
    lily.translate(by=100)
    assert w.time > 0
    assert lily.odometry()[0] == pytest.approx(100, abs=2)
    assert lily.measure_theta() is None


def test_on_exit_continue_leaves_the_axis_running() -> None:
    w, lily, _ = two_robots()
    lily.translate(by=200, on_exit="continue", until=lambda s: s.distance > 100)
    x = lily.pose[0]
    w.step(50)
    assert lily.pose[0] > x + 50  # still driving
    lily.stop()


def test_load_a_scenario_file(tmp_path: pathlib.Path) -> None:
    p = tmp_path / "s.toml"
    p.write_text(
        """
name = "t"
seed = 3
[[robot]]
name = "a"
model = "tommy"
pose = [0.0, 0.0, 0.0]
program = "idle"
[[object]]
name = "box"
shape = "box"
size = [400.0, 400.0]
pose = [800.0, 0.0, 0.0]
mass = 5.0
friction = 0.5
surface_friction = 0.3
cof = [0.0, 0.0]
"""
    )
    w = mobot.World.load(p)
    assert [r.name for r in w.robots] == ["a"] and [o.name for o in w.objects] == ["box"]
    res = w.run({"a": lambda r: r.translate(until=lambda s: r.read_bumpers() != 0)})
    assert res.reason == "finished" and w.robot("a").pose[0] > 400
    with pytest.raises(ValueError, match="path"):
        mobot.World.load(tmp_path / "missing.toml")


def test_built_in_scenarios() -> None:
    names = mobot.scenarios()
    assert isinstance(names, list) and names
    for name in names:
        w = mobot.World.scenario(name, seed=1)
        assert w.robots and w.time == 0.0
    with pytest.raises(ValueError, match="no built-in scenario"):
        mobot.World.scenario("no-such-scenario")


def test_objects_seen_from_programs_and_predicates() -> None:
    w = mobot.World(seed=0)
    lily = w.add_robot("lily", model="lily", y=150)  # off-centre: the box turns
    box = w.add_object("box", shape="box", width=400, depth=400, x=600, mass=5)
    seen = {}

    def program(r: mobot.Robot) -> None:
        seen["start"] = w.object("box").pose  # from the program's thread
        r.translate(by=800, until=lambda s: box.velocity[0] > 50 and box.velocity)
        seen["v"] = box.velocity
        r.translate(by=300)

    w.run({"lily": program}, timeout=30)
    assert seen["start"] == pytest.approx((600, 0, 0))
    assert seen["v"][0] > 0
    assert box.turned != 0 and box.turned == pytest.approx(box.pose[2], abs=1e-6)


def test_record_writes_an_mcap_file(tmp_path: pathlib.Path) -> None:
    from mcap.reader import make_reader

    w, lily, tommy = two_robots()
    path = tmp_path / "run.mcap"
    res = w.run({"lily": lambda r: r.translate(by=300)}, record=path)
    assert res.reason == "finished"
    with open(path, "rb") as f:
        reader = make_reader(f)
        topics = {ch.topic for ch in reader.get_summary().channels.values()}
        n = sum(1 for _ in reader.iter_messages())
    assert n > 10 and topics
    with pytest.raises(ValueError, match="record"):
        w.run({}, record=tmp_path / "no-such-dir" / "x.mcap")


def test_a_compliant_translation_moves_only_as_it_is_pushed() -> None:
    # Section 5.3, property 5: tommy leaves its translation free; lily drives into its back.
    w = mobot.World(seed=0)
    lily = w.add_robot("lily", model="lily")
    tommy = w.add_robot("tommy", model="tommy", x=400)
    got = {}

    def pushed(r: mobot.Robot) -> None:
        got["tommy"] = r.translate(compliant=0, by=150)

    def pusher(r: mobot.Robot) -> None:
        r.translate(by=500, torque=100)

    x0 = tommy.pose[0]
    res = w.run({"lily": pusher, "tommy": pushed}, until=lambda _w: "tommy" in got, timeout=20)
    assert got["tommy"] is True  # its `by` was covered by being pushed, not by driving
    assert tommy.pose[0] >= x0 + 140
    assert res.time > 0


def test_a_compliant_robot_left_alone_does_not_move() -> None:
    w, lily, _ = two_robots()
    x0 = lily.pose[0]
    assert lily.translate(compliant=40, vel=500, until=lambda s: s.time > 0.5) is True
    assert lily.pose[0] == pytest.approx(x0, abs=1.0)
