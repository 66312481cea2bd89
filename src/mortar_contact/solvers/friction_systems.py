"""Linear back ends of the frictional semi-smooth Newton step.

Each solves, for the rows :math:`C u + L\\lambda = r` of the current sets
(:mod:`mortar_contact.solvers.ncp`), the system

.. math::
    K u - B_n^T \\lambda_n - G_t^T \\lambda_t = f, \\qquad C u + L \\lambda = r

on its unknowns ``dofs`` (the other DOFs prescribed or eliminated), and gives back
``(u on dofs, lambda_n, lambda_t)``:

* :class:`InterfaceSystem`: the bulk factorised once with the interface last
  (:class:`~mortar_contact.solvers.interface.InterfaceSchur`), dense on the interface
  DOFs; with S regular the iterations solve for the multipliers alone,
  :math:`u_I = S^{-1}(\\hat f + A\\lambda)`.
* :class:`SaddleDirect`: the sparse saddle-point system on all free DOFs, factorised by
  SuperLU in every iteration (any interface size; the reference).
* :class:`SaddleKrylov`: the same system by GMRES, right-preconditioned by a multiplicative
  Schwarz step: an exact solve of the saddle system restricted to the contact zone (the
  DOFs the rows touch and ``ZONE_LAYERS`` layers of neighbours, with every multiplier),
  one V-cycle of the bulk AMG hierarchy on the displacements, and the zone solve again.
  The hierarchy is built once per system; only the zone factorisation follows the sets.
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from mortar_contact.errors import ConvergenceError

#: GMRES of the Krylov back end: relative residual of the saddle system at which it stops
#: (``exact`` solves), and that of the solves of sets that may still change
RTOL = 1e-10
RTOL_LOOSE = 1e-6
RESTART = 60
#: layers of neighbouring nodes added to the active nodes' DOFs in the zone solve
ZONE_LAYERS = 1
ORDERING = "MMD_AT_PLUS_A"
MAX_ITERATIONS = 600


class InterfaceSystem:
    """Dense interface system of the bulk factorised once (interface last)."""

    name = "interface"
    #: every solve is exact (a direct factorisation)
    iterative = False

    def __init__(self, schur, Bn: sp.csr_matrix, Gt: sp.csr_matrix, f: np.ndarray,
                 target: np.ndarray, Bf: sp.csr_matrix | None = None) -> None:  # fmt: skip
        """``Bn`` (n_c, n_dofs), ``Gt`` (n_c nt, n_dofs): the covered nodes' rows;
        ``schur`` started for the step (``schur.start(target, f)`` done here). ``Bf``:
        the normal multipliers' force rows where they are not ``Bn`` (a smoothed master:
        the gap on its surface, the forces through its facets)."""
        self.schur = schur
        schur.start(target, f)
        self.dofs = schur.dofs
        I = self.dofs
        self.Bn = Bn[:, I].toarray()
        self.Gt = Gt[:, I].toarray()
        self.n_c = Bn.shape[0]
        force = self.Bn if Bf is None else Bf[:, I].toarray()
        self.A12 = -np.vstack([force, self.Gt]).T  # S u_I + A12 lam = fhat
        self.S = schur.S
        self.fhat = schur._fhat
        self.scale = float(np.abs(np.diag(self.S)).mean()) if I.size else 1.0
        chol = schur.flexibility()
        self.chol = chol
        self.timings = {"linear_solve": 0.0}
        if chol is not None:
            from scipy.linalg import cho_solve

            t0 = time.perf_counter()
            self.SiA12 = cho_solve(chol, self.A12)
            self.Sif = cho_solve(chol, self.fhat)
            self.timings["linear_solve"] += time.perf_counter() - t0

    def operators(self):
        """(B_n, G_t) on the unknowns."""
        return self.Bn, self.Gt

    def solve(self, rows, exact: bool = True):
        C = rows.constraint_matrix(self.Bn, self.Gt)
        L = rows.L.toarray()
        n_I = self.dofs.shape[0]
        t0 = time.perf_counter()
        try:
            if self.chol is not None:
                lam = np.linalg.solve(L - C @ self.SiA12, rows.r - C @ self.Sif)
                u = self.Sif - self.SiA12 @ lam
            else:
                A = np.block([[self.S, self.A12], [C, L]])
                x = np.linalg.solve(A, np.concatenate([self.fhat, rows.r]))
                u, lam = x[:n_I], x[n_I:]
        except np.linalg.LinAlgError as exc:
            raise ConvergenceError(
                "singular frictional interface system: a body is held by neither Dirichlet "
                "conditions nor active contact", [],
            ) from exc  # fmt: skip
        self.timings["linear_solve"] += time.perf_counter() - t0
        return u, lam

    def complete(self, u: np.ndarray) -> np.ndarray:
        return self.schur.complete(u)


class SaddleDirect:
    """The sparse saddle-point system on the free DOFs, SuperLU in every iteration."""

    name = "direct"
    iterative = False

    def __init__(self, Kff: sp.csr_matrix, free: np.ndarray, Bn, Gt, fhat: np.ndarray,
                 kdiag: np.ndarray, Bf=None) -> None:  # fmt: skip
        """``Kff`` the bulk stiffness on the free DOFs ``free``, ``fhat`` the load with the
        prescribed values moved to the right (:math:`f - K_{fc} u_c`); ``Bf`` the force
        rows of the normal multipliers where they are not ``Bn``."""
        self.dofs = free
        self.Kff = Kff
        self.Bn = sp.csr_matrix(Bn[:, free])
        self.Gt = sp.csr_matrix(Gt[:, free])
        self.fhat = fhat
        self.n_c = Bn.shape[0]
        force = self.Bn if Bf is None else sp.csr_matrix(Bf[:, free])
        self.BT = sp.vstack([force, self.Gt]).T.tocsr()
        touched = np.unique(sp.vstack([self.Bn, force, self.Gt]).tocoo().col)
        self.touched = touched
        self.scale = float(kdiag[free][touched].mean()) if touched.size else 1.0
        self.timings = {"linear_solve": 0.0}

    def operators(self):
        return self.Bn, self.Gt

    def matrix(self, rows) -> sp.csr_matrix:
        C = rows.constraint_matrix(self.Bn, self.Gt)
        return sp.bmat([[self.Kff, -self.BT], [C, rows.L]], format="csr")

    def solve(self, rows, exact: bool = True):
        A = self.matrix(rows)
        b = np.concatenate([self.fhat, rows.r])
        t0 = time.perf_counter()
        x = solve_direct(A, b)
        self.timings["linear_solve"] += time.perf_counter() - t0
        n = self.dofs.shape[0]
        return x[:n], x[n:]

    def complete(self, u: np.ndarray) -> np.ndarray:
        return u


class _SaddleSchwarz:
    """Multiplicative Schwarz step for the saddle system: an exact solve on the coarse
    space P (the zone's displacements, the rigid-body modes of the bodies that only
    contact holds, every multiplier; Petrov–Galerkin :math:`P^T A P`), one V-cycle of the
    bulk on the displacements of the residual, the coarse solve again. After a coarse
    solve the residual has no part along the floating modes, so the V-cycle of the
    (shifted) bulk does not amplify them."""

    def __init__(self, A: sp.csr_matrix, zone: np.ndarray, n_u: int, vcycle,
                 floating: np.ndarray) -> None:  # fmt: skip
        self.A = A
        self.n_u = n_u
        n_l = A.shape[0] - n_u
        n_z, m = zone.shape[0], floating.shape[1]
        sel = sp.csr_matrix((np.ones(n_z), (zone, np.arange(n_z))), shape=(n_u, n_z))
        blocks = [[sel, sp.csr_matrix(floating) if m else None, None],
                  [None, None, sp.identity(n_l, format="csr")]]  # fmt: skip
        if not m:
            blocks = [[sel, None], [None, sp.identity(n_l, format="csr")]]
        self.P = sp.bmat(blocks, format="csr")
        self.PT = self.P.T.tocsr()
        try:
            self.lu = sla.splu(sp.csc_matrix(self.PT @ A @ self.P), permc_spec=ORDERING)
        except RuntimeError as exc:
            raise ConvergenceError(
                f"singular frictional contact-zone system ({exc}): a body is held by "
                "neither Dirichlet conditions nor active contact", [],
            ) from exc  # fmt: skip
        self.vcycle = vcycle

    def __call__(self, r: np.ndarray) -> np.ndarray:
        n_u = self.n_u
        y = self.P @ self.lu.solve(self.PT @ r)
        res = r - self.A @ y
        y[:n_u] += self.vcycle(res[:n_u])
        res = r - self.A @ y
        y += self.P @ self.lu.solve(self.PT @ res)
        return y


class SaddleKrylov(SaddleDirect):
    """The saddle system by GMRES with the zone/AMG Schwarz preconditioner."""

    name = "amg"
    #: solves of sets that may still change stop at RTOL_LOOSE (``exact=False``)
    iterative = True

    def __init__(self, amg, free, Bn, Gt, fhat, kdiag, Bf=None) -> None:
        """``amg``: the frictionless :class:`~mortar_contact.solvers.krylov.KrylovAMG` of
        the system (its bulk hierarchy is shared)."""
        super().__init__(amg.Kff, free, Bn, Gt, fhat, kdiag, Bf)
        self.layers = ZONE_LAYERS
        self.amg = amg
        self.iterations: list[int] = []
        self._x: np.ndarray | None = None

    def guess(self, u: np.ndarray, lam: np.ndarray) -> None:
        """Start GMRES from the displacements ``u`` (on ``dofs``) and multipliers ``lam``
        (those of the last converged step: the step's correction is small)."""
        self._x = np.concatenate([u, lam])

    def solve(self, rows, exact: bool = True):
        A = self.matrix(rows)
        b = np.concatenate([self.fhat, rows.r])
        t0 = time.perf_counter()
        x0 = self._x if self._x is not None else np.zeros(b.shape[0])
        Crow = rows.constraint_matrix(self.Bn, self.Gt)
        x, count = solve_gmres(A, b, Crow, self.amg, x0, RTOL if exact else RTOL_LOOSE,
                               self.layers)  # fmt: skip
        self.iterations.append(count)
        self.timings["linear_solve"] += time.perf_counter() - t0
        self._x = x
        n = self.dofs.shape[0]
        return x[:n], x[n:]


def solve_direct(A: sp.spmatrix, b: np.ndarray) -> np.ndarray:
    """The saddle system by SuperLU: the symmetric ordering MMD(A^T + A) with diagonal
    pivots where they are large enough (the system is near-symmetric; on the ironing
    saddles it is 1.7 times faster than COLAMD), or COLAMD with threshold pivoting when
    that solve is not accurate."""
    A = sp.csc_matrix(A)
    try:
        x = sla.splu(A, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.01,
                     options=dict(SymmetricMode=True)).solve(b)  # fmt: skip
        if np.linalg.norm(A @ x - b) <= 1e-10 * max(np.linalg.norm(b), 1e-300):
            return x
    except RuntimeError:
        pass
    try:
        return sla.splu(A, permc_spec="COLAMD").solve(b)
    except RuntimeError as exc:
        raise ConvergenceError(
            f"singular frictional system ({exc}): a body is held by neither Dirichlet "
            "conditions nor active contact", [],
        ) from exc  # fmt: skip


def contact_zone(Crow: sp.spmatrix, pattern: sp.csr_matrix, layers: int) -> np.ndarray:
    """The free DOFs that the nonzero constraint rows ``Crow`` touch (the active nodes'),
    with ``layers`` layers of neighbours in the bulk's node graph ``pattern``."""
    mask = np.zeros(pattern.shape[0], dtype=bool)
    mask[sp.coo_matrix(Crow).col] = True
    for _ in range(layers):
        mask |= (pattern @ mask.astype(np.int8)) > 0
    return np.flatnonzero(mask)


def solve_gmres(A: sp.csr_matrix, b: np.ndarray, Crow: sp.spmatrix, amg, x0: np.ndarray,
                rtol: float, layers: int = ZONE_LAYERS) -> tuple[np.ndarray, int]:  # fmt: skip
    """The saddle system ``A x = b`` (displacements on the bulk's free DOFs first) by GMRES
    from ``x0``, right-preconditioned by :class:`_SaddleSchwarz` on the zone of the
    constraint rows ``Crow`` and the bulk hierarchy of ``amg`` (a
    :class:`~mortar_contact.solvers.krylov.KrylovAMG`); returns ``(x, iterations)``."""
    amg._hierarchy()
    K = amg.Kff
    if amg._pattern is None:  # the node graph of the bulk, shared with the frictionless
        amg._pattern = sp.csr_matrix(
            (np.ones(K.nnz, dtype=np.int8), K.indices, K.indptr), shape=K.shape
        )
    A = sp.csr_matrix(A)
    r0 = b - A @ x0
    scale = max(float(np.linalg.norm(b)), 1e-300)
    size0 = float(np.linalg.norm(r0))
    count = [0]
    x = x0
    if size0 > rtol * scale:
        zone = contact_zone(Crow, amg._pattern, layers)
        M = _SaddleSchwarz(A, zone, K.shape[0], amg._vcycle, amg._floating)
        n = b.shape[0]
        op = sla.LinearOperator((n, n), matvec=lambda z: A @ M(z), dtype=float)

        def cb(_):
            count[0] += 1

        z, _ = sla.gmres(op, r0, rtol=rtol * scale / size0, atol=0.0, restart=RESTART,
                         maxiter=MAX_ITERATIONS // RESTART, callback=cb,
                         callback_type="pr_norm")  # fmt: skip
        x = x0 + M(z)
    rel = float(np.linalg.norm(b - A @ x)) / scale
    if not np.isfinite(rel) or rel > 1e3 * rtol:
        raise ConvergenceError(
            f"GMRES of the frictional system did not converge (relative residual "
            f"{rel:.1e} after {count[0]} iterations); try linear_solver='interface'", [],
        )  # fmt: skip
    return x, count[0]
