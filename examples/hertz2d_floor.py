"""Representation floor of the hertz2d error measures: the exact pressure, made nodal.

What it shows: how small ``e_L2`` can be on a given mesh when the *analytic* Hertz
pressure p(x) is written as nodal values the way a discrete solution is measured:

* ``force``: the force-consistent nodal pressure of p, ``int p N_i / int N_i`` (what
  ``e_*_force`` measures of an exact solution);
* ``dual``: the coefficient of p in the dual multiplier space, ``int p psi_i / int N_i``
  (biorthogonal projection, psi the dual basis of the slave segments);
* ``discrete``: the multiplier of the ALM solution on the same mesh.

a and p0 come from the solution's reaction (as in hertz2d). Near the square-root edge of
p the nodal values of the first two differ from the point values p(x_i), which sets a floor
for ``e_L2`` that no nodal discretisation of these meshes can beat systematically.

Usage::

    python examples/hertz2d_floor.py --mesh hertz2d_L3.msh hertz2d_L4.msh
    python examples/hertz2d_floor.py --levels 1 2 3      # built-in meshes
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import quad

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

import hertz2d  # noqa: E402


def nodal_projection(x: np.ndarray, p, breaks, dual: bool) -> np.ndarray:
    """Nodal values of p on the sorted slave abscissae x (hat or dual weights); ``breaks``
    (a number or an array) are the abscissae where p is not smooth, integrated across
    piece by piece."""
    breaks = np.sort(np.atleast_1d(np.asarray(breaks, dtype=float)))
    out = np.zeros(x.shape[0])
    for j in range(x.shape[0]):
        num = den = 0.0
        for k in (j - 1, j + 1):
            if k < 0 or k >= x.shape[0]:
                continue
            lo, hi = sorted((x[j], x[k]))
            L = hi - lo

            def weight(s, xj=x[j], xk=x[k], L=L):
                nj = 1.0 - abs(s - xj) / L
                return 2.0 * nj - (1.0 - abs(s - xk) / L) if dual else nj

            inside = breaks[(breaks > lo) & (breaks < hi)]
            ends = np.concatenate([[lo], inside, [hi]])
            for s0, s1 in zip(ends[:-1], ends[1:], strict=True):
                num += quad(lambda s, w=weight: p(s) * w(s), s0, s1, limit=200)[0]
            den += 0.5 * L
        out[j] = num / den
    return out


def floors(path: str, vtu: str | None = None) -> dict:
    cyl, block = hertz2d._loader(path)()
    t0 = time.perf_counter()
    problem, sc, sb = hertz2d.build_problem(cyl, block, "alm")
    result = problem.solve()
    hertz2d.write_vtu(result, vtu, Path(path).name if isinstance(path, str) else f"h{path:g}")
    e = hertz2d.hertz_errors(problem, result, sc, sb)
    x, w, _, _ = hertz2d.slave_pressures(problem, result)
    a, p0 = e["a"], e["p0"]

    def p(s):
        return p0 * np.sqrt(max(0.0, 1.0 - s * s / (a * a)))

    p_exact = np.array([p(s) for s in x])
    sel = x <= 1.5 * a

    def e_l2(values):
        return float(
            np.sqrt(
                np.sum(w[sel] * (values[sel] - p_exact[sel]) ** 2)
                / np.sum(w[sel] * p_exact[sel] ** 2)
            )
        )

    rec = dict(mesh=str(path), a=a, p0=p0, e_L2_discrete=e["e_L2"])
    for name, dual in (("force", False), ("dual", True)):
        rec[f"e_L2_{name}_floor"] = e_l2(nodal_projection(x, p, a, dual))
    rec["time_s"] = time.perf_counter() - t0
    return rec


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mesh", nargs="+", help="hertz2d .msh files")
    ap.add_argument("--levels", type=int, nargs="+", default=[1], help="built-in levels")
    ap.add_argument("--vtu", metavar="DIR", help="write every ALM solution as VTU files to DIR")
    args = ap.parse_args(argv)
    sources = args.mesh or [hertz2d.LEVELS[k] for k in args.levels]
    print(f"{'mesh':>20} {'force floor':>12} {'dual floor':>11} {'discrete':>9} {'time':>6}")
    out = []
    for path in sources:
        r = floors(path, args.vtu)
        out.append(r)
        name = Path(path).name if isinstance(path, str) else f"builtin h_c={path}"
        print(f"{name:>20} {100 * r['e_L2_force_floor']:>11.3f}% "
              f"{100 * r['e_L2_dual_floor']:>10.3f}% {100 * r['e_L2_discrete']:>8.3f}% "
              f"{r['time_s']:>6.2f}")  # fmt: skip
    return out


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
