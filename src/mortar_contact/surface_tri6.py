"""Quadratic (tri6) contact surfaces of 3D solids with P2 tetrahedra.

A boundary triangle of such a solid carries six nodes of the field: its three vertices
and the nodes of the DOFs of its three edges (the edge midpoints of a straight-sided
mesh), numbered as in :meth:`~mortar_contact.solid.Solid.field_nodes` (vertices first,
then one node per mesh edge). ``facets3`` holds them as ``(c0, c1, c2, m01, m12, m20)``,
counter-clockwise seen from outside the body; ``facets`` holds the four flat pieces of
each (:func:`~mortar_contact.conditions.mortar_quadratic3.piece_facets`), a tri3 surface
on which the search, the segmentation and the nodal normals of tri3 surfaces work
unchanged; the mortar integrals use the quadratic shape functions of ``facets3`` on each
piece (:mod:`mortar_contact.conditions.mortar_quadratic3`).
"""

from __future__ import annotations

import numpy as np

from mortar_contact.errors import ContactInputError
from mortar_contact.surface3d import Surface3D, outward_facets


class SurfaceTri6(Surface3D):
    """Named boundary of a 3D P2 solid as a tri6 contact surface (attributes of
    :class:`~mortar_contact.surface3d.Surface3D` on the pieces, and ``facets3``)."""

    family = "tri6"

    def __init__(self, solid, boundary: str) -> None:
        from mortar_contact.conditions.mortar_quadratic3 import piece_facets

        self.solid = solid
        self.boundary = boundary
        mesh = solid.mesh
        elem = solid.element.elem
        if mesh.facets.shape[0] != 3 or getattr(elem, "edge_dofs", 0) != 1 or elem.facet_dofs:
            raise ContactInputError(
                f"contact surface {boundary!r} of solid '{solid.name}': element "
                f"{type(elem).__name__} on {type(mesh).__name__}; a tri6 surface needs "
                "triangle facets with one DOF per edge and none per facet (ElementTetP2)"
            )
        facets = solid.boundary_facets(boundary)
        fn = outward_facets(solid, boundary, facets)
        # the mesh edge of each side (c0 c1), (c1 c2), (c2 c0) of the oriented facets
        edges = mesh.f2e[:, facets].T  # (n, 3) edge ids, in the mesh's order
        ends = np.sort(mesh.edges[:, edges], axis=0)  # (2, n, 3)
        mids = np.empty_like(fn)
        for k, (i, j) in enumerate(((0, 1), (1, 2), (2, 0))):
            side = np.sort(np.stack([fn[:, i], fn[:, j]]), axis=0)[:, :, None]
            hit = np.all(ends == side, axis=0)  # (n, 3)
            mids[:, k] = edges[np.arange(fn.shape[0]), np.argmax(hit, axis=1)]
        full = np.concatenate([fn, solid.n_nodes + mids], axis=1)
        nodes, inv = np.unique(full, return_inverse=True)
        self.nodes = nodes
        self.facets3 = inv.reshape(full.shape)
        self.facets = piece_facets(self.facets3, "tri6")[0]
        self.facet_ids = facets
        self.facet_type = "tri3"
        self._check_orientation()

    def tributary_areas(self, x: np.ndarray) -> np.ndarray:
        """:math:`\\int \\tilde N_j` of the transformed slave basis (mortar_quadratic3):
        :math:`2\\alpha A/3` at each corner, :math:`(1 - 2\\alpha) A/3` at each edge node,
        with A the area of the facet's pieces."""
        from mortar_contact.conditions.mortar_quadratic3 import ALPHA

        area = self.facet_areas(x).reshape(-1, 4).sum(axis=1)
        w = np.zeros(self.n_nodes)
        for k in range(6):
            share = 2 * ALPHA / 3 if k < 3 else (1 - 2 * ALPHA) / 3
            np.add.at(w, self.facets3[:, k], share * area)
        return w
