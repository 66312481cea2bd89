"""Cattaneo–Mindlin: the Hertz cylinder pressed onto its block, then pulled sideways.

What it shows: Coulomb friction with dual multipliers through a load history (push, then
five sliding steps at fixed depth), with the errors of the pressure, the tangential
traction and the stick/slip boundary against the Cattaneo–Mindlin solution, and the wall
time.

The geometry, materials and meshes are those of hertz2d (R = 10, E = 200000, nu = 0.3 for
both bodies); the half models are mirrored about x = 0 into the full model (the symmetry
lines become interior). The cylinder's top is pushed down by d = 0.3 in [0, 1], then moved
along x by ``delta`` in five steps in [1, 2]. ``delta`` defaults to the value that gives
a tangential reaction Q near ``--q`` mu P (0.048 for mu = 0.2, q = 0.5, scaled with
both).

The push (``--push``): ``frictionless`` (default) presses in one step with the friction
switched off (``mc.Coulomb(mu, history=mc.Step(1.0))``), which is the assumption of the
Cattaneo–Mindlin theory: for equal half-spaces the normal load moves the two surfaces
alike and puts no tangential traction into the contact. The finite bodies here do not
move alike (the cylinder's surface slides over the block's by about a quarter of their
lateral displacement), so ``frictional`` (pressed in ten steps with friction on) locks in
an antisymmetric traction of up to 0.15 mu p0 before the pull, which the theory leaves
out: its ``e_q_L2`` (about 15 %) measures that modelling difference, not the
discretisation.
Reference (equal materials, so no normal-tangential coupling): P and a as in Hertz,
c = a sqrt(1 - Q/(mu P)), q(x) = mu p0 sqrt(1 - x^2/a^2) - (c/a) mu p0 sqrt(1 - x^2/c^2)
for |x| < c and mu p0 sqrt(1 - x^2/a^2) in the slip zone, with the computed P and Q.

Errors: ``e_c`` = |c_h - c| / a with c_h halfway between the outermost sticking slave node
and the next slipping one (mean of both sides); ``e_q_L2`` the tributary-weighted L2
error of the nodal tangential multiplier against q(x) over |x| <= 1.5 a, normalised by
the norm of mu p(x); ``e_L2``, ``e_p0`` those of the pressure as in hertz2d.

Usage::

    python examples/cattaneo2d.py                                  # built-in levels 1-3
    python examples/cattaneo2d.py --mesh hertz2d_L3.msh hertz2d_L4.msh --json out.json
"""

from __future__ import annotations

import argparse
import contextlib
import io
import statistics
import sys
import time
from pathlib import Path

import numpy as np

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

import hertz2d  # noqa: E402  (geometry, materials, writers)

import mortar_contact as mc  # noqa: E402

R, E, NU, APPROACH = hertz2d.R, hertz2d.E, hertz2d.NU, hertz2d.APPROACH
E_STAR = hertz2d.E_STAR
SYMMETRY = ("cyl_sym", "block_sym")
#: sliding steps in [1, 2]
STEPS = 5
#: indentation steps in [0, 1] of each push: frictionless, one step; with friction, ten
#: (each node's slip counts from the step in which it touches, so the surface that comes
#: into contact during a step brings that step's relative tangential motion with it)
PUSH_STEPS = {"frictionless": 1, "frictional": 10}
PUSHES = tuple(PUSH_STEPS)


def full_meshes(source):
    """(cylinder mesh, block mesh or None) of a .msh file or a built-in h_c, mirrored
    about x = 0."""
    if isinstance(source, float):
        cyl, block = mc.meshing.hertz2d_meshes(source)
        return mc.meshing.mirrored(cyl, SYMMETRY), mc.meshing.mirrored(block, SYMMETRY)
    import skfem

    with contextlib.redirect_stdout(io.StringIO()):  # meshio prints a blank line
        mesh = skfem.MeshTri.load(source)
    return mc.meshing.mirrored(mesh, SYMMETRY), None


def friction_law(mu: float, push: str) -> mc.Coulomb:
    """Coulomb friction, switched on after the push when that is ``"frictionless"``."""
    return mc.Coulomb(mu, history=mc.Step(1.0) if push == "frictionless" else None)


