"""A contact problem: solids, Dirichlet conditions, loads and slave/master pairs.

The global unknown is the stacked displacement vector of all solids. A step runs the
semi-smooth Newton driver of :mod:`mortar_contact.solvers.newton`; the problem keeps the
last converged state (``u``, multipliers) and leaves it intact when a step fails.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from mortar_contact.errors import ContactInputError, ConvergenceError
from mortar_contact.formulation import ALM, MPC, Penalty, formulation_from_method
from mortar_contact.friction import LAWS, Coulomb, Tresca
from mortar_contact.history import check_history, check_times
from mortar_contact.loads import LOADS, BodyForce, PointLoad, TractionLoad
from mortar_contact.results import StepResult
from mortar_contact.solid import Solid, _check_finite
from mortar_contact.solvers.settings import NewtonSettings
from mortar_contact.surface import Surface, SurfaceUnion, surface_parts
from mortar_contact.system import DiscreteSystem

log = logging.getLogger(__name__)


def _on_system(name: str, doc: str, settable: bool = True) -> property:
    """An attribute of the problem that lives on its discrete system."""

    def get(self):
        return getattr(self.system, name)

    def set_(self, value):
        setattr(self.system, name, value)

    return property(get, set_ if settable else None, doc=doc)


@dataclass(frozen=True, eq=False)
class DirichletBC:
    """Prescribed displacement ``value * history(t)`` at the pseudo-time t on a named
    boundary or on a set of mesh vertices.

    ``boundary``: the name of a boundary of the solid's mesh, or the vertex ids (or a
    boolean mask over the vertices) of a node set, such as
    ``np.flatnonzero(np.isclose(mesh.p[0], 0.0))`` or a single corner ``[k]``.
    ``components``: None (all), or a tuple of 0 (x) / 1 (y) / 2 (z).
    ``history``: a callable of the pseudo-time (:mod:`mortar_contact.history`: ``Ramp``,
    ``Table``); None scales the value by t itself (the load factor).
    """

    solid: Solid
    boundary: str | np.ndarray | Sequence[int]
    components: tuple[int, ...] | None = None
    value: float = 0.0
    history: Callable[[float], float] | None = None

    def __post_init__(self) -> None:
        where = self.where
        object.__setattr__(self, "history", check_history(f"DirichletBC on {where}", self.history))
        if not isinstance(self.value, int | float | np.number) or isinstance(self.value, bool):
            raise ContactInputError(
                f"DirichletBC on {where} field 'value' = {self.value!r}: must be a number"
            )
        if not np.isfinite(self.value):
            raise ContactInputError(
                f"DirichletBC on {where} field 'value' = {self.value!r}: must be finite"
            )
        self.dofs()  # checks the boundary or node set and the components

    @property
    def where(self) -> str:
        """The boundary name, or a description of the node set, for messages."""
        if isinstance(self.boundary, str):
            return repr(self.boundary)
        return f"a node set of {np.size(self.boundary)} entries"

    def dofs(self) -> np.ndarray:
        """DOFs (local to the solid) that the condition prescribes."""
        if isinstance(self.boundary, str):
            return self.solid.boundary_dofs(self.boundary, self.components)
        return self.solid.node_set_dofs(self.boundary, self.components)


@dataclass(frozen=True, eq=False)
class TiedPair:
    """A tied interface of two non-matching meshes:
    ``TiedPair(slave=(solid, "name"), master=(solid, "name"))``. Every displacement
    component of the slave nodes follows the master through the dual-mortar relation
    :math:`u_s = D^{-1} M u_m` (:func:`mortar_contact.tying.mortar_tie`): the slave DOFs are
    eliminated from the system (no multipliers, no active set), beside the contact pairs of
    the same problem. Slave DOFs under a Dirichlet condition stay prescribed (Wohlmuth's
    crosspoint modification). Small strain, plane or 3D; a tied slave node may not lie on a
    contact surface."""

    slave: tuple[Solid, str]
    master: tuple[Solid, str]

    def __post_init__(self) -> None:
        for side in ("slave", "master"):
            v = getattr(self, side)
            ok = (isinstance(v, tuple) and len(v) == 2 and isinstance(v[0], Solid)
                  and isinstance(v[1], str))  # fmt: skip
            if not ok:
                raise ContactInputError(
                    f"TiedPair field {side!r} = {v!r}: must be (solid, boundary name)"
                )
            v[0].boundary_facets(v[1])  # checks the name


@dataclass
class ContactPair:
    """Slave and master surfaces: ``ContactPair(slave=(solid, "name"), master=(solid, "name"))``.

    ``master`` may also be a list of such surfaces (``[(left, "top"), (right, "top")]``),
    taken together as one master (:class:`~mortar_contact.surface.SurfaceUnion`): a slave
    node carries one multiplier, so a slave surface that touches several bodies belongs to
    one pair with all of them as its master. ``friction``: a law of
    :mod:`mortar_contact.friction` (``mc.Coulomb(mu)``, ``mc.Tresca(g)``), or None for
    frictionless contact. ``smooth_master``: the gap is measured on a smooth surface
    through the master nodes instead of its facets (2D: the Hermite curve of
    :mod:`mortar_contact.conditions.smoothing`; 3D: the quadratic patches of
    :mod:`mortar_contact.conditions.smoothing3d`), the forces still act through the
    facets.
    """

    slave: Surface | tuple[Solid, str]
    master: Surface | SurfaceUnion | tuple[Solid, str] | list
    friction: Coulomb | Tresca | None = None
    smooth_master: bool = False

    def __post_init__(self) -> None:
        if self.friction is not None and not isinstance(self.friction, LAWS):
            raise ContactInputError(
                f"ContactPair field 'friction' = {self.friction!r}: must be mc.Coulomb(mu), "
                "mc.Tresca(slip_traction) or None"
            )
        if isinstance(self.slave, tuple):
            self.slave = Surface(*self.slave)
        if isinstance(self.master, list):
            parts = [Surface(*m) if isinstance(m, tuple) else m for m in self.master]
            self.master = parts[0] if len(parts) == 1 else SurfaceUnion(parts)
        elif isinstance(self.master, tuple):
            self.master = Surface(*self.master)
        if not isinstance(self.smooth_master, bool):
            raise ContactInputError(
                f"ContactPair field 'smooth_master' = {self.smooth_master!r}: must be True or False"
            )
        sides = (self.slave, *surface_parts(self.master))
        quadratic = [hasattr(side, "facets3") for side in sides]
        if self.slave.solid.dim == 3 and any(quadratic):
            from mortar_contact.conditions.mortar_quadratic3 import PAIRS

            for m in sides[1:]:
                fam = (self.slave.family, m.family)
                if fam not in PAIRS:
                    raise ContactInputError(
                        f"ContactPair (slave {self.slave.boundary!r}, master {m.boundary!r}): "
                        f"a {fam[0]} slave on {fam[1]} master facets is not supported; "
                        f"allowed (slave, master) facet families: {PAIRS} (tri3: P1 "
                        "tetrahedra, tri6: P2 tetrahedra, quad8: ElementHexS2, quad9: "
                        "ElementHex2)"
                    )
        if (
            any(quadratic)
            and self.slave.solid.dim == 3
            and (self.friction is not None or self.smooth_master)
        ):
            field = "friction" if self.friction is not None else "smooth_master"
            raise ContactInputError(
                f"ContactPair (slave {self.slave.boundary!r}) field {field!r}: quadratic 3D "
                "contact surfaces (tri6, quad8, quad9) are frictionless and faceted so far; "
                "allowed: friction=None, smooth_master=False"
            )
        if any(quadratic) and not all(quadratic) and len(sides) != 2:
            raise ContactInputError(
                f"ContactPair (slave {self.slave.boundary!r}): a quadratic (P2 / Q2) contact "
                "surface against a linear one is supported with one master surface; with a "
                "union of masters all surfaces must be linear or all quadratic"
            )
        for m in surface_parts(self.master):
            if self.slave.solid is m.solid and self.slave.boundary == m.boundary:
                raise ContactInputError(
                    f"ContactPair: slave and master are the same boundary {m.boundary!r}"
                )

    @property
    def e_min(self) -> float:
        """The smallest Young's modulus of the slave and master solids."""
        sides = [self.slave, *surface_parts(self.master)]
        return min(side.solid.material.E for side in sides)


