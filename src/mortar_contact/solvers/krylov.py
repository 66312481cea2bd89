"""Iterative back end for large (3D) problems: GMRES preconditioned by the bulk AMG
hierarchy and an exact solve on the contact zone.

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
is an approximate solver of the same system with :math:`G \\to B` and :math:`A \\to K`,
written as a multi-point constraint :math:`\\Delta u = T y + c`, :math:`T = S` (the slot
DOF follows its master nodes), whose reduced operator :math:`\\hat K = T^T K T + I_s` is
symmetric positive definite. :math:`\\hat K` equals the bulk stiffness K away from the
contact zone, so :math:`\\hat K^{-1}` is approximated by a symmetric multiplicative Schwarz
step: an exact (sparse LU) solve on the contact zone :math:`Z` (the active slave nodes, their
master nodes and ``ZONE_LAYERS`` layers of neighbours), one V-cycle of the smoothed
aggregation hierarchy of K (pyamg, rigid-body modes as near-null space, sparse direct coarse
solve), and the zone solve again. For quadratic solids (P2, Q2, serendipity) the hierarchy
starts with a p-multigrid level: Gauss-Seidel on K, then the Galerkin operator
:math:`P^T K P` of the vertex DOFs (:func:`linear_prolongation`, the linear fields of the
vertices) as the fine level of the aggregation, which halves the GMRES iterations of
aggregation on the quadratic matrix itself. The hierarchy is built once per system and reused by all
Newton iterations and load steps; only the small zone factorisation follows the active set.
Penalty uses the same scheme with :math:`\\hat K = K + B_A^T\\,\\mathrm{diag}(\\varepsilon/D)\\,
B_A`.
"""

from __future__ import annotations

import logging
from dataclasses import replace

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla

from mortar_contact.errors import ContactInputError, ConvergenceError
from mortar_contact.rigid_modes import null_space
from mortar_contact.solvers.linear import (
    DirectCondensed,
    TangentBulk,
    multiplier_route,
    penalty_tangent,
    row_scale,
    rows_on_unknowns,
    soft_split,
)

log = logging.getLogger(__name__)

#: Tightest relative residual of the condensed system at which GMRES stops (solves of the
#: current-kinematics iteration use the looser 0.1 tol_residual / residual when enough).
RTOL = 1e-10
#: Tolerance of solves whose active set differs from the previous solve's (the step is
#: not the last one of the semi-smooth iteration, so its accuracy is not the final one).
RTOL_ACTIVE_SET_CHANGE = 1e-4
#: Tolerance of the solves of the geometrically linear predictor, and the Newton residual
#: at which the predictor hands over to the current kinematics.
RTOL_PREDICTOR = 1e-6
#: Tolerance of the predictor's solves whose active set just changed: they only move the
#: state towards the next active-set test.
RTOL_PREDICTOR_CHANGE = 1e-2
MAX_ITERATIONS = 1000
RESTART = 100
#: A solve that reaches MAX_ITERATIONS counts as converged only within this factor of its
#: tolerance.
STALL_FACTOR = 10.0
#: Seed of pyamg's spectral-radius estimates (the global NumPy state is restored after).
HIERARCHY_SEED = 0
#: Layers of neighbouring nodes added to the contact zone of the exact local solve.
ZONE_LAYERS = 2
#: Coarsest level of the AMG hierarchy: at most this many DOFs (solved by sparse LU).
#: pyamg's ``max_coarse`` counts aggregates, each with one DOF per rigid-body mode.
MAX_COARSE_DOFS = 2000
#: quadratic solids take a first coarse level of their vertex DOFs
P_ON = True


def rigid_body_modes(system) -> np.ndarray:
    """(n_dofs, 3 or 6) translations and rotations about the origin of every DOF."""
    X = system.dof_coordinates()
    dim = X.shape[1]
    comp = np.zeros(system.n_dofs, dtype=np.int64)
    for c in range(dim):
        comp[system.node_dofs[:, c]] = c
    if system.n_dofs != system.node_dofs.size:
        # DOFs off the vertices (P2): component from the vector-element ordering
        for k, s in enumerate(system.solids):
            d = s.dofs.element_dofs + system.dof_offset[k]
            for c in range(dim):
                comp[d[c::dim]] = c
    modes = [(comp == c).astype(float) for c in range(dim)]
    pairs = [(0, 1)] if dim == 2 else [(0, 1), (1, 2), (2, 0)]
    for a, b in pairs:  # rotation in the (a, b) plane: u_a = -x_b, u_b = x_a
        r = np.zeros(system.n_dofs)
        r[comp == a] = -X[comp == a, b]
        r[comp == b] = X[comp == b, a]
        modes.append(r)
    return np.stack(modes, axis=1)


