"""One load step of frictional contact with the geometrically linear kinematics.

The mortar operators are those of the undeformed configuration, so the weighted gap
:math:`\\tilde g = \\tilde g(X) + B u` and the weighted tangential displacement
:math:`G_t u` (:mod:`mortar_contact.conditions.tangential`) are linear in u and the step's
weighted slip is :math:`s = -G_t (u - u_{\\text{prev}})`. On the interface system of the
bulk factorised once (:class:`~mortar_contact.solvers.interface.InterfaceSchur`,
:math:`S u_I = \\hat f_I + (B^T\\lambda_n + G_t^T\\lambda_t)_I`), the nodal conditions of
Hüeber, Stadler and Wohlmuth (2008) are solved by their primal-dual active-set method, a
semi-smooth Newton method: with the sets of the last iterate,

* inactive node: :math:`\\lambda_{n,j} = 0`, :math:`\\lambda_{t,j} = 0`;
* stick: :math:`\\tilde g_j = 0`, :math:`s_j = 0`;
* slip: :math:`\\tilde g_j = 0`, :math:`\\lambda_{t,j} = (a_j \\lambda_{n,j} + c_j)\\,
  \\xi_j` with the slip direction :math:`\\xi_j = \\sigma_j / |\\sigma_j|` of the last
  iterate (the law's coefficients, :mod:`mortar_contact.friction`),

one dense linear solve gives the next iterate, and the sets follow from
:math:`\\hat\\lambda_{n} = \\lambda_n - \\varepsilon \\tilde g / D` (active where positive)
and :math:`\\sigma = \\lambda_t + \\varepsilon s / D` (stick where
:math:`|\\sigma| \\le b(\\hat\\lambda_n)`). The step has converged when the sets and the
slip directions repeat: the last solve then satisfies every condition exactly.

A node whose state flips between stick and slip ``FREEZE_AFTER_FLIPS`` times keeps its
last state (the iterate is then that of a fixed set, and the conditions are checked
once more at the end).
"""

from __future__ import annotations

import time
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp

from mortar_contact.errors import ContactInputError, ConvergenceError
from mortar_contact.friction import Coulomb
from mortar_contact.solvers.enforcement import normal_enforcement
from mortar_contact.solvers.ncp import NodalSets, enforcement, slip_condition

if TYPE_CHECKING:
    from mortar_contact.results import StepResult
    from mortar_contact.system import DiscreteSystem

__all__ = ["solve_frictional_step", "slip_condition"]

#: stick/slip flips of one node after which its state is frozen for the rest of the step
FREEZE_AFTER_FLIPS = 4
#: times a step settled with frozen nodes that violate their conditions is corrected (those
#: nodes take the other state, still frozen) and iterated on
MAX_RELEASES = 4
#: contact changes (touch, lift) of one node after which it re-enters contact slipping
RETOUCH_SLIPS = 2
#: a slip direction that turns by more than 90 degrees + acos(REVERSAL_COS) between two
#: iterates is a reversal: the node sticks (disabled with a value above 1)
REVERSAL_COS = 0.5
#: slip directions (3D) agreeing to this are the same (the Newton step converges them
#: quadratically); the loose value holds for the inexact solves of an iterative back end
DIRECTION_TOL = 1e-10
DIRECTION_TOL_LOOSE = 1e-5


def _violated(active, stick, lam_n, lam_hat, sigma, bound, slip, t_free, tol=1e-9) -> int:
    """The number of slave nodes of a settled iterate that violate a condition
    (:func:`violations`)."""
    return int(violations(active, stick, lam_n, lam_hat, sigma, bound, slip, t_free, tol).sum())


