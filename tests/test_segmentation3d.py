"""3D segmentation: clip-polygon areas against an independent exact method, invariances,
full coverage, vertex origins and degenerate configurations."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from mortar_contact.segmentation.facet3 import (
    EDGE_CROSSING,
    MASTER_NODE,
    SLAVE_NODE,
    segment_candidates,
    segment_facets3,
)


# --- independent reference: Green's theorem with Cyrus-Beck edge clipping ------------------
def _frame(xs):
    x0 = xs.mean(axis=0)
    a, b = (xs[1] - xs[0], xs[2] - xs[0]) if len(xs) == 3 else (xs[2] - xs[0], xs[3] - xs[1])
    n = np.cross(a, b)
    n /= np.linalg.norm(n)
    q, _ = np.linalg.qr(np.column_stack([n, np.eye(3)]))
    t1, t2 = q[:, 1], q[:, 2]
    if np.dot(np.cross(t1, t2), n) < 0:
        t2 = -t2
    return x0, t1, t2


def _plane(x, x0, t1, t2):
    d = x - x0
    return np.column_stack([d @ t1, d @ t2])


def _ccw(p):
    a = 0.5 * np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1])
    return p if a > 0 else p[::-1]


def _edge_inside(p, q, poly):
    """Parameter range [t0, t1] of segment p->q inside convex CCW polygon ``poly``."""
    t0, t1 = 0.0, 1.0
    d = q - p
    for k in range(len(poly)):
        a, b = poly[k], poly[(k + 1) % len(poly)]
        e = b - a
        f0 = e[0] * (p[1] - a[1]) - e[1] * (p[0] - a[0])  # >= 0 inside
        fd = e[0] * d[1] - e[1] * d[0]
        if abs(fd) < 1e-300:
            if f0 < 0:
                return None
            continue
        t = -f0 / fd
        if fd > 0:
            t0 = max(t0, t)
        else:
            t1 = min(t1, t)
    return (t0, t1) if t1 > t0 else None


def overlap_area_green(xs, xm):
    """Exact area of the projected overlap, 1/2 closed integral of (x dy - y dx) along the
    parts of each polygon's boundary inside the other."""
    x0, t1, t2 = _frame(xs)
    A = _ccw(_plane(xs, x0, t1, t2))
    B = _ccw(_plane(xm, x0, t1, t2))
    area = 0.0
    for P, Q in ((A, B), (B, A)):
        for k in range(len(P)):
            p, q = P[k], P[(k + 1) % len(P)]
            r = _edge_inside(p, q, Q)
            if r is None:
                continue
            a = p + r[0] * (q - p)
            b = p + r[1] * (q - p)
            area += 0.5 * (a[0] * b[1] - b[0] * a[1])
    return area


def slave_area(xs):
    x0, t1, t2 = _frame(xs)
    P = _plane(xs, x0, t1, t2)
    return abs(0.5 * np.sum(P[:, 0] * np.roll(P[:, 1], -1) - np.roll(P[:, 0], -1) * P[:, 1]))


# --- helpers ------------------------------------------------------------------------------
def seg(xs, xm):
    return segment_facets3(xs[None], xm[None], np.array([0]), np.array([0]))


def cell_area(s):
    pair, tri = s.cells()
    e1 = tri[:, 1] - tri[:, 0]
    e2 = tri[:, 2] - tri[:, 0]
    a = 0.5 * (e1[:, 0] * e2[:, 1] - e1[:, 1] * e2[:, 0])
    return pair, a


def total_area(xs, xm):
    s = seg(xs, xm)
    _, a = cell_area(s)
    assert np.all(a >= 0.0)
    return float(a.sum())


def rotation(angles):
    a, b, c = angles
    rz = np.array([[np.cos(a), -np.sin(a), 0], [np.sin(a), np.cos(a), 0], [0, 0, 1]])
    ry = np.array([[np.cos(b), 0, np.sin(b)], [0, 1, 0], [-np.sin(b), 0, np.cos(b)]])
    rx = np.array([[1, 0, 0], [0, np.cos(c), -np.sin(c)], [0, np.sin(c), np.cos(c)]])
    return rz @ ry @ rx


def convex_polygon(n, angles, radii, centre):
    """Convex polygon, counter-clockwise in the xy plane: points on an ellipse."""
    th = np.sort(np.asarray(angles))
    rx, ry = radii
    return np.column_stack([centre[0] + rx * np.cos(th), centre[1] + ry * np.sin(th), np.zeros(n)])


def _spread(th, n):
    """Angles that keep every polygon edge away from degenerate (min gap 0.3 rad)."""
    th = np.sort(np.mod(th, 2 * np.pi))
    gaps = np.diff(np.concatenate([th, [th[0] + 2 * np.pi]]))
    return th if gaps.min() > 0.3 else None


