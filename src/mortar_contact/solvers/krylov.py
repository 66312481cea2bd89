"""Iterative back end for large (3D) problems: Krylov solves preconditioned by smoothed
aggregation AMG on the contact-coupled stiffness.

The Newton system with dual multipliers is condensed as in
:mod:`mortar_contact.solvers.condensation`, here in its elimination form. For every
active slave node :math:`j` one *slot* DOF :math:`s_j` (its largest free normal component)
carries the multiplier: with :math:`B` the force operator (:math:`B^T\\lambda` is the contact
force) and :math:`b_j = B_{j s_j} = -D_{jj} n_{j,s_j}` (D diagonal, so :math:`\\lambda_j` is
the only multiplier acting on :math:`s_j`),

.. math::
    \\lambda_j = \\big((A\\Delta u)_{s_j} - r_{s_j}\\big)/b_j,\\qquad
    S^T(A\\Delta u - r) = 0 \\ \\text{off the slots},\\qquad
    G_j\\Delta u = -\\tilde g_j \\ \\text{on the slots},

with :math:`S^T v = v - B^T\\,\\mathrm{diag}(1/b)\\,v_{s}`. GMRES solves this system
(matrix-free: one product with :math:`A = K - C` per iteration). Its right preconditioner
is the exact solver of the same system with :math:`G \\to B` and :math:`A \\to K`, written
as a multi-point constraint :math:`\\Delta u = T y + c`, :math:`T = S` (the slot DOF follows
its master nodes), whose reduced operator :math:`\\hat K = T^T K T + I_s` is symmetric
positive definite; one V-cycle of a smoothed aggregation hierarchy of :math:`\\hat K`
(pyamg, rigid-body modes as near-null space, sparse direct coarse solve) approximates
:math:`\\hat K^{-1}`. The hierarchy is kept while the active set stays the same and is
rebuilt when it changes (or when GMRES needs many more iterations than after the last
build). Penalty uses the same scheme with :math:`\\hat K = K + B_A^T\\,
\\mathrm{diag}(\\varepsilon/D)\\,B_A`.
"""

from __future__ import annotations

import logging

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from mortar_contact.errors import ContactInputError, ConvergenceError
from mortar_contact.solvers.linear import DirectCondensed, penalty_tangent, row_scale

log = logging.getLogger(__name__)

#: Relative residual of the condensed system at which GMRES stops.
RTOL = 1e-10
#: Tolerance of solves whose active set differs from the previous solve's (the step is
#: not the last one of the semi-smooth iteration, so its accuracy is not the final one).
RTOL_ACTIVE_SET_CHANGE = 1e-4
#: Tolerance of the solves of the geometrically linear predictor, and the Newton residual
#: at which the predictor hands over to the current kinematics.
RTOL_PREDICTOR = 1e-6
MAX_ITERATIONS = 1000
RESTART = 100
#: The hierarchy is rebuilt when more than this fraction of the active nodes changed since
#: it was built, or when GMRES needs more than REBUILD_ITERATIONS times the iterations of
#: the first solve with it.
REBUILD_FRACTION = 0.25
REBUILD_ITERATIONS = 1.5


def rigid_body_modes(problem) -> np.ndarray:
    """(n_dofs, 3 or 6) translations and rotations about the origin of every DOF."""
    X = problem.dof_coordinates()
    dim = X.shape[1]
    comp = np.zeros(problem.n_dofs, dtype=np.int64)
    for c in range(dim):
        comp[problem.node_dofs[:, c]] = c
    if problem.n_dofs != problem.node_dofs.size:
        # DOFs off the vertices (P2): component from the vector-element ordering
        for k, s in enumerate(problem.solids):
            d = s.basis.element_dofs + problem.dof_offset[k]
            for c in range(dim):
                comp[d[c::dim]] = c
    x = X
    modes = [(comp == c).astype(float) for c in range(dim)]
    pairs = [(0, 1)] if dim == 2 else [(0, 1), (1, 2), (2, 0)]
    for a, b in pairs:  # rotation in the (a, b) plane: u_a = -x_b, u_b = x_a
        r = np.zeros(problem.n_dofs)
        r[comp == a] = -x[comp == a, b]
        r[comp == b] = x[comp == b, a]
        modes.append(r)
    return np.stack(modes, axis=1)


