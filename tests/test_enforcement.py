"""The normal enforcements of frictionless contact (solvers.enforcement) against their
equations, and the Newton driver that calls them without naming a formulation."""

import ast
import inspect
from dataclasses import dataclass

import numpy as np
import pytest

import mortar_contact as mc
from mortar_contact.formulation import COVERAGE_EXACT
from mortar_contact.solvers import enforcement, newton


@dataclass
class State:
    """The fields of the driver's stacked contact state that an enforcement reads."""

    gap: np.ndarray
    D: np.ndarray
    eps: np.ndarray
    D_ref: np.ndarray
    w: np.ndarray
    h: np.ndarray
    eps_soft: np.ndarray | None
    eps_soft_slope: np.ndarray | None


def state(gap, D, eps, D_ref=None, w=None, h=None):
    D = np.asarray(D, float)
    return State(
        gap=np.asarray(gap, float), D=D, eps=np.asarray(eps, float),
        D_ref=D if D_ref is None else np.asarray(D_ref, float),
        w=D if w is None else np.asarray(w, float),
        h=np.ones_like(D) if h is None else np.asarray(h, float),
        eps_soft=None, eps_soft_slope=None,
    )  # fmt: skip


def test_dispatch_and_parameter():
    alm = enforcement.normal_enforcement(mc.ALM())
    pen = enforcement.normal_enforcement(mc.Penalty())
    assert isinstance(alm, enforcement.AugmentedNormal) and alm.exact
    assert isinstance(pen, enforcement.PenaltyNormal) and not pen.exact
    h = np.array([0.5, 2.0])
    np.testing.assert_allclose(pen.parameter(10.0, h, h), 100 * 10.0 / h, rtol=1e-15)
    np.testing.assert_allclose(alm.parameter(10.0, h, h), 10.0 / h, rtol=1e-15)
    # a given ALM parameter is capped at ALM_NCP_CAP E/h, a penalty one is not
    big = enforcement.normal_enforcement(mc.ALM(penalty=1e9))
    np.testing.assert_allclose(big.parameter(10.0, h, h), enforcement.ALM_NCP_CAP * 10.0 / h)
    np.testing.assert_allclose(
        enforcement.normal_enforcement(mc.Penalty(penalty=1e9)).parameter(10.0, h, h), 1e9
    )


def test_augmented_active_set_and_coverage_penalty():
    """Active where s lam - eps g > 0 (g = gap / D); a node covered on a sliver follows
    its penalty law, active where g < 0, with the pressure -eps_soft g."""
    alm = enforcement.normal_enforcement(mc.ALM(scale_factor=2.0))
    D = np.array([1.0, 2.0, 1.0, 1.0])
    # nodal gaps 0.1, -0.05, 0.3, -0.2 with eps 1 and lam 0.1, 0, 0.2, 0:
    # 2 lam - g = 0.1, 0.05, 0.1, 0.2 -> all active but the third is 0.4 - 0.3 = 0.1 > 0
    c = state([0.1, -0.1, 0.3, -0.2], D, [1.0, 1.0, 1.0, 1.0])
    lam = np.array([0.1, 0.0, 0.2, 0.0])
    covered = np.array([True, True, True, False])
    act = alm.active_set(lam, c, covered)
    np.testing.assert_array_equal(act, [True, True, True, False])
    act = alm.active_set(np.zeros(4), c, covered)
    np.testing.assert_array_equal(act, [False, True, False, False])
    # the last node covered on half the exact share: a penalty node
    c = alm.with_coverage(
        state(
            [0.1, -0.1, 0.3, -0.2],
            D,
            np.ones(4),
            D_ref=[1.0, 2.0, 1.0, 0.5 * COVERAGE_EXACT],
            w=[1, 2, 1, 1],
        )
    )
    assert np.isinf(c.eps_soft[:3]).all() and c.eps_soft[3] == pytest.approx(100.0)
    covered[:] = True
    act = alm.active_set(np.zeros(4), c, covered)
    np.testing.assert_array_equal(act, [False, True, False, True])
    lam_state = alm.multipliers(np.array([7.0, 8.0, 9.0, 10.0]), c, act, covered)
    np.testing.assert_allclose(lam_state, [7.0, 8.0, 9.0, 100.0 * 0.2], rtol=1e-14)
    # the gap error counts the exact rows only
    assert alm.gap_violation(c, act, 0.5) == pytest.approx(0.05 / 0.5)


def test_penalty_pressure_and_rows():
    """lam = eps max(0, -g) on the active set g < 0; the rows add the nodes that can close
    within the step (g <= 1.5 motion + h)."""
    pen = enforcement.normal_enforcement(mc.Penalty())
    c = state([-0.2, 0.1, 0.5, 3.0], [2.0, 1.0, 1.0, 1.0], [10.0, 10.0, 10.0, 10.0],
              h=[0.1, 0.1, 0.1, 0.1])  # fmt: skip
    covered = np.ones(4, dtype=bool)
    act = pen.active_set(None, c, covered)
    np.testing.assert_array_equal(act, [True, False, False, False])
    np.testing.assert_allclose(pen.multipliers(None, c, act, covered), [1.0, 0, 0, 0])
    np.testing.assert_array_equal(pen.rows(c, act, covered, motion=0.3), [True, True, True, False])
    np.testing.assert_allclose(pen.compliance(c, covered), [0.2, 0.1, 0.1, 0.1])
    assert pen.gap_violation(c, act, 0.1) == 0.0


def test_the_newton_driver_names_no_formulation():
    """Adding an enforcement does not touch the driver: solvers/newton.py never names ALM
    or Penalty, and never tests the type of the formulation."""
    tree = ast.parse(inspect.getsource(newton))
    names = {n.id for n in ast.walk(tree) if isinstance(n, ast.Name)}
    names |= {a.name for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) for a in n.names}
    assert not names & {"ALM", "Penalty", "coverage_penalty"}
    calls = [n for n in ast.walk(tree) if isinstance(n, ast.Call)
             and getattr(n.func, "id", None) == "isinstance"]  # fmt: skip
    assert not [ast.unparse(n) for n in calls if "formulation" in ast.unparse(n)
                or "form" in ast.unparse(n).split(",")[0]]  # fmt: skip
