"""Linear solvers of the condensed Newton system.

Two back ends share one interface (``start``, ``residual``, ``solve``, ``complete`` and the
array ``dofs`` of the unknowns the Newton iterations update):

* ``DirectCondensed`` builds the condensed sparse system (multipliers eliminated, see
  :mod:`mortar_contact.solvers.condensation`) and factorises it with SuperLU in every
  iteration. It is the reference path and works for any size of interface.
* :class:`mortar_contact.solvers.interface.InterfaceSchur` factorises the bulk once and
  iterates on the contact-surface DOFs only (the default when the interface is small).
"""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import SuperLU, splu

from mortar_contact.errors import ConvergenceError
from mortar_contact.solvers.condensation import condense, recover_multipliers
from mortar_contact.solvers.saddle import saddle_system, split_solution

if TYPE_CHECKING:
    from mortar_contact.solvers.interface import InterfaceSchur
    from mortar_contact.system import DiscreteSystem

log = logging.getLogger(__name__)


def factorize(A: sp.spmatrix, permc_spec: str = "MMD_AT_PLUS_A") -> SuperLU:
    """SuperLU with a symmetric fill-reducing ordering (the systems are near-symmetric;
    ``permc_spec`` another of SuperLU's column orderings).

    A singular matrix (a body neither supported by Dirichlet conditions nor by active
    contact) raises ``ConvergenceError`` with that explanation.
    """
    try:
        return splu(
            sp.csc_matrix(A),
            permc_spec=permc_spec,
            diag_pivot_thresh=0.1,
            options=dict(SymmetricMode=True),
        )
    except RuntimeError as exc:
        raise singular_error(str(exc)) from exc


def singular_error(detail: str) -> ConvergenceError:
    """The error raised for a singular Newton system, with its likely causes."""
    return ConvergenceError(
        f"singular linear system ({detail}): a body is not held by Dirichlet conditions or "
        "active contact (rigid-body motion), or a contact constraint is redundant",
        [],
    )


def solve_checked(A: sp.spmatrix | np.ndarray, b: np.ndarray,
                  permc_spec: str = "MMD_AT_PLUS_A") -> np.ndarray:  # fmt: skip
    """Factorise and solve (SuperLU for sparse, LAPACK for dense A); a solution whose
    residual is not small reveals a singular (or numerically singular) matrix and raises
    ``ConvergenceError``."""
    if sp.issparse(A):
        x = factorize(A, permc_spec).solve(b)
    else:
        A = np.asarray(A)
        try:
            x = np.linalg.solve(A, b)
        except np.linalg.LinAlgError as exc:
            raise singular_error(str(exc)) from exc
    rel = np.linalg.norm(A @ x - b) / max(np.linalg.norm(b), 1e-300)
    if not np.isfinite(rel) or rel > 1e-6:
        raise singular_error(f"relative solve residual {rel:.1e}")
    return x


def penalty_tangent(c, active: np.ndarray, cols: np.ndarray, eps=None) -> sp.csr_matrix:
    """:math:`\\partial\\lambda/\\partial u` of the penalty law
    :math:`\\lambda_j = -\\varepsilon_j\\tilde g_j/D_{jj}` on the active set (rows: slave
    nodes, columns: the DOFs ``cols``); ``eps`` replaces ``c.eps`` (the coverage penalty
    of sliver nodes)."""
    eps = c.eps if eps is None else np.where(active, eps, 0.0)
    Dsafe = np.where(active, c.D, 1.0)
    a = np.where(active, -eps / Dsafe, 0.0)
    b = np.where(active, eps * c.gap / Dsafe**2, 0.0)
    L = sp.diags(a) @ c.G + sp.diags(b) @ c.dD
    return L.tocsr()[:, cols]


def row_scale(kdiag: np.ndarray, c) -> np.ndarray:
    """Scale of the gap rows in the condensed system (conditioning only): the mean bulk
    stiffness diagonal of the slave node over D_jj."""
    kd = kdiag[c.sdofs].mean(axis=1)
    return kd / np.where(c.D > 0, c.D, 1.0)


