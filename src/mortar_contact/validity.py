"""Checks that a converged step stays within the range of validity of its model.

Each check returns a message (or None); the problem logs them as warnings, once per step:

* **penetration**: the largest penetration :math:`-\\tilde g_j/D_{jj}` of an active slave
  node exceeds ``PENETRATION_WARNING`` of its element size (a penalty too soft for the
  load: the contact constraint is then far from held);
* **strain**: the largest displacement gradient between two vertices of one element,
  :math:`|u_b - u_a| / |X_b - X_a|`, exceeds ``STRAIN_WARNING`` (strains or rotations
  beyond the small-strain range of linear elasticity);
* **coverage**: active slave nodes on a slave facet that the master's edge crosses (covered
  in part, by less than ``1 - UNCOVERED_WARNING``): the deformed slave reaches beyond the
  master's edge and the load crosses the covered part only (see "Kinematics" in
  ``docs/usage.md``).
* **sliding**: with the geometrically linear kinematics (``geometry="reference"``), the
  master's normal turns by more than ``SLIDING_WARNING`` (rad) across the relative sliding
  of an active slave node: the pairing of the undeformed surfaces no longer describes the
  contact (on a plane master any sliding is exact).
"""

from __future__ import annotations

import numpy as np

#: Largest penetration of an active slave node, as a fraction of its element size.
PENETRATION_WARNING = 0.1
#: Largest displacement gradient between two vertices of an element of the small-strain
#: range.
STRAIN_WARNING = 0.1
#: Uncovered share of an active slave node's support above which the step warns (the
#: support's area in the auxiliary planes of warped quad4 facets is smaller than on the
#: curved facet by the square of the warp: 1e-5 on the built-in Hertz sphere).
UNCOVERED_WARNING = 1e-3
#: Largest turn (rad) of the master's normal across the relative sliding of an active
#: slave node under the geometrically linear kinematics.
SLIDING_WARNING = 0.05


def penetration_message(k: int, contact, h_elem: np.ndarray) -> str | None:
    """The largest penetration of pair ``k``'s active nodes against their element sizes."""
    act = contact.active & np.isfinite(contact.gap)
    if not act.any():
        return None
    depth = np.where(act, -contact.gap, -np.inf)
    j = int(np.argmax(depth / h_elem))
    ratio = float(depth[j] / h_elem[j])
    if ratio <= PENETRATION_WARNING:
        return None
    return (
        f"contact pair {k} (slave {contact.slave!r}): slave node {int(contact.nodes[j])} at "
        f"{np.array2string(contact.X[j], precision=4)} penetrates the master by "
        f"{depth[j]:.4g}, {ratio:.3g} times its element size {h_elem[j]:.4g} (warned above "
        f"{PENETRATION_WARNING}): the penalty is too soft for this load; raise "
        "'penalty_factor' or use method='alm', which holds the constraint exactly"
    )


def strain_message(solid, X: np.ndarray, u: np.ndarray) -> str | None:
    """The largest displacement gradient between two vertices of one element of
    ``solid``'s mesh (its edges and diagonals), from the (dim, n_nodes) reference
    coordinates ``X`` and nodal displacement ``u`` (the solid's vertex pairs, built once)."""
    va, vb = solid.vertex_pairs()
    U, P = np.ascontiguousarray(u.T), np.ascontiguousarray(X.T)  # rows: vertices
    du, dX = U[vb] - U[va], P[vb] - P[va]
    ratio = np.einsum("ij,ij->i", du, du) / np.einsum("ij,ij->i", dX, dX)
    e = int(np.argmax(ratio))
    grad = np.sqrt(ratio[e])
    if grad <= STRAIN_WARNING:
        return None
    return (
        f"solid '{solid.name}': the displacement changes by {grad:.3g} times the distance "
        f"of the mesh vertices {int(va[e])}-{int(vb[e])} of one element (largest |du|/|dX|, "
        f"warned above {STRAIN_WARNING}): strains or rotations beyond the small-strain range, "
        f"where linear elasticity no longer describes the body (largest |u| "
        f"{np.linalg.norm(u, axis=0).max():.4g})"
    )