def floating_modes(system, modes: np.ndarray) -> np.ndarray:
    """(n_free, k) rigid-body modes of the solids that their Dirichlet conditions do not
    hold (a body held only by contact), each supported on its own solid; ``modes`` are the
    (n_dofs, 3 or 6) :func:`rigid_body_modes`."""
    fixed = np.zeros(system.n_dofs, dtype=bool)
    fixed[system.fixed] = True
    out = []
    for k in range(len(system.solids)):
        lo, hi = system.dof_offset[k], system.dof_offset[k + 1]
        m = modes[lo:hi]
        scale = np.abs(m).max(axis=0)
        m = m / np.where(scale > 0, scale, 1.0)
        for v in null_space(m[fixed[lo:hi]], atol=1e-8 * max(np.sqrt(hi - lo), 1.0)).T:
            z = np.zeros(system.n_dofs)
            z[lo:hi] = m @ v
            out.append(z[system.free])
    return np.stack(out, axis=1) if out else np.zeros((system.free.shape[0], 0))


def linear_prolongation(system) -> sp.csr_matrix | None:
    """(n_dofs, n_dofs) interpolation of the linear (P1 / Q1) fields of the mesh vertices
    into the DOFs of quadratic solids (P2, Q2, serendipity): on every element the linear
    element's shape functions at the reference DOF locations of the quadratic one, so a
    vertex DOF maps to itself and an edge (facet, cell) DOF to the linear field at its
    node; the identity on the DOFs of linear solids. Its nonzero columns are the vertex
    DOFs. None when every solid is linear."""
    import skfem

    linear_of = [(skfem.MeshTet1, skfem.ElementTetP1), (skfem.MeshHex1, skfem.ElementHex1),
                 (skfem.MeshTri1, skfem.ElementTriP1),
                 (skfem.MeshQuad1, skfem.ElementQuad1)]  # fmt: skip
    rows, cols, vals = [], [], []
    quadratic = False
    for k, s in enumerate(system.solids):
        off = system.dof_offset[k]
        elem = s.element.elem
        if s.n_dofs == s.node_dofs.size:
            d = np.arange(s.n_dofs) + off
            rows.append(d), cols.append(d), vals.append(np.ones(s.n_dofs))
            continue
        quadratic = True
        lin = next(e() for m, e in linear_of if isinstance(s.mesh, m))
        k1 = lin.doflocs.shape[0]
        X = np.asarray(elem.doflocs, dtype=float).T
        phi = np.stack([lin.lbasis(X, b)[0] for b in range(k1)], axis=1)  # (k2, k1)
        ed = s.dofs.element_dofs + off
        dim = s.dim
        for a, b in zip(*np.nonzero(np.abs(phi) > 1e-14), strict=True):
            for i in range(dim):
                rows.append(ed[dim * a + i]), cols.append(ed[dim * b + i])
                vals.append(np.full(ed.shape[1], phi[a, b]))
    if not quadratic:
        return None
    r, c, v = (np.concatenate(a) for a in (rows, cols, vals))
    # every element gives the same entry: keep one of each (row, column)
    _, first = np.unique(r * system.n_dofs + c, return_index=True)
    return sp.csr_matrix((v[first], (r[first], c[first])), shape=(system.n_dofs,) * 2)


def v_cycle(ml, b: np.ndarray, level: int = 0) -> np.ndarray:
    r"""One V-cycle of a pyamg hierarchy ``ml`` from a zero initial guess: pre-smoothing,
    coarse-grid correction :math:`x \mathrel{+}= P\,\mathrm{cycle}(R(b - Ax))`,
    post-smoothing; the coarsest level is solved directly. This is the cycle of
    ``ml.solve(b, maxiter=1, cycle="V")`` without its two residual norms on the finest
    level (two products with the full matrix per application)."""
    lv = ml.levels[level]
    b = np.asarray(b, dtype=lv.A.dtype)
    if level == len(ml.levels) - 1:
        return np.asarray(ml.coarse_solver(lv.A, b)).ravel()
    x = np.zeros_like(b)
    lv.presmoother(lv.A, x, b)
    x += lv.P @ v_cycle(ml, lv.R @ (b - lv.A @ x), level + 1)
    lv.postsmoother(lv.A, x, b)
    return x


