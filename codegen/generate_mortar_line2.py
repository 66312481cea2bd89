"""Derive the 2D (line2 on line2) dual-mortar kernels with sympy and emit them.

Run from the repository root::

    python -m codegen.generate_mortar_line2

Three kernels are derived, each with its exact derivatives:

``line2_pair_moments``
    For one slave segment ``s1 s2`` and one master segment ``m1 m2`` (current coordinates),
    the master nodes are projected onto the slave line along the slave segment normal,

    .. math:: \\xi_l = 2\\,(x_{m_l} - x_{s_1})\\cdot(x_{s_2} - x_{s_1}) / L^2 - 1,

    the overlap in slave parametric space is ``[xi_a, xi_b]``; each end is a slave node
    (``-1`` or ``1``) or a projected master node, selected by 0/1 case flags, so that the
    variation of the integration domain is part of the derivative. With the master
    coordinate :math:`\\eta(\\xi) = (2\\xi - \\xi_1 - \\xi_2)/(\\xi_2 - \\xi_1)` (affine,
    because both segments are straight), the pair moments

    .. math::
        M^e_{ij} = \\tfrac{L}{2}\\int_{\\xi_a}^{\\xi_b} N_i N_j\\,d\\xi,\\quad
        D^e_j = \\tfrac{L}{2}\\int_{\\xi_a}^{\\xi_b} N_j\\,d\\xi,\\quad
        Q_{il} = \\tfrac{L}{2}\\int_{\\xi_a}^{\\xi_b} N_i\\,\\hat N_l(\\eta(\\xi))\\,d\\xi

    are integrated exactly, and differentiated with respect to the eight coordinates.

``line2_dual_coefficients``
    The dual (biorthogonal) basis of a slave element, :math:`\\Phi = A N` with
    :math:`A = D^e (M^e)^{-1}` (Popp et al. 2010, eq. 25), from the moments summed over
    all pairs of the element, and :math:`\\partial A/\\partial(M^e, D^e)`.

``line2_nodal_normal``
    The nodal normal of a slave node from its (up to two) adjacent segments, each unit
    normal weighted with the inverse segment length (exact to second order for nodes on a
    circle) times a weight :math:`w_s` (the covered fraction of the segment, see
    :mod:`mortar_contact.conditions.normals`),
    :math:`n = v/|v|,\\ v = \\sum_s w_s u_s / L_s`, and its derivatives with respect to
    the coordinates and to the weights.
"""

from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path

import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from codegen._emit import Kernel, render, source_hash

GENERATOR = "codegen/generate_mortar_line2.py"
COMMAND = "python -m codegen.generate_mortar_line2"
ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "src" / "mortar_contact" / "conditions" / "_generated"


def _syms(prefix: str, n: int) -> list[sp.Symbol]:
    return list(sp.symbols(f"{prefix}0:{n}", real=True))


@dataclass
class PairGeometry:
    """The projection of a master segment onto a slave segment, as kernel steps.

    ``inter`` = (L, xi1, xi2, xia, xib): the slave length, the slave coordinates of the
    projected master nodes and the overlap ends selected by the case flags; ``steps``
    assigns them and their gradients with respect to the eight coordinates ``(s1, s2, m1,
    m2)``; :meth:`chain` differentiates expressions of the intermediates by the chain rule.
    """

    xs: list
    xm: list
    case: list
    inter: tuple
    steps: list
    grads: dict

    def chain(self, exprs: list) -> dict:
        """``{(r, k): d exprs[r] / d coordinate k}`` through the intermediates."""
        jac = {}
        for r, e in enumerate(exprs):
            parts = [(v, sp.diff(e, v)) for v in self.inter]
            for k in range(8):
                jac[(r, k)] = sp.Add(*[p * self.grads[v][k] for v, p in parts if p != 0])
        return jac


def pair_geometry() -> PairGeometry:
    xs = _syms("s", 4)
    xm = _syms("m", 4)
    ka1, ka2, kb1, kb2 = sp.symbols("ka1 ka2 kb1 kb2", real=True)
    coords = xs + xm
    s1 = sp.Matrix(xs[0:2])
    s2 = sp.Matrix(xs[2:4])
    m1 = sp.Matrix(xm[0:2])
    m2 = sp.Matrix(xm[2:4])
    d = s2 - s1
    L2e = d.dot(d)
    # Intermediates kept as named symbols (chain rule below keeps the code small).
    L, xi1, xi2, xia, xib = sp.symbols("L xi1 xi2 xia xib", real=True)
    defs = {
        L: sp.sqrt(L2e),
        xi1: 2 * (m1 - s1).dot(d) / L2e - 1,
        xi2: 2 * (m2 - s1).dot(d) / L2e - 1,
    }
    defs[xia] = -(1 - ka1 - ka2) + ka1 * xi1 + ka2 * xi2
    defs[xib] = (1 - kb1 - kb2) + kb1 * xi1 + kb2 * xi2
    # Gradients of the intermediates with respect to the 8 coordinates.
    steps = []
    grads = {}
    base = [L, xi1, xi2]
    for v in base:
        steps.append((v, defs[v]))
    for v in base:
        gv = []
        for k, c in enumerate(coords):
            g = sp.Symbol(f"d{v.name}_{k}", real=True)
            steps.append((g, sp.diff(defs[v], c)))
            gv.append(g)
        grads[v] = gv
    for v in (xia, xib):
        steps.append((v, defs[v]))
        gv = []
        for k in range(8):
            g = sp.Symbol(f"d{v.name}_{k}", real=True)
            steps.append(
                (g, sp.diff(defs[v], xi1) * grads[xi1][k] + sp.diff(defs[v], xi2) * grads[xi2][k])
            )
            gv.append(g)
        grads[v] = gv
    return PairGeometry(xs, xm, [ka1, ka2, kb1, kb2], (L, xi1, xi2, xia, xib), steps, grads)


