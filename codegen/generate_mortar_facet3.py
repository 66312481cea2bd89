"""Derive the 3D (tri3 / quad4 facet) dual-mortar kernels with sympy and emit them.

Run from the repository root::

    python -m codegen.generate_mortar_facet3

The mortar integrals of one slave facet (nodes :math:`x_i`) and one master facet (nodes
:math:`y_l`) are evaluated on the clip polygon of the segmentation
(:mod:`mortar_contact.segmentation.facet3`), split into triangular cells on the auxiliary
plane :math:`(x_0, n_0)` of the slave facet:

.. math::
    M^e_{ik} = \\sum_{\\text{cells}}\\sum_g w_g J_c\\, N_i N_k,\\quad
    D^e_i = \\sum w_g J_c\\, N_i,\\quad
    Q_{il} = \\sum w_g J_c\\, N_i\\, \\hat N_l,

with :math:`N_i = N_i(\\xi_s)`, :math:`\\hat N_l = \\hat N_l(\\xi_m)`, where the Gauss point
:math:`x_g = \\sum_c \\zeta_{gc} v_c` of the cell is projected back onto both facets along
:math:`n_0`: :math:`\\sum_i N_i(\\xi_s)\\,x_i + \\alpha\\,n_0 = x_g` (and likewise for the
master), and :math:`J_c = |(v_2 - v_1)\\times(v_3 - v_1)|`.

sympy derives the exact local derivatives of every piece: the auxiliary plane of the slave
facet, the projection of a node onto it, the crossing of a projected slave edge with a
projected master edge, the cell Jacobian, the shape functions, and the point moments as
functions of :math:`(\\xi_s, \\xi_m, w_g J_c)`. The pair driver (emitted from the template
:func:`_pair_moments_template`, one copy per facet-type pair so that a tri-only problem
compiles no quad kernel) chains them: clip vertices from their recorded origins, cells
around the vertex centroid, and the implicit derivative of the back projection,
:math:`\\partial(\\xi, \\alpha) = -[\\partial_\\xi x, n_0]^{-1}(\\sum_i N_i\\,\\partial x_i +
\\alpha\\,\\partial n_0 - \\partial x_g)`. For tri3 on tri3 both back projections are
affine in the point, so the driver takes that derivative at the
cell vertices and combines it barycentrically. The pairs whose derivatives no row needs go
through :func:`_pair_values_template`, built from value-only copies of the pieces
(:func:`values_only`).
"""

from __future__ import annotations

import inspect
import sys
import textwrap
from pathlib import Path

import numpy as np  # noqa: F401  (used by the numba driver templates)
import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from codegen._emit import Kernel, render, source_hash

GENERATOR = "codegen/generate_mortar_facet3.py"
COMMAND = "python -m codegen.generate_mortar_facet3"
ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "src" / "mortar_contact" / "conditions" / "_generated"

FACETS = {"tri3": 3, "quad4": 4}


def _syms(prefix: str, n: int) -> list[sp.Symbol]:
    return list(sp.symbols(f"{prefix}0:{n}", real=True))


def _vec(s):
    return sp.Matrix(s)


def _jacobian_entries(values, args, steps_of=None):
    """{(r, k): d values[r] / d args[k]} (zeros omitted)."""
    out = {}
    for r, e in enumerate(values):
        for k, a in enumerate(args):
            d = sp.diff(e, a)
            if d != 0:
                out[(r, k)] = d
    return out


def shape_functions(facet: str, prefix: str = ""):
    """Shape functions of the facet in parametric coordinates (xi, eta)."""
    xi, eta = sp.symbols(f"{prefix}xi {prefix}eta", real=True)
    if facet == "tri3":
        N = [1 - xi - eta, xi, eta]
    else:
        N = [
            (1 - xi) * (1 - eta) / 4,
            (1 + xi) * (1 - eta) / 4,
            (1 + xi) * (1 + eta) / 4,
            (1 - xi) * (1 + eta) / 4,
        ]
    return (xi, eta), N


def shape_kernel(facet: str) -> Kernel:
    (xi, eta), N = shape_functions(facet)
    val = {(r,): e for r, e in enumerate(N)}
    dN = {(r, 0): sp.diff(e, xi) for r, e in enumerate(N)}
    dN.update({(r, 1): sp.diff(e, eta) for r, e in enumerate(N)})
    return Kernel(
        name=f"shape_{facet}",
        doc=f"Shape functions N of {facet} at (xi, eta) and dN/d(xi, eta).",
        inputs=[("q", [xi, eta])],
        outputs=[("N", (len(N),), val), ("dN", (len(N), 2), {k: v for k, v in dN.items()})],
        pointwise=True,
    )