def build_problem(cyl, block, mu: float, delta: float, approach: float = APPROACH,
                  push: str = "frictionless"):  # fmt: skip
    solids, sc, sb = hertz2d.body_solids(cyl, block, ("cylinder", "block"), E, NU)
    bcs = [
        mc.DirichletBC(sb, "block_bottom"),
        mc.DirichletBC(sc, "cyl_top", (1,), -approach, history=mc.Ramp(0.0, 1.0)),
        mc.DirichletBC(sc, "cyl_top", (0,), delta, history=mc.Ramp(1.0, 2.0)),
    ]
    pair = mc.ContactPair(slave=(sc, "cyl_contact"), master=(sb, "block_contact"),
                          friction=friction_law(mu, push))  # fmt: skip
    return mc.ContactProblem(solids, [pair], bcs), sc, sb


def history_times(push: str = "frictionless") -> list[float]:
    """The pseudo-times of the history: the push's steps in [0, 1], then STEPS in
    [1, 2]."""
    n = PUSH_STEPS[push]
    return list(np.arange(1, n + 1) / n) + list(1.0 + np.arange(1, STEPS + 1) / STEPS)


def solve_timed(build, times, repeat: int):
    """``(problem, results, first time, median warm time)`` of the history ``times`` of
    the problem that ``build()`` makes (``repeat`` warm runs on new problems)."""
    t0 = time.perf_counter()
    pr = build()
    results = pr.solve_history(times)
    t_first = time.perf_counter() - t0
    warm = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        build().solve_history(times)
        warm.append(time.perf_counter() - t0)
    return pr, results, t_first, statistics.median(warm) if warm else t_first


def traction_errors(c, rho, a: float, p0: float, cs: float, mu: float, Q: float) -> dict:
    """e_q_L2 and e_L2 of the contact state ``c`` against Cattaneo–Mindlin at the
    distances ``rho`` of its slave nodes from the centre (|x| in 2D, r in 3D), weighted by
    their tributary sizes, over rho <= 1.5 a; the friction traction along x is taken
    positive against the pull Q."""
    w = c.tributary
    p_ex = p0 * np.sqrt(np.clip(1.0 - rho**2 / a**2, 0.0, None))
    q_ex = mu * p_ex - (cs / a) * mu * p0 * np.sqrt(np.clip(1.0 - rho**2 / cs**2, 0.0, None))
    q_h = -np.sign(Q) * np.einsum("na,na->n", c.tangential, c.tangents[:, :, 0])
    sel = rho <= 1.5 * a
    e_q = float(np.sqrt(np.sum(w[sel] * (q_h - q_ex)[sel] ** 2)
                        / np.sum(w[sel] * (mu * p_ex[sel]) ** 2)))  # fmt: skip
    e_l2 = float(np.sqrt(np.sum(w[sel] * (c.pressure - p_ex)[sel] ** 2)
                         / np.sum(w[sel] * p_ex[sel] ** 2)))  # fmt: skip
    return dict(e_q_L2=e_q, e_L2=e_l2, e_p0=abs(float(c.pressure.max()) - p0) / p0)


def traction_profile(result, rho: np.ndarray, rec: dict) -> dict:
    """The last step's nodal pressure and friction traction of the active region, over
    p0 and mu p0, against the distance ``rho`` from the centre (|x| or r), with the
    record's a, c: what ``--plot`` draws."""
    c = result.contact[0]
    q = -np.sign(rec["Q"]) * np.einsum("na,na->n", c.tangential, c.tangents[:, :, 0])
    sel = np.abs(rho) <= 1.5 * rec["a"]
    return dict(rho=rho[sel], p=c.pressure[sel] / rec["p0"],
                q=q[sel] / (rec["mu"] * rec["p0"]), stick=(c.stick & c.active)[sel],
                a=rec["a"], c=rec["c"], name=rec["mesh"])  # fmt: skip


def plot_profiles(path: str, profiles: list[dict], signed: bool) -> None:
    """``--plot``: pressure and friction traction of each mesh against Hertz and
    Cattaneo–Mindlin (``signed``: x from -1.5 a to 1.5 a, else r from 0)."""
    plt = hertz2d.pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for pr in profiles:
        a, cs = pr["a"], pr["c"]
        axes[0].plot(pr["rho"] / a, pr["p"], ".", ms=3, label=Path(str(pr["name"])).name)
        axes[1].plot(pr["rho"] / a, pr["q"], ".", ms=3, label=Path(str(pr["name"])).name)
    t = np.linspace(-1.5 if signed else 0.0, 1.5, 601)
    cs = profiles[-1]["c"] / profiles[-1]["a"]
    p_ex = np.sqrt(np.clip(1 - t**2, 0, None))
    axes[0].plot(t, p_ex, "k-", lw=1, label="Hertz")
    axes[1].plot(t, p_ex - cs * np.sqrt(np.clip(1 - t**2 / cs**2, 0, None)), "k-", lw=1,
                 label="Cattaneo-Mindlin")  # fmt: skip
    axes[0].set_ylabel("p / p0")
    axes[1].set_ylabel("q / (mu p0)")
    for ax in axes:
        ax.set_xlabel("x / a" if signed else "r / a")
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
    hertz2d.save_figure(fig, path)


