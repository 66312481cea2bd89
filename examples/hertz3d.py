"""Hertz contact of a sphere on a block (3D, quarter model, frictionless).

What it shows: 3D dual-mortar ALM (or penalty) contact of tri3 / quad4 facets on
non-matching meshes, one load step, with the error against the Hertz solution and the wall
time of every phase.

Problem: quarter model of the lower half of a sphere (R = 10, centre (0, 0, R)) on the
block [0, 40] x [0, 40] x [-40, 0], E = 200000, nu = 0.3 for both; symmetry planes x = 0
and y = 0, block bottom fixed, the sphere's top face moved down by ``--approach``
(default 0.1). Reference (Hertz): with F = 4 x the quarter-model reaction and
``1/E* = 2 (1 - nu^2)/E``, ``a = (3 F R / (4 E*))^(1/3)``, ``p0 = 3 F / (2 pi a^2)`` and
``p(r) = p0 sqrt(1 - r^2/a^2)``. Errors over the slave nodes: ``e_p0 = |max p_i - p0|/p0``,
``e_L2`` weighted by the nodal areas over r_i <= 1.5 a, ``a_h`` the largest r_i with
p_i > 1e-8 p0, ``e_a = |a_h - a|/a``; ``e_*`` use the nodal multiplier pressure
``D_jj lam_j / A_j`` (ALM) or the nodal penalty pressure, ``e_*_force`` the
force-consistent nodal pressure ``-f_i . n_i / A_i`` (f_i the nodal force of the sphere,
n_i the reference sphere normal, A_i the nodal area).

The multiplier pressure lives on the slave mesh and resolves the facets of the master; a
block finer than the sphere (``--master-ratio 0.5``, the default of the built-in
tetrahedra, or gmsh files written with ``hertz3d_gmsh.py --master-ratio``) gives the
smoother pressure (docs/usage.md).

Usage::

    python examples/hertz3d.py                          # built-in tet meshes, 3 levels
    python examples/hertz3d.py --kind hex               # the same with hexahedra
    python examples/hertz3d.py --h 0.1 0.07 --core 1.5 --growth 3   # other built-in grading
    python examples/hertz3d.py --master-ratio 1         # a block as fine as the sphere
    python examples/hertz3d.py --mesh a.msh --method alm --repeat 3 --json out.json

With ``--mesh`` the gmsh files hold both bodies with the physical groups ``sphere``,
``block`` (volumes), ``sph_contact`` (slave), ``sph_top``, ``sph_symx``, ``sph_symy``,
``block_contact`` (master), ``block_top_free``, ``block_symx``, ``block_symy``,
``block_bottom``, ``block_sides``.

``time_solve_s`` is the warm wall time of building the problem (basis, bulk assembly),
search, segmentation and all Newton iterations (median of ``--repeat``; imports, mesh
generation or reading, and JIT excluded). ``time_first_s`` is the first solve in the
process, ``time_jit_s`` the difference. ``time_assembly_s`` is the bulk assembly;
``time_search_s``, ``time_segmentation_s``, ``time_kernels_s`` (mortar integrals and
operators) and ``time_linear_s`` (all linear solves) split the rest.
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import io
import statistics
import sys
import time
from pathlib import Path

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

# hertz2d (the body set-up) comes before numpy: it sets one BLAS thread (see there)
import hertz2d  # noqa: E402
import numpy as np  # noqa: E402

import mortar_contact as mc  # noqa: E402

R = 10.0
E = 200000.0
NU = 0.3
APPROACH = 0.1
E_STAR = 1.0 / (2.0 * (1.0 - NU**2) / E)
#: The built-in meshes are sized by the Hertz radius of the prescribed approach,
#: a_d = sqrt(R d) (1.0 at the default d = 0.1; the solved a is 1.02 there), so that the
#: fine zone follows the contact when ``--approach`` changes.
#: Levels: the sphere's contact-zone cell size h_c / a_d (a / h 4.0, 6.7 and 9.9)
LEVELS = {1: 0.2, 2: 0.125, 3: 0.085}
#: core cube edge / a_d and shell growth (mortar_contact.meshing3d)
CORE = 1.3
GROWTH = 1.5
#: default block (master) cell size over the sphere's: tetrahedra carry an error of their
#: own in the block (docs/studies.md), which a finer block lowers; hexahedra do not
MASTER_RATIO = {"tet": 0.5, "hex": 1.0}
#: built-in block with a master ratio below 1: its own core / a_d (just beyond the
#: contact radius) and growth, so that the finer master stays affordable
MASTER_CORE = 1.0
MASTER_GROWTH = 3.0

#: polynomial order of both bodies (``--order``): 2 takes P2 tetrahedra or Q2 hexahedra on
#: second-order meshes whose sphere surface lies on its sphere (mc.meshing.second_order)
ORDER = 1


def quadratic_meshes(sphere, block):
    """``--order 2``: the second-order meshes of the bodies (MeshTet2 or MeshHex2), the
    edge nodes (and hexahedral facet centres) of the sphere's contact surface on its
    sphere of radius R about (0, 0, R)."""
    import skfem

    if isinstance(sphere, skfem.MeshTet2 | skfem.MeshHex2):
        return sphere, block  # a second-order file: gmsh's curved geometry as it is
    sphere = mc.meshing.second_order(sphere, "sph_contact", (0.0, 0.0, R), R)
    return sphere, None if block is None else mc.meshing.second_order(block)


def build_problem(sphere, block, method, settings=None):
    """Problem on one mesh per body (``block`` given) or one mesh holding both."""
    import skfem

    element = None
    if ORDER == 2:
        element = skfem.ElementHex2 if isinstance(sphere, skfem.MeshHex1) else skfem.ElementTetP2
    solids, ss, sb = hertz2d.body_solids(sphere, block, ("sphere", "block"), E, NU, element)
    bcs = [
        mc.DirichletBC(sb, "block_bottom"),
        mc.DirichletBC(ss, "sph_symx", (0,)),
        mc.DirichletBC(ss, "sph_symy", (1,)),
        mc.DirichletBC(sb, "block_symx", (0,)),
        mc.DirichletBC(sb, "block_symy", (1,)),
        mc.DirichletBC(ss, "sph_top", (2,), -APPROACH),
    ]
    pair = mc.ContactPair(slave=(ss, "sph_contact"), master=(sb, "block_contact"),
                          smooth_master=hertz2d.SMOOTH_MASTER)  # fmt: skip
    return mc.ContactProblem(solids, [pair], bcs, method=method, settings=settings), ss, sb


def _facet_rule(k: int, level: int = 8) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Quadrature on the reference tri3 / quad4 facet split into ``level^2`` sub-cells
    (scikit-fem's degree-4 triangle and 3-point Gauss rules on each): shape values (nq, k),
    their parametric derivatives (nq, k, 2) and weights (nq,)."""
    from skfem.quadrature import get_quadrature
    from skfem.refdom import RefLine, RefTri

    if k == 3:
        base, bw = get_quadrature(RefTri, 4)  # unit triangle, weights sum to 1/2
        pts, wts = [], []
        for i in range(level):
            for j in range(level - i):
                cells = [((i, j), (i + 1, j), (i, j + 1))]
                if i + j + 1 < level:
                    cells.append(((i + 1, j), (i + 1, j + 1), (i, j + 1)))
                for c in cells:
                    v = np.array(c, dtype=float) / level
                    pts.append(v[0] + base.T @ np.stack([v[1] - v[0], v[2] - v[0]]))
                    wts.append(bw / level**2)
        q, w = np.concatenate(pts), np.concatenate(wts)
        N = np.stack([1 - q[:, 0] - q[:, 1], q[:, 0], q[:, 1]], axis=1)
        dN = np.broadcast_to(np.array([[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]]), (q.shape[0], 3, 2))
        return N, np.array(dN), w
    g, gw = get_quadrature(RefLine, 5)  # 3 Gauss points on [0, 1]
    s = np.concatenate([-1.0 + 2.0 * (i + g[0]) / level for i in range(level)])
    ws = np.tile(2.0 * gw / level, level)
    xi, eta = (v.ravel() for v in np.meshgrid(s, s, indexing="ij"))
    w = np.outer(ws, ws).ravel()
    sx, sy = np.array([-1.0, 1.0, 1.0, -1.0]), np.array([-1.0, -1.0, 1.0, 1.0])
    N = 0.25 * (1 + sx * xi[:, None]) * (1 + sy * eta[:, None])
    dN = np.stack([0.25 * sx * (1 + sy * eta[:, None]), 0.25 * sy * (1 + sx * xi[:, None])], -1)
    return N, dN, w


