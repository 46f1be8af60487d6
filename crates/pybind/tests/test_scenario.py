"""A world from a scenario runs the scenario's own programs to its goal, as `mobot run` does,
and a recording of that run is one `mobot replay --verify` re-runs (issue 6)."""

from __future__ import annotations

import math
import os
import pathlib
import shutil
import subprocess

import pytest
from mcap.reader import make_reader

import mobot

REPO = pathlib.Path(__file__).resolve().parents[3]
ALIGN_TOML = REPO / "crates" / "mobot-sim" / "scenarios" / "align.toml"


def mobot_command() -> str | None:
    """The `mobot` command, as the workspace's tests built it (scripts/test builds it first)."""
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", REPO / "target"))
    for candidate in (os.environ.get("MOBOT_BIN"), target / "debug" / "mobot", shutil.which("mobot")):
        if candidate and pathlib.Path(candidate).is_file():
            return str(candidate)
    return None


def metadata(path: pathlib.Path) -> dict[str, str]:
    with open(path, "rb") as f:
        for m in make_reader(f).iter_metadata():
            if m.name == "mobot":
                return dict(m.metadata)
    raise AssertionError("no mobot metadata")


def test_run_without_programs_runs_the_scenarios_own_to_its_goal() -> None:
    # align.toml: TOMMY squares up and pushes the crate 400 mm; goal: crate within 30 mm of
    # (700, 0) within 60 s.
    w = mobot.World.scenario("align")
    res = w.run()
    assert res.reason == "until"
    x, y, _ = w.object("crate").pose
    assert math.hypot(x - 700, y) <= 30
    assert 0 < res.time < 60


def test_a_scenario_file_runs_the_same_as_the_built_in() -> None:
    a = mobot.World.scenario("align", seed=3)
    b = mobot.World.load(ALIGN_TOML, seed=3)
    ra, rb = a.run(timeout=4), b.run(timeout=4)
    assert ra.reason == rb.reason == "timeout"
    assert a.robot("tommy").pose == b.robot("tommy").pose
    assert (ra.trajectories["tommy"] == rb.trajectories["tommy"]).all()


def test_programs_given_override_the_scenarios() -> None:
    w = mobot.World.scenario("align")
    start = w.object("crate").pose
    res = w.run({"tommy": lambda r: r.sleep(1.0)})
    assert res.reason == "finished" and res.time == pytest.approx(1.0)
    assert w.object("crate").pose == start


def test_a_run_of_python_programs_ends_with_them_while_the_scenarios_go_on() -> None:
    w = mobot.World.scenario("couch-reorient")
    assert w.run(timeout=1).reason == "timeout"  # starts the couch's ASYNC-ONLINE programs
    res = w.run({"lily": lambda r: r.sleep(0.5)})
    assert res.reason == "finished" and res.time == pytest.approx(1.5)


def test_until_and_timeout_given_replace_the_goals() -> None:
    w = mobot.World.scenario("align")
    res = w.run(timeout=0.5)
    assert res.reason == "timeout" and res.time == pytest.approx(0.5)
    w = mobot.World.scenario("align")
    res = w.run(until=lambda world: world.time >= 0.3)
    assert res.reason == "until" and res.time == pytest.approx(0.3)


def test_a_world_built_in_code_has_no_programs_of_its_own() -> None:
    w = mobot.World(seed=0)
    w.add_robot("tommy")
    with pytest.raises(TypeError, match="programs"):
        w.run()


def test_a_recording_of_the_scenarios_programs_embeds_it_and_replays(tmp_path: pathlib.Path) -> None:
    path = tmp_path / "align.mcap"
    w = mobot.World.scenario("align", seed=5)
    w.run(timeout=3, record=path)
    meta = metadata(path)
    assert meta["scenario_name"] == "align" and meta["seed"] == "5"
    assert meta["scenario_toml"] == ALIGN_TOML.read_text()
    cmd = mobot_command()
    if cmd is None:
        pytest.skip("no `mobot` command built (cargo build --bin mobot)")
    r = subprocess.run([cmd, "replay", "--verify", str(path)], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr
    assert "verified" in r.stdout


def test_a_recording_of_python_programs_says_it_cannot_be_re_simulated(tmp_path: pathlib.Path) -> None:
    path = tmp_path / "python.mcap"
    w = mobot.World.scenario("align")
    w.run({"tommy": lambda r: r.translate(by=100)}, record=path)
    meta = metadata(path)
    assert "Python programs" in meta["scenario_name"] and meta["scenario_toml"] == ""
    # a world changed by hand is no longer the file either
    changed = tmp_path / "changed.mcap"
    w = mobot.World.scenario("align")
    w.add_wall("extra", start=(0, 1000), end=(100, 1000))
    w.run(timeout=0.2, record=changed)
    assert metadata(changed)["scenario_toml"] == ""
    cmd = mobot_command()
    if cmd is None:
        pytest.skip("no `mobot` command built (cargo build --bin mobot)")
    r = subprocess.run([cmd, "replay", "--verify", str(path)], capture_output=True, text=True)
    assert r.returncode == 2, r.stdout + r.stderr
    assert "cannot be re-simulated" in r.stderr
    assert "Traceback" not in r.stderr and "panicked" not in r.stderr
