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


def _coons_quarter_disc(R: float, h_c: float,
                        r_fine: float = 4.0) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Structured quads on {x >= 0, x^2 + (y - R)^2 <= R^2, y <= R}, fine at the origin
    (spacing h_c up to ``r_fine`` from it)."""
    arc = R * np.pi / 4
    s = graded_points(arc, h_c, r_fine) / arc  # along the lower arc, from the origin
    t = graded_points(R, h_c, r_fine) / R  # along the symmetry edge, from the origin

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


def _quarter_disc_mesh(R: float, h_c: float, quad: bool, mirror: bool, names: tuple[str, str, str],
                       r_fine: float = 4.0):  # fmt: skip
    """Quarter disc of radius R touching the origin, graded towards it: centre (0, R), or
    (0, -R) when ``mirror``. ``names`` = (flat cut through the centre, symmetry edge x = 0,
    arc)."""
    p, q = _coons_quarter_disc(R, h_c, r_fine)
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


def hertz2d_meshes(h_c: float, R: float = 10.0, quad: bool = False, block: float = 40.0,
                   r_fine: float = 4.0):  # fmt: skip
    """(cylinder mesh, block mesh) with the boundary names of the shared benchmark; the
    block is [0, ``block``] x [-``block``, 0] (40 in the benchmark). Both bodies have the
    spacing ``h_c`` up to ``r_fine`` from the first contact point, growing to 3 at 20."""
    if not (np.isfinite(block) and block > 10.0):
        raise ValueError(f"block = {block!r}: the block edge must be a finite number > 10")
    W = float(block)
    cyl = _quarter_disc_mesh(R, h_c, quad, False, ("cyl_top", "cyl_sym", "cyl_contact"), r_fine)
    xb = graded_points(W, h_c, r_fine)
    # a node at x = 5, the end of block_contact
    xb = np.sort(np.append(xb[np.abs(xb - 5.0) > 0.3 * h_c], 5.0))
    yb = -graded_points(W, h_c, r_fine)[::-1]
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


#: ironing2d mesh sizes per level: (slab top h_s, die arc h_d, slab bottom H_s); level 1
#: has the sizes of the shared ironing2d_L1 mesh, every level halves them
IRONING2D_LEVEL1 = (0.1, 0.075, 0.5)


def _alternating_triangles(m: skfem.MeshQuad1, x_lines: np.ndarray, y_lines: np.ndarray):
    """The quads of a tensor grid split into triangles whose diagonals alternate in a
    checkerboard (mirror symmetric about every second grid line, unlike one diagonal
    direction everywhere, which biases a sliding contact)."""
    centre = m.p[:, m.t].mean(axis=1)
    i = np.searchsorted(x_lines, centre[0])
    j = np.searchsorted(y_lines, centre[1])
    q = m.t
    even = (i + j) % 2 == 0
    t = np.hstack([np.where(even, q[[0, 1, 2]], q[[0, 1, 3]]),
                   np.where(even, q[[0, 2, 3]], q[[1, 2, 3]])])  # fmt: skip
    a, b, c = m.p[:, t[0]], m.p[:, t[1]], m.p[:, t[2]]
    det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    return skfem.MeshTri1(m.p, np.ascontiguousarray(np.where(det > 0, t, t[[0, 2, 1]])))


def _die_points(h: float) -> np.ndarray:
    """Points of the ironing die (the half disc of radius 1 centred at (2, 5) below y = 5
    and the block [1, 3] x [5, 6]), mirror symmetric about x = 2: the arc split into
    ``round(pi / (2 h))`` equal arcs per quarter, rings of spacing ~h inside it, and a
    lattice in the block with h on its edges."""
    n_q = max(int(round(np.pi / (2.0 * h))), 2)
    pts = []
    r = 1.0
    while r > 0.5 * h:
        n = max(int(round(n_q * r)), 1)
        theta = np.pi + np.pi * np.arange(2 * n + 1) / (2 * n)
        ring = np.stack([2.0 + r * np.cos(theta), 5.0 + r * np.sin(theta)])
        if r < 1.0:
            ring = ring[:, 1:-1]  # the ends of the inner rings lie on the block's bottom
        pts.append(ring)
        r -= h * (1.0 if r < 1.0 else 1.0)
    pts.append(np.array([[2.0], [5.0]]))
    n_x = 2 * max(int(round(1.0 / h)), 1)  # (even: a column of points on the axis x = 2)
    n_y = max(int(round(1.0 / h)), 1)
    X, Y = np.meshgrid(np.linspace(1.0, 3.0, n_x + 1), np.linspace(5.0, 6.0, n_y + 1)[1:])
    pts.append(np.stack([X.ravel(), Y.ravel()]))
    # the diameter y = 5, between the arc's ends
    pts.append(np.stack([np.linspace(1.0, 3.0, n_x + 1)[1:-1], np.full(n_x - 1, 5.0)]))
    p = np.hstack(pts)
    # no two points closer than h / 3 (the ring ends and the diameter's points)
    keep = np.ones(p.shape[1], dtype=bool)
    from scipy.spatial import cKDTree

    for a, b in sorted(cKDTree(p.T).query_pairs(h / 3.0)):
        if keep[a] and keep[b]:
            keep[b] = False
    return p[:, keep]


def ironing2d_meshes(level: int = 1, quad: bool = False, length: float = 12.0):
    """(die mesh, slab mesh) of the ironing benchmark (``benchmarks/ironing2d/SPEC.md``)
    with its boundary names: the slab [0, 12] x [0, 4] (``slab_contact`` y = 4,
    ``slab_bottom``, ``slab_left``, ``slab_right``), the die the half disc of radius 1
    centred at (2, 5) joined to the block [1, 3] x [5, 6] (``die_contact`` the arc,
    ``die_top`` y = 6, ``die_sides``). Level 1 has the sizes of the shared L1 mesh (slab
    top 0.1, die arc 0.075, slab bottom 0.5); each level halves them. The die is the
    Delaunay triangulation of rings of points inside its arc and a lattice in its block
    (the region is convex); the slab a tensor grid graded from its top, split into
    triangles with alternating diagonals, or Q1 quads with ``quad`` (the die stays P1).
    ``length``: the slab's length instead of the SPEC's 12 (a study of its end)."""
    from scipy.spatial import Delaunay

    if not (isinstance(level, int | np.integer) and level >= 1):
        raise ValueError(f"level = {level!r}: must be an integer >= 1")
    scale = 0.5 ** (int(level) - 1)
    h_s, h_d, H_s = (scale * v for v in IRONING2D_LEVEL1)
    # the left half (convex too) triangulated and mirrored: an exactly symmetric die
    p = _die_points(h_d)
    p = p[:, p[0] <= 2.0 + 1e-12] - np.array([[2.0], [0.0]])
    p[0, np.abs(p[0]) < 1e-12] = 0.0
    t = Delaunay(p.T).simplices.T
    a, b, c = p[:, t[0]], p[:, t[1]], p[:, t[2]]
    det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    t = t[:, np.abs(det) > 1e-10 * h_d**2]  # (collinear points on the block's edges)
    half = skfem.MeshTri1(p, np.ascontiguousarray(t))
    die = mirrored(half)
    die = skfem.MeshTri1(die.p + np.array([[2.0], [0.0]]), die.t)
    if not (np.isfinite(length) and length > 3.0):
        raise ValueError(f"length = {length!r}: the slab must be longer than 3 (the die)")
    xs = np.linspace(0.0, length, int(round(length / h_s)) + 1)
    ys = 4.0 - graded_points(4.0, h_s, r_fine=1.0, r_coarse=4.0, h_max=H_s)[::-1]
    slab = skfem.MeshQuad1.init_tensor(xs, ys)
    if not quad:
        slab = _alternating_triangles(slab, xs, ys)
    tol = 1e-9
    die = die.with_boundaries({
        "die_contact": lambda x: x[1] < 5.0 - tol,
        "die_top": lambda x: x[1] > 6.0 - tol,
        "die_sides": lambda x: (x[1] > 5.0 - tol) & (np.abs(x[0] - 2.0) > 1.0 - tol),
    }, boundaries_only=True)  # fmt: skip
    slab = slab.with_boundaries({
        "slab_contact": lambda x: x[1] > 4.0 - tol,
        "slab_bottom": lambda x: x[1] < tol,
        "slab_left": lambda x: x[0] < tol,
        "slab_right": lambda x: x[0] > length - tol,
    }, boundaries_only=True)  # fmt: skip
    return die, slab


def second_order(mesh, arc: str | None = None, centre=None, radius: float | None = None):
    """The second-order mesh of a linear triangle, tetrahedron or hexahedron mesh
    (``skfem.MeshTri2``, ``skfem.MeshTet2``, ``skfem.MeshHex2``): its edge midpoints (and,
    for hexahedra, the facet and cell centres) as the second-order nodes, those on the
    boundary ``arc`` moved radially onto the circle (2D) or sphere (3D) of ``centre`` and
    ``radius`` (a curved body meshed with straight edges gets its curved boundary back).
    The boundaries keep their names and facets."""
    hexes = isinstance(mesh, skfem.MeshHex1)
    if isinstance(mesh, skfem.MeshTri1):
        ends, cls = mesh.facets, skfem.MeshTri2
    elif isinstance(mesh, skfem.MeshTet1):
        ends, cls = mesh.edges, skfem.MeshTet2
    elif hexes:
        ends, cls = mesh.edges, skfem.MeshHex2
    else:
        raise ValueError(
            f"second_order: a MeshTri1, MeshTet1 or MeshHex1 is needed, not {type(mesh).__name__}"
        )
    mid = 0.5 * (mesh.p[:, ends[0]] + mesh.p[:, ends[1]])
    extra = []  # hexahedra: facet and cell centres
    if hexes:
        extra = [mesh.p[:, mesh.facets].mean(axis=1), mesh.p[:, mesh.t].mean(axis=1)]
    if arc is not None:
        if radius is None or centre is None or not radius > 0:
            raise ValueError(f"second_order: arc {arc!r} needs a centre and a radius > 0")
        facets = mesh.boundaries[arc]
        c = np.asarray(centre, dtype=float)[:, None]

        def onto(points, ids):
            d = points[:, ids] - c
            points[:, ids] = c + radius * d / np.linalg.norm(d, axis=0)

        # 2D: the boundary's facets are its edges; 3D: the edges of its facets
        onto(mid, facets if cls is skfem.MeshTri2 else np.unique(mesh.f2e[:, facets]))
        if hexes:
            onto(extra[0], facets)
    out = cls(np.concatenate([mesh.p, mid, *extra], axis=1), mesh.t,
              _boundaries=dict(mesh.boundaries or {}))  # fmt: skip
    same = np.array_equal(out.facets, mesh.facets) and (
        cls is skfem.MeshTri2 or np.array_equal(out.edges, mesh.edges)
    )
    if not same:  # the midpoints follow the edges
        raise RuntimeError("second_order: the edges of the two meshes differ")
    return out


#: the vertex pair of every high-order node of meshio's quadratic cells (VTK order)
_HIGH_ORDER_EDGES = {
    "tetra10": ((0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)),
    "triangle6": ((0, 1), (1, 2), (0, 2)),
}


def read_second_order(path: str):
    """A gmsh file of second-order simplices (10-node tetrahedra with 6-node triangle
    facets, or 6-node triangles with 3-node line facets) as a ``skfem.MeshTet2`` /
    ``skfem.MeshTri2``: the cells' corners are its vertices, the edge nodes where gmsh put
    them (on the geometry of a curved boundary), the physical groups of the facets its
    named boundaries and those of the cells its subdomains. Needs meshio."""
    import contextlib
    import io as _io

    with contextlib.redirect_stdout(_io.StringIO()):
        import meshio

        msh = meshio.read(path)
    kinds = {c.type for c in msh.cells}
    if "tetra10" in kinds:
        cell, facet, base_cls, cls = "tetra10", "triangle6", skfem.MeshTet1, skfem.MeshTet2
    else:
        cell, facet, base_cls, cls = "triangle6", "line3", skfem.MeshTri1, skfem.MeshTri2
    if cell not in kinds:
        raise ValueError(
            f"read_second_order: {path!r} has cells {sorted(kinds)}; a second-order mesh "
            "has tetra10 or triangle6 cells"
        )
    physical = msh.cell_data.get("gmsh:physical")
    blocks = [(c, None if physical is None else physical[k]) for k, c in enumerate(msh.cells)]
    cells = np.concatenate([c.data for c, _ in blocks if c.type == cell])
    dim = 3 if cell == "tetra10" else 2
    nc = dim + 1
    vertices, corner = np.unique(cells[:, :nc], return_inverse=True)
    corner = corner.reshape(-1, nc)
    base = base_cls(np.ascontiguousarray(msh.points[vertices, :dim].T), corner.T)
    edges = base.edges if dim == 3 else base.facets
    n_v = vertices.shape[0]

    def keys(a, b):
        lo, hi = np.minimum(a, b).astype(np.int64), np.maximum(a, b).astype(np.int64)
        return lo * n_v + hi

    edge_keys = keys(edges[0], edges[1])
    order = np.argsort(edge_keys)
    mid = np.empty((dim, edges.shape[1]))
    for k, (a, b) in enumerate(_HIGH_ORDER_EDGES[cell]):
        e = order[np.searchsorted(edge_keys[order], keys(corner[:, a], corner[:, b]))]
        mid[:, e] = msh.points[cells[:, nc + k], :dim].T
    mesh = cls(np.concatenate([base.p, mid], axis=1), base.t)
    if not np.array_equal(mesh.t, base.t) or not np.array_equal(
        mesh.edges if dim == 3 else mesh.facets, edges
    ):  # the edge nodes follow the edges of the linear mesh
        raise RuntimeError("read_second_order: the edges of the two meshes differ")
    # named groups: facets by their sorted corner vertices, cells by their order
    index = np.full(msh.points.shape[0], -1, dtype=np.int64)
    index[vertices] = np.arange(n_v)
    f_sorted = np.sort(mesh.facets, axis=0).astype(np.int64)
    f_keys = f_sorted[0] * n_v * n_v + f_sorted[1] * n_v + (f_sorted[2] if dim == 3 else 0)
    f_order = np.argsort(f_keys)
    names = {int(v[0]): n for n, v in (msh.field_data or {}).items()}
    dims = {int(v[0]): int(v[1]) for v in (msh.field_data or {}).values()}
    boundaries: dict[str, list] = {}
    subdomains: dict[str, list] = {}
    offset = 0
    for c, tags in blocks:
        if tags is None:
            continue
        if c.type == facet:
            v = np.sort(index[c.data[:, :dim]], axis=1).astype(np.int64)
            k = v[:, 0] * n_v * n_v + v[:, 1] * n_v + (v[:, 2] if dim == 3 else 0)
            hit = f_order[np.searchsorted(f_keys[f_order], k)]
            for tag in np.unique(tags):
                if dims.get(int(tag)) == dim - 1:
                    boundaries.setdefault(names[int(tag)], []).append(hit[tags == tag])
        elif c.type == cell:
            for tag in np.unique(tags):
                if dims.get(int(tag)) == dim:
                    ids = offset + np.flatnonzero(tags == tag)
                    subdomains.setdefault(names[int(tag)], []).append(ids)
            offset += c.data.shape[0]
    mesh = mesh.with_boundaries({n: np.concatenate(v) for n, v in boundaries.items()})
    if subdomains:
        mesh = mesh.with_subdomains({n: np.concatenate(v) for n, v in subdomains.items()})
    return mesh