def violations(active, stick, lam_n, lam_hat, sigma, bound, slip, t_free, tol=1e-9):
    """The slave nodes of a settled iterate that violate a condition (the guards against
    chattering choose states by rule, not by the test): a tensile active node, an
    inactive one that penetrates, a stick node beyond its bound, or a slip node whose
    slip points against its friction traction."""
    scale = max(float(np.abs(lam_n).max(initial=0.0)), 1e-300)
    size = np.linalg.norm(sigma * t_free, axis=1)
    s_slip = np.einsum("ja,ja->j", sigma * t_free, slip * t_free)
    bad = active & (lam_n < -tol * scale)
    bad |= ~active & (lam_hat > tol * scale)
    bad |= active & stick & (size > bound + tol * scale)
    bad |= active & ~stick & (s_slip < -tol * scale * np.linalg.norm(slip, axis=1))
    return bad


def free_tangents(Fn: sp.spmatrix, Ft: sp.spmatrix, nt: int) -> np.ndarray:
    """(n, nt) the tangents whose force on the free DOFs is independent of the normal's
    and the earlier tangent's at the same node: the others (a node and its master points
    held along that tangent by Dirichlet conditions, as on a symmetry plane whose
    frame is tilted) carry no multiplier, which would be indeterminate.

    ``Fn`` (n_free, n) and ``Ft`` (n_free, n nt, column nt j + a) are the force
    operators on the free DOFs. Per node, Gram–Schmidt on the Gram matrix of its columns
    (normal, then the tangents): a column is independent when its part orthogonal to the
    earlier independent ones keeps more than 1e-6 of its length and of the length of the
    node's normal column."""
    Fn, Ft = sp.csc_matrix(Fn), sp.csc_matrix(Ft)
    n = Fn.shape[1]
    cols = [Fn] + [Ft[:, a::nt] for a in range(nt)]
    m = 1 + nt
    G = np.empty((n, m, m))
    for p in range(m):
        for q in range(p, m):
            G[:, p, q] = G[:, q, p] = np.asarray(cols[p].multiply(cols[q]).sum(axis=0)).ravel()
    indep = np.zeros((n, m), dtype=bool)
    for k in range(m):
        gkk = G[:, k, k]
        r2 = gkk.copy()
        if k:
            P = indep[:, :k]
            both = P[:, :, None] & P[:, None, :]
            Gpp = np.where(both, G[:, :k, :k], 0.0) + np.eye(k)[None] * ~P[:, :, None]
            g = np.where(P, G[:, :k, k], 0.0)
            r2 -= np.einsum("ja,ja->j", g, np.linalg.solve(Gpp, g[:, :, None])[:, :, 0])
        # relative to the larger of its own and the node's normal column: a tangent whose
        # force on the free DOFs is round-off (a held node above a held master node) is
        # not independent however small its own length
        indep[:, k] = (gkk > 0) & (r2 > 1e-12 * np.maximum(gkk, G[:, 0, 0]))
    return indep[:, 1:]


def check_settled(active, stick, lam_n, lam_hat, sigma, bound, slip, t_free, history) -> None:
    """Refuse a settled iterate that violates a nodal condition (:func:`_violated`)."""
    bad = _violated(active, stick, lam_n, lam_hat, sigma, bound, slip, t_free)
    if bad:
        raise ConvergenceError(
            f"the frictional sets settled with the chattering guards, but {bad} slave nodes "
            "violate the contact conditions there", history,
        )  # fmt: skip


