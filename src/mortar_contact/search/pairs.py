"""Broad and narrow phase of the contact search (2D segments, 3D tri3/quad4 facets).

Broad phase: axis-aligned bounding boxes of the segments, inflated by the search radius,
with ``scipy.spatial.cKDTree`` trees over the box centres of each size class, queried tree
against tree (cost O(n log n)).
Narrow phase: the slave and master outward normals must oppose each other
(:math:`n_s\\cdot n_m < \\cos\\theta_{max}`, default :math:`\\theta_{max}=90^\\circ`) and the
master segment must lie within the search radius of the slave segment along the slave
normal (penetrations up to the radius are kept).
"""

from __future__ import annotations

import numba
import numpy as np
from scipy.spatial import cKDTree


def _boxes(x: np.ndarray, facets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    pts = x[facets]  # (n_f, 2, 2)
    return pts.min(axis=1), pts.max(axis=1)


def _normals(x: np.ndarray, facets: np.ndarray) -> np.ndarray:
    """Unit outward facet normals (2D segments; 3D tri3 / quad4 at the facet centre)."""
    if x.shape[1] == 3:
        from mortar_contact.surface3d import facet_area_vectors

        n = facet_area_vectors(x, facets)
    else:
        t = x[facets[:, 1]] - x[facets[:, 0]]
        n = np.stack([t[:, 1], -t[:, 0]], axis=1)
    return n / np.linalg.norm(n, axis=1)[:, None]


def _size_classes(half: np.ndarray) -> list[np.ndarray]:
    """Indices of the boxes in each size class: half-diagonals a factor 2 apart."""
    cls = np.floor(np.log2(np.maximum(half, 1e-300) / max(half.max(), 1e-300)))
    cls = np.maximum(cls, -20.0)
    return [np.flatnonzero(cls == k) for k in np.unique(cls)]


def _near_centres(c_s, half_s, c_m, half_m) -> tuple[np.ndarray, np.ndarray]:
    """Pairs whose box centres are within the sum of their half-diagonals (a necessary
    condition for overlapping boxes), possibly with more. The slave and the master boxes
    are grouped by size, in classes a factor 2 apart, with one ``cKDTree`` per class;
    every (slave class, master class) is one tree-tree query
    (``sparse_distance_matrix``) at the two classes' largest sizes: on a graded surface
    one large facet would otherwise widen every query."""
    if c_m.shape[0] == 0 or c_s.shape[0] == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    masters = [(mm, cKDTree(c_m[mm]), half_m[mm].max()) for mm in _size_classes(half_m)]
    out_s, out_m = [], []
    for ms in _size_classes(half_s):
        tree_s = cKDTree(c_s[ms])
        reach_s = half_s[ms].max()
        for mm, tree_m, reach_m in masters:
            hit = tree_s.sparse_distance_matrix(tree_m, reach_s + reach_m, output_type="ndarray")
            out_s.append(ms[hit["i"]])
            out_m.append(mm[hit["j"]])
    return np.concatenate(out_s).astype(np.int64), np.concatenate(out_m).astype(np.int64)


def find_pairs(
    xs: np.ndarray,
    slave_facets: np.ndarray,
    xm: np.ndarray,
    master_facets: np.ndarray,
    radius: float | np.ndarray,
    cos_max: float = 0.0,
    margin: float | np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    r"""Candidate pairs ``(slave_facet, master_facet)`` within ``radius``, sorted by
    slave facet, then master facet.

    ``xs``, ``xm`` are the (n, dim) current coordinates of the slave and master surface
    nodes; the facet arrays index into them. ``radius`` (one number or one per slave
    facet) is the reach along the slave normal, ``margin`` the reach along the slave
    surface. With a margin the slave box is inflated by the box of a cylinder with axis
    :math:`n_s`, half-height r and radius m (without one, by r along every axis):
    :math:`r\,|n_{s,i}| + m\sqrt{1 - n_{s,i}^2}` along axis i.
    """
    n_sf = slave_facets.shape[0]
    radius = np.broadcast_to(np.asarray(radius, dtype=float), (n_sf,))
    lo_s, hi_s = _boxes(xs, slave_facets)
    lo_m, hi_m = _boxes(xm, master_facets)
    ns = _normals(xs, slave_facets)
    nm = _normals(xm, master_facets)
    if margin is None:
        grow = np.repeat(radius[:, None], xs.shape[1], axis=1)
    else:
        m = np.broadcast_to(np.asarray(margin, dtype=float), (n_sf,))
        grow = radius[:, None] * np.abs(ns) + m[:, None] * np.sqrt(np.clip(1.0 - ns**2, 0, 1))
    lo_s, hi_s = lo_s - grow, hi_s + grow
    c_s = 0.5 * (lo_s + hi_s)
    c_m = 0.5 * (lo_m + hi_m)
    half_s = 0.5 * np.linalg.norm(hi_s - lo_s, axis=1)
    half_m = 0.5 * np.linalg.norm(hi_m - lo_m, axis=1)
    cs, cm = _near_centres(c_s, half_s, c_m, half_m)
    keep = np.empty(cs.shape[0], dtype=np.bool_)
    _narrow(
        cs, cm, lo_s, hi_s, lo_m, hi_m, ns, nm, np.ascontiguousarray(xm, dtype=float),
        np.ascontiguousarray(master_facets, dtype=np.int64),
        np.ascontiguousarray(radius, dtype=float), float(cos_max), keep,
    )  # fmt: skip
    cs, cm = cs[keep], cm[keep]
    order = np.lexsort((cm, cs))
    return cs[order], cm[order]


@numba.njit(cache=True)
def _narrow(cs, cm, lo_s, hi_s, lo_m, hi_m, ns, nm, xm, mf, radius, cos_max, keep):
    r"""Narrow phase of the raw pairs ``(cs[p], cm[p])`` into ``keep``: the inflated slave
    box overlaps the master box, the normals oppose (:math:`n_s\cdot n_m <` ``cos_max``),
    and the signed distances :math:`h_k = (y_k - c_s)\cdot n_s` of the master nodes from
    the slave box centre span an interval that meets [-r, r]."""
    dim = lo_s.shape[1]
    for p in range(cs.shape[0]):
        s = cs[p]
        m = cm[p]
        ok = True
        for i in range(dim):
            if lo_s[s, i] > hi_m[m, i] or lo_m[m, i] > hi_s[s, i]:
                ok = False
        if ok:
            d = 0.0
            for i in range(dim):
                d += ns[s, i] * nm[m, i]
            ok = d < cos_max
        if ok:
            h_lo = np.inf
            h_hi = -np.inf
            for k in range(mf.shape[1]):
                h = 0.0
                for i in range(dim):
                    h += (xm[mf[m, k], i] - 0.5 * (lo_s[s, i] + hi_s[s, i])) * ns[s, i]
                h_lo = min(h_lo, h)
                h_hi = max(h_hi, h)
            ok = h_lo <= radius[s] and h_hi >= -radius[s]
        keep[p] = ok


def _simplices(x: np.ndarray, facets: np.ndarray) -> np.ndarray:
    """(n, dim, dim) vertex coordinates of the master surface as segments (2D) or
    triangles (3D; a quad4 facet is split along its diagonal 1-3)."""
    if facets.shape[1] == 4:
        facets = np.concatenate([facets[:, [0, 1, 2]], facets[:, [0, 2, 3]]], axis=0)
    return x[facets]


def penetrating_unpaired(
    xs: np.ndarray,
    nodes: np.ndarray,
    xm: np.ndarray,
    master_facets: np.ndarray,
    tol: float,
) -> np.ndarray:
    """Slave nodes (among ``nodes``) that lie behind the master surface by more than ``tol``.

    A node penetrates when its orthogonal projection falls inside a master segment (2D) or
    triangle (3D) and its signed distance along that simplex's outward normal is below
    ``-tol`` (and above minus twice its size). Used to detect slave nodes that ended up
    penetrating without a contact pair.
    """
    if nodes.size == 0:
        return nodes
    v = _simplices(xm, master_facets)  # (n, dim, dim)
    dim = xm.shape[1]
    c = v.mean(axis=1)
    size = np.linalg.norm(v - c[:, None, :], axis=2).max(axis=1)
    n = _normals(v.reshape(-1, dim), np.arange(v.shape[0] * dim).reshape(-1, dim))
    tree = cKDTree(c)
    p = xs[nodes]
    hits = tree.query_ball_point(p, 2.0 * size.max())
    bad = np.zeros(nodes.shape[0], dtype=bool)
    for k, h in enumerate(hits):
        if not h:
            continue
        h = np.asarray(h)
        r = p[k] - v[h, 0]
        d = np.einsum("ij,ij->i", r, n[h])
        q = r - d[:, None] * n[h]  # projection, relative to vertex 0
        e = v[h, 1:] - v[h, 0][:, None, :]  # (n, dim-1, dim) edge vectors
        gram = np.einsum("nac,nbc->nab", e, e)
        bary = np.linalg.solve(gram, np.einsum("nac,nc->na", e, q)[..., None])[..., 0]
        inside = np.all(bary >= 0.0, axis=1) & (bary.sum(axis=1) <= 1.0)
        if np.any(inside & (d < -tol) & (d > -2.0 * size[h])):
            bad[k] = True
    return nodes[bad]
