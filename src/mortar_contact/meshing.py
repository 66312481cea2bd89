"""Built-in structured meshes for the benchmarks (no external mesher needed).

``hertz2d_meshes`` builds the Hertz half model of ``benchmarks/hertz2d/SPEC.md``: the
quarter disc (centre (0, R)) as a Coons patch graded towards the contact point, and the
block [0, 40] x [-40, 0] as a graded tensor grid. The size is ``h_c`` up to distance 4 from
the origin, then grows linearly to 3 at distance 20 (the grading of the shared meshes).
``cylinder_pair_meshes`` builds two such quarter discs touching at the origin, the second
one mirrored below (centre (0, -R2)).
"""

from __future__ import annotations

import numpy as np
import skfem


def graded_points(length: float, h_c: float, r_fine: float = 4.0, r_coarse: float = 20.0,
                  h_max: float = 3.0) -> np.ndarray:  # fmt: skip
    """Points 0 .. length whose spacing is h_c up to r_fine, growing to h_max at r_coarse."""

    def size(r):
        if r <= r_fine:
            return h_c
        if r >= r_coarse:
            return h_max
        return h_c + (h_max - h_c) * (r - r_fine) / (r_coarse - r_fine)

    pts = [0.0]
    while pts[-1] < length:
        pts.append(pts[-1] + size(pts[-1]))
    pts = np.asarray(pts)
    return pts * (length / pts[-1])


def _coons_quarter_disc(R: float, h_c: float) -> tuple[np.ndarray, np.ndarray]:
    """Structured quads on {x >= 0, x^2 + (y - R)^2 <= R^2, y <= R}, fine at the origin."""
    arc = R * np.pi / 4
    s = graded_points(arc, h_c) / arc  # along the lower arc, from the origin
    t = graded_points(R, h_c) / R  # along the symmetry edge, from the origin

    def arc_pt(theta):
        return np.stack([R * np.cos(theta), R + R * np.sin(theta)], axis=-1)

    bottom = arc_pt(-np.pi / 2 + s * np.pi / 4)
    right = arc_pt(-np.pi / 4 + t * np.pi / 4)
    left = np.stack([0 * t, t * R], axis=-1)
    top = np.stack([s * R, 0 * s + R], axis=-1)
    p00, p10, p01, p11 = bottom[0], bottom[-1], top[0], top[-1]
    S, T = np.meshgrid(s, t, indexing="ij")
    P = (
        (1 - T)[..., None] * bottom[:, None, :]
        + T[..., None] * top[:, None, :]
        + (1 - S)[..., None] * left[None, :, :]
        + S[..., None] * right[None, :, :]
        - ((1 - S) * (1 - T))[..., None] * p00
        - (S * (1 - T))[..., None] * p10
        - ((1 - S) * T)[..., None] * p01
        - (S * T)[..., None] * p11
    )
    ns, nt = len(s), len(t)
    idx = np.arange(ns * nt).reshape(ns, nt)
    q = np.stack(
        [idx[:-1, :-1].ravel(), idx[1:, :-1].ravel(), idx[1:, 1:].ravel(), idx[:-1, 1:].ravel()]
    )
    return P.reshape(-1, 2).T.copy(), q


def _quarter_disc_mesh(R: float, h_c: float, quad: bool, mirror: bool, names: tuple[str, str, str]):
    """Quarter disc of radius R touching the origin, graded towards it: centre (0, R), or
    (0, -R) when ``mirror``. ``names`` = (flat cut through the centre, symmetry edge x = 0,
    arc)."""
    p, q = _coons_quarter_disc(R, h_c)
    if mirror:
        p = p * np.array([[1.0], [-1.0]])
        q = q[::-1].copy()  # reversed node order keeps det J > 0
    m = skfem.MeshQuad1(p, q)
    if not quad:
        m = m.to_meshtri()
    yc = -R if mirror else R
    tol = 1e-9 * R
    flat, sym, arc = names
    return m.with_boundaries(
        {
            flat: lambda x: np.abs(x[1] - yc) < tol,
            sym: lambda x: np.abs(x[0]) < tol,
            arc: lambda x: (np.abs(x[1] - yc) > tol) & (np.abs(x[0]) > tol),
        },
        boundaries_only=True,
    )


