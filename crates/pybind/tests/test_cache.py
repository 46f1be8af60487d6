"""Figures 15-16: the write-through cache, what it saves, and the module reset it repairs
(footnote 10)."""

from __future__ import annotations

import pytest

import mobot

N = 6  # motions


def moves(r: mobot.Robot) -> None:
    # The same parameters every time, as "almost always" in the report.
    for i in range(N):
        r.translate(by=100 if i % 2 == 0 else -100)


def world():
    w = mobot.World(seed=0)
    return w, w.add_robot("lily", model="lily")


def test_unchanged_parameters_are_not_written_again() -> None:
    w, r = world()
    w.run({"lily": moves})
    s = r.bus_stats()
    # Each motion writes speed, accel and torque of its axis: only the first reaches the module.
    assert s["writes_sent"] == 3
    assert s["writes_skipped"] == 3 * (N - 1)
    assert s["reads"] > 0


def test_without_the_cache_every_write_goes_to_the_bus() -> None:
    w, r = world()
    r.cache_enabled = False
    assert r.cache_enabled is False
    w.run({"lily": moves})
    s = r.bus_stats()
    assert s["writes_sent"] == 3 * N
    assert s["writes_skipped"] == 0


def test_a_changed_parameter_is_written() -> None:
    w, r = world()
    r.translate(by=100)
    r.translate(by=100, vel=200)  # speed changed: one write; accel and torque skipped
    s = r.bus_stats()
    assert (s["writes_sent"], s["writes_skipped"]) == (4, 2)


def test_write_cache_forces_the_values_out() -> None:
    w, r = world()
    r.translate(by=100)
    r.rotate(by=10)
    before = r.bus_stats()["writes_sent"]
    assert r.write_cache() == 6
    assert r.bus_stats()["writes_sent"] == before + 6


def test_a_module_reset_is_repaired_by_the_cache() -> None:
    w, r = world()

    def program(robot: mobot.Robot) -> None:
        robot.translate(by=300)
        w.reset_module("lily", "wheelbase")  # the wheelbase forgets its parameters
        robot.translate(by=300)  # the cache sees the reset and writes them back first

    res = w.run({"lily": program})
    assert r.pose[0] == pytest.approx(600, rel=0.01)
    warnings = [e for e in res.events if e["kind"] == "cache_write_out"]
    assert len(warnings) == 1
    assert warnings[0]["reason"] == "module_reset" and warnings[0]["severity"] == "warning"
    assert warnings[0]["written"] == 3
    assert r.bus_stats()["writes_sent"] == 3 + 3


def test_a_reset_during_a_motion_raises_module_reset() -> None:
    w, r = world()
    out = {}

    def resetter(robot: mobot.Robot) -> None:
        robot.sleep(0.5)
        w.reset_module("lily", "wheelbase")

    def program(robot: mobot.Robot) -> None:
        robot.spawn(resetter)
        try:
            robot.translate(by=1000)
        except mobot.ModuleReset as e:
            out["e"] = e
        out["after"] = robot.translate(by=100)  # repaired: moves again

    w.run({"lily": program}, timeout=30)
    e = out["e"]
    assert isinstance(e, mobot.MobotError) and e.robot == "lily" and e.motion == "translate"
    assert 0 < e.status.distance < 1000
    assert out["after"] is True


def test_unknown_module_is_a_value_error() -> None:
    w, r = world()
    with pytest.raises(ValueError, match="module"):
        w.reset_module("lily", "sonar")
    with pytest.raises(KeyError):
        w.reset_module("nobody", "wheelbase")
