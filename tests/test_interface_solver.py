"""The interface (substructured) linear back end reproduces the direct condensed solver.

The interface solver eliminates the bulk exactly, so its Newton iterates are those of the
direct solver up to round-off: same displacement, multipliers and iteration count.
"""

import numpy as np
import pytest
import scipy.sparse as sp
import skfem
from scipy.sparse.linalg import splu

import mortar_contact as mc
from mortar_contact.solvers.interface import interface_dofs
from mortar_contact.solvers.ordering import nested_dissection
from tests.test_patch import make_problem


def hertz_problem(solver, method="alm"):
    from examples import hertz2d

    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    settings = mc.NewtonSettings(linear_solver=solver)
    return hertz2d.build_problem(cyl, block, method, settings)[0]


def _rel(a, b):
    return np.abs(a - b).max() / np.abs(b).max()


@pytest.mark.parametrize(
    "method", ["alm", "penalty", mc.ALM(basis="standard")], ids=["alm", "penalty", "standard"]
)
def test_interface_matches_direct_on_hertz(method):
    res = {}
    for solver in ("direct", "interface"):
        pr = hertz_problem(solver, method)
        res[solver] = (pr, pr.solve())
    (_, rd), (pi, ri) = res["direct"], res["interface"]
    # the direct path runs the linear predictor's active-set passes as Newton iterations;
    # the interface path solves that predictor exactly in one (dense LCP)
    assert rd.predictor_passes == 0 and ri.predictor_passes >= 1
    assert ri.newton_iterations < rd.newton_iterations
    assert _rel(ri.u, rd.u) < 1e-9
    assert _rel(ri.multipliers[0], rd.multipliers[0]) < 1e-8
    assert np.array_equal(ri.active[0], rd.active[0])
    # the interior recovered by the final sparse solve is in equilibrium
    K, f = pi.stiffness(), pi.external_force()
    interior = np.setdiff1d(pi.free, interface_dofs(pi))
    r = (K @ ri.u - f)[interior]
    assert np.linalg.norm(r) < 1e-10 * np.linalg.norm(K @ ri.u)


def test_lcp_predictor_is_the_geometrically_linear_solution():
    res = {}
    for solver in ("direct", "interface"):
        pr = hertz_problem(solver)
        pr.settings = mc.NewtonSettings(linear_solver=solver, geometry="reference")
        res[solver] = pr.solve()
    assert res["interface"].newton_iterations == 1
    assert _rel(res["interface"].u, res["direct"].u) < 1e-9
    assert np.array_equal(res["interface"].active[0], res["direct"].active[0])


def test_lcp_against_enumeration():
    from itertools import product

    from mortar_contact.solvers.lcp import solve_lcp

    rng = np.random.default_rng(3)
    for _ in range(20):
        n = 7
        A = rng.normal(size=(n, n))
        M = A @ A.T + 0.5 * np.eye(n)
        q = rng.normal(size=n)
        lam, passes, ok = solve_lcp(M, q)
        assert ok
        # the unique solution by enumeration of all complementary bases
        for mask in product([False, True], repeat=n):
            a = np.flatnonzero(mask)
            x = np.zeros(n)
            x[a] = np.linalg.solve(M[np.ix_(a, a)], -q[a]) if a.size else 0.0
            w = q + M @ x
            if np.all(x >= -1e-12) and np.all(w >= -1e-12):
                break
        np.testing.assert_allclose(lam, x, atol=1e-12)
        # the solution is unique: any start set reaches it
        for start in (np.ones(n, bool), np.zeros(n, bool), rng.random(n) < 0.5):
            lam_s, _, ok_s = solve_lcp(M, q, start=start)
            assert ok_s
            np.testing.assert_allclose(lam_s, x, atol=1e-12)


def _half_plane_lcp(n: int, R: float = 10.0, approach: float = 0.02):
    r"""Collocation LCP of a rigid cylinder pressed into an elastic half-plane (E* = 1):
    panels of width h centred at x_i on [-1, 1], surface displacement of a uniform panel
    pressure :math:`\frac{2}{\pi}\int \log(L/|x - s|)\,ds` (L = 100), initial gap
    :math:`x^2/(2R) - \delta`."""
    x = np.linspace(-1.0, 1.0, n)
    h = x[1] - x[0]

    def G(t):
        return t * np.log(np.abs(t) + 1e-300) - t

    t = x[None, :] - x[:, None]
    M = 2.0 / np.pi * (h * np.log(100.0) - (G(t + 0.5 * h) - G(t - 0.5 * h)))
    return M, x * x / (2.0 * R) - approach


