"""Step control of finite strain: the first iterate of a step and the length of a
Newton correction.

A finite-strain step starts from the last converged state :math:`u^n` with the prescribed
DOFs at their new values. When that puts so much of the increment into the elements next
to them that one inverts (a cylinder pushed at its top edge alone), the free DOFs follow
the linearised bulk without contact instead,

.. math::
    K_{T,ff}(u^n)\\,\\Delta u_f = -K_{T,fd}(u^n)\\,\\Delta u_d,

so that a body moved at its boundary moves as a whole and meets its contact partner in
the first iterate (:func:`first_iterate`). A Newton correction that would invert an
element is shortened (:func:`step_length`).
"""

from __future__ import annotations

import numpy as np

from mortar_contact.errors import ConvergenceError

#: the Newton iteration without contact shortens its corrections by the energy line search
LINE_SEARCH = True
#: halvings of a correction before it is taken as it is
MAX_HALVINGS = 8


def inverts(system, u: np.ndarray) -> bool:
    """Some integration point of a finite-strain solid has J <= 0 at ``u``."""
    for s, a, b in zip(system.solids, system.dof_offset[:-1], system.dof_offset[1:],
                       strict=True):  # fmt: skip
        if s.finite_strain:
            bulk = s.hyperelastic()
            bulk.energy(u[a:b])
            if bulk.inverted:
                return True
    return False


def first_iterate(system, u0: np.ndarray, target: np.ndarray) -> np.ndarray:
    """``target`` (``u0`` with the prescribed values of the step), or, when an element
    inverts there, the linearised bulk response to the prescribed increment
    (:func:`dirichlet_predictor`)."""
    if not inverts(system, target):
        return target
    return dirichlet_predictor(system, u0, target)


def step_length(system, u: np.ndarray, du: np.ndarray) -> float:
    """The largest of 1, 1/2, 1/4, ... (``MAX_HALVINGS`` times) for which no element of a
    finite-strain solid inverts at ``u + alpha du`` (1 when none does at u + du or every
    halving still inverts one)."""
    alpha = 1.0
    for _ in range(MAX_HALVINGS + 1):
        if not inverts(system, u + alpha * du):
            return alpha
        alpha *= 0.5
    return 1.0


#: sufficient decrease of the Armijo condition
ARMIJO = 1e-4


def energy(system, u: np.ndarray, f: np.ndarray) -> float:
    """The potential energy :math:`\\Pi(u) = \\sum W(u) - f\\cdot u` of the bulk (inf where
    an element inverts; :math:`\\tfrac12 u^T K u` for a linear solid)."""
    out = -float(f @ u)
    for s, a, b in zip(system.solids, system.dof_offset[:-1], system.dof_offset[1:],
                       strict=True):  # fmt: skip
        ua = u[a:b]
        out += s.hyperelastic().energy(ua) if s.finite_strain else 0.5 * ua @ (s.stiffness() @ ua)
    return out


def energy_step(system, u: np.ndarray, du: np.ndarray, f: np.ndarray, R: np.ndarray) -> float:
    """Backtracking (halving, ``MAX_HALVINGS`` times) from the full correction to the first
    step length alpha with the Armijo decrease :math:`\\Pi(u + \\alpha\\,\\Delta u) \\le
    \\Pi(u) + c\\,\\alpha\\,R\\cdot\\Delta u` of the potential energy (``R`` the residual
    on the free DOFs, ``du`` the full-length correction); 1 when none qualifies."""
    if system.followers:
        # (a follower load has no potential: the step length only keeps J > 0)
        return step_length(system, u, du)
    pi0 = energy(system, u, f)
    slope = float(R @ du[system.free])
    if not np.isfinite(pi0) or slope >= 0.0:
        return step_length(system, u, du)
    alpha = 1.0
    for _ in range(MAX_HALVINGS + 1):
        if energy(system, u + alpha * du, f) <= pi0 + ARMIJO * alpha * slope:
            return alpha
        alpha *= 0.5
    return 1.0


def dirichlet_predictor(system, u0: np.ndarray, target: np.ndarray) -> np.ndarray:
    """``target`` (``u0`` with the prescribed values of the step) with the free DOFs moved
    by the linearised bulk response to the prescribed increment (module docstring)."""
    from mortar_contact.solvers.linear import solve_checked

    du_d = (target - u0)[system.fixed]
    if not du_d.size or not np.any(du_d):
        return target.copy()
    _, K = system.internal_force_and_tangent(u0)
    free, fixed = system.free, system.fixed
    rhs = -(K[free][:, fixed] @ du_d)
    try:
        du_f = solve_checked(K[free][:, free].tocsc(), rhs)
    except ConvergenceError:
        # a body held only by contact has no bulk answer alone: move the prescribed DOFs
        return target.copy()
    u = target.copy()
    u[free] += du_f
    return u


def hyperelastic_step(system, u: np.ndarray, f: np.ndarray):
    """Newton's method on :math:`f_{int}(u) = f` without contact, to ``tol_residual``
    relative to the step's force scale, each correction shortened by the backtracking
    line search on the potential energy
    (:func:`energy_step`; ``LINE_SEARCH = False`` takes the full corrections)."""
    from mortar_contact.results import StepResult
    from mortar_contact.solvers.linear import solve_checked
    from mortar_contact.solvers.newton import ROUNDOFF_FACTOR

    s = system.settings
    free = system.free
    history: list = []
    ref = None
    u = first_iterate(system, system.u, u)
    for it in range(s.max_iterations):
        f_int, K = system.residual_force_and_tangent(u)
        if system.inverted_points():
            raise ConvergenceError(
                f"{system.inverted_points()} integration points inverted (J <= 0)", history
            )
        R = (f_int - f)[free]
        if ref is None:
            ref = max(np.linalg.norm(R), np.linalg.norm(f[free]), 1e-300)
        res = float(np.linalg.norm(R) / ref)
        history.append(dict(it=it, res=res, gap=0.0, du=np.nan, kinematics="current",
                            n_active=0, n_changed=0))  # fmt: skip
        # (or at the round-off floor of the residual, eps |K| |u|)
        floor = ROUNDOFF_FACTOR * np.finfo(float).eps * np.linalg.norm((abs(K) @ np.abs(u))[free])
        if res <= s.tol_residual or np.linalg.norm(R) <= floor:
            return StepResult(u=u, multipliers=[], active=[], newton_iterations=it,
                              weights=[], linear_solver="direct", history=history)  # fmt: skip
        try:
            du = np.zeros_like(u)
            du[free] = -solve_checked(K[free][:, free], R)
        except ConvergenceError as exc:
            raise ConvergenceError(exc.reason, history) from exc
        alpha = energy_step(system, u, du, f, R) if LINE_SEARCH else 1.0
        history[-1]["step_length"] = alpha
        u = u + alpha * du
    raise ConvergenceError(f"no convergence in {s.max_iterations} Newton iterations", history)
