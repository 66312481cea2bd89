"""2D segmentation against exact overlaps."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from mortar_contact.segmentation import segment_line2


def seg1(s, m):
    return segment_line2(np.array([s], float), np.array([m], float), [0], [0])


def overlap_length(seg, s):
    L = np.linalg.norm(np.subtract(s[1], s[0]))
    return float(np.sum(seg.xi_b - seg.xi_a) * L / 2)


@pytest.mark.parametrize(
    "master, expected",
    [
        (((3.0, 1.0), (-1.0, 1.0)), 2.0),  # master covers the slave
        (((1.5, 0.5), (0.5, 0.5)), 1.0),  # inside
        (((3.0, 0.2), (1.0, 0.2)), 1.0),  # partial, right end
        (((0.5, -0.1), (-2.0, 0.3)), 0.5),  # partial, left end, tilted master
    ],
)
def test_exact_overlaps(master, expected):
    s = ((0.0, 0.0), (2.0, 0.0))
    seg = seg1(s, master)
    assert seg.n_pairs == 1
    assert overlap_length(seg, s) == pytest.approx(expected, rel=1e-14)


@pytest.mark.parametrize("master", [((3.0, 1.0), (2.0, 1.0)), ((2.5, 1.0), (2.0, 1.0))])
def test_disjoint_and_touching_pairs_are_dropped(master):
    seg = seg1(((0.0, 0.0), (2.0, 0.0)), master)
    assert seg.n_pairs == 0


def test_orthogonal_master_is_dropped():
    seg = seg1(((0.0, 0.0), (2.0, 0.0)), ((1.0, 1.0), (1.0, 2.0)))
    assert seg.n_pairs == 0


def test_case_flags_follow_the_overlap_ends():
    seg = seg1(((0.0, 0.0), (2.0, 0.0)), ((1.5, 1.0), (0.5, 1.0)))
    # xi_a is master node 2 (x = 0.5), xi_b is master node 1 (x = 1.5)
    np.testing.assert_array_equal(seg.case[0], [0, 1, 1, 0])
    assert seg.xi_a[0] == pytest.approx(-0.5) and seg.xi_b[0] == pytest.approx(0.5)


def test_fully_covered_slave_sums_to_its_length():
    rng = np.random.default_rng(3)
    for _ in range(20):
        s = rng.normal(size=(2, 2))
        t = s[1] - s[0]
        nrm = np.array([t[1], -t[0]])
        # master polyline over the slave, random nodes, extending beyond both ends
        u = np.sort(np.concatenate([[-0.3, 1.2], rng.uniform(0, 1, 6)]))[::-1]
        pts = s[0] + u[:, None] * t + (0.1 + 0.05 * rng.normal(size=(len(u), 1))) * nrm
        m = np.stack([pts[:-1], pts[1:]], axis=1)
        seg = segment_line2(
            np.repeat(s[None], len(m), 0), m, np.zeros(len(m), int), np.arange(len(m))
        )
        L = np.linalg.norm(t)
        assert overlap_length(seg, s) == pytest.approx(L, rel=1e-12, abs=0)


def test_integration_points_map_between_coordinates():
    s = ((0.0, 0.0), (2.0, 0.0))
    seg = seg1(s, ((1.5, 1.0), (0.5, 1.0)))
    pair, xs, xm, w = seg.integration_points(order=3)
    x_slave = 1.0 + xs  # x = L/2 (1 + xi)
    x_master = 1.0 - 0.5 * xm  # master node 1 at x = 1.5 (eta = -1), node 2 at 0.5
    np.testing.assert_allclose(x_slave, x_master, rtol=1e-14)
    assert np.sum(w) == pytest.approx(1.0)


# --- property-based checks (hypothesis) ----------------------------------------------

coord = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False)
angle = st.floats(0.0, 2 * np.pi, allow_nan=False)


def _rigid(x, theta, shift):
    c, s = np.cos(theta), np.sin(theta)
    return x @ np.array([[c, s], [-s, c]]) + shift


@settings(max_examples=200, deadline=None)
@given(
    s=st.tuples(coord, coord, coord, coord),
    m=st.tuples(coord, coord, coord, coord),
    theta=angle,
    shift=st.tuples(coord, coord),
)
def test_overlap_is_invariant_and_bounded(s, m, theta, shift):
    s = np.reshape(s, (2, 2))
    m = np.reshape(m, (2, 2))
    L = np.linalg.norm(s[1] - s[0])
    if L < 1e-3 or np.linalg.norm(m[1] - m[0]) < 1e-3:
        return
    seg = seg1(s, m)
    length = overlap_length(seg, s)
    assert 0.0 <= length <= L * (1 + 1e-14)
    # exact: the intersection of [0, L] with the projected master interval
    t = (s[1] - s[0]) / L
    p = sorted([(m[0] - s[0]) @ t, (m[1] - s[0]) @ t])
    exact = max(0.0, min(L, p[1]) - max(0.0, p[0]))
    tol = 1e-12 * max(L, 1.0)
    if seg.n_pairs:
        assert length == pytest.approx(exact, abs=tol)
    else:
        assert exact <= 2.0 * L * 1e-12 + tol or p[1] - p[0] <= 2e-12 * L + tol
    # rigid motion of both segments and reversed master numbering change nothing
    shift = np.asarray(shift)
    moved = seg1(_rigid(s, theta, shift), _rigid(m, theta, shift))
    flipped = seg1(s, m[::-1])
    for other in (moved, flipped):
        assert other.n_pairs == seg.n_pairs
        assert overlap_length(other, s) == pytest.approx(length, abs=1e-11 * max(L, 1.0))