def soft_split(c, lam: np.ndarray, active: np.ndarray, cols: np.ndarray):
    """The active nodes that take the coverage penalty instead of an exact constraint
    (ALM nodes covered on a sliver, :func:`~mortar_contact.formulation.coverage_penalty`):
    ``(exact, soft, L, lam_exact)`` with the penalty tangent ``L`` (rows: slave nodes,
    columns ``cols``) of the soft ones, and the multipliers with those of the soft nodes
    zeroed; ``soft`` is None when there are none. A soft node's multiplier is
    :math:`\\lambda_j(u) + L_j\\Delta u` after the correction, and its force enters the
    tangent as :math:`-B^T L`."""
    soft = active & (c.eps_soft < np.inf) if c.eps_soft is not None else None
    if soft is None or not soft.any():
        return active, None, None, lam
    L = penalty_tangent(c, soft, cols, c.eps_soft)
    # the penalty follows the covered share rho_j = D^0_j / w_j, which moves with D_jj
    # (rho_j proportional to D_jj at a fixed stretch): d eps / d D = slope rho / D
    Dsafe = np.where(soft, c.D, 1.0)
    rho = np.where(soft, c.D_ref / np.where(c.w > 0, c.w, 1.0), 0.0)
    b = np.where(soft, -c.gap / Dsafe * c.eps_soft_slope * rho / Dsafe, 0.0)
    L = (L + (sp.diags(b) @ c.dD).tocsr()[:, cols]).tocsr()
    return active & ~soft, soft, L, np.where(soft, 0.0, lam)


def rows_on_unknowns(P: sp.csr_matrix, cols: np.ndarray) -> sp.csr_matrix:
    """The block of the slave rows' transformation P on the unknowns ``cols``; refused
    when a row of an unknown would take in the row of a fixed DOF (whose reaction is not
    an unknown of the system)."""
    Pc = P[cols]
    inside = np.zeros(P.shape[1], dtype=bool)
    inside[cols] = True
    coo = Pc.tocoo()
    if np.any(~inside[coo.col] & (coo.data != 0.0)):
        from mortar_contact.errors import ContactInputError

        raise ContactInputError(
            "a quadratic slave surface has a fixed displacement component at an edge node "
            "whose corner is free in that component (or the reverse); fix the corners and "
            "edge nodes of a slave surface edge together"
        )
    return Pc[:, cols].tocsr()


def transformed_rows(P: sp.csr_matrix, cols: np.ndarray, A, r: np.ndarray, Bt):
    """``(P A, P r, P B^T)`` on the unknowns ``cols``: the rows of the equilibrium
    equations combined by the slave rows' transformation P of a transformed dual basis
    (MortarOperators.slave_rows), after which the slave block of :math:`B^T` is diagonal
    and the multipliers condense node by node. P may only combine rows of unknowns."""
    Pc = rows_on_unknowns(P, cols)
    A = Pc @ A
    return (A.tocsr() if sp.issparse(A) else np.asarray(A)), Pc @ r, (Pc @ Bt).tocsr()


def multiplier_route(formulation) -> str:
    """How a back end treats the active constraints of ``formulation``: ``"eliminate"``
    (MPC, :mod:`~mortar_contact.solvers.elimination`), ``"saddle"`` (standard multipliers
    as unknowns) or ``"condense"`` (dual multipliers condensed)."""
    from mortar_contact.formulation import MPC

    if isinstance(formulation, MPC):
        return "eliminate"
    return "saddle" if formulation.basis == "standard" else "condense"


def contact_correction(A, c, R, lam, active, exact: bool, route: str, cols, sdof, scale):
    """Correction on the unknowns ``cols`` of one semi-smooth Newton iteration.

    ``A`` is the tangent without the contact force term (:math:`K - C` or its interface
    Schur complement, sparse or dense) restricted to ``cols``, ``R`` the full residual and
    ``sdof`` the rows of the slave node components within ``cols`` (-1: fixed). Solves

    * ALM, dual: :math:`A\\Delta u - B^T\\lambda = -(R + B^T\\lambda_{old})` with the gap
      constraints, multipliers condensed (:mod:`~mortar_contact.solvers.condensation`);
    * ALM, standard: the same as a saddle-point system (:mod:`~mortar_contact.solvers.saddle`);
    * MPC (``route="eliminate"``): the same with the slots of the active slave nodes
      eliminated (:mod:`~mortar_contact.solvers.elimination`);
    * penalty: :math:`(A - B^T\\,\\partial\\lambda/\\partial u)\\Delta u = -R`.

    Returns ``(du on cols, multipliers)``.
    """
    Bt = c.Bt[cols]
    if not exact:
        BL = Bt @ penalty_tangent(c, active, cols)
        return solve_checked(A - (BL if sp.issparse(A) else BL.toarray()), -R[cols]), lam
    active, soft, L, lam_exact = soft_split(c, lam, active, cols)
    if soft is not None:
        BL = Bt @ L
        A = A - (BL if sp.issparse(A) else BL.toarray())
    r = -(R + c.Bt @ lam_exact)[cols]
    G = c.G[:, cols]
    if route == "saddle":
        K, rhs, act, s = saddle_system(A, r, Bt, G, c.gap, active, scale)
        du, lam_new = split_solution(solve_checked(K, rhs), cols.shape[0], act, s, c.D.shape[0])
    else:
        if getattr(c, "slave_rows", None) is not None:
            A, r, Bt = transformed_rows(c.slave_rows, cols, A, r, Bt)
        if route == "eliminate":
            from mortar_contact.solvers.elimination import eliminate, recover

            el = eliminate(A, r, Bt, G, c.gap, c.normals, active, sdof)
            v = solve_checked(el.matrix, el.rhs)
            du, lam_new = recover(el, A, v, r, c.D.shape[0])
            if soft is not None:
                lam_new = np.where(soft, lam + L @ du, lam_new)
            return du, lam_new
        cond = condense(A, r, Bt, G, c.gap, c.D, c.normals, active, sdof, scale)
        du = solve_checked(cond.matrix, cond.rhs)
        lam_new = recover_multipliers(cond, A, du, r, c.D.shape[0])
    if soft is not None:
        lam_new = np.where(soft, lam + L @ du, lam_new)
    return du, lam_new


