"""Built-in graded 3D meshes for the Hertz sphere benchmark (no external mesher needed).

Both bodies come from one *box-shell* hexahedral mesh of the octant cube ``[0, L]^3``,
graded towards the origin: a core cube ``[0, rho0]^3`` of ``n^3`` cells of size
``h_c = rho0 / n``, then cube-shaped shells :math:`\\max_i q_i = \\rho_k`,
:math:`\\rho_k = \\rho_0 s^k`, each made of the ``3 n^2`` core-surface quadrilaterals scaled
by :math:`\\rho_k/\\rho_0`. Cells grow linearly with the distance from the origin, with a
radial-to-tangential aspect ratio ``growth``; the last shell is the cube surface.

* The block ``[0, 40] x [0, 40] x [-40, 0]`` is the octant with ``z = -q_3``.
* The quarter sphere (lower half, centre ``(0, 0, R)``) is the octant cube ``[0, 1]^3``
  mapped onto the ball octant with the cube-to-ball map
  :math:`w = Q\\,|Q|_\\infty/|Q|_2`, :math:`Q = (q_1, q_2, 1 - q_3)`, and
  :math:`x = (R w_1, R w_2, R - R w_3)`, so that the fine corner lands on the pole (the
  contact point at the origin).

``kind="tet"`` splits every hexahedron into the six Kuhn tetrahedra around its local
diagonal (0, 0, 0)-(1, 1, 1). All hexahedra are written in frames that agree across shared
faces, so the face diagonals match and the mesh is conforming.
"""

from __future__ import annotations

import itertools

import numpy as np
import skfem

# skfem's hexahedron node order, as reference-cube corners (xi, eta, zeta)
_HEX_CORNERS = [(0, 0, 0), (0, 0, 1), (0, 1, 0), (1, 0, 0), (0, 1, 1), (1, 0, 1), (1, 1, 0),
                (1, 1, 1)]  # fmt: skip


def kuhn_tetrahedra(t: np.ndarray) -> np.ndarray:
    """Six tetrahedra (4, 6 n) of every skfem-ordered hexahedron (8, n): for each order of
    the three local axes, the path (0,0,0) -> e_a -> e_a + e_b -> (1,1,1)."""
    index = {c: k for k, c in enumerate(_HEX_CORNERS)}
    tets = []
    for perm in itertools.permutations(range(3)):
        path = [np.zeros(3, dtype=int)]
        for axis in perm:
            nxt = path[-1].copy()
            nxt[axis] = 1
            path.append(nxt)
        tets.append(np.stack([t[index[tuple(int(v) for v in c)]] for c in path]))
    return np.concatenate(tets, axis=1)