def pair_moments() -> Kernel:
    g = pair_geometry()
    L, xi1, xi2, xia, xib = g.inter
    xi = sp.Symbol("xi", real=True)
    N = [(1 - xi) / 2, (1 + xi) / 2]
    eta = (2 * xi - xi1 - xi2) / (xi2 - xi1)
    NM = [(1 - eta) / 2, (1 + eta) / 2]

    def integral(f):
        return sp.factor(sp.integrate(sp.expand(L / 2 * f), (xi, xia, xib)))

    vals = [
        integral(N[0] * N[0]),
        integral(N[0] * N[1]),
        integral(N[1] * N[1]),
        integral(N[0]),
        integral(N[1]),
        integral(N[0] * NM[0]),
        integral(N[0] * NM[1]),
        integral(N[1] * NM[0]),
        integral(N[1] * NM[1]),
    ]
    val = {(r,): e for r, e in enumerate(vals)}
    return Kernel(
        name="line2_pair_moments",
        doc=(
            "Moments Me(11,12,22), De(1,2), Q(11,12,21,22) of one slave/master segment pair "
            "and their derivatives w.r.t. (s1, s2, m1, m2)."
        ),
        inputs=[("xs", g.xs), ("xm", g.xm), ("case", g.case)],
        outputs=[("val", (9,), val), ("jac", (9, 8), g.chain(vals))],
        steps=g.steps,
    )


def dual_coefficients() -> Kernel:
    m11, m12, m22, d1, d2 = sp.symbols("me11 me12 me22 de1 de2", real=True)
    Me = sp.Matrix([[m11, m12], [m12, m22]])
    A = sp.diag(d1, d2) * Me.inv()
    A = A.applyfunc(sp.factor)
    args = [m11, m12, m22, d1, d2]
    entries = [A[0, 0], A[0, 1], A[1, 0], A[1, 1]]
    out = {(r,): e for r, e in enumerate(entries)}
    jac = {
        (r, k): sp.factor(sp.diff(e, a)) for r, e in enumerate(entries) for k, a in enumerate(args)
    }
    return Kernel(
        name="line2_dual_coefficients",
        doc=(
            "Dual coefficients A = De Me^-1 (row-major) of a line2 slave element and "
            "dA/d(Me11, Me12, Me22, De1, De2)."
        ),
        inputs=[("me", args)],
        outputs=[("a", (4,), out), ("da", (4, 5), jac)],
    )


def nodal_normal() -> Kernel:
    x = _syms("x", 6)
    hp, hn = sp.symbols("hp hn", real=True)
    p, c, q = sp.Matrix(x[0:2]), sp.Matrix(x[2:4]), sp.Matrix(x[4:6])

    def weighted_unit_normal(a, b):
        t = b - a
        l2 = t.dot(t)
        return sp.Matrix([t[1], -t[0]]) / l2  # (unit normal) / length

    v = hp * weighted_unit_normal(p, c) + hn * weighted_unit_normal(c, q)
    vx, vy, nv = sp.symbols("vx vy nv", real=True)
    steps = [(vx, v[0]), (vy, v[1])]
    dv = []
    for k, s in enumerate(x):
        gx = sp.Symbol(f"dvx_{k}", real=True)
        gy = sp.Symbol(f"dvy_{k}", real=True)
        steps += [(gx, sp.diff(v[0], s)), (gy, sp.diff(v[1], s))]
        dv.append((gx, gy))
    steps.append((nv, sp.sqrt(vx**2 + vy**2)))
    n = [vx / nv, vy / nv]
    # the weights enter v linearly: dv/dw_k is the k-th weighted segment normal
    up = weighted_unit_normal(p, c)
    un = weighted_unit_normal(c, q)
    out = {(0,): n[0], (1,): n[1]}
    jac = {}
    jac_w = {}
    for r, e in enumerate(n):
        ex, ey = (
            sp.diff(e, vx) + sp.diff(e, nv) * vx / nv,
            sp.diff(e, vy) + sp.diff(e, nv) * vy / nv,
        )
        for k in range(6):
            jac[(r, k)] = ex * dv[k][0] + ey * dv[k][1]
        for k, u in enumerate((up, un)):
            jac_w[(r, k)] = ex * u[0] + ey * u[1]
    return Kernel(
        name="line2_nodal_normal",
        doc=(
            "Unit nodal normal from the segments (prev, node) and (node, next), each unit "
            "normal weighted by w/length, and its derivatives w.r.t. (prev, node, next) and "
            "w."
        ),
        inputs=[("x", x), ("w", [hp, hn])],
        outputs=[("n", (2,), out), ("dn", (2, 6), jac), ("dnw", (2, 2), jac_w)],
        steps=steps,
    )


def kernels() -> list[Kernel]:
    return [pair_moments(), dual_coefficients(), nodal_normal()]


def generate() -> dict[str, str]:
    """Return ``{filename: text}`` of the generated modules (nothing is written)."""
    digest = source_hash(Path(__file__), Path(__file__).with_name("_emit.py"))
    ks = kernels()
    return {
        "mortar_line2.py": render(ks, GENERATOR, COMMAND, digest, twin=False),
        "mortar_line2_ref.py": render(ks, GENERATOR, COMMAND, digest, twin=True),
    }


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for name, text in generate().items():
        (OUT / name).write_text(text)
        print(f"wrote {OUT / name}")


if __name__ == "__main__":
    main()
