"""Checks of a solid's cells before anything is assembled: flat and folded elements.

scikit-fem integrates with :math:`|\\det J|`, so the vertex order of a cell does not
matter, but two defects make a stiffness matrix silently wrong or singular:

* a **flat** cell (zero area or volume, up to round-off of its size): its Jacobian is
  singular and its gradients are infinite;
* a **folded** cell, one that overlaps its neighbour across a shared facet (a vertex
  dragged across the opposite facet): both cells then lie on the same side of the facet,
  the mesh covers part of the body twice, and the stiffness is that of another body.
  Quadrilaterals and hexahedra are also folded when the Jacobian changes sign between
  their corners (a re-entrant corner).
"""

from __future__ import annotations

import numpy as np

from mortar_contact.errors import ContactInputError

#: A cell whose measure is below this times its diameter to the power dim is flat.
FLAT = 1e-12


def _corner_dets(p: np.ndarray, t: np.ndarray, kind: str) -> np.ndarray:
    """(n_corners, n_cells) Jacobian determinants at the corners of the linear map of each
    cell (one per cell for simplices)."""
    x = p[:, t]  # (dim, n_vertices, n_cells)
    if kind == "tri":
        a, b = x[:, 1] - x[:, 0], x[:, 2] - x[:, 0]
        return (a[0] * b[1] - a[1] * b[0])[None]
    if kind == "tet":
        J = np.stack([x[:, 1] - x[:, 0], x[:, 2] - x[:, 0], x[:, 3] - x[:, 0]], axis=0)
        return np.linalg.det(J.transpose(2, 1, 0))[None]
    if kind == "quad":  # vertices in cyclic order
        out = []
        for i in range(4):
            a, b = x[:, (i + 1) % 4] - x[:, i], x[:, (i - 1) % 4] - x[:, i]
            out.append(a[0] * b[1] - a[1] * b[0])
        return np.stack(out)
    # hexahedra: the reference corners of scikit-fem's vertex order; the Jacobian of the
    # trilinear map at a corner has the columns s_k (x[n_k] - x[c]), n_k the neighbour
    # along reference axis k and s_k = -1 where the corner is at the far end of that axis
    ref = np.array([[0, 0, 0], [0, 1, 0], [1, 0, 0], [0, 0, 1],
                    [1, 1, 0], [0, 1, 1], [1, 0, 1], [1, 1, 1]])  # fmt: skip
    out = []
    for c in range(8):
        cols = []
        for k in range(3):
            target = ref[c].copy()
            target[k] = 1 - target[k]
            nb = int(np.flatnonzero((ref == target).all(axis=1))[0])
            sign = 1.0 if ref[c, k] == 0 else -1.0
            cols.append(sign * (x[:, nb] - x[:, c]))
        J = np.stack(cols, axis=0)  # (3 columns, dim, n_cells)
        out.append(np.linalg.det(J.transpose(2, 1, 0)))
    return np.stack(out)


def _kind(mesh) -> str | None:
    import skfem

    for cls, kind in ((skfem.MeshTri, "tri"), (skfem.MeshTet, "tet"),
                      (skfem.MeshQuad, "quad"), (skfem.MeshHex, "hex")):  # fmt: skip
        if isinstance(mesh, cls):
            return kind
    return None


def check_cells(mesh, name: str) -> None:
    """Refuse a mesh with a flat or a folded cell (:mod:`mortar_contact.cells`), naming
    the first such cell, its vertices and its measure."""
    kind = _kind(mesh)
    if kind is None:
        return
    nv = {"tri": 3, "tet": 4, "quad": 4, "hex": 8}[kind]
    p, t = mesh.p, mesh.t[:nv]
    dim = p.shape[0]
    x = p[:, t]
    centre = x.mean(axis=1)  # (dim, n_cells)
    diam = 2.0 * np.sqrt(np.max(np.sum((x - centre[:, None]) ** 2, axis=0), axis=0))
    dets = _corner_dets(p, t, kind)
    flat = np.min(np.abs(dets), axis=0) <= FLAT * diam**dim
    if flat.any():
        e = int(np.flatnonzero(flat)[0])
        raise ContactInputError(
            f"Solid '{name}': cell {e} (vertices {t[:, e].tolist()}) is flat: its "
            f"{'area' if dim == 2 else 'volume'} is {float(np.min(np.abs(dets[:, e]))):.3g} "
            f"for a size of {float(diam[e]):.3g}; every cell needs a positive measure"
        )
    mixed = (dets.min(axis=0) < 0) & (dets.max(axis=0) > 0)
    if mixed.any():
        e = int(np.flatnonzero(mixed)[0])
        raise ContactInputError(
            f"Solid '{name}': cell {e} (vertices {t[:, e].tolist()}) is folded: its "
            "Jacobian changes sign between its corners (a re-entrant corner)"
        )
    # across every interior facet the two cells lie on opposite sides
    f2t = mesh.f2t
    inner = np.flatnonzero(f2t[1] >= 0)
    if inner.size == 0:
        return
    fv = mesh.facets[:, inner]
    c0 = centre[:, f2t[0, inner]]
    c1 = centre[:, f2t[1, inner]]
    xf = p[:, fv]  # (dim, n_facet_vertices, n_facets); scikit-fem sorts them by index
    a = xf.mean(axis=1)
    if dim == 2:
        d = xf[:, 1] - xf[:, 0]
        n = np.stack([-d[1], d[0]])
    elif fv.shape[0] == 3:
        n = np.cross(xf[:, 1] - xf[:, 0], xf[:, 2] - xf[:, 0], axis=0)
    else:
        # a quadrilateral facet, possibly warped, its vertices in index order: its
        # diagonals are the pairing whose midpoints lie closest (they coincide on a
        # parallelogram), and their cross product is its mean normal
        pairings = ((0, 1, 2, 3), (0, 2, 1, 3), (0, 3, 1, 2))
        gaps = np.stack([np.linalg.norm(xf[:, i] + xf[:, j] - xf[:, k] - xf[:, m], axis=0)
                         for i, j, k, m in pairings])  # fmt: skip
        best = np.argmin(gaps, axis=0)
        n = np.zeros_like(a)
        for q, (i, j, k, m) in enumerate(pairings):
            sel = best == q
            n[:, sel] = np.cross(xf[:, j, sel] - xf[:, i, sel], xf[:, m, sel] - xf[:, k, sel],
                                 axis=0)  # fmt: skip
    s0 = np.einsum("ij,ij->j", n, c0 - a)
    s1 = np.einsum("ij,ij->j", n, c1 - a)
    same = s0 * s1 > 0
    if same.any():
        k = int(np.flatnonzero(same)[0])
        e0, e1 = int(f2t[0, inner[k]]), int(f2t[1, inner[k]])
        raise ContactInputError(
            f"Solid '{name}': cells {e0} and {e1} lie on the same side of their shared "
            f"facet (vertices {fv[:, k].tolist()}): a cell is folded over its neighbour "
            "(a vertex moved across the opposite facet)"
        )
