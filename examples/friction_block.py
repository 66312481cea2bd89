"""An elastic block pressed onto a base and dragged along it: stick, then gross slip.

What it shows: Coulomb friction with dual multipliers (geometrically linear kinematics)
through a load history, with its error against the exact slip reaction T = mu N and its
wall time.

A flat block (1 x 0.2 in 2D, 1 x 1 x 0.2 in 3D; E = 1000, nu = 0.3, free sides, Q1 / hex
elements) lies on a stiff base (E = 1e5, the lower half; P1 triangles / tetrahedra in 2D,
hexahedra in 3D; non-matching meshes). In [0, 1] a pressure p = 7 on the block's top
presses it down; in [1, 2] the top is moved along x by ``--slide`` (0.5) in ``--steps``
steps (held in y in 3D). The contact first sticks; once the tangential reaction reaches
mu N the block slides, and once the sliding is steady T = mu N exactly
(``e_slip = (T - mu N)/(mu N)`` of the last step). In 3D the block's lateral expansion
(nu > 0) makes the edges slip a little sideways at first, which leaves T below mu N by
7.7e-4 (mu = 2) after a slide of 0.05 and by 3e-12 after 0.5. Each record holds the
reactions of every step, the Newton (active-set) iterations per step and the wall time of
the whole history.

Usage::

    python examples/friction_block.py                       # 2D, mu = 0.1 0.5 1 2
    python examples/friction_block.py --dim 3 --mu 0.3 --json out.json
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import skfem

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

import hertz2d  # noqa: E402  (the JSON and VTU writers)

import mortar_contact as mc  # noqa: E402

E, NU, PRESSURE, HEIGHT = 1000.0, 0.3, 7.0, 0.2


def _named(mesh, z0: float, z1: float):
    return mesh.with_boundaries({
        "bottom": lambda x: np.isclose(x[-1], z0), "top": lambda x: np.isclose(x[-1], z1),
    })  # fmt: skip


def meshes(dim: int):
    """(base, block): non-matching meshes of the base [0, 1]^(d-1) x [-1, 0] and the
    block [0, 1]^(d-1) x [0, HEIGHT]."""
    if dim == 2:
        base = skfem.MeshTri.init_tensor(np.linspace(0, 1, 6), np.linspace(-1, 0, 4))
        block = skfem.MeshQuad.init_tensor(np.linspace(0, 1, 5), np.linspace(0, HEIGHT, 3))
    else:
        g = np.linspace(0, 1, 4)
        base = skfem.MeshHex.init_tensor(g, g, np.linspace(-1, 0, 4))
        g = np.linspace(0, 1, 3)
        block = skfem.MeshHex.init_tensor(g, g, np.linspace(0, HEIGHT, 2))
    return _named(base, -1.0, 0.0), _named(block, 0.0, HEIGHT)


def build_problem(dim: int, mu: float, slide: float = 0.05, nu: float = NU,
                  pushed_first: bool = True, method: str = "alm") -> mc.ContactProblem:  # fmt: skip
    """The pressed block (``pushed_first``: pushed in [0, 1], slid in [1, 2]; else both at
    once, in proportion to the pseudo-time)."""
    base, block = meshes(dim)
    lo = mc.Solid(base, E=100 * E, nu=nu, name="base")
    up = mc.Solid(block, E=E, nu=nu, name="block")
    push = mc.Ramp(0.0, 1.0) if pushed_first else None
    drag = mc.Ramp(1.0, 2.0) if pushed_first else None
    bcs = [mc.DirichletBC(lo, "bottom"), mc.DirichletBC(up, "top", (0,), slide, history=drag)]
    if dim == 3:
        bcs.append(mc.DirichletBC(up, "top", (1,), 0.0))
    p = (0.0, -PRESSURE) if dim == 2 else (0.0, 0.0, -PRESSURE)
    return mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"), friction=mc.Coulomb(mu))],
        dirichlet=bcs,
        loads=[mc.TractionLoad(up, "top", p, history=push)],
        method=method,
    )


def run(dim: int, mu: float, steps: int, slide: float, repeat: int, vtu: str | None,
        method: str = "alm") -> dict:  # fmt: skip
    times = [1.0] + list(1.0 + np.arange(1, steps + 1) / steps)
    t0 = time.perf_counter()
    results = build_problem(dim, mu, slide, method=method).solve_history(times)
    t_first = time.perf_counter() - t0
    warm = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        build_problem(dim, mu, slide, method=method).solve_history(times)
        warm.append(time.perf_counter() - t0)
    reactions = [r.contact[0].resultant for r in results]
    T = [float(-f[0]) for f in reactions]
    N = [float(f[-1]) for f in reactions]
    last = results[-1].contact[0]
    hertz2d.write_vtu(results[-1], vtu, f"friction_block_{dim}d_mu{mu:g}")
    return dict(
        dim=dim, mu=mu, method=method, N=N[-1], T=T[-1], e_slip=(T[-1] - mu * N[-1]) / (mu * N[-1]),
        T_steps=T, N_steps=N, times=times,
        stick_steps=[int(r.contact[0].stick.sum()) for r in results],
        gross_slip=bool(last.active.any() and not last.stick[last.active].any()),
        newton_iterations=[int(r.newton_iterations) for r in results], converged=True,
        time_first_s=t_first, time_solve_s=statistics.median(warm) if warm else t_first,
        n_dofs=int(sum(s.n_dofs for s in results[-1].solids)),
    )  # fmt: skip


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dim", type=int, default=2, choices=[2, 3])
    ap.add_argument("--mu", type=float, nargs="+", default=[0.1, 0.5, 1.0, 2.0])
    ap.add_argument("--method", default="alm", choices=["alm", "penalty"],
                    help="ALM (exact stick) or penalty (regularised stick)")  # fmt: skip
    ap.add_argument("--steps", type=int, default=10, help="sliding steps in [1, 2]")
    ap.add_argument("--slide", type=float, default=0.5, help="motion of the top along x")
    ap.add_argument("--repeat", type=int, default=3, help="median of N warm histories")
    ap.add_argument("--json", help="write one record per mu to this file")
    ap.add_argument("--vtu", metavar="DIR", help="write the last step as VTU files to DIR")
    ap.add_argument("--plot", metavar="FILE.png", help="T / (mu N) against the slide (matplotlib)")
    args = ap.parse_args(argv)
    for name in ("steps",):
        if getattr(args, name) < 1:
            ap.error(f"--{name} {getattr(args, name)}: must be >= 1")
    if not all(np.isfinite(m) and m >= 0 for m in args.mu):
        ap.error(f"--mu {args.mu}: must be finite numbers >= 0")
    print(f"friction_block, dim={args.dim}, method={args.method}, pressure={PRESSURE}, "
          f"slide={args.slide} in "
          f"{args.steps} steps (pushed in [0, 1], slid in [1, 2])")  # fmt: skip
    print(f"{'mu':>5} {'dofs':>6} {'N':>9} {'T':>9} {'e_slip':>9} {'slip':>5} "
          f"{'its per step':>24} {'t_first':>8} {'t_solve':>8}")  # fmt: skip
    records = []
    for mu in args.mu:
        rec = run(args.dim, mu, args.steps, args.slide, args.repeat, args.vtu, args.method)
        records.append(rec)
        its = ",".join(str(k) for k in rec["newton_iterations"])
        print(f"{mu:>5g} {rec['n_dofs']:>6d} {rec['N']:>9.5g} {rec['T']:>9.5g} "
              f"{rec['e_slip']:>9.1e} {'yes' if rec['gross_slip'] else 'no':>5} {its:>24} "
              f"{rec['time_first_s']:>8.3f} {rec['time_solve_s']:>8.3f}")  # fmt: skip
    print(
        "e_slip = (T - mu N) / (mu N) at the last step; slip: every active node slips "
        "there; its: active-set iterations of each step (push, then the sliding steps); "
        "times in s for the whole history (t_solve: median of warm runs)"
    )
    hertz2d.write_records(args.json, records)
    if args.plot:
        plot_history(args.plot, records, args.slide)
    return records


def plot_history(path: str, records: list[dict], slide: float) -> None:
    """``--plot``: the friction force over mu times the normal force at every step,
    against the motion of the top (stick, then gross slip at 1)."""
    plt = hertz2d.pyplot()
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for rec in records:
        moved = [slide * max(t - 1.0, 0.0) for t in rec["times"]]
        ratio = [T / (rec["mu"] * N) if rec["mu"] > 0 else 0.0
                 for T, N in zip(rec["T_steps"], rec["N_steps"], strict=True)]  # fmt: skip
        ax.plot(moved, ratio, "o-", ms=3, label=f"mu = {rec['mu']:g}")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xlabel("motion of the top along x")
    ax.set_ylabel("T / (mu N)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    hertz2d.save_figure(fig, path)


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