def box_shell_octant(n: int, rho0: float, length: float, growth: float = 1.5):
    """Hexahedral mesh of ``[0, length]^3`` graded towards the origin.

    Returns ``(p, t)``: points (3, n_p) and skfem-ordered hexahedra (8, n_t).
    """
    g = np.linspace(0.0, rho0, n + 1)
    I, J, K = np.meshgrid(np.arange(n + 1), np.arange(n + 1), np.arange(n + 1), indexing="ij")
    core_id = (I * (n + 1) + J) * (n + 1) + K
    pts = [np.stack([g[I.ravel()], g[J.ravel()], g[K.ravel()]])]
    hexes = []
    # core cells
    i, j, k = np.meshgrid(np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    i, j, k = i.ravel(), j.ravel(), k.ravel()
    hexes.append(np.stack([core_id[i + a, j + b, k + c] for a, b, c in _HEX_CORNERS]))
    if length <= rho0 * (1 + 1e-12):
        return pts[0], np.concatenate(hexes, axis=1)
    # core-surface nodes (max index = n) and their order on every shell
    on_surface = np.maximum(np.maximum(I, J), K) == n
    surf_id = -np.ones(core_id.shape, dtype=np.int64)
    surf_id[on_surface] = np.arange(int(on_surface.sum()))
    n_s = int(on_surface.sum())
    surf_xyz = pts[0][:, core_id[on_surface]]
    s = 1.0 + growth / n
    n_shell = max(1, int(np.ceil(np.log(length / rho0) / np.log(s))))
    radii = rho0 * (length / rho0) ** (np.arange(1, n_shell + 1) / n_shell)
    n_core = (n + 1) ** 3
    for r in radii:
        pts.append(surf_xyz * (r / rho0))
    # surface quads of the three outer faces, as (a, b) corner index grids
    quads = []
    a, b = np.meshgrid(np.arange(n), np.arange(n), indexing="ij")
    a, b = a.ravel(), b.ravel()
    full = np.full_like(a, n)
    for axis in range(3):

        def corner(da, db, axis=axis):
            idx = [a + da, b + db]
            idx.insert(axis, full)
            return idx

        quads.append((axis, corner))
    for layer in range(n_shell):
        for _axis, corner in quads:
            nodes = {}
            for da in (0, 1):
                for db in (0, 1):
                    ids = tuple(corner(da, db))
                    sid = surf_id[ids]
                    lo = core_id[ids] if layer == 0 else n_core + (layer - 1) * n_s + sid
                    hi = n_core + layer * n_s + sid
                    nodes[(da, db, 0)] = lo
                    nodes[(da, db, 1)] = hi
            hexes.append(np.stack([nodes[c] for c in _HEX_CORNERS]))
    return np.concatenate(pts, axis=1), np.concatenate(hexes, axis=1)


def _structured_block(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Uniform n^3 hexahedral grid of [0, 1]^3: points (3, (n+1)^3), hexahedra (8, n^3)."""
    return box_shell_octant(n, 1.0, 1.0)


def _normalize(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=0)


def _ball_octant(n: int, rho0: float, growth: float) -> tuple[np.ndarray, np.ndarray]:
    r"""Hexahedral mesh of the unit ball octant {w >= 0, |w| <= 1}, graded towards the pole
    e3 = (0, 0, 1).

    Four blocks (the O-grid of the ball octant): the cube [0, a]^3 at the centre,
    a = 1 - 1/sqrt(2), and one block per axis i between the cube face w_i = a and the
    spherical quadrilateral (e_i, mid(e_i, e_j), m, mid(e_i, e_k)), m = (1, 1, 1)/sqrt(3).
    A block point with parameters (s, t, z) is
    :math:`z\,I_i(s, t) + (1 - z)\,O_i(s, t)`, with :math:`I_i` the cube face and
    :math:`O_i` the normalised bilinear interpolation of the spherical corners. The block
    of the pole is a box-shell mesh graded towards (s, t, z) = 0; its faces towards the
    other blocks are uniform n x n grids, as are the other three blocks, so the nodes
    match and all local frames agree across shared faces.
    """
    a = 1.0 - 1.0 / np.sqrt(2.0)
    e = np.eye(3)
    m = np.ones(3) / np.sqrt(3.0)

    def mid(i, j):
        return (e[i] + e[j]) / np.sqrt(2.0)

    # axis i, the axes of the block parameters s and t (as in the derivation above)
    frames = {2: (0, 1), 0: (2, 1), 1: (2, 0)}
    pts, hexes, offset = [], [], 0
    for axis in (2, 0, 1):
        j, k = frames[axis]
        if axis == 2:
            q, t = box_shell_octant(n, rho0, 1.0, growth)
        else:
            q, t = _structured_block(n)
        s_, t_, z_ = q
        inner = np.zeros((3, q.shape[1]))
        inner[axis] = a
        inner[j] = a * s_
        inner[k] = a * t_
        c00, c10, c11, c01 = e[axis], mid(axis, j), m, mid(axis, k)
        outer = _normalize(
            ((1 - s_) * (1 - t_))[None] * c00[:, None] + (s_ * (1 - t_))[None] * c10[:, None]
            + (s_ * t_)[None] * c11[:, None] + ((1 - s_) * t_)[None] * c01[:, None]
        )  # fmt: skip
        pts.append(z_[None] * inner + (1 - z_)[None] * outer)
        hexes.append(t + offset)
        offset += q.shape[1]
    q, t = _structured_block(n)
    pts.append(a * q)
    hexes.append(t + offset)
    return _merge_nodes(np.concatenate(pts, axis=1), np.concatenate(hexes, axis=1))


def _merge_nodes(p: np.ndarray, t: np.ndarray, tol: float = 1e-10) -> tuple[np.ndarray, np.ndarray]:
    """Merge nodes closer than ``tol`` (the shared faces of blocks); renumber ``t``."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    pairs = cKDTree(p.T).query_pairs(tol, output_type="ndarray")
    n = p.shape[1]
    g = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n))
    _, label = connected_components(g, directed=False)
    _, first = np.unique(label, return_index=True)
    return p[:, first], label[t]


