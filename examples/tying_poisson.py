"""Poisson on a square cut into two non-matching scikit-fem meshes, tied by dual mortar.

What it shows: ``mortar_contact.tying`` on a plain scikit-fem problem (no contact, no
elasticity): the tied solution converges at the rate of a conforming mesh, and the tied
solve costs about what the conforming one does.

Problem: :math:`-\\Delta u = f` on :math:`[0, 1]^2`, :math:`u = 0` on the boundary, with
the exact solution :math:`u = \\sin(\\pi x)\\sin(2\\pi y) + x y (1 - x)(1 - y)`; with
n = 2^(level + 1) the left half :math:`[0, 0.5] \\times [0, 1]` in ``2 n`` x ``4 n`` cells
(slave), the right half in ``3 n`` x ``6 n`` (master), so the interface nodes never match.
``e_L2`` and ``e_H1`` are the L2 norm and the H1 seminorm of :math:`u_h - u` over both
parts, relative to those of u; ``*_conforming`` the same on one uniform mesh of the square
with the slave's cell size.

Usage::

    python examples/tying_poisson.py                 # levels 1 2 3 (triangles)
    python examples/tying_poisson.py --quad --levels 1 2 3 4 --json out.json

``time_solve_s`` is the warm wall time of assembling both parts, the tie (search,
segmentation, D and M), the condensation and the sparse solve (median of ``--repeat``);
``time_conforming_s`` the same for the conforming mesh.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import numpy as np
import scipy.sparse as sp


def exact(x, y):
    return np.sin(np.pi * x) * np.sin(2 * np.pi * y) + x * y * (1 - x) * (1 - y)


def exact_grad(x, y):
    ux = np.pi * np.cos(np.pi * x) * np.sin(2 * np.pi * y) + y * (1 - y) * (1 - 2 * x)
    uy = 2 * np.pi * np.sin(np.pi * x) * np.cos(2 * np.pi * y) + x * (1 - x) * (1 - 2 * y)
    return ux, uy


def source(x, y):
    smooth = 5 * np.pi**2 * np.sin(np.pi * x) * np.sin(2 * np.pi * y)
    return smooth + 2 * (x * (1 - x) + y * (1 - y))


def _mesh(x0, x1, nx, ny, quad):
    import skfem

    cls = skfem.MeshQuad if quad else skfem.MeshTri
    m = cls.init_tensor(np.linspace(x0, x1, nx + 1), np.linspace(0.0, 1.0, ny + 1))
    return m.with_boundaries({"left": lambda x: np.isclose(x[0], x0),
                              "right": lambda x: np.isclose(x[0], x1)})  # fmt: skip


def _system(basis):
    import skfem
    from skfem.models.poisson import laplace

    @skfem.LinearForm
    def load(v, w):
        return source(w.x[0], w.x[1]) * v

    return laplace.assemble(basis), load.assemble(basis)


def errors(bases, u_parts) -> tuple[float, float]:
    """Relative L2 norm and H1 seminorm of u_h - u over the parts."""
    import skfem

    @skfem.Functional
    def l2(w):
        return (w.uh - exact(w.x[0], w.x[1])) ** 2

    @skfem.Functional
    def h1(w):
        gx, gy = exact_grad(w.x[0], w.x[1])
        return (w.uh.grad[0] - gx) ** 2 + (w.uh.grad[1] - gy) ** 2

    @skfem.Functional
    def n_l2(w):
        return exact(w.x[0], w.x[1]) ** 2

    @skfem.Functional
    def n_h1(w):
        gx, gy = exact_grad(w.x[0], w.x[1])
        return gx**2 + gy**2

    e0 = e1 = n0 = n1 = 0.0
    for b, u in zip(bases, u_parts, strict=True):
        e0 += l2.assemble(b, uh=b.interpolate(u))
        e1 += h1.assemble(b, uh=b.interpolate(u))
        n0 += n_l2.assemble(b)
        n1 += n_h1.assemble(b)
    return float(np.sqrt(e0 / n0)), float(np.sqrt(e1 / n1))


def _outer(basis, interface: str) -> np.ndarray:
    """The DOFs of the outer boundary: all boundary DOFs off the interface, and the
    interface's two end nodes (y = 0 and y = 1)."""
    face = basis.get_dofs(interface).all()
    y = basis.doflocs[1, face]
    ends = face[np.isclose(y, 0.0) | np.isclose(y, 1.0)]
    return np.union1d(np.setdiff1d(basis.get_dofs().all(), face), ends)


