"""Figure 12: Protocol 2Mθ as written, two robots pushing a box (examples/figure_12.py)."""

from __future__ import annotations

import pytest

import figure_12 as fig


def test_two_m_theta_pushes_the_box_straight_and_the_predicates_value_is_the_result() -> None:
    w, result, log = fig.run(seed=0, seconds=40)
    assert result.reason == "timeout"
    assert result.time == pytest.approx(40, abs=0.02)
    x, y, heading = w.object("box").pose
    assert x - 600 > 300  # pushed forward
    assert abs(y) < 100 and abs(heading) < 10  # and kept on its line
    # The predicate returns the sign of the change of θ, and that is what push returned.
    signs = [r for _, r in log if r in (1, -1)]
    assert len(signs) >= 4
    assert all(r in (1, -1, "impediment") for _, r in log)
    assert {name for name, _ in log} == {"tommy", "lily"}
