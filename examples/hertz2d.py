"""Hertz contact of a cylinder on a block (plane strain, half model, frictionless).

What it shows: dual-mortar ALM (or penalty) contact on non-matching meshes, solved by the
semi-smooth Newton method in one load step, with its error against the Hertz solution and
its wall time (the benchmark of ``benchmarks/hertz2d/SPEC.md``).

Equations (SPEC section 3): with P = 2 x the half-model reaction,
``1/E* = 2 (1 - nu^2)/E``, ``a = sqrt(4 P R / (pi E*))``, ``p0 = 2 P / (pi a)`` and
``p(x) = p0 sqrt(1 - x^2/a^2)``. Errors (section 4) are measured on the slave nodes:
``e_p0 = |max p_i - p0| / p0``, ``e_L2`` (tributary-weighted, x_i <= 1.5 a) and
``e_a = |a_h - a| / a``; ``e_*`` use the nodal multiplier (ALM) or the nodal penalty
pressure, ``e_*_force`` the force-consistent nodal pressure ``-f_i . n_i / w_i``.

Usage::

    python examples/hertz2d.py                       # built-in graded meshes, 3 levels
    python examples/hertz2d.py --quad                # the same with Q1 quadrilaterals
    python examples/hertz2d.py --block 640           # built-in meshes, block 640 x 640
    python examples/hertz2d.py --mesh L3.msh L4.msh --method alm --repeat 3 --json out.json
    python examples/hertz2d.py --mesh coarse_block.msh --smooth-master  # a smooth master

``time_solve_s`` covers the setup after mesh reading (basis, assembly), search,
segmentation and all Newton iterations, warm (imports and JIT excluded); it is the median
of ``--repeat`` runs. ``time_first_s`` is the first solve in the process (includes JIT or
the load of cached kernels); ``time_jit_s`` is the difference of the two.
``time_elastic_s`` is one plain linear elastic solve of the same mesh and Dirichlet
conditions without contact (basis, assembly, condensation,
``scipy.sparse.linalg.spsolve``), ``time_elastic_mmd_s`` the same with SuperLU, the
MMD(A^T + A) ordering and symmetric-mode pivoting; ``contact_over_elastic`` is
``time_solve_s`` over the faster of the two. ``--memory`` runs each mesh once more in a
fresh process and reports its peak resident memory (``peak_memory_mb``) and the part the
solve adds to the loaded mesh (``solve_memory_mb``). BLAS runs on one thread unless
``OPENBLAS_NUM_THREADS`` is set or numpy was imported first (key ``blas_threads``).
"""

from __future__ import annotations

import argparse
import gc
import json
import os
import statistics
import sys
import time
from pathlib import Path

# One BLAS thread unless the caller sets one: numpy and scipy each bundle their own
# OpenBLAS, whose idle threads spin against each other on a small machine (docs/usage.md,
# "Threads"; measured in docs/studies.md). The plain elastic solve it is compared with
# runs under the same setting. Once numpy is loaded the setting no longer takes effect.
if "OPENBLAS_NUM_THREADS" not in os.environ and "numpy" not in sys.modules:
    os.environ["OPENBLAS_NUM_THREADS"] = "1"
#: OpenBLAS threads of this process (None: OpenBLAS's default, one per core)
BLAS_THREADS = os.environ.get("OPENBLAS_NUM_THREADS")

import numpy as np  # noqa: E402

import mortar_contact as mc  # noqa: E402

