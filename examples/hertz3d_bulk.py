"""Bulk-element floor of the hertz3d pressure: the block indented by the Hertz
displacement, without any contact code.

What it shows: how well the bulk elements alone reproduce the Hertz pressure as nodal
reactions. The top face of the hertz3d block is given, on the nodes with r < a, the
vertical displacement of a half-space under a rigid sphere,
``u_z = -(d - r^2 / (2 R))`` with ``d = a^2 / R`` (a = 1, R = 10); the other top nodes
are free, the symmetry planes are rollers, the bottom is fixed. The half-space answer is
``p(r) = p0 sqrt(1 - r^2/a^2)``, ``p0 = 2 E' a / (pi R)``, ``E' = E / (1 - nu^2)``.
The nodal pressure is the reaction ``-f_z,i / A_i`` (A_i the nodal area), the quantity a
dual multiplier pressure represents.

The finite block makes every node read high by about the same amount, so the table gives
the mean error relative to p0 of two groups of nodes with r < 0.8 a, the nodes on the
symmetry planes and the others, and their spread. A bulk discretisation without a
directional bias gives two equal means; the difference of the two is the mesh-pattern
error that a contact solution on the same mesh inherits. ``e_L2`` is hertz3d's measure of
these nodal pressures against the half-space p(r): what the bulk elements alone leave.

Usage::

    python examples/hertz3d_bulk.py                   # tet and hex, h_c 0.25 0.125 0.0625
    python examples/hertz3d_bulk.py --h 0.125 --kind tet --json out.json
    python examples/hertz3d_bulk.py --mesh hertz3d_gmsh_h0.1.msh   # the block of a gmsh file
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

import hertz2d  # noqa: E402  (the record writer)

import mortar_contact as mc  # noqa: E402

E, NU, R, A = 200000.0, 0.3, 10.0, 1.0


def indent(h_c: float, kind: str, core: float = 2.0, growth: float = 1.5, mesh=None,
           vtu: str | None = None) -> dict:  # fmt: skip
    """Solve the displacement-driven indentation of the block (built-in, or ``mesh``
    with the hertz3d boundary names); nodal reaction errors. ``vtu``: a directory to write
    the indented block to (with its nodal reaction pressure)."""
    import pyamg

    if mesh is None:
        _, mesh = mc.meshing3d.hertz3d_meshes(h_c, kind, core=core, growth=growth)
    t0 = time.perf_counter()
    solid = mc.Solid(mesh, E=E, nu=NU, name="block")
    K = solid.stiffness().tocsr()
    nd = solid.node_dofs
    X = mesh.p.T
    surface = mc.Surface(solid, "block_contact")
    top = surface.nodes
    r = np.hypot(X[top, 0], X[top, 1])
    loaded = top[r < A]
    u = np.zeros(solid.n_dofs)
    u[nd[loaded, 2]] = -(A**2 / R - (X[loaded, 0] ** 2 + X[loaded, 1] ** 2) / (2 * R))
    tol = 1e-9 * R
    fixed = np.unique(np.concatenate([
        nd[loaded, 2],
        nd[np.abs(X[:, 2] + 40.0) < tol].ravel(),
        nd[np.abs(X[:, 0]) < tol, 0],
        nd[np.abs(X[:, 1]) < tol, 1],
    ]))  # fmt: skip
    free = np.setdiff1d(np.arange(solid.n_dofs), fixed)
    Kff = K[free][:, free].tocsr()
    b = -(K[free][:, fixed] @ u[fixed])
    # rigid-body modes of the block as the near-null space
    B = np.zeros((solid.n_dofs, 6))
    for c in range(3):
        B[nd[:, c], c] = 1.0
    for k, (i, j) in enumerate(((0, 1), (1, 2), (2, 0))):
        B[nd[:, i], 3 + k] = -X[:, j]
        B[nd[:, j], 3 + k] = X[:, i]
    ml = pyamg.smoothed_aggregation_solver(Kff, B=B[free], coarse_solver="splu")
    residuals: list[float] = []
    u[free] = ml.solve(b, tol=1e-11, accel="cg", residuals=residuals, maxiter=1000)
    t_solve = time.perf_counter() - t0
    f = K @ u
    w = surface.tributary_areas(X[top])
    w_of = dict(zip(top.tolist(), w.tolist(), strict=True))
    area = np.array([w_of[i] for i in loaded.tolist()])
    p_h = -f[nd[loaded, 2]] / area
    if vtu:
        pressure = np.zeros(solid.n_nodes)
        pressure[loaded] = p_h
        path = mc.io.write_solid(Path(vtu) / f"bulk_{kind}_h{h_c:g}.vtu", solid, u,
                                 {"reaction_pressure": pressure})  # fmt: skip
        print(f"wrote {path}")
    rl = np.hypot(X[loaded, 0], X[loaded, 1])
    p0 = 2.0 * E / (1.0 - NU**2) * A / (np.pi * R)
    err = (p_h - p0 * np.sqrt(1.0 - rl**2 / A**2)) / p0
    plane = (np.abs(X[loaded, 0]) < tol) | (np.abs(X[loaded, 1]) < tol)
    zone = rl < 0.8 * A
    groups = {}
    for name, sel in (("plane", plane & zone), ("inside", ~plane & zone)):
        e = err[sel]
        groups[name] = dict(n=int(sel.sum()), mean=float(e.mean()), std=float(e.std()),
                            min=float(e.min()), max=float(e.max()))  # fmt: skip
    return dict(
        kind=kind, h_c=h_c, n_dofs=int(solid.n_dofs), cg_iterations=len(residuals) - 1,
        time_solve_s=t_solve, plane=groups["plane"], inside=groups["inside"],
        bias=groups["plane"]["mean"] - groups["inside"]["mean"],
        # hertz3d's e_L2 of these nodal pressures (nodes outside r < a carry none, as the
        # Hertz pressure there): the bulk elements' share of a contact solution's e_L2
        e_L2=float(np.sqrt(np.sum(area * err**2) / np.sum(area * (1.0 - rl**2 / A**2)))),
    )  # fmt: skip


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--h", type=float, nargs="+", default=[0.25, 0.125, 0.0625])
    ap.add_argument("--kind", nargs="+", default=["tet", "hex"], choices=["tet", "hex"])
    ap.add_argument("--mesh", nargs="+",
                    help="hertz3d gmsh files (tetrahedra): their block instead")  # fmt: skip
    ap.add_argument("--json", help="write one record per mesh to this file")
    ap.add_argument("--vtu", metavar="DIR", help="write every indented block as VTU to DIR")
    args = ap.parse_args(argv)
    cases = [(kind, h, None) for kind in args.kind for h in args.h]
    if args.mesh:
        cases = [("tet", float("nan"), path) for path in args.mesh]
    names = [kind if path is None else Path(path).name for kind, _, path in cases]
    width = max(4, *(len(n) for n in names))
    print("nodal reaction pressure - Hertz, relative to p0, nodes with r < 0.8 a")
    print(f"{'mesh':>{width}} {'h_c':>7} {'dofs':>7} {'its':>4} {'t_s':>6} {'plane mean':>10} "
          f"{'inside mean':>11} {'inside std':>10} {'inside min..max':>16} "
          f"{'bias':>7} {'e_L2':>6}")  # fmt: skip
    records = []
    for (kind, h, path), name in zip(cases, names, strict=True):
        mesh = None
        if path is not None:
            import skfem

            full = skfem.MeshTet.load(path)
            mesh = full.restrict(full.subdomains["block"])
        rec = indent(h, kind, mesh=mesh, vtu=args.vtu)
        if path is not None:
            rec["mesh"] = str(path)
        records.append(rec)
        pl, ins = rec["plane"], rec["inside"]
        print(f"{name:>{width}} {h:>7g} {rec['n_dofs']:>7d} {rec['cg_iterations']:>4d} "
              f"{rec['time_solve_s']:>6.1f} {100 * pl['mean']:>+9.2f}% "
              f"{100 * ins['mean']:>+10.2f}% {100 * ins['std']:>9.2f}% {100 * ins['min']:>+7.2f}.."
              f"{100 * ins['max']:<+7.2f} {100 * rec['bias']:>+6.2f}% "
              f"{100 * rec['e_L2']:>5.2f}%")  # fmt: skip
    hertz2d.write_records(args.json, records)
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
