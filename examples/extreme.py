"""Stiff and extreme cases: each case a row with its outcome.

What it shows: the solvers on the inputs that break contact codes — moduli ratios up to
1e6 both ways, nearly incompressible bodies (P1 and P2), ALM and penalty parameters far
from their defaults, initial penetration, gaps beyond the search reach, grazing contact,
slave/master size ratios 1:10 and 10:1, a curved master, slave nodes on master vertices
and edges, loads from 1e-12 to 1e3 times the benchmark's, two unit systems, and
degenerate meshes; then the same kind of cases on the other routes: Coulomb friction
(a frictional push with mu up to 1e3 and dissimilar moduli, gross slip at mu = 1e-6 and
at a moduli ratio of 1e6), Neo-Hookean bodies (moduli ratios, nu = 0.49, friction, an
approach of twelve elements in one step with step splitting) and P2 tetrahedra in 3D
(ALM, a moduli ratio, MPC). Every case either converges (with its Newton iterations and,
where an analytic value exists, its error) or stops with a specific error; none may
return NaN or an answer that is silently wrong.

The 3D rows take the hertz3d quarter model on built-in tetrahedra (h_c 0.3, approach
0.1). The base problem of the others is the hertz2d set-up (cylinder R = 10 on a block
40 × 40, E = 200000, nu = 0.3, built-in mesh of contact size ``--h``, approach 0.3).
``e_p0`` is the peak pressure against the Hertz p0 of the computed force (plane strain in
2D), with the contact modulus of both bodies; ``e_ref`` the difference from a reference
solution of the same problem where the case changes only how it is posed (units, the
roles of the bodies); ``e_patch`` the displacement error of a flat patch test; ``e_mu``
the friction ratio |Fx/Fy| against mu in gross slip. Load histories (friction) count the
Newton iterations of all their steps.

Usage::

    python examples/extreme.py --json out.json
"""

from __future__ import annotations

import argparse
import json
import logging
import sys
import time
import warnings
from pathlib import Path

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
sys.path.insert(0, str(HERE))

# hertz2d comes before numpy: it sets one BLAS thread (see there)
import hertz2d  # noqa: E402
import numpy as np  # noqa: E402
import skfem  # noqa: E402

import mortar_contact as mc  # noqa: E402
from mortar_contact.errors import ContactInputError, ConvergenceError  # noqa: E402

R = 10.0
E = 200000.0
NU = 0.3
APPROACH = 0.3
H = 0.25


def e_star(e1: float, e2: float, nu1: float = NU, nu2: float = NU) -> float:
    """Plane-strain contact modulus of two bodies."""
    return 1.0 / ((1 - nu1**2) / e1 + (1 - nu2**2) / e2)