def plane_kernel(facet: str) -> Kernel:
    """Auxiliary plane: centre x0 and unit normal n0 of the slave facet."""
    k = FACETS[facet]
    x = _syms("x", 3 * k)
    P = [_vec(x[3 * i : 3 * i + 3]) for i in range(k)]
    x0 = sum(P, sp.zeros(3, 1)) / k
    if k == 3:
        a, b = P[1] - P[0], P[2] - P[0]
    else:
        a, b = P[2] - P[0], P[3] - P[1]
    v = a.cross(b)
    vs = sp.symbols("v0:3", real=True)
    nv = sp.Symbol("nv", real=True)
    steps = [(vs[c], v[c]) for c in range(3)]
    dv = {}
    for c in range(3):
        for j, s in enumerate(x):
            d = sp.diff(v[c], s)
            if d != 0:
                g = sp.Symbol(f"dv{c}_{j}", real=True)
                steps.append((g, d))
                dv[(c, j)] = g
    steps.append((nv, sp.sqrt(vs[0] ** 2 + vs[1] ** 2 + vs[2] ** 2)))
    out = {(c,): x0[c] for c in range(3)}
    out.update({(3 + c,): vs[c] / nv for c in range(3)})
    jac = {}
    for c in range(3):
        for j, s in enumerate(x):
            d = sp.diff(x0[c], s)
            if d != 0:
                jac[(c, j)] = d
    # d(v/|v|) = (I - n n^T) dv / |v|
    for c in range(3):
        for j in range(3 * k):
            terms = []
            for e in range(3):
                if (e, j) not in dv:
                    continue
                coef = (1 if c == e else 0) - vs[c] * vs[e] / nv**2
                terms.append(coef * dv[(e, j)] / nv)
            if terms:
                jac[(3 + c, j)] = sp.Add(*terms)
    return Kernel(
        name=f"plane_{facet}",
        doc=(
            f"Auxiliary plane of a {facet} slave facet: c = (x0, n0), centre and unit normal, "
            "and dc/d(facet coordinates)."
        ),
        inputs=[("x", x)],
        outputs=[("c", (6,), out), ("dc", (6, 3 * k), jac)],
        steps=steps,
        pointwise=True,
    )


def project_kernel() -> Kernel:
    """Projection of a point onto the auxiliary plane along its normal."""
    x = _syms("x", 3)
    c = _syms("c", 6)
    X, x0, n0 = _vec(x), _vec(c[:3]), _vec(c[3:])
    p = X - ((X - x0).dot(n0)) * n0
    args = x + c
    return Kernel(
        name="project_on_plane",
        doc="p = x - ((x - x0).n0) n0 and dp/d(x, x0, n0).",
        inputs=[("x", x), ("c", c)],
        outputs=[
            ("p", (3,), {(r,): p[r] for r in range(3)}),
            ("dp", (3, 9), _jacobian_entries(list(p), args)),
        ],  # fmt: skip
        pointwise=True,
    )


def crossing_kernel() -> Kernel:
    """Crossing of the plane lines (pa, pb) and (qc, qd), all in the plane of normal n0."""
    v = _syms("v", 15)
    pa, pb, qc, qd, n0 = (_vec(v[3 * i : 3 * i + 3]) for i in range(5))
    f = qd - qc
    e = pb - pa
    num, den = sp.symbols("num den", real=True)
    steps = [(num, (qc - pa).cross(f).dot(n0)), (den, e.cross(f).dot(n0))]
    dnum = [sp.diff(steps[0][1], s) for s in v]
    dden = [sp.diff(steps[1][1], s) for s in v]
    gn, gd = [], []
    for j in range(15):
        a = sp.Symbol(f"dnum_{j}", real=True)
        b = sp.Symbol(f"dden_{j}", real=True)
        steps += [(a, dnum[j]), (b, dden[j])]
        gn.append(a)
        gd.append(b)
    t = num / den
    X = pa + t * e
    out = {(r,): X[r] for r in range(3)}
    jac = {}
    for r in range(3):
        for j, s in enumerate(v):
            dt = gn[j] / den - num * gd[j] / den**2
            jac[(r, j)] = sp.diff(X[r], s) + e[r] * dt  # explicit part + via t
            # sp.diff(X[r], s) treats t's symbols num/den as constants
    return Kernel(
        name="edge_crossing",
        doc=(
            "Crossing X = pa + t (pb - pa) of the lines (pa, pb) and (qc, qd) in the plane of "
            "normal n0, t = ((qc - pa) x (qd - qc)).n0 / ((pb - pa) x (qd - qc)).n0, and "
            "dX/d(pa, pb, qc, qd, n0)."
        ),
        inputs=[("v", v)],
        outputs=[("X", (3,), out), ("dX", (3, 15), jac)],
        steps=steps,
        pointwise=True,
    )


