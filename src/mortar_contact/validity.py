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


def coverage_message(k: int, contact) -> str | None:
    """Active slave nodes of pair ``k`` on a facet that the master's edge crosses (a
    facet covered in part; facets that no master overlaps, such as the side of a block
    whose slave surface wraps its corner, do not count)."""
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
        f"deformed configuration (up to {100 * share[j]:.3g} % of a node's support "
        f"uncovered, node {int(contact.nodes[j])} at "
        f"{np.array2string(contact.X[j], precision=4)}); the load crosses the covered part "
        "only. Extend the master beyond the slave, or use NewtonSettings(geometry="
        "'reference') to pair the undeformed surfaces (docs/usage.md, Kinematics)"
    )
