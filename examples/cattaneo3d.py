"""Cattaneo–Mindlin in 3D: the Hertz sphere pressed onto its block, then pulled sideways.

What it shows: Coulomb friction with dual multipliers in 3D through a load history, with
the errors of the stick radius and the tangential traction against Cattaneo–Mindlin, and
the wall time.

The geometry, materials and built-in meshes are those of hertz3d (R = 10, E = 200000,
nu = 0.3; the sphere's top pushed down by d = 0.1). The quarter model is mirrored about
x = 0 into the half model y >= 0 (symmetric about the plane y = 0, which contains the
pull direction x). Pushed in [0, 1] (``--push`` as in cattaneo2d: by default in one step
without friction, the theory's assumption; or in ten with it), the top is then moved
along x by
``delta`` in five steps in [1, 2]; ``delta`` defaults to the Mindlin law
delta ~ mu (1 - (1 - q)^(2/3)) for Q = ``--q`` mu P, scaled to the measured
delta = 0.0104 of q = 0.5, mu = 0.2 on the built-in meshes (the half-space estimate,
0.018, gives Q = 0.79 mu P: the finite bodies are stiffer).

Reference (equal materials): P and a as in Hertz (a^3 = 3 P R / (4 E*)),
c = a (1 - Q/(mu P))^(1/3), q(r) = mu p0 sqrt(1 - r^2/a^2) - (c/a) mu p0 sqrt(1 - r^2/c^2)
for r < c and mu p0 sqrt(1 - r^2/a^2) in the slip annulus, with the computed P and Q
(twice the half model's). ``c_h`` is the radius of the half disc whose area is that of the
sticking slave nodes' tributary areas; ``e_c = |c_h - c| / a``; ``e_q_L2`` as in
cattaneo2d, over r <= 1.5 a with the tributary areas.

Usage::

    python examples/cattaneo3d.py                      # built-in tets, level 1 (30 s)
    python examples/cattaneo3d.py --levels 2           # 311781 DOFs, 3.5 min
    python examples/cattaneo3d.py --levels 1 --kind hex --json out.json
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

import cattaneo2d  # noqa: E402  (the history, its timing and the traction errors)
import hertz2d  # noqa: E402  (the writers)
import hertz3d  # noqa: E402  (geometry, materials, meshes)

import mortar_contact as mc  # noqa: E402

R, E, NU, APPROACH, E_STAR = hertz3d.R, hertz3d.E, hertz3d.NU, hertz3d.APPROACH, hertz3d.E_STAR
STEPS, PUSH_STEPS = cattaneo2d.STEPS, cattaneo2d.PUSH_STEPS


def half_meshes(h_c: float, kind: str):
    """The hertz3d quarter meshes mirrored about x = 0 (the plane x = 0 interior)."""
    sphere, block = hertz3d._loader((h_c, kind), hertz3d.MASTER_RATIO[kind])()
    return (mc.meshing.mirrored(sphere, ("sph_symx",)),
            mc.meshing.mirrored(block, ("block_symx",)))  # fmt: skip


def build_problem(sphere, block, mu: float, delta: float, push: str = "frictionless"):
    solids, ss, sb = hertz2d.body_solids(sphere, block, ("sphere", "block"), E, NU)
    bcs = [
        mc.DirichletBC(sb, "block_bottom"),
        mc.DirichletBC(ss, "sph_symy", (1,)),
        mc.DirichletBC(sb, "block_symy", (1,)),
        mc.DirichletBC(ss, "sph_top", (2,), -APPROACH, history=mc.Ramp(0.0, 1.0)),
        mc.DirichletBC(ss, "sph_top", (0,), delta, history=mc.Ramp(1.0, 2.0)),
    ]
    pair = mc.ContactPair(slave=(ss, "sph_contact"), master=(sb, "block_contact"),
                          friction=cattaneo2d.friction_law(mu, push))  # fmt: skip
    return mc.ContactProblem(solids, [pair], bcs), ss, sb


#: sideways motion that gives Q = 0.5 mu P at mu = 0.2 (measured on the built-in level 1;
#: Mindlin's half-space value is 0.018)
DELTA_HALF = 0.0104


def mindlin_delta(mu: float, q: float) -> float:
    """Sideways motion of the top for Q = q mu P: Mindlin's law
    delta ~ mu (1 - (1 - q)^(2/3)), scaled to ``DELTA_HALF``."""
    return float(DELTA_HALF * (mu / 0.2) * (1 - (1 - q) ** (2 / 3)) / (1 - 0.5 ** (2 / 3)))


def cattaneo_errors(result, mu: float) -> dict:
    c = result.contact[0]
    P, Q = 2.0 * float(c.resultant[2]), 2.0 * float(c.resultant[0])
    a = float((3 * P * R / (4 * E_STAR)) ** (1 / 3))
    p0 = 3 * P / (2 * np.pi * a**2)
    ratio = abs(Q) / (mu * P)
    cs = a * max(1.0 - ratio, 0.0) ** (1 / 3)
    r, w = np.linalg.norm(c.X[:, :2], axis=1), c.tributary
    sel = r <= 1.5 * a
    stick = c.stick & c.active
    c_h = float(np.sqrt(2.0 * np.sum(w[stick]) / np.pi))
    h = np.sqrt(w[sel & c.active])
    return dict(
        P=P, Q=Q, Q_over_muP=ratio, a=a, p0=p0, c=cs, c_h=c_h, e_c=abs(c_h - cs) / a,
        h_slave=float(np.median(h)) if h.size else float("nan"),
        **cattaneo2d.traction_errors(c, r, a, p0, cs, mu, Q),
    )  # fmt: skip


def run_case(h_c: float, kind: str, mu: float, delta: float, repeat: int, vtu,
             push: str = "frictionless", settings=None) -> dict:  # fmt: skip
    sphere, block = half_meshes(h_c, kind)
    pr, results, t_first, t_warm = cattaneo2d.solve_timed(
        lambda: cattaneo2d.with_settings(build_problem(sphere, block, mu, delta, push)[0],
                                         settings),
        cattaneo2d.history_times(push), repeat,
    )  # fmt: skip
    rec = dict(mesh=f"builtin {kind} h_c={h_c:g}", mu=mu, delta=delta, push=push,
               geometry=pr.settings.geometry, normal_variation=pr.settings.normal_variation,
               n_dofs=int(pr.n_dofs),
               newton_iterations=[int(r.newton_iterations) for r in results], converged=True,
               time_first_s=t_first, time_solve_s=t_warm)  # fmt: skip
    rec.update(cattaneo_errors(results[-1], mu))
    hertz2d.write_vtu(results[-1], vtu, f"cattaneo3d_{kind}_h{h_c:g}")
    rho = np.linalg.norm(results[-1].contact[0].X[:, :2], axis=1)
    return rec, cattaneo2d.traction_profile(results[-1], rho, rec)


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--levels", type=int, nargs="+", default=[1], help="built-in levels")
    ap.add_argument("--h", type=float, nargs="+", help="built-in meshes of these h_c instead")
    ap.add_argument("--kind", default="tet", choices=["tet", "hex"])
    cattaneo2d.add_friction_arguments(ap, "sphere")
    ap.add_argument("--repeat", type=int, default=0, help="median of N warm histories")
    args = ap.parse_args(argv)
    cattaneo2d.check_friction_arguments(ap, args)
    delta = args.delta if args.delta is not None else mindlin_delta(args.mu, args.q)
    print(f"cattaneo3d, mu={args.mu}, d={APPROACH} ({args.push} push in "
          f"{PUSH_STEPS[args.push]}), delta={delta:.4g} in {STEPS} steps")  # fmt: skip
    print(f"{'mesh':>24} {'dofs':>7} {'Q/muP':>6} {'max its':>7} {'t_first':>8} {'e_c':>6} "
          f"{'c_h/h':>6} {'e_q_L2':>7} {'e_L2':>7} {'e_p0':>7}")  # fmt: skip
    records, profiles = [], []
    if args.h and not all(h > 0 for h in args.h):
        ap.error(f"--h {args.h}: every size must be > 0")
    for h_c in args.h or [hertz3d.LEVELS[lvl] for lvl in args.levels]:
        rec, profile = run_case(h_c, args.kind, args.mu, delta, args.repeat,
                                args.vtu, args.push, cattaneo2d.kinematics(args))  # fmt: skip
        records.append(rec)
        profiles.append(profile)
        print(f"{rec['mesh']:>24} {rec['n_dofs']:>7d} {rec['Q_over_muP']:>6.3f} "
              f"{max(rec['newton_iterations']):>7d} {rec['time_first_s']:>8.2f} "
              f"{rec['e_c']:>6.3f} {abs(rec['c_h'] - rec['c']) / rec['h_slave']:>6.2f} "
              f"{100 * rec['e_q_L2']:>6.2f}% {100 * rec['e_L2']:>6.2f}% "
              f"{100 * rec['e_p0']:>6.2f}%")  # fmt: skip
    print(
        "e_c = |c_h - c|/a (c_h/h in slave element sizes); e_q_L2: tangential traction "
        "against Cattaneo-Mindlin, normalised by mu p; max its: the largest active-set "
        "iteration count of the steps; t_first: the whole history (s), first run"
    )
    hertz2d.write_records(args.json, records)
    if args.plot:
        cattaneo2d.plot_profiles(args.plot, profiles, signed=False)
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