@st.composite
def facet_pair(draw):
    ks = draw(st.sampled_from([3, 4]))
    km = draw(st.sampled_from([3, 4]))
    f = st.floats(0, 2 * np.pi)
    ths = _spread(np.array([draw(f) for _ in range(ks)]), ks)
    thm = _spread(np.array([draw(f) for _ in range(km)]), km)
    if ths is None or thm is None:
        ths = np.arange(ks) * 2 * np.pi / ks + 0.1
        thm = np.arange(km) * 2 * np.pi / km + 0.2
    r = st.floats(0.5, 2.0)
    xs = convex_polygon(ks, ths, (draw(r), draw(r)), (0.0, 0.0))
    c = st.floats(-1.5, 1.5)
    xm = convex_polygon(km, thm, (draw(r), draw(r)), (draw(c), draw(c)))
    # the master faces the slave: clockwise seen from +z, a little above, slightly tilted
    xm = xm[::-1]
    tilt = rotation((0.0, draw(st.floats(-0.3, 0.3)), draw(st.floats(-0.3, 0.3))))
    xm = xm @ tilt.T + np.array([0.0, 0.0, draw(st.floats(-0.2, 0.2))])
    R = rotation((draw(f), draw(f), draw(f)))
    t = np.array([draw(st.floats(-100, 100)) for _ in range(3)])
    return xs, xm, R, t


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(facet_pair())
def test_area_against_green_and_invariances(case):
    xs, xm, R, t = case
    ref = overlap_area_green(xs, xm)
    scale = slave_area(xs)
    a0 = total_area(xs, xm)
    assert abs(a0 - ref) <= 1e-12 * scale
    # rigid motion of both facets
    a1 = total_area(xs @ R.T + t, xm @ R.T + t)
    assert abs(a1 - ref) <= 1e-12 * scale * (1 + np.abs(t).max())
    # cyclic renumbering of the vertices of both facets
    a2 = total_area(np.roll(xs, 1, axis=0), np.roll(xm, -1, axis=0))
    assert abs(a2 - ref) <= 1e-12 * scale


def _origin_positions(s, xs, xm):
    """Plane coordinates of the clip vertices rebuilt from their recorded origins."""
    x0, n0, t1, t2 = s.frame[0]
    P = np.column_stack([(xs - x0) @ t1, (xs - x0) @ t2])
    Q = np.column_stack([(xm - x0) @ t1, (xm - x0) @ t2])
    out = []
    for k in range(s.n_vertices[0]):
        kind, a, b = s.kind[0, k], s.a[0, k], s.b[0, k]
        if kind == SLAVE_NODE:
            out.append(P[a])
        elif kind == MASTER_NODE:
            out.append(Q[a])
        else:
            assert kind == EDGE_CROSSING
            p, e = P[a], P[(a + 1) % len(P)] - P[a]
            q, f = Q[b], Q[(b + 1) % len(Q)] - Q[b]
            ts = np.linalg.solve(np.column_stack([e, -f]), q - p)
            out.append(p + ts[0] * e)
    return np.array(out)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(facet_pair())
def test_vertex_origins_rebuild_the_polygon(case):
    xs, xm, R, t = case
    s = seg(xs @ R.T + t, xm @ R.T + t)
    if s.n_pairs == 0:
        return
    v = _origin_positions(s, xs @ R.T + t, xm @ R.T + t)
    n = s.n_vertices[0]
    assert np.abs(v - s.vertices[0, :n]).max() <= 1e-10 * np.sqrt(slave_area(xs))


@pytest.mark.parametrize("km", [3, 4])
@pytest.mark.parametrize("ks", [3, 4])
def test_slave_fully_covered_by_master_patch(ks, km):
    rng = np.random.default_rng(ks * 10 + km)
    # slave facet inside [0.2, 0.8]^2; master patch: perturbed grid on [-0.5, 1.5]^2
    xs = convex_polygon(ks, np.arange(ks) * 2 * np.pi / ks + 0.3, (0.3, 0.25), (0.5, 0.5))
    g = np.linspace(-0.5, 1.5, 6)
    X, Y = np.meshgrid(g, g, indexing="ij")
    P = np.column_stack([X.ravel(), Y.ravel(), 0.05 * np.ones(X.size)])
    inner = (np.abs(X.ravel() - 0.5) < 0.9) & (np.abs(Y.ravel() - 0.5) < 0.9)
    P[inner, :2] += rng.uniform(-0.08, 0.08, (inner.sum(), 2))
    quads = []
    for i in range(5):
        for j in range(5):
            a, b, c, d = i * 6 + j, (i + 1) * 6 + j, (i + 1) * 6 + j + 1, i * 6 + j + 1
            quads.append([a, d, c, b])  # clockwise from +z: faces the slave
    quads = np.array(quads)
    facets = quads if km == 4 else np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    R = rotation((0.3, 1.1, -0.7))
    t = np.array([3.0, -2.0, 7.0])
    n = facets.shape[0]
    s = segment_facets3(
        np.repeat((xs @ R.T + t)[None], n, axis=0), (P @ R.T + t)[facets], np.zeros(n), np.arange(n)
    )
    _, a = cell_area(s)
    assert np.all(a >= 0.0)
    assert abs(a.sum() - slave_area(xs)) <= 1e-12 * slave_area(xs)


