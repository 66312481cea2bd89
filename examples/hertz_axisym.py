"""Hertz contact of a sphere on a block as an axisymmetric (r–z) model, frictionless.

What it shows: the axisymmetric route (``mc.Solid(..., axisymmetric=True)``: the hoop
strain in the bulk and the radius in every integral, the mortar ones included) solving the
3D problem of ``hertz3d.py`` on a 2D mesh, with its error against the 3D Hertz solution
and its wall time.

Problem: the body of revolution of ``hertz3d.py`` — the lower half of a sphere (R = 10,
centre on the axis at z = R) on a cylinder of radius and height 40 (the 3D example's block
is a square prism of that size; the contact radius a ≈ 1 is far from either side),
E = 200000, nu = 0.3 for both; u_r = 0 on the axis, the block bottom fixed, the sphere's
top face moved down by ``--approach`` (default 0.1). The meshes are the r–z sections,
``mc.meshing.hertz2d_meshes`` (quarter disc on a rectangle, the contact-zone spacing h_c up
to r = 2, i.e. 2 a) read with x = r, y = z.

Reference (Hertz): with F = 2π × the reaction per radian at the block bottom and
``1/E* = 2 (1 - nu^2)/E``: ``a = (3 F R / (4 E*))^(1/3)``, ``p0 = 3 F / (2 pi a^2)``,
``p(r) = p0 sqrt(1 - r^2/a^2)``. Errors over the slave nodes as in hertz3d:
``e_p0 = |max p_i - p0|/p0``, ``e_L2`` weighted by the nodal areas over r_i <= 1.5 a,
``e_a = |a_h - a|/a`` with a_h the largest r_i with p_i > 1e-8 p0 (so e_a is bounded by
one node spacing, not below it); ``e_a_fit`` the same with the edge of
``p^2 = c (a^2 - r^2)`` through the last two loaded nodes; p_i the nodal multiplier
pressure ``D_jj lam_j / A_j`` (A_j the area per radian of node j).

Usage::

    python examples/hertz_axisym.py                      # levels 4-6 (a/h 34-139), ALM
    python examples/hertz_axisym.py --method mpc --repeat 3 --json out.json
    python examples/hertz_axisym.py --levels 1 2 3 4 --quad

``time_solve_s``: warm wall time of building the problem and solving it (median of
``--repeat``); ``time_first_s``: the first solve in the process.
"""

from __future__ import annotations

import argparse
import gc
import json
import statistics
import sys
import time
from pathlib import Path

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

# hertz2d comes before numpy: it sets one BLAS thread (see there)
import hertz2d  # noqa: E402
import hertz3d  # noqa: E402
import numpy as np  # noqa: E402

import mortar_contact as mc  # noqa: E402

# the problem of hertz3d: its sphere, moduli and approach
R, E, NU, E_STAR = hertz3d.R, hertz3d.E, hertz3d.NU, hertz3d.E_STAR
APPROACH = hertz3d.APPROACH
#: contact-zone cell size h_c of each level (a ≈ 1.02: a / h 4, 8, 16, 33, 65, 130)
LEVELS = {1: 0.25, 2: 0.125, 3: 0.0625, 4: 0.03125, 5: 0.015625, 6: 0.0078125}
#: the meshes keep h_c up to this distance from the first contact point (2 a), then grow
R_FINE = 2.0


def formulation(method: str):
    return {"alm": mc.ALM, "penalty": mc.Penalty, "mpc": mc.MPC}[method]()


def build_problem(h_c: float, method: str, quad: bool = False):
    """The axisymmetric problem on the level of contact-zone size ``h_c``."""
    sphere, block = mc.meshing.hertz2d_meshes(h_c, R, quad, r_fine=R_FINE)
    ss = mc.Solid(sphere, E=E, nu=NU, name="sphere", axisymmetric=True)
    sb = mc.Solid(block, E=E, nu=NU, name="block", axisymmetric=True)
    bcs = [
        mc.DirichletBC(sb, "block_bottom"),
        mc.DirichletBC(ss, "cyl_sym", (0,)),  # the axis: u_r = 0
        mc.DirichletBC(sb, "block_sym", (0,)),
        mc.DirichletBC(ss, "cyl_top", (1,), -APPROACH),
    ]
    pair = mc.ContactPair(slave=(ss, "cyl_contact"), master=(sb, "block_contact"))
    return mc.ContactProblem([ss, sb], [pair], bcs, method=formulation(method)), ss, sb