def hertz_problem(h=H, e_cyl=E, e_block=E, nu=NU, method="alm", approach=APPROACH,
                  offset=0.0, h_block=None, order=1, swap=False, scale=1.0,
                  block_mesh=None, material=None, friction=None, settings=None,
                  push_steps=1):  # fmt: skip
    """The hertz2d problem: cylinder moved by ``offset`` along y before the step (negative:
    into the block), its top by ``-approach``; lengths times ``scale`` (moduli divided by
    ``scale**2`` when the units change, see the unit case); ``swap``: the block is the
    slave. ``material``: a hyperelastic law (class) of both bodies; ``friction``: the
    pair's law; ``push_steps`` > 1: the approach is a ramp over [0, 1], to be solved in
    that many steps (a frictional push)."""
    cyl, _ = mc.meshing.hertz2d_meshes(h, R)
    block = block_mesh if block_mesh is not None else mc.meshing.hertz2d_meshes(h_block or h, R)[1]
    if offset:
        cyl = skfem.MeshTri(cyl.p + np.array([[0.0], [offset]]), cyl.t, _boundaries=cyl.boundaries)
    if scale != 1.0:
        cyl = skfem.MeshTri(cyl.p * scale, cyl.t, _boundaries=cyl.boundaries)
        block = skfem.MeshTri(block.p * scale, block.t, _boundaries=block.boundaries)
    element = None
    if order == 2:
        cyl = mc.meshing.second_order(cyl, "cyl_contact", (0.0, (R + offset) * scale), R * scale)
        block = mc.meshing.second_order(block)
        element = skfem.ElementTriP2()
    kw = {} if element is None else {"element": element}
    if material is None:
        sc = mc.Solid(cyl, E=e_cyl, nu=nu, name="cylinder", **kw)
        sb = mc.Solid(block, E=e_block, nu=nu, name="block", **kw)
    else:
        sc = mc.Solid(cyl, material=material(E=e_cyl, nu=nu), name="cylinder", **kw)
        sb = mc.Solid(block, material=material(E=e_block, nu=nu), name="block", **kw)
    ramp = mc.Ramp(0.0, 1.0) if push_steps > 1 else None
    bcs = [
        mc.DirichletBC(sb, "block_bottom"),
        mc.DirichletBC(sc, "cyl_sym", (0,)),
        mc.DirichletBC(sb, "block_sym", (0,)),
        mc.DirichletBC(sc, "cyl_top", (1,), -approach * scale, history=ramp),
    ]
    slave, master = (sc, "cyl_contact"), (sb, "block_contact")
    if swap:
        slave, master = master, slave
    pair = mc.ContactPair(slave=slave, master=master, friction=friction)
    if isinstance(method, str):
        method = {"alm": mc.ALM(), "penalty": mc.Penalty(), "mpc": mc.MPC()}[method]
    pr = mc.ContactProblem([sc, sb], [pair], bcs, method=method, settings=settings)
    pr.push_steps = push_steps
    return pr, sc, sb


def hertz_e_p0(problem, result, sc, sb, e_cyl, e_block, nu=NU) -> dict:
    """e_p0 (and e_L2) against the plane-strain Hertz solution of the computed force (none
    when the bodies do not touch)."""
    fint = problem.internal_force(result.u)
    bot = sb.boundary_dofs("block_bottom", (1,)) + problem.dof_offset[1]
    if not 2.0 * float(fint[bot].sum()) > 0.0:
        return dict(P=0.0, max_pressure=float(np.max(result.pressure[0])))
    if problem.pairs[0].slave.solid is not sc:
        # the block is the slave: its pressure is that of the cylinder's contact
        fint = problem.internal_force(result.u)
        bot = sb.boundary_dofs("block_bottom", (1,)) + problem.dof_offset[1]
        P = 2.0 * float(fint[bot].sum())
        a = float(np.sqrt(4 * P * R / (np.pi * e_star(e_cyl, e_block, nu, nu))))
        p0 = 2 * P / (np.pi * a)
        p = result.pressure[0]
        return dict(e_p0=abs(float(p.max()) - p0) / p0, P=P, a=a)
    rec = hertz2d.line_contact_errors(problem, result, (sb, "block_bottom"), (sc, "cyl_top"),
                                      R, R, e_star(e_cyl, e_block, nu, nu))  # fmt: skip
    out = dict(P=rec["P_bottom"], a=rec["a"], a_over_h=rec["a"] / _h_zone(problem))
    if out["a_over_h"] >= RESOLVED:
        out.update(e_p0=rec["e_p0"], e_L2=rec["e_L2"], e_a=rec["e_a"])
    return out


#: a contact half-width of fewer slave elements than this is not resolved: its peak
#: pressure is not compared with Hertz's (one node carries the force)
RESOLVED = 2.0


def _h_zone(problem) -> float:
    """The slave's element size at its first contact point (x = 0)."""
    slave = problem.pairs[0].slave
    X = problem.X[problem.surface_nodes(slave)]
    return float(slave.element_sizes(X)[np.argmin(np.abs(X[:, 0]))])