@pytest.mark.parametrize("ks, km", [(3, 3), (4, 3), (3, 4)])
def test_candidates_read_from_node_arrays_equal_gathered_pairs(ks, km):
    """segment_candidates (coordinates read through the facet arrays, one plane per run of
    a slave facet) gives the arrays of segment_facets3 on the gathered coordinates, for
    candidates in runs and in random order."""
    rng = np.random.default_rng(7 * ks + km)
    g = np.linspace(0.0, 1.0, 4)
    X, Y = np.meshgrid(g, g, indexing="ij")
    xs = np.column_stack([X.ravel(), Y.ravel(), 0.02 * rng.standard_normal(X.size)])
    xm = np.column_stack([1.1 * X.ravel() - 0.05, 1.1 * Y.ravel() - 0.05,
                          0.03 + 0.02 * rng.standard_normal(X.size)])  # fmt: skip
    quads = np.array([[i * 4 + j, (i + 1) * 4 + j, (i + 1) * 4 + j + 1, i * 4 + j + 1]
                      for i in range(3) for j in range(3)])  # fmt: skip

    def facets(k, flip):
        f = quads if k == 4 else np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
        return f[:, ::-1].copy() if flip else f

    sf, mf = facets(ks, False), facets(km, True)
    cs, cm = (a.ravel() for a in np.meshgrid(np.arange(len(sf)), np.arange(len(mf)),
                                             indexing="ij"))  # fmt: skip
    for order in (np.arange(cs.size), rng.permutation(cs.size)):
        a = segment_candidates(xs, sf, xm, mf, cs[order], cm[order])
        b = segment_facets3(xs[sf[cs[order]]], xm[mf[cm[order]]], cs[order], cm[order])
        assert a.n_pairs == b.n_pairs > len(sf)
        for name in ("slave_facet", "master_facet", "n_vertices", "vertices", "kind", "a", "b",
                     "frame"):  # fmt: skip
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name))


SQ = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
TRI = np.array([[0.0, 0, 0], [1, 0, 0], [0, 1, 0]])
ON_EDGE = np.array([[0.5, 0, 0], [1, 1, 0], [0, 1, 0]])  # first vertex on a slave edge
SLIVER = np.array([[0, 0.5, 0], [1, 0.5, 0], [1, 0.5 + 1e-9, 0], [0, 0.5 + 1e-9, 0]])


def facing(x):
    """Reverse the vertex order (master facing the slave)."""
    return x[::-1].copy()


@pytest.mark.parametrize(
    "name, xs, xm, area",
    [
        ("coincident facets", SQ, facing(SQ), 1.0),
        ("coincident triangles", TRI, facing(TRI), 0.5),
        ("shared vertex only", SQ, facing(SQ + [1, 1, 0]), 0.0),
        ("shared edge only", SQ, facing(SQ + [1, 0, 0]), 0.0),
        ("collinear edges, half overlap", SQ, facing(SQ + [0.5, 0, 0]), 0.5),
        ("master vertex on slave edge", TRI, facing(ON_EDGE), 1 / 6),
        ("disjoint", SQ, facing(SQ + [2, 0, 0]), 0.0),
        ("sliver", SQ, facing(SLIVER), 1e-9),
        ("octagon", SQ, "octagon", 2 * (np.sqrt(2) - 1)),
        ("nearly parallel", SQ, facing(SQ @ rotation((0, 1e-9, 0)).T + [0.25, 0.25, 1e-9]), 0.5625),
    ],
)  # fmt: skip
def test_degenerate_cases(name, xs, xm, area):
    if isinstance(xm, str):  # the unit square turned by 45 degrees about its centre
        c = np.array([0.5, 0.5, 0.0])
        xm = facing((SQ - c) @ rotation((np.pi / 4, 0, 0)).T + c + [0, 0, 0.01])
        assert seg(xs, xm).n_vertices[0] == 8
    s = seg(xs, xm)
    _, a = cell_area(s)
    assert np.all(np.isfinite(s.vertices))
    assert np.all(a >= 0.0)
    assert abs(a.sum() - area) <= 1e-12 * slave_area(xs)


@pytest.mark.parametrize("angle", [np.pi / 2 - 1e-7, np.pi / 2, np.pi / 2 + 1e-7, 1.2])
def test_nearly_orthogonal_master(angle):
    """A master tilted towards 90 degrees projects to a thin polygon: exact area, no NaN."""
    xm = facing(SQ @ rotation((0, angle, 0)).T + [0.3, 0.25, 0.0])
    s = seg(SQ, xm)
    _, a = cell_area(s)
    assert np.all(np.isfinite(a)) and np.all(a >= 0.0)
    assert abs(a.sum() - overlap_area_green(SQ, xm)) <= 1e-12
