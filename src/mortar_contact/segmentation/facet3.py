"""Exact segmentation of 3D facet pairs (tri3 / quad4 slave on tri3 / quad4 master).

For one slave facet with nodes :math:`x_i` and one master facet with nodes :math:`y_l`:

1. the auxiliary plane passes through the slave centre :math:`x_0 = \\frac1{n}\\sum_i x_i`
   with the unit slave normal :math:`n_0` there (tri3: :math:`\\propto (x_2-x_1)\\times
   (x_3-x_1)`; quad4: :math:`\\propto (x_3-x_1)\\times(x_4-x_2)`);
2. both facets are projected onto it, :math:`p = x - ((x - x_0)\\cdot n_0)\\,n_0`, and written
   in an orthonormal frame :math:`(t_1, t_2)` of the plane;
3. the projected master polygon is clipped against the projected slave polygon
   (Sutherland–Hodgman, both convex). Every vertex of the clip polygon records where it
   comes from: a slave node, a master node, or the intersection of a slave edge with a
   master edge, so the kernels can differentiate its position exactly;
4. the clip polygon is split into triangles around its vertex centroid (one cell when it
   is a triangle), on which the mortar integrals are evaluated.

Points within ``TOL`` (relative to the slave size) of a slave edge count as inside, so
shared or coincident vertices and collinear edges create no spurious vertices; vertices
closer than that are merged, and polygons of relative area below ``MIN_AREA`` are dropped
(facets that touch along an edge or at a point).
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

#: Inside tolerance of the clipping and vertex merge distance, relative to the slave size.
TOL = 1e-12
#: Clip polygons with area below this fraction of the slave facet area are dropped.
MIN_AREA = 1e-12
#: Largest number of clip-polygon vertices (two convex quadrilaterals give at most 8).
MAX_VERTICES = 8

#: Vertex kinds of the clip polygon.
SLAVE_NODE, MASTER_NODE, EDGE_CROSSING = 0, 1, 2


@numba.njit(cache=True)
def _frame(xs, ks, out):
    """Auxiliary plane of a slave facet into ``out`` (4, 3): centre, unit normal and an
    in-plane orthonormal frame (t1 along the first edge, t2 = n x t1)."""
    for c in range(3):
        s = 0.0
        for i in range(ks):
            s += xs[i, c]
        out[0, c] = s / ks
    if ks == 3:
        i0, i1, j0, j1 = 0, 1, 0, 2
    else:
        i0, i1, j0, j1 = 0, 2, 1, 3
    a0 = xs[i1, 0] - xs[i0, 0]
    a1 = xs[i1, 1] - xs[i0, 1]
    a2 = xs[i1, 2] - xs[i0, 2]
    b0 = xs[j1, 0] - xs[j0, 0]
    b1 = xs[j1, 1] - xs[j0, 1]
    b2 = xs[j1, 2] - xs[j0, 2]
    n0 = a1 * b2 - a2 * b1
    n1 = a2 * b0 - a0 * b2
    n2 = a0 * b1 - a1 * b0
    nn = np.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    n0, n1, n2 = n0 / nn, n1 / nn, n2 / nn
    t0 = xs[1, 0] - xs[0, 0]
    t1 = xs[1, 1] - xs[0, 1]
    t2 = xs[1, 2] - xs[0, 2]
    tn = t0 * n0 + t1 * n1 + t2 * n2
    t0, t1, t2 = t0 - tn * n0, t1 - tn * n1, t2 - tn * n2
    tt = np.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
    t0, t1, t2 = t0 / tt, t1 / tt, t2 / tt
    out[1, 0], out[1, 1], out[1, 2] = n0, n1, n2
    out[2, 0], out[2, 1], out[2, 2] = t0, t1, t2
    out[3, 0] = n1 * t2 - n2 * t1
    out[3, 1] = n2 * t0 - n0 * t2
    out[3, 2] = n0 * t1 - n1 * t0


_CAP = 4 * MAX_VERTICES


@numba.njit(cache=True)
def _clip(P, ks, Q, km, tol, out_v, out_kind, out_a, out_b, fbuf, ibuf):
    """Clip convex polygon Q (km vertices, counter-clockwise, master) by convex polygon P
    (ks vertices, counter-clockwise, slave), both in plane coordinates.

    Q's vertex k must be master node ``k`` of ``out``-numbering given by the caller. Every
    output vertex gets (kind, a, b): slave node a; master node a; or the crossing of slave
    edge a (nodes a, a+1) with master edge b. Returns the vertex count. ``fbuf`` (5, cap)
    and ``ibuf`` (10, cap) are work arrays.
    """
    vx, vy, nx, ny, dist = fbuf[0], fbuf[1], fbuf[2], fbuf[3], fbuf[4]
    kind, va, vb, nkind, na, nb = ibuf[0], ibuf[1], ibuf[2], ibuf[3], ibuf[4], ibuf[5]
    # label of the edge from vertex k to k+1: (0, i) slave edge i, (1, j) master edge j
    lk, li, nlk, nli = ibuf[6], ibuf[7], ibuf[8], ibuf[9]
    n = km
    for k in range(km):
        vx[k] = Q[k, 0]
        vy[k] = Q[k, 1]
        kind[k] = MASTER_NODE
        va[k] = k
        vb[k] = -1
        lk[k] = 1
        li[k] = k
    for i in range(ks):
        if n == 0:
            break
        ax, ay = P[i, 0], P[i, 1]
        ex = P[(i + 1) % ks, 0] - ax
        ey = P[(i + 1) % ks, 1] - ay
        le = np.sqrt(ex * ex + ey * ey)
        for k in range(n):
            dist[k] = (ex * (vy[k] - ay) - ey * (vx[k] - ax)) / le
        m = 0
        for k in range(n):
            k1 = (k + 1) % n
            s_in = dist[k] >= -tol
            e_in = dist[k1] >= -tol
            if s_in != e_in:
                t = dist[k] / (dist[k] - dist[k1])
                nx[m] = vx[k] + t * (vx[k1] - vx[k])
                ny[m] = vy[k] + t * (vy[k1] - vy[k])
                if lk[k] == 1:
                    nkind[m] = EDGE_CROSSING
                    na[m] = i
                    nb[m] = li[k]
                else:
                    # two slave edges meet at a slave node (adjacent edges of a convex facet)
                    nkind[m] = SLAVE_NODE
                    if li[k] == (i + ks - 1) % ks:
                        na[m] = i
                    else:
                        na[m] = (i + 1) % ks
                    nb[m] = -1
                if e_in:  # entering: continue along the cut edge
                    nlk[m] = lk[k]
                    nli[m] = li[k]
                else:  # leaving: continue along the slave edge
                    nlk[m] = 0
                    nli[m] = i
                m += 1
            if e_in:
                nx[m] = vx[k1]
                ny[m] = vy[k1]
                nkind[m] = kind[k1]
                na[m] = va[k1]
                nb[m] = vb[k1]
                nlk[m] = lk[k1]
                nli[m] = li[k1]
                m += 1
        n = m
        # the clipped polygon becomes the subject of the next slave edge
        vx, nx = nx, vx
        vy, ny = ny, vy
        kind, nkind = nkind, kind
        va, na = na, va
        vb, nb = nb, vb
        lk, nlk = nlk, lk
        li, nli = nli, li
    # merge vertices closer than tol (keep the first of a run), also across the wrap
    m = 0
    for k in range(n):
        if m > 0:
            dx = vx[k] - out_v[m - 1, 0]
            dy = vy[k] - out_v[m - 1, 1]
            if dx * dx + dy * dy <= tol * tol:
                continue
        if m == MAX_VERTICES:
            return -1
        out_v[m, 0] = vx[k]
        out_v[m, 1] = vy[k]
        out_kind[m] = kind[k]
        out_a[m] = va[k]
        out_b[m] = vb[k]
        m += 1
    while m > 1:
        dx = out_v[m - 1, 0] - out_v[0, 0]
        dy = out_v[m - 1, 1] - out_v[0, 1]
        if dx * dx + dy * dy > tol * tol:
            break
        m -= 1
    return m


@numba.njit(cache=True)
def _separated(P, ks, Q, km, tol):
    """Whether the bounding boxes of the polygons P and Q (plane coordinates) are more
    than ``tol`` apart along an axis; the clip polygon of such a pair is empty."""
    for c in range(2):
        lo_p = P[0, c]
        hi_p = P[0, c]
        for i in range(1, ks):
            lo_p = min(lo_p, P[i, c])
            hi_p = max(hi_p, P[i, c])
        lo_q = Q[0, c]
        hi_q = Q[0, c]
        for k in range(1, km):
            lo_q = min(lo_q, Q[k, c])
            hi_q = max(hi_q, Q[k, c])
        if lo_q > hi_p + tol or lo_p > hi_q + tol:
            return True
    return False


@numba.njit(cache=True)
def _segment(xs, sfac, xm, mfac, cs, cm, tol_rel, min_area, src, nvert, verts, kind, va, vb,
             frame):  # fmt: skip
    """Clip every candidate pair (slave facet ``cs[p]`` of ``sfac`` into the nodes ``xs``,
    master facet ``cm[p]`` of ``mfac`` into ``xm``); the pairs with a clip polygon are
    written compactly: row o of the outputs belongs to candidate ``src[o]``. The plane of a
    slave facet is set up once for a run of candidates with that facet. Returns the number
    of rows, or -1 when a clip polygon has more than ``MAX_VERTICES`` vertices."""
    ks = sfac.shape[1]
    km = mfac.shape[1]
    fbuf = np.empty((5, _CAP))
    ibuf = np.empty((10, _CAP), dtype=np.int64)
    P = np.empty((ks, 2))
    Q = np.empty((km, 2))
    Qc = np.empty((km, 2))
    order = np.empty(km, dtype=np.int64)
    x_s = np.empty((ks, 3))
    fr = np.empty((4, 3))
    size = 0.0
    area_s = 0.0
    last = -1
    o = 0
    for p in range(cs.shape[0]):
        if cs[p] != last:
            last = cs[p]
            for i in range(ks):
                for c in range(3):
                    x_s[i, c] = xs[sfac[last, i], c]
            _frame(x_s, ks, fr)
            size = 0.0
            area_s = 0.0
            for i in range(ks):
                d0 = x_s[i, 0] - fr[0, 0]
                d1 = x_s[i, 1] - fr[0, 1]
                d2 = x_s[i, 2] - fr[0, 2]
                P[i, 0] = d0 * fr[2, 0] + d1 * fr[2, 1] + d2 * fr[2, 2]
                P[i, 1] = d0 * fr[3, 0] + d1 * fr[3, 1] + d2 * fr[3, 2]
                size = max(size, np.sqrt(P[i, 0] ** 2 + P[i, 1] ** 2))
            for i in range(ks):
                j = (i + 1) % ks
                area_s += 0.5 * (P[i, 0] * P[j, 1] - P[j, 0] * P[i, 1])
        for k in range(km):
            node = mfac[cm[p], k]
            d0 = xm[node, 0] - fr[0, 0]
            d1 = xm[node, 1] - fr[0, 1]
            d2 = xm[node, 2] - fr[0, 2]
            Q[k, 0] = d0 * fr[2, 0] + d1 * fr[2, 1] + d2 * fr[2, 2]
            Q[k, 1] = d0 * fr[3, 0] + d1 * fr[3, 1] + d2 * fr[3, 2]
        area_m = 0.0
        for k in range(km):
            j = (k + 1) % km
            area_m += 0.5 * (Q[k, 0] * Q[j, 1] - Q[j, 0] * Q[k, 1])
        if abs(area_m) <= min_area * area_s:
            continue  # master facet seen edge-on from the slave plane
        if _separated(P, ks, Q, km, tol_rel * size):
            continue  # the projections' bounding boxes do not meet: nothing to clip
        # the master polygon runs clockwise in the slave frame (opposed normals): reverse it
        for k in range(km):
            order[k] = km - 1 - k if area_m < 0.0 else k
        for k in range(km):
            Qc[k, 0] = Q[order[k], 0]
            Qc[k, 1] = Q[order[k], 1]
        out_v = verts[o]
        m = _clip(P, ks, Qc, km, tol_rel * size, out_v, kind[o], va[o], vb[o], fbuf, ibuf)
        if m < 0:
            return -1
        if m < 3:
            continue
        for k in range(m):
            if kind[o, k] == MASTER_NODE:
                va[o, k] = order[va[o, k]]
            elif kind[o, k] == EDGE_CROSSING:
                # clipped edge k of the reordered polygon joins order[k] and order[k+1]
                a = order[vb[o, k]]
                b = order[(vb[o, k] + 1) % km]
                vb[o, k] = a if b == (a + 1) % km else b
        area = 0.0
        for k in range(m):
            j = (k + 1) % m
            area += 0.5 * (out_v[k, 0] * out_v[j, 1] - out_v[j, 0] * out_v[k, 1])
        if area <= min_area * area_s:
            continue
        nvert[o] = m
        src[o] = p
        for r in range(4):  # element-wise: a slice assignment costs seconds of compile
            for c in range(3):
                frame[o, r, c] = fr[r, c]
        for k in range(m, MAX_VERTICES):  # unused slots are zero
            out_v[k, 0] = 0.0
            out_v[k, 1] = 0.0
            kind[o, k] = 0
            va[o, k] = 0
            vb[o, k] = 0
        o += 1
    return o


@dataclass(frozen=True)
class Segmentation3D:
    """Clip polygons of candidate (slave facet, master facet) pairs.

    Attributes
    ----------
    slave_facet, master_facet : (n_pairs,) int
        Facet indices of the pairs whose clip polygon is not empty.
    n_vertices : (n_pairs,) int
        Vertex count of each clip polygon (3..8).
    vertices : (n_pairs, 8, 2) float
        Clip-polygon vertices, counter-clockwise, in the plane frame of ``frame``.
    kind, a, b : (n_pairs, 8) int
        Origin of each vertex: ``SLAVE_NODE`` a, ``MASTER_NODE`` a, or ``EDGE_CROSSING`` of
        slave edge a (nodes a, a+1) with master edge b (nodes b, b+1).
    frame : (n_pairs, 4, 3) float
        Auxiliary plane: centre, unit normal, tangents t1, t2.
    """

    slave_facet: np.ndarray
    master_facet: np.ndarray
    n_vertices: np.ndarray
    vertices: np.ndarray
    kind: np.ndarray
    a: np.ndarray
    b: np.ndarray
    frame: np.ndarray

    @property
    def n_pairs(self) -> int:
        return int(self.slave_facet.shape[0])

    def take(self, index: np.ndarray) -> Segmentation3D:
        """The pairs ``index`` (an index or boolean array), in that order."""
        return Segmentation3D(
            slave_facet=self.slave_facet[index], master_facet=self.master_facet[index],
            n_vertices=self.n_vertices[index], vertices=self.vertices[index],
            kind=self.kind[index], a=self.a[index], b=self.b[index], frame=self.frame[index],
        )  # fmt: skip

    def polygon_areas(self) -> np.ndarray:
        """Area of every clip polygon (shoelace formula)."""
        v = self.vertices
        k = np.arange(MAX_VERTICES)
        valid = k[None, :] < self.n_vertices[:, None]
        nxt = np.where(k[None, :] + 1 < self.n_vertices[:, None], k + 1, 0)
        vn = np.take_along_axis(v, nxt[:, :, None].repeat(2, axis=2), axis=1)
        cross = v[:, :, 0] * vn[:, :, 1] - vn[:, :, 0] * v[:, :, 1]
        return 0.5 * np.sum(np.where(valid, cross, 0.0), axis=1)

    def cells(self) -> tuple[np.ndarray, np.ndarray]:
        """Integration cells: ``(pair, triangles)`` with ``triangles`` (n_cells, 3, 2) in
        the plane frame: the polygon itself when it is a triangle, else the fan of
        triangles (centroid, v_k, v_k+1) around its vertex centroid."""
        pairs, tris = [], []
        for n in np.unique(self.n_vertices):
            sel = np.flatnonzero(self.n_vertices == n)
            v = self.vertices[sel, :n]
            if n == 3:
                pairs.append(sel)
                tris.append(v)
                continue
            c = v.mean(axis=1)
            for k in range(n):
                t = np.stack([c, v[:, k], v[:, (k + 1) % n]], axis=1)
                pairs.append(sel)
                tris.append(t)
        if not pairs:
            return np.zeros(0, dtype=np.int64), np.zeros((0, 3, 2))
        pair = np.concatenate(pairs)
        tri = np.concatenate(tris)
        order = np.argsort(pair, kind="stable")
        return pair[order], tri[order]


def segment_facets3(
    slave_x: np.ndarray,
    master_x: np.ndarray,
    slave_facet: np.ndarray,
    master_facet: np.ndarray,
) -> Segmentation3D:
    """Segment candidate pairs of 3D facets.

    Parameters
    ----------
    slave_x, master_x : (n_cand, 3 or 4, 3)
        Current coordinates ``[pair, node, component]`` of the slave and master facets
        (counter-clockwise seen from outside their bodies).
    slave_facet, master_facet : (n_cand,)
        Facet ids carried through to the result for the pairs that overlap.
    """
    slave_x = np.ascontiguousarray(slave_x, dtype=float)
    master_x = np.ascontiguousarray(master_x, dtype=float)
    n, ks = slave_x.shape[:2]
    km = master_x.shape[1]
    index = np.arange(n, dtype=np.int64)
    return _run(
        slave_x.reshape(n * ks, 3), index.reshape(n, 1) * ks + np.arange(ks),
        master_x.reshape(n * km, 3), index.reshape(n, 1) * km + np.arange(km),
        index, index, np.asarray(slave_facet), np.asarray(master_facet),
    )  # fmt: skip


def segment_candidates(
    xs: np.ndarray,
    slave_facets: np.ndarray,
    xm: np.ndarray,
    master_facets: np.ndarray,
    cand_s: np.ndarray,
    cand_m: np.ndarray,
) -> Segmentation3D:
    """Segment the candidate pairs ``(cand_s[p], cand_m[p])`` of two facet surfaces:
    the same as :func:`segment_facets3` on the gathered facet coordinates, without
    gathering them. ``xs``, ``xm`` (n, 3) node coordinates, ``slave_facets``,
    ``master_facets`` (n_f, 3 or 4) connectivity; candidates sorted by slave facet share
    the set-up of its plane."""
    cs = np.ascontiguousarray(cand_s, dtype=np.int64)
    cm = np.ascontiguousarray(cand_m, dtype=np.int64)
    return _run(
        np.ascontiguousarray(xs, dtype=float), np.ascontiguousarray(slave_facets, np.int64),
        np.ascontiguousarray(xm, dtype=float), np.ascontiguousarray(master_facets, np.int64),
        cs, cm, cs, cm,
    )  # fmt: skip


def _run(xs, sfac, xm, mfac, cs, cm, slave_facet, master_facet) -> Segmentation3D:
    n = cs.shape[0]
    # rows are written compactly, so only the pages of the overlapping pairs are touched
    src = np.empty(n, dtype=np.int64)
    nvert = np.empty(n, dtype=np.int64)
    verts = np.empty((n, MAX_VERTICES, 2))
    kind = np.empty((n, MAX_VERTICES), dtype=np.int64)
    va = np.empty((n, MAX_VERTICES), dtype=np.int64)
    vb = np.empty((n, MAX_VERTICES), dtype=np.int64)
    frame = np.empty((n, 4, 3))
    o = 0
    if n:
        o = _segment(xs, sfac, xm, mfac, cs, cm, TOL, MIN_AREA, src, nvert, verts, kind, va,
                     vb, frame)  # fmt: skip
    if o < 0:
        from mortar_contact.errors import ConvergenceError

        # (a ConvergenceError: a smaller load step, with less distorted facets, may pass)
        raise ConvergenceError(
            "a slave and a master facet overlap in a polygon of more than "
            f"{MAX_VERTICES} vertices: one of them is non-convex in the auxiliary plane "
            "(a warped quadrilateral, or one distorted by the deformation); split such "
            "facets into triangles (tetrahedra) or refine", [],
        )  # fmt: skip
    keep = src[:o]
    return Segmentation3D(
        slave_facet=slave_facet[keep], master_facet=master_facet[keep],
        n_vertices=nvert[:o].copy(), vertices=verts[:o].copy(), kind=kind[:o].copy(),
        a=va[:o].copy(), b=vb[:o].copy(), frame=frame[:o].copy(),
    )  # fmt: skip