def frictional_result(system, pdata, c, lam_n, lam_t, active, stick, f_t, frames, u,
                      history, timings, linear_solver: str):  # fmt: skip
    """The StepResult of a converged frictional step: the normal contact results of the
    state ``c`` (:func:`~mortar_contact.solvers.newton._contact_results`) with the
    friction force ``f_t`` (n_dofs,) added to the slave force, the tangential multipliers
    ``lam_t`` in the ``frames`` and the sticking nodes (all per slave node, stacked)."""
    from mortar_contact.results import StepResult
    from mortar_contact.solvers import newton

    contact = newton._contact_results(system, pdata, c, lam_n, active, u)
    off = 0
    for k, pd in enumerate(pdata):
        sl = slice(off, off + pd.s_nodes.shape[0])
        off = sl.stop
        contact[k] = replace(contact[k], force=contact[k].force + f_t[pd.s_dofs],
                             tangential=lam_t[sl].copy(), tangents=frames[sl].copy(),
                             stick=(active & stick)[sl].copy())  # fmt: skip
    x = system.contact_coordinates(u)
    return StepResult(
        u=u, multipliers=[r.multiplier for r in contact], active=[r.active for r in contact],
        newton_iterations=len(history), linear_solver=linear_solver, timings=dict(timings),
        history=history, weights=[r.weight for r in contact],
        pressure=[r.pressure for r in contact],
        size_ratio=[newton._size_ratio(system, pair, pd, x, r.active)
                    for pair, pd, r in zip(system.pairs, pdata, contact, strict=True)],
        contact=contact,
    )  # fmt: skip


class SetUpdate:
    """The nodal sets of the next iterate from the trial values, with the guards against
    chattering (their counters live for one step):

    * active where :math:`\\hat\\lambda_n > 0`, stick where :math:`|\\sigma| \\le b`;
    * a node that has lifted and touched again ``RETOUCH_SLIPS`` times enters contact
      slipping (a node that sticks as it touches can pull its neighbours off: the cycle
      of a tipping block);
    * a slipping node whose trial traction turns against its slip direction (by more than
      90 degrees + acos(``REVERSAL_COS``)) sticks: its slip passes through zero;
    * a node that flips between stick and slip ``FREEZE_AFTER_FLIPS`` times keeps its
      state for the rest of the step.
    """

    def __init__(self, n: int) -> None:
        self.flips = np.zeros(n, dtype=np.int64)
        self.contact_flips = np.zeros(n, dtype=np.int64)
        self.frozen = np.zeros(n, dtype=bool)

    def __call__(self, sets, xi, lam_hat, sigma, bound, exact: bool):
        """``(active, stick, slip directions, turn)``: the new sets, the unit trial
        tractions and the largest change of the slip direction of a node with friction
        (b > 0) from ``xi``."""
        active, stick = sets.active, sets.stick
        size = np.linalg.norm(sigma, axis=1)
        new_active = lam_hat > 0
        new_stick = new_active & (size <= bound)
        self.contact_flips += new_active != active
        new_stick &= ~(~active & new_active & (self.contact_flips >= RETOUCH_SLIPS))
        new_xi = np.where(size[:, None] > 0, sigma / np.where(size > 0, size, 1.0)[:, None], 0.0)
        reversed_ = active & ~stick & new_active & ~new_stick & (bound > 0)
        reversed_ &= np.einsum("ja,ja->j", new_xi, xi) < -REVERSAL_COS
        new_stick |= reversed_
        flipped = new_active & active & (new_stick != stick)
        self.flips += flipped
        self.frozen |= self.flips >= FREEZE_AFTER_FLIPS
        new_stick = np.where(self.frozen & new_active & active, stick, new_stick)
        # (the direction of a node without friction, b = 0, does not enter its traction)
        steered = new_active & ~new_stick & (bound > 0)
        turn = float(np.abs(new_xi - xi)[steered].max()) if steered.any() else 0.0
        return new_active, new_stick, new_xi, turn


def _interface_schur(system, needed: np.ndarray):
    """The bulk factorised once with the interface last, the interface being the free
    DOFs that the contact rows of the covered slave nodes touch (``needed``): their own
    and those of their master points. A later step that needs DOFs outside it (pairs
    found by a larger prescribed motion) factorises again with the union."""
    from mortar_contact.solvers.interface import InterfaceSchur, ReorderedError

    cache = system._linear_solvers
    old = cache.get("interface-friction")
    if old is not None and np.isin(needed, old.dofs).all():
        return old
    dofs = needed if old is None else np.union1d(needed, old.dofs)
    try:
        cache["interface-friction"] = InterfaceSchur(system, dofs)
    except ReorderedError as exc:
        raise ConvergenceError(
            f"frictional contact needs the interface back end, whose factorisation "
            f"failed: {exc}", [],
        ) from exc  # fmt: skip
    return cache["interface-friction"]


