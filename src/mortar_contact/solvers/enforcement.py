"""The normal contact condition of frictionless contact, one object per enforcement
(augmented Lagrangian, penalty, multipoint constraints), which the frictionless Newton driver
(:mod:`mortar_contact.solvers.newton`) calls through :func:`normal_enforcement` instead of
branching on the formulation: the parameter, the active set, the multipliers of a state,
the constraint rows of an iteration, the gap error and the correction.

At a covered slave node j with the weighted gap :math:`\\tilde g_j` and the nodal gap
:math:`g_j = \\tilde g_j / D_{jj}`:

* ALM (:class:`AugmentedNormal`): the multiplier is an unknown and the node is active where
  the augmented pressure :math:`s\\lambda_j - \\varepsilon_j g_j` is positive (min-type NCP
  function); the active rows hold :math:`\\tilde g_j = 0` exactly, except at nodes covered
  on a sliver, which take the coverage penalty
  (:func:`~mortar_contact.formulation.coverage_penalty`);
* penalty (:class:`PenaltyNormal`): :math:`\\lambda_j = \\varepsilon_j \\max(0, -g_j)` is a
  function of the displacement, active where :math:`g_j < 0`, and each correction iterates
  its own active set until it agrees with its linearisation.

The frictional conditions are in :mod:`mortar_contact.solvers.ncp`.
"""

from __future__ import annotations

import numpy as np

#: Largest ALM parameter used in the NCP function, in units of E_min / h_j.
ALM_NCP_CAP = 1e4


class _Normal:
    """The normal condition of frictionless contact for one formulation (ALM or
    Penalty): the parameter, the active set, the multipliers of a state, the constraint
    rows and the correction of one Newton iteration. ``c`` is the driver's stacked state
    at the slave nodes (D, D_ref, the weighted gap, B^T, G, dD, eps, h, w)."""

    #: the active rows hold the constraint exactly (the multipliers are unknowns)
    exact = True
    #: the geometrically linear problem may be solved by the exact LCP predictor
    predictor = True

    def __init__(self, formulation) -> None:
        self.formulation = formulation

    def parameter(self, e_min: float, h_elem: np.ndarray, h: np.ndarray) -> np.ndarray:
        """:math:`\\varepsilon_j`: the formulation's ``penalty``, or ``penalty_factor *
        E_min / h_j`` (``h_elem``: the local element size of each slave node)."""
        form = self.formulation
        if form.penalty is not None:
            return np.full(h.shape, float(form.penalty))
        return form.penalty_factor * e_min / h_elem

    def with_coverage(self, c):
        """``c`` with what the enforcement adds to a state (nothing here)."""
        return c

    def start(self, converged: list, n_slave: int) -> np.ndarray:
        """The multipliers a step starts from (``converged``: the last step's, per pair)."""
        return np.zeros(n_slave)

    @staticmethod
    def nodal_gap(c, covered: np.ndarray) -> np.ndarray:
        """:math:`g_j = \\tilde g_j / D_{jj}` on the covered nodes, 0 elsewhere."""
        return np.where(covered, c.gap / np.where(covered, c.D, 1.0), 0.0)

    def compliance(self, c, covered: np.ndarray) -> np.ndarray | None:
        """The compliance :math:`\\kappa_j` of the perturbed constraint
        :math:`g_j + \\kappa_j\\lambda_j \\ge 0` that an exact LCP predictor solves
        (None: :math:`\\kappa = 0`)."""
        raise NotImplementedError

    def hint(self, system, c) -> str:
        """The likely cause of a failed step, for the error message ("" when none)."""
        return ""


