"""The values of the 3D pair moments in NumPy, vectorised over the segmented pairs (no
compilation).

The same quantities as the generated ``pair_values_*`` kernels of
:mod:`mortar_contact.conditions.mortar_facet3`, built from the generated NumPy twins of
their point kernels (``_generated/mortar_facet3_ref.py``): for every (slave facet, master
facet) pair the clip polygon's vertices on the auxiliary plane (projected facet nodes and
edge crossings), its cells (the polygon itself or its fan about the centroid), and on each
cell's triangle rule the back projections of the point along the plane normal n0 onto the
two facets, :math:`(\\xi_s, \\xi_m)`, which give the moments

.. math:: (M_e)_{ik} = \\int N_i N_k, \\quad (D_e)_i = \\int N_i, \\quad
          Q_{il} = \\int N_i \\hat N_l .

The geometrically linear kinematics need these values once per step and no derivatives;
on interfaces up to :data:`mortar_contact.conditions.operators.NUMPY_MAX_PAIRS` pairs this
path then spares the compilation of the pair and assembly kernels.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from mortar_contact.conditions._generated import mortar_facet3_ref as ref

#: Newton iterations and step tolerance (in the facet coordinates xi, eta) of the back
#: projection onto a quad4 facet: the iteration converges quadratically, so after a step
#: below 1e-10 the error is at the round-off of the coordinates (a model of size L and
#: facets of size h floors the steps near 1e-16 L / h)
BACK_PROJECTION_ITERATIONS = 30
BACK_PROJECTION_TOL = 1e-10
#: cells evaluated at once (bounds the work arrays: about 1 kB per cell)
CHUNK_CELLS = 100_000


def pair_values(
    xs: np.ndarray,
    xm: np.ndarray,
    n_vertices: np.ndarray,
    kind: np.ndarray,
    va: np.ndarray,
    vb: np.ndarray,
    gp: np.ndarray,
    gw: np.ndarray,
) -> np.ndarray:
    """Moments ``[Me (ks*ks), De (ks), Q (ks*km)]`` of every pair, (n, nv).

    ``xs`` (n, 3 ks), ``xm`` (n, 3 km): the coordinates of each pair's facets;
    ``n_vertices``, ``kind``, ``va``, ``vb``: its clip polygon
    (:class:`~mortar_contact.segmentation.facet3.Segmentation3D`); ``gp`` (g, 2), ``gw``
    (g,): the triangle rule on the reference cell."""
    n = xs.shape[0]
    ks, km = xs.shape[1] // 3, xm.shape[1] // 3
    nv = ks * ks + ks + ks * km
    vals = np.zeros((n, nv))
    if n == 0:
        return vals
    c = (ref.plane_tri3_val if ks == 3 else ref.plane_quad4_val)(xs)
    n0 = c[:, 3:6]
    Xs, Xm = xs.reshape(n, ks, 3), xm.reshape(n, km, 3)
    # every facet node projected onto its pair's auxiliary plane
    Ps = ref.project_on_plane_val(Xs.reshape(-1, 3), np.repeat(c, ks, axis=0)).reshape(n, ks, 3)
    Pm = ref.project_on_plane_val(Xm.reshape(-1, 3), np.repeat(c, km, axis=0)).reshape(n, km, 3)
    V = _clip_vertices(Ps, Pm, n0, n_vertices, kind, va, vb)
    cell_pair, corners = _cells(V, n_vertices)
    Fs = _frames(Xs, n0) if ks == 3 else None
    Fm = _frames(Xm, n0) if km == 3 else None
    for lo in range(0, cell_pair.shape[0], CHUNK_CELLS):
        pc = cell_pair[lo : lo + CHUNK_CELLS]
        A, B, C = (corners[k][lo : lo + CHUNK_CELLS] for k in range(3))
        J = ref.cell_jacobian_val(np.hstack([A, B, C, n0[pc]]))[:, 0]
        acc = np.zeros((pc.shape[0], nv))
        moments = getattr(ref, f"point_moments_{_name(ks)}_{_name(km)}_val")
        for g in range(gw.shape[0]):
            z0, z1, z2 = 1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1]
            xg = z0 * A + z1 * B + z2 * C
            qs = _back_project(Xs[pc], n0[pc], xg, None if Fs is None else Fs[pc])
            qm = _back_project(Xm[pc], n0[pc], xg, None if Fm is None else Fm[pc])
            q = np.column_stack([qs[:, 0], qs[:, 1], qm[:, 0], qm[:, 1], gw[g] * J])
            acc += moments(q)
        S = sp.csr_matrix(
            (np.ones(pc.shape[0]), (pc, np.arange(pc.shape[0]))), shape=(n, pc.shape[0])
        )
        vals += S @ acc
    return vals


def _name(k: int) -> str:
    return "tri3" if k == 3 else "quad4"


def _clip_vertices(Ps, Pm, n0, n_vertices, kind, va, vb) -> np.ndarray:
    """(n, maxv + 1, 3) clip-polygon vertices on the auxiliary plane (the last slot is
    free for the centroid): a projected slave node, a projected master node, or the
    crossing of slave edge (a, a + 1) with master edge (b, b + 1) in the plane."""
    n, ks = Ps.shape[:2]
    km = Pm.shape[1]
    maxv = kind.shape[1]
    V = np.zeros((n, maxv + 1, 3))
    for k in range(int(n_vertices.max())):
        rows = np.flatnonzero(n_vertices > k)
        kd, a, b = kind[rows, k], va[rows, k], vb[rows, k]
        for side, P, count in ((0, Ps, ks), (1, Pm, km)):
            sel = kd == side
            V[rows[sel], k] = P[rows[sel], a[sel] % count]
        sel = kd == 2
        if sel.any():
            r, a2, b2 = rows[sel], a[sel], b[sel]
            vin = np.hstack([
                Ps[r, a2], Ps[r, (a2 + 1) % ks], Pm[r, b2], Pm[r, (b2 + 1) % km], n0[r],
            ])  # fmt: skip
            V[r, k] = ref.edge_crossing_val(vin)
    return V


def _cells(V: np.ndarray, n_vertices: np.ndarray):
    """Triangles of every clip polygon: the polygon itself when it has three vertices,
    else its fan about the centroid. Returns the pair of each cell and its corners
    ``(A, B, C)``, each (n_cells, 3)."""
    tri = np.flatnonzero(n_vertices == 3)
    big = np.flatnonzero(n_vertices > 3)
    nb = n_vertices[big]
    centre = np.einsum("ikm,ik->im", V[big], np.arange(V.shape[1])[None, :] < nb[:, None])
    centre /= nb[:, None]
    pair = [tri]
    corners = [[V[tri, 0]], [V[tri, 1]], [V[tri, 2]]]
    for k in range(int(nb.max()) if big.size else 0):
        sel = nb > k
        r = big[sel]
        nxt = (k + 1) % nb[sel]
        pair.append(r)
        corners[0].append(centre[sel])
        corners[1].append(V[r, k])
        corners[2].append(V[r, nxt])
    return np.concatenate(pair), tuple(np.concatenate(c) for c in corners)


def _frames(X: np.ndarray, n0: np.ndarray) -> np.ndarray:
    """F^-1 of tri3 facets, F = [x_2 - x_1, x_3 - x_1, n0] (n, 3, 3)."""
    F = np.stack([X[:, 1] - X[:, 0], X[:, 2] - X[:, 0], n0], axis=2)
    return np.linalg.inv(F)


def _back_project(X: np.ndarray, n0: np.ndarray, xg: np.ndarray, Finv) -> np.ndarray:
    """(xi, eta, alpha) with x(xi, eta) + alpha n0 = xg on each facet ``X`` (m, k, 3):
    affine for tri3 (``Finv``), by Newton from the centre for quad4."""
    if Finv is not None:
        return np.einsum("imn,in->im", Finv, xg - X[:, 0])
    out = np.zeros((xg.shape[0], 3))
    active = np.arange(xg.shape[0])
    for _ in range(BACK_PROJECTION_ITERATIONS):
        N, dN = ref.shape_quad4(out[active, :2])
        Xa = X[active]
        r = np.einsum("ia,iam->im", N, Xa) + out[active, 2:3] * n0[active] - xg[active]
        a0 = np.einsum("ia,iam->im", dN[:, :, 0], Xa)
        a1 = np.einsum("ia,iam->im", dN[:, :, 1], Xa)
        a2 = n0[active]
        # A^-1 r for A = [a0 a1 a2] by its cofactors: rows a1 x a2, a2 x a0, a0 x a1
        c0, c1, c2 = np.cross(a1, a2), np.cross(a2, a0), np.cross(a0, a1)
        det = np.einsum("im,im->i", a0, c0)
        d = np.stack([np.einsum("im,im->i", c, r) for c in (c0, c1, c2)], axis=1) / det[:, None]
        out[active] -= d
        # converged in the facet coordinates (xi, eta in [-1, 1])
        active = active[np.abs(d[:, :2]).max(axis=1) > BACK_PROJECTION_TOL]
        if active.size == 0:
            break
    return out
