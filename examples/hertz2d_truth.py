"""hertz2d against the converged solution of its own finite problem.

Hertz theory describes a cylinder on a half-space with a << R. The benchmark has a
40 x 40 block and a quarter cylinder loaded at y = R, with a/R = 0.13, so its exact pressure
is not exactly the Hertz profile. This example solves the same problem on a fine built-in
mesh (``--reference-h``) and reports, on the slave nodes of each given mesh:

* ``e_L2``: the discrete solution against Hertz (as ``hertz2d.py``);
* ``e_L2_truth``: the converged pressure, sampled at the same nodes, against Hertz, i.e.
  what an exact solution of the finite problem scores in that measure;
* ``e_L2_vs_truth``: the discrete solution against the converged pressure;
* ``e_L2_truth_dual``, ``e_L2_truth_force``: the converged pressure made nodal on the same
  mesh the way a discrete solution is, by its dual coefficients ``int p psi_i / int N_i``
  (what the multiplier of an exact dual-mortar solution would be) and by its
  force-consistent values ``int p N_i / int N_i``, against Hertz;

each of the first three also without the last node inside the Hertz zone (``*_no_edge``),
and the pressures at that node. Near its edge the converged pressure is continued by the
square-root law (p^2 linear in x) fitted to the ``--edge-nodes`` nodes inside its last
loaded node; the edge of that fit is reported as ``a_truth / a`` (a from the fine
solution's reaction).

Usage::

    python examples/hertz2d_truth.py --mesh hertz2d_L3.msh hertz2d_L4.msh
    python examples/hertz2d_truth.py --mesh hertz2d_L3.msh --reference-h 0.0078125
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

import hertz2d  # noqa: E402
from hertz2d_floor import nodal_projection  # noqa: E402

import mortar_contact as mc  # noqa: E402

#: nodes inside the last loaded one that the edge fit uses
EDGE_NODES = 4


def solve_profile(cyl, block, vtu: str | None = None, name: str = "truth") -> dict:
    """ALM solution of one mesh: sorted slave abscissae, weights, nominal multiplier
    pressure, the hertz2d errors and the wall time (set-up to convergence); ``vtu``: a
    directory to write the solution to."""
    t0 = time.perf_counter()
    problem, sc, sb = hertz2d.build_problem(cyl, block, "alm")
    result = problem.solve()
    t = time.perf_counter() - t0
    e = hertz2d.hertz_errors(problem, result, sc, sb)
    x, w, p, _ = hertz2d.slave_pressures(problem, result)
    hertz2d.write_vtu(result, vtu, name)
    return dict(x=x, w=w, p=p, errors=e, time_s=t, n_dofs=int(problem.n_dofs))


def converged_pressure(x: np.ndarray, p: np.ndarray, k: int = EDGE_NODES):
    """Point values of a fine nodal pressure: linear interpolation inside, and beyond the
    k-th node before the last loaded one the square-root law :math:`p^2 = c_0 + c_1 x`
    fitted (least squares) to those k nodes. Returns ``(p(s), edge)`` with the edge
    :math:`-c_0/c_1` of the fit."""
    loaded = np.flatnonzero(p > 0)
    if loaded.size < k + 2:
        raise ValueError(f"reference: {loaded.size} loaded nodes, the edge fit needs {k + 2}")
    fit = loaded[-1 - k : -1]
    A = np.stack([np.ones(k), x[fit]], axis=1)
    c, *_ = np.linalg.lstsq(A, p[fit] ** 2, rcond=None)
    x_fit = x[fit[0]]

    def value(s: float) -> float:
        if s <= x_fit:
            return float(np.interp(s, x, p))
        return float(np.sqrt(max(0.0, c[0] + c[1] * s)))

    return value, float(-c[0] / c[1])


#: the stored converged pressure the report reads (``--write-reference``)
REFERENCE = HERE.parent / "docs" / "data" / "hertz2d_reference.json"


def write_reference(path: str | Path, ref: dict, a_truth: float, reference_h: float,
                    edge_nodes: int, command: str) -> None:  # fmt: skip
    """Store the converged slave pressure of ``ref`` (nodes with x <= 2 a, where it ends)
    with what made it: the reference mesh size, its DOFs and time, the edge fit."""
    a = ref["errors"]["a"]
    keep = ref["x"] <= 2.0 * a
    data = dict(
        command=command, reference_h=reference_h, n_dofs=ref["n_dofs"],
        time_s=round(ref["time_s"], 2), edge_nodes=edge_nodes, a=a, p0=ref["errors"]["p0"],
        a_truth=a_truth, x=ref["x"][keep].tolist(), p=ref["p"][keep].tolist(),
    )  # fmt: skip
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    Path(path).write_text(json.dumps(data, indent=0))
    print(f"wrote {path}")


def load_reference(path: str | Path = REFERENCE):
    """The stored converged pressure: ``(p(s), breaks, data)`` with the point-value
    function of :func:`converged_pressure`, the abscissae where it is not smooth (its
    nodes and the fitted edge) and the stored record."""
    data = json.loads(Path(path).read_text())
    x, p = np.asarray(data["x"]), np.asarray(data["p"])
    truth, edge = converged_pressure(x, p, data["edge_nodes"])
    return truth, np.append(x, edge), data


def compare(mesh: dict, truth, breaks: np.ndarray, a: float, p0: float) -> dict:
    """e_L2 (SPEC section 4 weights, nodes x <= 1.5 a) of the discrete, the sampled
    converged and the Hertz pressures against each other, and of the converged pressure
    made nodal (``breaks``: where it is not smooth) against Hertz."""
    x, w, p = mesh["x"], mesh["w"], mesh["p"]
    hertz = p0 * np.sqrt(np.clip(1.0 - x**2 / a**2, 0.0, None))
    exact = np.array([truth(s) for s in x])
    sel = x <= 1.5 * a
    edge = int(np.flatnonzero(x <= a)[-1])
    norm = np.sqrt(np.sum(w[sel] * hertz[sel] ** 2))

    def e_l2(v, ref, drop_edge=False):
        s = sel.copy()
        s[edge] &= not drop_edge
        return float(np.sqrt(np.sum(w[s] * (v[s] - ref[s]) ** 2)) / norm)

    rec = {}
    for name, v, ref in (("e_L2", p, hertz), ("e_L2_truth", exact, hertz),
                         ("e_L2_vs_truth", p, exact)):  # fmt: skip
        rec[name] = e_l2(v, ref)
        rec[name + "_no_edge"] = e_l2(v, ref, True)
    for name, dual in (("dual", True), ("force", False)):
        nodal = nodal_projection(x, truth, breaks, dual)
        rec[f"e_L2_truth_{name}"] = e_l2(nodal, hertz)
        rec[f"edge_truth_{name}"] = float(nodal[edge] / p0)
    rec.update(edge_x_over_a=float(x[edge] / a), edge_discrete=float(p[edge] / p0),
               edge_hertz=float(hertz[edge] / p0), edge_truth=float(exact[edge] / p0))  # fmt: skip
    return rec


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mesh", nargs="+", help="hertz2d .msh files")
    ap.add_argument("--levels", type=int, nargs="+", default=[1], help="built-in levels")
    ap.add_argument("--reference-h", type=float, default=0.015625,
                    help="h_c of the built-in mesh of the converged solution")  # fmt: skip
    ap.add_argument("--edge-nodes", type=int, default=EDGE_NODES)
    ap.add_argument("--json", help="write one record per mesh to this file")
    ap.add_argument("--vtu", metavar="DIR", help="write every solution as VTU files to DIR")
    ap.add_argument(
        "--write-reference",
        metavar="FILE.json",
        nargs="?",
        const=str(REFERENCE),
        help=f"store the converged pressure (default {REFERENCE.name} in docs/data)",
    )
    args = ap.parse_args(argv)
    ref = solve_profile(*mc.meshing.hertz2d_meshes(args.reference_h), args.vtu,
                        f"reference_h{args.reference_h:g}")  # fmt: skip
    truth, a_truth = converged_pressure(ref["x"], ref["p"], args.edge_nodes)
    ref_e = ref["errors"]
    print(f"reference: built-in h_c = {args.reference_h}, {ref['n_dofs']} DOFs, "
          f"{ref['time_s']:.1f} s; a_truth / a = {a_truth / ref_e['a']:.5f}")  # fmt: skip
    if args.write_reference:
        command = "python examples/hertz2d_truth.py " + " ".join(argv or sys.argv[1:])
        write_reference(args.write_reference, ref, a_truth, args.reference_h,
                        args.edge_nodes, command)  # fmt: skip
        if not args.mesh:
            return []
    sources = args.mesh or [hertz2d.LEVELS[k] for k in args.levels]
    print(f"{'mesh':>22} {'e_L2':>7} {'truth':>7} {'vs tr.':>7} | no edge node: {'e_L2':>6} "
          f"{'truth':>6} {'vs tr.':>6} | edge x/a  disc. Hertz truth | truth made nodal: "
          f"{'dual':>6} {'force':>6} | {'time':>5}")  # fmt: skip
    out = []
    for src in sources:
        mesh = solve_profile(*hertz2d._loader(src)(), args.vtu,
                             Path(src).stem if isinstance(src, str) else f"h{src:g}")  # fmt: skip
        e = mesh["errors"]
        rec = dict(mesh=str(src), n_dofs=mesh["n_dofs"], time_solve_s=mesh["time_s"],
                   a=e["a"], p0=e["p0"], reference_h=args.reference_h,
                   reference_dofs=ref["n_dofs"], reference_time_s=ref["time_s"],
                   a_truth_over_a=a_truth / ref_e["a"])  # fmt: skip
        rec.update(compare(mesh, truth, np.append(ref["x"], a_truth), e["a"], e["p0"]))
        out.append(rec)
        name = Path(src).name if isinstance(src, str) else f"builtin h_c={src}"
        print(f"{name:>22} {100 * rec['e_L2']:>6.3f}% {100 * rec['e_L2_truth']:>6.3f}% "
              f"{100 * rec['e_L2_vs_truth']:>6.3f}% |               "
              f"{100 * rec['e_L2_no_edge']:>5.3f}% {100 * rec['e_L2_truth_no_edge']:>5.3f}% "
              f"{100 * rec['e_L2_vs_truth_no_edge']:>5.3f}% | {rec['edge_x_over_a']:.4f} "
              f"{rec['edge_discrete']:.4f} {rec['edge_hertz']:.4f} {rec['edge_truth']:.4f} "
              f"|                   {100 * rec['e_L2_truth_dual']:>5.3f}% "
              f"{100 * rec['e_L2_truth_force']:>5.3f}% | {rec['time_solve_s']:>5.2f}")  # fmt: skip
    hertz2d.write_records(args.json, out)
    return out


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