R = 10.0
E = 200000.0
NU = 0.3
APPROACH = 0.3
LEVELS = {1: 0.25, 2: 0.125, 3: 0.0625}
#: multiplier basis of the formulation built from a method name (``--basis``)
BASIS = "dual"
#: contact kinematics of the problems without explicit settings (``--geometry``,
#: ``--normals``): the NewtonSettings fields ``geometry`` and ``normals`` (the package's
#: defaults: geometrically linear contact along the master's normals)
KINEMATICS = {"geometry": "reference", "normals": None}
#: bulk law of both bodies (``--law``): None for small-strain linear elasticity, else a
#: hyperelastic material class (finite strain; the contact then on the current geometry
#: with the variation of the normals)
LAW = None
LAWS = {"linear": None, "neo-hookean": mc.NeoHookean, "svk": mc.StVenantKirchhoff}
#: the contact geometry takes the smoothed master curve (``--smooth-master``)
SMOOTH_MASTER = False
#: polynomial order of both bodies (``--order``): 2 takes P2 triangles, on second-order
#: meshes whose cylinder arc lies on its circle (mc.meshing.second_order)
ORDER = 1
#: the pressure ripple (record key ``ripple``) is measured over x <= RIPPLE a
RIPPLE = 0.8


def add_kinematics_arguments(ap) -> None:
    """``--geometry`` and ``--normals``: the contact kinematics (docs/usage.md)."""
    ap.add_argument("--geometry", default="reference", choices=["reference", "current"],
                    help="configuration of the gap and the mortar integrals (default: "
                         "reference, the geometrically linear contact)")  # fmt: skip
    ap.add_argument("--normals", default=None, choices=["master", "slave"],
                    help="the master's normals projected onto the slave, or the slave's "
                         "(default: master with the reference geometry, else slave)")  # fmt: skip


def add_smoothing_argument(ap) -> None:
    """``--smooth-master``: the smoothed master curve (ContactPair.smooth_master)."""
    ap.add_argument("--smooth-master", action="store_true",
                    help="contact against a smooth Hermite curve through the master nodes "
                         "instead of its facets")  # fmt: skip


def kinematics_record() -> dict:
    """The kinematics of the run, resolved: ``geometry``, ``normals`` and
    ``normal_variation``."""
    s = mc.NewtonSettings(**KINEMATICS)
    return {
        "geometry": s.geometry,
        "normals": s.normal_source,
        "normal_variation": s.normal_variation,
    }


def body_solids(first, second, names: tuple[str, str], E: float, nu: float, element=None):
    """``(solids, first solid, second solid)``: one Solid for a mesh holding both bodies
    (``second`` is None), else one Solid per mesh; ``element`` (a scalar skfem element
    class) for both, by default the mesh's P1 / Q1."""
    material = (LAW or mc.ElasticMaterial)(E=E, nu=nu)
    kw = {} if element is None else {"element": element()}
    if second is None:
        s = mc.Solid(first, material=material, **kw)
        return [s], s, s
    a = mc.Solid(first, material=material, name=names[0], **kw)
    b = mc.Solid(second, material=material, name=names[1], **kw)
    return [a, b], a, b


def quadratic_meshes(cyl, block):
    """``--order 2``: the second-order meshes of the bodies, the cylinder's contact arc on
    its circle of radius R about (0, R)."""
    import skfem

    if isinstance(cyl, skfem.MeshTri2):
        return cyl, block  # a second-order file: gmsh's curved geometry as it is
    if not isinstance(cyl, skfem.MeshTri1) or not (
        block is None or isinstance(block, skfem.MeshTri1)
    ):
        raise SystemExit("--order 2 takes triangle meshes (P2); Q2 quads are not here yet")
    cyl = mc.meshing.second_order(cyl, "cyl_contact", (0.0, R), R)
    return cyl, None if block is None else mc.meshing.second_order(block)


def formulation(method: str):
    """The formulation of a method name, with the multiplier basis of ``--basis``."""
    if method == "mpc":
        return mc.MPC()
    return {"alm": mc.ALM, "penalty": mc.Penalty}[method](basis=BASIS)


