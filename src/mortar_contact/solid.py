"""Bulk solids: a scikit-fem mesh and vector basis with small-strain linear elasticity.

The stiffness is the bilinear form

.. math:: a(u, v) = \\int_\\Omega \\lambda\\,\\mathrm{div}\\,u\\,\\mathrm{div}\\,v
          + 2\\mu\\,\\varepsilon(u) : \\varepsilon(v)\\,dx,

assembled once by ``skfem.asm`` (it does not change in small strain).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import scipy.sparse as sp
import skfem
from skfem.models.elasticity import linear_elasticity

from mortar_contact.errors import ContactInputError
from mortar_contact.material import ElasticMaterial

_DEFAULT_ELEMENT = {
    skfem.MeshTri1: skfem.ElementTriP1,
    skfem.MeshQuad1: skfem.ElementQuad1,
}


def _check_finite(name: str, a: np.ndarray) -> None:
    bad = ~np.isfinite(a)
    if bad.any():
        idx = np.argwhere(bad)[0]
        raise ContactInputError(
            f"{name} contains a non-finite value ({a[tuple(idx)]!r}) at index {tuple(idx)}: "
            "coordinates and loads must be finite"
        )


class Solid:
    """One elastic solid (it may hold several bodies as unconnected parts of one mesh).

    Parameters
    ----------
    mesh : skfem.Mesh
        2D mesh (``MeshTri`` or ``MeshQuad``) with named ``boundaries``.
    element : skfem.Element, optional
        Scalar element; wrapped in ``ElementVector``. Default: P1 / Q1 from the mesh type.
    material : ElasticMaterial, or E and nu
    """

    def __init__(
        self,
        mesh: skfem.Mesh,
        element: skfem.Element | None = None,
        material: ElasticMaterial | None = None,
        *,
        E: float | None = None,
        nu: float | None = None,
        name: str = "solid",
    ) -> None:
        if material is None:
            if E is None or nu is None:
                raise ContactInputError("Solid needs 'material' or both 'E' and 'nu'")
            material = ElasticMaterial(E=E, nu=nu)
        self.material = material
        self.name = name
        if mesh.dim() != 2:
            raise ContactInputError(
                f"Solid '{name}': mesh dimension {mesh.dim()} is not supported here; allowed: 2"
            )
        _check_finite(f"Solid '{name}' mesh coordinates", mesh.p)
        if element is None:
            cls = _DEFAULT_ELEMENT.get(type(mesh))
            if cls is None:
                raise ContactInputError(
                    f"Solid '{name}': no default element for {type(mesh).__name__}; "
                    "pass 'element' (ElementTriP1, ElementTriP2, ElementQuad1)"
                )
            element = cls()
        if not isinstance(element, skfem.ElementVector):
            element = skfem.ElementVector(element)
        self.mesh = mesh
        self.element = element
        # Exact quadrature for grad-grad products: degree 2 (p - 1) on simplices; on quads the
        # rule is a tensor product, so the per-direction degree 2 (maxdeg / 2) is enough.
        # scikit-fem's lowest triangle rule has three points; constant gradients (P1) need
        # only the centroid.
        deg = element.elem.maxdeg
        if isinstance(mesh, skfem.MeshTri1) and deg == 1:
            centroid = (np.array([[1.0 / 3.0], [1.0 / 3.0]]), np.array([0.5]))
            self.basis = skfem.Basis(mesh, element, quadrature=centroid)
        else:
            intorder = 2 * (deg - 1) if isinstance(mesh, skfem.MeshTri1) else deg
            self.basis = skfem.Basis(mesh, element, intorder=intorder)
        self._K: sp.csr_matrix | None = None

    @property
    def n_dofs(self) -> int:
        return int(self.basis.N)

    @property
    def n_nodes(self) -> int:
        return int(self.mesh.p.shape[1])

    @property
    def node_dofs(self) -> np.ndarray:
        """(n_nodes, 2) DOF indices of the mesh vertices (local to this solid)."""
        return self.basis.nodal_dofs.T.copy()

    def stiffness(self) -> sp.csr_matrix:
        """Small-strain stiffness matrix (assembled once, then cached)."""
        if self._K is None:
            lam, mu = self.material.lame()
            self._K = skfem.asm(linear_elasticity(lam, mu), self.basis).tocsr()
        return self._K

    def boundary_facets(self, boundary: str) -> np.ndarray:
        """Facet indices of a named boundary; clear error when it is missing or empty."""
        b = self.mesh.boundaries or {}
        if boundary not in b:
            raise ContactInputError(
                f"boundary {boundary!r} not found in solid '{self.name}'; available: {sorted(b)}"
            )
        f = np.asarray(b[boundary])
        if f.size == 0:
            raise ContactInputError(f"boundary {boundary!r} of solid '{self.name}' has no facets")
        return f

    def boundary_dofs(self, boundary: str, components: Sequence[int] | None = None) -> np.ndarray:
        """DOFs (local) of a named boundary, for the given components (0 = x, 1 = y)."""
        facets = self.boundary_facets(boundary)
        comps = (0, 1) if components is None else tuple(components)
        for c in comps:
            if c not in (0, 1):
                raise ContactInputError(f"component {c!r}: allowed 0 (x) or 1 (y)")
        view = self.basis.get_dofs(facets)
        return np.unique(np.concatenate([view.all(f"u^{c + 1}") for c in comps]))
