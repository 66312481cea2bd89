"""What a converged load step gives back: displacements per solid and the contact state of
every pair, as plain arrays (see ``docs/usage.md``, "Results").

Per slave node of a pair (in the order of the slave surface's ``nodes``):

* the **nominal pressure** :math:`p^0_j = -n_j\\cdot f_j / D^0_j`, the normal contact
  force per reference area of the covered surface (the traction of small-strain theory);
* the **multiplier** :math:`\\lambda_j`: per reference area with the default
  (geometrically linear) kinematics, per current area with ``geometry="current"``;
* the **weighted gap** :math:`\\tilde g_j = n_j\\cdot(\\sum_l M_{jl} x_l - D_{jj} x_j)` and the
  **nodal gap** :math:`\\tilde g_j / D_{jj}` (a length, negative when penetrating);
* the contact **force** :math:`f_j` on the slave node in global components; its sum over the
  slave nodes is the pair's resultant (the master carries the opposite force).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True, eq=False)
class ContactResult:
    """Contact state of one slave/master pair at a converged step.

    The arrays are per slave node (``n`` = number of slave surface nodes).

    Attributes
    ----------
    slave, master : str
        Names of the slave and master boundaries (``"a+b"`` for a master of several).
    solid : str
        Name of the slave solid.
    solid_index : int
        Position of the slave solid in the problem's ``solids``.
    nodes : (n,) int
        Mesh vertex ids of the slave nodes in the slave solid's mesh.
    X, x : (n, dim)
        Reference and current coordinates of the slave nodes.
    normals : (n, dim)
        Nodal normals the contact conditions used.
    pressure : (n,)
        Nominal pressure: normal contact force per reference area of the covered surface.
    multiplier : (n,)
        The multipliers (penalty: :math:`\\varepsilon\\max(0, -\\tilde g_j/D_{jj})`): per
        reference area with the default kinematics, per current area with
        ``geometry="current"``.
    weighted_gap, gap : (n,)
        :math:`\\tilde g_j` and the nodal gap :math:`\\tilde g_j / D_{jj}` (nan where no
        master covers the node).
    active : (n,) bool
        Nodes in contact.
    weight, weight_ref, tributary : (n,)
        :math:`D_{jj}` (the covered part of :math:`\\int N_j`, current sizes), the same in
        reference sizes, and the full :math:`\\int N_j` in the current configuration:
        ``1 - weight / tributary`` is the uncovered share of a node's support.
    force : (n, dim)
        Contact force on each slave node, global components.
    facets, facet_coverage : (n_facets, k), (n_facets,)
        The slave facets (into the node arrays) and the covered fraction of each (the part
        the master overlaps in the segmentation; between 0 and 1 where the master's edge
        crosses the facet).
    slip : (n, dim)
        Tangential displacement of each slave node relative to the master points the
        mortar projection pairs it with, :math:`(I - n n^T)(u_j - \\sum_l M_{jl} u_l /
        D_{jj})`: the relative sliding of the surfaces since the undeformed state (zero
        where nothing is covered).
    """

    slave: str
    master: str
    solid: str
    solid_index: int
    nodes: np.ndarray
    X: np.ndarray
    x: np.ndarray
    normals: np.ndarray
    pressure: np.ndarray
    multiplier: np.ndarray
    weighted_gap: np.ndarray
    gap: np.ndarray
    active: np.ndarray
    weight: np.ndarray
    weight_ref: np.ndarray
    tributary: np.ndarray
    force: np.ndarray
    facets: np.ndarray
    facet_coverage: np.ndarray
    slip: np.ndarray
    #: frictional pairs: the tangential multipliers (n, dim - 1) in the node's tangent
    #: frame ``tangents`` (n, dim - 1, dim), and the nodes that stick (None when
    #: frictionless)
    tangential: np.ndarray | None = None
    tangents: np.ndarray | None = None
    stick: np.ndarray | None = None
    #: the nodal gap at the start of the step (its state before the step's increment of
    #: the loads and prescribed displacements; nan where no master covered the node)
    gap_start: np.ndarray | None = None

    @property
    def resultant(self) -> np.ndarray:
        """(dim,) total contact force on the slave surface, global components (the normal
        force :math:`\\sum_j D_{jj}\\lambda_j` differs from it by the tilt of the normals)."""
        return self.force.sum(axis=0)

    @property
    def normal_force(self) -> float:
        """Normal contact force :math:`-\\sum_j n_j\\cdot f_j` (dual multipliers:
        :math:`\\sum_j D_{jj}\\lambda_j`)."""
        return float(-np.einsum("ij,ij->", self.force, self.normals))


@dataclass
class StepResult:
    """Outcome of a converged load step.

    The per-pair lists ``multipliers``, ``pressure``, ``weights`` and ``active`` repeat
    fields of ``contact`` (one :class:`ContactResult` per pair) for short access.
    """

    u: np.ndarray
    multipliers: list[np.ndarray]
    active: list[np.ndarray]
    newton_iterations: int
    history: list[dict] = field(default_factory=list)
    #: D_jj of every slave node at the converged state (the nodal contact force is D_jj lam_j)
    weights: list[np.ndarray] = field(default_factory=list)
    converged: bool = True
    #: active-set passes of the exact geometrically linear predictor (0 when not used)
    predictor_passes: int = 0
    #: linear back end that solved the step (``"interface"``, ``"direct"`` or ``"amg"``)
    linear_solver: str = ""
    #: wall time (s) of the phases of the step: ``setup`` (bulk stiffness, loads, the
    #: rigid-motion check), ``search``, ``segmentation``, ``kernels`` (mortar integrals and
    #: operator assembly), ``factorisation`` (the linear back end's set-up: the bulk
    #: factorisation, or the AMG hierarchy), ``linear_solve`` (the solves of the
    #: iterations), ``other`` (the rest of the driver) and ``total``
    timings: dict = field(default_factory=dict)
    #: per pair: median over the active slave nodes of the slave / master mesh size
    #: (below 1 the slave is finer where the surfaces touch; nan with no active node)
    size_ratio: list[float] = field(default_factory=list)
    #: per pair: nominal contact pressure of every slave node, the normal contact force
    #: per reference area of the covered surface (``multipliers`` are per current area
    #: with ``geometry="current"``)
    pressure: list[np.ndarray] = field(default_factory=list)
    #: per pair: the contact state (:class:`ContactResult`)
    contact: list[ContactResult] = field(default_factory=list)
    #: load factor of the step
    load_factor: float = 1.0
    #: DOF offsets of the solids in ``u`` (solid k owns ``u[offsets[k]:offsets[k + 1]]``)
    offsets: np.ndarray | None = None
    #: the solids of the problem, in order (references, not copies)
    solids: tuple = ()
    #: sub-steps the step was solved in (NewtonSettings.max_splits; 1: not split)
    substeps: int = 1

    def _solid_index(self, solid) -> int:
        if isinstance(solid, int | np.integer):
            if not 0 <= solid < len(self.solids):
                raise IndexError(f"solid index {solid}: the problem has {len(self.solids)}")
            return int(solid)
        for k, s in enumerate(self.solids):
            if s is solid:
                return k
        raise ValueError(f"solid {getattr(solid, 'name', solid)!r} is not in this problem")

    def displacement(self, solid) -> np.ndarray:
        """DOF vector of a solid (the Solid or its index), in the solid's scikit-fem
        numbering: ``solid.basis.interpolate(u)`` and ``solid.basis.probes(x) @ u`` take it
        as it is."""
        k = self._solid_index(solid)
        return self.u[self.offsets[k] : self.offsets[k + 1]]

    def nodal_displacement(self, solid) -> np.ndarray:
        """(dim, n_nodes) displacement of a solid's mesh vertices, the layout of
        ``mesh.p``: ``solid.mesh.p + result.nodal_displacement(solid)`` is the deformed
        mesh."""
        k = self._solid_index(solid)
        return self.displacement(k)[self.solids[k].dofs.nodal_dofs]
