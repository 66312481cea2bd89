"""A smooth master surface for 3D mortar contact: quadratic patches over the facets.

Each master facet becomes the quadratic patch of its nodes and of one point per edge,
the six-node triangle over a tri3 facet and the eight-node serendipity quadrilateral over
a quad4 facet, in the master coordinates :math:`\\xi_m` of the facet,

.. math::
    \\hat x(\\xi_m) = \\sum_a \\hat N^{(2)}_a(\\xi_m)\\,x_a
        + \\sum_{e = (a, b)} \\hat N^{(2)}_e(\\xi_m)\\,x_e,\\qquad
    x_e = \\tfrac12 (x_a + x_b) + \\tfrac18\\big(\\partial_E x|_a - \\partial_E x|_b\\big),

where :math:`x_e` is the midpoint of the parabola along the edge :math:`E = X_b - X_a`
with the end derivatives :math:`\\partial_E x` of the nodes. A node's derivative along a
direction comes from the least-squares quadratic through its neighbours (the nodes of
its facets; on the boundary of the master, where they are fewer than :data:`RING`, the
nodes of their facets too) in coordinates :math:`(u, v)` of the reference tangent plane,
:math:`x_k - x_a \\approx \\beta_u u + \\beta_v v + \\tfrac12\\beta_{uu} u^2 + \\beta_{uv} uv
+ \\tfrac12\\beta_{vv} v^2`, so :math:`\\partial_E x|_a = (E\\cdot t_u)\\,\\beta_u +
(E\\cdot t_v)\\,\\beta_v`: exact for every quadratic field of the reference tangent plane
(with fewer than five neighbours, or a singular fit, the linear least squares; with fewer
than two, the chord). Facets that turn by more than :data:`CORNER_ANGLE` from a node's
normal are left out of its fit, and a node with none left takes the chords: an edge of the
master surface stays an edge.

The weights depend on the reference geometry only: the patch is a fixed linear
combination of the current coordinates of a stencil of master nodes, it reproduces every
affine (and, away from the boundary of the master, every quadratic) field of the
reference exactly, and neighbouring patches share their edge curves (the surface is
continuous). As in 2D (:mod:`mortar_contact.conditions.smoothing`) the gap is measured on
the patches while the contact forces act through the facets.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mortar_contact.conditions.smoothing import CORNER_ANGLE

#: A node with fewer neighbours than this (on the boundary of the master) fits its
#: derivatives over its neighbours' facets too.
RING = 6

#: Monomials of the patch per master facet type: tri3 (1, xi, eta, xi^2, xi eta, eta^2),
#: quad4 that and (xi^2 eta, xi eta^2), the serendipity span.
N_POWERS = {3: 6, 4: 8}


def _monomials(k: int, xi: np.ndarray, eta: np.ndarray) -> np.ndarray:
    p = [np.ones_like(xi), xi, eta, xi**2, xi * eta, eta**2]
    if k == 4:
        p += [xi**2 * eta, xi * eta**2]
    return np.stack(p, axis=-1)


def _patch_shape(k: int, xi: np.ndarray, eta: np.ndarray) -> np.ndarray:
    """Shape functions of the quadratic patch (corners, then the edges (0 1), (1 2),
    (2 0) / (0 1), (1 2), (2 3), (3 0)) at (xi, eta): (..., 2 k)."""
    if k == 3:
        lam = [1 - xi - eta, xi, eta]
        corners = [la * (2 * la - 1) for la in lam]
        edges = [4 * lam[a] * lam[(a + 1) % 3] for a in range(3)]
        return np.stack(corners + edges, axis=-1)
    cx = np.array([-1.0, 1.0, 1.0, -1.0])
    cy = np.array([-1.0, -1.0, 1.0, 1.0])
    corners = [
        (1 + xi * cx[a]) * (1 + eta * cy[a]) * (xi * cx[a] + eta * cy[a] - 1) / 4 for a in range(4)
    ]
    edges = [
        (1 - xi**2) * (1 - eta) / 2,
        (1 + xi) * (1 - eta**2) / 2,
        (1 - xi**2) * (1 + eta) / 2,
        (1 - xi) * (1 - eta**2) / 2,
    ]
    return np.stack(corners + edges, axis=-1)


def _shape_coefficients(k: int) -> np.ndarray:
    """(2 k, n_powers): the patch shape functions in the monomials of :func:`_monomials`
    (from their values at the patch's nodes, where the monomials are unisolvent)."""
    if k == 3:
        pts = np.array([[0, 0], [1, 0], [0, 1], [0.5, 0], [0.5, 0.5], [0, 0.5]])
    else:
        pts = np.array([[-1, -1], [1, -1], [1, 1], [-1, 1], [0, -1], [1, 0], [0, 1], [-1, 0]])
    pts = pts.astype(float)
    V = _monomials(k, pts[:, 0], pts[:, 1])
    S = _patch_shape(k, pts[:, 0], pts[:, 1])
    return np.linalg.solve(V, S).T


_SHAPE_COEFF = {k: _shape_coefficients(k) for k in N_POWERS}


@dataclass
class MasterSurface:
    """The smoothed 3D master: per master facet its ``stencil`` (n_mf, width) of master
    nodes (padding repeats the facet's first node, with zero weight) and ``coeff``
    (n_mf, width, n_powers): the patch is :math:`\\hat x(\\xi_m) = \\sum_k \\sum_p c_{kp}
    P_p(\\xi_m)\\,x_k` with the monomials P of :data:`N_POWERS`."""

    stencil: np.ndarray
    coeff: np.ndarray

    def points(self, xm: np.ndarray, xi: np.ndarray, eta: np.ndarray) -> np.ndarray:
        """Patch points of every facet at the master coordinates (xi, eta) (n_pts,):
        (n_mf, n_pts, 3)."""
        k = 3 if self.coeff.shape[2] == N_POWERS[3] else 4
        P = _monomials(k, np.asarray(xi, dtype=float), np.asarray(eta, dtype=float))
        w = np.einsum("ekp,tp->etk", self.coeff, P)
        return np.einsum("etk,ekc->etc", w, xm[self.stencil])

    def moments(self, R: np.ndarray, dR: np.ndarray | None, pair_master: np.ndarray):
        """:math:`Q_{ik} = \\sum_p c_{kp} R_{ip}` of the pairs and their derivatives from
        the power moments ``R`` (n_p, ks, n_powers) and ``dR`` (n_p, ks, n_powers, nc)."""
        c = self.coeff[pair_master]
        Q = np.einsum("nkp,nip->nik", c, R)
        return Q, None if dR is None else np.einsum("nkp,nipc->nikc", c, dR)


def _node_fits(X: np.ndarray, facets: np.ndarray, corner_angle: float):
    """Per node: (tangent basis (2, 3), neighbour ids, gradient weights G (2, n_nb) with
    :math:`\\partial_{t} x|_a = \\sum_k G_{tk} (x_k - x_a)`), or None (chords)."""
    from mortar_contact.surface3d import facet_area_vectors

    n = X.shape[0]
    area = facet_area_vectors(X, facets)
    unit = area / np.linalg.norm(area, axis=1)[:, None]
    node_facets: list[list[int]] = [[] for _ in range(n)]
    for f, nodes in enumerate(facets):
        for a in nodes:
            node_facets[a].append(f)
    cos_max = np.cos(corner_angle)
    fits = []
    for a in range(n):
        fs = np.array(node_facets[a], dtype=np.int64)
        if fs.size == 0:
            fits.append(None)
            continue
        nrm = area[fs].sum(axis=0)
        nrm /= np.linalg.norm(nrm)
        fs = fs[unit[fs] @ nrm > cos_max]
        nb = np.setdiff1d(np.unique(facets[fs]), [a])
        if 0 < nb.size < RING:
            # a node on the boundary of the master (a symmetry plane, an edge): its
            # neighbours' facets too, so that the quadratic fit has points on both sides
            # of the node along the boundary and inwards
            fs2 = np.unique(np.concatenate([node_facets[k] for k in nb]))
            fs2 = fs2[unit[fs2] @ nrm > cos_max]
            nb = np.setdiff1d(np.unique(facets[fs2]), [a])
        if nb.size < 2:
            fits.append(None)
            continue
        t1 = np.cross(nrm, [1.0, 0.0, 0.0] if abs(nrm[0]) < 0.9 else [0.0, 1.0, 0.0])
        t1 /= np.linalg.norm(t1)
        t2 = np.cross(nrm, t1)
        T = np.stack([t1, t2])
        uv = (X[nb] - X[a]) @ T.T
        u, v = uv[:, 0], uv[:, 1]
        G = None
        if nb.size >= 5:
            A = np.stack([u, v, u * u / 2, u * v, v * v / 2], axis=1)
            if np.linalg.cond(A) < 1e8:
                G = np.linalg.pinv(A)[:2]
        if G is None:
            A = uv
            if np.linalg.cond(A) > 1e8:
                fits.append(None)
                continue
            G = np.linalg.pinv(A)
        fits.append((T, nb, G))
    return fits


def quadratic_master_surface(
    X: np.ndarray, master_facets: np.ndarray, corner_angle: float = CORNER_ANGLE
) -> MasterSurface:
    """The smoothed master of the tri3 or quad4 facets ``master_facets`` (n_mf, k) over
    the nodes at the reference coordinates ``X`` (n_master, 3)."""
    X = np.asarray(X, dtype=float)
    mf = np.asarray(master_facets, dtype=np.int64)
    k = mf.shape[1]
    fits = _node_fits(X, mf, corner_angle)
    S = _SHAPE_COEFF[k]  # (2 k, n_powers)
    rows = []
    for nodes in mf:
        # weights of the patch's control points (corners, edge points) on master nodes
        ctrl: list[dict[int, float]] = [{int(a): 1.0} for a in nodes]
        for e in range(k):
            a, b = int(nodes[e]), int(nodes[(e + 1) % k])
            w: dict[int, float] = {a: 0.5, b: 0.5}
            E = X[b] - X[a]
            for node, sign in ((a, 1.0), (b, -1.0)):
                fit = fits[node]
                if fit is None:  # the chord: d_E x = x_b - x_a at both ends, no term
                    d = {b: 1.0, a: -1.0}
                else:
                    T, nb, G = fit
                    g = (T @ E) @ G  # (n_nb,) weights on x_k - x_node
                    d = {int(kk): float(gk) for kk, gk in zip(nb, g, strict=True)}
                    d[node] = d.get(node, 0.0) - float(g.sum())
                for kk, val in d.items():
                    w[kk] = w.get(kk, 0.0) + sign * val / 8.0
            ctrl.append(w)
        weights: dict[int, np.ndarray] = {}
        for c, w in enumerate(ctrl):
            for kk, val in w.items():
                weights.setdefault(kk, np.zeros(S.shape[1]))
                weights[kk] = weights[kk] + val * S[c]
        rows.append(weights)
    width = max(len(r) for r in rows)
    stencil = np.repeat(mf[:, :1], width, axis=1)
    coeff = np.zeros((mf.shape[0], width, S.shape[1]))
    for f, weights in enumerate(rows):
        # the facet's own nodes first, in order (the pair coordinates of the kernels)
        order = [int(a) for a in mf[f]] + sorted(set(weights) - {int(a) for a in mf[f]})
        for j, kk in enumerate(order):
            stencil[f, j] = kk
            coeff[f, j] = weights.get(kk, 0.0)
    return MasterSurface(stencil=stencil, coeff=coeff)


def _faceted_in_powers(km: int) -> np.ndarray:
    """(km, n_powers): the faceted master's shape functions in the patch monomials."""
    if km == 3:  # 1 - xi - eta, xi, eta
        L = np.zeros((3, 6))
        L[0, :3] = [1.0, -1.0, -1.0]
        L[1, 1] = L[2, 2] = 1.0
        return L
    L = np.zeros((4, 8))  # (1 + s xi)(1 + t eta) / 4 = (1 + s xi + t eta + s t xi eta) / 4
    for a, (sx, sy) in enumerate(((-1, -1), (1, -1), (1, 1), (-1, 1))):
        L[a, [0, 1, 2, 4]] = np.array([1.0, sx, sy, sx * sy]) / 4
    return L


def power_moments(xs_pairs: np.ndarray, xm_pairs: np.ndarray, seg) -> tuple[np.ndarray, ...]:
    """``[Me (ks*ks), De (ks), R (ks * n_powers)]`` of every segmented pair and their
    derivatives w.r.t. the ``3 (ks + km)`` pair coordinates, by the generated drivers of
    ``codegen/generate_smooth_facet3.py`` (degree 4 rule)."""
    from mortar_contact.conditions._generated import smooth_facet3 as gen
    from mortar_contact.conditions.mortar_facet3 import FACET_NAMES, _rule, _run_blocks

    n, ks = xs_pairs.shape[:2]
    km = xm_pairs.shape[1]
    nv = ks * ks + ks + ks * N_POWERS[km]
    vals, jac = np.empty((n, nv)), np.empty((n, nv, 3 * (ks + km)))
    if not n:
        return vals, jac
    gp, gw = _rule(4)
    need = np.ones(n, dtype=np.bool_)
    args = (
        np.ascontiguousarray(xs_pairs.reshape(n, -1)),
        np.ascontiguousarray(xm_pairs.reshape(n, -1)),
        seg.n_vertices, seg.kind, seg.a, seg.b, gp, gw, need,
    )  # fmt: skip
    kernel = getattr(gen, f"pair_power_moments_{FACET_NAMES[ks]}_{FACET_NAMES[km]}")
    _run_blocks(kernel, need, (*args, vals, jac), (6, 7))
    return vals, jac


def split_moments(vals, jac, pair_master, surface: MasterSurface, ks: int, km: int):
    """The faceted moments ``[Me, De, Q (ks x km)]`` and the smoothed ones
    ``[Me, De, Q (ks x width)]`` (over the surface's stencils, the facet's own nodes
    first), each with its derivatives, from the power moments of :func:`power_moments`:
    :math:`Q = R L^T` with the faceted shape functions L in the monomials, and
    :math:`\\tilde Q_{ik} = \\sum_p c_{kp} R_{ip}`."""
    n = vals.shape[0]
    n_p = N_POWERS[km]
    nm = ks * ks + ks
    nc = jac.shape[2]
    R = vals[:, nm:].reshape(n, ks, n_p)
    dR = jac[:, nm:].reshape(n, ks, n_p, nc)
    L = _faceted_in_powers(km)
    Qf = np.einsum("nip,lp->nil", R, L).reshape(n, ks * km)
    dQf = np.einsum("nipc,lp->nilc", dR, L).reshape(n, ks * km, nc)
    faceted = (np.concatenate([vals[:, :nm], Qf], axis=1),
               np.concatenate([jac[:, :nm], dQf], axis=1))  # fmt: skip
    Qs, dQs = surface.moments(R, dR, pair_master)
    width = surface.stencil.shape[1]
    js = np.zeros((n, nm + ks * width, 3 * (ks + width)))
    js[:, :nm, :nc] = jac[:, :nm]
    js[:, nm:, :nc] = dQs.reshape(n, ks * width, nc)
    smoothed = (np.concatenate([vals[:, :nm], Qs.reshape(n, ks * width)], axis=1), js)
    return faceted, smoothed