def nodal_projections(X: np.ndarray, facets: np.ndarray, p) -> tuple[np.ndarray, np.ndarray]:
    r"""Nodal values of a surface field ``p(x)`` the way the discrete pressures are read.

    ``X`` (n, 3) surface nodes, ``facets`` (n_f, 3 or 4), ``p`` a function of (..., 3)
    points. Returns the force-consistent values :math:`\int p N_j / \int N_j` and the
    dual-multiplier coefficients :math:`\int p \psi_j / \int N_j`, with
    :math:`\psi = A_e N`, :math:`A_e = D_e M_e^{-1}` on every facet (the biorthogonal
    projection onto the nodal space; exact for fields linear in x).
    """
    N, dN, w = _facet_rule(facets.shape[1])
    xe = X[facets]  # (n_f, k, 3)
    x = np.einsum("qk,fkc->fqc", N, xe)
    jac = np.einsum("qka,fkc->fqac", dN, xe)
    dA = np.linalg.norm(np.cross(jac[:, :, 0], jac[:, :, 1]), axis=-1) * w  # (n_f, nq)
    pv = p(x)
    Me = np.einsum("fq,qi,qj->fij", dA, N, N)
    De = np.einsum("fq,qi->fi", dA, N)
    A = De[:, :, None] * np.linalg.inv(Me)
    psi = np.einsum("fij,qj->fqi", A, N)
    num_f, num_d, den = (np.zeros(X.shape[0]) for _ in range(3))
    np.add.at(num_f, facets, np.einsum("fq,fq,qi->fi", dA, pv, N))
    np.add.at(num_d, facets, np.einsum("fq,fq,fqi->fi", dA, pv, psi))
    np.add.at(den, facets, De)
    return num_f / den, num_d / den


