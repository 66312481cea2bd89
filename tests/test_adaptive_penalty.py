"""The adaptive ALM parameter (``mc.ALM(adaptive=True)``): the secant contact stiffness
of a converged step becomes each slave node's parameter for the next one."""

import logging

import numpy as np
import pytest

import mortar_contact as mc
from mortar_contact.errors import ContactInputError
from mortar_contact.solvers.enforcement import AugmentedNormal


def test_adapted_parameters_are_the_secant_stiffness():
    enf = AugmentedNormal(mc.ALM(adaptive=True))
    h = np.array([0.1, 0.1, 0.2, 0.2, 0.1])
    e_min = 100.0
    k = np.array([3e3, 5e3, 2e3, 0.0, 0.0])  # contact stiffness of the closing nodes
    g0 = np.array([0.01, 0.02, 0.005, 0.3, np.nan])  # the last is uncovered
    g1 = np.array([0.0, 0.0, 0.0, 0.3, np.nan])
    lam0 = np.zeros(5)
    lam = k * (g0 - np.nan_to_num(g1, nan=0.0))
    lam[4] = 0.0
    active = np.array([True, True, True, False, False])
    eps = np.full(5, 1e9)
    out = enf.adapted(eps, lam0, lam, g0, g1, active, e_min, h)
    np.testing.assert_allclose(out[:3], k[:3], rtol=1e-12)
    kappa = np.median(k[:3] * h[:3] / e_min)
    np.testing.assert_allclose(out[3:], kappa * e_min / h[3:], rtol=1e-12)
    # nothing closed: unchanged; a stiffness beyond the bounds is clipped
    np.testing.assert_array_equal(enf.adapted(eps, lam, lam, g1, g1, active, e_min, h), eps)
    big = enf.adapted(eps, lam0, 1e9 * lam, g0, g1, active, e_min, h)
    np.testing.assert_allclose(big, enf.ADAPT_BOUNDS[1] * e_min / h, rtol=1e-12)


def _stiff_cylinder(adaptive: bool, factor: float):
    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    sc = mc.Solid(cyl, E=2e11, nu=0.3, name="cylinder")  # a millionfold stiffer slave
    sb = mc.Solid(block, E=2e5, nu=0.3, name="block")
    bcs = [mc.DirichletBC(sb, "block_bottom"), mc.DirichletBC(sc, "cyl_sym", (0,)),
           mc.DirichletBC(sb, "block_sym", (0,)),
           mc.DirichletBC(sc, "cyl_top", (1,), -0.3)]  # fmt: skip
    pair = mc.ContactPair(slave=(sc, "cyl_contact"), master=(sb, "block_contact"))
    return mc.ContactProblem([sc, sb], [pair], bcs,
                             method=mc.ALM(penalty_factor=factor, adaptive=adaptive),
                             settings=mc.NewtonSettings(geometry="current",
                                                        linear_solver="direct"))  # fmt: skip


def test_adaptive_parameter_saves_iterations_and_keeps_the_solution():
    logging.disable(logging.WARNING)
    try:
        out = {}
        for adaptive in (False, True):
            pr = _stiff_cylinder(adaptive, 1e6)
            its = [pr.solve(t).newton_iterations for t in (1 / 3, 2 / 3, 1.0)]
            out[adaptive] = (its, pr.u.copy(), pr.multipliers[0].copy(), pr)
    finally:
        logging.disable(logging.NOTSET)
    (its_f, u_f, lam_f, _), (its_a, u_a, lam_a, pr) = out[False], out[True]
    assert its_a[0] == its_f[0]  # the first step runs with the given parameter
    assert sum(its_a[1:]) < sum(its_f[1:])
    assert np.abs(u_a - u_f).max() <= 1e-8 * np.abs(u_f).max()
    assert np.abs(lam_a - lam_f).max() <= 1e-6 * lam_f.max()
    # the recorded start gaps of the last step are the end gaps of the one before
    eps = pr.system.adapted_parameters[id(pr.pairs[0])]
    assert eps.shape == lam_a.shape and np.all(eps > 0)


def test_gap_start_is_the_gap_of_the_previous_state():
    pr = _stiff_cylinder(False, 1.0)
    pr.settings = mc.NewtonSettings()
    r1 = pr.solve(0.5)
    r2 = pr.solve(1.0)
    g_end, g_start = r1.contact[0].gap, r2.contact[0].gap_start
    both = np.isfinite(g_end) & np.isfinite(g_start)
    # near the contact zone the same; far from it the normals of the new step's pairing
    # (weighted by its candidate pairs' coverage) move the gap by a little
    near = both & (g_end < 0.1)
    assert near.sum() >= 8
    np.testing.assert_allclose(g_start[near], g_end[near], atol=1e-12)
    np.testing.assert_allclose(g_start[both], g_end[both], rtol=1e-3, atol=1e-12)


def test_adaptive_must_be_a_bool():
    with pytest.raises(ContactInputError, match="ALM field 'adaptive' = 1: allowed True, False"):
        mc.ALM(adaptive=1)
