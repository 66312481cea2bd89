"""The discrete system that the solvers consume.

:class:`~mortar_contact.problem.ContactProblem` is the user's model: solids, contact
pairs, Dirichlet conditions and loads with their histories, and the checks and warnings
about them. It builds one :class:`DiscreteSystem`, which is what the Newton drivers and
the linear back ends (:mod:`mortar_contact.solvers`) take: the global numbering of nodes
and DOFs, the free and prescribed DOFs, the bulk stiffness, the prescribed values and the
external force at a pseudo-time, the contact pairs with their formulation and settings,
and the state of the last converged step. The solvers never see the problem.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import scipy.sparse as sp

from mortar_contact.surface import SurfaceUnion


def block_diagonal(blocks: Sequence[sp.spmatrix]) -> sp.csr_matrix:
    """The CSR block-diagonal matrix of square ``blocks`` by concatenating their CSR
    arrays (column indices shifted by the block offsets; no triplet sort)."""
    csr = [sp.csr_matrix(b) for b in blocks]
    if len(csr) == 1:
        return csr[0]
    sizes = np.array([b.shape[0] for b in csr])
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    nnz = np.concatenate([[0], np.cumsum([b.nnz for b in csr])])
    indptr = np.concatenate([b.indptr[:-1] + nnz[k] for k, b in enumerate(csr)] + [[nnz[-1]]])
    indices = np.concatenate([b.indices + offsets[k] for k, b in enumerate(csr)])
    data = np.concatenate([b.data for b in csr])
    out = sp.csr_matrix((data, indices, indptr), shape=(offsets[-1], offsets[-1]))
    out.has_sorted_indices = all(b.has_sorted_indices for b in csr)
    return out


class DiscreteSystem:
    """Global numbering, operators and state of a set of solids in contact.

    ``solids`` in their global order (node and DOF blocks one after the other),
    ``pairs`` the contact pairs, ``formulation`` and ``settings`` their enforcement and
    Newton settings. The prescribed DOFs, the prescribed values and the force at a
    pseudo-time are set by :meth:`constrain`.
    """

    def __init__(self, solids: Sequence, pairs: Sequence, formulation, settings) -> None:
        self.solids = list(solids)
        self.pairs = pairs
        self.formulation = formulation
        self.settings = settings
        self.dim = self.solids[0].dim
        self._index = {id(s): k for k, s in enumerate(self.solids)}
        n_d = [s.n_dofs for s in self.solids]
        # every node of each solid's field: its mesh vertices first, then (P2, Q2) the
        # nodes of its facet and element DOFs (Solid.field_nodes)
        fields = [s.field_nodes() for s in self.solids]
        n_n = [X.shape[0] for X, _ in fields]
        self.dof_offset = np.concatenate([[0], np.cumsum(n_d)]).astype(np.int64)
        self.node_offset = np.concatenate([[0], np.cumsum(n_n)]).astype(np.int64)
        self.n_dofs = int(self.dof_offset[-1])
        self.X = np.concatenate([X for X, _ in fields], axis=0)
        self.node_dofs = np.concatenate(
            [dofs + self.dof_offset[k] for k, (_, dofs) in enumerate(fields)], axis=0
        )
        self.constrain(np.zeros(0, dtype=np.int64), None, None)
        self._K: sp.csr_matrix | None = None
        #: tied pairs: (n_dofs, n_dofs) T, u = T u on tie-consistent states (identity but
        #: on the tied DOFs, whose rows hold their masters' weights); None without ties
        self.tie: sp.csr_matrix | None = None
        self._X_centred: np.ndarray | None = None
        #: linear back ends by name; their bulk factorisations are reused by later steps
        self._linear_solvers: dict = {}
        #: the state of the last converged step
        self.u = np.zeros(self.n_dofs)
        self.multipliers = [np.zeros(p.slave.n_nodes) for p in self.pairs]
        #: frictional pairs: the tangential multipliers of the last converged step
        self.tangential_multipliers: list | None = None
        #: follower loads (mortar_contact.follower.FollowerPressure), finite strain only
        self.followers: list = []
        #: the pseudo-time of the step being solved (the follower loads' histories)
        self.time = 0.0
        #: ALM(adaptive=True): the parameter of every slave node by id of the pair, set
        #: after each converged step (enforcement.AugmentedNormal.adapted)
        self.adapted_parameters: dict = {}
        #: the smoothed masters of the pairs with ``smooth_master``, by id of the pair,
        #: built once from the reference coordinates (solvers.newton._master_curve)
        self.master_surfaces: dict = {}

    def constrain(self, fixed: np.ndarray, prescribed: Callable | None,
                  force_at: Callable | None) -> None:  # fmt: skip
        """The prescribed DOFs ``fixed``, ``prescribed(t)`` their values and
        ``force_at(t)`` the external force (both (n_dofs,)) at the pseudo-time t."""
        self.fixed = np.asarray(fixed, dtype=np.int64)
        mask = np.ones(self.n_dofs, dtype=bool)
        mask[self.fixed] = False
        self.free = np.flatnonzero(mask)
        self.dof_to_free = -np.ones(self.n_dofs, dtype=np.int64)
        self.dof_to_free[self.free] = np.arange(self.free.shape[0])
        self.prescribed = prescribed
        self.force_at = force_at

    def solid_index(self, solid) -> int | None:
        """The position of ``solid`` in the global order (None: not one of the solids)."""
        return self._index.get(id(solid))

    # --- global numbering -------------------------------------------------------------
    def surface_nodes(self, surface) -> np.ndarray:
        """Global node ids of a surface's nodes (of a union: its parts' nodes, stacked)."""
        if isinstance(surface, SurfaceUnion):
            return np.concatenate([self.surface_nodes(p) for p in surface.parts])
        return surface.nodes + self.node_offset[self._index[id(surface.solid)]]

    def surface_dofs(self, surface) -> np.ndarray:
        """(n, dim) global DOFs of a surface's nodes."""
        return self.node_dofs[self.surface_nodes(surface)]

    def coordinates(self, u: np.ndarray | None = None) -> np.ndarray:
        """(n_nodes, dim) current coordinates ``X + u``."""
        u = self.u if u is None else u
        return self.X + u[self.node_dofs]

    def contact_coordinates(self, u: np.ndarray | None = None) -> np.ndarray:
        """(n_nodes, dim) current coordinates relative to the centroid of all nodes,
        :math:`(X - \\bar X) + u`. Gaps and mortar integrals depend on coordinate
        differences only; centred coordinates keep their round-off at the size of the
        model instead of its distance from the origin (a model placed at 1e5 would
        otherwise lose 1e-11 of every displacement). Axisymmetric solids keep their
        radius x (the mortar integrals are weighted by it): only z is centred."""
        if self._X_centred is None:
            centre = self.X.mean(axis=0)
            if any(getattr(s, "axisymmetric", False) for s in self.solids):
                centre[0] = 0.0
            self._X_centred = self.X - centre
        u = self.u if u is None else u
        return self._X_centred + u[self.node_dofs]

    def dof_coordinates(self) -> np.ndarray:
        """(n_dofs, dim) reference coordinates of every DOF (its node, edge midpoint, ...)."""
        return np.concatenate([s.dof_locations().T for s in self.solids], axis=0)

    # --- bulk ------------------------------------------------------------------------
    def stiffness(self) -> sp.csr_matrix:
        """Block-diagonal bulk stiffness of all solids (assembled once); with tied pairs
        :math:`T^T K T` (:attr:`tie`), whose rows and columns of the tied DOFs are zero."""
        if self._K is None:
            K = block_diagonal([s.stiffness() for s in self.solids])
            if self.tie is not None:
                K = (self.tie.T @ K @ self.tie).tocsr()
            self._K = K
        return self._K

    @property
    def finite_strain(self) -> bool:
        """A solid has a hyperelastic law: the bulk force is nonlinear in u and its
        tangent changes with every iterate."""
        return any(s.finite_strain for s in self.solids)

    def internal_force(self, u: np.ndarray) -> np.ndarray:
        """The bulk force :math:`f_{int}(u)` of all solids (:math:`K u` for linear ones)."""
        if not self.finite_strain:
            return self.stiffness() @ u
        return np.concatenate([
            s.hyperelastic().force(u[a:b]) if s.finite_strain else s.stiffness() @ u[a:b]
            for s, a, b in zip(self.solids, self.dof_offset[:-1], self.dof_offset[1:],
                               strict=True)
        ])  # fmt: skip

    def internal_force_and_tangent(self, u: np.ndarray) -> tuple[np.ndarray, sp.csr_matrix]:
        """:math:`f_{int}(u)` and the block-diagonal tangent :math:`\\partial f_{int}/\\partial
        u` of all solids (the stiffness for linear ones)."""
        if not self.finite_strain:
            K = self.stiffness()
            return K @ u, K
        forces, blocks = [], []
        for s, a, b in zip(self.solids, self.dof_offset[:-1], self.dof_offset[1:], strict=True):
            if s.finite_strain:
                f, K = s.hyperelastic().force_and_tangent(u[a:b])
            else:
                K = s.stiffness()
                f = K @ u[a:b]
            forces.append(f)
            blocks.append(K)
        K = blocks[0] if len(blocks) == 1 else sp.block_diag(blocks, format="csr")
        return np.concatenate(forces), K.tocsr()

    def residual_force_and_tangent(self, u: np.ndarray) -> tuple[np.ndarray, sp.csr_matrix]:
        """The part of the residual that depends on u besides contact:
        :math:`f_{int}(u) - f_{follow}(u, t)` at the step's pseudo-time ``time``, and its
        derivative (the bulk tangent minus the load stiffness of the follower loads)."""
        f, K = self.internal_force_and_tangent(u)
        if not self.followers:
            return f, K
        x = self.coordinates(u)
        for load in self.followers:
            fl, Kl = load.force_and_tangent(x, self.time, self.n_dofs)
            f = f - fl
            K = K - Kl
        return f, K.tocsr()

    def inverted_points(self) -> int:
        """Integration points with J <= 0 at the last finite-strain evaluation."""
        return sum(s.hyperelastic().inverted for s in self.solids if s.finite_strain)