class ContactProblem:
    """Static small-strain contact of elastic solids.

    Parameters
    ----------
    solids : Solid or sequence of Solid
    pairs : sequence of ContactPair
    dirichlet : sequence of DirichletBC
    loads : sequence of TractionLoad, BodyForce, PointLoad
    method : ``"alm"`` / ``"penalty"`` or an ``ALM`` / ``Penalty`` instance
    settings : NewtonSettings
    """

    def __init__(
        self,
        solids: Solid | Sequence[Solid],
        pairs: Sequence[ContactPair],
        dirichlet: Sequence[DirichletBC] = (),
        loads: Sequence[TractionLoad | BodyForce | PointLoad] = (),
        method: str | ALM | Penalty = "alm",
        settings: NewtonSettings | None = None,
    ) -> None:
        self.solids = [solids] if isinstance(solids, Solid) else list(solids)
        if not self.solids:
            raise ContactInputError("ContactProblem field 'solids' is empty")
        for k, s in enumerate(self.solids):
            if not isinstance(s, Solid):
                raise ContactInputError(
                    f"ContactProblem field 'solids': entry {k} is a {type(s).__name__}; "
                    "allowed: mortar_contact.Solid"
                )
            first = next(j for j, t in enumerate(self.solids) if t is s)
            if first != k:
                raise ContactInputError(
                    f"ContactProblem field 'solids': solid '{s.name}' is listed twice "
                    f"(entries {first} and {k}); list every solid once"
                )
        for name, items, allowed in (
            ("pairs", pairs, (ContactPair, TiedPair)),
            ("dirichlet", dirichlet, DirichletBC),
            ("loads", loads, LOADS),
        ):
            if not isinstance(items, Sequence) or isinstance(items, str):
                raise ContactInputError(
                    f"ContactProblem field {name!r} = {items!r}: must be a list"
                )
            for k, item in enumerate(items):
                if not isinstance(item, allowed):
                    kinds = allowed if isinstance(allowed, tuple) else (allowed,)
                    names = ", ".join(f"mortar_contact.{a.__name__}" for a in kinds)
                    raise ContactInputError(
                        f"ContactProblem field {name!r}: entry {k} is a "
                        f"{type(item).__name__}; allowed: {names}"
                    )
        if settings is not None and not isinstance(settings, NewtonSettings):
            hint = (" (mc.NewtonSettings(**settings) builds one from a dict)"
                    if isinstance(settings, dict) else "")  # fmt: skip
            raise ContactInputError(
                f"ContactProblem field 'settings' = {settings!r}: must be a "
                f"mortar_contact.NewtonSettings or None{hint}"
            )
        dims = sorted({s.dim for s in self.solids})
        if len(dims) > 1:
            raise ContactInputError(
                f"ContactProblem field 'solids': mixed dimensions {dims}; all solids must be "
                "2D or all 3D"
            )
        self.dim = dims[0]
        #: the tied interfaces (TiedPair), eliminated from the system
        self.ties = [p for p in pairs if isinstance(p, TiedPair)]
        self.pairs = [p for p in pairs if not isinstance(p, TiedPair)]
        formulation = formulation_from_method(method) if isinstance(method, str) else method
        if not isinstance(formulation, ALM | Penalty | MPC):
            raise ContactInputError(
                f"method {method!r}: allowed 'alm', 'penalty', 'mpc', ALM(), Penalty(), MPC()"
            )
        if isinstance(formulation, MPC):
            rough = [p.slave.boundary for p in self.pairs if p.friction is not None]
            if rough:
                raise ContactInputError(
                    f"method 'mpc' is frictionless: ContactPair field 'friction' of the pair "
                    f"with slave {rough[0]!r} must be None (friction takes 'alm' or 'penalty')"
                )
        ids = {id(s): k for k, s in enumerate(self.solids)}
        for p in self.pairs:
            for side in (p.slave, *surface_parts(p.master)):
                if id(side.solid) not in ids:
                    raise ContactInputError(
                        f"ContactPair surface {side.boundary!r} belongs to a solid that is not "
                        "in 'solids'"
                    )
        self._index = ids
        finite = [s.name for s in self.solids if s.finite_strain]
        if settings is None:
            # a hyperelastic body takes the contact of its deformed configuration
            settings = (NewtonSettings(geometry="current", normal_variation=True) if finite
                        else NewtonSettings())  # fmt: skip
        elif finite and settings.geometry == "reference":
            raise ContactInputError(
                f"NewtonSettings field 'geometry' = 'reference' with the finite-strain solid "
                f"'{finite[0]}': its contact is that of the deformed configuration; use "
                "geometry='current' (and normal_variation=True for the full linearisation)"
            )
        self._check_axisymmetric()
        #: what the solvers take: numbering, operators, settings and the state
        self.system = DiscreteSystem(self.solids, self.pairs, formulation, settings)
        self._check_shared_slave_nodes()
        self.dirichlet = list(dirichlet)
        self.loads = list(loads)
        fixed, values = self._dirichlet_dofs()
        self.u_dirichlet = values
        #: the tied DOFs and their rows u_tied = P u (None without ties)
        self._tied, self._tie_rows = self._tie_constraints(fixed)
        if self._tied is not None:
            fixed = np.union1d(fixed, self._tied)
        self.system.constrain(fixed, self.prescribed, self._system_force)
        self.system.followers = self._followers()
        self._f: np.ndarray | None = None
        self.load_factor = 0.0
        self._rigid_checked = False
        #: pairs already warned about a slave finer than its master
        self._slave_finer_warned: set[int] = set()
        #: per pair: the master's curvature near the slave nodes (the sliding warning)
        self._curvature_cache: dict = {}

    def _tie_constraints(self, fixed: np.ndarray):
        """``(tied, P)`` of the tied pairs in the global numbering
        (:func:`mortar_contact.tying.stacked_ties`), the system's stiffness set to
        :math:`T^T K T` with :math:`T` the identity but on the tied rows, which hold P;
        (None, None) without ties."""
        if not self.ties:
            return None, None
        for t in self.ties:
            for side in (t.slave, t.master):
                if id(side[0]) not in self._index:
                    raise ContactInputError(
                        f"TiedPair surface {side[1]!r} belongs to a solid that is not in 'solids'"
                    )
                if side[0].finite_strain or side[0].axisymmetric:
                    raise ContactInputError(
                        f"TiedPair surface {side[1]!r}: solid '{side[0].name}' is "
                        f"{'hyperelastic' if side[0].finite_strain else 'axisymmetric'}; "
                        "tied pairs take small-strain plane or 3D solids"
                    )
        from mortar_contact.tying import stacked_ties

        specs = [(t.slave[0].basis, t.slave[1], t.master[0].basis, t.master[1],
                  self._index[id(t.slave[0])], self._index[id(t.master[0])])
                 for t in self.ties]  # fmt: skip
        offsets = {k: int(self.dof_offset[k]) for k in range(len(self.solids))}
        tied, P = stacked_ties(specs, offsets, self.n_dofs, fixed)
        for p in self.pairs:
            for side in (p.slave, *surface_parts(p.master)):
                shared = np.intersect1d(self.surface_dofs(side).ravel(), tied)
                if shared.size:
                    raise ContactInputError(
                        f"ContactPair surface {side.boundary!r} has {shared.size} DOFs that a "
                        "TiedPair eliminates; a tied slave node may not lie on a contact "
                        "surface (make that body the master of the tie)"
                    )
        n = self.n_dofs
        keep = np.ones(n)
        keep[tied] = 0.0
        E = sp.csr_matrix((np.ones(tied.size), (tied, np.arange(tied.size))), shape=(n, tied.size))
        T = (sp.diags(keep) + E @ P).tocsr()
        self.system.tie = T
        return tied, P

    def _system_force(self, t: float) -> np.ndarray:
        """The external force the system solves with: :meth:`force_at`, with the forces on
        tied DOFs carried to their masters (:math:`T^T f`)."""
        f = self.force_at(t)
        return f if self._tied is None else self.system.tie.T @ f

    def _check_axisymmetric(self) -> None:
        """Axisymmetric solids are all or none, and their contact pairs are frictionless,
        faceted and linear (line2)."""
        axi = [s.axisymmetric for s in self.solids]
        if any(axi) and not all(axi):
            flat = [s.name for s in self.solids if not s.axisymmetric]
            raise ContactInputError(
                f"ContactProblem field 'solids': solid '{flat[0]}' is not axisymmetric while "
                "others are; all solids of a problem must have the same 'axisymmetric'"
            )
        if not any(axi):
            return
        for p in self.pairs:
            for field, bad in (("friction", p.friction is not None),
                               ("smooth_master", bool(p.smooth_master))):  # fmt: skip
                if bad:
                    raise ContactInputError(
                        f"ContactPair field {field!r} of the pair with slave {p.slave.boundary!r}: "
                        "axisymmetric contact is frictionless and faceted so far; allowed "
                        "friction=None, smooth_master=False"
                    )
            for side in (p.slave, *surface_parts(p.master)):
                if side.family != "line2":
                    raise ContactInputError(
                        f"ContactPair surface {side.boundary!r} is {side.family}: axisymmetric "
                        "contact surfaces are line2 (P1 or Q1 facets) so far"
                    )

    # --- the discrete system's numbering, settings and state -----------------------------
    formulation = _on_system("formulation", "the enforcement (ALM or Penalty)")
    settings = _on_system("settings", "the NewtonSettings")
    u = _on_system("u", "(n_dofs,) displacement of the last converged step")
    multipliers = _on_system("multipliers", "per pair: the normal multipliers of the last step")
    tangential_multipliers = _on_system(
        "tangential_multipliers", "per frictional pair: the tangential multipliers"
    )
    _linear_solvers = _on_system("_linear_solvers", "the linear back ends by name")
    dof_offset = _on_system("dof_offset", "first global DOF of each solid", False)
    node_offset = _on_system("node_offset", "first global node of each solid", False)
    n_dofs = _on_system("n_dofs", "number of global DOFs", False)
    X = _on_system("X", "(n_nodes, dim) reference coordinates", False)
    node_dofs = _on_system("node_dofs", "(n_nodes, dim) global DOFs of each node", False)
    fixed = _on_system("fixed", "the prescribed DOFs", False)
    free = _on_system("free", "the free DOFs", False)
    dof_to_free = _on_system("dof_to_free", "position of each DOF among the free (-1)", False)

    # --- global numbering (the discrete system's) ------------------------------------
    def surface_nodes(self, surface: Surface | SurfaceUnion) -> np.ndarray:
        """Global node ids of a surface's nodes (of a union: its parts' nodes, stacked)."""
        return self.system.surface_nodes(surface)

    def _check_shared_slave_nodes(self) -> None:
        """A slave node carries one multiplier: no node may be a slave node of two pairs."""
        owner = {}
        for k, p in enumerate(self.pairs):
            nodes = self.surface_nodes(p.slave)
            for j, other in enumerate(self.pairs[:k]):
                shared = np.intersect1d(nodes, owner[j])
                if shared.size:
                    raise ContactInputError(
                        f"ContactPair {j} (slave {other.slave.boundary!r} of solid "
                        f"'{other.slave.solid.name}') and ContactPair {k} (slave "
                        f"{p.slave.boundary!r} of solid '{p.slave.solid.name}') share "
                        f"{shared.size} slave nodes; a slave node carries one multiplier. Give "
                        "a slave surface one pair with all the surfaces it touches as its "
                        "master, ContactPair(slave=(solid, name), master=[(solid_a, name_a), "
                        "(solid_b, name_b)]), and name one boundary for slave surfaces that "
                        "meet (skfem Mesh.with_boundaries)"
                    )
            owner[k] = nodes

    def surface_dofs(self, surface: Surface | SurfaceUnion) -> np.ndarray:
        """(n, dim) global DOFs of a surface's nodes."""
        return self.system.surface_dofs(surface)

    def coordinates(self, u: np.ndarray | None = None) -> np.ndarray:
        """(n_nodes, dim) current coordinates ``X + u``."""
        return self.system.coordinates(u)

    def contact_coordinates(self, u: np.ndarray | None = None) -> np.ndarray:
        """(n_nodes, dim) coordinates relative to the centroid of all nodes, ``X - mean + u``
        (:meth:`DiscreteSystem.contact_coordinates`)."""
        return self.system.contact_coordinates(u)

    def dof_coordinates(self) -> np.ndarray:
        """(n_dofs, dim) reference coordinates of every DOF."""
        return self.system.dof_coordinates()

    # --- bulk ------------------------------------------------------------------------
    def internal_force(self, u: np.ndarray | None = None) -> np.ndarray:
        """The bulk force :math:`f_{int}(u)` of all solids at ``u`` (default: the last
        converged state): :math:`K u` in small strain. At a converged state its prescribed
        components minus the external force are the reactions."""
        return self.system.internal_force(self.u if u is None else u)

    def stiffness(self) -> sp.csr_matrix:
        """Block-diagonal bulk stiffness of all solids (assembled once)."""
        return self.system.stiffness()

    def external_force(self) -> np.ndarray:
        """External force vector at load factor 1."""
        if self._f is None:
            parts = []
            for ld in self.loads:
                k = self._index.get(id(ld.solid))
                if k is None:
                    raise ContactInputError(
                        f"{type(ld).__name__} on solid '{ld.solid.name}': solid not in 'solids'"
                    )
                f = np.zeros(self.n_dofs)
                f[self.dof_offset[k] : self.dof_offset[k + 1]] = ld.force()
                _check_finite("external force", f)
                parts.append(f)
            self._f_loads = parts
            self._f = sum(parts, np.zeros(self.n_dofs))
        return self._f

    def _followers(self) -> list:
        """The follower pressures of the loads, on the oriented facets of their boundaries
        (refused on a problem without a finite-strain solid)."""
        from mortar_contact.loads import PressureLoad

        out = []
        for ld in self.loads:
            if not (isinstance(ld, PressureLoad) and ld.follower):
                continue
            if not ld.solid.finite_strain:
                raise ContactInputError(
                    f"PressureLoad on {ld.boundary!r} field 'follower' = True: solid "
                    f"'{ld.solid.name}' is linear elastic (small strain); a follower load "
                    "needs a hyperelastic material (mc.NeoHookean, mc.StVenantKirchhoff)"
                )
            from mortar_contact.follower import FollowerPressure

            k = self._index[id(ld.solid)]
            surface = Surface(ld.solid, ld.boundary)
            nodes = surface.nodes[surface.facets] + self.node_offset[k]
            out.append(FollowerPressure(nodes, self.system.node_dofs[nodes], ld.pressure,
                                        ld.history))  # fmt: skip
        return out

    def _dirichlet_dofs(self) -> tuple[np.ndarray, np.ndarray]:
        values = np.zeros(self.n_dofs)
        owner = np.full(self.n_dofs, -1)  # the condition that prescribes each DOF
        for i, bc in enumerate(self.dirichlet):
            k = self._index.get(id(bc.solid))
            if k is None:
                raise ContactInputError(f"DirichletBC on {bc.where}: solid not in 'solids'")
            dofs = bc.dofs() + self.dof_offset[k]
            earlier = np.unique(owner[dofs][owner[dofs] >= 0])
            clash = [j for j in earlier
                     if (self.dirichlet[j].value, self.dirichlet[j].history)
                     != (bc.value, bc.history)]  # fmt: skip
            if clash:
                n = int(np.isin(owner[dofs], clash).sum())
                raise ContactInputError(
                    f"DirichletBC on {bc.where}: value {bc.value} (history {bc.history!r}) "
                    f"conflicts with an earlier condition on {n} DOFs"
                )
            values[dofs] = bc.value
            owner[dofs] = i
        #: the DOFs each condition prescribes (a later condition on a DOF replaces the
        #: earlier, equal one)
        self._dirichlet_owned = [np.flatnonzero(owner == i) for i in range(len(self.dirichlet))]
        return np.flatnonzero(owner >= 0), values

    def prescribed(self, t: float) -> np.ndarray:
        """(n_dofs,) prescribed displacements at the pseudo-time ``t``: each condition's
        ``value * history(t)`` on its DOFs, zero on the free ones."""
        out = np.zeros(self.n_dofs)
        for dofs, bc in zip(self._dirichlet_owned, self.dirichlet, strict=True):
            out[dofs] = self.u_dirichlet[dofs] * bc.history(t)
        if getattr(self, "_tied", None) is not None:
            # tied DOFs are not unknowns of the step: they keep their last values and
            # follow their masters when the step has converged
            out[self._tied] = self.u[self._tied]
        return out

    def force_at(self, t: float) -> np.ndarray:
        """(n_dofs,) external force at the pseudo-time ``t``: each load's force vector
        times its ``history(t)``."""
        self.external_force()
        f = np.zeros(self.n_dofs)
        for fl, ld in zip(self._f_loads, self.loads, strict=True):
            f += ld.history(t) * fl
        return f

    # --- solve -----------------------------------------------------------------------
    def solve(self, load_factor: float = 1.0) -> StepResult:
        """Solve one load step to the pseudo-time ``load_factor`` (each condition and load
        at ``value * history(t)``; with the default histories the load factor), from the
        state of the last converged step; on failure that state is unchanged."""
        if (
            not isinstance(load_factor, int | float | np.number)
            or isinstance(load_factor, bool)
            or not np.isfinite(load_factor)
        ):
            raise ContactInputError(
                f"solve: load_factor = {load_factor!r}: must be a finite number"
            )
        saved = (self.u, self.multipliers, self.tangential_multipliers, self.load_factor)
        try:
            return self._solve_split(float(load_factor), self.settings.max_splits)
        except ConvergenceError as exc:
            # the state from before the step, whichever sub-steps converged
            (self.u, self.multipliers, self.tangential_multipliers, self.load_factor) = saved
            if self.settings.max_splits == 0 and any(s.finite_strain for s in self.solids):
                raise ConvergenceError(
                    f"{exc.reason}; a finite-strain step that is too large for Newton's "
                    "method converges in parts: NewtonSettings(max_splits=3) halves a "
                    "failing step, or solve_history(times) takes smaller steps",
                    exc.history,
                ) from exc
            raise

    def _solve_split(self, load_factor: float, splits: int) -> StepResult:
        """The step to ``load_factor``; when it fails and ``splits`` > 0, its two halves
        (each split again when it fails), from the last converged state."""
        try:
            return self._solve_step(load_factor)
        except ConvergenceError as exc:
            if splits <= 0:
                raise
            start = self.load_factor
            middle = 0.5 * (start + load_factor)
            log.warning("load step %g -> %g did not converge (%s); split at %g", start,
                        load_factor, exc.reason, middle)  # fmt: skip
        first = self._solve_split(middle, splits - 1)
        second = self._solve_split(load_factor, splits - 1)
        second.substeps += first.substeps
        second.newton_iterations += first.newton_iterations
        return second

    def _solve_step(self, load_factor: float) -> StepResult:
        """One step from the last converged state, unsplit."""
        t0 = time.perf_counter()
        if any(p.friction is not None for p in self.pairs):
            from mortar_contact.solvers.friction import solve_frictional_step as solve_step
        else:
            from mortar_contact.solvers.newton import solve_step

        # bulk stiffness and loads (assembled once), the rigid-motion check (first step)
        self.stiffness()
        self.external_force()
        if not self._rigid_checked:
            self._check_rigid_motions()
            self._rigid_checked = True
        t_setup = time.perf_counter() - t0
        self.system.time = float(load_factor)
        try:
            result = solve_step(self.system, float(load_factor))
        except ConvergenceError as exc:
            raise self._explained(exc, float(load_factor)) from exc
        if self._tied is not None:
            result.u = result.u.copy()
            result.u[self._tied] = self._tie_rows @ result.u
        self._warn_slave_finer(result.size_ratio)
        result.load_factor = float(load_factor)
        self._warn_validity(result)
        if getattr(self.formulation, "adaptive", False) and result.contact:
            from mortar_contact.solvers.newton import adapt_parameters

            adapt_parameters(self.system, result.contact, self.multipliers)
        self.u = result.u
        self.multipliers = result.multipliers
        if result.contact and result.contact[0].tangential is not None:
            self.tangential_multipliers = [c.tangential for c in result.contact]
        self.load_factor = float(load_factor)
        result.offsets = self.dof_offset
        result.solids = tuple(self.solids)
        total = time.perf_counter() - t0
        phases = dict(result.timings)
        result.timings = {"setup": t_setup, **phases,
                          "other": max(total - t_setup - sum(phases.values()), 0.0),
                          "total": total}  # fmt: skip
        if log.isEnabledFor(logging.INFO):
            log.info("%s", step_summary(result))
        return result

    def solve_history(self, times: Sequence[float], progress: bool = False) -> list[StepResult]:
        """Solve the steps to the pseudo-times ``times`` in order, each from the converged
        state of the one before; one :class:`StepResult` per step.

        Every step logs one line at ``INFO`` on the ``mortar_contact.problem`` logger
        (:func:`step_summary`); ``progress=True`` also shows a progress bar (tqdm, the
        ``progress`` extra).

        When a step does not converge, the problem keeps the state of the last converged
        step and the :class:`ConvergenceError` carries ``results`` (the steps done) and
        ``time`` (the pseudo-time of the step that failed)."""
        times = check_times(times)
        bar = _progress_bar(len(times)) if progress else None
        results: list[StepResult] = []
        try:
            for t in times:
                try:
                    results.append(self.solve(t))
                except ConvergenceError as exc:
                    exc.results = results
                    exc.time = t
                    raise
                if bar is not None:
                    r = results[-1]
                    bar.set_postfix(t=f"{t:.3g}", newton=r.newton_iterations,
                                    active=sum(int(a.sum()) for a in r.active))  # fmt: skip
                    bar.update()
        finally:
            if bar is not None:
                bar.close()
        return results

    def _check_rigid_motions(self) -> None:
        """Refuse a problem in which a body can move rigidly with nothing resisting it."""
        from mortar_contact.rigid_modes import describe, unrestrained_motions

        free = unrestrained_motions(self.system)
        if free:
            k, nodes, motion = free[0]
            solid = self.solids[k]
            raise ContactInputError(
                f"solid '{solid.name}' (a part of {nodes.size} nodes) can move rigidly with "
                f"no Dirichlet condition and no contact normal resisting it: "
                f"{describe(motion, self.X[nodes])}. Frictionless contact acts only along the "
                "normals; add a Dirichlet condition (a symmetry plane, a roller) that holds "
                "that motion"
            )

    def _explained(self, exc: ConvergenceError, load_factor: float) -> ConvergenceError:
        """``exc``, or a ConvergenceError that says which set-up mistake made the first
        Newton system of the step singular (:mod:`mortar_contact.diagnosis`)."""
        if not exc.reason.startswith("singular") or len(exc.history) > 2 or not self.pairs:
            return exc
        from mortar_contact.diagnosis import explain_singular
        from mortar_contact.solvers.newton import search_radii

        target = self.u.copy()
        target[self.fixed] = self.prescribed(load_factor)[self.fixed]
        why = explain_singular(self.system, self.u, search_radii(self.system, self.u, target))
        if why is None:
            return exc
        return ConvergenceError(f"{why} ({exc.reason})", exc.history)

    def _warn_validity(self, result: StepResult) -> None:
        """Warn (once per step and kind) when the step leaves the range of validity of its
        model: deep penetration, large strains, active slave nodes beyond the master's edge
        (:mod:`mortar_contact.validity`)."""
        from mortar_contact import validity

        messages = []
        for k, (pair, c) in enumerate(zip(self.pairs, result.contact, strict=True)):
            h = pair.slave.element_sizes(c.X)
            linear = self.settings.geometry == "reference"
            messages += [validity.penetration_message(k, c, h),
                         validity.coverage_message(k, c, linear)]  # fmt: skip
            if linear:
                messages.append(validity.sliding_message(k, c, self._slave_curvature(pair, c)))
        for k, solid in enumerate(self.solids):
            if solid.finite_strain:
                continue  # (a hyperelastic law holds at any strain)
            u = result.u[self.dof_offset[k] : self.dof_offset[k + 1]][solid.dofs.nodal_dofs]
            messages.append(validity.strain_message(solid, solid.mesh.p, u))
        for m in messages:
            if m is not None:
                log.warning("load factor %g: %s", result.load_factor, m)

    def _slave_curvature(self, pair, c) -> np.ndarray:
        """The master's curvature (validity.surface_curvature, reference geometry) at the
        master node nearest to each slave node of ``c``, computed once per pair."""
        cache = self._curvature_cache
        key = id(pair)
        if key not in cache:
            from scipy.spatial import cKDTree

            from mortar_contact import validity

            Xm = self.X[self.surface_nodes(pair.master)]
            kappa = validity.surface_curvature(pair.master, Xm)
            cache[key] = (cKDTree(Xm), kappa)
        tree, kappa = cache[key]
        return kappa[tree.query(c.X)[1]]

    def _warn_slave_finer(self, ratios: Sequence[float]) -> None:
        """Warn once per pair when its active slave facets are finer than the master's."""
        from mortar_contact.resolution import SLAVE_FINER_WARNING

        for k, ratio in enumerate(ratios):
            pair = self.pairs[k]
            if pair.smooth_master:  # the curve takes the master's kinks away
                continue
            if ratio < SLAVE_FINER_WARNING and k not in self._slave_finer_warned:
                self._slave_finer_warned.add(k)
                smooth = ", or smooth it (ContactPair(smooth_master=True))"
                log.warning(
                    "contact pair %d (slave %r, master %r): where the surfaces touch the slave "
                    "facets are %.2f times the size of the master facets (median); the "
                    "multiplier pressure then oscillates at the master's node spacing. Make "
                    "the coarser surface the slave or refine the master%s (docs/usage.md)",
                    k, pair.slave.boundary, pair.master.boundary, ratio, smooth,
                )  # fmt: skip


def step_summary(result: StepResult) -> str:
    """One line on a converged step: its pseudo-time, Newton iterations (and sub-steps when
    it was split), active slave nodes per pair, the last relative residual and its time."""
    res = [h["res"] for h in result.history if np.isfinite(h.get("res", np.nan))]
    active = "+".join(str(int(a.sum())) for a in result.active) or "0"
    split = f" in {result.substeps} sub-steps" if result.substeps > 1 else ""
    residual = f", residual {res[-1]:.2e}" if res else ""
    seconds = result.timings.get("total", 0.0)
    return (
        f"step t = {result.load_factor:.6g}: {result.newton_iterations} Newton "
        f"iterations{split}, {active} active slave nodes{residual}, {seconds:.3g} s"
    )


def _progress_bar(total: int):
    """A tqdm bar of ``total`` steps; a clear error when tqdm is not installed."""
    try:
        from tqdm.auto import tqdm
    except ImportError as exc:
        raise ContactInputError(
            "solve_history: progress=True needs tqdm; install it with "
            "pip install 'mortar_contact[progress]' or pass progress=False"
        ) from exc
    return tqdm(total=total, unit="step", desc="load steps")