def hertz3d_meshes(
    h_c: float,
    kind: str = "tet",
    R: float = 10.0,
    L: float = 40.0,
    core: float = 2.0,
    growth: float = 1.5,
    contact_width: float = 5.0,
) -> tuple[skfem.Mesh, skfem.Mesh]:
    """(sphere, block) meshes of the hertz3d quarter model with the named boundaries of
    ``examples/hertz3d.py``: ``sph_contact``, ``sph_top``, ``sph_symx``, ``sph_symy``;
    ``block_contact`` (top face, ``x, y <= contact_width``), ``block_top_free``,
    ``block_symx``, ``block_symy``, ``block_bottom``, ``block_sides``.

    ``h_c`` is the cell size in the core ``[0, core]^3`` around the contact point.
    """
    if kind not in ("tet", "hex"):
        raise ValueError(f"kind = {kind!r}; allowed 'tet', 'hex'")
    n = max(2, int(round(core / h_c)))
    # near the pole the pole block maps unit parameter lengths to R / sqrt(2) (tangential
    # and in depth), so a core of core sqrt(2) / R in parameters has cells of size h_c
    ws, ts = _ball_octant(n, np.sqrt(2.0) * core / R, growth)
    sphere = skfem.MeshHex(np.stack([R * ws[0], R * ws[1], R - R * ws[2]]), ts)
    pb, tb = box_shell_octant(n, core, L, growth)
    pb = pb * np.array([[1.0], [1.0], [-1.0]])
    block = skfem.MeshHex(pb, tb)
    if kind == "tet":
        # one diagonal direction throughout: a split that alternates the diagonals gives
        # contact-surface nodes of valence 4 and 8, whose nodal pressures then alternate
        # by about (h / a)^2 (measured: e_L2 10 % against 5.8 % at a / h = 3.5)
        sphere = skfem.MeshTet(sphere.p, kuhn_tetrahedra(sphere.t))
        block = skfem.MeshTet(block.p, kuhn_tetrahedra(block.t))
    tol = 1e-9 * R
    centre = np.array([0.0, 0.0, R])

    def on_sphere(x):
        d = np.linalg.norm(x - centre[:, None], axis=0)
        return (d > 0.9 * R) & (x[0] > tol) & (x[1] > tol) & (x[2] < R - tol)

    sphere = sphere.with_boundaries({
        "sph_contact": on_sphere,
        "sph_top": lambda x: np.abs(x[2] - R) < tol,
        "sph_symx": lambda x: np.abs(x[0]) < tol,
        "sph_symy": lambda x: np.abs(x[1]) < tol,
    })  # fmt: skip
    cw = contact_width
    block = block.with_boundaries({
        "block_contact": lambda x: (np.abs(x[2]) < tol) & (x[0] < cw + tol) & (x[1] < cw + tol),
        "block_top_free": lambda x: (np.abs(x[2]) < tol) & ((x[0] > cw + tol) | (x[1] > cw + tol)),
        "block_symx": lambda x: np.abs(x[0]) < tol,
        "block_symy": lambda x: np.abs(x[1]) < tol,
        "block_bottom": lambda x: np.abs(x[2] + L) < tol,
        "block_sides": lambda x: (np.abs(x[0] - L) < tol) | (np.abs(x[1] - L) < tol),
    })  # fmt: skip
    return sphere, block


