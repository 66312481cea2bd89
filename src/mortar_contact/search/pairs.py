"""Broad and narrow phase of the contact search (2D segments, 3D tri3/quad4 facets).

Broad phase: axis-aligned bounding boxes of the segments, inflated by the search radius,
with a ``scipy.spatial.cKDTree`` over the master segment centres (cost O(n log n)).
Narrow phase: the slave and master outward normals must oppose each other
(:math:`n_s\\cdot n_m < \\cos\\theta_{max}`, default :math:`\\theta_{max}=90^\\circ`) and the
master segment must lie within the search radius of the slave segment along the slave
normal (penetrations up to the radius are kept).
"""

from __future__ import annotations

import itertools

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


def _near_centres(c_s, half_s, c_m, half_m) -> tuple[np.ndarray, np.ndarray]:
    """Pairs whose box centres are within the sum of their half-diagonals (a necessary
    condition for overlapping boxes). The master boxes are grouped by size, in classes a
    factor 2 apart, each with its own ``cKDTree`` queried at the class's largest size: on
    a graded surface one large facet would otherwise widen every query."""
    if c_m.shape[0] == 0 or c_s.shape[0] == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    cls = np.floor(np.log2(np.maximum(half_m, 1e-300) / max(half_m.max(), 1e-300)))
    cls = np.maximum(cls, -20.0)
    out_s, out_m = [], []
    for k in np.unique(cls):
        members = np.flatnonzero(cls == k)
        hits = cKDTree(c_m[members]).query_ball_point(c_s, half_s + half_m[members].max())
        counts = np.fromiter((len(h) for h in hits), dtype=np.int64, count=len(hits))
        out_s.append(np.repeat(np.arange(len(hits)), counts))
        flat = np.fromiter(itertools.chain.from_iterable(hits), dtype=np.int64,
                           count=int(counts.sum()))  # fmt: skip
        out_m.append(members[flat])
    return np.concatenate(out_s), np.concatenate(out_m)


def find_pairs(
    xs: np.ndarray,
    slave_facets: np.ndarray,
    xm: np.ndarray,
    master_facets: np.ndarray,
    radius: float | np.ndarray,
    cos_max: float = 0.0,
    margin: float | np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    r"""Candidate pairs ``(slave_facet, master_facet)`` within ``radius``.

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
    # the inflated slave box must overlap the master box
    ok = np.all(lo_s[cs] <= hi_m[cm], axis=1) & np.all(lo_m[cm] <= hi_s[cs], axis=1)
    cs, cm = cs[ok], cm[ok]
    ok = np.einsum("ij,ij->i", ns[cs], nm[cm]) < cos_max
    cs, cm = cs[ok], cm[ok]
    # signed distance of the master nodes along the slave normal
    mid = 0.5 * (lo_s[cs] + hi_s[cs])
    h = np.einsum("ikj,ij->ik", xm[master_facets[cm]] - mid[:, None, :], ns[cs])
    r = radius[cs]
    ok = (h.min(axis=1) <= r) & (h.max(axis=1) >= -r)
    return cs[ok], cm[ok]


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