def cell_jacobian_kernel() -> Kernel:
    v = _syms("v", 12)
    a, b, c = (_vec(v[3 * i : 3 * i + 3]) for i in range(3))
    n0 = _vec(v[9:12])
    w = (b - a).cross(c - a)
    ws = sp.symbols("w0:3", real=True)
    J = sp.Symbol("jc", real=True)
    steps = [(ws[r], w[r]) for r in range(3)]
    # signed: a fan triangle that the recomputed vertices fold over (the crossing of two
    # nearly parallel edges) subtracts what its neighbour adds, as in the shoelace area
    steps.append((J, n0[0] * ws[0] + n0[1] * ws[1] + n0[2] * ws[2]))
    jac = {}
    for j, s in enumerate(v[:9]):
        terms = [n0[r] * sp.diff(w[r], s) for r in range(3) if sp.diff(w[r], s) != 0]
        if terms:
            jac[(0, j)] = sp.Add(*terms)
    return Kernel(
        name="cell_jacobian",
        doc="J = n0 . ((v2 - v1) x (v3 - v1)), twice the signed cell area on the auxiliary "
        "plane of unit normal n0, and dJ/d(v1, v2, v3). The vertices lie in the plane, so "
        "(v2 - v1) x (v3 - v1) is parallel to n0 and J does not vary with n0 to first "
        "order (n0 . dn0 = 0).",
        inputs=[("v", v)],
        outputs=[("J", (1,), {(0,): J}), ("dJ", (1, 9), jac)],
        steps=steps,
        pointwise=True,
    )


def point_moments_kernel(slave: str, master: str) -> Kernel:
    (xi, eta), N = shape_functions(slave)
    (mxi, meta), NM = shape_functions(master, prefix="m")
    w = sp.Symbol("w", real=True)
    ks, km = len(N), len(NM)
    vals = []
    for i in range(ks):
        for k in range(ks):
            vals.append(w * N[i] * N[k])
    for i in range(ks):
        vals.append(w * N[i])
    for i in range(ks):
        for l in range(km):  # noqa: E741
            vals.append(w * N[i] * NM[l])
    args = [xi, eta, mxi, meta, w]
    return Kernel(
        name=f"point_moments_{slave}_{master}",
        doc=(
            f"Increments of Me (ks x ks, row-major), De (ks), Q (ks x km) at one point of a "
            f"{slave} slave / {master} master pair, w N_i N_k, w N_i, w N_i Nm_l, and their "
            "derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."
        ),
        inputs=[("q", args)],
        outputs=[
            ("val", (len(vals),), {(r,): e for r, e in enumerate(vals)}),
            ("dval", (len(vals), 5), _jacobian_entries(vals, args)),
        ],  # fmt: skip
        pointwise=True,
    )


def area_vector_kernel(facet: str) -> Kernel:
    """Area vector of a facet (tri3: (x2 - x1) x (x3 - x1) / 2, quad4: (x3 - x1) x
    (x4 - x2) / 2), the building block of the nodal normals, and its derivative."""
    k = FACETS[facet]
    x = _syms("x", 3 * k)
    P = [_vec(x[3 * i : 3 * i + 3]) for i in range(k)]
    if k == 3:
        a = (P[1] - P[0]).cross(P[2] - P[0]) / 2
    else:
        a = (P[2] - P[0]).cross(P[3] - P[1]) / 2
    return Kernel(
        name=f"area_vector_{facet}",
        doc=f"Area vector of {facet} facets and its derivative w.r.t. the facet coordinates.",
        inputs=[("x", x)],
        outputs=[
            ("a", (3,), {(r,): a[r] for r in range(3)}),
            ("da", (3, 3 * k), _jacobian_entries(list(a), x)),
        ],  # fmt: skip
    )


def values_only(kernel: Kernel) -> Kernel:
    """The kernel without its derivative output (``<name>_val``): its first output only,
    with the steps that output does not read left out."""
    name, shape, entries = kernel.outputs[0]
    needed = set().union(*(sp.sympify(e).free_symbols for e in entries.values()))
    steps = []
    for sym, e in reversed(kernel.steps):
        if sym in needed:
            steps.append((sym, e))
            needed |= sp.sympify(e).free_symbols
    return Kernel(
        name=f"{kernel.name}_val",
        doc=f"{kernel.doc} Values only: the derivative output is left out.",
        inputs=kernel.inputs,
        outputs=[(name, shape, entries)],
        steps=steps[::-1],
        pointwise=kernel.pointwise,
    )


def kernels() -> list[Kernel]:
    ks = [area_vector_kernel(f) for f in FACETS]
    ks += [shape_kernel(f) for f in FACETS]
    leaves = [plane_kernel(f) for f in FACETS]
    leaves += [project_kernel(), crossing_kernel(), cell_jacobian_kernel()]
    leaves += [point_moments_kernel(s, m) for s in FACETS for m in FACETS]
    return ks + leaves + [values_only(k) for k in leaves]