def hertz_errors(problem, result, ss, sb) -> dict:
    """Reactions, the Hertz reference and the error measures."""
    fint = problem.internal_force(result.u)
    bot = sb.boundary_dofs("block_bottom", (2,)) + problem.dof_offset[problem.solids.index(sb)]
    top = ss.boundary_dofs("sph_top", (2,)) + problem.dof_offset[problem.solids.index(ss)]
    P_bottom = 4.0 * float(fint[bot].sum())
    P_top = -4.0 * float(fint[top].sum())
    F = P_bottom
    a = float((3 * F * R / (4 * E_STAR)) ** (1 / 3))
    p0 = 3 * F / (2 * np.pi * a**2)
    slave = problem.pairs[0].slave
    X = problem.X[problem.surface_nodes(slave)]
    w = slave.tributary_areas(X)
    r = np.hypot(X[:, 0], X[:, 1])
    p_mult = result.multipliers[0] * result.weights[0] / w
    f_c = fint[problem.surface_dofs(slave)]
    facets = getattr(slave, "facets3", slave.facets)
    quadratic = hasattr(slave, "facets3")
    if quadratic:
        # the forces of the slave basis's unknowns (transformed on tri6, mortar_quadratic3),
        # whose integrals are the tributary areas w
        from mortar_contact.conditions.mortar_quadratic3 import slave_nodes_transform

        f_c = slave_nodes_transform(facets, slave.family, X.shape[0], inverse=False).T @ f_c
    n_ref = (X - np.array([0.0, 0.0, R])) / R
    p_force = -np.einsum("ij,ij->i", f_c, n_ref) / w
    p_exact = p0 * np.sqrt(np.clip(1.0 - r**2 / a**2, 0.0, None))
    sel = r <= 1.5 * a

    def measures(p):
        e_p0 = abs(float(p.max()) - p0) / p0
        num = np.sum(w[sel] * (p[sel] - p_exact[sel]) ** 2)
        e_l2 = float(np.sqrt(num / np.sum(w[sel] * p_exact[sel] ** 2)))
        loaded = r[p > 1e-8 * p0]
        a_h = float(loaded.max()) if loaded.size else 0.0
        return e_p0, e_l2, a_h

    e_p0, e_l2, a_h = measures(p_mult)
    e_p0_f, e_l2_f, _ = measures(p_force)
    # max - min of the pressure error over r <= RIPPLE a, in p0 (as in hertz2d)
    inner = (p_mult - p_exact)[r <= hertz2d.RIPPLE * a] / p0
    ripple = float(inner.max() - inner.min()) if inner.size else 0.0
    # representation floor: the exact Hertz pressure read as nodal values in both ways
    floor_f, floor_d = nodal_projections(
        X, slave.facets,
        lambda x: p0 * np.sqrt(np.clip(1.0 - (x[..., 0] ** 2 + x[..., 1] ** 2) / a**2, 0.0, None)),
    )  # fmt: skip
    # contact-zone element size: mean facet size of the slave nodes inside the zone (of
    # the quadratic facets, twice that of their flat pieces, for order 2)
    h_zone = float(slave.element_sizes(X)[r <= a].mean()) * (2.0 if quadratic else 1.0)
    return dict(
        P_bottom=P_bottom, P_top=P_top, dP_rel=abs(P_bottom - P_top) / abs(F), a=a, p0=p0,
        pmax=float(p_mult.max()), e_p0=e_p0, e_L2=e_l2, a_h=a_h, e_a=abs(a_h - a) / a,
        e_p0_force=e_p0_f, e_L2_force=e_l2_f, e_L2_floor_dual=measures(floor_d)[1],
        e_L2_floor_force=measures(floor_f)[1], h_zone=h_zone, a_over_h=a / h_zone,
        sum_wp=float(np.sum(w * p_mult)), slave_nodes_in_zone=int(sel.sum()), ripple=ripple,
    )  # fmt: skip


