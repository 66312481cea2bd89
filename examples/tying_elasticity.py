"""A 3D elastic column cut into two non-matching tetrahedral meshes, tied by dual mortar,
against the uncut column.

What it shows: ``mortar_contact.tying`` on a vector field (scikit-fem's linear
elasticity): the tied solution equals the uncut one within the discretisation error, and
the tied solve costs about what a conforming solve of the same size does.

Problem: the column [0, 1]^2 x [0, 2] (E = 1000, nu = 0.3), bottom fixed, a body load
(0.3 z, 0, -1); the lower half [0, 1]^2 x [0, 1] in ``n`` cells per edge (master), the upper
half in ``n + 2`` (slave), tied at z = 1. The reference is the uncut column on the mesh of
the same cell size as the slave (``n + 2`` per unit length). ``e_tip`` is the relative
difference of the top-centre displacement between the tied and the uncut solution,
``e_tip_mesh`` the same difference between the uncut meshes of ``n`` and ``n + 2`` cells
(the size of the discretisation error). ``time_solve_s`` (tied: assembly, tie,
condensation, sparse direct solve) and ``time_conforming_s`` (the uncut column meshed
to about the tied system's number of DOFs) are medians of ``--repeat`` warm runs, the two
taken in turn.
``time_problem_tied_s`` and ``time_problem_conforming_s`` are the same comparison through
``mc.ContactProblem`` (a ``mc.TiedPair`` against the uncut column of about the same free
DOFs; building the solids, the bulk assembly, the tie and the solve), with a uniform body
load (0.3, 0, -1); ``ratio_p`` is their ratio. Above 3000 free DOFs both take the AMG back
end (GMRES with smoothed aggregation), whose iterations (``its_p``, ``its_pc``) compare the
conditioning of the tied and the conforming system.

Usage::

    python examples/tying_elasticity.py --n 6 8 --json out.json
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

import numpy as np
import scipy.sparse as sp

E, NU = 1000.0, 0.3
TIP = np.array([[0.5], [0.5], [2.0]])


def _column(z0: float, z1: float, n: int, nz: int):
    import skfem

    m = skfem.MeshTet.init_tensor(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1),
                                  np.linspace(z0, z1, nz + 1))  # fmt: skip
    return m.with_boundaries({"bottom": lambda x: np.isclose(x[2], z0),
                              "top": lambda x: np.isclose(x[2], z1)})  # fmt: skip


def _forms():
    import skfem
    from skfem.models.elasticity import lame_parameters, linear_elasticity

    @skfem.LinearForm
    def load(v, w):
        return 0.3 * w.x[2] * v[0] - v[2]

    return linear_elasticity(*lame_parameters(E, NU)), load


def solve_uncut(n: int, nz: int):
    """The uncut column, n cells across and nz along z: (basis, u)."""
    import skfem

    stiffness, load = _forms()
    b = skfem.Basis(_column(0.0, 2.0, n, nz), skfem.ElementVector(skfem.ElementTetP1()))
    u = skfem.solve(*skfem.condense(stiffness.assemble(b), load.assemble(b),
                                    D=b.get_dofs("bottom").all()))  # fmt: skip
    return b, u


def solve_tied(n: int):
    """The column cut at z = 1, lower half n cells per edge, upper half n + 2:
    (upper basis, its u, tied system size)."""
    import skfem

    from mortar_contact import tying

    stiffness, load = _forms()
    e = skfem.ElementVector(skfem.ElementTetP1())
    up = skfem.Basis(_column(1.0, 2.0, n + 2, n + 2), e)  # slave
    lo = skfem.Basis(_column(0.0, 1.0, n, n), e)  # master
    K = sp.block_diag([stiffness.assemble(up), stiffness.assemble(lo)]).tocsr()
    f = np.concatenate([load.assemble(up), load.assemble(lo)])
    tie = tying.mortar_tie(up, "bottom", lo, "top")
    A, b = tie.condense(K, f)
    D = tie.reduce(up.N + lo.get_dofs("bottom").all())
    u = tie.expand(skfem.solve(*skfem.condense(A, b, D=D)))
    return up, u[: up.N], int(A.shape[0])


def _problem_column(parts, n_cells):
    """A ContactProblem of the column in ``parts`` ((z0, z1, n, nz) per part, the first
    the upper); two parts are tied (``mc.TiedPair``, the upper the slave). Bottom fixed,
    a uniform body load (0.3, 0, -1)."""
    import mortar_contact as mc

    solids = [mc.Solid(_column(z0, z1, n, nz), E=E, nu=NU, name=f"part{k}")
              for k, (z0, z1, n, nz) in enumerate(parts)]  # fmt: skip
    pairs = []
    if len(solids) == 2:
        pairs = [mc.TiedPair(slave=(solids[0], "bottom"), master=(solids[1], "top"))]
    return mc.ContactProblem(solids, pairs, dirichlet=[mc.DirichletBC(solids[-1], "bottom")],
                             loads=[mc.BodyForce(s, (0.3, 0.0, -1.0)) for s in solids])  # fmt: skip


def solve_problem(parts):
    """Build and solve :func:`_problem_column`: (problem, result)."""
    pr = _problem_column(parts, None)
    return pr, pr.solve()


def _krylov_iterations(problem) -> int | None:
    """GMRES iterations of the last solve of a problem on the AMG back end (None: direct)."""
    amg = problem._linear_solvers.get("amg")
    return int(amg.iterations[-1]) if amg is not None and amg.iterations else None


def _interleaved(first, second, repeat: int):
    """``(out_first, median_first, out_second, median_second)`` of ``repeat`` warm runs of
    the two calls taken in turn (a machine whose speed drifts slows both alike)."""
    first(), second()
    ta, tb, a, b = [], [], None, None
    for _ in range(max(repeat, 1)):
        t0 = time.perf_counter()
        a = first()
        ta.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        b = second()
        tb.append(time.perf_counter() - t0)
    return a, statistics.median(ta), b, statistics.median(tb)


def run(n: int, repeat: int) -> dict:
    up, ut, n_tied = solve_tied(n)
    # a conforming column of about the tied system's size: nz cells along z
    nz = int(round(n_tied / (3 * (n + 3) ** 2))) - 1
    (up, ut, n_tied), t_tied, (b_c, _), t_conf = _interleaved(
        lambda: solve_tied(n), lambda: solve_uncut(n + 2, nz), repeat
    )
    b_ref, u_ref = solve_uncut(n + 2, 2 * (n + 2))
    b_coarse, u_coarse = solve_uncut(n, 2 * n)

    def tip(basis, u):
        return basis.probes(TIP) @ u  # the x component at the top centre

    ref = float(tip(b_ref, u_ref)[0])
    n_conf = int(b_c.N - b_c.get_dofs("bottom").all().size)
    n_tied_free = int(n_tied - 3 * (n + 1) ** 2)  # without the fixed bottom
    # the same through mc.ContactProblem: a TiedPair against a conforming problem of the
    # same size (the bulk assembly, the tie, its elimination and the solve)
    tied_parts = [(1.0, 2.0, n + 2, n + 2), (0.0, 1.0, n, n)]
    n_ptied = int(solve_problem(tied_parts)[0].free.size)
    nz_p = max(int(round(n_ptied / (3 * (n + 3) ** 2))), 1)
    (pt, rt), t_ptied, (pc, _), t_pconf = _interleaved(
        lambda: solve_problem(tied_parts),
        lambda: solve_problem([(0.0, 2.0, n + 2, nz_p)]),
        repeat,
    )
    return dict(
        n_dofs_problem_tied=n_ptied, n_dofs_problem_conforming=int(pc.free.size),
        solver_problem_tied=rt.linear_solver,
        gmres_iterations_tied=_krylov_iterations(pt),
        gmres_iterations_conforming=_krylov_iterations(pc),
        time_problem_tied_s=t_ptied, time_problem_conforming_s=t_pconf,
        n=n, n_dofs=n_tied_free, n_dofs_conforming=n_conf, time_solve_s=t_tied,
        time_conforming_s=t_conf, tip_tied=float(tip(up, ut)[0]), tip_uncut=ref,
        e_tip=abs(float(tip(up, ut)[0]) - ref) / abs(ref),
        e_tip_mesh=abs(float(tip(b_coarse, u_coarse)[0]) - ref) / abs(ref),
    )  # fmt: skip


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--n", type=int, nargs="+", default=[6, 8, 10],
                    help="cells per edge of the lower half")  # fmt: skip
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    if any(n < 1 for n in args.n):
        ap.error(f"--n {args.n}: every size must be >= 1")
    print("tying_elasticity: column cut at z = 1 (lower n, upper n + 2 cells per edge)")
    print(f"{'n':>3} {'dofs':>7} {'t_tied':>7} {'dofs_c':>7} {'t_conf':>7} {'ratio':>6} "
          f"{'e_tip':>9} {'e_tip_mesh':>10} {'dofs_p':>7} {'dofs_pc':>7} {'t_p':>7} "
          f"{'t_pc':>7} {'ratio_p':>7} {'its_p':>5} {'its_pc':>6}")  # fmt: skip
    records = []
    for n in args.n:
        r = run(n, args.repeat)
        records.append(r)
        print(f"{n:>3} {r['n_dofs']:>7} {r['time_solve_s']:>7.3f} {r['n_dofs_conforming']:>7} "
              f"{r['time_conforming_s']:>7.3f} {r['time_solve_s'] / r['time_conforming_s']:>6.2f} "
              f"{r['e_tip']:>9.2e} {r['e_tip_mesh']:>10.2e} {r['n_dofs_problem_tied']:>7} "
              f"{r['n_dofs_problem_conforming']:>7} {r['time_problem_tied_s']:>7.3f} "
              f"{r['time_problem_conforming_s']:>7.3f} "
              f"{r['time_problem_tied_s'] / r['time_problem_conforming_s']:>7.2f} "
              f"{str(r['gmres_iterations_tied']):>5} "
              f"{str(r['gmres_iterations_conforming']):>6}")  # fmt: skip
    if args.json:
        with open(args.json, "w") as f:
            json.dump(records, f, indent=1)
        print(f"wrote {args.json}")
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
