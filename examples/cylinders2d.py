"""Two elastic cylinders in contact (plane strain, half model, frictionless).

What it shows: dual-mortar contact between two curved surfaces (a curved master), with its
error against the Hertz solution of two cylinders and its wall time.

Upper cylinder: radius R1 = 10, centre (0, R1), slave arc, its top (y = R1) pushed down by
``--approach``. Lower cylinder: radius R2 (default 20), centre (0, -R2), master arc, its
bottom (y = -R2) fixed. Both have x = 0 as symmetry line. Hertz (plane strain):
``1/R* = 1/R1 + 1/R2``, ``1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2``,
``a = sqrt(4 P R* / (pi E*))``, ``p0 = 2 P / (pi a)``, with P = 2 x the half-model
reaction. The error measures are those of hertz2d (nodal multiplier as nominal pressure;
force-consistent pressure for ``e_*_force``; ``edge`` is the share of e_L2^2 from the
last slave node inside the Hertz zone). The bodies are cut at their centres, which
leaves a modelling error of the Hertz half-space assumption of order a/R.

Usage::

    python examples/cylinders2d.py                   # built-in meshes, 3 levels
    python examples/cylinders2d.py --R2 10 --method penalty --json out.json
"""

from __future__ import annotations

import argparse
import gc
import statistics
import sys
import time
from pathlib import Path

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

import hertz2d  # noqa: E402  (the error measures)

import mortar_contact as mc  # noqa: E402

R1 = 10.0
E = 200000.0
NU = 0.3
LEVELS = {1: 0.25, 2: 0.125, 3: 0.0625}


def build_problem(upper, lower, method: str, approach: float):
    su = mc.Solid(upper, E=E, nu=NU, name="upper")
    sl = mc.Solid(lower, E=E, nu=NU, name="lower")
    bcs = [
        mc.DirichletBC(sl, "low_bottom"),
        mc.DirichletBC(su, "cyl_sym", (0,)),
        mc.DirichletBC(sl, "low_sym", (0,)),
        mc.DirichletBC(su, "cyl_top", (1,), -approach),
    ]
    pair = mc.ContactPair(slave=(su, "cyl_contact"), master=(sl, "low_contact"))
    settings = mc.NewtonSettings(**hertz2d.KINEMATICS)
    return mc.ContactProblem([su, sl], [pair], bcs, method=method, settings=settings), su, sl


def run_level(h_c: float, R2: float, method: str, approach: float, repeat: int,
              vtu: str | None = None) -> dict:  # fmt: skip
    upper, lower = mc.meshing.cylinder_pair_meshes(h_c, R1, R2)
    t0 = time.perf_counter()
    problem, su, sl = build_problem(upper, lower, method, approach)
    result = problem.solve()
    t_first = time.perf_counter() - t0
    times = []
    for _ in range(max(repeat, 1)):
        del problem, result
        gc.collect()
        t0 = time.perf_counter()
        problem, su, sl = build_problem(upper, lower, method, approach)
        result = problem.solve()
        times.append(time.perf_counter() - t0)
    r_eff = 1.0 / (1.0 / R1 + 1.0 / R2)
    e_star = 1.0 / (2.0 * (1.0 - NU**2) / E)
    rec = dict(
        h_c=h_c, R1=R1, R2=R2, method=method, approach=approach,
        n_dofs=int(problem.n_dofs), n_slave_nodes=int(problem.pairs[0].slave.n_nodes),
        newton_iterations=int(result.newton_iterations),
        predictor_passes=int(result.predictor_passes), converged=bool(result.converged),
        time_first_s=t_first, time_solve_s=statistics.median(times),
    )  # fmt: skip
    rec.update(
        hertz2d.line_contact_errors(
            problem, result, (sl, "low_bottom"), (su, "cyl_top"), R1, r_eff, e_star
        )
    )
    rec.update(hertz2d.kinematics_record())
    hertz2d.write_vtu(result, vtu, f"cylinders2d_h{h_c:g}")
    return rec


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--R2", type=float, default=20.0, help="radius of the lower cylinder")
    ap.add_argument("--method", default="alm", choices=["alm", "penalty"])
    ap.add_argument("--approach", type=float, default=0.2)
    ap.add_argument("--levels", type=int, nargs="+", default=sorted(LEVELS))
    ap.add_argument("--repeat", type=int, default=1, help="median of N warm solves")
    ap.add_argument("--json", help="write one record per level to this file")
    ap.add_argument("--vtu", metavar="DIR", help="write each solved level as VTU files to DIR")
    hertz2d.add_kinematics_arguments(ap)
    args = ap.parse_args(argv)
    hertz2d.KINEMATICS.update(geometry=args.geometry, normals=args.normals)
    for name in ("R2", "approach"):
        v = getattr(args, name)
        if not v > 0:
            ap.error(f"--{name} {v}: must be > 0")
    print(f"cylinders2d, R1={R1}, R2={args.R2}, method={args.method}, approach={args.approach}, "
          f"geometry={hertz2d.kinematics_record()['geometry']}, "
          f"normals={hertz2d.kinematics_record()['normals']}")  # fmt: skip
    print(f"{'h_c':>7} {'dofs':>7} {'its(p)':>6} {'t_first':>8} {'t_solve':>8} {'a/R*':>6} "
          f"{hertz2d.ERROR_HEADER} {'dP':>8}")  # fmt: skip
    records = []
    for lvl in args.levels:
        rec = run_level(LEVELS[lvl], args.R2, args.method, args.approach, args.repeat, args.vtu)
        records.append(rec)
        r_eff = 1.0 / (1.0 / R1 + 1.0 / args.R2)
        its = f"{rec['newton_iterations']}({rec['predictor_passes']})"
        print(f"{rec['h_c']:>7.4f} {rec['n_dofs']:>7d} {its:>6} {rec['time_first_s']:>8.3f} "
              f"{rec['time_solve_s']:>8.3f} {rec['a'] / r_eff:>6.3f} "
              f"{hertz2d.error_columns(rec)} {rec['dP_rel']:>8.1e}")  # fmt: skip
    hertz2d.write_records(args.json, records)
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