class _Collect(logging.Handler):
    """The warnings the package logs during one case."""

    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.messages: list[str] = []

    def emit(self, record: logging.LogRecord) -> None:
        self.messages.append(record.getMessage())


def _solve(build, measure=None) -> dict:
    """Build and solve one case: the outcome and its numbers, or the error it raised,
    with the warnings logged on the way."""
    t0 = time.perf_counter()
    handler = _Collect()
    logger = logging.getLogger("mortar_contact")
    logger.addHandler(handler)
    try:
        problem, *bodies = build()
        steps = getattr(problem, "push_steps", 1)
        times = getattr(problem, "times", None)
        if times is None and steps > 1:
            times = np.linspace(0.0, 1.0, steps + 1)[1:]
        if times is not None:  # a load history: the last step's state, every step's iterations
            results = problem.solve_history(times)
            result = results[-1]
            its = sum(r.newton_iterations for r in results)
        else:
            result = problem.solve()
            its = result.newton_iterations
    except (ContactInputError, ConvergenceError) as exc:
        return dict(outcome=f"{type(exc).__name__}: {str(exc).splitlines()[0][:400]}",
                    converged=False, time_s=time.perf_counter() - t0,
                    warnings=len(handler.messages))  # fmt: skip
    finally:
        logger.removeHandler(handler)
    rec = dict(outcome="converged", converged=True, newton_iterations=its,
               time_s=time.perf_counter() - t0, finite=bool(np.all(np.isfinite(result.u))),
               n_active=int(sum(a.sum() for a in result.active)),
               warnings=len(handler.messages),
               warning=handler.messages[0][:160] if handler.messages else "")  # fmt: skip
    if measure is not None:
        rec.update(measure(problem, result, *bodies))
    rec["_u"] = result.u
    rec["_p"] = result.pressure[0] if result.pressure else None
    return rec


def patch_problem(nx_lower: int, nx_upper: int, method="alm", sliver: bool = False):
    """Two blocks under a uniform pressure, lower (master) with ``nx_lower`` cells along
    x, upper with ``nx_upper``; ``sliver``: the upper block's first row of cells 1e-6 of
    the others' height."""
    P = 7.0

    def block(y0, y1, nx, ny, thin=False):
        ys = np.linspace(y0, y1, ny + 1)
        if thin:
            ys[1] = y0 + 1e-6 * (y1 - y0) / ny
        m = skfem.MeshTri.init_tensor(np.linspace(0, 1, nx + 1), ys)
        return m.with_boundaries({"bottom": lambda x: np.isclose(x[1], y0),
                                  "top": lambda x: np.isclose(x[1], y1),
                                  "left": lambda x: np.isclose(x[0], 0.0)})  # fmt: skip

    lo = mc.Solid(block(-1, 0, nx_lower, 4), E=1e3, nu=NU, name="lower")
    up = mc.Solid(block(0, 1, nx_upper, 4, sliver), E=1e3, nu=NU, name="upper")
    pr = mc.ContactProblem(
        [lo, up], [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))],
        dirichlet=[mc.DirichletBC(lo, "bottom", (1,)), mc.DirichletBC(lo, "left", (0,)),
                   mc.DirichletBC(up, "left", (0,))],
        loads=[mc.TractionLoad(up, "top", (0.0, -P))], method=method,
    )  # fmt: skip

    def measure(problem, result, *_):
        X = problem.X
        ue = np.stack([NU * P * (1 + NU) / 1e3 * X[:, 0], -P * (1 - NU**2) / 1e3 * (X[:, 1] + 1)],
                      axis=1)  # fmt: skip
        u = result.u[problem.node_dofs]
        return dict(e_patch=float(np.abs(u - ue).max() / np.abs(ue).max()))

    return pr, measure