def _solve_once(meshes, method, settings):
    t0 = time.perf_counter()
    problem, ss, sb = build_problem(*meshes, method, settings)
    problem.stiffness()
    t_asm = time.perf_counter() - t0
    result = problem.solve()
    return problem, result, ss, sb, time.perf_counter() - t0, t_asm


def run_case(load, method, repeat: int = 1, settings=None, vtu: str | None = None,
             name: str = "hertz3d") -> dict:  # fmt: skip
    meshes = load()
    problem, result, ss, sb, t_first, _ = _solve_once(meshes, method, settings)
    times, asm, phases = [], [], []
    for _ in range(max(repeat, 1)):
        del problem, result
        gc.collect()
        problem, result, ss, sb, t, t_asm = _solve_once(meshes, method, settings)
        times.append(t)
        asm.append(t_asm)
        phases.append(result.timings)
    k = int(np.argsort(times)[len(times) // 2])
    solver = problem._linear_solvers.get(result.linear_solver)
    rec = dict(
        method=method if isinstance(method, str) else type(method).__name__.lower(),
        n_nodes=int(problem.X.shape[0]), n_dofs=int(problem.n_dofs),
        n_slave_nodes=int(problem.pairs[0].slave.n_nodes),
        slave_facet_type=problem.pairs[0].slave.facet_type,
        master_facet_type=problem.pairs[0].master.facet_type,
        newton_iterations=int(result.newton_iterations), converged=bool(result.converged),
        linear_solver=result.linear_solver, size_ratio=float(result.size_ratio[0]),
        blas_threads=hertz2d.BLAS_THREADS,
        time_first_s=t_first, time_solve_s=statistics.median(times),
        time_solve_runs_s=times, time_assembly_s=asm[k],
        time_search_s=phases[k].get("search", 0.0),
        time_segmentation_s=phases[k].get("segmentation", 0.0),
        time_kernels_s=phases[k].get("kernels", 0.0),
        time_linear_s=phases[k].get("linear_solve", 0.0),
        krylov_iterations=list(getattr(solver, "iterations", []))[-result.newton_iterations:],
        amg_builds=int(getattr(solver, "builds", 0)),
    )  # fmt: skip
    rec["time_jit_s"] = max(t_first - rec["time_solve_s"], 0.0)
    rec.update(hertz_errors(problem, result, ss, sb))
    rec["residual_history"] = [h["res"] for h in result.history]
    hertz2d.write_vtu(result, vtu, name)
    return rec


def hertz_radius_estimate(approach: float) -> float:
    """a_d = sqrt(R d), the Hertz contact radius of a rigid sphere pressed by d into a
    half-space (a^2 = R d): the length scale of the built-in meshes."""
    return float(np.sqrt(R * approach))


def _loader(source, master_ratio: float = 1.0, master_core: float = MASTER_CORE, **grading):
    """Mesh loader of one case: built-in ``(h_c, kind)`` (the block with ``master_core``
    and ``MASTER_GROWTH`` when ``master_ratio`` < 1) or a gmsh file."""
    if isinstance(source, tuple):
        h_c, kind = source
        if master_ratio == 1.0:
            return lambda: mc.meshing3d.hertz3d_meshes(h_c, kind, **grading)

        def load_builtin():
            sphere, _ = mc.meshing3d.hertz3d_meshes(h_c, kind, **grading)
            _, block = mc.meshing3d.hertz3d_meshes(
                master_ratio * h_c, kind, core=master_core, growth=MASTER_GROWTH
            )
            return sphere, block

        return load_builtin

    def load():
        import skfem

        with contextlib.redirect_stdout(io.StringIO()):
            import meshio

            kinds = {c.type for c in meshio.read(source).cells}
        if "tetra10" in kinds:  # second order: curved where gmsh put the edge nodes
            if ORDER != 2:
                raise SystemExit(f"{source}: a second-order mesh (tetra10) needs --order 2")
            return mc.meshing.read_second_order(source), None
        cls = skfem.MeshHex if "hexahedron" in kinds else skfem.MeshTet
        with contextlib.redirect_stdout(io.StringIO()):
            return cls.load(source), None

    return load


def main(argv=None) -> list[dict]:
    global APPROACH
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mesh", nargs="+", help="gmsh .msh files (both bodies in one mesh)")
    ap.add_argument("--method", default="alm", choices=["alm", "penalty", "mpc"],
                    help="mpc: multipoint constraints (no multiplier unknowns)")  # fmt: skip
    ap.add_argument("--kind", default="tet", choices=["tet", "hex"], help="built-in meshes")
    ap.add_argument("--levels", type=int, nargs="+", default=sorted(LEVELS))
    ap.add_argument("--h", type=float, nargs="+", help="built-in meshes of these h_c instead")
    ap.add_argument(
        "--core",
        type=float,
        default=None,
        help="built-in meshes: edge of the uniform core cube around the contact (default "
        "CORE sqrt(R d))",
    )
    ap.add_argument(
        "--growth",
        type=float,
        default=GROWTH,
        help="built-in meshes: radial / tangential cell size outside the core",
    )
    ap.add_argument(
        "--master-ratio",
        type=float,
        default=None,
        help="built-in meshes: block (master) cell size over the sphere's (default 0.5 for "
        "tet, 1 for hex); below 1 the block gets its own core MASTER_CORE and growth "
        "MASTER_GROWTH",
    )
    ap.add_argument("--approach", type=float, default=APPROACH)
    ap.add_argument("--linear-solver", default="auto",
                    choices=["auto", "direct", "amg", "interface"])  # fmt: skip
    ap.add_argument("--repeat", type=int, default=1, help="median of N warm solves")
    ap.add_argument("--json", help="write one record per mesh to this file")
    ap.add_argument("--vtu", metavar="DIR", help="write each solved mesh as VTU files to DIR")
    ap.add_argument("--law", default="linear", choices=sorted(hertz2d.LAWS),
                    help="bulk law (as in hertz2d.py): a finite-strain law takes the contact "
                         "on the current geometry with normal variation")  # fmt: skip
    hertz2d.add_kinematics_arguments(ap)
    hertz2d.add_smoothing_argument(ap)
    ap.add_argument("--order", type=int, default=1, choices=[1, 2],
                    help="polynomial order of both bodies: 2 takes P2 tetrahedra on "
                         "second-order meshes, or Q2 hexahedra (--kind hex), the sphere's "
                         "surface on its sphere")  # fmt: skip
    args = ap.parse_args(argv)
    global ORDER
    ORDER = args.order
    hertz2d.set_law(args.law)
    hertz2d.SMOOTH_MASTER = args.smooth_master
    if not (np.isfinite(args.approach) and args.approach > 0):
        ap.error(f"--approach {args.approach}: must be a finite number > 0")
    if args.master_ratio is None:
        args.master_ratio = MASTER_RATIO[args.kind]
    if not (np.isfinite(args.master_ratio) and args.master_ratio > 0):
        ap.error(f"--master-ratio {args.master_ratio}: must be a finite number > 0")
    APPROACH = args.approach
    a_d = hertz_radius_estimate(APPROACH)
    if args.mesh:
        cases = [(p, p) for p in args.mesh]
    else:
        hs = args.h or [round(LEVELS[k] * a_d, 12) for k in args.levels]
        if args.core is None:
            args.core = CORE * a_d
        tag = "" if args.master_ratio == 1.0 else f" m={args.master_ratio:g}"
        cases = [(f"builtin {args.kind} h_c={h:g}{tag}", (h, args.kind)) for h in hs]
    settings = (
        mc.NewtonSettings(linear_solver=args.linear_solver, geometry="current",
                          normal_variation=True)
        if hertz2d.LAW is not None
        else mc.NewtonSettings(linear_solver=args.linear_solver, geometry=args.geometry,
                               normals=args.normals)
    )  # fmt: skip
    print(
        f"hertz3d, method={args.method}, approach d={APPROACH}, "
        f"OPENBLAS_NUM_THREADS={hertz2d.BLAS_THREADS}"
    )
    print("its: Newton iterations; times in s (t_solve warm, incl. bulk assembly t_asm)")
    print(f"{'mesh':>24} {'dofs':>7} {'a/h':>5} {'its':>3} {'t_first':>7} {'t_solve':>7} "
          f"{'t_asm':>6} {'t_lin':>6} {'t_mortar':>8} {'e_p0':>6} {'e_L2':>6} {'e_a':>6} "
          f"{'e_p0_f':>6} {'e_L2_f':>6} {'floor':>6} {'ripple':>6}")  # fmt: skip
    records = []
    for name, source in cases:
        load = _loader(source, args.master_ratio, MASTER_CORE * a_d, core=args.core,
                       growth=args.growth)  # fmt: skip
        if ORDER == 2:
            load = (lambda base: lambda: quadratic_meshes(*base()))(load)
        rec = run_case(load, args.method, args.repeat, settings, args.vtu, str(name))
        rec["mesh"] = str(name)
        rec["approach"] = APPROACH
        rec["order"] = ORDER
        rec["master_ratio"] = args.master_ratio if not args.mesh else None
        rec.update(
            geometry=settings.geometry,
            normals=settings.normal_source,
            law=args.law,
            normal_variation=settings.normal_variation,
            smooth_master=args.smooth_master,
        )
        records.append(rec)
        mortar = rec["time_search_s"] + rec["time_segmentation_s"] + rec["time_kernels_s"]
        print(f"{Path(name).name:>24} {rec['n_dofs']:>7d} {rec['a_over_h']:>5.1f} "
              f"{rec['newton_iterations']:>3d} {rec['time_first_s']:>7.2f} "
              f"{rec['time_solve_s']:>7.2f} {rec['time_assembly_s']:>6.2f} "
              f"{rec['time_linear_s']:>6.2f} {mortar:>8.2f} {100 * rec['e_p0']:>5.2f}% "
              f"{100 * rec['e_L2']:>5.2f}% {100 * rec['e_a']:>5.2f}% "
              f"{100 * rec['e_p0_force']:>5.2f}% {100 * rec['e_L2_force']:>5.2f}% "
              f"{100 * rec['e_L2_floor_dual']:>5.2f}% {100 * rec['ripple']:>5.2f}%")  # fmt: skip
        if rec["krylov_iterations"]:
            print(f"{'':>24} {rec['linear_solver']}: Krylov iterations "
                  f"{rec['krylov_iterations']}, hierarchy builds {rec['amg_builds']}")  # fmt: skip
    hertz2d.write_records(args.json, records)
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
