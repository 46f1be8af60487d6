"""The report's circuits and protocols from Rust, called from Python."""

from __future__ import annotations

import pytest

import mobot


def crate_ahead(heading: float = 20.0):
    w = mobot.World(seed=0)
    r = w.add_robot("tommy", model="tommy", heading=heading)
    w.add_object("crate", shape="box", width=600, depth=600, x=700, mass=10)
    return w, r


def test_align_squares_up_at_the_prompt_and_in_a_run() -> None:
    w, r = crate_ahead()
    assert mobot.circuits.align(r) == "square"
    # both front switches closed: the face is square ahead within align's tolerance
    assert abs(r.pose[2]) < 4
    w, r = crate_ahead()
    out = {}
    res = w.run({"tommy": lambda robot: out.setdefault("a", mobot.circuits.align(robot))})
    assert out["a"] == "square" and res.reason == "finished"


def test_prim_push_ends_in_an_impediment_at_a_wall() -> None:
    w = mobot.World(seed=0)
    r = w.add_robot("tommy", model="tommy")
    w.add_wall("wall", start=(600, -1000), end=(600, 1000))
    assert mobot.circuits.prim_push(r) == "impediment"
    assert r.pose[0] == pytest.approx(550 - 152.5, abs=20)


def test_a_protocol_is_a_program_and_stops_with_the_run() -> None:
    w, r = crate_ahead(heading=0)
    res = w.run({"tommy": mobot.protocols.pusher}, timeout=10)
    assert res.reason == "timeout"
    assert w.object("crate").pose[0] > 800  # pushed
    x = w.object("crate").pose[0]
    w.step(200)  # the run cancelled the protocol: nothing pushes on
    assert w.object("crate").pose[0] == pytest.approx(x, abs=60)


def test_the_steerer_alone_does_not_drive() -> None:
    # Its translation is compliant: it steers what pushes it, and nothing pushes here.
    w = mobot.World(seed=0)
    s = w.add_robot("s", model="tommy")
    res = w.run({"s": mobot.protocols.steerer([(0, 0), (800, 0)])}, timeout=5)
    assert res.reason == "timeout"
    assert abs(s.pose[0]) < 20


def test_the_steerers_corners_are_rounded_or_refused_as_in_scenario_files() -> None:
    assert mobot.protocols.CORNER_RADIUS == 2000
    sharp = [(0, 0), (3000, 0), (3000, 300)]  # a right angle with 300 mm beyond it
    w = mobot.World(seed=0)
    w.add_robot("s", model="tommy")
    with pytest.raises(mobot.InvalidArgument, match="path point 1 turns 90°"):
        w.run({"s": mobot.protocols.steerer(sharp)}, timeout=1)
    with pytest.raises(mobot.InvalidArgument, match="corner_radius"):
        w.run({"s": mobot.protocols.steerer(sharp, corner_radius=0)}, timeout=1)
    # As drawn, or with room to round the corner, the Steerer starts (and waits to be pushed).
    for path, radius in ((sharp, None), ([(0, 0), (3000, 0), (3000, 3000)], 2000.0)):
        w = mobot.World(seed=0)
        w.add_robot("s", model="tommy")
        res = w.run({"s": mobot.protocols.steerer(path, corner_radius=radius)}, timeout=1)
        assert res.reason == "timeout"


def test_bad_circuit_arguments() -> None:
    w, r = crate_ahead()
    with pytest.raises(ValueError, match="path"):
        mobot.circuits.steer(r, [(0, 0)])
    with pytest.raises(ValueError, match="slid"):
        mobot.circuits.spin(r, slid="up")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="name"):
        r._circuit("dance")


def test_settings_are_keywords_named_as_the_rust_params() -> None:
    # approach_vel is align's approach speed: a faster approach meets the face sooner
    w_slow, r = crate_ahead()
    assert mobot.circuits.align(r, approach_vel=40) == "square"
    w_fast, r = crate_ahead()
    assert mobot.circuits.align(r, approach_vel=160) == "square"
    assert w_fast.time < w_slow.time
    # a nested settings struct is a dict of its fields
    w, r = crate_ahead(heading=0)
    assert mobot.circuits.push_track(r, angle=20, push={"vel": 120}, break_ticks=5) in (
        "contact_break",
        "impediment",
    )


def test_bad_settings_are_named() -> None:
    w, r = crate_ahead()
    with pytest.raises(TypeError, match="approach_speed"):
        mobot.circuits.align(r, approach_speed=100)
    with pytest.raises(TypeError, match=r"push\.speed"):
        mobot.circuits.push_track(r, push={"speed": 1})
    with pytest.raises(TypeError, match="tries"):
        mobot.circuits.align(r, tries=1.5)
    with pytest.raises(ValueError, match="angle"):
        mobot.circuits.push_track(r, angle=float("nan"))
    with pytest.raises(ValueError, match=r"push\.vel"):
        mobot.circuits.push_track(r, push={"vel": -1})
    with pytest.raises(ValueError, match="slide"):
        mobot.circuits.push_track(r, slide="up")
    assert w.time == 0  # nothing ran


def test_protocol_settings_are_checked_when_the_program_is_made() -> None:
    with pytest.raises(ValueError, match="cone"):
        mobot.protocols.async_online_with(cone=-1)
    with pytest.raises(ValueError, match="seek_scans.*at most 4"):
        mobot.protocols.async_online_with(seek_scans=5)
    mobot.protocols.async_online_with(seek_scans=2, seek_extent=500, seek_bump=100)
    with pytest.raises(ValueError, match="retrack"):
        mobot.protocols.async_online_with(retrack=float("nan"))
    mobot.protocols.async_online_with(retrack=0)
    with pytest.raises(ValueError, match="regraze"):
        mobot.protocols.async_online_with(regraze=-1)
    with pytest.raises(TypeError, match="regraze"):
        mobot.protocols.async_online_with(regraze=1.5)
    mobot.protocols.async_online_with(regraze=0, regraze_along=60)
    with pytest.raises(TypeError, match=r"track\.bogus"):
        mobot.protocols.async_online_with(track={"bogus": 1})
    with pytest.raises(TypeError, match="bogus"):
        mobot.protocols.pusher_with(bogus=1)
    program = mobot.protocols.pusher_with(push={"vel": 150})
    w, r = crate_ahead(heading=0)
    assert w.run({"tommy": program}, timeout=10).reason == "timeout"
    assert w.object("crate").pose[0] > 800  # it pushed


@pytest.mark.parametrize(
    "name",
    ["align", "push-track", "spin", "graze", "prim-push", "steer", "two-m-theta", "async-online", "pusher"],
)
def test_every_circuit_takes_settings_and_refuses_unknown_ones(name: str) -> None:
    from mobot._mobot import _check_params

    _check_params(name, {})
    with pytest.raises(TypeError, match=f"{name}: unknown keyword `nope`"):
        _check_params(name, {"nope": 1})