def cases(h: float) -> list[tuple[str, str, object, object]]:
    """``(group, label, build, measure)`` of every case."""
    out = []

    def hz(**kw):
        e_c, e_b, nu = kw.get("e_cyl", E), kw.get("e_block", E), kw.get("nu", NU)
        kw = {"h": h, **kw}
        return (
            lambda: hertz_problem(**kw),
            lambda pr, r, sc, sb: hertz_e_p0(pr, r, sc, sb, e_c, e_b, nu),
        )

    for ratio in (1e-6, 1e-3, 1.0, 1e3, 1e6):
        e_c, e_b = (E * ratio, E) if ratio >= 1 else (E, E / ratio)
        out.append(("moduli ratio", f"E_cyl/E_block = {ratio:g}", *hz(e_cyl=e_c, e_block=e_b)))
    for nu in (0.3, 0.49, 0.499, 0.4999):
        for order in (1, 2):
            out.append(("Poisson ratio", f"nu = {nu:g}, P{order}", *hz(nu=nu, order=order)))
    for f in (1e-3, 1.0, 1e3, 1e6):
        out.append(("ALM parameter", f"{f:g} x default", *hz(method=mc.ALM(penalty_factor=f))))
    for f in (1e-3, 1.0, 1e3, 1e6):
        out.append(("penalty parameter", f"{f:g} x default",
                    *hz(method=mc.Penalty(penalty_factor=100.0 * f))))  # fmt: skip
    for depth in (0.5, 1.0):
        out.append(("initial penetration", f"{depth:g} element, no approach",
                    *hz(offset=-depth * h, approach=0.0)))  # fmt: skip
    out.append(("gap beyond the search reach", "gap 4 elements, approach 0.3 + gap",
                *hz(offset=4 * h, approach=APPROACH + 4 * h)))  # fmt: skip
    out.append(("gap beyond the search reach", "gap 20, no approach",
                *hz(offset=20.0, approach=0.0)))  # fmt: skip
    out.append(("grazing contact", "approach 1e-9", *hz(approach=1e-9)))
    out.append(("size ratio", "slave : master = 1 : 10", *hz(h_block=10 * h)))
    out.append(("size ratio", "slave : master = 10 : 1", *hz(h=10 * h, h_block=h)))
    out.append(("curved master", "the block is the slave", *hz(swap=True)))
    for load in (1e-12, 1e-6, 1e3):
        out.append(("load", f"{load:g} x the approach", *hz(approach=APPROACH * load)))
    out.append(("unit system", "m-N-Pa (lengths 1e-3, E 1e6)",
                hz(scale=1e-3, e_cyl=E * 1e6, e_block=E * 1e6)[0], None))  # fmt: skip
    for label, nx in (("slave nodes on master vertices", (6, 6)),
                      ("slave nodes on master edge midpoints", (3, 6))):  # fmt: skip
        pr, measure = patch_problem(*nx)
        out.append(("node positions", label, lambda pr=pr: (pr,), measure))
    pr, measure = patch_problem(5, 7, sliver=True)
    out.append(("degenerate mesh", "a row of slivers (1e-6 thick)", lambda pr=pr: (pr,), measure))
    for ratio in (1e-6, 1.0, 1e6):
        e_s, e_b = (E * ratio, E) if ratio >= 1 else (E, E / ratio)
        out.append(("3D moduli ratio", f"E_sphere/E_block = {ratio:g}",
                    lambda e_s=e_s, e_b=e_b: hertz3d_problem(e_sphere=e_s, e_block=e_b),
                    lambda pr, r, ss, sb, e_s=e_s, e_b=e_b: hertz3d_e_p0(pr, r, ss, sb, e_s,
                                                                         e_b)))  # fmt: skip
    for label, method in (("ALM 1e6 x default", mc.ALM(penalty_factor=1e6)),
                          ("penalty 1e3 x default", mc.Penalty(penalty_factor=1e5)),
                          ("MPC", mc.MPC())):  # fmt: skip
        out.append(("3D parameters", label, lambda m=method: hertz3d_problem(method=m),
                    lambda pr, r, ss, sb: hertz3d_e_p0(pr, r, ss, sb, E, E)))  # fmt: skip
    # friction: a frictional push (five steps, the half model holds the symmetry line);
    # e_p0 against Hertz of the computed force, whose pressure friction changes little
    for label, mu, ratio in (("mu 0.3, equal moduli", 0.3, 1.0),
                             ("mu 1e3 (full stick)", 1e3, 1.0),
                             ("mu 0.3, E_cyl/E_block = 1e3", 0.3, 1e3),
                             ("mu 0.3, E_cyl/E_block = 1e-3", 0.3, 1e-3)):  # fmt: skip
        e_c, e_b = (E * ratio, E) if ratio >= 1 else (E, E / ratio)
        out.append(("friction", label, *hz(e_cyl=e_c, e_block=e_b, friction=mc.Coulomb(mu),
                                           push_steps=5)))  # fmt: skip
    for label, mu, ratio in (("gross slip, mu 0.3", 0.3, 1.0),
                             ("gross slip, mu 0.3, E ratio 1e6", 0.3, 1e6),
                             ("gross slip, mu 1e-6", 1e-6, 1.0)):  # fmt: skip
        out.append(("friction", label, lambda mu=mu, r=ratio: sliding_blocks(mu, r),
                    lambda pr, r, *_, mu=mu: slip_ratio_error(r, mu)))  # fmt: skip
    # finite strain (Neo-Hookean bodies; contact on the current geometry)
    nh = mc.NeoHookean
    for label, kw in (("Neo-Hookean, equal moduli", {}),
                      ("Neo-Hookean, E_cyl/E_block = 1e3", {"e_cyl": E * 1e3}),
                      ("Neo-Hookean, E_cyl/E_block = 1e-3", {"e_block": E * 1e3}),
                      ("Neo-Hookean, nu = 0.49", {"nu": 0.49}),
                      ("Neo-Hookean, nu = 0.49, max_splits 3",
                       {"nu": 0.49, "settings": mc.NewtonSettings(
                           geometry="current", normal_variation=True, max_splits=3)}),
                      ("Neo-Hookean, friction mu 0.3", {"friction": mc.Coulomb(0.3),
                                                        "push_steps": 5})):  # fmt: skip
        out.append(("finite strain", label, *hz(material=nh, **kw)))
    out.append(("finite strain", "Neo-Hookean, approach 3 (12 elements) in one step",
                hz(material=nh, approach=3.0,
                   settings=mc.NewtonSettings(geometry="current", normal_variation=True,
                                              max_splits=4))[0], None))  # fmt: skip
    for label, kw in (("P2 tetrahedra, ALM", {}),
                      ("P2 tetrahedra, E_sphere/E_block = 1e3", {"e_sphere": 1e3 * E}),
                      ("P2 tetrahedra, MPC", {"method": mc.MPC()})):  # fmt: skip
        e_s = kw.get("e_sphere", E)
        out.append(("3D quadratic", label, lambda kw=kw: hertz3d_problem(order=2, **kw),
                    lambda pr, r, ss, sb, e_s=e_s: hertz3d_e_p0(pr, r, ss, sb, e_s,
                                                                E)))  # fmt: skip
    for defect in ("flat", "folded"):
        out.append(("degenerate mesh", f"a {defect} cell in the block",
                    lambda d=defect: hertz_problem(h=h, block_mesh=_defective_block(h, d)),
                    None))  # fmt: skip
    return out