class AugmentedNormal(_Normal):
    """ALM: :math:`\\mathcal A = \\{j : s\\lambda_j - \\varepsilon_j g_j > 0\\}`, exact rows
    :math:`\\tilde g_j = 0`, the coverage penalty on slivers."""

    exact = True

    def parameter(self, e_min, h_elem, h):
        """As for penalty, capped at ``ALM_NCP_CAP * E_min / h_j``: the parameter only steers
        the active-set test, which above ~1e4 E/h follows the round-off and linearisation
        error of the gap instead of the pressure."""
        return np.minimum(super().parameter(e_min, h_elem, h), ALM_NCP_CAP * e_min / h_elem)

    def with_coverage(self, c):
        """``c`` with the coverage penalty of the nodes covered on a sliver (``eps_soft``,
        inf where the constraint is exact, and its slope ``eps_soft_slope``)."""
        from dataclasses import replace

        from mortar_contact.formulation import coverage_penalty

        eps, slope = coverage_penalty(c.D_ref, c.w, c.eps)
        return replace(c, eps_soft=eps, eps_soft_slope=slope)

    def start(self, converged, n_slave):
        return np.concatenate(converged) if converged else np.zeros(n_slave)

    #: nodes whose gap closed by less than this times h_j give no secant stiffness
    ADAPT_GAP_FLOOR = 1e-8
    #: bounds of an adapted parameter, in units of E_min / h_j
    ADAPT_BOUNDS = (1e-6, ALM_NCP_CAP)

    def adapted(self, eps: np.ndarray, lam_start: np.ndarray, lam: np.ndarray,
                gap_start: np.ndarray, gap: np.ndarray, active: np.ndarray, e_min: float,
                h_elem: np.ndarray) -> np.ndarray:  # fmt: skip
        """The parameters of the next step (``ALM(adaptive=True)``) from a converged one:
        the secant stiffness :math:`\\varepsilon_j = (\\lambda_j - \\lambda^0_j) /
        (g^0_j - g_j)` at the active nodes whose gap closed by more than
        ``ADAPT_GAP_FLOOR`` h_j while their pressure grew, the median of it over those
        nodes (in units of E_min / h_j) at the others, unchanged when no node closed; all
        within ``ADAPT_BOUNDS`` E_min / h_j."""
        g0 = np.where(np.isfinite(gap_start), gap_start, 0.0)
        g1 = np.where(np.isfinite(gap), gap, 0.0)
        closed = g0 - g1
        dlam = lam - lam_start
        secant = active & (closed > self.ADAPT_GAP_FLOOR * h_elem) & (dlam > 0)
        if not secant.any():
            return eps
        k = np.where(secant, dlam / np.where(secant, closed, 1.0), 0.0)
        kappa = float(np.median(k[secant] * h_elem[secant] / e_min))
        out = np.where(secant, k, kappa * e_min / h_elem)
        lo, hi = self.ADAPT_BOUNDS
        return np.clip(out, lo * e_min / h_elem, hi * e_min / h_elem)

    def active_set(self, lam, c, covered):
        """Where :math:`s\\lambda_j - \\varepsilon_j g_j > 0`; sliver nodes follow their
        penalty law :math:`\\lambda_j = \\varepsilon^{soft}_j\\max(0, -g_j)`."""
        g = self.nodal_gap(c, covered)
        act = self.formulation.scale_factor * lam - c.eps * g > 0
        if c.eps_soft is not None:
            act = np.where(c.eps_soft < np.inf, g < 0, act)
        return covered & act

    def multipliers(self, lam, c, active, covered):
        """The unknown multipliers, with the penalty pressure of this state at the sliver
        nodes."""
        if c.eps_soft is None or not np.any(c.eps_soft < np.inf):
            return lam
        soft = c.eps_soft < np.inf
        lam_soft = -np.where(soft, c.eps_soft, 0.0) * self.nodal_gap(c, covered)
        return np.where(soft, np.where(active, lam_soft, 0.0), lam)

    def rows(self, c, active, covered, motion):
        """The constraint rows of an iteration: the active set."""
        return active

    def gap_violation(self, c, active, h_min: float) -> float:
        """:math:`\\max_j |g_j| / h_{min}` over the exact active rows."""
        exact = active if c.eps_soft is None else active & (c.eps_soft == np.inf)
        if not exact.any():
            return 0.0
        return float(np.abs(c.gap[exact] / c.D[exact]).max() / h_min)

    def compliance(self, c, covered):
        soft = covered & (c.eps_soft < np.inf)
        if not soft.any():
            return None
        return np.where(soft, c.D / np.where(soft, c.eps_soft, 1.0), 0.0)

    def correct(self, solver, c, R, lam, active, covered, plain: bool):
        """One Newton correction with the active set fixed: ``(du, lam, active)``."""
        du, lam = solver.solve(c, R, lam, active, True)
        return du, lam, active