# --- pair driver -------------------------------------------------------------------------
# The clip-polygon vertices on the auxiliary plane c = (x0, n0) and (when deriv) their
# derivatives dV w.r.t. the pair coordinates, from their recorded origins: a projected
# slave or master node, or the crossing of a projected slave edge with a projected master
# edge. Without deriv the value-only pieces are used and dplane, dV are not read.
def _clip_vertices_template(xs, xm, n, kind, va, vb, c, dplane, deriv, V, dV, w3):  # noqa: E501  # pragma: no cover
    ks = SLAVE_NODES  # noqa: F821
    km = MASTER_NODES  # noqa: F821
    nc = 3 * (ks + km)
    p, dp, P4, dP4, vin, X, dX = w3
    n0 = c[3:6]
    for k in range(n):
        kd = kind[k]
        if kd == 2:
            # crossing of slave edge (a, a+1) with master edge (b, b+1)
            ends = ((0, va[k]), (0, (va[k] + 1) % ks), (1, vb[k]), (1, (vb[k] + 1) % km))
        else:
            ends = ((kd, va[k]), (0, 0), (0, 0), (0, 0))
        nend = 4 if kd == 2 else 1
        for e in range(nend):
            side, node = ends[e]
            if side == 0:
                x = xs[3 * node : 3 * node + 3]
                col = 3 * node
            else:
                x = xm[3 * node : 3 * node + 3]
                col = 3 * ks + 3 * node
            if not deriv:
                project_on_plane_val(x, c, p)  # noqa: F821
                for m in range(3):
                    P4[e, m] = p[m]
                continue
            project_on_plane(x, c, p, dp)  # noqa: F821
            for m in range(3):
                P4[e, m] = p[m]
            for r in range(3):
                for j in range(nc):
                    s = 0.0
                    for m in range(6):
                        s += dp[r, 3 + m] * dplane[m, j]
                    dP4[e, r, j] = s
                for m in range(3):
                    dP4[e, r, col + m] += dp[r, m]
        if kd != 2:
            for r in range(3):
                V[k, r] = P4[0, r]
                if deriv:
                    for j in range(nc):
                        dV[k, r, j] = dP4[0, r, j]
            continue
        for e in range(4):
            for m in range(3):
                vin[3 * e + m] = P4[e, m]
        for m in range(3):
            vin[12 + m] = n0[m]
        if not deriv:
            edge_crossing_val(vin, X)  # noqa: F821
            for m in range(3):
                V[k, m] = X[m]
            continue
        edge_crossing(vin, X, dX)  # noqa: F821
        for m in range(3):
            V[k, m] = X[m]
        for r in range(3):
            for j in range(nc):
                s = 0.0
                for e in range(4):
                    for m in range(3):
                        s += dX[r, 3 * e + m] * dP4[e, m, j]
                for m in range(3):
                    s += dX[r, 12 + m] * dplane[3 + m, j]
                dV[k, r, j] = s


# Integration cells of an n-gon: itself when n = 3, else the fan (centroid V[n], V[k],
# V[k+1]); the centroid and (when deriv) its derivative are written into V[n], dV[n].
# Returns the number of cells.
def _fan_template(n, V, dV, deriv, cells):  # pragma: no cover
    if n == 3:
        cells[0, 0] = 0
        cells[0, 1] = 1
        cells[0, 2] = 2
        return 1
    # element loops, not array expressions: an array assigned into a slice makes numba
    # compile its shape-mismatch message (string formatting, seconds of first-call JIT)
    for m in range(3):
        s = 0.0
        for k in range(n):
            s += V[k, m] / n
        V[n, m] = s
    if deriv:
        for m in range(dV.shape[1]):
            for j in range(dV.shape[2]):
                s = 0.0
                for k in range(n):
                    s += dV[k, m, j] / n
                dV[n, m, j] = s
    for k in range(n):
        cells[k, 0] = n
        cells[k, 1] = k
        cells[k, 2] = (k + 1) % n
    return n