class DirectCondensed:
    """Condense the multipliers and factorise the full condensed system each iteration."""

    name = "direct"

    def __init__(self, system) -> None:
        self.system = system
        free = system.free
        self.Kff = system.stiffness()[free][:, free].tocsr()
        self.kdiag = system.stiffness().diagonal()
        self.dofs = free
        self._f: np.ndarray | None = None
        self._absK = None

    def start(self, u: np.ndarray, f: np.ndarray) -> None:
        self._f = f

    def residual(self, u: np.ndarray, c, lam: np.ndarray) -> np.ndarray:
        """:math:`R = K u - f - B^T\\lambda` (all DOFs)."""
        return self.system.stiffness() @ u - self._f - c.Bt @ lam

    def residual_scale(self, u: np.ndarray, c, lam: np.ndarray) -> float:
        """:math:`\\| |K| |u| \\| + \\| |B^T| |\\lambda| \\|` on the free DOFs: the
        residual of an exact solution is of order eps times this."""
        if self._absK is None:
            self._absK = abs(self.system.stiffness())
        free = self.system.free
        return float(np.linalg.norm((self._absK @ np.abs(u))[free])
                     + np.linalg.norm((abs(c.Bt) @ np.abs(lam))[free]))  # fmt: skip

    def solve(
        self, c, R: np.ndarray, lam: np.ndarray, active: np.ndarray, exact: bool
    ) -> tuple[np.ndarray, np.ndarray]:
        """Full-length correction (zero on fixed DOFs) and the new multipliers."""
        p = self.system
        free = p.free
        A = (self.Kff - c.C[free][:, free]).tocsr()
        sdof = np.where(c.sdofs >= 0, p.dof_to_free[c.sdofs], -1)
        du = np.zeros(p.n_dofs)
        route = multiplier_route(p.formulation)
        du[free], lam_new = contact_correction(A, c, R, lam, active, exact, route, free,
                                               sdof, row_scale(self.kdiag, c))  # fmt: skip
        return du, lam_new

    def complete(self, u: np.ndarray) -> np.ndarray:
        return u


class TangentBulk:
    """Finite strain for a condensed back end (mixed in before it): the residual
    :math:`R = f_{int}(u) - f_{follow}(u) - f - B^T\\lambda` and the bulk tangent
    (with the follower loads' stiffness) :math:`K_T(u)` of each
    iterate in place of the fixed stiffness (``Kff``), and the step length that keeps
    every element's J > 0."""

    def residual(self, u: np.ndarray, c, lam: np.ndarray) -> np.ndarray:
        """:math:`R = f_{int}(u) - f - B^T\\lambda`; keeps :math:`K_T(u)` for the solve
        that follows."""
        f_int, K = self.system.residual_force_and_tangent(u)
        free = self.system.free
        self._K = K
        self.Kff = K[free][:, free].tocsr()
        self._absK = None
        self.bulk_changed()
        return f_int - self._f - c.Bt @ lam

    def bulk_changed(self) -> None:
        """Drop what was built from the last tangent (nothing here)."""

    def step_length(self, u: np.ndarray, du: np.ndarray) -> float:
        """The share of the correction ``du`` that inverts no element
        (:func:`~mortar_contact.solvers.finite_strain.step_length`)."""
        from mortar_contact.solvers.finite_strain import step_length

        return step_length(self.system, u, du)

    def residual_scale(self, u: np.ndarray, c, lam: np.ndarray) -> float:
        K = getattr(self, "_K", None)
        self._absK = abs(K if K is not None else self.system.stiffness())
        free = self.system.free
        return float(np.linalg.norm((self._absK @ np.abs(u))[free])
                     + np.linalg.norm((abs(c.Bt) @ np.abs(lam))[free]))  # fmt: skip


