"""Newton iterations on the contact interface with the bulk eliminated once (substructuring).

In small strain the bulk stiffness K never changes and contact couples only the DOFs of
the contact surfaces (set I; the rest is B). Eliminating B exactly gives the Schur
complement (the stiffness of the bodies seen from their contact surfaces)

.. math:: S = K_{II} - K_{IB} K_{BB}^{-1} K_{BI},\\qquad
          \\hat f_I = f_I - K_{IB} K_{BB}^{-1} f_B,

and the interface residual :math:`R_I = S u_I - \\hat f_I - (B^T\\lambda)_I` of the state
whose interior :math:`u_B = K_{BB}^{-1}(f_B - K_{BI} u_I)` is in equilibrium. The Newton
iterations then solve small dense systems in :math:`u_I` only; one sparse solve at the end
of the step recovers :math:`u_B`. The iterates are those of the full semi-smooth Newton
method (the eliminated equations are linear and solved exactly).

S comes out of one sparse LU factorisation of
:math:`\\tilde K = K + P_I^T \\Delta P_I` ordered with I last
(:func:`mortar_contact.solvers.ordering.nested_dissection`): the trailing blocks of the
factors give :math:`\\tilde S = L_{II} U_{II} = S + \\Delta`. The shift Δ (the
diagonal of :math:`K_{II}`, each DOF's own stiffness scale) keeps :math:`\\tilde K`
regular for bodies that only contact holds, and is subtracted again. Recovery uses
:math:`\\tilde K u = f + P_I^T(\\tilde S u_I - \\hat f_I)`.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp
from scipy.sparse.linalg import splu

from mortar_contact.solvers.linear import (
    contact_correction,
    multiplier_route,
    row_scale,
    singular_error,
)
from mortar_contact.solvers.ordering import nested_dissection

#: Largest interface (free DOFs) for which the dense interface system is used by "auto".
#: Near it the dense work is a few seconds per iteration, against tens of seconds for one
#: sparse factorisation of the ~1e6 DOFs that the separator rule below then requires
#: (built-in Hertz mesh h_c = 0.0078, 1.2e6 DOFs, n_I = 3227: 5 iterations in 66 s and
#: 10.4 GB against 331 s and 6 GB for direct).
MAX_AUTO_INTERFACE = 4000
#: "auto" also needs n_I <= AUTO_SEPARATOR_FACTOR * sqrt(n_free): the dense interface work
#: (~n_I^3 per iteration) then stays within a small multiple of one sparse factorisation
#: of the bulk (~n^1.5 for 2D meshes), which the direct solver pays per iteration.
AUTO_SEPARATOR_FACTOR = 4.0


class ReorderedError(RuntimeError):
    """SuperLU pivoted away from the prescribed order (the interface block is not last)."""


def interface_dofs(system) -> np.ndarray:
    """Free global DOFs of all slave and master surface nodes (sorted)."""
    nodes = [system.surface_nodes(s) for p in system.pairs for s in (p.slave, p.master)]
    if not nodes:
        return np.zeros(0, dtype=np.int64)
    dofs = system.node_dofs[np.unique(np.concatenate(nodes))].ravel()
    return np.sort(dofs[system.dof_to_free[dofs] >= 0])


def dof_groups(system) -> tuple[np.ndarray, int]:
    """Group the DOFs of one mesh entity of one solid (the vector components of a node, of
    a facet's or an element's interior DOF). Returns ``group`` (n_dofs,) and ``n_groups``."""
    group = -np.ones(system.n_dofs, dtype=np.int64)
    n = 0
    for k, s in enumerate(system.solids):
        b = s.dofs
        for dofs in (b.nodal_dofs, b.facet_dofs, b.edge_dofs, b.interior_dofs):
            if dofs.size:
                group[dofs + system.dof_offset[k]] = n + np.arange(dofs.shape[1])[None, :]
                n += dofs.shape[1]
    lone = group < 0  # any DOF outside those tables is a group of its own
    group[lone] = n + np.arange(int(lone.sum()))
    return group, n + int(lone.sum())


def free_dof_order(system, last: np.ndarray) -> np.ndarray:
    """Elimination order of the free DOFs (indices into ``system.free``): nested
    dissection of the node graph of all solids, the DOFs flagged in ``last`` at the end."""
    coords = system.dof_coordinates()
    group, n_groups = dof_groups(system)
    gxy = np.zeros((n_groups, coords.shape[1]))
    gxy[group] = coords
    glast = np.zeros(n_groups, dtype=bool)
    glast[group[last]] = True
    ei, ej = [], []
    for k, s in enumerate(system.solids):
        g = np.sort(group[s.dofs.element_dofs + system.dof_offset[k]], axis=0)
        dim = s.mesh.dim()
        if np.array_equal(g[::dim], g[dim - 1 :: dim]):
            g = g[::dim]  # one row per node of the element
        a, b = np.meshgrid(np.arange(g.shape[0]), np.arange(g.shape[0]), indexing="ij")
        off = a != b
        ei.append(g[a[off]].ravel())
        ej.append(g[b[off]].ravel())
    rank = np.empty(n_groups, dtype=np.int64)
    rank[nested_dissection(gxy, (np.concatenate(ei), np.concatenate(ej)), glast)] = np.arange(
        n_groups
    )
    free = system.free
    return np.lexsort((free, rank[group[free]]))


class InterfaceSchur:
    """Factorise the bulk once (interface last); iterate on the interface system."""

    name = "interface"

    def __init__(self, system, dofs: np.ndarray | None = None) -> None:
        """``dofs``: the free global DOFs of the interface (default: those of all slave
        and master surface nodes, :func:`interface_dofs`)."""
        self.system = system
        K = system.stiffness()
        free = system.free
        nf = free.shape[0]
        I_glob = interface_dofs(system) if dofs is None else np.unique(dofs)
        last = np.zeros(system.n_dofs, dtype=bool)
        last[I_glob] = True
        kc = sp.coo_matrix(K)
        fr, fc = system.dof_to_free[kc.row], system.dof_to_free[kc.col]
        keep = (fr >= 0) & (fc >= 0)
        fr, fc, data = fr[keep], fc[keep], kc.data[keep]
        order = free_dof_order(system, last)
        self.perm = free[order]  # global DOF at each factor position
        self.n_I = int(I_glob.shape[0])
        self.n_B = nf - self.n_I
        if not np.array_equal(np.sort(self.perm[self.n_B :]), I_glob):
            raise ReorderedError("the elimination order does not end with the interface")
        pos = np.empty(nf, dtype=np.int64)
        pos[order] = np.arange(nf)
        kd = K.diagonal()
        shift = np.zeros(nf)
        shift[self.n_B :] = kd[self.perm[self.n_B :]]  # Delta: diag(K_II)
        diag = np.arange(nf)
        rows = np.concatenate([pos[fr], diag])
        cols = np.concatenate([pos[fc], diag])
        Kt = sp.csc_matrix((np.concatenate([data, shift]), (rows, cols)), shape=(nf, nf))
        try:
            self.lu = splu(Kt, permc_spec="NATURAL", diag_pivot_thresh=0.0,
                           options=dict(SymmetricMode=True))  # fmt: skip
        except RuntimeError as exc:
            raise singular_error(str(exc)) from exc
        ident = np.arange(nf)
        if not (np.array_equal(self.lu.perm_r, ident) and np.array_equal(self.lu.perm_c, ident)):
            raise ReorderedError("SuperLU reordered the interface-last factorisation")
        nb = self.n_B
        L = self.lu.L.tocsc()[:, nb:][nb:, :].toarray()
        U = self.lu.U.tocsc()[:, nb:][nb:, :].toarray()
        self.S_shifted = L @ U
        self.S = self.S_shifted - np.diag(shift[nb:])
        self.dofs = self.perm[nb:]  # interface DOFs in factor order: the Newton unknowns
        self.local = -np.ones(system.n_dofs, dtype=np.int64)
        self.local[self.dofs] = np.arange(self.n_I)
        self.kdiag = kd
        self._rhs: np.ndarray | None = None
        self._fhat: np.ndarray | None = None
        self._F: tuple[np.ndarray, bool] | None | bool = False  # Cholesky factor of S
        self._absS: np.ndarray | None = None

    def flexibility(self) -> tuple[np.ndarray, bool] | None:
        """Cholesky factor of S (applies the interface flexibility :math:`F = S^{-1}`), or
        None when S is singular (a body that only contact holds)."""
        if self._F is False:
            self._F = None
            try:
                Lc = np.linalg.cholesky(self.S)
            except np.linalg.LinAlgError:
                return None
            # a rigid-body mode leaves a pivot at round-off level instead of a failure
            piv = np.diag(Lc) ** 2
            if piv.size and piv.min() > 1e-9 * piv.max():
                self._F = (Lc, True)
        return self._F

    # --- one load step ------------------------------------------------------------------
    def start(self, u: np.ndarray, f: np.ndarray) -> None:
        """Condensed load :math:`\\hat f_I` for the external force f and the prescribed
        values in u (fixed DOFs)."""
        p = self.system
        ud = u.copy()
        ud[p.free] = 0.0
        self._rhs = (f - p.stiffness() @ ud)[self.perm]
        ustar = self.lu.solve(self._rhs)
        self._fhat = self.S_shifted @ ustar[self.n_B :]

    def residual(self, u: np.ndarray, c, lam: np.ndarray) -> np.ndarray:
        """Full-length residual; zero on B, :math:`S u_I - \\hat f_I - (B^T\\lambda)_I` on I."""
        R = np.zeros(u.shape[0])
        R[self.dofs] = self.S @ u[self.dofs] - self._fhat - (c.Bt @ lam)[self.dofs]
        return R

    def residual_scale(self, u: np.ndarray, c, lam: np.ndarray) -> float:
        """:math:`\\| |S| |u_I| \\| + \\| |B^T| |\\lambda| \\|`: the residual of an exact
        solution is of order eps times this."""
        if self._absS is None:
            self._absS = np.abs(self.S)
        I = self.dofs
        return float(np.linalg.norm(self._absS @ np.abs(u[I]))
                     + np.linalg.norm((abs(c.Bt) @ np.abs(lam))[I]))  # fmt: skip

    def solve(
        self, c, R: np.ndarray, lam: np.ndarray, active: np.ndarray, exact: bool
    ) -> tuple[np.ndarray, np.ndarray]:
        """Dense interface correction (full-length du, zero off I) and new multipliers."""
        I = self.dofs
        A = self.S - c.C[I][:, I].toarray()
        du = np.zeros(R.shape[0])
        route = multiplier_route(self.system.formulation)
        scale = row_scale(self.kdiag, c)
        du[I], lam_new = contact_correction(A, c, R, lam, active, exact, route, I,
                                            self.local[c.sdofs], scale)  # fmt: skip
        return du, lam_new

    def predict(
        self, c0, B, u: np.ndarray, covered: np.ndarray, compliance: np.ndarray | None
    ) -> tuple[np.ndarray, np.ndarray, int] | None:
        """Exact solution of the geometrically linear contact problem (reference mortar
        operators ``c0``, gap :math:`\\tilde g(X) + B u` with :math:`B = (B^T)^T`) as the
        LCP of :mod:`mortar_contact.solvers.lcp`.

        ``compliance``: :math:`D_{jj}/\\varepsilon_j` per slave node for penalty, None for
        multipliers. Returns ``(u, lam, passes)`` or None (S singular, or no convergence).
        """
        chol = self.flexibility()
        if chol is None:
            return None
        from scipy.linalg import cho_solve

        from mortar_contact.solvers.lcp import solve_lcp

        I = self.dofs
        cov = np.flatnonzero(covered)
        Bt = c0.Bt[I][:, cov].toarray()
        out = u.copy()
        out[I] = cho_solve(chol, self._fhat)
        q = (c0.gap + B @ out)[cov]
        FB = cho_solve(chol, Bt)
        # B F B^T; with a smoothed master the gap's B is not (B^T)^T and M is not
        # symmetric (close to it: the active-set passes of solve_lcp still apply)
        M = Bt.T @ FB if c0.Bg is None else B[cov][:, I].toarray() @ FB
        if compliance is not None:
            M[np.diag_indices_from(M)] += compliance[cov]
        lam_c, passes, ok = solve_lcp(M, q)
        if not ok:
            return None
        lam = np.zeros(covered.shape[0])
        lam[cov] = lam_c
        out[I] += FB @ lam_c
        return out, lam, passes

    def complete(self, u: np.ndarray) -> np.ndarray:
        """Displacement with the interior in equilibrium with the interface values u_I."""
        rhs = self._rhs.copy()
        rhs[self.n_B :] += self.S_shifted @ u[self.dofs] - self._fhat
        out = u.copy()
        out[self.perm] = self.lu.solve(rhs)
        return out


def prefer_interface(system) -> bool:
    """The rule of ``linear_solver="auto"``: contact pairs, and a small interface."""
    n_i = interface_dofs(system).shape[0]
    limit = min(MAX_AUTO_INTERFACE, AUTO_SEPARATOR_FACTOR * np.sqrt(system.free.shape[0]))
    return 0 < n_i <= limit


__all__ = [
    "InterfaceSchur",
    "ReorderedError",
    "interface_dofs",
    "prefer_interface",
    "MAX_AUTO_INTERFACE",
]