class _ZoneSchwarz:
    """Symmetric multiplicative Schwarz approximation of :math:`\\hat K^{-1}`: exact solve
    on the zone, V-cycle of the bulk hierarchy (with a Galerkin correction in the
    rigid-body modes of bodies held only by contact), exact solve on the zone."""

    def __init__(self, Khat, columns: sp.spmatrix, zone: np.ndarray, vcycle,
                 identity: np.ndarray, floating: np.ndarray):  # fmt: skip
        """``Khat(v)`` applies the (symmetric) reduced operator to a vector or the columns
        of an array; ``columns`` is its sparse column block on the ``zone`` DOFs."""
        self.Khat = Khat
        self.zone = zone
        self.cols = sp.csr_matrix(columns)
        self.rows = self.cols.T.tocsr()  # the zone rows (Khat is symmetric)
        # the zone block of the symmetric positive definite Khat: diagonal pivots and a
        # symmetric ordering (half the time of SuperLU's threshold pivoting)
        self.lu = sla.splu(sp.csc_matrix(self.cols[zone]), permc_spec="MMD_AT_PLUS_A",
                           diag_pivot_thresh=0.0, options=dict(SymmetricMode=True))  # fmt: skip
        self.vcycle = vcycle
        self.identity = identity  # DOFs where Khat is the identity (eliminated slots)
        self.Z = floating.copy()
        self.Z[identity] = 0.0
        self.KZ = Khat(self.Z)
        self.E = self.Z.T @ self.KZ

    def _coarse(self, y: np.ndarray, r: np.ndarray) -> np.ndarray:
        """Galerkin correction in the floating modes; returns the updated residual."""
        if not self.Z.shape[1]:
            return r
        a = np.linalg.solve(self.E, self.Z.T @ r)
        y += self.Z @ a
        return r - self.KZ @ a

    def __call__(self, r: np.ndarray) -> np.ndarray:
        y = np.zeros_like(r)
        yz = self.lu.solve(r[self.zone])
        y[self.zone] = yz
        r = self._coarse(y, r - self.cols @ yz)
        z = self.vcycle(r)
        z[self.identity] = r[self.identity]
        y += z
        if self.Z.shape[1]:
            rz = self._coarse(y, r - self.Khat(z))[self.zone]
        else:  # the last zone solve needs the residual on the zone only
            rz = r[self.zone] - self.rows @ z
        y[self.zone] += self.lu.solve(rz)
        return y


def _combined_rows(A, c, R, free):
    """``(A, c, R)`` with the equilibrium rows combined by a transformed slave basis's
    ``slave_rows`` P (so that the slave block of P B^T is diagonal and each multiplier has
    its slot), A applied as an operator; unchanged without one."""
    if c.slave_rows is None:
        return A, c, R
    P = c.slave_rows
    Pf = rows_on_unknowns(P, free)
    A0 = A
    A = sla.LinearOperator(A0.shape, matvec=lambda x: Pf @ (A0 @ x), dtype=float)
    return A, replace(c, Bt=(P @ c.Bt).tocsr(), slave_rows=None), P @ R


