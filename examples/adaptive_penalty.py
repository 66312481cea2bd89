"""The adaptive ALM parameter (``mc.ALM(adaptive=True)``) on stiff contacts: Newton
iterations with and without it.

What it shows: the ALM constraint is exact, so its parameter ε only steers the
active-set test :math:`\\lambda_j - \\varepsilon_j g_j > 0`; a parameter far above the
stiffness of the contact makes that test follow the linearisation error of the gap, and
the semi-smooth iteration takes more steps. With ``adaptive=True`` every slave node takes
the secant contact stiffness of the last converged step as its parameter, so a poor choice
costs iterations in the first step only. The converged solution is the same.

Problem: the hertz2d set-up (cylinder R = 10 on a block 40 × 40, built-in mesh of contact
size ``--h``) with the cylinder's and the block's moduli in the ratio ``--ratios`` (E =
200000 for the softer), pressed down by 0.3 in ``--steps`` load steps with the contact of
the current geometry (``geometry="current"``, where the gaps of an iterate are not exactly
zero). Parameters: ``penalty_factor`` ε h / E_min in ``--factors`` and absolute ``penalty``
values in ``--penalties`` (a value in the wrong units).

Usage::

    python examples/adaptive_penalty.py --json out.json
"""

from __future__ import annotations

import argparse
import json
import logging
import time
import warnings

import numpy as np

import mortar_contact as mc

E = 200000.0
NU = 0.3
APPROACH = 0.3


def build(ratio: float, formulation, h: float):
    """The cylinder on the block with moduli E_cyl / E_block = ``ratio``."""
    cyl, block = mc.meshing.hertz2d_meshes(h)
    e_cyl, e_block = (E * ratio, E) if ratio >= 1 else (E, E / ratio)
    sc = mc.Solid(cyl, E=e_cyl, nu=NU, name="cylinder")
    sb = mc.Solid(block, E=e_block, nu=NU, name="block")
    bcs = [mc.DirichletBC(sb, "block_bottom"), mc.DirichletBC(sc, "cyl_sym", (0,)),
           mc.DirichletBC(sb, "block_sym", (0,)),
           mc.DirichletBC(sc, "cyl_top", (1,), -APPROACH)]  # fmt: skip
    pair = mc.ContactPair(slave=(sc, "cyl_contact"), master=(sb, "block_contact"))
    settings = mc.NewtonSettings(geometry="current", linear_solver="direct")
    return mc.ContactProblem([sc, sb], [pair], bcs, method=formulation, settings=settings)


def run_case(ratio: float, params: dict, adaptive: bool, steps: int, h: float) -> dict:
    """All steps of one case: iterations per step, time, the final state."""
    pr = build(ratio, mc.ALM(adaptive=adaptive, **params), h)
    t0 = time.perf_counter()
    its = [pr.solve((k + 1) / steps).newton_iterations for k in range(steps)]
    t = time.perf_counter() - t0
    return dict(ratio=ratio, **params, adaptive=adaptive, iterations=its,
                total_iterations=int(sum(its)), time_s=t, u=pr.u.copy())  # fmt: skip


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--ratios", type=float, nargs="+", default=[1.0, 1e6, 1e-6])
    ap.add_argument("--factors", type=float, nargs="+", default=[1e-3, 1.0, 1e3, 1e6])
    ap.add_argument("--penalties", type=float, nargs="*", default=[1e-3, 1e12],
                    help="absolute ALM parameters")  # fmt: skip
    ap.add_argument("--steps", type=int, default=5)
    ap.add_argument("--h", type=float, default=0.25, help="contact-zone cell size")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    # the small-strain range warnings of the soft body are not printed; both settings are
    # restored on return (a caller, e.g. a test session, keeps its own)
    logging.disable(logging.WARNING)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return _run(args)
    finally:
        logging.disable(logging.NOTSET)


def _run(args) -> list[dict]:
    """The table of :func:`main`."""
    cases = [dict(penalty_factor=f) for f in args.factors]
    cases += [dict(penalty=p) for p in args.penalties]
    print(f"adaptive_penalty: hertz2d h={args.h}, {args.steps} steps, geometry=current")
    print(f"{'E_cyl/E_block':>13} {'parameter':>20} {'fixed: its per step':>28} "
          f"{'adaptive: its per step':>28} {'du':>8}")  # fmt: skip
    records = []
    for ratio in args.ratios:
        for params in cases:
            fixed = run_case(ratio, params, False, args.steps, args.h)
            adapt = run_case(ratio, params, True, args.steps, args.h)
            du = float(np.abs(fixed.pop("u") - adapt.pop("u")).max() / APPROACH)
            records += [dict(fixed, du_rel=du), dict(adapt, du_rel=du)]
            label = ", ".join(f"{k}={v:g}" for k, v in params.items())
            print(f"{ratio:>13g} {label:>20} "
                  f"{str(fixed['iterations']) + ' = ' + str(fixed['total_iterations']):>28} "
                  f"{str(adapt['iterations']) + ' = ' + str(adapt['total_iterations']):>28} "
                  f"{du:>8.1e}")  # fmt: skip
    print("du: largest difference of the final displacements (fixed against adaptive) over "
          "the approach")  # fmt: skip
    if args.json:
        with open(args.json, "w") as f:
            json.dump(records, f, indent=1)
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