def _amg(system):
    """The frictionless AMG back end of the system (its hierarchy is shared)."""
    from mortar_contact.solvers.krylov import KrylovAMG

    cache = system._linear_solvers
    if "amg" not in cache:
        cache["amg"] = KrylovAMG(system)
    return cache["amg"]


def free_stiffness(system) -> sp.csr_matrix:
    """The bulk stiffness on the free DOFs (sliced once per problem)."""
    cache = system._linear_solvers
    if "friction-Kff" not in cache:
        free = system.free
        cache["friction-Kff"] = system.stiffness()[free][:, free].tocsr()
    return cache["friction-Kff"]


def _choose_backend(system) -> str:
    """``linear_solver`` of the settings, ``"auto"`` resolved as for frictionless contact:
    AMG for large 3D problems, else the interface system."""
    from mortar_contact.solvers.linear import prefer_amg

    choice = system.settings.linear_solver
    if choice == "auto":
        choice = "amg" if prefer_amg(system) else "interface"
    return choice


def _backend(system, choice: str, Bn, Gt, target, f, Bf=None):
    """The linear back end ``choice`` for the covered nodes' rows ``Bn``, ``Gt`` (and
    ``Bf``, the normal force rows where they are not ``Bn``)."""
    from mortar_contact.solvers.friction_systems import (
        InterfaceSystem,
        SaddleDirect,
        SaddleKrylov,
    )

    if choice == "interface":
        touched = np.union1d(Bn.tocoo().col, Gt.tocoo().col)
        if Bf is not None:
            touched = np.union1d(touched, Bf.tocoo().col)
        touched = touched[system.dof_to_free[touched] >= 0]
        if touched.size == 0:  # nothing covered: the whole contact surfaces
            from mortar_contact.solvers.interface import interface_dofs

            touched = interface_dofs(system)
        return InterfaceSystem(_interface_schur(system, touched), Bn, Gt, f, target, Bf)
    K = system.stiffness()
    free = system.free
    ud = target.copy()
    ud[free] = 0.0
    fhat = (f - K @ ud)[free]
    kdiag = K.diagonal()
    if choice == "direct":
        return SaddleDirect(free_stiffness(system), free, Bn, Gt, fhat, kdiag, Bf)
    return SaddleKrylov(_amg(system), free, Bn, Gt, fhat, kdiag, Bf)


def solve_frictional_step(system: DiscreteSystem, load_factor: float) -> StepResult:
    """Solve one frictional load step to the pseudo-time ``load_factor``; returns a
    StepResult (its ``contact`` with the tangential multipliers and stick flags) or
    raises ConvergenceError."""

    if system.formulation.basis != "dual":
        raise ContactInputError(
            "frictional contact needs dual multipliers (nodal stick/slip conditions): "
            f"formulation field 'basis' = {system.formulation.basis!r}: allowed 'dual'"
        )
    if system.settings.geometry == "current":
        from mortar_contact.solvers.friction_current import solve_frictional_step_current

        return solve_frictional_step_current(system, load_factor)
    return geometrically_linear_step(system, load_factor)