def hertz_errors(problem, result, ss, sb) -> dict:
    """The 3D Hertz reference from the total force, and the error measures."""
    from mortar_contact.conditions.radial import radial_tributary

    fint = problem.internal_force(result.u)
    bot = sb.boundary_dofs("block_bottom", (1,)) + problem.dof_offset[problem.solids.index(sb)]
    F = 2.0 * np.pi * float(fint[bot].sum())
    a = float((3 * F * R / (4 * E_STAR)) ** (1 / 3))
    p0 = 3 * F / (2 * np.pi * a**2)
    slave = problem.pairs[0].slave
    X = problem.X[problem.surface_nodes(slave)]
    w = radial_tributary(slave.facets, X)
    r = X[:, 0]
    p = result.multipliers[0] * result.weights[0] / w
    p_exact = p0 * np.sqrt(np.clip(1.0 - r**2 / a**2, 0.0, None))
    sel = r <= 1.5 * a
    e_l2 = float(np.sqrt(np.sum(w[sel] * (p[sel] - p_exact[sel]) ** 2)
                         / np.sum(w[sel] * p_exact[sel] ** 2)))  # fmt: skip
    loaded = r[p > 1e-8 * p0]
    a_h = float(loaded.max()) if loaded.size else 0.0
    # the edge of the square root read between the nodes: p^2 = c (a^2 - r^2) through the
    # last two loaded nodes
    order = np.argsort(r)
    on = order[p[order] > 1e-8 * p0][-2:]
    a_fit = a_h
    if on.size == 2 and p[on[0]] > p[on[1]]:
        (r1, r2), (q1, q2) = r[on] ** 2, p[on] ** 2
        a_fit = float(np.sqrt(r2 + q2 * (r2 - r1) / (q1 - q2)))
    h_zone = float(slave.element_sizes(X)[r <= a].mean())
    return dict(F=F, a=a, p0=p0, pmax=float(p.max()), a_h=a_h,
                e_p0=abs(float(p.max()) - p0) / p0, e_L2=e_l2, e_a=abs(a_h - a) / a,
                a_fit=a_fit, e_a_fit=abs(a_fit - a) / a,
                h_zone=h_zone, a_over_h=a / h_zone,
                sum_2pi_wp=2 * np.pi * float(np.sum(w * p)))  # fmt: skip


def _solve(h_c, method, quad):
    t0 = time.perf_counter()
    problem, ss, sb = build_problem(h_c, method, quad)
    result = problem.solve()
    return problem, result, ss, sb, time.perf_counter() - t0


def run_level(level: int, method: str = "alm", repeat: int = 1, quad: bool = False) -> dict:
    """One level: the first solve, ``repeat`` warm ones (median), the errors."""
    h_c = LEVELS[level]
    problem, result, ss, sb, t_first = _solve(h_c, method, quad)
    times = []
    for _ in range(max(repeat, 1)):
        del problem, result, ss, sb  # each warm run without the last factorisation alive
        gc.collect()
        problem, result, ss, sb, t = _solve(h_c, method, quad)
        times.append(t)
    rec = dict(level=level, h_c=h_c, method=method, kind="quad" if quad else "tri",
               n_dofs=int(problem.n_dofs), n_slave_nodes=int(result.multipliers[0].size),
               newton_iterations=int(result.newton_iterations),
               converged=bool(result.converged), linear_solver=result.linear_solver,
               time_first_s=t_first, time_solve_s=statistics.median(times),
               repeat=max(repeat, 1))  # fmt: skip
    rec.update(hertz_errors(problem, result, ss, sb))
    return rec


def main(argv=None) -> list[dict]:
    global APPROACH
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--levels", type=int, nargs="+", default=[4, 5, 6], choices=sorted(LEVELS))
    ap.add_argument("--method", default="alm", choices=["alm", "penalty", "mpc"])
    ap.add_argument("--quad", action="store_true", help="Q1 quadrilaterals")
    ap.add_argument("--approach", type=float, default=APPROACH)
    ap.add_argument("--repeat", type=int, default=1, help="median of N warm solves")
    ap.add_argument("--json", help="write one record per level to this file")
    args = ap.parse_args(argv)
    APPROACH = args.approach
    print(f"hertz_axisym, method={args.method}, approach d={APPROACH}, "
          f"OPENBLAS_NUM_THREADS={hertz2d.BLAS_THREADS}")  # fmt: skip
    print(f"{'level':>5} {'dofs':>7} {'a/h':>5} {'its':>3} {'t_first':>8} {'t_solve':>8} "
          f"{'e_p0':>7} {'e_a':>7} {'e_a_fit':>7} {'e_L2':>7}")  # fmt: skip
    records = []
    for level in args.levels:
        rec = run_level(level, args.method, args.repeat, args.quad)
        records.append(rec)
        print(f"{level:>5d} {rec['n_dofs']:>7d} {rec['a_over_h']:>5.1f} "
              f"{rec['newton_iterations']:>3d} {rec['time_first_s']:>8.3f} "
              f"{rec['time_solve_s']:>8.3f} {100 * rec['e_p0']:>6.2f}% "
              f"{100 * rec['e_a']:>6.2f}% {100 * rec['e_a_fit']:>6.2f}% "
              f"{100 * rec['e_L2']:>6.2f}%")  # fmt: skip
    print("errors against the 3D Hertz solution of the total force F = 2π × the reaction "
          "per radian; times in s (t_solve: median of warm solves)")  # fmt: skip
    if args.json:
        Path(args.json).write_text(json.dumps(records, indent=1))
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