def hertz3d_problem(h=0.3, e_sphere=E, e_block=E, method="alm", solver="auto", order=1):
    """The hertz3d quarter model (sphere R = 10 on a block 40^3, built-in tetrahedra of
    contact size ``h``, approach 0.1) with the two moduli; ``order`` 2: P2 tetrahedra on
    second-order meshes whose contact surface lies on the sphere (tri6 facets)."""
    sphere, block = mc.meshing3d.hertz3d_meshes(h, "tet")
    kw = {}
    if order == 2:
        sphere = mc.meshing.second_order(sphere, "sph_contact", (0.0, 0.0, R), R)
        block = mc.meshing.second_order(block)
        kw["element"] = skfem.ElementTetP2()
    ss = mc.Solid(sphere, E=e_sphere, nu=NU, name="sphere", **kw)
    sb = mc.Solid(block, E=e_block, nu=NU, name="block", **kw)
    bcs = [mc.DirichletBC(sb, "block_bottom"), mc.DirichletBC(ss, "sph_symx", (0,)),
           mc.DirichletBC(ss, "sph_symy", (1,)), mc.DirichletBC(sb, "block_symx", (0,)),
           mc.DirichletBC(sb, "block_symy", (1,)),
           mc.DirichletBC(ss, "sph_top", (2,), -0.1)]  # fmt: skip
    pair = mc.ContactPair(slave=(ss, "sph_contact"), master=(sb, "block_contact"))
    if isinstance(method, str):
        method = {"alm": mc.ALM(), "penalty": mc.Penalty(), "mpc": mc.MPC()}[method]
    settings = mc.NewtonSettings(linear_solver=solver)
    return mc.ContactProblem([ss, sb], [pair], bcs, method=method, settings=settings), ss, sb