# The template below is ordinary Python: the generator substitutes the upper-case names
# (facet types and their node counts) and emits one numba function per facet-type pair.
# AFFINE (tri3 on tri3): both back projections along n0 are affine in the point, so the parametric
# coordinates of a Gauss point and their derivatives are the barycentric combinations of
# those of its cell's vertices. The derivative chain then runs once per clip-polygon
# vertex (and the centroid), and the point-moment derivatives are summed per vertex,
# E_v = sum_g z_gv dpv_g, before one product with the vertex derivatives.
def _pair_moments_template(xs, xm, nvert, kind, va, vb, gp, gw, need, val, jac):  # pragma: no cover
    ks = SLAVE_NODES  # noqa: F821
    km = MASTER_NODES  # noqa: F821
    nc = 3 * (ks + km)
    nv = ks * ks + ks + ks * Q_COLUMNS  # noqa: F821
    c = np.empty(6)
    dcs = np.empty((6, 3 * ks))
    dplane = np.zeros((6, nc))
    V = np.empty((9, 3))
    dV = np.empty((9, 3, nc))
    # work arrays of the clip vertices: p, dp, P4, dP4, vin, X, dX
    w3 = (np.empty(3), np.empty((3, 9)), np.empty((4, 3)), np.empty((4, 3, nc)), np.empty(15),
          np.empty(3), np.empty((3, 15)))  # fmt: skip
    cv = np.empty(12)
    Jc = np.empty(1)
    dJc = np.empty((1, 9))
    dJ = np.empty(nc)
    xg = np.empty(3)
    dxg = np.empty((3, nc))
    xis = np.empty(3)
    dxis = np.empty((3, nc))
    xim = np.empty(3)
    dxim = np.empty((3, nc))
    qv = np.empty((9, 4))
    dqv = np.empty((9, 4, nc))
    E = np.empty((9, nv, 4))
    S = np.empty(nv)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    q = np.empty(5)
    pv = np.empty(nv)
    dpv = np.empty((nv, 5))
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    rhs = np.empty((3, nc))
    for i in range(xs.shape[0]):
        if not need[i]:
            continue
        val[i] = 0.0
        jac[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        PLANE(xs[i], c, dcs)  # noqa: F821
        dplane[:] = 0.0
        for m in range(dcs.shape[0]):
            for j in range(3 * ks):
                dplane[m, j] = dcs[m, j]
        n0 = c[3:6]
        CLIP_VERTICES(  # noqa: F821
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, dplane, True, V, dV, w3
        )
        ncell = _fan(n, V, dV, True, cells)  # noqa: F821
        if AFFINE:  # noqa: F821
            # parametric coordinates of the polygon vertices and the centroid on both
            # facets and their derivatives; a Gauss point takes their barycentric mean
            nvtx = n if n == 3 else n + 1
            for v in range(nvtx):
                BACK_PROJECT_SLAVE(  # noqa: F821
                    xs[i], 0, n0, V[v], dV[v], dplane, True, xis, dxis, Ns, dNs, Aw, rhs
                )
                BACK_PROJECT_MASTER(  # noqa: F821
                    xm[i], 3 * ks, n0, V[v], dV[v], dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                qv[v, 0] = xis[0]
                qv[v, 1] = xis[1]
                qv[v, 2] = xim[0]
                qv[v, 3] = xim[1]
                for j in range(nc):
                    dqv[v, 0, j] = dxis[0, j]
                    dqv[v, 1, j] = dxis[1, j]
                    dqv[v, 2, j] = dxim[0, j]
                    dqv[v, 3, j] = dxim[1, j]
                E[v] = 0.0
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian(cv, Jc, dJc)  # noqa: F821
            for j in range(nc):
                s = 0.0
                for a in range(3):
                    for m in range(3):
                        s += dJc[0, 3 * a + m] * dV[cells[ce, a], m, j]
                dJ[j] = s
            S[:] = 0.0
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                if AFFINE:  # noqa: F821
                    for m in range(4):
                        q[m] = 0.0
                        for a in range(3):
                            q[m] += z[a] * qv[cells[ce, a], m]
                    q[4] = gw[g] * Jc[0]
                    POINT_MOMENTS(q, pv, dpv)  # noqa: F821
                    for r in range(nv):
                        val[i, r] += pv[r]
                        S[r] += dpv[r, 4] * gw[g]
                        for a in range(3):
                            for m in range(4):
                                E[cells[ce, a], r, m] += z[a] * dpv[r, m]
                    continue
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                    for j in range(nc):
                        s = 0.0
                        for a in range(3):
                            s += z[a] * dV[cells[ce, a], m, j]
                        dxg[m, j] = s
                BACK_PROJECT_SLAVE(xs[i], 0, n0, xg, dxg, dplane, True, xis, dxis, Ns, dNs, Aw, rhs)  # noqa: F821
                BACK_PROJECT_MASTER(  # noqa: F821
                    xm[i], 3 * ks, n0, xg, dxg, dplane, True, xim, dxim, Nm, dNm, Aw, rhs
                )
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                POINT_MOMENTS(q, pv, dpv)  # noqa: F821
                for r in range(nv):
                    val[i, r] += pv[r]
                    for j in range(nc):
                        jac[i, r, j] += (
                            dpv[r, 0] * dxis[0, j] + dpv[r, 1] * dxis[1, j]
                            + dpv[r, 2] * dxim[0, j] + dpv[r, 3] * dxim[1, j]
                            + dpv[r, 4] * gw[g] * dJ[j]
                        )  # fmt: skip
            if AFFINE:  # noqa: F821
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += S[r] * dJ[j]
        if AFFINE:  # noqa: F821
            for v in range(nvtx):
                for r in range(nv):
                    for j in range(nc):
                        jac[i, r, j] += (
                            E[v, r, 0] * dqv[v, 0, j] + E[v, r, 1] * dqv[v, 1, j]
                            + E[v, r, 2] * dqv[v, 2, j] + E[v, r, 3] * dqv[v, 3, j]
                        )  # fmt: skip


# The values of the pairs without derivatives: the same integration with the value-only
# leaves. On a tri3 facet the back projection along n0 is affine, (xi, eta, alpha) =
# F^-1 (xg - x_1) with F = [x_2 - x_1, x_3 - x_1, n0], so F is inverted once per pair.
def _pair_values_template(xs, xm, nvert, kind, va, vb, gp, gw, skip, val):  # pragma: no cover
    ks = SLAVE_NODES  # noqa: F821
    km = MASTER_NODES  # noqa: F821
    nv = ks * ks + ks + ks * Q_COLUMNS  # noqa: F821
    c = np.empty(6)
    V = np.empty((9, 3))
    # work arrays of the clip vertices (derivative slots of size one, never written)
    w3 = (np.empty(3), np.empty((3, 1)), np.empty((4, 3)), np.empty((4, 3, 1)), np.empty(15),
          np.empty(3), np.empty((3, 1)))  # fmt: skip
    no_dplane = np.empty((6, 1))
    no_dV = np.empty((9, 3, 1))
    cv = np.empty(12)
    Jc = np.empty(1)
    xg = np.empty(3)
    xis = np.empty(3)
    xim = np.empty(3)
    Ns = np.empty(ks)
    dNs = np.empty((ks, 2))
    Nm = np.empty(km)
    dNm = np.empty((km, 2))
    Fs = np.empty((3, 3))
    Fm = np.empty((3, 3))
    q = np.empty(5)
    pv = np.empty(nv)
    cells = np.empty((8, 3), np.int64)
    Aw = np.empty((3, 3))
    for i in range(xs.shape[0]):
        if skip[i]:
            continue
        val[i] = 0.0
        n = nvert[i]
        if n < 3:
            continue
        PLANE_VAL(xs[i], c)  # noqa: F821
        n0 = c[3:6]
        CLIP_VERTICES(  # noqa: F821
            xs[i], xm[i], n, kind[i], va[i], vb[i], c, no_dplane, False, V, no_dV, w3
        )
        ncell = _fan(n, V, no_dV, False, cells)  # noqa: F821
        FRAME_SLAVE(xs[i], n0, Fs)  # noqa: F821
        FRAME_MASTER(xm[i], n0, Fm)  # noqa: F821
        for ce in range(ncell):
            for a in range(3):
                for m in range(3):
                    cv[3 * a + m] = V[cells[ce, a], m]
            for m in range(3):
                cv[9 + m] = n0[m]
            cell_jacobian_val(cv, Jc)  # noqa: F821
            for g in range(gw.shape[0]):
                z = (1.0 - gp[g, 0] - gp[g, 1], gp[g, 0], gp[g, 1])
                for m in range(3):
                    xg[m] = 0.0
                    for a in range(3):
                        xg[m] += z[a] * V[cells[ce, a], m]
                POINT_SLAVE(xs[i], n0, Fs, xg, xis, Ns, dNs, Aw)  # noqa: F821
                POINT_MASTER(xm[i], n0, Fm, xg, xim, Nm, dNm, Aw)  # noqa: F821
                q[0] = xis[0]
                q[1] = xis[1]
                q[2] = xim[0]
                q[3] = xim[1]
                q[4] = gw[g] * Jc[0]
                POINT_MOMENTS_VAL(q, pv)  # noqa: F821
                for r in range(nv):
                    val[i, r] += pv[r]


# tri3: F^-1, F = [x_2 - x_1, x_3 - x_1, n0] (columns); the point is F^-1 (xg - x_1).
def _affine_frame_template(x, n0, F):  # pragma: no cover
    for m in range(3):
        F[m, 0] = x[3 + m] - x[m]
        F[m, 1] = x[6 + m] - x[m]
        F[m, 2] = n0[m]
    _inverse3(F)  # noqa: F821


def _affine_point_template(x, n0, F, xg, out, N, dN, A):  # pragma: no cover
    r0 = xg[0] - x[0]
    r1 = xg[1] - x[1]
    r2 = xg[2] - x[2]
    for m in range(3):
        out[m] = F[m, 0] * r0 + F[m, 1] * r1 + F[m, 2] * r2


# quad4: no frame; the point is the Newton back projection without derivatives.
def _bilinear_frame_template(x, n0, F):  # pragma: no cover
    pass


def _bilinear_point_template(x, n0, F, xg, out, N, dN, A):  # pragma: no cover
    # without derivatives the back projection reads none of dxg, dplane, dout and rhs;
    # the work matrix A stands in for them
    _back_project_quad4(x, 0, n0, xg, A, A, False, out, A, N, dN, A, A)  # noqa: F821


# Solve sum_i N_i(xi) x_i + alpha n0 = xg for (xi, eta, alpha) by Newton, and its derivative
# by the implicit function theorem. A (3, 3) and rhs (3, nc) are work arrays.
def _back_project_template(x, col, n0, xg, dxg, dplane, deriv, out, dout, N, dN, A, rhs):  # noqa: E501  # pragma: no cover
    k = FACET_NODES  # noqa: F821
    out[0] = XI0  # noqa: F821
    out[1] = XI0  # noqa: F821
    out[2] = 0.0
    for _ in range(30):
        SHAPE(out[:2], N, dN)  # noqa: F821
        r0 = out[2] * n0[0] - xg[0]
        r1 = out[2] * n0[1] - xg[1]
        r2 = out[2] * n0[2] - xg[2]
        for m in range(3):
            a0 = 0.0
            a1 = 0.0
            for a in range(k):
                a0 += dN[a, 0] * x[3 * a + m]
                a1 += dN[a, 1] * x[3 * a + m]
            A[m, 0] = a0
            A[m, 1] = a1
            A[m, 2] = n0[m]
        for a in range(k):
            r0 += N[a] * x[3 * a]
            r1 += N[a] * x[3 * a + 1]
            r2 += N[a] * x[3 * a + 2]
        _inverse3(A)  # noqa: F821
        step = 0.0
        for m in range(3):
            d = A[m, 0] * r0 + A[m, 1] * r1 + A[m, 2] * r2
            out[m] -= d
            step = max(step, abs(d))
        if step <= 1e-15:
            break
    if not deriv:
        return
    SHAPE(out[:2], N, dN)  # noqa: F821
    for m in range(3):
        a0 = 0.0
        a1 = 0.0
        for a in range(k):
            a0 += dN[a, 0] * x[3 * a + m]
            a1 += dN[a, 1] * x[3 * a + m]
        A[m, 0] = a0
        A[m, 1] = a1
        A[m, 2] = n0[m]
    _inverse3(A)  # noqa: F821
    nc = dxg.shape[1]
    for m in range(3):
        for j in range(nc):
            rhs[m, j] = out[2] * dplane[3 + m, j] - dxg[m, j]
        for a in range(k):
            rhs[m, col + 3 * a + m] += N[a]
    for m in range(3):
        for j in range(nc):
            dout[m, j] = -(A[m, 0] * rhs[0, j] + A[m, 1] * rhs[1, j] + A[m, 2] * rhs[2, j])


# In-place inverse of a 3 x 3 matrix (adjugate over determinant).
def _inverse3_template(A):  # pragma: no cover
    c00 = A[1, 1] * A[2, 2] - A[1, 2] * A[2, 1]
    c01 = A[0, 2] * A[2, 1] - A[0, 1] * A[2, 2]
    c02 = A[0, 1] * A[1, 2] - A[0, 2] * A[1, 1]
    c10 = A[1, 2] * A[2, 0] - A[1, 0] * A[2, 2]
    c11 = A[0, 0] * A[2, 2] - A[0, 2] * A[2, 0]
    c12 = A[0, 2] * A[1, 0] - A[0, 0] * A[1, 2]
    c20 = A[1, 0] * A[2, 1] - A[1, 1] * A[2, 0]
    c21 = A[0, 1] * A[2, 0] - A[0, 0] * A[2, 1]
    c22 = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
    det = A[0, 0] * c00 + A[0, 1] * c10 + A[0, 2] * c20
    A[0, 0], A[0, 1], A[0, 2] = c00 / det, c01 / det, c02 / det
    A[1, 0], A[1, 1], A[1, 2] = c10 / det, c11 / det, c12 / det
    A[2, 0], A[2, 1], A[2, 2] = c20 / det, c21 / det, c22 / det


def _instantiate(fn, name: str, subs: dict[str, str], doc: str, inline: bool = False,
                 nogil: bool = False) -> str:  # fmt: skip
    src = textwrap.dedent(inspect.getsource(fn))
    src = src.replace("  # noqa: E501", "").replace("  # pragma: no cover", "")
    src = src.replace(fn.__name__, name, 1).replace("  # noqa: F821", "")
    for key, value in subs.items():
        src = src.replace(key, value)
    head, body = src.split("\n", 1)
    if inline:
        deco = '@numba.njit(cache=True, inline="always")'
    else:
        # nogil: the pair drivers run on row blocks in parallel threads
        deco = "@numba.njit(cache=True, nogil=True)" if nogil else "@numba.njit(cache=True)"
    return f'{deco}\n{head}\n    """{doc}"""\n{body}\n'


def drivers() -> str:
    out = [_instantiate(_inverse3_template, "_inverse3", {}, "In-place inverse of a 3 x 3 matrix.")]
    fan_doc = "Cells of a clip polygon (itself or its fan)."
    out.append(_instantiate(_fan_template, "_fan", {}, fan_doc, inline=True))
    for f, k in FACETS.items():
        out.append(
            _instantiate(
                _back_project_template,
                f"_back_project_{f}",
                {
                    "SHAPE": f"shape_{f}",
                    "XI0": "1.0 / 3.0" if k == 3 else "0.0",
                    "FACET_NODES": str(k),
                },  # fmt: skip
                f"Back projection of a point along n0 onto a {f} facet: (xi, eta, alpha) and "
                "(when deriv) their derivative w.r.t. the pair coordinates.",
            )
        )
    out.append(_instantiate(_affine_frame_template, "_frame_tri3", {},
                            "F^-1 of a tri3 facet, F = [x_2 - x_1, x_3 - x_1, n0]."))  # fmt: skip
    out.append(_instantiate(_affine_point_template, "_point_tri3", {},
                            "(xi, eta, alpha) = F^-1 (xg - x_1) on a tri3 facet."))  # fmt: skip
    out.append(_instantiate(_bilinear_frame_template, "_frame_quad4", {},
                            "No frame on a quad4 facet (not affine)."))  # fmt: skip
    out.append(_instantiate(_bilinear_point_template, "_point_quad4", {},
                            "(xi, eta, alpha) of xg on a quad4 facet, by Newton."))  # fmt: skip
    for s, ks in FACETS.items():
        for m, km in FACETS.items():
            pair = f"{s} slave / {m} master"
            common = {
                "CLIP_VERTICES": f"_clip_vertices_{s}_{m}",
                "SLAVE_NODES": str(ks),
                "MASTER_NODES": str(km),
                "Q_COLUMNS": str(km),
            }
            moments = {
                "PLANE": f"plane_{s}",
                "AFFINE": str(ks == km == 3),
                "POINT_MOMENTS": f"point_moments_{s}_{m}",
                "BACK_PROJECT_SLAVE": f"_back_project_{s}",
                "BACK_PROJECT_MASTER": f"_back_project_{m}",
            }
            values = {
                "PLANE_VAL": f"plane_{s}_val",
                "POINT_MOMENTS_VAL": f"point_moments_{s}_{m}_val",
                "FRAME_SLAVE": f"_frame_{s}",
                "FRAME_MASTER": f"_frame_{m}",
                "POINT_SLAVE": f"_point_{s}",
                "POINT_MASTER": f"_point_{m}",
            }
            out += [
                _instantiate(
                    _clip_vertices_template, f"_clip_vertices_{s}_{m}", common,
                    f"Clip-polygon vertices of a {pair} pair on the auxiliary plane and (when "
                    "deriv) their derivatives.", inline=True,
                ),
                _instantiate(
                    _pair_moments_template, f"pair_moments_{s}_{m}", {**common, **moments},
                    f"Moments Me, De, Q of the {pair} pairs with need[i] on their clip "
                    "polygons (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) "
                    "facet coordinates (jac: (n, nv, nc)); other rows untouched.", nogil=True,
                ),
                _instantiate(
                    _pair_values_template, f"pair_values_{s}_{m}", {**common, **values},
                    f"Moments Me, De, Q of the {pair} pairs with skip[i] False (val: (n, nv); "
                    "other rows untouched), without derivatives.", nogil=True,
                ),
            ]  # fmt: skip
    return "\n\n".join(out)


def generate() -> dict[str, str]:
    """Return ``{filename: text}`` of the generated modules (nothing is written)."""
    digest = source_hash(Path(__file__), Path(__file__).with_name("_emit.py"))
    ks = kernels()
    return {
        "mortar_facet3.py": render(
            ks, GENERATOR, COMMAND, digest, twin=False, extra=drivers(),
            imports=("import numpy as np",),
        ),
        "mortar_facet3_ref.py": render(ks, GENERATOR, COMMAND, digest, twin=True),
    }  # fmt: skip


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for name, text in generate().items():
        (OUT / name).write_text(text)
        print(f"wrote {OUT / name}")


if __name__ == "__main__":
    main()