def build_problem(cyl, block, method: str, settings=None):
    """Problem on one mesh holding both bodies (cyl is block) or on one mesh per body."""
    element = None
    if ORDER == 2:
        import skfem

        cyl, block = quadratic_meshes(cyl, block)
        element = skfem.ElementTriP2
    solids, sc, sb = body_solids(cyl, block, ("cylinder", "block"), E, NU, element)
    bcs = [
        mc.DirichletBC(sb, "block_bottom"),
        mc.DirichletBC(sc, "cyl_sym", (0,)),
        mc.DirichletBC(sb, "block_sym", (0,)),
        mc.DirichletBC(sc, "cyl_top", (1,), -APPROACH),
    ]
    pair = mc.ContactPair(slave=(sc, "cyl_contact"), master=(sb, "block_contact"),
                          smooth_master=SMOOTH_MASTER)  # fmt: skip
    if isinstance(method, str):
        method = formulation(method)
    if settings is None:
        settings = mc.NewtonSettings(**KINEMATICS)
    return mc.ContactProblem(solids, [pair], bcs, method=method, settings=settings), sc, sb


def e_star(nu: float) -> float:
    """Plane-strain contact modulus of two bodies of modulus E and Poisson ratio nu."""
    return 1.0 / (2.0 * (1.0 - nu**2) / E)


#: contact modulus of the benchmark's NU (``--nu`` changes NU; the errors take e_star(NU))
E_STAR = e_star(NU)


def hertz_errors(problem, result, sc, sb) -> dict:
    """Reactions, Hertz reference and the error measures of SPEC section 4."""
    return line_contact_errors(
        problem, result, (sb, "block_bottom"), (sc, "cyl_top"), R, R, e_star(NU)
    )


def slave_pressures(problem, result, fint: np.ndarray | None = None, R_slave: float = R):
    r"""Slave nodes of pair 0 sorted by their reference x: ``(x, w, p_mult, p_force)``
    with the reference tributary lengths w, the multiplier as nominal pressure
    :math:`D_{jj}\lambda_j / w_j` and the force-consistent pressure
    :math:`-f_j\cdot n_j / w_j` (f the internal force ``fint``, n the reference normal of
    the arc of radius ``R_slave`` centred at (0, R_slave); None without ``fint``)."""
    slave = problem.pairs[0].slave
    X = problem.X[problem.surface_nodes(slave)]
    w = slave.tributary_lengths(X)
    order = np.argsort(X[:, 0])
    x, w = X[order, 0], w[order]
    p_mult = (result.multipliers[0] * result.weights[0])[order] / w
    if fint is None:
        return x, w, p_mult, None
    f_c = fint[problem.surface_dofs(slave)[order]]
    n_ref = np.stack([X[order, 0], X[order, 1] - R_slave], axis=1) / R_slave
    p_force = -np.einsum("ij,ij->i", f_c, n_ref) / w
    return x, w, p_mult, p_force


