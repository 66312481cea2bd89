"""The AMG back end (and the interface back end in 3D): the same Newton iterates as the
direct solver (patch tests and a coarse Hertz sphere), and clear errors where it does not
apply."""

import numpy as np
import pytest

import mortar_contact as mc
from mortar_contact.errors import ContactInputError
from tests.test_patch3d import EXX, P, block

E, NU = 1.0e3, 0.3


def patch(lower, upper, n_lower, n_upper, solver, method="alm"):
    lo = mc.Solid(block(-1, 0, n_lower, lower), E=E, nu=NU, name="lower")
    up = mc.Solid(block(0, 1, n_upper, upper), E=E, nu=NU, name="upper")
    bcs = [mc.DirichletBC(lo, "bottom", (2,))]
    for s in (lo, up):
        bcs += [mc.DirichletBC(s, "x0", (0,)), mc.DirichletBC(s, "y0", (1,))]
    pr = mc.ContactProblem(
        [lo, up], [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))], dirichlet=bcs,
        loads=[mc.TractionLoad(up, "top", (0.0, 0.0, -P))], method=method,
        settings=mc.NewtonSettings(linear_solver=solver),
    )  # fmt: skip
    return pr, pr.solve()


@pytest.mark.parametrize("solver", ["amg", "interface"])
@pytest.mark.parametrize("lower, upper", [("tet", "tet"), ("hex", "hex"), ("tet", "hex")])
def test_patch_exact_with_amg_and_interface(lower, upper, solver):
    pr, r = patch(lower, upper, 3, 4, solver)
    assert r.linear_solver == solver
    X = pr.X
    u = r.u[pr.node_dofs]
    ue = np.stack([EXX * X[:, 0], EXX * X[:, 1], -P / E * (X[:, 2] + 1)], axis=1)
    # GMRES stops at a relative residual of 1e-10 of the condensed system
    assert np.abs(u - ue).max() / np.abs(ue).max() < 1e-8
    np.testing.assert_allclose(r.multipliers[0], P / (1 + EXX) ** 2, rtol=1e-8)


@pytest.mark.parametrize("method", ["alm", "penalty"])
def test_amg_matches_direct_on_a_coarse_sphere(method):
    from examples.hertz3d import build_problem

    sphere, block_ = mc.meshing3d.hertz3d_meshes(0.5, "tet")
    out = {}
    for solver in ("direct", "amg", "interface"):
        pr, _, _ = build_problem(sphere, block_, method,
                                 settings=mc.NewtonSettings(linear_solver=solver))  # fmt: skip
        r = pr.solve()
        assert r.linear_solver == solver
        out[solver] = (r.u, r.multipliers[0], r.active[0])
    scale = np.abs(out["direct"][0]).max()
    lam = out["direct"][1]
    for solver in ("amg", "interface"):
        np.testing.assert_array_equal(out["direct"][2], out[solver][2])
        assert np.abs(out["direct"][0] - out[solver][0]).max() <= 1e-7 * scale
        assert np.abs(lam - out[solver][1]).max() <= 1e-6 * lam.max()


def test_amg_refuses_standard_multipliers():
    with pytest.raises(ContactInputError, match="'amg'.*dual"):
        patch("tet", "tet", 2, 3, "amg", method=mc.ALM(basis="standard"))
