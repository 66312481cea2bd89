"""Fill-reducing elimination order with a prescribed trailing set (geometric nested dissection).

The interface solver factorises the bulk stiffness once with the contact-surface unknowns
eliminated last, so the trailing block of the factors is the Schur complement of the bulk
onto the contact surfaces. SuperLU's own orderings cannot keep a set last, so the order is
built here by recursive coordinate bisection (George 1973; Lipton, Rose, Tarjan 1979):

* a part with more than ``leaf`` vertices is split at the median of its vertices along
  its longest extent;
* the vertices of one half with a graph neighbour in the other half form the separator
  (of the two one-sided separators the smaller one);
* order(part) = order(lower half without separator), order(upper half), separator.

All parts of one level are split at once with array operations. The order is encoded as a
base-3 key per vertex (digit 0 lower, 1 upper, 2 separator, one digit per level), so that
sorting the keys gives the nested order. The vertices are the locations of the unknowns
(all vector components of a node form one vertex), the edges come from the elements.
"""

from __future__ import annotations

import numpy as np


def nested_dissection(
    coords: np.ndarray, edges: tuple[np.ndarray, np.ndarray], last: np.ndarray, leaf: int = 8
) -> np.ndarray:
    """Permutation ``order`` (new position -> vertex) of the graph's vertices.

    coords : (n, d) vertex coordinates; edges : (ei, ej) directed edges, both directions
    present (duplicates allowed); last : (n,) bool, vertices placed at the end in increasing
    index order.
    """
    n = coords.shape[0]
    ei, ej = (np.asarray(e, dtype=np.int64) for e in edges)
    keep = (ei != ej) & ~last[ei] & ~last[ej]
    ei, ej = ei[keep], ej[keep]
    key = np.zeros(n, dtype=np.int64)
    part = np.where(last, -1, 0).astype(np.int64)
    sep = np.zeros(n, dtype=bool)
    sep_up = np.zeros(n, dtype=bool)
    lower = np.zeros(n, dtype=bool)
    pid = np.full(n, -1, dtype=np.int64)
    for _ in range(36):  # 3**36 < 2**63
        idx = np.flatnonzero(part >= 0)
        if idx.size == 0:
            break
        key *= 3
        idx = idx[np.argsort(part[idx], kind="stable")]
        p = part[idx]
        starts = np.flatnonzero(np.r_[True, p[1:] != p[:-1]])
        size = np.diff(np.r_[starts, idx.size])
        seg = np.repeat(np.arange(starts.size), size)
        big = size[seg] > leaf
        x = coords[idx]
        lo = np.minimum.reduceat(x, starts, axis=0)
        hi = np.maximum.reduceat(x, starts, axis=0)
        axis = np.argmax(hi - lo, axis=1)
        c = x[np.arange(idx.size), axis[seg]]
        o = np.lexsort((idx, c, seg))
        rank = np.empty(idx.size, dtype=np.int64)
        rank[o] = np.arange(idx.size) - starts[seg[o]]
        low = rank < size[seg] // 2
        pid[:] = -1
        pid[idx[big]] = seg[big]
        lower[idx] = low
        cut = (pid[ei] >= 0) & (pid[ei] == pid[ej]) & lower[ei] & ~lower[ej]
        sep[:] = False
        sep[ei[cut]] = True
        sep_up[:] = False
        sep_up[ej[cut]] = True
        n_lo = np.bincount(seg, weights=sep[idx], minlength=starts.size)
        n_up = np.bincount(seg, weights=sep_up[idx], minlength=starts.size)
        s = np.where((n_up < n_lo)[seg], sep_up[idx], sep[idx])
        digit = np.where(s, 2, np.where(low, 0, 1)) * big
        key[idx] += digit
        part[idx] = np.where(big & ~s, 2 * seg + digit, -1)
        # edges between different parts are never cut again
        same = part[ei] == part[ej]
        ei, ej = ei[same & (part[ei] >= 0)], ej[same & (part[ei] >= 0)]
    else:  # pragma: no cover - 36 levels split any mesh of fewer than 3**36 vertices
        raise RuntimeError("nested dissection did not terminate")
    key[last] = key.max(initial=0) + 1
    return np.lexsort((np.arange(n), key))


def location_groups(solid_of_dof: np.ndarray, coords: np.ndarray) -> tuple[np.ndarray, int]:
    """Group the DOFs that sit at one location of one solid (the components of a node).

    Returns ``group`` (n_dofs,) in 0..n_groups-1 and ``n_groups``.
    """
    o = np.lexsort((coords[:, 1], coords[:, 0], solid_of_dof))
    s, c = solid_of_dof[o], coords[o]
    new = np.r_[True, (s[1:] != s[:-1]) | np.any(c[1:] != c[:-1], axis=1)]
    group = np.empty(o.shape[0], dtype=np.int64)
    group[o] = np.cumsum(new) - 1
    return group, int(new.sum())


__all__ = ["nested_dissection", "location_groups"]