def line_contact_errors(problem, result, bottom, top, R_slave, R_eff, e_star) -> dict:
    """Hertz line contact (plane strain) against the slave pressure of pair 0.

    ``bottom``, ``top``: (solid, boundary) whose vertical reactions give the half-model
    force; ``R_slave``: radius of the slave arc (centre (0, R_slave)); ``R_eff``: Hertz
    radius :math:`(1/R_1 + 1/R_2)^{-1}`; ``e_star``: :math:`(\\sum (1-\\nu^2)/E)^{-1}`.
    """
    fint = problem.internal_force(result.u)
    (sb, name_b), (sc, name_t) = bottom, top
    bot = sb.boundary_dofs(name_b, (1,)) + problem.dof_offset[problem.solids.index(sb)]
    tp = sc.boundary_dofs(name_t, (1,)) + problem.dof_offset[problem.solids.index(sc)]
    P_bottom = 2.0 * float(fint[bot].sum())
    P_top = -2.0 * float(fint[tp].sum())
    P = P_bottom
    a = float(np.sqrt(4 * P * R_eff / (np.pi * e_star)))
    p0 = 2 * P / (np.pi * a)
    x, w, p_mult, p_force = slave_pressures(problem, result, fint, R_slave)
    p_exact = p0 * np.sqrt(np.clip(1.0 - x**2 / a**2, 0.0, None))
    sel = x <= 1.5 * a

    def measures(p):
        e_p0 = abs(float(p.max()) - p0) / p0
        e_l2 = float(
            np.sqrt(
                np.sum(w[sel] * (p[sel] - p_exact[sel]) ** 2) / np.sum(w[sel] * p_exact[sel] ** 2)
            )
        )
        loaded = x[p > 1e-8 * p0]
        a_h = float(loaded.max()) if loaded.size else 0.0
        return e_p0, e_l2, a_h

    e_p0, e_l2, a_h = measures(p_mult)
    # max - min of the pressure error inside the contact zone, in p0: over x <= RIPPLE a
    # (the oscillation at a coarse master's node spacing; the square-root edge of the
    # Hertz pressure, whose nodal error does not depend on the master, is left out) and
    # over the whole zone x <= a
    err = (p_mult - p_exact) / p0

    def spread(limit):
        inside = err[x <= limit * a]
        return float(inside.max() - inside.min()) if inside.size else 0.0

    e_p0_f, e_l2_f, _ = measures(p_force)
    # share of e_L2^2 from the last slave node inside the Hertz contact zone (the square-root
    # edge of the Hertz pressure makes nodal point errors there largest)
    sq = w * (p_mult - p_exact) ** 2 * sel
    edge = int(np.flatnonzero(x <= a)[np.argmax(x[x <= a])])
    edge_share = float(sq[edge] / sq.sum()) if sq.sum() > 0 else 0.0
    return dict(
        P_bottom=P_bottom, P_top=P_top, dP_rel=abs(P_bottom - P_top) / abs(P), a=a, p0=p0,
        pmax=float(p_mult.max()), e_p0=e_p0, e_L2=e_l2, a_h=a_h, e_a=abs(a_h - a) / a,
        e_p0_force=e_p0_f, e_L2_force=e_l2_f, sum_wp=float(np.sum(w * p_mult)),
        e_L2_edge_share=edge_share, edge_position=float((a - x[edge]) / w[edge]),
        ripple=spread(RIPPLE), ripple_zone=spread(1.0),
    )  # fmt: skip


ERROR_HEADER = (f"{'e_p0':>7} {'e_L2':>7} {'e_a':>7} {'e_p0_f':>7} {'e_L2_f':>7} "
                f"{'edge':>5} {'ripple':>7}")  # fmt: skip


def error_columns(rec: dict) -> str:
    """The error measures of one record, in the columns of ``ERROR_HEADER``."""
    return (f"{100 * rec['e_p0']:>6.2f}% {100 * rec['e_L2']:>6.2f}% {100 * rec['e_a']:>6.2f}% "
            f"{100 * rec['e_p0_force']:>6.2f}% {100 * rec['e_L2_force']:>6.2f}% "
            f"{100 * rec['e_L2_edge_share']:>4.0f}% {100 * rec['ripple']:>6.2f}%")  # fmt: skip


def write_vtu(result, directory: str | None, name: str) -> None:
    """``--vtu DIR``: the converged step as one VTU file per solid (ParaView)."""
    if directory:
        base = Path(name).stem if name.endswith(".msh") else name
        stem = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in base)
        for path in mc.write_vtu(result, directory, name=stem):
            print(f"wrote {path}")


def set_law(name: str) -> None:
    """``--law``: the bulk law of both bodies; a finite-strain law takes the contact on
    the current geometry with the variation of the normals."""
    global LAW
    LAW = LAWS[name]
    if LAW is None:
        KINEMATICS.pop("normal_variation", None)
    else:
        KINEMATICS.update(geometry="current", normal_variation=True, normals=None)


def small_strain_difference(load, method: str, rec: dict) -> float:
    """|P - P_lin| / P_lin: the finite-strain reaction against that of linear elasticity
    with the same contact kinematics (current geometry, normal variation)."""
    global LAW
    law, LAW = LAW, None
    try:
        cyl, block = load()
        problem, sc, sb = build_problem(cyl, block, method)
        P_lin = hertz_errors(problem, problem.solve(), sc, sb)["P_bottom"]
    finally:
        LAW = law
    return abs(rec["P_bottom"] - P_lin) / abs(P_lin)


