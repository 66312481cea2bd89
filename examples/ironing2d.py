"""Ironing: a stiff round die pressed into a soft slab and dragged along it (plane strain,
finite strain, Coulomb friction), exactly ``benchmarks/ironing2d/SPEC.md``.

What it shows: dual-mortar ALM contact on the current geometry with large sliding (every
slave node crosses some 70 master facets at level 1), compressible Neo-Hookean bodies in
the total-Lagrangian form, and Coulomb friction (``--mu``, 0.3 by default; ``--mu 0`` is
frictionless), solved step by step along the SPEC's load path: the die top pressed down
by 0.5 over t in [0, 1], then moved by (10/14)(t - 1) in x at that depth up to t = 11,
with dt = 0.05 (220 steps).

Outputs per step (SPEC section "Outputs"): t, Fx and Fy, the reaction sums on the die
top (Fy < 0: the die is held down; Fx > 0 while it slides in +x with friction), the
Newton iterations and whether the step converged; and the difference of the die-top and
slab-bottom reactions (global equilibrium). Over the steady window t in [3, 10]: mean Fx,
mean Fy, their ratio, and the oscillations ``Fy_osc`` = (max - min of Fy - q(t)) / |mean
Fy| with q the least-squares quadratic through Fy(t) on the window (``Fx_osc`` likewise;
``*_osc_linear`` with a linear trend), and the Newton iterations min / median / max over
all steps and over the window.

Usage::

    python examples/ironing2d.py                          # built-in level-1 meshes
    python examples/ironing2d.py --mesh ironing2d_L1.msh  # a gmsh file with the SPEC's groups
    python examples/ironing2d.py --level 2 --mu 0 --json out.json --plot forces.png
    python examples/ironing2d.py --mesh ironing2d_L1.msh --smooth-master  # smooth slab top

``time_total_s`` is the wall time of all steps (the set-up of the problem, the first-call
load or compilation of the kernels, every search, segmentation, assembly and linear
solve), without reading the mesh and the imports; ``time_first_step_s`` is that of the
first step alone. Tolerances: the NewtonSettings defaults (force residual 1e-10 of the
step's force scale, correction 1e-6 of the displacement, the sets and slip directions
repeated). A step that does not converge is halved, up to three times
(``NewtonSettings(max_splits=3)``; ``split_steps`` counts them, ``newton_iterations`` then
sums the sub-steps' iterations): every reported point is one of the SPEC's step ends.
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

E_DIE, E_SLAB, NU = 6896.0, 689.6, 0.32
DEPTH = 0.5
SPEED = 10.0 / 14.0
DT = 0.05
T_END = 11.0
WINDOW = (3.0, 10.0)


def u_x(t: float) -> float:
    """Prescribed x-displacement of the die top at pseudo-time t."""
    return 0.0 if t <= 1.0 else SPEED * (t - 1.0)


def u_y(t: float) -> float:
    """Prescribed y-displacement of the die top at pseudo-time t."""
    return -DEPTH * min(t, 1.0)


def step_times(t_end: float = T_END) -> np.ndarray:
    """The step ends 0.05, 0.10, ..., t_end."""
    n = int(round(t_end / DT))
    return np.round(DT * np.arange(1, n + 1), 12)


def load_meshes(mesh: str | None, level: int):
    """(die mesh, slab mesh): the two subdomains of a gmsh file, or the built-in level."""
    if mesh is None:
        return mc.meshing.ironing2d_meshes(level)
    import contextlib
    import io

    import skfem

    with contextlib.redirect_stdout(io.StringIO()):  # meshio prints a blank line
        m = skfem.MeshTri.load(mesh)
    return m.restrict(m.subdomains["die"]), m.restrict(m.subdomains["slab"])


def build_problem(die_mesh, slab_mesh, mu: float, settings=None, smooth_master: bool = False):
    """The SPEC's problem: ``(problem, die, slab)``; ``smooth_master``: the slab's top as
    the smoothed master curve (ContactPair.smooth_master)."""
    die = mc.Solid(die_mesh, material=mc.NeoHookean(E=E_DIE, nu=NU), name="die")
    slab = mc.Solid(slab_mesh, material=mc.NeoHookean(E=E_SLAB, nu=NU), name="slab")
    bcs = [
        mc.DirichletBC(slab, "slab_bottom"),
        mc.DirichletBC(die, "die_top", (0,), 1.0, history=u_x),
        mc.DirichletBC(die, "die_top", (1,), 1.0, history=u_y),
    ]
    pair = mc.ContactPair(slave=(die, "die_contact"), master=(slab, "slab_contact"),
                          friction=mc.Coulomb(mu) if mu > 0 else None,
                          smooth_master=smooth_master)  # fmt: skip
    if settings is None:
        # a step that does not converge is halved (up to 3 times): every reported point
        # stays a step end of the SPEC
        settings = mc.NewtonSettings(geometry="current", normal_variation=True, max_splits=3)
    return mc.ContactProblem([die, slab], [pair], bcs, settings=settings), die, slab


def oscillation(t: np.ndarray, F: np.ndarray, degree: int) -> float:
    """(max - min of F - trend) / |mean F| with the least-squares polynomial trend of
    ``degree`` through F(t)."""
    trend = np.polyval(np.polyfit(t, F, degree), t)
    return float((F - trend).max() - (F - trend).min()) / abs(float(F.mean()))


#: degree of the smooth trend that the jitter measure removes
JITTER_DEGREE = 8


def jitter(t: np.ndarray, F: np.ndarray) -> float:
    """(max - min of F - smooth) / |mean F| about the least-squares polynomial of degree
    ``JITTER_DEGREE`` through F(t) (on t scaled to [-1, 1]): the step-to-step jitter
    without the slow bow beyond a quadratic, which is the same on every mesh (the end of
    the slab comes near from t = 9)."""
    s = (2.0 * t - t.min() - t.max()) / (t.max() - t.min())
    smooth = np.polynomial.legendre.legval(s, np.polynomial.legendre.legfit(s, F, JITTER_DEGREE))
    return float((F - smooth).max() - (F - smooth).min()) / abs(float(F.mean()))


def window_measures(t: np.ndarray, Fx: np.ndarray, Fn: np.ndarray, its: list,
                    normal: str = "Fy") -> dict:  # fmt: skip
    """The SPEC's derived measures over the steady window, of Fx and of the normal force
    ``Fn`` (named ``normal``: Fy in 2D, Fz in 3D)."""
    sel = (t >= WINDOW[0] - 1e-9) & (t <= WINDOW[1] + 1e-9)
    if sel.sum() < 4:
        return {}
    tw, fx, fn = t[sel], Fx[sel], Fn[sel]
    its_w = [i for i, s in zip(its, sel, strict=False) if s]
    n = normal
    return {
        "mean_Fx": float(fx.mean()), f"mean_{n}": float(fn.mean()),
        f"ratio_Fx_{n}": float(fx.mean() / fn.mean()),
        f"{n}_osc": oscillation(tw, fn, 2), "Fx_osc": oscillation(tw, fx, 2),
        f"{n}_osc_linear": oscillation(tw, fn, 1), "Fx_osc_linear": oscillation(tw, fx, 1),
        f"{n}_jitter": jitter(tw, fn), "Fx_jitter": jitter(tw, fx),
        f"Fx_range_over_{n}": float(fx.max() - fx.min()) / abs(float(fn.mean())),
        "newton_window": [min(its_w), statistics.median(its_w), max(its_w)],
    }  # fmt: skip


def run(mesh: str | None, level: int, mu: float, t_end: float, verbose: bool = True,
        smooth_master: bool = False) -> dict:  # fmt: skip
    """All steps of one mesh; the record of the JSON output."""
    die_mesh, slab_mesh = load_meshes(mesh, level)
    t0 = time.perf_counter()
    problem, die, slab = build_problem(die_mesh, slab_mesh, mu, smooth_master=smooth_master)
    top_x = die.boundary_dofs("die_top", (0,))
    top_y = die.boundary_dofs("die_top", (1,))
    off = problem.dof_offset[1]
    bot_x = slab.boundary_dofs("slab_bottom", (0,)) + off
    bot_y = slab.boundary_dofs("slab_bottom", (1,)) + off
    ts, Fx, Fy, its, dF, substeps = [], [], [], [], [], []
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
        fx, fy = float(f[top_x].sum()), float(f[top_y].sum())
        gx, gy = float(f[bot_x].sum()), float(f[bot_y].sum())
        ts.append(float(t))
        Fx.append(fx)
        Fy.append(fy)
        its.append(int(r.newton_iterations))
        substeps.append(int(r.substeps))
        dF.append(float(np.hypot(fx + gx, fy + gy) / max(np.hypot(fx, fy), 1e-300)))
        if verbose:
            print(f"t {t:6.2f}  Fx {fx:10.4f}  Fy {fy:10.4f}  its {its[-1]:2d}  "
                  f"active {int(r.active[0].sum()):3d}", flush=True)  # fmt: skip
    total = time.perf_counter() - t0
    t_arr, fx_arr, fy_arr = np.array(ts), np.array(Fx), np.array(Fy)
    rec = dict(
        mesh=mesh if mesh is not None else f"built-in level {level}", mu=mu,
        smooth_master=smooth_master,
        n_dofs=int(problem.n_dofs), t=ts, Fx=Fx, Fy=Fy, newton_iterations=its,
        converged=converged and len(ts) == len(step_times(t_end)), failure=failure,
        n_steps=len(ts), time_total_s=total, time_first_step_s=t_first,
        newton_all=[min(its), statistics.median(its), max(its)] if its else None,
        equilibrium_max=max(dF) if dF else None,
        substeps=substeps, split_steps=int(sum(k > 1 for k in substeps)),
        tolerances=dict(tol_residual=problem.settings.tol_residual,
                        tol_displacement=problem.settings.tol_displacement),
    )  # fmt: skip
    if its:
        rec.update(window_measures(t_arr, fx_arr, fy_arr, its))
    return rec


def report(rec: dict, normal: str = "Fy") -> None:
    """Print the summary of one record (``normal``: the name of the normal force)."""
    n = normal
    print(f"\n{rec['mesh']}, mu = {rec['mu']}: {rec['n_dofs']} DOFs, {rec['n_steps']} steps, "
          f"converged {rec['converged']}, {rec['time_total_s']:.1f} s "
          f"(first step {rec['time_first_step_s'] or 0:.1f} s)")  # fmt: skip
    if rec.get("failure"):
        print("  failed at", rec["failure"])
    if rec["newton_all"]:
        print("  Newton iterations min/median/max: all steps {} / window {}".format(
            rec["newton_all"], rec.get("newton_window")))  # fmt: skip
        print(f"  |die top + slab bottom reactions| / |F| <= {rec['equilibrium_max']:.1e}; "
              f"steps split: {rec['split_steps']}")  # fmt: skip
    if f"mean_{n}" in rec:
        print(f"  window t in {list(WINDOW)}: mean Fx {rec['mean_Fx']:.4f}, mean {n} "
              f"{rec[f'mean_{n}']:.4f}, Fx/{n} {rec[f'ratio_Fx_{n}']:.4f}; oscillation "
              f"(quadratic trend) {n} {100 * rec[f'{n}_osc']:.3f} %, Fx "
              f"{100 * rec['Fx_osc']:.3f} %; (linear) {n} {100 * rec[f'{n}_osc_linear']:.3f} %, "
              f"Fx {100 * rec['Fx_osc_linear']:.3f} %; jitter about a degree-"
              f"{JITTER_DEGREE} trend {n} {100 * rec[f'{n}_jitter']:.3f} %, Fx "
              f"{100 * rec['Fx_jitter']:.3f} %; (max - min Fx) / |mean {n}| "
              f"{100 * rec[f'Fx_range_over_{n}']:.3f} %")  # fmt: skip


def plot(records: list[dict], path: str, normal: str = "Fy") -> None:
    """Fx and the normal force (``normal``) against t, one line per record."""
    from hertz2d import pyplot, save_figure

    plt = pyplot()
    fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for rec in records:
        label = f"{Path(str(rec['mesh'])).name}, mu = {rec['mu']}"
        axes[0].plot(rec["t"], rec["Fx"], label=label)
        axes[1].plot(rec["t"], rec[normal], label=label)
    axes[0].set_ylabel("Fx (die top)")
    axes[1].set_ylabel(f"{normal} (die top)")
    axes[1].set_xlabel("t")
    for ax in axes:
        ax.axvspan(*WINDOW, color="0.9")
        ax.legend(fontsize=8)
    save_figure(fig, path)


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mesh", nargs="+", help="gmsh .msh files with the SPEC's groups")
    ap.add_argument("--level", type=int, nargs="+", default=[1],
                    help="built-in mesh levels (1: the sizes of the shared L1)")  # fmt: skip
    ap.add_argument("--mu", type=float, default=0.3, help="friction coefficient (0: none)")
    ap.add_argument("--t-end", type=float, default=T_END, help="last step end (SPEC: 11)")
    ap.add_argument("--json", help="write one record per mesh to this file")
    ap.add_argument("--plot", help="save the force history to this image")
    ap.add_argument("--quiet", action="store_true", help="no line per step")
    from hertz2d import add_smoothing_argument

    add_smoothing_argument(ap)
    args = ap.parse_args(argv)
    if args.mu < 0 or not np.isfinite(args.mu):
        ap.error(f"--mu {args.mu}: must be a finite number >= 0")
    runs = [(m, 0) for m in args.mesh] if args.mesh else [(None, k) for k in args.level]
    records = []
    for mesh, level in runs:
        rec = run(mesh, level, args.mu, args.t_end, verbose=not args.quiet,
                  smooth_master=args.smooth_master)  # fmt: skip
        report(rec)
        records.append(rec)
    if args.json:
        Path(args.json).write_text(json.dumps(records, indent=1))
        print(f"wrote {args.json}")
    if args.plot:
        plot(records, args.plot)
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