class EliminatedNormal(AugmentedNormal):
    """MPC: the active set and exact rows of ALM, the multipliers the mapped reactions of
    the eliminated slots (:mod:`~mortar_contact.solvers.elimination`). On the exact
    constraint (:math:`g_j = 0`) the test :math:`\\lambda_j - \\varepsilon_j g_j > 0` is the
    tension check of an active node; off it (:math:`\\lambda_j = 0`) the penetration check.
    The active set is found by these iterations, not by the exact LCP predictor."""

    predictor = False


class PenaltyNormal(_Normal):
    """Penalty: :math:`\\lambda_j = \\varepsilon_j\\max(0, -g_j)`, active where
    :math:`g_j < 0`; no constraint holds exactly (the gap error is O(1/ε))."""

    exact = False
    #: passes of :meth:`correct` before the outer iteration takes over
    MAX_PASSES = 20

    def active_set(self, lam, c, covered):
        """Where :math:`g_j < 0`."""
        return covered & (self.nodal_gap(c, covered) < 0)

    def multipliers(self, lam, c, active, covered):
        """The penalty pressure of this state, :math:`-\\varepsilon_j g_j` on the active set
        (the geometric stiffness is taken at it)."""
        return np.where(active, -c.eps * self.nodal_gap(c, covered), 0.0)

    def rows(self, c, active, covered, motion):
        """The active set and the covered nodes close enough to close within the step
        (nodal gap ≤ 1.5 × the prescribed motion + h_j), whose linearised gap the passes of
        :meth:`correct` test; a node left out is caught by the next active-set update."""
        return active | (covered & (self.nodal_gap(c, covered) <= 1.5 * motion + c.h))

    def gap_violation(self, c, active, h_min):
        return 0.0

    def compliance(self, c, covered):
        return np.where(covered, c.D, 0.0) / c.eps

    def correct(self, solver, c, R, lam, active, covered, plain: bool):
        """Penalty correction whose active set agrees with its own linearisation
        (``plain``: one solve with the given set, for linear kinematics or a frozen set).

        With a stiff penalty a node at the edge of the active set flips on the smallest gap
        change, and the plain semi-smooth step cycles. Here the step is repeated (dense and
        cheap on the interface) until the linear model :math:`\\lambda_j + L_j\\Delta u > 0`
        on the active set and :math:`\\tilde g_j + G_j\\Delta u \\ge 0` off it hold, or until a
        set repeats. Returns ``(du, lam, active)``."""
        if plain:
            du, lam = solver.solve(c, R, lam, active, False)
            return du, lam, active
        Dsafe = np.where(covered, c.D, 1.0)
        lam0 = np.where(covered, -c.eps * c.gap / Dsafe, 0.0)
        seen = {active.tobytes()}
        for _ in range(self.MAX_PASSES):
            lam_a = np.where(active, lam0, 0.0)
            R_a = R + c.Bt @ (lam - lam_a)  # residual with this active set's pressure
            du, _ = solver.solve(c, R_a, lam_a, active, False)
            gap_new = (c.gap + c.G @ du) / Dsafe
            lam_new = lam0 - c.eps * (c.G @ du) / Dsafe + c.eps * c.gap / Dsafe**2 * (c.dD @ du)
            new = covered & np.where(active, lam_new > 0, gap_new < 0)
            if new.tobytes() in seen:
                # settled, or cycling between sets (an iterative back end solves each pass
                # only to its tolerance): the outer iteration continues from this pass
                break
            seen.add(new.tobytes())
            active = new
        return du, lam_a, active

    def hint(self, system, c):
        """A penalty above ``STIFF_PENALTY`` E/h is the likely cause."""
        from mortar_contact.solvers.linear import STIFF_PENALTY, penalty_scale

        if c.eps.size == 0:
            return ""
        k = penalty_scale(system)
        if k < STIFF_PENALTY:
            return ""
        return (
            f" (penalty {k:.0e} E/h: the penalised system has a condition number near that "
            "factor times the bulk one; above ~1e7 E/h it cannot converge in double "
            "precision; method='alm' enforces the constraint exactly)"
        )


def normal_enforcement(formulation) -> _Normal:
    """The normal enforcement of a formulation (:class:`~mortar_contact.formulation.ALM`,
    :class:`~mortar_contact.formulation.Penalty` or :class:`~mortar_contact.formulation.MPC`)."""
    from mortar_contact.formulation import ALM, MPC

    if isinstance(formulation, MPC):
        return EliminatedNormal(formulation)
    return (AugmentedNormal if isinstance(formulation, ALM) else PenaltyNormal)(formulation)
