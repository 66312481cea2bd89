"""Mortar patch test: non-matching blocks under uniform pressure (plane strain).

The exact solution is the uniform uniaxial stress state sigma_yy = -p, which the discrete
spaces contain; with dual multipliers (ALM) it must be reproduced to round-off. The
multiplier is the applied traction p with the default (geometrically linear) kinematics,
and the uniform Cauchy pressure p / (1 + eps_xx) on the deformed interface with
``geometry="current"``.
"""

import numpy as np
import pytest
import skfem

import mortar_contact as mc

E, NU, P = 1.0e3, 0.3, 7.0
EYY = -P * (1 - NU**2) / E
EXX = NU * P * (1 + NU) / E
#: the multiplier of the patch test per kinematics: per reference and per deformed length
MULTIPLIER = {"reference": P, "current": P / (1 + EXX)}
GEOMETRIES = pytest.mark.parametrize("geometry", ["reference", "current"])


def block(y0, y1, nx, ny, quad):
    M = skfem.MeshQuad if quad else skfem.MeshTri
    m = M.init_tensor(np.linspace(0, 1, nx + 1), np.linspace(y0, y1, ny + 1))
    return m.with_boundaries({
        "bottom": lambda x: np.isclose(x[1], y0),
        "top": lambda x: np.isclose(x[1], y1),
        "left": lambda x: np.isclose(x[0], 0.0),
    })  # fmt: skip


def make_problem(quad, method="alm", nx=(5, 7), moduli=(E, E), settings=None,
                 smooth_master=False, history=None):  # fmt: skip
    lo = mc.Solid(block(-1, 0, nx[0], 4, quad), E=moduli[0], nu=NU, name="lower")
    up = mc.Solid(block(0, 1, nx[1], 6, quad), E=moduli[1], nu=NU, name="upper")
    pr = mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"), smooth_master=smooth_master)],
        dirichlet=[
            mc.DirichletBC(lo, "bottom", (1,)),
            mc.DirichletBC(lo, "left", (0,)),
            mc.DirichletBC(up, "left", (0,)),
        ],  # fmt: skip
        loads=[mc.TractionLoad(up, "top", (0.0, -P), history=history)],
        method=method,
        settings=settings,
    )
    return pr, lo, up


def solve(quad, method, nx=(5, 7), settings=None):
    pr, _, _ = make_problem(quad, method, nx, settings=settings)
    r = pr.solve()
    X = pr.X
    u = r.u[pr.node_dofs]
    ue = np.stack([EXX * X[:, 0], EYY * (X[:, 1] + 1)], axis=1)
    return pr, r, np.abs(u - ue).max() / np.abs(ue).max()


@GEOMETRIES
@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
@pytest.mark.parametrize("nx", [(5, 7), (7, 3)], ids=["fine-slave", "coarse-slave"])
def test_patch_alm_exact(quad, nx, geometry):
    pr, r, err = solve(quad, "alm", nx, settings=mc.NewtonSettings(geometry=geometry))
    assert err < 1e-10
    lam = r.multipliers[0]
    np.testing.assert_allclose(lam, MULTIPLIER[geometry], rtol=1e-10)
    np.testing.assert_allclose(r.pressure[0], P, rtol=1e-10)  # nominal: the traction
    assert r.active[0].all()


@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
@pytest.mark.parametrize("nx", [(5, 7), (7, 3)], ids=["fine-slave", "coarse-slave"])
@pytest.mark.parametrize("solver", ["interface", "direct"])
@GEOMETRIES
def test_patch_standard_multipliers_exact(quad, nx, solver, geometry):
    settings = mc.NewtonSettings(linear_solver=solver, geometry=geometry)
    pr, r, err = solve(quad, mc.ALM(basis="standard"), nx, settings=settings)
    assert err < 1e-10
    np.testing.assert_allclose(r.multipliers[0], MULTIPLIER[geometry], rtol=1e-10)
    assert r.active[0].all()


@GEOMETRIES
@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
def test_patch_penalty_error_is_order_one_over_epsilon(quad, geometry):
    errs = []
    for k in (100.0, 1000.0):
        settings = mc.NewtonSettings(geometry=geometry)
        pr, lo, _ = make_problem(quad, mc.Penalty(penalty_factor=k), settings=settings)
        r = pr.solve()
        # penetration = lam / eps, so the upper block sits lower by that amount
        h = 1.0 / 7
        eps = k * E / h
        lam = r.multipliers[0]
        np.testing.assert_allclose(lam, MULTIPLIER[geometry], rtol=1e-8)
        u = r.u[pr.node_dofs]
        X = pr.X
        ue = np.stack([EXX * X[:, 0], EYY * (X[:, 1] + 1)], axis=1)
        ue[lo.n_nodes :, 1] -= lam.mean() / eps
        assert np.abs(u - ue).max() / np.abs(ue).max() < 1e-9
        errs.append(lam.mean() / eps)
    assert errs[0] / errs[1] == pytest.approx(10.0, rel=1e-6)


