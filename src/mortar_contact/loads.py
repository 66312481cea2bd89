"""External loads of a contact problem, each scaled by its history of the pseudo-time
(:mod:`mortar_contact.history`; by default the load factor itself). Dead loads: they act
on the reference configuration, as small-strain theory has them.

* :class:`TractionLoad`: a uniform traction on a named boundary, :math:`f = \\int_\\Gamma
  t\\cdot v\\,ds`;
* :class:`BodyForce`: a uniform force per volume (self-weight :math:`\\rho g`),
  :math:`f = \\int_\\Omega b\\cdot v\\,dx`;
* :class:`PointLoad`: a force on each vertex of a node set;
* :class:`PressureLoad`: a pressure on a named boundary, dead (per reference area along
  the reference normal) or, for finite strain, a follower load on the deformed boundary
  (:mod:`mortar_contact.follower`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
import skfem

from mortar_contact.errors import ContactInputError
from mortar_contact.history import check_history
from mortar_contact.solid import Solid


def _vector(owner: str, field: str, value, dim: int) -> np.ndarray:
    """A finite vector of the solid's dimension, or a clear error."""
    try:
        v = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        v = None
    if v is None or v.shape != (dim,) or not np.all(np.isfinite(v)):
        raise ContactInputError(
            f"{owner} field {field!r} = {value!r}: must be {dim} finite numbers (the "
            "dimension of the solid)"
        )
    return v


def _linear_form(b: np.ndarray, radial: bool = False):
    r""":math:`\int b\cdot v` (``radial``: :math:`\int b\cdot v\,r`, per radian of an
    axisymmetric solid)."""

    @skfem.LinearForm
    def load(v, w):
        f = sum(float(bc) * v[c] for c, bc in enumerate(b))
        return f * w.x[0] if radial else f

    return load


@dataclass(frozen=True)
class TractionLoad:
    """Uniform traction ``(t_x, t_y[, t_z])`` on a named boundary (force per length in
    2D, per area in 3D), scaled by its history (by default the load factor)."""

    solid: Solid
    boundary: str
    traction: tuple[float, ...]
    history: Callable[[float], float] | None = None

    def __post_init__(self) -> None:
        owner = f"TractionLoad on {self.boundary!r}"
        _vector(owner, "traction", self.traction, self.solid.dim)
        object.__setattr__(self, "history", check_history(owner, self.history))

    def force(self) -> np.ndarray:
        """The solid's nodal force vector at load factor 1."""
        s = self.solid
        fb = skfem.FacetBasis(s.mesh, s.element, facets=s.boundary_facets(self.boundary))
        return skfem.asm(_linear_form(np.asarray(self.traction, dtype=float), s.axisymmetric),
                         fb)  # fmt: skip


@dataclass(frozen=True)
class BodyForce:
    """Uniform force per volume (per area in 2D) ``(b_x, b_y[, b_z])`` over the whole
    solid, scaled by its history (by default the load factor): self-weight is
    ``BodyForce(solid, (0, -rho * g))``."""

    solid: Solid
    density: tuple[float, ...]
    history: Callable[[float], float] | None = None

    def __post_init__(self) -> None:
        owner = f"BodyForce on solid '{self.solid.name}'"
        _vector(owner, "density", self.density, self.solid.dim)
        object.__setattr__(self, "history", check_history(owner, self.history))

    def force(self) -> np.ndarray:
        """The solid's nodal force vector at load factor 1."""
        s = self.solid
        return skfem.asm(_linear_form(np.asarray(self.density, dtype=float), s.axisymmetric),
                         s.basis)  # fmt: skip


@dataclass(frozen=True, eq=False)
class PointLoad:
    """Force ``(F_x, F_y[, F_z])`` on each mesh vertex of ``nodes`` (vertex ids or a
    boolean mask over the vertices), scaled by its history (by default the load factor);
    on an axisymmetric solid the force per radian of the ring through the vertex."""

    solid: Solid
    nodes: np.ndarray | Sequence[int]
    force_vector: tuple[float, ...]
    history: Callable[[float], float] | None = None

    def __post_init__(self) -> None:
        owner = f"PointLoad on solid '{self.solid.name}'"
        _vector(owner, "force_vector", self.force_vector, self.solid.dim)
        self.solid.node_set_dofs(self.nodes)  # checks the node set
        object.__setattr__(self, "history", check_history(owner, self.history))

    def force(self) -> np.ndarray:
        """The solid's nodal force vector at load factor 1."""
        s = self.solid
        nodes = np.asarray(self.nodes)
        if nodes.dtype == bool:
            nodes = np.flatnonzero(nodes)
        f = np.zeros(s.n_dofs)
        dofs = s.dofs.nodal_dofs[:, nodes]  # (dim, n)
        np.add.at(f, dofs, np.asarray(self.force_vector, dtype=float)[:, None])
        return f


@dataclass(frozen=True, eq=False)
class PressureLoad:
    """Pressure ``pressure`` (positive when it pushes into the body) on a named boundary,
    scaled by its history (by default the load factor).

    ``follower=False``: a dead load, per reference area along the reference outward
    normal, :math:`f = -\\int_\\Gamma p\\,n_0\\cdot v\\,dA`. ``follower=True``: per
    current area along the current normal, :math:`f = -\\int_\\gamma p\\,n\\cdot v\\,da`,
    with its load stiffness in the Newton tangent; finite-strain problems only (a linear
    problem has no deformed boundary to follow)."""

    solid: Solid
    boundary: str
    pressure: float
    history: Callable[[float], float] | None = None
    follower: bool = False

    def __post_init__(self) -> None:
        owner = f"PressureLoad on {self.boundary!r}"
        if not (isinstance(self.pressure, int | float | np.number) and np.isfinite(self.pressure)
                and not isinstance(self.pressure, bool)):  # fmt: skip
            raise ContactInputError(f"{owner} field 'pressure' = {self.pressure!r}: must be "
                                    "a finite number")  # fmt: skip
        if not isinstance(self.follower, bool):
            raise ContactInputError(f"{owner} field 'follower' = {self.follower!r}: allowed "
                                    "True, False")  # fmt: skip
        self.solid.boundary_facets(self.boundary)  # checks the name
        object.__setattr__(self, "history", check_history(owner, self.history))

    def force(self) -> np.ndarray:
        """The solid's nodal force vector at load factor 1 (zero for a follower load,
        which the discrete system evaluates on the current geometry)."""
        s = self.solid
        if self.follower:
            return np.zeros(s.n_dofs)
        p = float(self.pressure)
        fb = skfem.FacetBasis(s.mesh, s.element, facets=s.boundary_facets(self.boundary))

        @skfem.LinearForm
        def load(v, w):
            f = -p * sum(w.n[c] * v[c] for c in range(s.dim))
            return f * w.x[0] if s.axisymmetric else f

        return skfem.asm(load, fb)


#: The load types a ContactProblem takes.
LOADS = (TractionLoad, BodyForce, PointLoad, PressureLoad)
