"""Figure 13: every row of the table, run as a program (examples/figure_13.py)."""

from __future__ import annotations

import pytest

import figure_13 as fig

# The wall is at x = 1500 mm (its face at 1450); LILY's radius is 152.5 mm.
CONTACT = 1450 - 152.5


def row(label: str):
    for lab, scene_args, program in fig.ROWS:
        if lab == label:
            return fig.run_row(scene_args, program)
    raise KeyError(label)


def test_translate_runs_at_the_default_speed_until_an_impediment() -> None:
    result, distance, speed = row("(translate)")
    assert result == "impediment"
    assert distance == pytest.approx(CONTACT, abs=15)
    assert speed == pytest.approx(300, rel=0.03)


def test_translate_by_750_goes_750_mm_and_returns_true() -> None:
    result, distance, speed = row("(translate 'by 750)")
    assert result is True
    assert distance == pytest.approx(750, rel=0.01)
    assert speed == pytest.approx(300, rel=0.03)


def test_translate_vel_220_runs_at_220_until_an_impediment() -> None:
    result, distance, speed = row("(translate 'vel 220)")
    assert result == "impediment"
    assert distance == pytest.approx(CONTACT, abs=15)
    assert speed == pytest.approx(220, rel=0.03)


def test_translate_by_2000_vel_400() -> None:
    result, distance, speed = row("(translate 'by 2000 'vel 400)")
    assert result is True
    assert distance == pytest.approx(2000, rel=0.01)
    assert speed == pytest.approx(400, rel=0.03)


def test_translate_until_bumpers_stops_at_contact_with_the_predicates_value() -> None:
    result, distance, speed = row("(translate 'until (not (zero? (read-bumpers))))")
    assert result is True
    # The bumpers close before the chassis meets the wall: no impediment, just the predicate.
    assert CONTACT - 20 < distance <= CONTACT + 1


def test_translate_until_sonar_by_640_completes_when_nothing_is_near() -> None:
    result, distance, speed = row(
        "(translate 'until (> *threshold* (read-sonar 2)) 'by 640 'vel 450)"
    )
    assert result is True
    assert distance == pytest.approx(640, rel=0.01)
    # 640 mm at 225 mm/s² never reaches 450 mm/s: a triangle, peak sqrt(a·d).
    assert speed == pytest.approx((225 * 640) ** 0.5, rel=0.03)


def test_translate_until_sonar_stops_early_when_sonar_2_sees_the_wall() -> None:
    result, distance, _ = row("  ... with a wall on the left from x = 100 mm")
    assert result is True
    assert distance < 500  # the predicate ended it, not the 640 mm