def solve_tied(n: int, quad: bool):
    import skfem

    from mortar_contact import tying

    e = skfem.ElementQuad1() if quad else skfem.ElementTriP1()
    ba = skfem.Basis(_mesh(0.0, 0.5, 2 * n, 4 * n, quad), e, intorder=4)
    bb = skfem.Basis(_mesh(0.5, 1.0, 3 * n, 6 * n, quad), e, intorder=4)
    Ka, fa = _system(ba)
    Kb, fb = _system(bb)
    # the outer boundary (u = 0), with the interface's two end nodes on the slave side
    da, db = _outer(ba, "right"), _outer(bb, "left")
    tie = tying.mortar_tie(ba, "right", bb, "left", fixed=da)
    A, b = tie.condense(sp.block_diag([Ka, Kb]).tocsr(), np.concatenate([fa, fb]))
    D = tie.reduce(np.concatenate([da, ba.N + db]))
    y = skfem.solve(*skfem.condense(A, b, D=D))
    u = tie.expand(y)
    return (ba, bb), (u[: ba.N], u[ba.N :]), int(A.shape[0])


def solve_conforming(n: int, quad: bool):
    import skfem

    e = skfem.ElementQuad1() if quad else skfem.ElementTriP1()
    basis = skfem.Basis(_mesh(0.0, 1.0, 4 * n, 4 * n, quad), e, intorder=4)
    K, f = _system(basis)
    u = skfem.solve(*skfem.condense(K, f, D=basis.get_dofs().all()))
    return (basis,), (u,), int(basis.N)


def run_level(level: int, quad: bool, repeat: int) -> dict:
    n = 2 ** (level + 1)
    rec = dict(level=level, n=n, quad=quad)
    for key, fn in (("", solve_tied), ("_conforming", solve_conforming)):
        fn(n, quad)  # first call: imports
        times = []
        for _ in range(max(repeat, 1)):
            t0 = time.perf_counter()
            bases, parts, n_dofs = fn(n, quad)
            times.append(time.perf_counter() - t0)
        e_l2, e_h1 = errors(bases, parts)
        rec[f"e_L2{key}"], rec[f"e_H1{key}"] = e_l2, e_h1
        rec["n_dofs" if not key else "n_dofs_conforming"] = n_dofs
        rec["time_solve_s" if not key else "time_conforming_s"] = statistics.median(times)
    return rec


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--quad", action="store_true", help="Q1 quadrilaterals instead of P1 triangles")
    ap.add_argument("--repeat", type=int, default=3, help="median of N warm solves")
    ap.add_argument("--json", help="write one record per level to this file")
    args = ap.parse_args(argv)
    if any(k < 1 for k in args.levels):
        ap.error(f"--levels {args.levels}: every level must be >= 1")
    print(f"tying_poisson ({'Q1' if args.quad else 'P1'}); errors relative; times in s")
    print(f"{'level':>5} {'dofs':>7} {'e_L2':>9} {'e_H1':>9} {'t_solve':>8} | {'dofs_c':>7} "
          f"{'e_L2_c':>9} {'e_H1_c':>9} {'t_conf':>8}")  # fmt: skip
    records = []
    for level in args.levels:
        r = run_level(level, args.quad, args.repeat)
        records.append(r)
        print(f"{level:>5} {r['n_dofs']:>7} {r['e_L2']:>9.3e} {r['e_H1']:>9.3e} "
              f"{r['time_solve_s']:>8.3f} | {r['n_dofs_conforming']:>7} "
              f"{r['e_L2_conforming']:>9.3e} {r['e_H1_conforming']:>9.3e} "
              f"{r['time_conforming_s']:>8.3f}")  # fmt: skip
    for a, b in zip(records, records[1:], strict=False):
        keys = ("e_L2", "e_H1", "e_L2_conforming", "e_H1_conforming")
        rates = [np.log2(a[k] / b[k]) for k in keys]
        print(
            f"rates {a['level']}->{b['level']}: L2 {rates[0]:.2f}, H1 {rates[1]:.2f} "
            f"(conforming {rates[2]:.2f}, {rates[3]:.2f})"
        )
    if args.json:
        with open(args.json, "w") as f:
            json.dump(records, f, indent=1)
        print(f"wrote {args.json}")
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