def hertz3d_e_p0(problem, result, ss, sb, e_sphere, e_block) -> dict:
    """e_p0 against the Hertz p0 of the computed force F (4 × the quarter's reaction),
    :math:`a = (3FR/4E^*)^{1/3}`, :math:`p_0 = 3F/(2\\pi a^2)`."""
    fint = problem.internal_force(result.u)
    bot = sb.boundary_dofs("block_bottom", (2,)) + problem.dof_offset[1]
    F = 4.0 * float(fint[bot].sum())
    a = (3 * F * R / (4 * e_star(e_sphere, e_block))) ** (1 / 3)
    p0 = 3 * F / (2 * np.pi * a**2)
    return dict(P=F, a=a, e_p0=abs(float(np.max(result.pressure[0])) - p0) / p0)


def sliding_blocks(mu: float, ratio: float = 1.0):
    """A block (slave, modulus 1e3 ratio) pressed by 0.01 onto another (1e3) over [0, 1],
    then dragged sideways by 0.05 over [1, 2] into gross slip, Coulomb ``mu``; solved in
    three steps (t = 1, 1.5, 2)."""

    def block(y0, y1, nx, ny):
        return skfem.MeshTri.init_tensor(np.linspace(0, 1, nx + 1),
                                         np.linspace(y0, y1, ny + 1)).with_defaults()  # fmt: skip

    lo = mc.Solid(block(-1.0, 0.0, 6, 4), E=1e3, nu=NU, name="lower")
    up = mc.Solid(block(0.0, 1.0, 5, 4), E=1e3 * ratio, nu=NU, name="upper")
    pr = mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"), friction=mc.Coulomb(mu))],
        dirichlet=[mc.DirichletBC(lo, "bottom"),
                   mc.DirichletBC(up, "top", (1,), -0.01, history=mc.Ramp(0.0, 1.0)),
                   mc.DirichletBC(up, "top", (0,), 0.05, history=mc.Ramp(1.0, 2.0))],
    )  # fmt: skip
    pr.push_steps = 0  # (solved by its own history, see _solve)
    pr.times = [1.0, 1.5, 2.0]
    return (pr,)


def slip_ratio_error(result, mu: float) -> dict:
    """|Fx / Fy - mu| / mu of the slave's resultant, and whether every active node slips."""
    c = result.contact[0]
    fx, fy = c.resultant
    return dict(e_mu=abs(abs(fx) / fy - mu) / mu, all_slip=bool(not np.any(c.stick[c.active])))