def run_case(load, method: str, repeat: int = 1, vtu: str | None = None,
             name: str = "hertz2d", profile: bool = False) -> dict:  # fmt: skip
    """Solve one mesh; ``load()`` returns (cylinder mesh, block mesh or None).
    ``profile``: the record also carries the sorted slave abscissae, tributary lengths
    and nodal pressures (``slave_x``, ``slave_w``, ``slave_p``)."""
    cyl, block = load()
    t0 = time.perf_counter()
    problem, sc, sb = build_problem(cyl, block, method)
    result = problem.solve()
    t_first = time.perf_counter() - t0
    times = []
    for _ in range(max(repeat, 1)):
        del problem, result  # each warm run starts without the previous factorisation alive
        gc.collect()
        t0 = time.perf_counter()
        problem, sc, sb = build_problem(cyl, block, method)
        result = problem.solve()
        times.append(time.perf_counter() - t0)
    rec = dict(
        method=method,
        n_nodes=int(problem.X.shape[0]),
        n_dofs=int(problem.n_dofs),
        n_slave_nodes=int(problem.pairs[0].slave.n_nodes),
        newton_iterations=int(result.newton_iterations),
        predictor_passes=int(result.predictor_passes),
        linear_solver=result.linear_solver,
        blas_threads=BLAS_THREADS,
        converged=bool(result.converged),
        size_ratio=float(result.size_ratio[0]),
        time_first_s=t_first,
        time_solve_s=statistics.median(times),
    )
    # kernel compilation or cache loading of the first call in this process
    rec["time_jit_s"] = max(t_first - rec["time_solve_s"], 0.0)
    rec.update(hertz_errors(problem, result, sc, sb))
    rec["residual_history"] = [h["res"] for h in result.history]
    if profile:
        x, w, p, _ = slave_pressures(problem, result)
        rec.update(slave_x=x.tolist(), slave_w=w.tolist(), slave_p=p.tolist())
    write_vtu(result, vtu, name)
    return rec


def elastic_solve_time(load, ordering: str | None = None, repeat: int = 1) -> float:
    """Median wall time of one plain linear elastic solve without contact (same mesh and
    Dirichlet conditions; the cylinder is held by its top and its symmetry line)."""
    import scipy.sparse.linalg as sla
    import skfem

    cyl, block = load()
    times = []
    for _ in range(max(repeat, 1)):
        t0 = time.perf_counter()
        problem, _, _ = build_problem(cyl, block, "alm")
        K = problem.stiffness()
        u = problem.u_dirichlet.copy()
        A, b, x, I = skfem.condense(K, np.zeros(problem.n_dofs), x=u, D=problem.fixed)
        if ordering is None:
            x[I] = sla.spsolve(A, b)
        else:
            # symmetric mode: diagonal pivots keep the symmetric ordering (SPD matrix)
            lu = sla.splu(A.tocsc(), permc_spec=ordering, diag_pivot_thresh=0.1,
                          options=dict(SymmetricMode=True))  # fmt: skip
            x[I] = lu.solve(b)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _memory_child(path, method, queue) -> None:
    def status(key):
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith(key):
                return float(line.split()[1]) / 1024
        return float("nan")

    cyl, block = _loader(path)()
    before = status("VmRSS")
    problem, _, _ = build_problem(cyl, block, method)
    problem.solve()
    queue.put((status("VmHWM"), status("VmHWM") - before))


def peak_memory_mb(path, method) -> tuple[float, float]:
    """(peak resident memory of a fresh process, part added by the solve), in MiB."""
    import multiprocessing as mp

    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=_memory_child, args=(path, method, queue))
    proc.start()
    out = queue.get()
    proc.join()
    return out


def pyplot():
    """matplotlib.pyplot without a display (``--plot``), or a clear exit without it."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        raise SystemExit("--plot needs matplotlib: pip install '.[plot]'") from None
    return plt


def save_figure(fig, path: str) -> None:
    """``--plot``: write ``fig`` to ``path`` and close it."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    print(f"wrote {path}")


def write_records(path: str | None, records: list[dict]) -> None:
    """``--json``: one record per mesh, written to ``path`` (nothing when None)."""
    if path:
        Path(path).write_text(json.dumps(records, indent=1))
        print(f"wrote {path}")