def geometrically_linear_step(system: DiscreteSystem, load_factor: float) -> StepResult:
    """The frictional step with the geometrically linear kinematics (the module
    docstring); also the predictor of the step on the current geometry."""
    from mortar_contact.conditions.tangential import tangent_frames, tangential_operator
    from mortar_contact.solvers import newton

    if system.settings.linear_solver not in ("auto", "interface", "direct", "amg"):
        raise ContactInputError(
            "NewtonSettings field 'linear_solver' = "
            f"{system.settings.linear_solver!r}: frictional contact allows 'auto', "
            "'interface', 'direct', 'amg'"
        )
    T = newton._TIMINGS
    T.clear()
    u0 = system.u.copy()
    target = u0.copy()
    target[system.fixed] = system.prescribed(load_factor)[system.fixed]
    zero = np.zeros_like(u0)
    radii = newton.search_radii(system, zero, target)
    pdata = [
        newton._pair_data(system, p, zero, r) for p, r in zip(system.pairs, radii, strict=True)
    ]
    base = newton._reference_base(system, pdata, system.pairs)
    c0, B = base
    dim = system.dim
    nt = dim - 1
    frames = tangent_frames(c0.normals)
    Gts, off = [], 0
    for pd, mo in zip(pdata, c0.mortar, strict=True):
        n = pd.s_nodes.shape[0]
        Gts.append(tangential_operator(mo, frames[off : off + n], pd.s_dofs, pd.m_dofs,
                                       system.n_dofs))  # fmt: skip
        off += n
    Gt = sp.vstack(Gts).tocsr()
    n_s = c0.D.shape[0]
    # the slip-bound coefficients of every slave node (b = a max(0, lam_hat) + c; a
    # frictionless pair of a frictional system: Coulomb with mu = 0)
    coeffs = [(pair.friction or Coulomb(0.0)).coefficients(load_factor) for pair in system.pairs]
    counts = [pd.s_nodes.shape[0] for pd in pdata]
    a_slip = np.repeat([a for a, _ in coeffs], counts)
    c_slip = np.repeat([c for _, c in coeffs], counts)

    st = newton._State(u=target.copy(), lam=np.zeros(n_s), history=[])
    covered = newton._contact_nodes(system, c0, st)
    cov = np.flatnonzero(covered)
    n_c = cov.size
    rows_t = (nt * cov[:, None] + np.arange(nt)[None, :]).ravel()
    Bn_c, Gt_c = B[cov].tocsr(), Gt[rows_t].tocsr()
    # a smoothed master: the gap rows B are its surface's, the normal forces its facets'
    Bf_c = None if c0.Bg is None else c0.Bt.T.tocsr()[cov]
    choice = _choose_backend(system)
    t0 = time.perf_counter()
    backend = _backend(system, choice, Bn_c, Gt_c, target, system.force_at(load_factor),
                       Bf_c)  # fmt: skip
    T["factorisation"] += time.perf_counter() - t0
    U = backend.dofs
    BnU, GtU = backend.operators()
    # gap = BnU u_U + g0, slip = -GtU u_U + s0 (the step's slip counts from u0)
    outside = target.copy()
    outside[U] = 0.0
    before = u0.copy()
    before[U] = 0.0
    g0 = c0.gap[cov] + Bn_c @ outside
    s0 = (-(Gt_c @ (outside - before)) + GtU @ u0[U]).reshape(n_c, nt)
    D, eps = c0.D[cov], c0.eps[cov]
    # the tangential multipliers of the last converged step (the penalty's stick spring
    # starts from them)
    lt_prev_all = np.concatenate([
        t if t is not None and t.shape == (pd.s_nodes.shape[0], nt)
        else np.zeros((pd.s_nodes.shape[0], nt))
        for t, pd in zip(getattr(system, "tangential_multipliers", None)
                         or [None] * len(pdata), pdata, strict=True)
    ])  # fmt: skip
    # tangents whose force on the free DOFs is independent of the normal's (a held one
    # carries no multiplier)
    free = system.free
    Bforce = Bn_c if Bf_c is None else Bf_c
    t_free = free_tangents(Bforce[:, free].T.tocsc(), Gt_c[:, free].T.tocsc(), nt)
    law = enforcement(system.formulation, D, eps, a_slip[cov], c_slip[cov], t_free,
                      lt_prev_all[cov], backend.scale)  # fmt: skip
    ln_prev = np.concatenate([
        m if m is not None and m.shape == (pd.s_nodes.shape[0],)
        else np.zeros(pd.s_nodes.shape[0])
        for m, pd in zip(system.multipliers or [None] * len(pdata), pdata, strict=True)
    ])[cov]  # fmt: skip
    if hasattr(backend, "guess"):
        # an iterative back end starts from the last converged step
        backend.guess(u0[U], np.concatenate([ln_prev, lt_prev_all[cov].ravel()]))

    # first sets: the active-set guess of the frictionless iteration, every node sticking
    c_start = newton._evaluate_reference(system, base, target)
    normal = normal_enforcement(system.formulation)
    active = newton._active_set(normal, st.lam, c_start, covered, True,
                                system.settings.active_check_factor,
                                float(np.abs((target - u0)[system.fixed]).max())
                                if system.fixed.size else 0.0)[cov]  # fmt: skip
    sets = NodalSets(active=active, stick=active.copy(), sigma=np.zeros((n_c, nt)),
                     bound=np.zeros(n_c))  # fmt: skip
    xi = np.zeros((n_c, nt))
    update = SetUpdate(n_c)
    history = []
    converged = False
    # an iterative back end solves loosely until the sets repeat, exactly from then on
    # (the step converges when they repeat after an exact solve)
    exact = not backend.iterative
    for it in range(system.settings.max_iterations):
        active, stick = sets.active, sets.stick
        rows = law.rows(sets, g0, s0)
        u_U, lam = backend.solve(rows, exact)
        lam_n = lam[:n_c]
        lam_t = lam[n_c:].reshape(n_c, nt)
        gap = BnU @ u_U + g0
        slip = (-(GtU @ u_U)).reshape(n_c, nt) + s0
        lam_hat, sigma = law.trial(lam_n, lam_t, gap, slip)
        bound = law.bound(lam_hat)
        new_active, new_stick, new_xi, turn = update(sets, xi, lam_hat, sigma, bound, exact)
        slipping = new_active & ~new_stick
        same_dir = turn <= (DIRECTION_TOL if exact else DIRECTION_TOL_LOOSE)
        changed = int(np.sum(new_active != active) + np.sum(new_stick != stick))
        history.append(dict(it=it, res=np.nan, gap=np.nan, du=np.nan, kinematics="reference",
                            n_active=int(new_active.sum()), n_changed=changed,
                            n_stick=int(new_stick.sum()), n_frozen=int(update.frozen.sum()),
                            turn=turn))  # fmt: skip
        if changed == 0 and same_dir and it > 0:
            if exact:
                converged = True
                break
            exact = True  # and stays so for the rest of the step
        xi = np.where(slipping[:, None], new_xi, xi)
        sets = NodalSets(active=new_active, stick=new_stick, sigma=sigma,
                         bound=np.maximum(bound, 0.0))  # fmt: skip
    T["linear_solve"] += backend.timings["linear_solve"]
    if not converged:
        raise ConvergenceError(
            f"frictional active sets not settled in {system.settings.max_iterations} "
            "iterations", history,
        )  # fmt: skip
    check_settled(active, stick, lam_n, lam_hat, sigma, bound, slip, t_free, history)
    u = target.copy()
    u[U] = u_U
    t0 = time.perf_counter()
    u = backend.complete(u)
    T["linear_solve"] += time.perf_counter() - t0
    lam_full = np.zeros(n_s)
    lam_full[cov] = lam_n
    act_full = np.zeros(n_s, dtype=bool)
    act_full[cov] = active
    lt_full = np.zeros((n_s, nt))
    lt_full[cov] = lam_t
    stick_full = np.zeros(n_s, dtype=bool)
    stick_full[cov] = stick
    c = newton._evaluate_reference(system, base, u)
    return frictional_result(system, pdata, c, lam_full, lt_full, act_full, stick_full,
                             Gt.T @ lt_full.ravel(), frames, u, history, T,
                             backend.name)  # fmt: skip
