"""Bulk solids: a scikit-fem mesh and vector basis with small-strain linear elasticity
or a finite-strain hyperelastic law.

The small-strain stiffness is the bilinear form

.. math:: a(u, v) = \\int_\\Omega \\lambda\\,\\mathrm{div}\\,u\\,\\mathrm{div}\\,v
          + 2\\mu\\,\\varepsilon(u) : \\varepsilon(v)\\,dx,

assembled once by ``skfem.asm`` (it does not change in small strain). A hyperelastic
material (:class:`~mortar_contact.material.NeoHookean`,
:class:`~mortar_contact.material.StVenantKirchhoff`) gives the solid a finite-strain bulk
(:meth:`Solid.hyperelastic`: internal force, tangent and energy at a displacement); its
:meth:`Solid.stiffness` is then the linearisation at u = 0, the same matrix.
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
    skfem.MeshTet1: skfem.ElementTetP1,
    skfem.MeshHex1: skfem.ElementHex1,
}
#: 3D elements whose stiffness the isoparametric kernel assembles (scalar elements)
_ISOPARAMETRIC_3D = (skfem.ElementTetP2, skfem.ElementHex2, skfem.ElementHexS2)
#: One-point rule at the centroid of the reference simplex (exact for constant gradients).
_CENTROID_RULE = {
    skfem.MeshTri1: (np.full((2, 1), 1.0 / 3.0), np.array([1.0 / 2.0])),
    skfem.MeshTet1: (np.full((3, 1), 1.0 / 4.0), np.array([1.0 / 6.0])),
}


def axisymmetric_elasticity(lam: float, mu: float) -> skfem.BilinearForm:
    r"""Small-strain elasticity of a body of revolution in the r–z plane (x = r, y = z),
    per radian:

    .. math:: a(u, v) = \int \big(\lambda\,\mathrm{tr}\,\varepsilon(u)\,
        \mathrm{tr}\,\varepsilon(v) + 2\mu\,\varepsilon(u):\varepsilon(v)\big)\,r\,dr\,dz,

    with the hoop strain :math:`\varepsilon_{\theta\theta} = u_r / r` beside the in-plane
    components, :math:`\mathrm{tr}\,\varepsilon = \partial_r u_r + \partial_z u_z + u_r/r`."""

    @skfem.BilinearForm
    def form(u, v, w):
        r = w.x[0]
        eu = 0.5 * (u.grad + u.grad.transpose(1, 0, 2, 3))
        ev = 0.5 * (v.grad + v.grad.transpose(1, 0, 2, 3))
        hu, hv = u[0] / r, v[0] / r
        tu = eu[0, 0] + eu[1, 1] + hu
        tv = ev[0, 0] + ev[1, 1] + hv
        inner = sum(eu[i, j] * ev[i, j] for i in range(2) for j in range(2)) + hu * hv
        return (lam * tu * tv + 2.0 * mu * inner) * r

    return form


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
        2D (``MeshTri``, ``MeshQuad``) or 3D (``MeshTet``, ``MeshHex``) mesh with named
        ``boundaries``.
    element : skfem.Element, optional
        Scalar element; wrapped in ``ElementVector``. Default: P1 / Q1 from the mesh type.
    material : ElasticMaterial, or E and nu
    axisymmetric : a 2D mesh in the r–z plane (x = r ≥ 0, y = z) of a body of revolution
        (:func:`axisymmetric_elasticity`): the stiffness, the loads and the contact
        integrals carry the radius, and every force (loads, reactions, contact forces) is
        per radian (2π times it is the total). The axis x = 0 needs u_r = 0 where the mesh
        touches it.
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
        axisymmetric: bool = False,
    ) -> None:
        if material is None:
            if E is None or nu is None:
                raise ContactInputError("Solid needs 'material' or both 'E' and 'nu'")
            material = ElasticMaterial(E=E, nu=nu)
        self.material = material
        self.name = name
        if mesh.dim() not in (2, 3):
            raise ContactInputError(
                f"Solid '{name}': mesh dimension {mesh.dim()} is not supported; allowed: 2, 3"
            )
        _check_finite(f"Solid '{name}' mesh coordinates", mesh.p)
        from mortar_contact.cells import check_cells

        check_cells(mesh, name)
        if not isinstance(axisymmetric, bool):
            raise ContactInputError(
                f"Solid '{name}' field 'axisymmetric' = {axisymmetric!r}: allowed True, False"
            )
        if axisymmetric:
            if mesh.dim() != 2:
                raise ContactInputError(
                    f"Solid '{name}' field 'axisymmetric' = True needs a 2D mesh in the r–z "
                    f"plane; the mesh is {mesh.dim()}D"
                )
            if getattr(material, "finite_strain", False):
                raise ContactInputError(
                    f"Solid '{name}' field 'axisymmetric' = True is small strain: allowed "
                    "material ElasticMaterial (or E and nu)"
                )
            r_min = float(mesh.p[0].min())
            if r_min < -1e-12 * max(float(np.abs(mesh.p).max()), 1.0):
                raise ContactInputError(
                    f"Solid '{name}' field 'axisymmetric' = True: the radius x must be >= 0; "
                    f"the mesh reaches x = {r_min:.3g}"
                )
        self.axisymmetric = axisymmetric
        if element is None:
            cls = _DEFAULT_ELEMENT.get(type(mesh))
            if cls is None:
                raise ContactInputError(
                    f"Solid '{name}': no default element for {type(mesh).__name__}; "
                    "pass 'element' (ElementTriP1, ElementTriP2, ElementQuad1, ElementTetP1, "
                    "ElementTetP2, ElementHex1)"
                )
            element = cls()
        if not isinstance(element, skfem.ElementVector):
            element = skfem.ElementVector(element)
        self.mesh = mesh
        self.element = element
        # Exact quadrature for grad-grad products on straight-sided cells: degree 2 (p - 1) on
        # simplices; on quads and hexahedra a tensor product rule exact to degree 2 p per
        # direction (p + 1 Gauss points), p the degree per direction (maxdeg / dim rounded
        # up: 1 for Q1, 2 for Q2 and the serendipity elements). scikit-fem's lowest simplex
        # rules have several points; constant gradients (P1) need only the centroid.
        deg = element.elem.maxdeg
        simplex = isinstance(mesh, skfem.MeshTri1 | skfem.MeshTet1)
        if axisymmetric:
            # the hoop term u_r v_r / r and the weight r: a rule above the grad-grad degree
            self._quadrature = {"intorder": 2 * deg}
        elif simplex and deg == 1:
            self._quadrature = {"quadrature": _CENTROID_RULE[type(mesh)]}
        elif simplex:
            self._quadrature = {"intorder": 2 * (deg - 1)}
        else:
            self._quadrature = {"intorder": 2 * (-(-deg // mesh.dim()))}
        # the DOF numbering of skfem's basis, without its quadrature data
        self.dofs = skfem.assembly.Dofs(mesh, element)
        self._basis: skfem.CellBasis | None = None
        self._K: sp.csr_matrix | None = None
        self._vertex_pairs: np.ndarray | None = None
        self._hyperelastic = None

    @property
    def basis(self) -> skfem.CellBasis:
        """scikit-fem basis of the solid (built on first use: the P1 tetrahedron and Q1
        hexahedron stiffness kernels need only the DOF numbering ``dofs``)."""
        if self._basis is None:
            self._basis = skfem.Basis(self.mesh, self.element, **self._quadrature)
        return self._basis

    def _rule(self) -> tuple[np.ndarray, np.ndarray]:
        """Points (dim, q) and weights (q) of the solid's rule on the reference element."""
        if "quadrature" in self._quadrature:
            return self._quadrature["quadrature"]
        from skfem.quadrature import get_quadrature

        return get_quadrature(self.element.elem.refdom, self._quadrature["intorder"])

    def dof_locations(self) -> np.ndarray:
        """(dim, n_dofs) coordinates of the DOFs (the basis ``doflocs``, without building
        the basis)."""
        d = self.dofs
        if d.facet_dofs.size or d.edge_dofs.size or d.interior_dofs.size:
            return self._dof_points()
        out = np.empty((self.dim, self.n_dofs))
        out[:, d.nodal_dofs] = self.mesh.p[:, None, :]
        return out

    def vertex_pairs(self) -> np.ndarray:
        """(2, n_pairs) the distinct pairs of mesh vertices that share an element (its
        edges, and on quadrilaterals and hexahedra its diagonals), built once."""
        if self._vertex_pairs is None:
            t = self.mesh.t
            a, b = np.triu_indices(t.shape[0], 1)
            lo = np.minimum(t[a], t[b]).ravel()
            hi = np.maximum(t[a], t[b]).ravel()
            # distinct keys by a sort (np.unique is ten times slower on such arrays here)
            key = np.sort(lo * np.int64(self.n_nodes) + hi)
            key = key[np.concatenate([[True], key[1:] != key[:-1]])]
            self._vertex_pairs = np.stack([key // self.n_nodes, key % self.n_nodes])
        return self._vertex_pairs

    @property
    def dim(self) -> int:
        """Spatial dimension (2 or 3)."""
        return int(self.mesh.dim())

    @property
    def n_dofs(self) -> int:
        return int(self.dofs.N)

    @property
    def n_nodes(self) -> int:
        return int(self.mesh.nvertices)

    @property
    def node_dofs(self) -> np.ndarray:
        """(n_nodes, dim) DOF indices of the mesh vertices (local to this solid)."""
        return self.dofs.nodal_dofs.T.copy()

    def field_nodes(self) -> tuple[np.ndarray, np.ndarray]:
        """``(X, dofs)``: every node of the displacement field, the mesh vertices first
        (in their order), then one per facet (edge in 2D) and one per element where the
        element has such DOFs (P2, Q2); ``X`` (n, dim) their coordinates (the DOF
        locations of the basis: edge midpoints on a straight-sided mesh), ``dofs`` (n,
        dim) their DOFs. For P1 / Q1 these are the vertices and :attr:`node_dofs`."""
        elem = self.element.elem
        if not (elem.facet_dofs or elem.interior_dofs or getattr(elem, "edge_dofs", 0)):
            # the vertices alone (no basis is built for them)
            return np.ascontiguousarray(self.mesh.p[:, : self.n_nodes].T), self.node_dofs
        groups = [self.dofs.nodal_dofs]
        for extra in (self.dofs.edge_dofs if self.dim == 3 else None, self.dofs.facet_dofs,
                      self.dofs.interior_dofs):  # fmt: skip
            if extra is not None and extra.size:
                if extra.shape[0] != self.dim:
                    raise ValueError(
                        f"Solid '{self.name}': {type(self.element.elem).__name__} has "
                        f"{extra.shape[0] // self.dim} DOFs per component on an entity; "
                        "field nodes need one"
                    )
                groups.append(extra)
        dofs = np.concatenate(groups, axis=1).T
        return np.ascontiguousarray(self._dof_points()[:, dofs[:, 0]].T), np.ascontiguousarray(dofs)

    def _dof_points(self) -> np.ndarray:
        """(dim, n_dofs) the location of every DOF (of its field node): the element's
        reference DOF locations mapped by the mesh's geometry, without a basis."""
        dim = self.dim
        x = self.mesh.mapping().F(np.asarray(self.element.elem.doflocs, dtype=float).T)
        ed = self.dofs.element_dofs  # (dim k, n): DOF of local node a, component i at dim a + i
        out = np.empty((dim, self.n_dofs))
        for i in range(dim):
            out[:, ed[i::dim].ravel()] = x.transpose(0, 2, 1).reshape(dim, -1)
        return out

    def stiffness(self) -> sp.csr_matrix:
        """Small-strain stiffness matrix (assembled once, then cached; P1 and P2 tetrahedra,
        Q1 and Q2 hexahedra by the kernels of :mod:`mortar_contact.elasticity`)."""
        if self._K is None:
            lam, mu = self.material.lame()
            if self.axisymmetric:
                self._K = skfem.asm(axisymmetric_elasticity(lam, mu), self.basis).tocsr()
            elif isinstance(self.mesh, skfem.MeshTet1) and isinstance(
                self.element.elem, skfem.ElementTetP1
            ):
                from mortar_contact.elasticity import tet4_stiffness

                self._K = tet4_stiffness(self.mesh, self.dofs.element_dofs, self.n_dofs, lam, mu)
            elif isinstance(self.mesh, skfem.MeshHex1) and isinstance(
                self.element.elem, skfem.ElementHex1
            ):
                from mortar_contact.elasticity import hex8_stiffness

                self._K = hex8_stiffness(self.mesh, self.dofs.element_dofs, self.n_dofs, lam, mu)
            elif self.dim == 3 and isinstance(self.element.elem, _ISOPARAMETRIC_3D):
                from mortar_contact.elasticity import isoparametric_stiffness

                X, W = self._rule()
                self._K = isoparametric_stiffness(self.mesh, self.element.elem,
                                                  self.dofs.element_dofs, self.n_dofs, lam,
                                                  mu, X, W)  # fmt: skip
            else:
                self._K = skfem.asm(linear_elasticity(lam, mu), self.basis).tocsr()
        return self._K

    @property
    def finite_strain(self) -> bool:
        """The material is hyperelastic (the bulk force is nonlinear in u)."""
        return bool(getattr(self.material, "finite_strain", False))

    def hyperelastic(self):
        """The finite-strain bulk of a hyperelastic material
        (:class:`~mortar_contact.hyperelasticity.HyperelasticBulk`, built on first use with
        the reference gradients and weights of the solid's basis); None for a linear one."""
        if not self.finite_strain:
            return None
        if self._hyperelastic is None:
            from mortar_contact.hyperelasticity import HyperelasticBulk

            scalar = skfem.CellBasis(self.mesh, self.element.elem, **self._quadrature)
            # (n_elements, n_points, n_shape_functions, dim) reference gradients
            dN = np.stack([phi[0].grad for phi in scalar.basis], axis=0).transpose(2, 3, 0, 1)
            lam, mu = self.material.lame()
            self._hyperelastic = HyperelasticBulk(self.material.law_code, lam, mu,
                                                  self.dofs.element_dofs, dN, scalar.dx,
                                                  self.n_dofs)  # fmt: skip
        return self._hyperelastic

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

    def _components(self, where: str, components: Sequence[int] | None) -> tuple[int, ...]:
        """Checked component tuple (None: all)."""
        allowed = tuple(range(self.dim))
        names = ", ".join(f"{k} ({'xyz'[k]})" for k in allowed)
        if components is None:
            return allowed
        if isinstance(components, int | np.integer) or not isinstance(
            components, Sequence | np.ndarray
        ):
            raise ContactInputError(
                f"DirichletBC on {where} field 'components' = {components!r}: must be a tuple "
                f"of components, e.g. ({components!r},); allowed {names}"
            )
        comps = tuple(components)
        for c in comps:
            if isinstance(c, bool) or c not in allowed:
                raise ContactInputError(
                    f"DirichletBC on {where} field 'components': {c!r}; allowed {names}"
                )
        return comps

    def boundary_dofs(self, boundary: str, components: Sequence[int] | None = None) -> np.ndarray:
        """DOFs (local) of a named boundary, for the given components (0 = x, 1 = y, 2 = z)."""
        comps = self._components(repr(boundary), components)
        facets = self.boundary_facets(boundary)
        view = self.dofs.get_facet_dofs(facets)
        return np.unique(np.concatenate([view.all(f"u^{c + 1}") for c in comps]))

    def node_set_dofs(
        self, nodes: np.ndarray, components: Sequence[int] | None = None
    ) -> np.ndarray:
        """DOFs (local) of the mesh vertices ``nodes`` for the given components."""
        comps = self._components(f"a node set of solid '{self.name}'", components)
        nodes = np.asarray(nodes)
        if nodes.dtype == bool:
            if nodes.shape != (self.n_nodes,):
                raise ContactInputError(
                    f"DirichletBC node mask of solid '{self.name}' has shape {nodes.shape}; "
                    f"must be ({self.n_nodes},), one entry per mesh vertex"
                )
            nodes = np.flatnonzero(nodes)
        if nodes.size == 0 or not np.issubdtype(nodes.dtype, np.integer):
            raise ContactInputError(
                f"DirichletBC node set of solid '{self.name}': {nodes!r}; must be a non-empty "
                "array of mesh vertex ids or a boolean mask over the vertices"
            )
        bad = (nodes < 0) | (nodes >= self.n_nodes)
        if bad.any():
            raise ContactInputError(
                f"DirichletBC node set of solid '{self.name}': vertex id {int(nodes[bad][0])} "
                f"is outside 0..{self.n_nodes - 1}"
            )
        return np.unique(self.dofs.nodal_dofs[list(comps)][:, nodes].ravel())