def _defective_block(h: float, defect: str):
    """The hertz2d block with one cell made flat (two vertices on each other) or folded
    (an interior vertex moved across its neighbours)."""
    block = mc.meshing.hertz2d_meshes(h, R)[1]
    p = block.p.copy()
    k = int(np.argmin(np.linalg.norm(p - np.array([[10.0], [-10.0]]), axis=0)))
    if defect == "flat":
        e = int(np.flatnonzero((block.t == k).any(axis=0))[0])
        a, b = [v for v in block.t[:, e] if v != k][:2]
        p[:, k] = 0.5 * (p[:, a] + p[:, b])  # on the opposite edge: zero area
    else:
        p[0, k] += 20.0 * h
    return skfem.MeshTri(p, block.t, _boundaries=block.boundaries)


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--h", type=float, default=H, help="contact-zone cell size")
    ap.add_argument("--groups", nargs="+", help="run only these groups of cases")
    ap.add_argument("--json")
    args = ap.parse_args(argv)
    # the package's warnings are counted per case instead of printed; both settings are
    # restored on return (a caller, e.g. a test session, keeps its own)
    logger = logging.getLogger("mortar_contact")
    propagate = logger.propagate
    logger.propagate = False
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            return _run(args)
    finally:
        logger.propagate = propagate


def _run(args) -> list[dict]:
    """The table of :func:`main`."""
    base = _solve(
        lambda: hertz_problem(h=args.h), lambda pr, r, sc, sb: hertz_e_p0(pr, r, sc, sb, E, E)
    )
    print(f"extreme: hertz2d h={args.h} (base case e_p0 {100 * base['e_p0']:.2f} %); errors "
          "relative; warn: warnings logged")  # fmt: skip
    print(f"{'group':<30} {'case':<40} {'outcome':<12} {'its':>4} {'warn':>4} {'error':>30}")
    records = []
    for group, label, build, measure in cases(args.h):
        if args.groups and group not in args.groups:
            continue
        rec = _solve(build, measure)
        rec.update(group=group, case=label)
        if group == "unit system" and rec["converged"]:
            # the pressure in Pa against the base case's MPa
            pb = base["_p"]
            rec["e_ref"] = float(np.abs(rec["_p"] * 1e-6 - pb).max() / np.abs(pb).max())
        if group == "curved master" and rec["converged"]:
            rec["dP_ref"] = abs(rec["P"] - base_force(args.h)) / base_force(args.h)
        rec.pop("_u", None), rec.pop("_p", None)
        err = error_text(rec)
        out = "converged" if rec["converged"] else rec["outcome"].split(":")[0]
        its = rec.get("newton_iterations", "")
        print(f"{group:<30} {label:<40} {out:<12} {its!s:>4} {rec['warnings']:>4} {err:>30}")
        if not rec["converged"]:
            print(f"{'':<30}   {rec['outcome'][:120]}")
        elif rec["warnings"]:
            print(f"{'':<30}   warning: {rec['warning'][:110]}")
        records.append(rec)
    if args.json:
        Path(args.json).write_text(json.dumps(records, indent=1, default=float))
    return records


#: the error measures of a case, in the order they are printed
ERROR_KEYS = ("e_p0", "e_ref", "e_patch", "dP_ref", "e_mu")


def error_text(rec: dict) -> str:
    """The errors of one case's record (``e_p0 3.19e-03, ...``); a contact zone below
    :data:`RESOLVED` elements is named instead of compared."""
    if rec.get("a_over_h") is not None and rec.get("e_p0") is None:
        return f"a/h {rec['a_over_h']:.1e} (unresolved)"
    return ", ".join(f"{k} {rec[k]:.2e}" for k in ERROR_KEYS if rec.get(k) is not None)


def base_force(h: float) -> float:
    """The half-model force of the base case."""
    pr, sc, sb = hertz_problem(h=h)
    r = pr.solve()
    return hertz_e_p0(pr, r, sc, sb, E, E)["P"]


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
