"""Linear solvers of the condensed Newton system.

``DirectCondensed`` builds the condensed sparse system (multipliers eliminated, see
:mod:`mortar_contact.solvers.condensation`) and factorises it with SuperLU in every
iteration. It is the reference path and works for any bulk operator.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from mortar_contact.errors import ConvergenceError
from mortar_contact.solvers.condensation import condense, recover_multipliers


def factorize(A: sp.spmatrix):
    """SuperLU with a symmetric fill-reducing ordering (the systems are near-symmetric).

    A singular matrix (a body neither supported by Dirichlet conditions nor by active
    contact) raises ``ConvergenceError`` with that explanation.
    """
    try:
        return splu(
            sp.csc_matrix(A),
            permc_spec="MMD_AT_PLUS_A",
            diag_pivot_thresh=0.1,
            options=dict(SymmetricMode=True),
        )
    except RuntimeError as exc:
        raise ConvergenceError(
            f"singular linear system ({exc}): a body is not held by Dirichlet conditions or "
            "active contact (rigid-body motion), or a contact constraint is redundant",
            [],
        ) from exc


def solve_checked(A: sp.spmatrix, b: np.ndarray) -> np.ndarray:
    """Factorise and solve; a solution whose residual is not small reveals a singular
    (or numerically singular) matrix and raises ``ConvergenceError``."""
    x = factorize(A).solve(b)
    rel = np.linalg.norm(A @ x - b) / max(np.linalg.norm(b), 1e-300)
    if not np.isfinite(rel) or rel > 1e-6:
        raise ConvergenceError(
            f"singular linear system (relative solve residual {rel:.1e}): "
            "a body is not held by Dirichlet conditions or active contact (rigid-body "
            "motion), or a contact constraint is redundant",
            [],
        )
    return x


def penalty_tangent(c, active: np.ndarray, free: np.ndarray) -> sp.csr_matrix:
    """:math:`\\partial\\lambda/\\partial u` of the penalty law
    :math:`\\lambda_j = -\\varepsilon_j\\tilde g_j/D_{jj}` on the active set (rows: slave
    nodes, columns: free DOFs)."""
    Dsafe = np.where(active, c.D, 1.0)
    a = np.where(active, -c.eps / Dsafe, 0.0)
    b = np.where(active, c.eps * c.gap / Dsafe**2, 0.0)
    L = sp.diags(a) @ c.G + sp.diags(b) @ c.dD
    return L.tocsr()[:, free]


class DirectCondensed:
    """Condense the multipliers and factorise the full condensed system each iteration."""

    def __init__(self, problem) -> None:
        self.problem = problem
        free = problem.free
        self.Kff = problem.stiffness()[free][:, free].tocsr()
        self.kdiag = problem.stiffness().diagonal()

    def _row_scale(self, c) -> np.ndarray:
        kd = self.kdiag[c.sdofs].mean(axis=1)
        return kd / np.where(c.D > 0, c.D, 1.0)

    def solve(self, c, R, lam, active, is_alm):
        p = self.problem
        free = p.free
        C = c.C[free][:, free]
        Bt = c.Bt[free]
        if is_alm:
            A = (self.Kff - C).tocsr()
            r = -(R + c.Bt @ lam)[free]
            G = c.G[:, free]
            sdof = np.where(c.sdofs >= 0, p.dof_to_free[c.sdofs], -1)
            cond = condense(A, r, Bt, G, c.gap, c.D, c.normals, active, sdof, self._row_scale(c))
            du = solve_checked(cond.matrix, cond.rhs)
            lam_new = recover_multipliers(cond, A, du, r, c.D.shape[0])
            return du, lam_new
        L = penalty_tangent(c, active, free)
        A = (self.Kff - C - Bt @ L).tocsr()
        du = solve_checked(A, -R[free])
        return du, lam


def make_linear_solver(problem, pdata):
    """Linear solver for ``settings.linear_solver`` (``"auto"`` and ``"direct"`` both give
    the condensed direct solver, the only back end so far)."""
    return DirectCondensed(problem)
