"""The `pusher` probe pushing off-centre through the Python API (MECHANICS.md §1 and §3).

The probe "moves as commanded regardless of load": pushing rectangles and a concave polygon
off-centre it stays on its commanded line, and the object's twist per unit of *commanded*
advance is the exact quasi-static one, which this test computes itself by integrating §1's
friction over the footprint (uniform pressure, sticking contact).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import mobot

PROBE_RADIUS = 20.0  # mm, the probe's disc
SPEED = 20.0  # mm/s


def inside(points: np.ndarray, poly: list[tuple[float, float]]) -> np.ndarray:
    """Even-odd rule: which of `points` (n × 2) lie inside the polygon."""
    x, y = points[:, 0], points[:, 1]
    result = np.zeros(len(points), dtype=bool)
    n = len(poly)
    for i in range(n):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % n]
        crosses = (y1 > y) != (y2 > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            at = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
        result ^= crosses & (x < at)
    return result


def support(poly: list[tuple[float, float]], cells: int = 150) -> np.ndarray:
    """Cell centres of a fine grid inside the polygon (metres, the polygon's frame)."""
    p = np.array(poly, dtype=float)
    lo, hi = p.min(axis=0), p.max(axis=0)
    side = (hi - lo).max() / cells
    xs = np.arange(lo[0] + side / 2, hi[0], side)
    ys = np.arange(lo[1] + side / 2, hi[1], side)
    grid = np.stack(np.meshgrid(xs, ys), axis=-1).reshape(-1, 2)
    return grid[inside(grid, poly)]


def exact_turn_rate(pts: np.ndarray, rc: np.ndarray, p: np.ndarray) -> float:
    """ω (rad per metre of pusher advance) of the sticking quasi-static twist: the twist turns
    about r0 = rc + h·perp(p) at ω = 1/h (so the contact point moves with p), and h is where the
    support friction's moment about the contact point vanishes (§1)."""
    perp = np.array([-p[1], p[0]])

    def moment(h: float) -> float:
        r0 = rc + h * perp
        d = pts - r0
        u = np.stack([-d[:, 1], d[:, 0]], axis=1) * math.copysign(1.0, h)
        u /= np.linalg.norm(u, axis=1, keepdims=True)
        arm = pts - rc
        return float(np.sum(arm[:, 0] * -u[:, 1] - arm[:, 1] * -u[:, 0]))

    hs = [s * 1e-3 * 10 ** (k / 40) for s in (-1.0, 1.0) for k in range(240)]
    hs.sort()
    for h0, h1 in zip(hs, hs[1:]):
        if h0 < 0 < h1:
            continue
        m0, m1 = moment(h0), moment(h1)
        if m0 == 0 or (m0 > 0) != (m1 > 0):
            for _ in range(60):
                mid = 0.5 * (h0 + h1)
                mm = moment(mid)
                if (mm > 0) == (m0 > 0):
                    h0, m0 = mid, mm
                else:
                    h1 = mid
            return 1.0 / (0.5 * (h0 + h1))
    raise AssertionError("no sticking quasi-static twist found")


def contact_in_body(obj: mobot.Object, probe: mobot.Robot, centroid: np.ndarray,
                    poly_m: list[tuple[float, float]]) -> tuple[np.ndarray, np.ndarray]:
    """The contact point (metres, body frame centred on the centroid) and the commanded
    direction (+x in the world) in the body frame."""
    ox, oy, oh = obj.pose
    px, py, _ = probe.pose
    c, s = math.cos(math.radians(oh)), math.sin(math.radians(oh))
    dx, dy = (px - ox) / 1000.0, (py - oy) / 1000.0
    centre = np.array([c * dx + s * dy, -s * dx + c * dy])
    # Nearest point of the outline to the probe's centre.
    best, best_d = None, math.inf
    for i in range(len(poly_m)):
        a, b = np.array(poly_m[i]), np.array(poly_m[(i + 1) % len(poly_m)])
        t = np.clip(np.dot(centre - a, b - a) / np.dot(b - a, b - a), 0.0, 1.0)
        q = a + t * (b - a)
        if np.linalg.norm(q - centre) < best_d:
            best, best_d = q, np.linalg.norm(q - centre)
    return best - centroid, np.array([c, -s])


def rectangle(a: float, b: float) -> list[tuple[float, float]]:
    return [(-a / 2, -b / 2), (a / 2, -b / 2), (a / 2, b / 2), (-a / 2, b / 2)]


# An L: the concave corner faces up and right; its centroid is not on the pushed face's middle.
ELL = [(-500.0, -500.0), (500.0, -500.0), (500.0, -100.0), (-100.0, -100.0), (-100.0, 500.0),
       (-500.0, 500.0)]

CASES = [
    # (name, outline in mm (object frame), lateral offset of the probe's line from the origin, mm)
    ("1000 x 1000, e = 100", rectangle(1000, 1000), 100.0),
    ("1000 x 1000, e = 250", rectangle(1000, 1000), 250.0),
    ("800 x 2000, e = 500", rectangle(800, 2000), 500.0),
    ("L, e = 250", ELL, 250.0),
    ("L, e = -300", ELL, -300.0),
]


def test_our_integral_reproduces_the_mechanics_table():
    # MECHANICS.md §3, "exact" ω per metre of advance: (a, b, e, ω).
    for a, b, e, omega in [(1.0, 1.0, 0.10, -0.2905), (1.0, 1.0, 0.45, -0.8375),
                           (0.8, 2.0, 0.90, -0.6497)]:
        pts = support(rectangle(a, b))
        pts = pts - pts.mean(axis=0)
        got = exact_turn_rate(pts, np.array([-a / 2, e]), np.array([1.0, 0.0]))
        assert abs(got - omega) <= 0.005 * abs(omega), (a, b, e, got, omega)


@pytest.mark.parametrize("name,outline,e", CASES, ids=[c[0] for c in CASES])
def test_probe_holds_its_line_and_the_twist_is_exact(name, outline, e):
    w = mobot.World(seed=0, floor_friction=0.5)
    if outline == ELL:
        obj = w.add_object("o", shape="polygon", points=outline, mass=20, surface_friction=2.0)
    else:
        (x0, y0), (x1, y1) = outline[0], outline[2]
        obj = w.add_object("o", shape="box", width=x1 - x0, depth=y1 - y0, mass=20,
                           surface_friction=2.0)
    face = min(x for x, _ in outline)
    probe = w.add_robot("probe", model="pusher", x=face - PROBE_RADIUS - 0.5, y=e, heading=0)
    start = probe.pose
    poly_m = [(x / 1000.0, y / 1000.0) for x, y in outline]
    # Uniform pressure, centre of friction at the centroid (cof = (0, 0)).
    full = support(poly_m)
    centroid = full.mean(axis=0)
    pts = full - centroid

    def exact_now() -> float:
        rc, direction = contact_in_body(obj, probe, centroid, poly_m)
        return exact_turn_rate(pts, rc, direction)

    # Reach the face and load the contact, then measure over 40 mm of commanded advance.
    assert probe.translate(by=10, vel=SPEED) is True
    before_x, before_turn = probe.pose[0], obj.turned
    exact_before = exact_now()
    assert probe.translate(by=40, vel=SPEED) is True
    advance = (probe.pose[0] - before_x) / 1000.0
    turned = math.radians(obj.turned - before_turn)
    exact = 0.5 * (exact_before + exact_now())
    measured = turned / advance
    print(f"{name}: {measured:.4f} rad/m of commanded advance, exact {exact:.4f}")

    x, y, heading = probe.pose
    total = x - start[0]
    drift = abs(y - start[1])
    assert drift <= 0.005 * total, f"{name}: the probe drifted {drift:.2f} mm sideways over {total:.1f} mm"
    assert abs(heading - start[2]) <= 0.2, f"{name}: the probe turned {heading - start[2]:.3f}°"
    assert abs(measured - exact) <= 0.03 * abs(exact), (
        f"{name}: turned {measured:.4f} rad/m of commanded advance, exact {exact:.4f}")
