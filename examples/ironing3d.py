"""Ironing in 3D: the 2D SPEC (``benchmarks/ironing2d/SPEC.md``) made 3D, half model.

The slab [0, 12] x [0, 4] x [0, 4] with its bottom fixed; the die a lower half ball of
radius 1 centred 1 above the slab top at (2, 2), with a cylinder of radius 1 and height 1
on it (the 3D analogue of the 2D die's half disc and block), whose top face is moved: down
by 0.5 over t in [0, 1], then along x by (10/14)(t - 1) up to t = 11 (7.143), dt = 0.05;
compressible Neo-Hookean bodies with the SPEC's E and nu, Coulomb friction mu = 0.3
(``--mu``). The model is the half y <= 2 with the symmetry plane y = 2 (its normal
displacement held on both bodies); forces are reported for the full model (twice the
half's).

Outputs as in examples/ironing2d.py: per step t, Fx, Fy (zero by symmetry), Fz (Fz < 0:
the die is held down), Newton iterations; over the window t in [3, 10] the means and the
oscillations of Fx and Fz about their quadratic trends (``Fz_osc``, ``Fx_osc``).

Usage::

    python examples/ironing3d.py                  # level 1 (tetrahedra)
    python examples/ironing3d.py --level 2 --json out.json --plot f.png
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from pathlib import Path

if "OPENBLAS_NUM_THREADS" not in os.environ and "numpy" not in sys.modules:
    os.environ["OPENBLAS_NUM_THREADS"] = "1"

import numpy as np  # noqa: E402

import mortar_contact as mc  # noqa: E402

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

from ironing2d import (  # noqa: E402  (the SPEC's materials, load path and measures)
    E_DIE,
    E_SLAB,
    NU,
    T_END,
    plot,
    report,
    step_times,
    u_x,
    u_y,
    window_measures,
)


def build_problem(die_mesh, slab_mesh, mu: float, settings=None, smooth_master: bool = False):
    """The half model: ``(problem, die, slab)``; ``smooth_master``: the slab's top as the
    smoothed master surface (ContactPair.smooth_master)."""
    die = mc.Solid(die_mesh, material=mc.NeoHookean(E=E_DIE, nu=NU), name="die")
    slab = mc.Solid(slab_mesh, material=mc.NeoHookean(E=E_SLAB, nu=NU), name="slab")
    bcs = [
        mc.DirichletBC(slab, "slab_bottom"),
        mc.DirichletBC(slab, "slab_sym", (1,)),
        mc.DirichletBC(die, "die_sym", (1,)),
        mc.DirichletBC(die, "die_top", (0,), 1.0, history=u_x),
        mc.DirichletBC(die, "die_top", (1,), 0.0),
        mc.DirichletBC(die, "die_top", (2,), 1.0, history=u_y),
    ]
    pair = mc.ContactPair(slave=(die, "die_contact"), master=(slab, "slab_contact"),
                          friction=mc.Coulomb(mu) if mu > 0 else None,
                          smooth_master=smooth_master)  # fmt: skip
    if settings is None:
        settings = mc.NewtonSettings(geometry="current", normal_variation=True, max_splits=3)
    return mc.ContactProblem([die, slab], [pair], bcs, settings=settings), die, slab


def run(level: int, kind: str, mu: float, t_end: float, verbose: bool = True,
        smooth_master: bool = False) -> dict:  # fmt: skip
    """All steps; the record of the JSON output."""
    die_mesh, slab_mesh = mc.meshing3d.ironing3d_meshes(level, kind)
    t0 = time.perf_counter()
    problem, die, slab = build_problem(die_mesh, slab_mesh, mu, smooth_master=smooth_master)
    top = [die.boundary_dofs("die_top", (c,)) for c in range(3)]
    off = problem.dof_offset[1]
    bottom = [slab.boundary_dofs("slab_bottom", (c,)) + off for c in range(3)]
    ts, F, its, dF, substeps = [], [], [], [], []
    converged, failure, t_first = True, None, None
    for t in step_times(t_end):
        try:
            r = problem.solve(float(t))
        except mc.ConvergenceError as exc:
            converged, failure = False, f"t = {t:.2f}: {exc}"
            break
        if t_first is None:
            t_first = time.perf_counter() - t0
        f = problem.internal_force(r.u)
        # the full model: twice the half's x and z reactions (y is zero by symmetry)
        Ft = np.array([2.0 * f[top[0]].sum(), 0.0, 2.0 * f[top[2]].sum()])
        Fb = np.array([2.0 * f[bottom[0]].sum(), 0.0, 2.0 * f[bottom[2]].sum()])
        ts.append(float(t))
        F.append(Ft.tolist())
        its.append(int(r.newton_iterations))
        substeps.append(int(r.substeps))
        dF.append(float(np.linalg.norm(Ft + Fb) / max(np.linalg.norm(Ft), 1e-300)))
        if verbose:
            print(f"t {t:6.2f}  Fx {Ft[0]:10.4f}  Fz {Ft[2]:10.4f}  its {its[-1]:2d}  "
                  f"active {int(r.active[0].sum()):4d}", flush=True)  # fmt: skip
    total = time.perf_counter() - t0
    F = np.array(F).reshape(-1, 3)
    rec = dict(
        mesh=f"built-in level {level} ({kind})", mu=mu, n_dofs=int(problem.n_dofs),
        smooth_master=smooth_master,
        t=ts, Fx=F[:, 0].tolist(), Fy=F[:, 1].tolist(), Fz=F[:, 2].tolist(),
        newton_iterations=its, converged=converged and len(ts) == len(step_times(t_end)),
        failure=failure, n_steps=len(ts), time_total_s=total, time_first_step_s=t_first,
        newton_all=[min(its), statistics.median(its), max(its)] if its else None,
        equilibrium_max=max(dF) if dF else None, substeps=substeps,
        split_steps=int(sum(k > 1 for k in substeps)),
    )  # fmt: skip
    if its:
        rec.update(window_measures(np.array(ts), F[:, 0], F[:, 2], its, normal="Fz"))
    return rec


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--level", type=int, nargs="+", default=[1], help="built-in mesh levels")
    ap.add_argument("--kind", default="tet", choices=["tet", "hex"],
                    help="tetrahedra (default) or hexahedra")  # fmt: skip
    ap.add_argument("--mu", type=float, default=0.3, help="friction coefficient (0: none)")
    ap.add_argument("--t-end", type=float, default=T_END, help="last step end (11)")
    ap.add_argument("--json", help="write one record per level to this file")
    ap.add_argument("--plot", help="save the force history to this image")
    ap.add_argument("--quiet", action="store_true", help="no line per step")
    from hertz2d import add_smoothing_argument

    add_smoothing_argument(ap)
    args = ap.parse_args(argv)
    if args.mu < 0 or not np.isfinite(args.mu):
        ap.error(f"--mu {args.mu}: must be a finite number >= 0")
    records = []
    for level in args.level:
        rec = run(level, args.kind, args.mu, args.t_end, verbose=not args.quiet,
                  smooth_master=args.smooth_master)  # fmt: skip
        report(rec, normal="Fz")
        records.append(rec)
    if args.json:
        Path(args.json).write_text(json.dumps(records, indent=1))
        print(f"wrote {args.json}")
    if args.plot:
        plot(records, args.plot, normal="Fz")
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