def hertz2d_meshes(h_c: float, R: float = 10.0, quad: bool = False, block: float = 40.0):
    """(cylinder mesh, block mesh) with the boundary names of the shared benchmark; the
    block is [0, ``block``] x [-``block``, 0] (40 in the benchmark)."""
    if not (np.isfinite(block) and block > 10.0):
        raise ValueError(f"block = {block!r}: the block edge must be a finite number > 10")
    W = float(block)
    cyl = _quarter_disc_mesh(R, h_c, quad, False, ("cyl_top", "cyl_sym", "cyl_contact"))
    xb = graded_points(W, h_c)
    # a node at x = 5, the end of block_contact
    xb = np.sort(np.append(xb[np.abs(xb - 5.0) > 0.3 * h_c], 5.0))
    yb = -graded_points(W, h_c)[::-1]
    block = skfem.MeshQuad.init_tensor(xb, yb)
    if not quad:
        block = block.to_meshtri()
    tol = 1e-9 * R
    block = block.with_boundaries(
        {
            "block_contact": lambda x: (np.abs(x[1]) < tol) & (x[0] < 5.0),
            "block_top_free": lambda x: (np.abs(x[1]) < tol) & (x[0] > 5.0),
            "block_sym": lambda x: np.abs(x[0]) < tol,
            "block_bottom": lambda x: np.abs(x[1] + W) < tol,
            "block_right": lambda x: np.abs(x[0] - W) < tol,
        },
        boundaries_only=True,
    )
    return cyl, block


def cylinder_pair_meshes(h_c: float, R1: float = 10.0, R2: float = 20.0, quad: bool = False):
    """(upper, lower) quarter discs of radii R1 (centre (0, R1)) and R2 (centre (0, -R2)).

    Boundaries: upper ``cyl_top`` (y = R1), ``cyl_sym`` (x = 0), ``cyl_contact`` (arc);
    lower ``low_bottom`` (y = -R2), ``low_sym`` (x = 0), ``low_contact`` (arc).
    """
    upper = _quarter_disc_mesh(R1, h_c, quad, False, ("cyl_top", "cyl_sym", "cyl_contact"))
    lower = _quarter_disc_mesh(R2, h_c, quad, True, ("low_bottom", "low_sym", "low_contact"))
    return upper, lower


#: vertex order of a mirrored element that keeps its orientation: triangles and
#: tetrahedra swap two vertices, quadrilaterals reverse their cycle, scikit-fem's
#: hexahedra exchange the corners (0, b, c) and (1, b, c) of their reference cube
_MIRROR_ORDER = {
    ("tri", 3): [0, 2, 1], ("quad", 4): [0, 3, 2, 1], ("tet", 4): [0, 2, 1, 3],
    ("hex", 8): [3, 5, 6, 0, 7, 1, 2, 4],
}  # fmt: skip


def mirrored(mesh, drop: tuple[str, ...] = ()):
    """The ``mesh`` (2D or 3D) and its mirror image about x = 0 as one mesh (a half
    model made full): the nodes on x = 0 are shared, the mirrored elements keep their
    orientation, and every named boundary and subdomain holds its facets or elements on
    both sides, except the boundaries in ``drop`` (the symmetry plane, now interior)."""
    p, t = mesh.p, mesh.t
    scale = float(np.abs(p).max())
    on = np.abs(p[0]) <= 1e-12 * scale
    n = p.shape[1]
    image = np.arange(n)
    image[~on] = n + np.arange(int((~on).sum()))
    q = p[:, ~on].copy()
    q[0] *= -1.0
    kind = "hex" if t.shape[0] == 8 else ("quad" if p.shape[0] == 2 and t.shape[0] == 4
                                          else ("tet" if p.shape[0] == 3 else "tri"))  # fmt: skip
    order = _MIRROR_ORDER[(kind, t.shape[0])]
    full = type(mesh)(np.hstack([p, q]), np.hstack([t, image[t][order]]))
    index = {tuple(f): i for i, f in enumerate(np.sort(full.facets, axis=0).T.tolist())}

    def facet_ids(nodes: np.ndarray) -> np.ndarray:
        return np.array([index[tuple(f)] for f in np.sort(nodes, axis=0).T.tolist()],
                        dtype=np.int64)  # fmt: skip

    boundaries = {}
    for name, facets in (mesh.boundaries or {}).items():
        if name in drop:
            continue
        nodes = mesh.facets[:, facets]
        boundaries[name] = np.unique(np.concatenate([facet_ids(nodes), facet_ids(image[nodes])]))
    if mesh.subdomains:
        full = full.with_subdomains({
            name: np.concatenate([e, e + t.shape[1]]) for name, e in mesh.subdomains.items()
        })  # fmt: skip
    return full.with_boundaries(boundaries)