def _ball_and_cylinder(q: np.ndarray) -> np.ndarray:
    """Map the box [-1, 1] x [-1, 1] x [-1, 1] onto the unit lower half ball (z <= 0) with
    the cylinder of radius 1 and height 1 on it (z >= 0): below z = 0 the cube-to-ball map
    :math:`w = q\\,|q|_\\infty/|q|_2`, above it the square-to-disc map of (x, y) at fixed z
    (the two agree on z = 0)."""
    out = q.copy()
    low = q[2] < 0
    r_inf = np.abs(q[:, low]).max(axis=0)
    r_2 = np.linalg.norm(q[:, low], axis=0)
    out[:, low] = q[:, low] * np.where(r_2 > 0, r_inf / np.where(r_2 > 0, r_2, 1.0), 0.0)
    xy = q[:2, ~low]
    s_inf = np.abs(xy).max(axis=0)
    s_2 = np.linalg.norm(xy, axis=0)
    out[:2, ~low] = xy * np.where(s_2 > 0, s_inf / np.where(s_2 > 0, s_2, 1.0), 0.0)
    return out


#: ironing3d sizes of level 1: die cells per unit length, slab surface size, slab
#: bottom size; every level halves the sizes
IRONING3D_LEVEL1 = (4, 0.25, 1.0)


def ironing3d_meshes(level: int = 1, kind: str = "tet"):
    """(die mesh, slab mesh) of the 3D ironing problem, the half model y <= 2 of the slab
    [0, 12] x [0, 4] x [0, 4] and of the die: the lower half ball of radius 1 centred at
    (2, 2, 5) with the cylinder of radius 1 and height 1 on it (the 3D analogue of the 2D
    die's half disc and block). Boundaries: ``die_contact`` (the half ball's surface),
    ``die_top`` (z = 6), ``die_side`` (the cylinder's side), ``die_sym`` and ``slab_sym``
    (y = 2), ``slab_contact`` (z = 4), ``slab_bottom`` (z = 0). The die is a box mapped
    onto the ball and cylinder (:func:`_ball_and_cylinder`); the slab a tensor grid with
    the surface size up to depth 1, growing to the bottom size at z = 0. ``kind``:
    ``"tet"`` (default: six Kuhn tetrahedra per hexahedron) or ``"hex"`` (the mapped box's
    cells next to its edges are warped quadrilaterals on the ball, which the contact
    segmentation refuses once they deform)."""
    if not (isinstance(level, int | np.integer) and level >= 1):
        raise ValueError(f"level = {level!r}: must be an integer >= 1")
    if kind not in ("hex", "tet"):
        raise ValueError(f"kind = {kind!r}: allowed 'hex', 'tet'")
    from mortar_contact.meshing import graded_points

    scale = 2 ** (int(level) - 1)
    n_die, h_s, H_s = IRONING3D_LEVEL1
    n_die, h_s, H_s = n_die * scale, h_s / scale, H_s / scale
    g = np.linspace(-1.0, 1.0, 2 * n_die + 1)
    box = skfem.MeshHex.init_tensor(g, np.linspace(-1.0, 0.0, n_die + 1), g)
    p = _ball_and_cylinder(box.p) + np.array([[2.0], [2.0], [5.0]])
    die = skfem.MeshHex1(p, box.t)
    xs = np.linspace(0.0, 12.0, int(round(12.0 / h_s)) + 1)
    ys = np.linspace(0.0, 2.0, int(round(2.0 / h_s)) + 1)
    zs = 4.0 - graded_points(4.0, h_s, r_fine=1.0, r_coarse=4.0, h_max=H_s)[::-1]
    slab = skfem.MeshHex.init_tensor(xs, ys, zs)
    if kind == "tet":
        die = skfem.MeshTet1(die.p, kuhn_tetrahedra(die.t))
        slab = skfem.MeshTet1(slab.p, kuhn_tetrahedra(slab.t))
    tol = 1e-9
    die = die.with_boundaries({
        "die_contact": lambda x: (x[2] < 5.0 - tol) & (np.abs(x[1] - 2.0) > tol),
        "die_top": lambda x: x[2] > 6.0 - tol,
        "die_sym": lambda x: np.abs(x[1] - 2.0) < tol,
        "die_side": lambda x: (x[2] > 5.0 - tol) & (x[2] < 6.0 - tol)
        & (np.abs(x[1] - 2.0) > tol),
    }, boundaries_only=True)  # fmt: skip
    slab = slab.with_boundaries({
        "slab_contact": lambda x: x[2] > 4.0 - tol,
        "slab_bottom": lambda x: x[2] < tol,
        "slab_sym": lambda x: np.abs(x[1] - 2.0) < tol,
    }, boundaries_only=True)  # fmt: skip
    return die, slab
