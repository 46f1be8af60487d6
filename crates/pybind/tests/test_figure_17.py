"""Figure 17: the three examples of impediment handling, at the REPL (the world's own thread)
and inside a run, and a replaced handler."""

from __future__ import annotations

import pytest

import figure_17 as fig
import mobot


def test_example_1_translate_until_bumpers_returns_true() -> None:
    w, lily = fig.scene()
    assert fig.example_1(lily) is True
    assert lily.read_bumpers() != 0
    assert lily.pose[0] == pytest.approx(950 - 152.5, abs=15)


def test_example_2_an_impediment_stops_the_motors_and_raises() -> None:
    w, lily = fig.scene()
    e = fig.example_2(lily)
    assert isinstance(e, mobot.MobotError)
    assert e.robot == "lily" and e.motion == "translate"
    assert e.status.stalled is True
    assert e.status.distance == pytest.approx(950 - 152.5, abs=20)
    assert str(e).startswith("Impediment translate")
    x = lily.pose[0]
    w.step(100)  # one second later: the motors were stopped, nothing pushes on
    assert lily.pose[0] == pytest.approx(x, abs=2)


def test_example_3_tolerate_impediments_returns_impediment() -> None:
    w, lily = fig.scene()
    assert fig.example_3(lily) == "impediment"
    # outside the block the default handler is back
    with pytest.raises(mobot.Impediment):
        lily.translate()


def test_the_three_examples_inside_a_run() -> None:
    out = {}

    def program(r: mobot.Robot) -> None:
        out[1] = fig.example_1(r)
        # The stop decelerates into the wall; back off once the wheelbase has settled.
        r.sleep(2)
        r.translate(by=-200)
        out[2] = fig.example_2(r)
        r.sleep(2)
        r.translate(by=-200)
        out[3] = fig.example_3(r)

    w, lily = fig.scene()
    res = w.run({"lily": program}, timeout=60)
    assert res.reason == "finished"
    assert out[1] is True
    assert isinstance(out[2], mobot.Impediment)
    assert out[3] == "impediment"
    kinds = [e["kind"] for e in res.events]
    assert kinds.count("impediment") == 2


def test_a_replaced_handler_gives_the_motions_result() -> None:
    w, lily = fig.scene()
    seen = []

    def handler(robot: mobot.Robot, status: mobot.Status):
        seen.append((robot.name, status.motion, status.stalled))
        return ("bumped", round(status.distance))

    lily.impediment_handler = handler
    assert lily.impediment_handler is handler
    result = lily.translate()
    assert result[0] == "bumped" and result[1] == pytest.approx(798, abs=20)
    assert seen == [("lily", "translate", True)]
    lily.impediment_handler = None  # the default is back
    with pytest.raises(mobot.Impediment):
        lily.translate()


def test_tolerance_is_per_program_not_per_robot() -> None:
    # Two tasks of one robot: only the one inside tolerate_impediments gets "impediment".
    w, lily = fig.scene()
    out = {}

    def rotator(r: mobot.Robot) -> None:
        try:
            out["rotate"] = r.rotate(by=30, torque=0.01)  # so weak that it stalls at once
        except mobot.Impediment as e:
            out["rotate"] = e

    def program(r: mobot.Robot) -> None:
        r.spawn(rotator)
        with r.tolerate_impediments():
            out["translate"] = r.translate()

    w.run({"lily": program}, timeout=30)
    assert out["translate"] == "impediment"
    assert isinstance(out["rotate"], mobot.Impediment)