def add_friction_arguments(ap, body: str) -> None:
    """``--mu``, ``--q``, ``--delta``, ``--json``, ``--vtu`` of the Cattaneo examples."""
    ap.add_argument("--mu", type=float, default=0.2)
    ap.add_argument("--q", type=float, default=0.5, help="target Q / (mu P) of the default delta")
    ap.add_argument("--delta", type=float, help=f"sideways motion of the {body}'s top")
    ap.add_argument("--push", default="frictionless", choices=PUSHES,
                    help="press without friction in one step (the theory's assumption), "
                    "or with friction in ten")  # fmt: skip
    ap.add_argument(
        "--geometry",
        default="reference",
        choices=["reference", "current"],
        help="contact kinematics (current: the deformed surfaces, objective slip)",
    )
    ap.add_argument(
        "--normal-variation",
        action="store_true",
        help="with --geometry current: current normals and tangents, linearised",
    )
    ap.add_argument("--json", help="write one record per mesh to this file")
    ap.add_argument("--vtu", metavar="DIR", help="write the last step as VTU files to DIR")
    ap.add_argument("--plot", metavar="FILE.png",
                    help="pressure and friction traction against the analytic ones")  # fmt: skip


def kinematics(args) -> mc.NewtonSettings:
    """The NewtonSettings of ``--geometry`` and ``--normal-variation``."""
    return mc.NewtonSettings(geometry=args.geometry, normal_variation=args.normal_variation)


def with_settings(problem: mc.ContactProblem, settings) -> mc.ContactProblem:
    """``problem`` with ``settings`` (None: its own)."""
    if settings is not None:
        problem.settings = settings
    return problem


def check_friction_arguments(ap, args) -> None:
    if not (np.isfinite(args.mu) and args.mu > 0):
        ap.error(f"--mu {args.mu}: must be a finite number > 0")
    if not (0 < args.q < 1):
        ap.error(f"--q {args.q}: must lie in (0, 1)")
    if args.normal_variation and args.geometry != "current":
        ap.error("--normal-variation needs --geometry current")


def cattaneo_errors(result, mu: float) -> dict:
    """P, Q, a, c and the error measures of the last step (module docstring)."""
    c = result.contact[0]
    P, Q = float(c.resultant[1]), float(c.resultant[0])
    a = float(np.sqrt(4 * P * R / (np.pi * E_STAR)))
    p0 = 2 * P / (np.pi * a)
    ratio = abs(Q) / (mu * P)
    cs = a * np.sqrt(max(1.0 - ratio, 0.0))
    x = c.X[:, 0]
    sel = np.abs(x) <= 1.5 * a
    stick = c.stick & c.active
    edges = []
    for side in (1.0, -1.0):
        xs = side * x
        inner = xs[stick & (xs >= 0)]
        outer = xs[c.active & ~c.stick & (xs > (inner.max() if inner.size else 0.0))]
        if inner.size and outer.size:
            edges.append(0.5 * (inner.max() + outer.min()))
        elif inner.size:
            edges.append(float(inner.max()))
        else:
            edges.append(0.0)
    c_h = float(np.mean(edges))
    h = c.tributary[sel & c.active]
    return dict(
        P=P, Q=Q, Q_over_muP=ratio, a=a, p0=p0, c=cs, c_h=c_h, e_c=abs(c_h - cs) / a,
        h_slave=float(np.median(h)) if h.size else float("nan"),
        **traction_errors(c, np.abs(x), a, p0, cs, mu, Q),
    )  # fmt: skip


