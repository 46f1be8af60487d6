"""The hand-kept stubs match the native module (mypy.stubtest), and the package is typed."""

from __future__ import annotations

import pathlib
import subprocess
import sys

import mobot


def test_stubtest_finds_no_difference(tmp_path: pathlib.Path) -> None:
    # (run in a scratch directory: mypy leaves its cache where it runs)
    r = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "mobot._mobot", "--ignore-missing-stub"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stdout + r.stderr


def test_package_is_typed_and_exports_the_error_tree() -> None:
    assert (pathlib.Path(mobot.__file__).parent / "py.typed").exists()
    for e in (mobot.Impediment, mobot.InvalidArgument, mobot.UnknownName, mobot.ModuleReset,
              mobot.AxisBusy, mobot.SimulationError):
        assert issubclass(e, mobot.MobotError)
    assert issubclass(mobot.InvalidArgument, ValueError)
    assert issubclass(mobot.UnknownName, KeyError)
    assert not issubclass(mobot.Cancelled, Exception)