def _loader(path):
    """Mesh loader: a .msh path, a built-in h_c, or (h_c, quad[, block edge]) for the
    built-in meshes."""
    if isinstance(path, float):
        return lambda: mc.meshing.hertz2d_meshes(path)
    if isinstance(path, tuple):
        return lambda: mc.meshing.hertz2d_meshes(path[0], quad=path[1], block=path[2])
    import contextlib
    import io

    import skfem

    def load():
        with contextlib.redirect_stdout(io.StringIO()):  # meshio prints a blank line
            import meshio

            kinds = {c.type for c in meshio.read(path).cells}
            if "triangle6" in kinds:  # second order: curved where gmsh put the edge nodes
                if ORDER != 2:
                    raise SystemExit(f"{path}: a second-order mesh (triangle6) needs --order 2")
                return mc.meshing.read_second_order(path), None
            return skfem.MeshTri.load(path), None

    return load


def main(argv=None) -> list[dict]:
    global BASIS, APPROACH, NU
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mesh", nargs="+", help="gmsh .msh files (both bodies in one mesh)")
    ap.add_argument("--method", default="alm", choices=["alm", "penalty", "mpc"],
                    help="mpc: multipoint constraints (no multiplier unknowns)")  # fmt: skip
    ap.add_argument(
        "--basis",
        default="dual",
        choices=["dual", "standard"],
        help="multiplier basis (weights of the weighted gap)",
    )
    ap.add_argument("--approach", type=float, default=APPROACH,
                    help="prescribed downward displacement of the cylinder top")  # fmt: skip
    ap.add_argument("--repeat", type=int, default=1, help="median of N warm solves")
    ap.add_argument("--levels", type=int, nargs="+", default=sorted(LEVELS), help="built-in levels")
    ap.add_argument("--quad", action="store_true", help="built-in meshes of Q1 quads")
    ap.add_argument("--block", type=float, default=40.0,
                    help="built-in meshes: edge of the block (40 in the benchmark)")  # fmt: skip
    ap.add_argument("--json", help="write one record per mesh to this file")
    ap.add_argument("--memory", action="store_true", help="also report peak memory")
    ap.add_argument("--vtu", metavar="DIR", help="write each solved mesh as VTU files to DIR")
    ap.add_argument("--law", default="linear", choices=sorted(LAWS),
                    help="bulk law: small-strain linear elasticity, or Neo-Hookean / St. "
                         "Venant-Kirchhoff finite strain (contact on the current geometry "
                         "with normal variation; dP_small_strain compares the reaction with "
                         "the linear solution of the same kinematics)")  # fmt: skip
    add_kinematics_arguments(ap)
    add_smoothing_argument(ap)
    ap.add_argument("--order", type=int, default=1, choices=[1, 2],
                    help="polynomial order of both bodies: 2 takes P2 triangles on "
                         "second-order meshes, the cylinder's arc on its circle")  # fmt: skip
    ap.add_argument("--nu", type=float, default=NU,
                    help="Poisson ratio of both bodies (0.3 in the benchmark; near 0.5 "
                         "the P1 bodies lock)")  # fmt: skip
    args = ap.parse_args(argv)
    global SMOOTH_MASTER, ORDER
    if not (np.isfinite(args.nu) and -1.0 < args.nu < 0.5):
        ap.error(f"--nu {args.nu}: must be a Poisson ratio in (-1, 0.5)")
    NU = args.nu
    SMOOTH_MASTER = args.smooth_master
    ORDER = args.order
    if ORDER == 2 and args.quad:
        ap.error("--order 2 with --quad: Q2 quadrilaterals are not here yet")
    KINEMATICS.update(geometry=args.geometry, normals=args.normals)
    set_law(args.law)
    cases = []
    if args.mesh:
        cases = [(path, path) for path in args.mesh]
    else:
        kind = ("Q" if args.quad else "P") + str(ORDER)
        if not (np.isfinite(args.block) and args.block > 10.0):
            ap.error(f"--block {args.block}: must be a finite number > 10 (the cylinder radius)")
        size = "" if args.block == 40.0 else f" W={args.block:g}"
        cases = [
            (f"builtin-L{lvl} {kind}{size} (h_c={LEVELS[lvl]})",
             (LEVELS[lvl], args.quad, args.block))
            for lvl in args.levels
        ]  # fmt: skip
    records = []
    head = (f"{'mesh':>26} {'dofs':>7} {'slave':>5} {'its(p)':>6} {'t_first':>8} {'t_solve':>8} "
            f"{'t_elast':>8} {'ratio':>5} {ERROR_HEADER}")  # fmt: skip
    BASIS = args.basis
    if not (np.isfinite(args.approach) and args.approach > 0):
        ap.error(f"--approach {args.approach}: must be a finite number > 0")
    APPROACH = args.approach
    print(f"hertz2d, method={args.method}, basis={BASIS}, approach d={APPROACH}, "
          f"geometry={kinematics_record()['geometry']}, "
          f"normals={kinematics_record()['normals']}, "
          f"OPENBLAS_NUM_THREADS={BLAS_THREADS}")  # fmt: skip
    print("its(p): Newton iterations (predictor passes); times in s; ratio = t_solve / t_elast;")
    print("edge: share of e_L2^2 from the last slave node inside the Hertz contact zone")
    print(head)
    for name, source in cases:
        load = _loader(source)
        rec = run_case(load, args.method, args.repeat, args.vtu, str(name))
        rec["mesh"] = str(name)
        rec["basis"] = BASIS
        rec.update(kinematics_record())
        rec["approach"] = APPROACH
        rec["law"] = args.law
        rec["smooth_master"] = SMOOTH_MASTER
        rec["order"] = ORDER
        rec["nu"] = NU
        if LAW is not None:
            rec["dP_small_strain"] = small_strain_difference(load, args.method, rec)
        rec["time_elastic_s"] = elastic_solve_time(load, None, args.repeat)
        rec["time_elastic_mmd_s"] = elastic_solve_time(load, "MMD_AT_PLUS_A", args.repeat)
        fastest = min(rec["time_elastic_s"], rec["time_elastic_mmd_s"])
        rec["contact_over_elastic"] = rec["time_solve_s"] / fastest
        if args.memory:
            form = formulation(args.method)
            rec["peak_memory_mb"], rec["solve_memory_mb"] = peak_memory_mb(source, form)
        records.append(rec)
        its = f"{rec['newton_iterations']}({rec['predictor_passes']})"
        print(f"{Path(name).name:>26} {rec['n_dofs']:>7d} {rec['n_slave_nodes']:>5d} "
              f"{its:>6} {rec['time_first_s']:>8.3f} "
              f"{rec['time_solve_s']:>8.3f} {fastest:>8.3f} {rec['contact_over_elastic']:>5.2f} "
              f"{error_columns(rec)}")  # fmt: skip
        if args.memory:
            print(f"{'':>26} peak memory {rec['peak_memory_mb']:.0f} MiB "
                  f"(solve {rec['solve_memory_mb']:.0f} MiB)")  # fmt: skip
    print(LEGEND)
    write_records(args.json, records)
    return records


#: The footer of the table: what its columns measure.
LEGEND = """\
e_p0: |p_max - p0| / p0, the peak pressure against Hertz's p0; e_L2: the L2 error of the
nodal pressure over x <= 1.5 a, relative to Hertz's; e_a: |a_h - a| / a with a_h the last
loaded slave node; _f: the same from the force-consistent pressure (internal force / nodal
length). The pressure is the nominal one (force per reference length). e_L2 need not fall
with every refinement: Hertz's pressure ends in a square root at x = a, and most of e_L2^2
comes from the one node next to it (column 'edge'), whose error is set by where that node
falls within its element (docs/studies.md). ripple: max - min of (p - p_Hertz) / p0 over
x <= 0.8 a (the oscillation at the node spacing of a coarse master; the record's
ripple_zone takes the whole zone x <= a, where the square-root edge adds its own error)."""


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