@pytest.mark.parametrize("n", [41, 81, 161])
def test_lcp_gradient_start_on_a_half_plane_contact(n):
    from mortar_contact.solvers.lcp import solve_lcp

    M, q = _half_plane_lcp(n)
    assert np.linalg.eigvalsh(M)[0] > 0
    lam, passes, ok = solve_lcp(M, q)
    lam_q, passes_q, ok_q = solve_lcp(M, q, start=q < 0)
    assert ok and ok_q
    # the solution: complementarity to round-off, and the same from either start
    w = q + M @ lam
    scale = np.abs(q).max()
    assert lam.min() >= 0 and w.min() > -1e-12 * scale
    assert np.abs(lam * w).max() < 1e-12 * scale * lam.max()
    np.testing.assert_allclose(lam, lam_q, atol=1e-12 * lam.max())
    # the contact zone is a proper part of the penetrating one (q < 0)
    assert 0 < np.count_nonzero(lam) < np.count_nonzero(q < 0)
    # the projected gradient start is the solution's set, or one pass away from it,
    # while the penetration start needs at least three passes
    assert passes <= 2 < passes_q


def test_interface_handles_a_body_held_only_by_contact():
    # the upper block of the patch test is free in y: K is singular, the shifted
    # factorisation is not, and the result is the exact patch solution
    pr, _, _ = make_problem(False, settings=mc.NewtonSettings(linear_solver="interface"))
    r = pr.solve()
    pd, _, _ = make_problem(False, settings=mc.NewtonSettings(linear_solver="direct"))
    rd = pd.solve()
    assert r.predictor_passes == 0  # S is singular: no flexibility, predictor by passes
    assert _rel(r.u, rd.u) < 1e-10
    np.testing.assert_allclose(r.multipliers[0], rd.multipliers[0], rtol=1e-10)


def test_factorisation_is_reused_across_steps():
    pr = hertz_problem("interface")
    pr.solve(0.5)
    (solver,) = pr._linear_solvers.values()
    r = pr.solve(1.0)
    assert pr._linear_solvers["interface"] is solver
    # the same two steps with the direct solver (frozen normals make the state depend on
    # the step's start, so the reference takes the same path)
    ref = hertz_problem("direct")
    ref.solve(0.5)
    assert _rel(r.u, ref.solve(1.0).u) < 1e-10


def test_nested_dissection_keeps_the_set_last_and_reduces_fill():
    m = skfem.MeshTri.init_tensor(np.linspace(0, 1, 41), np.linspace(0, 1, 41))
    from skfem.models.poisson import laplace

    A = skfem.asm(laplace, skfem.Basis(m, skfem.ElementTriP1()))
    A = (A + sp.identity(A.shape[0])).tocsc()  # regular
    g = A.tocoo()
    last = np.isclose(m.p[1], 1.0)  # the top edge
    order = nested_dissection(m.p.T, (g.row, g.col), last)
    assert np.array_equal(np.sort(order), np.arange(A.shape[0]))
    assert np.array_equal(order[-last.sum() :], np.flatnonzero(last))

    def fill(p):
        return splu(A[p][:, p], permc_spec="NATURAL").nnz

    # lexicographic (banded) order: fill ~ n * bandwidth; nested dissection well below
    natural = np.r_[np.flatnonzero(~last), np.flatnonzero(last)]
    assert fill(order) < 0.6 * fill(natural)


def test_auto_choice_follows_the_interface_size():
    from tests.test_patch import block

    pr = hertz_problem("auto")
    pr.solve()
    assert list(pr._linear_solvers) == ["interface"]  # 145 surface DOFs, 2.3 sqrt(n)
    assert pr.solve().linear_solver == "interface"
    # a thin strip with a long flat contact: the surfaces are most of the problem
    lo = mc.Solid(block(-0.1, 0.0, 120, 2, False), E=1e3, nu=0.3)
    up = mc.Solid(block(0.0, 0.1, 150, 2, False), E=1e3, nu=0.3)
    strip = mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))],
        dirichlet=[mc.DirichletBC(lo, "bottom"), mc.DirichletBC(up, "left", (0,))],
        loads=[mc.TractionLoad(up, "top", (0.0, -1.0))],
    )
    r = strip.solve()
    assert list(strip._linear_solvers) == ["direct"] and r.linear_solver == "direct"
    # the contact carries the whole top load (traction 1 on a unit length)
    assert np.sum(r.weights[0] * r.multipliers[0]) == pytest.approx(1.0, rel=1e-10)


def test_dof_groups_are_mesh_entities():
    from mortar_contact.solvers.interface import dof_groups

    pr, lo, up = make_problem(False)
    group, n = dof_groups(pr)
    # one group per vertex of each body: its two components, never shared between bodies
    assert n == lo.n_nodes + up.n_nodes
    assert np.array_equal(group[pr.node_dofs[:, 0]], group[pr.node_dofs[:, 1]])
    assert np.unique(group[pr.node_dofs[:, 0]]).size == n