class KrylovAMG(DirectCondensed):
    """GMRES on the condensed system with the bulk AMG hierarchy and a contact-zone solve."""

    name = "amg"
    predictor_tolerance = 10 * RTOL_PREDICTOR

    def __init__(self, system) -> None:
        super().__init__(system)
        if system.formulation.basis == "standard":
            raise ContactInputError(
                "NewtonSettings field 'linear_solver' = 'amg': needs dual multipliers "
                "(basis='dual'); standard multipliers are solved by 'direct' or 'interface'"
            )
        self._route = multiplier_route(system.formulation)
        modes = rigid_body_modes(system)
        self._modes = modes[system.free]
        self._floating = floating_modes(system, modes)
        self._ml = None
        self._zone = None
        self._zone_key: bytes | None = None
        self._pattern: sp.csr_matrix | None = None
        self._slot_columns: tuple[bytes, sp.csr_matrix] | None = None
        self._last_active: np.ndarray | None = None
        #: set by the Newton driver while it iterates on the geometrically linear predictor
        self.predicting = False
        #: (relative Newton residual, its tolerance) of the iterate being corrected
        self.newton_residual: tuple[float, float] | None = None
        #: GMRES iterations of every solve, hierarchy builds and contact-zone sizes (DOFs)
        self.iterations: list[int] = []
        self.builds = 0
        self.zone_sizes: list[int] = []

    # --- preconditioner --------------------------------------------------------------
    def _vcycle(self, b: np.ndarray) -> np.ndarray:
        return v_cycle(self._hierarchy(), b)

    def _hierarchy(self):
        """The smoothed aggregation hierarchy of the bulk stiffness (built once)."""
        if self._ml is None:
            import pyamg

            K = self.Kff
            if self._floating.shape[1]:
                # a body held only by contact: its bulk block is singular; a small shift on
                # its DOFs keeps the hierarchy regular (the rigid modes are corrected exactly)
                on = np.abs(self._floating).max(axis=1) > 0
                K = (K + sp.diags(1e-6 * on * self.kdiag[self.system.free])).tocsr()
            # the rigid-body modes are the exact near-null space of elasticity: they need
            # no improvement by relaxation (pyamg's default costs ~10-25 % of the setup)
            # pyamg estimates spectral radii from random start vectors: a fixed seed makes
            # the hierarchy, and so every GMRES iterate, the same from run to run
            state = np.random.get_state()
            np.random.seed(HIERARCHY_SEED)
            # quadratic solids: a first coarse level of the vertex DOFs (p-multigrid,
            # Galerkin P^T K P with the linear interpolation P), aggregation below it
            P, modes_c = self._prolongation()
            A, B = (K, self._modes) if P is None else ((P.T @ K @ P).tocsr(), modes_c)
            smoothing = dict(presmoother=("gauss_seidel", {"sweep": "forward"}),
                             postsmoother=("gauss_seidel", {"sweep": "backward"}))  # fmt: skip
            try:
                ml = pyamg.smoothed_aggregation_solver(
                    A, B=B, coarse_solver="splu",
                    max_coarse=max(MAX_COARSE_DOFS // max(B.shape[1], 1), 1),
                    strength=("symmetric", {"theta": 0.0}), improve_candidates=None,
                    **smoothing,
                )  # fmt: skip
            finally:
                np.random.set_state(state)
            if P is not None:
                from pyamg.multilevel import MultilevelSolver
                from pyamg.relaxation.smoothing import change_smoothers

                fine = MultilevelSolver.Level()
                fine.A, fine.P, fine.R = K, P, P.T.tocsr()
                ml = MultilevelSolver([fine, *ml.levels], coarse_solver="splu")
                change_smoothers(ml, smoothing["presmoother"], smoothing["postsmoother"])
            self._ml = ml
            self.builds += 1
        return self._ml

    def _prolongation(self) -> tuple[sp.csr_matrix | None, np.ndarray | None]:
        """The linear interpolation (:func:`linear_prolongation`) from the free vertex
        DOFs into the free DOFs, and the rigid-body modes on those vertex DOFs; (None,
        None) for linear solids."""
        P = linear_prolongation(self.system)
        if P is None or not P_ON:
            return None, None
        free = self.system.free
        P = P[free][:, free]
        keep = np.flatnonzero(np.diff(P.tocsc().indptr) > 0)  # the free vertex DOFs
        return P[:, keep].tocsr(), np.ascontiguousarray(self._modes[keep])

    def _zone_solver(self, Khat_fn, coupled: np.ndarray, key: bytes, identity: np.ndarray):
        """Schwarz preconditioner for the zone around the DOFs ``coupled`` (rebuilt when
        ``key`` changes). ``Khat_fn(zone)`` returns the reduced operator as a function
        and its column block on the zone DOFs."""
        if self._zone is None or key != self._zone_key:
            self._hierarchy()
            if self._pattern is None:
                K = self.Kff
                self._pattern = sp.csr_matrix(
                    (np.ones(K.nnz, dtype=np.int8), K.indices, K.indptr), shape=K.shape
                )
            mask = np.zeros(self.Kff.shape[0], dtype=bool)
            mask[coupled] = True
            for _ in range(ZONE_LAYERS):
                mask |= (self._pattern @ mask.astype(np.int8)) > 0
            zone = np.flatnonzero(mask)
            apply, columns = Khat_fn(zone)
            self._zone = _ZoneSchwarz(apply, columns, zone, self._vcycle, identity,
                                      self._floating)  # fmt: skip
            self._zone_key = key
            self.zone_sizes.append(int(zone.size))
        return self._zone

    def _tolerance(self, active: np.ndarray) -> float:
        loose = self._last_active is not None and (
            self._last_active.shape != active.shape or np.any(self._last_active != active)
        )
        self._last_active = active.copy()
        if loose:
            return RTOL_PREDICTOR_CHANGE if self.predicting else RTOL_ACTIVE_SET_CHANGE
        if self.predicting:
            return RTOL_PREDICTOR
        if self.newton_residual is not None:
            # inexact Newton: the new residual is about rtol times the old one (plus the
            # quadratic term), so 0.1 tol / res suffices to meet the tolerance next
            res, tol = self.newton_residual
            if np.isfinite(res) and res > 0:
                return float(np.clip(0.1 * tol / res, RTOL, RTOL_ACTIVE_SET_CHANGE))
        return RTOL

    def _gmres(self, matvec, precond, rhs: np.ndarray, rtol: float) -> np.ndarray:
        """Right-preconditioned restarted GMRES: solve (K P^-1) z = rhs, return P^-1 z."""
        n = rhs.shape[0]
        op = sla.LinearOperator((n, n), matvec=lambda z: matvec(precond(z)), dtype=float)
        count = [0]

        def cb(_):
            count[0] += 1

        scale = max(np.linalg.norm(rhs), 1e-300)
        z, info = sla.gmres(op, rhs, rtol=rtol, atol=0.0, restart=RESTART,
                            maxiter=MAX_ITERATIONS // RESTART, callback=cb,
                            callback_type="pr_norm")  # fmt: skip
        x = precond(z)
        rel = np.linalg.norm(matvec(x) - rhs) / scale
        self.iterations.append(count[0])
        # a solve that runs out of iterations short of its tolerance fails: continuing with
        # it would repeat such solves in every penalty pass and Newton iteration
        stalled = info != 0 and rel > STALL_FACTOR * rtol
        if not np.isfinite(rel) or rel > 1e3 * rtol or stalled:
            raise ConvergenceError(
                f"GMRES did not converge (relative residual {rel:.1e} after {count[0]} "
                "iterations); a body may be held only by contact, or try "
                "linear_solver='direct'",
                [],
            )
        return x

    def solve_bulk(self, rhs: np.ndarray) -> np.ndarray:
        r""":math:`K_{ff}\,x = b` of a system without contact (an elastic step, e.g. tied
        bodies), by GMRES with the bulk hierarchy as preconditioner, to a relative
        residual of ``RTOL``."""
        return self._gmres(lambda x: self.Kff @ x, self._vcycle, rhs, RTOL)

    # --- Newton correction -----------------------------------------------------------
    def solve(
        self, c, R: np.ndarray, lam: np.ndarray, active: np.ndarray, exact: bool
    ) -> tuple[np.ndarray, np.ndarray]:
        p = self.system
        free = p.free
        # A = K - C: the geometric stiffness C lives on the contact zone, so A is applied
        # as K x - C x rather than formed (the predictor has no C: A is K itself)
        Kff = self.Kff
        if c.C.nnz == 0:
            A = Kff
        else:
            Cff = c.C[free][:, free].tocsr()
            A = sla.LinearOperator(Kff.shape, matvec=lambda x: Kff @ x - Cff @ x,
                                   dtype=float)  # fmt: skip
        du = np.zeros(p.n_dofs)
        if not exact:
            du[free] = self._penalty(A, c, R, active, free)
            return du, lam
        du[free], lam_new = self._alm(A, c, R, lam, active, free)
        return du, lam_new

    def _penalty(self, A, c, R, active, free):
        Bt = c.Bt[free]
        L = penalty_tangent(c, active, free)
        act = np.flatnonzero(active)
        Dsafe = np.where(active, c.D, 1.0)
        Ba = Bt[:, act].T.tocsr()
        rtol = self._tolerance(active)
        Kff = self.Kff

        def khat(zone):
            # K + Ba^T diag(eps / D) Ba; Ba's columns lie in the zone
            w = c.eps[act] / Dsafe[act]
            Bz = Ba[:, zone]

            def apply(v):
                return Kff @ v + Ba.T @ (w.reshape((-1,) + (1,) * (v.ndim - 1)) * (Ba @ v))

            return apply, (Kff[:, zone] + Ba.T @ sp.diags(w) @ Bz).tocsr()

        coupled = np.unique(Ba.indices)
        zone = self._zone_solver(khat, coupled, b"p" + coupled.tobytes(), np.zeros(0, int))
        return self._gmres(lambda x: A @ x - Bt @ (L @ x), zone, -R[free], rtol)

    def _alm(self, A, c, R, lam, active, free):
        active, soft, L, lam_exact = soft_split(c, lam, active, free)
        if soft is None:
            return self._alm_exact(A, c, R, lam, active, free)
        # sliver nodes under the coverage penalty: their force in the operator
        Bt = c.Bt[free]
        A0 = A
        A = sla.LinearOperator(A0.shape, matvec=lambda x: A0 @ x - Bt @ (L @ x), dtype=float)
        du, lam_new = self._alm_exact(A, c, R, lam_exact, active, free)
        return du, np.where(soft, lam + L @ du, lam_new)

    def _alm_exact(self, A, c, R, lam, active, free):
        if self._route == "eliminate":
            out = self._eliminated(A, c, R, lam, active, free)
            if out is not None:
                return out
        p = self.system
        n = free.shape[0]
        A, c, R = _combined_rows(A, c, R, free)
        sdof = np.where(c.sdofs >= 0, p.dof_to_free[c.sdofs], -1)
        act = np.flatnonzero(active)
        fr = sdof[act] >= 0
        d = c.normals[act] * fr
        slot = np.argmax(np.abs(d), axis=1)
        ok = np.abs(d[np.arange(act.size), slot]) > 1e-8
        act, slot = act[ok], slot[ok]
        if act.size == 0:
            # no constraint (the bodies separated): the bulk and geometric stiffness alone
            self._hierarchy()
            r = -(R + c.Bt @ lam)[free]
            du = self._gmres(lambda x: A @ x, self._vcycle, r, self._tolerance(active))
            return du, np.zeros(c.D.shape[0])
        sl = sdof[act, slot]
        Ba = c.Bt[free][:, act].T.tocsr()  # (na, n)
        bj = np.asarray(Ba[np.arange(act.size), sl]).ravel()
        Ga = c.G[:, free][act].tocsr()
        scale = row_scale(self.kdiag, c)[act]
        r = -(R + c.Bt @ lam)[free]
        inv_b = 1.0 / bj
        # T = S = I + Delta, Delta[s_j, :] = -B_j / b_j (the slot follows its masters)
        Delta = -(sp.csr_matrix((inv_b, (sl, np.arange(act.size))), shape=(n, act.size)) @ Ba)
        T = (sp.identity(n, format="csr") + Delta).tocsr()

        def St(v):
            return v - Ba.T @ (v[sl] * inv_b)

        def matvec(x):
            w = St(A @ x)
            w[sl] = scale * (Ga @ x)
            return w

        rhs = St(r)
        rhs[sl] = -scale * c.gap[act]
        rtol = self._tolerance(active)

        Kff = self.Kff

        def khat(zone):
            # T^T K T + I_s; T differs from I only in the slot rows, whose columns (the
            # DOFs of the active pairs) lie in the zone: T[:, zone] = T[zone][:, zone]
            Tt = T.T.tocsr()

            def apply(v):
                out = Tt @ (Kff @ (T @ v))
                out[sl] += v[sl]
                return out

            Tz = T[zone][:, zone]
            cols = (Tt @ (Kff[:, zone] @ Tz)).tocsr()
            local = np.searchsorted(zone, sl)
            eye = sp.csr_matrix((np.ones(sl.size), (sl, local)), shape=(n, zone.size))
            return apply, (cols + eye).tocsr()

        key = sl.tobytes()
        zone = self._zone_solver(khat, np.unique(Ba.indices), key, sl)
        if self._slot_columns is None or self._slot_columns[0] != key:
            # K c for c nonzero on the slots only
            self._slot_columns = (key, self.Kff[:, sl].tocsr())
        Ks = self._slot_columns[1]

        def precond(b):
            cs = b[sl] / (scale * bj)
            ry = b - St(Ks @ cs)
            ry[sl] = 0.0
            y = zone(ry)
            y[sl] = 0.0
            out = T @ y
            out[sl] += cs
            return out

        du = self._gmres(matvec, precond, rhs, rtol)
        lam_new = np.zeros(c.D.shape[0])
        lam_new[act] = ((A @ du)[sl] - r[sl]) / bj
        return du, lam_new

    def _eliminated(self, A, c, R, lam, active, free):
        """MPC (:mod:`~mortar_contact.solvers.elimination`): GMRES on
        :math:`S A T v = S(r - A t_0)` in the space of the kept DOFs (the slots carry
        identity rows), preconditioned by the contact-zone solve of :math:`S K T`. None
        (the condensed route solves the same system) when a slot is also a DOF of another
        active node's relation, or no node is active."""
        from mortar_contact.solvers.elimination import slots

        p = self.system
        n = free.shape[0]
        A, c, R = _combined_rows(A, c, R, free)
        sdof = np.where(c.sdofs >= 0, p.dof_to_free[c.sdofs], -1)
        act, sl = slots(c.normals, sdof, active)
        if act.size == 0:
            return None
        Ba = c.Bt[free][:, act].T.tocsr()
        Ga = c.G[:, free][act].tocsr()
        idx = np.arange(act.size)
        bj = np.asarray(Ba[idx, sl]).ravel()
        gj = np.asarray(Ga[idx, sl]).ravel()
        if Ba[:, sl].nnz > act.size or Ga[:, sl].nnz > act.size:
            return None
        put = sp.csr_matrix((np.ones(act.size), (sl, idx)), shape=(n, act.size))
        TG = (sp.identity(n, format="csr") - put @ sp.diags(1.0 / gj) @ Ga).tocsr()
        TBt = (sp.identity(n, format="csr") - put @ sp.diags(1.0 / bj) @ Ba).T.tocsr()
        t0 = np.zeros(n)
        t0[sl] = -c.gap[act] / gj
        r = -(R + c.Bt @ lam)[free]

        def matvec(x):
            w = TBt @ (A @ (TG @ x))
            w[sl] = x[sl]
            return w

        rhs = TBt @ (r - A @ t0)
        rhs[sl] = 0.0
        Kff = self.Kff

        def khat(zone):
            # S K T + I_s; T and S differ from I only in the slot rows (columns: the DOFs
            # of the active relations, inside the zone)
            def apply(v):
                out = TBt @ (Kff @ (TG @ v))
                out[sl] += v[sl]
                return out

            cols = (TBt @ (Kff[:, zone] @ TG[zone][:, zone])).tocsr()
            local = np.searchsorted(zone, sl)
            eye = sp.csr_matrix((np.ones(sl.size), (sl, local)), shape=(n, zone.size))
            return apply, (cols + eye).tocsr()

        coupled = np.unique(np.concatenate([Ba.indices, Ga.indices]))
        zone = self._zone_solver(khat, coupled, b"e" + sl.tobytes(), sl)

        def precond(b):
            y = b.copy()
            y[sl] = 0.0
            y = zone(y)
            y[sl] = b[sl]
            return y

        x = self._gmres(matvec, precond, rhs, self._tolerance(active))
        du = TG @ x + t0
        lam_new = np.zeros(c.D.shape[0])
        lam_new[act] = ((A @ du)[sl] - r[sl]) / bj
        return du, lam_new


class KrylovTangent(TangentBulk, KrylovAMG):
    """Finite strain, AMG: GMRES on the condensed system of :math:`K_T(u) - C`,
    preconditioned by the hierarchy of the first tangent and a contact-zone solve rebuilt
    with every tangent."""

    name = "amg"

    def bulk_changed(self) -> None:
        self._zone = None
        self._zone_key = None
        self._slot_columns = None