def coverage_message(k: int, contact, linear: bool = False) -> str | None:
    """Active slave nodes of pair ``k`` on a facet that the master's edge crosses (a
    facet covered in part; facets that no master overlaps, such as the side of a block
    whose slave surface wraps its corner, do not count). ``linear``: the geometrically
    linear kinematics, whose coverage is that of the undeformed surfaces."""
    c = contact.facet_coverage
    cut = (c > 0.0) & (c < 1.0 - UNCOVERED_WARNING)
    on_cut = np.zeros(contact.nodes.shape[0], dtype=bool)
    on_cut[contact.facets[cut].ravel()] = True
    share = 1.0 - contact.weight / np.where(contact.tributary > 0, contact.tributary, 1.0)
    lost = contact.active & on_cut & (share > UNCOVERED_WARNING)
    if not lost.any():
        return None
    j = int(np.argmax(np.where(lost, share, -1.0)))
    return (
        f"contact pair {k} (slave {contact.slave!r}, master {contact.master!r}): "
        f"{int(lost.sum())} active slave nodes lie partly beyond the master's edge in the "
        f"{'undeformed' if linear else 'deformed'} configuration (up to "
        f"{100 * share[j]:.3g} % of a node's support uncovered, node "
        f"{int(contact.nodes[j])} at {np.array2string(contact.X[j], precision=4)}); the "
        "load crosses the covered part only. Extend the master beyond the slave"
        + (
            ""
            if linear
            else ", or use NewtonSettings(geometry='reference') to pair the "
            "undeformed surfaces (docs/usage.md, Kinematics)"
        )
    )


def surface_curvature(surface, X: np.ndarray) -> np.ndarray:
    """An estimate of the curvature of a faceted surface at each of its nodes: the largest
    angle between the node's (facet-averaged) normal and an adjacent facet's normal, over
    half that facet's size (1/R on a circle or sphere of radius R, 0 on a plane).
    ``X``: the surface's node coordinates (of every part of a union, in order)."""
    from mortar_contact.surface import surface_parts

    out, off = [], 0
    for part in surface_parts(surface):
        x = X[off : off + part.n_nodes]
        off += part.n_nodes
        f = part.facets
        if x.shape[1] == 2:
            d = x[f[:, 1]] - x[f[:, 0]]
            a = np.stack([d[:, 1], -d[:, 0]], axis=1)
            size = np.linalg.norm(d, axis=1)
        else:
            a = np.cross(x[f[:, 2]] - x[f[:, 0]], x[f[:, -1]] - x[f[:, 1]])
            size = np.sqrt(np.linalg.norm(a, axis=1) / (1.0 if f.shape[1] == 4 else 0.5))
        n_f = a / np.linalg.norm(a, axis=1)[:, None]
        n_node = np.zeros_like(x)
        for i in range(f.shape[1]):
            np.add.at(n_node, f[:, i], n_f)
        n_node /= np.maximum(np.linalg.norm(n_node, axis=1), 1e-300)[:, None]
        kappa = np.zeros(x.shape[0])
        for i in range(f.shape[1]):
            cos = np.clip(np.einsum("ij,ij->i", n_node[f[:, i]], n_f), -1.0, 1.0)
            np.maximum.at(kappa, f[:, i], np.arccos(cos) / (0.5 * size))
        out.append(kappa)
    return np.concatenate(out)


def sliding_message(k: int, contact, kappa: np.ndarray) -> str | None:
    """The largest turn of the master's normal across the relative sliding of pair ``k``'s
    active nodes, :math:`|s_j|\\,\\kappa_j` (``kappa``: the master's curvature near each
    slave node, :func:`surface_curvature`), for the geometrically linear kinematics, which
    pair the undeformed surfaces: on a plane master any sliding is exact, on a curved one
    the pairing lags the sliding by that angle."""
    if not contact.active.any():
        return None
    slide = np.where(contact.active, np.linalg.norm(contact.slip, axis=1), 0.0)
    turn = slide * kappa
    j = int(np.argmax(turn))
    if turn[j] <= SLIDING_WARNING:
        return None
    return (
        f"contact pair {k} (slave {contact.slave!r}, master {contact.master!r}): slave node "
        f"{int(contact.nodes[j])} at {np.array2string(contact.X[j], precision=4)} slides "
        f"{slide[j]:.4g} relative to the master, across which the master's normal turns by "
        f"{turn[j]:.3g} rad (curvature {kappa[j]:.3g}; warned above {SLIDING_WARNING}): the "
        "geometrically linear kinematics pair the undeformed surfaces; use "
        "NewtonSettings(geometry='current') for sliding of this size (docs/usage.md, "
        "Kinematics)"
    )
