"""Multipoint-constraint contact (``method="mpc"``): the active slave DOFs eliminated
through the mortar relation, no multiplier unknowns.

The elimination is exact (the kept rows are the equilibrium equations projected on the
constraint's null space), so the discrete problem is that of ALM: the patch test holds to
round-off on non-matching meshes, and every back end reproduces the ALM solution.
"""

import numpy as np
import pytest
import scipy.sparse as sp

import mortar_contact as mc
from mortar_contact.errors import ContactInputError
from mortar_contact.solvers.elimination import eliminate, recover
from tests import test_patch, test_patch3d


def _saddle(A, r, Bt, G, gap, act):
    """The reference solution of A du - Bt_A lam = r, G_A du = -gap_A (dense)."""
    n, na = A.shape[0], act.size
    K = np.zeros((n + na, n + na))
    K[:n, :n] = A
    K[:n, n:] = -Bt[:, act]
    K[n:, :n] = G[act]
    x = np.linalg.solve(K, np.concatenate([r, -gap[act]]))
    return x[:n], x[n:]


@pytest.mark.parametrize("same", [True, False], ids=["G=B", "G!=B"])
@pytest.mark.parametrize("dense", [True, False], ids=["dense", "sparse"])
def test_elimination_solves_the_constrained_system(same, dense):
    """Random SPD A, three slave nodes of a 2D interface with their masters: Δu and the
    mapped reactions equal the saddle-point solution; with G = B the reduced matrix is
    symmetric."""
    rng = np.random.default_rng(3)
    n_nodes, dim = 8, 2
    n = n_nodes * dim
    X = rng.standard_normal((n, n))
    A = X @ X.T + n * np.eye(n)
    r = rng.standard_normal(n)
    # slave nodes 0, 1, 2 with unit normals; masters 5, 6, 7
    theta = rng.uniform(0, 2 * np.pi, 3)
    normals = np.stack([np.cos(theta), np.sin(theta)], axis=1)
    sdof = np.arange(6).reshape(3, 2)
    Bt = np.zeros((n, 3))
    for j in range(3):
        Bt[sdof[j], j] = -0.7 * normals[j]
        for m in (5, 6, 7):
            Bt[2 * m : 2 * m + 2, j] = rng.uniform(0.1, 0.3) * normals[j]
    G = Bt.T.copy() if same else Bt.T + 0.05 * rng.standard_normal((3, n)) * (Bt.T != 0)
    gap = rng.standard_normal(3) * 0.1
    active = np.array([True, False, True])
    act = np.flatnonzero(active)
    du_ref, lam_ref = _saddle(A, r, Bt, G, gap, act)
    Am = A if dense else sp.csr_matrix(A)
    el = eliminate(Am, r, sp.csr_matrix(Bt), sp.csr_matrix(G), gap, normals, active, sdof)
    M = el.matrix if dense else el.matrix.toarray()
    assert M.shape == (n - 2, n - 2)
    if same:
        np.testing.assert_allclose(M, M.T, atol=1e-12 * np.abs(M).max())
    du, lam = recover(el, Am, np.linalg.solve(M, el.rhs), r, 3)
    np.testing.assert_allclose(du, du_ref, atol=1e-12 * np.abs(du_ref).max())
    np.testing.assert_allclose(lam[act], lam_ref, rtol=1e-11)
    assert lam[1] == 0.0


@test_patch.GEOMETRIES
@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
@pytest.mark.parametrize("nx", [(5, 7), (7, 3)], ids=["fine-slave", "coarse-slave"])
@pytest.mark.parametrize("solver", ["interface", "direct"])
def test_patch_2d_exact(quad, nx, solver, geometry):
    settings = mc.NewtonSettings(geometry=geometry, linear_solver=solver)
    pr, r, err = test_patch.solve(quad, "mpc", nx, settings=settings)
    assert r.linear_solver == solver
    assert err < 1e-10
    np.testing.assert_allclose(r.multipliers[0], test_patch.MULTIPLIER[geometry], rtol=1e-10)
    np.testing.assert_allclose(r.pressure[0], test_patch.P, rtol=1e-10)
    assert r.active[0].all()


@pytest.mark.parametrize("lower, upper, n_lower, n_upper", test_patch3d.CASES)
@pytest.mark.parametrize("solver", ["direct", "amg"])
def test_patch_3d_exact(lower, upper, n_lower, n_upper, solver):
    E, P, EXX = test_patch3d.E, test_patch3d.P, test_patch3d.EXX
    settings = mc.NewtonSettings(linear_solver=solver)
    pr = test_patch3d.patch_problem(lower, upper, n_lower, n_upper, "mpc", settings)
    r = pr.solve()
    assert r.linear_solver == solver
    X = pr.X
    u = r.u[pr.node_dofs]
    ue = np.stack([EXX * X[:, 0], EXX * X[:, 1], -P / E * (X[:, 2] + 1)], axis=1)
    # direct: round-off; amg: GMRES stops at a relative residual of 1e-10
    tol = 1e-10 if solver == "direct" else 1e-8
    assert np.abs(u - ue).max() / np.abs(ue).max() < tol
    np.testing.assert_allclose(r.multipliers[0], P, rtol=tol)
    assert r.active[0].all()