def run_case(source, mu: float, delta: float, repeat: int, vtu: str | None, name: str,
             approach: float = APPROACH, push: str = "frictionless",
             settings: mc.NewtonSettings | None = None) -> dict:  # fmt: skip
    cyl, block = full_meshes(source)
    pr, results, t_first, t_warm = solve_timed(
        lambda: with_settings(build_problem(cyl, block, mu, delta, approach, push)[0], settings),
        history_times(push),
        repeat,
    )
    rec = dict(mesh=name, mu=mu, delta=delta, approach=approach, push=push,
               geometry=pr.settings.geometry, normal_variation=pr.settings.normal_variation,
               n_dofs=int(pr.n_dofs),
               newton_iterations=[int(r.newton_iterations) for r in results], converged=True,
               time_first_s=t_first, time_solve_s=t_warm)  # fmt: skip
    rec.update(cattaneo_errors(results[-1], mu))
    rec["time_frictionless_s"] = _frictionless_time(cyl, block, repeat)
    hertz2d.write_vtu(results[-1], vtu, f"cattaneo2d_{Path(str(name)).stem}")
    return rec, traction_profile(results[-1], results[-1].contact[0].X[:, 0], rec)


def _frictionless_time(cyl, block, repeat: int) -> float:
    """Median warm time of the frictionless push (hertz2d's solve) on the same mesh."""
    ts = []
    for _ in range(max(repeat, 1)):
        t0 = time.perf_counter()
        pr, _, _ = build_problem(cyl, block, 0.2, 0.0)
        pr.pairs[0].friction = None
        pr.solve()
        ts.append(time.perf_counter() - t0)
    return statistics.median(ts)


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", nargs="+", help="hertz2d gmsh files (half models, mirrored)")
    ap.add_argument("--levels", type=int, nargs="+", default=[1, 2, 3], help="built-in levels")
    add_friction_arguments(ap, "cylinder")
    ap.add_argument("--approach", type=float, default=APPROACH,
                    help="indentation d of the cylinder's top (0.3 in the benchmark)")  # fmt: skip
    ap.add_argument("--repeat", type=int, default=1, help="median of N warm histories")
    args = ap.parse_args(argv)
    check_friction_arguments(ap, args)
    if not (np.isfinite(args.approach) and args.approach > 0):
        ap.error(f"--approach {args.approach}: must be a finite number > 0")
    # Q grows with the normal load: delta scales with mu, q and (roughly) the approach
    scale = (args.mu / 0.2) * (args.q / 0.5) * (args.approach / APPROACH)
    delta = args.delta if args.delta is not None else 0.048 * scale
    if args.mesh:
        cases = [(p, p) for p in args.mesh]
    else:
        cases = [(hertz2d.LEVELS[k], f"builtin-L{k} (h_c={hertz2d.LEVELS[k]})")
                 for k in args.levels]  # fmt: skip
    n_steps = PUSH_STEPS[args.push] + STEPS
    print(f"cattaneo2d, mu={args.mu}, d={args.approach} ({args.push} push in "
          f"{PUSH_STEPS[args.push]}), delta={delta:.4g} in {STEPS} steps")  # fmt: skip
    print(f"{'mesh':>26} {'dofs':>7} {'Q/muP':>6} {'its per step':>14} {'t_solve':>8} "
          f"{'t/step/t_nofric':>15} {'e_c':>6} {'c_h/h':>6} {'e_q_L2':>7} {'e_L2':>7} "
          f"{'e_p0':>7}")  # fmt: skip
    records, profiles = [], []
    for source, name in cases:
        rec, profile = run_case(source, args.mu, delta, args.repeat, args.vtu, str(name),
                                args.approach, args.push, kinematics(args))  # fmt: skip
        records.append(rec)
        profiles.append(profile)
        its = ",".join(str(k) for k in rec["newton_iterations"])
        per_step = rec["time_solve_s"] / n_steps / rec["time_frictionless_s"]
        print(f"{Path(str(name)).name:>26} {rec['n_dofs']:>7d} {rec['Q_over_muP']:>6.3f} "
              f"{its:>14} {rec['time_solve_s']:>8.3f} {per_step:>15.2f} {rec['e_c']:>6.3f} "
              f"{abs(rec['c_h'] - rec['c']) / rec['h_slave']:>6.2f} "
              f"{100 * rec['e_q_L2']:>6.2f}% {100 * rec['e_L2']:>6.2f}% "
              f"{100 * rec['e_p0']:>6.2f}%")  # fmt: skip
    print(
        "e_c = |c_h - c|/a (c_h/h: the same in slave element sizes); e_q_L2: tangential "
        "traction against Cattaneo-Mindlin, normalised by mu p; its: active-set "
        "iterations of the push and of each sliding step; t_solve: the whole history (s); "
        "t/step/t_nofric: time per step over the frictionless solve of the same mesh"
    )
    hertz2d.write_records(args.json, records)
    if args.plot:
        plot_profiles(args.plot, profiles, signed=True)
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