class KrylovAMG(DirectCondensed):
    """GMRES on the condensed system with a smoothed aggregation preconditioner."""

    name = "amg"
    predictor_tolerance = 10 * RTOL_PREDICTOR

    def __init__(self, problem) -> None:
        super().__init__(problem)
        if problem.formulation.basis == "standard":
            raise ContactInputError(
                "NewtonSettings field 'linear_solver' = 'amg': needs dual multipliers "
                "(basis='dual'); standard multipliers are solved by 'direct' or 'interface'"
            )
        self._modes = rigid_body_modes(problem)[problem.free]
        self._ml = None
        self._ml_active: np.ndarray | None = None
        self._ml_iterations = 0
        self._last_active: np.ndarray | None = None
        #: set by the Newton driver while it iterates on the geometrically linear predictor
        self.predicting = False
        #: GMRES iterations of every solve and the number of hierarchy builds
        self.iterations: list[int] = []
        self.builds = 0

    # --- preconditioner --------------------------------------------------------------
    def _stale(self, active: np.ndarray) -> bool:
        """Whether the hierarchy must be (re)built for this active set."""
        if self._ml is None or self._ml_active is None:
            return True
        if self._ml_active.shape != active.shape:
            return True
        changed = int(np.sum(self._ml_active != active))
        if changed > REBUILD_FRACTION * max(int(active.sum()), 1):
            return True
        return bool(self.iterations) and self.iterations[-1] > REBUILD_ITERATIONS * max(
            self._ml_iterations, 1
        )

    def _build(self, Khat: sp.csr_matrix, active: np.ndarray, modes: np.ndarray):
        import pyamg

        self._ml = pyamg.smoothed_aggregation_solver(
            Khat, B=modes, coarse_solver="splu", max_coarse=2000,
            strength=("symmetric", {"theta": 0.0}),
            presmoother=("gauss_seidel", {"sweep": "forward"}),
            postsmoother=("gauss_seidel", {"sweep": "backward"}),
        )  # fmt: skip
        self._ml_active = active.copy()
        self._ml_iterations = 0
        self.builds += 1
        return self._ml

    def _vcycle(self, b: np.ndarray) -> np.ndarray:
        return self._ml.solve(b, maxiter=1, tol=1e-300, cycle="V")

    def _tolerance(self, active: np.ndarray) -> float:
        loose = self._last_active is not None and (
            self._last_active.shape != active.shape or np.any(self._last_active != active)
        )
        self._last_active = active.copy()
        if loose:
            return RTOL_ACTIVE_SET_CHANGE
        return RTOL_PREDICTOR if self.predicting else RTOL

    def _gmres(self, matvec, precond, rhs: np.ndarray, rtol: float) -> np.ndarray:
        """Right-preconditioned restarted GMRES: solve (K P^-1) z = rhs, return P^-1 z."""
        n = rhs.shape[0]
        op = sla.LinearOperator((n, n), matvec=lambda z: matvec(precond(z)), dtype=float)
        count = [0]

        def cb(_):
            count[0] += 1

        scale = max(np.linalg.norm(rhs), 1e-300)
        z, info = sla.gmres(op, rhs, rtol=rtol, atol=0.0, restart=RESTART,
                            maxiter=MAX_ITERATIONS // RESTART + 1, callback=cb,
                            callback_type="pr_norm")  # fmt: skip
        x = precond(z)
        rel = np.linalg.norm(matvec(x) - rhs) / scale
        self.iterations.append(count[0])
        if self._ml_iterations == 0:
            self._ml_iterations = count[0]
        if not np.isfinite(rel) or rel > 1e3 * rtol:
            raise ConvergenceError(
                f"GMRES did not converge (relative residual {rel:.1e} after {count[0]} "
                "iterations); a body may be held only by contact, or try "
                "linear_solver='direct'",
                [],
            )
        return x

    # --- Newton correction -----------------------------------------------------------
    def solve(
        self, c, R: np.ndarray, lam: np.ndarray, active: np.ndarray, is_alm: bool
    ) -> tuple[np.ndarray, np.ndarray]:
        p = self.problem
        free = p.free
        A = (self.Kff - c.C[free][:, free]).tocsr()
        du = np.zeros(p.n_dofs)
        if not is_alm:
            du[free] = self._penalty(A, c, R, active, free)
            return du, lam
        du[free], lam_new = self._alm(A, c, R, lam, active, free)
        return du, lam_new

    def _penalty(self, A, c, R, active, free):
        Bt = c.Bt[free]
        L = penalty_tangent(c, active, free)
        Apen = (A - Bt @ L).tocsr()
        act = np.flatnonzero(active)
        Dsafe = np.where(active, c.D, 1.0)
        Ba = Bt[:, act].T.tocsr()
        rtol = self._tolerance(active)
        if self._stale(active):
            Khat = (self.Kff + Ba.T @ sp.diags(c.eps[act] / Dsafe[act]) @ Ba).tocsr()
            self._build(Khat, active, self._modes)
        return self._gmres(lambda x: Apen @ x, self._vcycle, -R[free], rtol)

    def _alm(self, A, c, R, lam, active, free):
        p = self.problem
        n = free.shape[0]
        sdof = np.where(c.sdofs >= 0, p.dof_to_free[c.sdofs], -1)
        act = np.flatnonzero(active)
        fr = sdof[act] >= 0
        d = c.normals[act] * fr
        slot = np.argmax(np.abs(d), axis=1)
        ok = np.abs(d[np.arange(act.size), slot]) > 1e-8
        act, slot = act[ok], slot[ok]
        sl = sdof[act, slot]
        Bt = c.Bt[free]
        Ba = Bt[:, act].T.tocsr()  # (na, n)
        bj = np.asarray(Ba[np.arange(act.size), sl]).ravel()
        Ga = c.G[:, free][act].tocsr()
        scale = row_scale(self.kdiag, c)[act]
        r = -(R + c.Bt @ lam)[free]
        # T = S = I + Delta, Delta[s_j, :] = -B_j / b_j
        inv_b = 1.0 / bj
        Delta = (sp.csr_matrix((inv_b, (sl, np.arange(act.size))), shape=(n, act.size))
                 @ Ba).tocsr() * -1.0  # fmt: skip
        T = (sp.identity(n, format="csr") + Delta).tocsr()
        is_slot = np.zeros(n, dtype=bool)
        is_slot[sl] = True

        def St(v):
            w = v - Ba.T @ (v[sl] * inv_b)
            return w

        def matvec(x):
            w = St(A @ x)
            w[sl] = scale * (Ga @ x)
            return w

        rhs = St(r)
        rhs[sl] = -scale * c.gap[act]
        rtol = self._tolerance(active)
        if self._stale(active):
            Khat = (T.T @ self.Kff @ T).tocsr()
            Khat = (Khat + sp.csr_matrix((np.ones(sl.size), (sl, sl)), shape=(n, n))).tocsr()
            modes = self._modes.copy()
            modes[sl] = 0.0
            self._build(Khat, active, modes)
        Ks = self.Kff[:, sl].tocsr()  # K c for c nonzero on the slots only

        def precond(b):
            cs = b[sl] / (scale * bj)
            ry = b - St(Ks @ cs)
            ry[sl] = 0.0
            y = self._vcycle(ry)
            y[sl] = 0.0
            out = T @ y
            out[sl] += cs
            return out

        du = self._gmres(matvec, precond, rhs, rtol)
        lam_new = np.zeros(c.D.shape[0])
        lam_new[act] = ((A @ du)[sl] - r[sl]) / bj
        return du, lam_new