@pytest.mark.parametrize("solver", ["direct", "interface"])
def test_mpc_is_the_alm_solution_on_hertz2d(solver):
    from tests.test_interface_solver import hertz_problem

    ra = hertz_problem(solver, "alm").solve()
    rm = hertz_problem(solver, "mpc").solve()
    assert rm.converged
    np.testing.assert_array_equal(ra.active[0], rm.active[0])
    scale = np.abs(ra.u).max()
    assert np.abs(ra.u - rm.u).max() <= 1e-10 * scale
    lam = ra.multipliers[0]
    assert np.abs(lam - rm.multipliers[0]).max() <= 1e-9 * lam.max()
    # MPC finds its active set by its own iterations, not by the LCP predictor
    assert rm.predictor_passes == 0


def test_mpc_is_the_alm_solution_on_a_sphere_with_every_back_end():
    from examples.hertz3d import build_problem

    sphere, block_ = mc.meshing3d.hertz3d_meshes(0.5, "tet")
    out = {}
    for method in ("alm", "mpc"):
        for solver in ("direct", "amg", "interface"):
            settings = mc.NewtonSettings(linear_solver=solver)
            pr, _, _ = build_problem(sphere, block_, method, settings=settings)
            r = pr.solve()
            assert r.linear_solver == solver
            out[method, solver] = r
    ref = out["alm", "direct"]
    scale = np.abs(ref.u).max()
    lam = ref.multipliers[0]
    for solver in ("direct", "amg", "interface"):
        r = out["mpc", solver]
        np.testing.assert_array_equal(ref.active[0], r.active[0])
        assert np.abs(ref.u - r.u).max() <= 1e-7 * scale
        assert np.abs(lam - r.multipliers[0]).max() <= 1e-6 * lam.max()


def test_mpc_current_geometry_is_the_alm_solution():
    """geometry="current": the gap's derivative is not the force operator (G != B), the
    reduced system is not symmetric, and the solution is still ALM's."""
    from tests.test_interface_solver import hertz_problem

    out = {}
    for method in ("alm", "mpc"):
        pr = hertz_problem("direct", method)
        pr.settings = mc.NewtonSettings(linear_solver="direct", geometry="current")
        out[method] = pr.solve()
    ra, rm = out["alm"], out["mpc"]
    assert rm.converged
    assert np.abs(ra.u - rm.u).max() <= 1e-9 * np.abs(ra.u).max()
    lam = ra.multipliers[0]
    assert np.abs(lam - rm.multipliers[0]).max() <= 1e-8 * lam.max()


def test_mpc_refuses_friction_and_standard_multipliers():
    with pytest.raises(ContactInputError, match="MPC field 'basis' = 'standard'"):
        mc.MPC(basis="standard")
    pr, lo, up = test_patch.make_problem(False)
    pair = mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"), friction=mc.Coulomb(0.3))
    with pytest.raises(ContactInputError, match="method 'mpc' is frictionless"):
        mc.ContactProblem([lo, up], [pair], dirichlet=[mc.DirichletBC(lo, "bottom")],
                          method="mpc")  # fmt: skip
    with pytest.raises(ContactInputError, match="allowed 'alm', 'penalty' or 'mpc'"):
        mc.ContactProblem([lo, up], [pair], dirichlet=[mc.DirichletBC(lo, "bottom")],
                          method="lagrange")  # fmt: skip


@pytest.mark.parametrize(
    "E_slave, E_master, nu",
    [(10.0, 10.0, 0.3), (1000.0, 10.0, 0.0), (10.0, 1000.0, 0.0)],
    ids=["soft", "stiff-on-soft", "soft-on-stiff"],
)
def test_mpc_inclined_nonmatching_patch_is_exact(E_slave, E_master, nu):
    """The 20-degree patch (tri slave on a quad master, non-matching, strains up to 9 %):
    MPC eliminates the slave DOF along the larger normal component of each node, which on
    a slope is neither x nor y alone, and reproduces the exact field and the applied
    traction to round-off, as ALM does."""
    from tests.test_kinematics import inclined_problem

    pr, exact = inclined_problem(E_slave, E_master, nu, method="mpc")
    r = pr.solve()
    u = r.u[pr.node_dofs]
    assert np.abs(u - exact).max() <= 1e-10 * np.abs(exact).max()
    np.testing.assert_allclose(r.pressure[0], 1.0, rtol=1e-10)
    assert r.active[0].all()


def test_mpc_corner_wrapping_slave_gives_the_solution_of_the_top_alone():
    """A slave boundary that wraps the block's corner (top and side; only the top
    touches): MPC gives the solution of the top alone, the side nodes inactive."""
    from tests.test_kinematics import P, readme_problem

    rt = readme_problem("top", method="mpc").solve()
    wrap = readme_problem("top_right", method="mpc")
    rw = wrap.solve()
    np.testing.assert_allclose(rw.u, rt.u, rtol=0, atol=1e-10 * np.abs(rt.u).max())
    X = wrap.X[wrap.surface_nodes(wrap.pairs[0].slave)]
    on_top = np.isclose(X[:, 1], 0.0)
    np.testing.assert_allclose(rw.pressure[0][on_top], P, rtol=1e-10)
    assert not rw.active[0][~on_top].any()


@pytest.mark.parametrize("steps", [1, 10])
def test_mpc_sloped_patch_same_pressure_in_one_step_and_in_ten(steps):
    """The sloped patch under a 10 % vertical strain: the same pressure per reference
    length in one load step and in ten."""
    from tests.test_kinematics import sloped_problem

    pr = sloped_problem(7.6e11, method="mpc")
    for k in range(1, steps + 1):
        r = pr.solve(k / steps)
    np.testing.assert_allclose(r.pressure[0], 1e11, rtol=1e-10)
