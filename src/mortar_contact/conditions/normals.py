"""Nodal normals of a slave surface, weighted by the covered (mortar) area of its facets.

A slave node's normal is the normalised weighted sum of the normals of its facets,

.. math::
    n_j = v_j / |v_j|,\\qquad v_j = \\sum_{e \\ni j} c_e\\, a_e,\\qquad
    c_e = A^c_e / A_e,

where :math:`A^c_e = \\sum_{\\text{pairs of } e}\\sum_i D^e_i` is the part of facet :math:`e`
that master facets cover in the segmentation (the sum of its covered moments
:math:`\\int N_i`) and :math:`A_e` its area (length in 2D). In 3D :math:`a_e` is the
facet's area vector; in 2D it is the unit segment normal divided by the segment length
(exact to second order for nodes on a circle, see ``codegen/generate_mortar_line2.py``).

A facet that no master facet covers, such as the side of a block whose top is in contact
and whose slave surface wraps the corner, so adds nothing to the normals of the facets
that touch, and the weights stay continuous while the contact spreads over a facet. A node
none of whose facets is covered takes the geometric normal (every :math:`c_e = 1`); it
carries no multiplier (:math:`D_{jj} = 0`). The coverage is that of the segmentation of
the configuration the normals are evaluated at, so the derivative of :math:`n_j` includes
the derivative of :math:`c_e` with respect to the slave and master coordinates.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp


@dataclass
class FacetCoverage:
    """Covered area of every slave facet at one configuration.

    ``covered`` (n_sf,): :math:`A^c_e`; ``d_covered()`` returns its derivative, a sparse
    (n_sf, n_dofs) matrix (built on demand: frozen normals never need it).
    """

    covered: np.ndarray
    d_covered: Callable[[], sp.csr_matrix]


#: Nodal normals (and their derivative, or None) from the coverage of a segmentation.
NormalRule = Callable[[FacetCoverage], tuple[np.ndarray, "sp.csr_matrix | None"]]


def pair_coverage_derivative(
    pair_slave: np.ndarray,
    pair_master: np.ndarray,
    d_pair: np.ndarray,
    slave_facets: np.ndarray,
    master_facets: np.ndarray,
    s_dofs: np.ndarray,
    m_dofs: np.ndarray,
    n_dofs: int,
) -> sp.csr_matrix:
    """Sparse (n_sf, n_dofs) :math:`\\partial A^c_e/\\partial u` from the derivatives
    ``d_pair`` (n_pairs, dim (ks + km)) of each pair's covered area with respect to its
    coordinates (slave facet nodes first, then master facet nodes)."""
    n_p = pair_slave.shape[0]
    cols = np.concatenate(
        [
            s_dofs[slave_facets[pair_slave]].reshape(n_p, slave_facets.shape[1] * s_dofs.shape[1]),
            m_dofs[master_facets[pair_master]].reshape(
                n_p, master_facets.shape[1] * m_dofs.shape[1]
            ),
        ],
        axis=1,
    )
    rows = np.broadcast_to(pair_slave[:, None], cols.shape)
    return sp.csr_matrix(
        (d_pair.ravel(), (rows.ravel(), cols.ravel())), shape=(slave_facets.shape[0], n_dofs)
    )


def covered_fractions(
    coverage: FacetCoverage | None, size: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """``(c, fixed)``: the covered fraction :math:`c_e = A^c_e/A_e` of every facet (1 for
    all without a coverage) and the mask of facets whose fraction is clipped to 1 (an
    overlap counted twice by a folded master; its derivative is zero there)."""
    if coverage is None:
        return np.ones(size.shape[0]), np.ones(size.shape[0], dtype=bool)
    c = coverage.covered / size
    fixed = c >= 1.0
    return np.minimum(c, 1.0), fixed


def _node_weights(c: np.ndarray, facets: np.ndarray, n_nodes: int) -> tuple[np.ndarray, np.ndarray]:
    """Weights ``(n_f, k)`` of facet e at its node i (c_e, or 1 at the nodes none of whose
    facets is covered) and the mask of nodes that took the geometric fallback."""
    total = np.zeros(n_nodes)
    for i in range(facets.shape[1]):
        np.add.at(total, facets[:, i], c)
    fallback = total <= 0.0
    w = np.where(fallback[facets], 1.0, c[:, None])
    return w, fallback


def _fraction_derivative(
    coverage: FacetCoverage, c: np.ndarray, fixed: np.ndarray, size: np.ndarray,
    d_size: sp.csr_matrix,
) -> sp.csr_matrix:  # fmt: skip
    """:math:`\\partial c_e/\\partial u = (\\partial A^c_e - c_e\\,\\partial A_e)/A_e` (zero
    where the fraction is clipped)."""
    scale = np.where(fixed, 0.0, 1.0 / size)
    dc = coverage.d_covered() - sp.diags(c) @ d_size
    return (sp.diags(scale) @ dc).tocsr()


def line2_normals(
    surface,
    x: np.ndarray,
    coverage: FacetCoverage | None = None,
    s_dofs: np.ndarray | None = None,
    n_dofs: int = 0,
) -> tuple[np.ndarray, sp.csr_matrix | None]:
    """Nodal normals of a 2D slave surface at the coordinates ``x`` (n_nodes, 2), weighted
    by ``coverage`` (None: every facet counts fully); with ``s_dofs`` also their
    derivative, a sparse (2 n_nodes, n_dofs) matrix (row 2 j + c)."""
    from mortar_contact.conditions.operators import vectorised

    stencil, _, nodes = surface.normal_stencil(x)  # the weights follow the coverage
    length = surface.facet_lengths(x)
    c, fixed = covered_fractions(coverage, length)
    w_f, fallback = _node_weights(c, surface.facets, surface.n_nodes)
    prev_f, next_f = surface.prev_facet, surface.next_facet
    # weight of the (prev, node) and (node, next) segments at each node
    w = np.stack(
        [
            np.where(prev_f >= 0, w_f[np.maximum(prev_f, 0), 1], 0.0),
            np.where(next_f >= 0, w_f[np.maximum(next_f, 0), 0], 0.0),
        ],
        axis=1,
    )
    n_s = x.shape[0]
    if vectorised(n_s):
        from mortar_contact.conditions._generated import mortar_line2_ref as ref

        n, dn, dnw = ref.line2_nodal_normal(stencil, w)
    else:
        from mortar_contact.conditions._generated import mortar_line2 as gen

        n = np.empty((n_s, 2))
        dn = np.empty((n_s, 2, 6))
        dnw = np.empty((n_s, 2, 2))
        gen.line2_nodal_normal(np.ascontiguousarray(stencil), np.ascontiguousarray(w), n, dn,
                               dnw)  # fmt: skip
    if s_dofs is None:
        return n, None
    valid = nodes >= 0
    cols = s_dofs[np.where(valid, nodes, 0)].reshape(n_s, 6)  # (prev, node, next) x comp
    mask = np.broadcast_to(np.repeat(valid, 2, axis=1)[:, None, :], dn.shape)
    rows = np.broadcast_to(2 * np.arange(n_s)[:, None, None] + np.arange(2)[None, :, None],
                           dn.shape)  # fmt: skip
    cc = np.broadcast_to(cols[:, None, :], dn.shape)
    dn_x = sp.csr_matrix((dn[mask], (rows[mask], cc[mask])), shape=(2 * n_s, n_dofs))
    if coverage is None:
        return n, dn_x
    # d n_j / d w_k  times  d w_k / d u, with w_k = c_e of the segment on side k
    t = x[surface.facets[:, 1]] - x[surface.facets[:, 0]]
    u = t / length[:, None]
    f_cols = np.concatenate([s_dofs[surface.facets[:, 0]], s_dofs[surface.facets[:, 1]]], axis=1)
    f_rows = np.repeat(np.arange(surface.n_facets)[:, None], 4, axis=1)
    d_len = sp.csr_matrix(
        (np.concatenate([-u, u], axis=1).ravel(), (f_rows.ravel(), f_cols.ravel())),
        shape=(surface.n_facets, n_dofs),
    )
    dc = _fraction_derivative(coverage, c, fixed, length, d_len)
    side = np.stack([prev_f, next_f], axis=1)  # (n_s, 2) facet of each weight
    use = (side >= 0) & ~fallback[:, None]
    r = np.broadcast_to(2 * np.arange(n_s)[:, None, None] + np.arange(2)[None, :, None],
                        dnw.shape)  # fmt: skip
    k = np.broadcast_to(side[:, None, :], dnw.shape)
    m = np.broadcast_to(use[:, None, :], dnw.shape)
    W = sp.csr_matrix((dnw[m], (r[m], k[m])), shape=(2 * n_s, surface.n_facets))
    return n, (dn_x + W @ dc).tocsr()


def facet3_normals(
    facets: np.ndarray,
    x: np.ndarray,
    coverage: FacetCoverage | None = None,
    s_dofs: np.ndarray | None = None,
    n_dofs: int = 0,
) -> tuple[np.ndarray, sp.csr_matrix | None]:
    """Nodal normals of a tri3 / quad4 slave surface (``facets`` into the rows of ``x``),
    :math:`v_j = \\sum_e c_e a_e`, and with ``s_dofs`` their derivative
    :math:`\\delta n_j = (I - n_j n_j^T)\\,\\delta v_j / |v_j|` as a sparse
    (3 n_nodes, n_dofs) matrix (row 3 j + c)."""
    from mortar_contact.conditions._generated import mortar_facet3 as gen

    n_f, k = facets.shape
    if s_dofs is None:  # no derivative: the area vectors need no compiled kernel
        from mortar_contact.surface3d import facet_area_vectors

        a = facet_area_vectors(x, facets)
    else:
        a = np.empty((n_f, 3))
        da = np.empty((n_f, 3, 3 * k))
        kernel = getattr(gen, "area_vector_tri3" if k == 3 else "area_vector_quad4")
        kernel(np.ascontiguousarray(x[facets].reshape(n_f, -1)), a, da)
    area = np.linalg.norm(a, axis=1)
    c, fixed = covered_fractions(coverage, area)
    w, fallback = _node_weights(c, facets, x.shape[0])
    n_nodes = x.shape[0]
    v = np.zeros((n_nodes, 3))
    for i in range(k):
        np.add.at(v, facets[:, i], w[:, i, None] * a)
    nv = np.linalg.norm(v, axis=1)
    n = v / nv[:, None]
    if s_dofs is None:
        return n, None
    col = s_dofs[facets].reshape(n_f, 3 * k)  # coordinate 3 node + comp
    rows, cols, vals = [], [], []
    for i in range(k):
        j = facets[:, i]
        rows.append(np.broadcast_to((3 * j)[:, None, None] + np.arange(3)[None, :, None], da.shape))
        cols.append(np.broadcast_to(col[:, None, :], da.shape))
        vals.append(w[:, i, None, None] * da)
    dv = sp.csr_matrix(
        (
            np.concatenate([q.ravel() for q in vals]),
            (np.concatenate([q.ravel() for q in rows]), np.concatenate([q.ravel() for q in cols])),
        ),
        shape=(3 * n_nodes, n_dofs),
    )
    if coverage is not None:
        # a_e dc_e at the nodes that weight their facets by coverage
        unit = a / area[:, None]
        d_area = sp.csr_matrix(
            (
                np.einsum("fc,fck->fk", unit, da).ravel(),
                (np.repeat(np.arange(n_f), 3 * k), col.ravel()),
            ),
            shape=(n_f, n_dofs),
        )
        dc = _fraction_derivative(coverage, c, fixed, area, d_area)
        use = ~fallback[facets]  # (n_f, k)
        r = 3 * facets[:, :, None] + np.arange(3)[None, None, :]  # (n_f, k, 3)
        e = np.broadcast_to(np.arange(n_f)[:, None, None], r.shape)
        val = np.broadcast_to(a[:, None, :], r.shape)
        m = np.broadcast_to(use[:, :, None], r.shape)
        A = sp.csr_matrix((val[m], (r[m], e[m])), shape=(3 * n_nodes, n_f))
        dv = dv + A @ dc
    P = (np.eye(3)[None] - n[:, :, None] * n[:, None, :]) / nv[:, None, None]
    r = (3 * np.arange(n_nodes)[:, None, None] + np.arange(3)[None, :, None]) * np.ones((1, 1, 3))
    cc = (3 * np.arange(n_nodes)[:, None, None] + np.arange(3)[None, None, :]) * np.ones((1, 3, 1))
    Pm = sp.csr_matrix(
        (P.ravel(), (r.ravel().astype(np.int64), cc.ravel().astype(np.int64))),
        shape=(3 * n_nodes, 3 * n_nodes),
    )
    return n, (Pm @ dv).tocsr()


def symmetry_plane_nodes(surface, s_dofs: np.ndarray, dof_to_free: np.ndarray,
                         dims: tuple[int, ...] = (2,)) -> np.ndarray:  # fmt: skip
    """(n_nodes,) the coordinate axis of the symmetry plane each slave node lies on, or -1:
    a node on the boundary of the slave surface (the end of a 2D chain, a 3D edge that one
    facet uses) whose displacement is prescribed along exactly one axis, the others free,
    while its neighbour along the surface moves freely along that axis (a roller on a
    symmetry line or plane of a half or quarter model, not a constraint of the whole
    surface). Only for the
    surfaces of the dimensions ``dims``: by default 2D; in 3D the turned normals of such
    nodes make the frictional sets cycle in the ironing3d half model (its first steps no
    longer converge), which is not yet understood, so 3D keeps the one-sided normals."""
    n = surface.n_nodes
    facets = surface.facets
    dim = s_dofs.shape[1]
    if dim not in dims:
        return np.full(n, -1)
    if facets.shape[1] == 2:
        edge = np.zeros(n, dtype=bool)
        edge[surface.prev_node < 0] = True
        edge[surface.next_node < 0] = True
    else:
        e = np.sort(np.stack([facets, np.roll(facets, -1, axis=1)], axis=2).reshape(-1, 2), axis=1)
        key = e[:, 0] * np.int64(n) + e[:, 1]
        uniq, count = np.unique(key, return_counts=True)
        once = uniq[count == 1]
        edge = np.zeros(n, dtype=bool)
        edge[once // n] = True
        edge[once % n] = True
    fixed = dof_to_free[s_dofs] < 0  # (n, dim)
    one = edge & (fixed.sum(axis=1) == 1)
    axis = np.argmax(fixed, axis=1)
    if facets.shape[1] == 2:
        # a plane of symmetry, not a constraint of the whole surface: the chain neighbour
        # moves freely along that axis
        nb = np.where(surface.next_node >= 0, surface.next_node, surface.prev_node)
        free_nb = ~fixed[np.maximum(nb, 0), axis] & (nb >= 0)
        one &= free_nb
    return np.where(one, axis, -1)


def in_symmetry_planes(n: np.ndarray, dn: sp.csr_matrix | None, axis: np.ndarray):
    """The nodal normals of the nodes on a symmetry plane (``axis[j]`` >= 0, from
    :func:`symmetry_plane_nodes`) turned into the plane, :math:`n' = P n/|P n|` with
    :math:`P = I - e e^T`: the normal of the node with its mirror image's facets (their
    out-of-plane components cancel). Derivative rows :math:`J\\,\\delta n_j` with
    :math:`J = (I - n'n'^T) P / |P n|` (rows dim j + c)."""
    on = np.flatnonzero(axis >= 0)
    if on.size == 0:
        return n, dn
    dim = n.shape[1]
    P = np.repeat(np.eye(dim)[None], on.size, axis=0)
    P[np.arange(on.size), axis[on], axis[on]] = 0.0
    pn = np.einsum("jab,jb->ja", P, n[on])
    size = np.linalg.norm(pn, axis=1)
    ok = size > 0.5 * np.linalg.norm(n[on], axis=1)  # (a normal along the axis stays)
    on, P, pn, size = on[ok], P[ok], pn[ok], size[ok]
    out = n.copy()
    out[on] = pn / size[:, None]
    if dn is None or on.size == 0:
        return out, dn
    J = (np.eye(dim)[None] - out[on][:, :, None] * out[on][:, None, :]) @ P / size[:, None, None]
    n_rows = dn.shape[0]
    T = sp.identity(n_rows, format="lil")
    for q, j in enumerate(on):
        rows = dim * j + np.arange(dim)
        T[np.ix_(rows, rows)] = J[q]
    return out, (T.tocsr() @ dn).tocsr()