class DirectTangent(TangentBulk, DirectCondensed):
    """Finite strain, direct: the condensed system of :math:`K_T(u) - C` factorised in
    every iteration."""

    name = "direct"


#: 3D problems with more free DOFs than this use the AMG back end under "auto" (on the
#: hertz3d meshes it is already twice as fast as the sparse direct solvers at 4000 DOFs).
AMG_MIN_DOFS = 3000


#: Penalty factors (units of E_min / h) from which the AMG preconditioner, built on the
#: bulk stiffness alone, loses its grip on the penalised system: such problems keep a
#: direct solver up to AMG_MIN_DOFS_STIFF free DOFs.
STIFF_PENALTY = 1e5
AMG_MIN_DOFS_STIFF = 20000


def penalty_scale(system) -> float:
    """Largest penalty of the system in units of E_min / h (0 for ALM)."""
    from mortar_contact.formulation import Penalty

    form = system.formulation
    if not isinstance(form, Penalty):
        return 0.0
    if form.penalty is None:
        return float(form.penalty_factor)
    out = 0.0
    for pair in system.pairs:
        e_min = pair.e_min
        h = pair.slave.element_sizes(system.X[system.surface_nodes(pair.slave)])
        out = max(out, float(form.penalty * h.max() / e_min))
    return out


def prefer_amg(system) -> bool:
    """AMG for large 3D problems with dual multipliers (sparse direct factorisations of 3D
    stiffness matrices grow too fast in time and memory); a stiff penalty raises the size
    from which it is preferred."""
    if system.dim != 3 or system.formulation.basis != "dual":
        return False
    n_min = AMG_MIN_DOFS_STIFF if penalty_scale(system) >= STIFF_PENALTY else AMG_MIN_DOFS
    return system.free.shape[0] > n_min


def make_linear_solver(system: DiscreteSystem) -> DirectCondensed | InterfaceSchur:
    """Back end for ``settings.linear_solver``; the interface factorisation is kept on the
    system and reused by later steps (the bulk stiffness does not change).

    ``"auto"``: the interface solver when the system has contact pairs and a small
    interface (:func:`mortar_contact.solvers.interface.prefer_interface`), the direct
    condensed solver otherwise.
    """
    from mortar_contact.solvers.interface import InterfaceSchur, ReorderedError, prefer_interface

    requested = system.settings.linear_solver
    choice = requested
    if system.finite_strain:
        # the bulk tangent changes with every iterate: nothing to factorise once
        if requested == "interface":
            from mortar_contact.errors import ContactInputError

            raise ContactInputError(
                f"NewtonSettings field 'linear_solver' = {requested!r}: a finite-strain "
                "system takes 'direct', 'amg' or 'auto'"
            )
        if choice == "auto":
            choice = "amg" if prefer_amg(system) else "direct"
        cache = system._linear_solvers
        key = f"tangent-{choice}"
        if key not in cache:
            if choice == "amg":
                from mortar_contact.solvers.krylov import KrylovTangent

                cache[key] = KrylovTangent(system)
            else:
                cache[key] = DirectTangent(system)
        return cache[key]
    if choice == "auto":
        if prefer_amg(system):
            choice = "amg"
        else:
            choice = "interface" if prefer_interface(system) else "direct"
    cache = system._linear_solvers
    if choice not in cache:
        if choice == "amg":
            from mortar_contact.solvers.krylov import KrylovAMG

            cache[choice] = KrylovAMG(system)
        elif choice == "interface":
            try:
                cache[choice] = InterfaceSchur(system)
            except ReorderedError:
                if requested == "interface":
                    raise
                log.warning("interface factorisation pivoted; using the direct solver")
                cache[choice] = cache.get("direct") or DirectCondensed(system)
                cache["direct"] = cache[choice]
        else:
            cache[choice] = DirectCondensed(system)
    return cache[choice]