@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
def test_patch_dissimilar_materials(quad):
    """The default (geometrically linear) kinematics: exact for different moduli (the
    blocks slide)."""
    E1, E2 = 1.0e3, 3.0e3
    pr, lo, _ = make_problem(quad, moduli=(E1, E2))
    r = pr.solve()
    X = pr.X
    u = r.u[pr.node_dofs]
    n1 = lo.n_nodes
    ue = np.zeros_like(u)
    e1, e2 = -P * (1 - NU**2) / E1, -P * (1 - NU**2) / E2
    ue[:n1, 0] = NU * P * (1 + NU) / E1 * X[:n1, 0]
    ue[:n1, 1] = e1 * (X[:n1, 1] + 1)
    ue[n1:, 0] = NU * P * (1 + NU) / E2 * X[n1:, 0]
    ue[n1:, 1] = e1 + e2 * X[n1:, 1]
    assert np.abs(u - ue).max() / np.abs(ue).max() < 1e-10
    np.testing.assert_allclose(r.multipliers[0], P, rtol=1e-10)


def test_nested_mode_finishes_with_current_kinematics():
    settings = mc.NewtonSettings(mode="nested", geometry="current")
    pr, r, err = solve(False, mc.ALM(), settings=settings)
    assert err < 1e-10
    assert r.history[-1]["kinematics"] == "current"


@pytest.mark.parametrize("solver", ["interface", "direct"])
def test_stiff_slave_on_soft_master_converges_at_round_off(solver):
    # moduli ratio 1e6: the stiff upper block rides rigidly on the soft one, and K u of its
    # rigid motion cancels only to eps |K| |u|; the step stops at that floor
    settings = mc.NewtonSettings(geometry="reference", linear_solver=solver)
    pr, lo, up = make_problem(False, moduli=(1e3, 1e9), settings=settings)
    r = pr.solve()
    assert r.newton_iterations <= 3
    X, n1 = pr.X, lo.n_nodes
    u = r.u[pr.node_dofs]
    e1, e2 = -P * (1 - NU**2) / 1e3, -P * (1 - NU**2) / 1e9
    ue = np.zeros_like(u)
    ue[:n1] = np.stack([NU * P * (1 + NU) / 1e3 * X[:n1, 0], e1 * (X[:n1, 1] + 1)], axis=1)
    ue[n1:] = np.stack([NU * P * (1 + NU) / 1e9 * X[n1:, 0], e1 + e2 * X[n1:, 1]], axis=1)
    # condition number ~1e6 x mesh: exact to ~1e-8 instead of 1e-10
    assert np.abs(u - ue).max() < 1e-7 * np.abs(ue).max()


def test_pairs_missed_by_the_search_are_added_and_the_step_repeated(monkeypatch, caplog):
    """The upper block slides left by 0.04 while pressed. With no reach along the surface
    the search at the start of the step misses master segments that the slid slave
    segments overlap; the step is repeated with them and gives the answer of the default
    search."""
    from mortar_contact.solvers import newton

    def build():
        lo = mc.Solid(block(-1, 0, 5, 4, False), E=E, nu=NU, name="lower")
        up = mc.Solid(block(0, 1, 7, 6, False), E=E, nu=NU, name="upper")
        return mc.ContactProblem(
            [lo, up],
            [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))],
            dirichlet=[
                mc.DirichletBC(lo, "bottom", (1,)),
                mc.DirichletBC(lo, "left", (0,)),
                mc.DirichletBC(up, "left", (0,), -0.04),
            ],  # fmt: skip
            loads=[mc.TractionLoad(up, "top", (0.0, -P))],
            settings=mc.NewtonSettings(geometry="current"),  # the reference one pairs at X
        )

    reference = build().solve()
    search = newton.search_radii

    def no_margin(problem, u0, u_target):
        return [(r, np.zeros_like(m)) for r, m in search(problem, u0, u_target)]

    monkeypatch.setattr(newton, "search_radii", no_margin)
    with caplog.at_level("WARNING", logger="mortar_contact.solvers.newton"):
        repeated = build().solve()
    assert "not candidates; step repeated" in caplog.text
    assert repeated.converged
    scale = np.abs(reference.u).max()
    np.testing.assert_allclose(repeated.u, reference.u, rtol=0, atol=1e-10 * scale)
