"""Contact search: the tree-based broad phase finds exactly the pairs of a brute-force scan."""

import numpy as np
import pytest

from mortar_contact.search import find_pairs, penetrating_unpaired


def chain(x, y):
    pts = np.stack([x, y], axis=1)
    facets = np.stack([np.arange(len(x) - 1), np.arange(1, len(x))], axis=1)
    return pts, facets


def brute_force(xs, sf, xm, mf, radius, margin=None):
    """Same criteria as find_pairs, checked for every slave/master segment pair."""
    radius = np.broadcast_to(radius, (sf.shape[0],))
    out = set()
    for i, (a, b) in enumerate(sf):
        ts = xs[b] - xs[a]
        ns = np.array([ts[1], -ts[0]]) / np.linalg.norm(ts)
        lo_s, hi_s = np.minimum(xs[a], xs[b]), np.maximum(xs[a], xs[b])
        mid = 0.5 * (lo_s + hi_s)
        r = radius[i]
        # reach r along the normal and the margin along the segment (or r everywhere)
        grow = r if margin is None else r * np.abs(ns) + margin * np.abs(ns[::-1])
        for k, (c, d) in enumerate(mf):
            tm = xm[d] - xm[c]
            nm = np.array([tm[1], -tm[0]]) / np.linalg.norm(tm)
            lo_m, hi_m = np.minimum(xm[c], xm[d]), np.maximum(xm[c], xm[d])
            if np.any(lo_s - grow > hi_m) or np.any(lo_m > hi_s + grow) or ns @ nm >= 0:
                continue
            h = [(xm[c] - mid) @ ns, (xm[d] - mid) @ ns]
            if min(h) <= r and max(h) >= -r:
                out.add((i, k))
    return out


# seeds 6 and 11 have pairs whose inflated boxes meet only near a corner
@pytest.mark.parametrize("seed", [0, 6, 11])
def test_tree_search_equals_brute_force(seed):
    rng = np.random.default_rng(seed)
    # slave: wavy chain facing down; master: rough chain facing up
    xs_, ys_ = np.sort(rng.uniform(0, 10, 40)), 0.3 * np.sin(np.linspace(0, 6, 40))
    xs, sf = chain(xs_, ys_ + 0.5)
    xm, mf = chain(np.sort(rng.uniform(-1, 11, 25))[::-1], 0.2 * rng.standard_normal(25))
    radius = rng.uniform(0.1, 1.0, sf.shape[0])  # one radius per slave segment
    cs, cm = find_pairs(xs, sf, xm, mf, radius)
    got = set(zip(cs.tolist(), cm.tolist(), strict=True))
    assert got == brute_force(xs, sf, xm, mf, radius)
    assert len(got) > 0
    # a smaller reach along the surface than across it: a subset, still exact
    cs, cm = find_pairs(xs, sf, xm, mf, radius, margin=0.05)
    thin = set(zip(cs.tolist(), cm.tolist(), strict=True))
    assert thin == brute_force(xs, sf, xm, mf, radius, margin=0.05)
    assert 0 < len(thin) < len(got)


def test_graded_master_sizes_equal_brute_force():
    """Master segments from 0.02 to 2 long (several size classes of the broad phase)."""
    rng = np.random.default_rng(3)
    lengths = 0.02 * 1.25 ** np.arange(21)  # graded, 0.02 .. 1.7
    xm_ = np.concatenate([[0.0], np.cumsum(lengths)])[::-1]
    xm, mf = chain(xm_, 0.02 * rng.standard_normal(xm_.size))
    xs_ = np.sort(np.concatenate([[0.0], rng.uniform(0.0, xm_.max(), 59)]))
    xs, sf = chain(xs_, np.full(60, 0.1))
    radius = rng.uniform(0.1, 0.3, sf.shape[0])
    cs, cm = find_pairs(xs, sf, xm, mf, radius, margin=0.02)
    got = set(zip(cs.tolist(), cm.tolist(), strict=True))
    assert got == brute_force(xs, sf, xm, mf, radius, margin=0.02)
    paired = np.array(sorted({k for _, k in got}))
    seg = np.abs(xm[mf[paired, 1], 0] - xm[mf[paired, 0], 0])
    assert seg.min() < 0.05 and seg.max() > 0.5  # pairs in the small and the large classes


def test_radius_and_orientation_decide():
    # the outward normal of a chain is (t_y, -t_x): x increasing faces down
    xs, sf = chain(np.array([0.0, 1.0, 2.0]), np.full(3, 0.3))  # slave above, normal -y
    xm, mf = chain(np.array([2.0, 1.0, 0.0]), np.zeros(3))  # master below, normal +y
    cs, _ = find_pairs(xs, sf, xm, mf, np.array([0.2, 0.5]))
    assert set(cs.tolist()) == {1}  # gap 0.3: only the segment with radius 0.5 pairs
    xm_flipped, mf_flipped = chain(np.array([0.0, 1.0, 2.0]), np.zeros(3))  # normal -y too
    cs, _ = find_pairs(xs, sf, xm_flipped, mf_flipped, 1.0)
    assert cs.size == 0  # same orientation: no pair


def test_penetrating_unpaired_node():
    xm, mf = chain(np.array([2.0, 1.0, 0.0]), np.zeros(3))  # master top, normal +y
    xs = np.array([[0.5, -0.01], [1.5, 0.02], [3.0, -0.01]])
    bad = penetrating_unpaired(xs, np.arange(3), xm, mf, tol=1e-6)
    # node 0 is behind the master; node 1 is above it; node 2 is beyond its end
    assert bad.tolist() == [0]
