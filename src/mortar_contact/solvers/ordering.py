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

The recursion runs in a numba kernel with an explicit stack; each part is reordered in
place into lower half, upper half and separator. The vertices are the locations of the unknowns
(all vector components of a node form one vertex), the edges come from the elements.
"""

from __future__ import annotations

import numba
import numpy as np
import scipy.sparse as sp


def nested_dissection(
    coords: np.ndarray, edges: tuple[np.ndarray, np.ndarray], last: np.ndarray, leaf: int = 8
) -> np.ndarray:
    """Permutation ``order`` (new position -> vertex) of the graph's vertices.

    coords : (n, d) vertex coordinates; edges : (ei, ej) directed edges, both directions
    present (duplicates allowed); last : (n,) bool, vertices placed at the end in increasing
    index order.
    """
    n = coords.shape[0]
    last = np.asarray(last, dtype=bool)
    ei, ej = (np.asarray(e, dtype=np.int64) for e in edges)
    keep = (ei != ej) & ~last[ei] & ~last[ej]
    adj = sp.csr_matrix((np.ones(int(keep.sum())), (ei[keep], ej[keep])), shape=(n, n))
    work = np.flatnonzero(~last).astype(np.int64)
    if work.shape[0] <= NUMPY_MAX_VERTICES:
        work = _dissect_levels(np.asarray(coords, dtype=float), adj, work, int(leaf))
    else:
        _dissect(
            np.ascontiguousarray(coords, dtype=float),
            adj.indptr.astype(np.int64),
            adj.indices.astype(np.int64),
            work,
            int(leaf),
        )
    return np.concatenate([work, np.flatnonzero(last)])


#: Graphs up to this many vertices are dissected by the NumPy version (every part of a
#: level split at once, no compilation); larger ones by the compiled recursion.
NUMPY_MAX_VERTICES = 200_000


def _dissect_levels(coords, adj, work, leaf: int) -> np.ndarray:
    """The nested-dissection order of the vertices ``work`` (see the module docstring),
    computed level by level: every part of a level is split at once, and each vertex
    records per level whether it went to the lower half (0), the upper half (1) or the
    separator (2, its last digit). The order is lexicographic in these digits, the
    vertex id last (a part of at most ``leaf`` vertices stays in vertex order)."""
    n_w = work.shape[0]
    pos = -np.ones(coords.shape[0], dtype=np.int64)
    pos[work] = np.arange(n_w)
    sub = adj[work][:, work].tocoo()  # edges among the work vertices, by position
    ea, eb = sub.row.astype(np.int64), sub.col.astype(np.int64)
    x = coords[work]
    part = np.zeros(n_w, dtype=np.int64)
    done = np.zeros(n_w, dtype=bool)
    digits = []
    while not done.all():
        live = np.flatnonzero(~done)
        size = np.bincount(part[live])
        split = size[part[live]] > leaf
        done[live[~split]] = True  # leaves: in vertex order
        live = live[split]
        if live.size == 0:
            break
        # the parts being split, numbered 0..n_parts-1
        used = np.flatnonzero(size > leaf)
        remap = np.zeros(size.shape[0], dtype=np.int64)
        remap[used] = np.arange(used.shape[0])
        local = remap[part[live]]
        size = size[used]
        n_parts = used.shape[0]
        grouped = np.argsort(local, kind="stable")
        start = np.concatenate([[0], np.cumsum(size)[:-1]])
        xg = x[live[grouped]]
        lo = np.minimum.reduceat(xg, start)
        ext = np.maximum.reduceat(xg, start) - lo
        axis = np.argmax(ext, axis=1)
        ax = axis[local]
        # by part, then coordinate along the part's longest extent, then vertex id (the
        # stable sort keeps the increasing positions of equal keys)
        width = np.where(ext[local, ax] > 0, ext[local, ax], 1.0)
        order = np.argsort(local + 0.5 * (x[live, ax] - lo[local, ax]) / width, kind="stable")
        rank = np.empty(live.size, dtype=np.int64)
        rank[order] = np.arange(live.size) - start[local[order]]
        upper = np.zeros(n_w, dtype=bool)
        upper[live] = rank >= size[local] // 2
        # the edges inside a part being split; those with ends on both sides give the
        # vertices with a neighbour across (both directions are present)
        in_split = np.zeros(n_w, dtype=bool)
        in_split[live] = True
        inner = in_split[ea] & in_split[eb] & (part[ea] == part[eb])
        ea, eb = ea[inner], eb[inner]
        touch = np.zeros(n_w, dtype=bool)
        touch[ea[upper[ea] != upper[eb]]] = True
        tl = touch[live]
        n_up = np.bincount(local[tl], weights=upper[live[tl]], minlength=n_parts)
        n_lo = np.bincount(local[tl], weights=~upper[live[tl]], minlength=n_parts)
        sep_upper = n_up < n_lo  # the smaller one-sided separator
        sep = tl & (upper[live] == sep_upper[local])
        d = np.zeros(n_w, dtype=np.int8)
        d[live] = np.where(sep, 2, upper[live])
        digits.append(d)
        done[live[sep]] = True
        part[live] = 3 * local + d[live]
    return work[np.lexsort((work, *digits[::-1]))] if digits else np.sort(work)


@numba.njit(cache=True)
def _dissect(coords, indptr, indices, work, leaf):  # pragma: no cover - compiled
    """Reorder ``work`` in place into nested-dissection order (see the module docstring).

    A part occupies ``work[s:e]``; after its split it holds lower half, upper half and
    separator, and the two halves are pushed as new parts.
    """
    n = coords.shape[0]
    dim = coords.shape[1]
    mark = np.full(n, -1, dtype=np.int64)
    upper = np.zeros(n, dtype=np.bool_)
    touch = np.zeros(n, dtype=np.bool_)
    stack = np.empty((2 * work.shape[0] + 2, 2), dtype=np.int64)
    top = 0
    stack[0, 0] = 0
    stack[0, 1] = work.shape[0]
    top = 1
    uid = 0
    lo = np.empty(dim)
    hi = np.empty(dim)
    while top > 0:
        top -= 1
        s = stack[top, 0]
        e = stack[top, 1]
        m = e - s
        if m <= leaf:
            for k in range(s + 1, e):  # insertion sort of the vertex ids
                v = work[k]
                j = k
                while j > s and work[j - 1] > v:
                    work[j] = work[j - 1]
                    j -= 1
                work[j] = v
            continue
        for d in range(dim):
            lo[d] = np.inf
            hi[d] = -np.inf
        for k in range(s, e):
            for d in range(dim):
                x = coords[work[k], d]
                lo[d] = min(lo[d], x)
                hi[d] = max(hi[d], x)
        ax = 0
        for d in range(1, dim):
            if hi[d] - lo[d] > hi[ax] - lo[ax]:
                ax = d
        c = np.empty(m)
        for k in range(m):
            c[k] = coords[work[s + k], ax]
        part = work[s:e][_argsort(c)]
        half = m // 2
        for k in range(m):
            v = part[k]
            mark[v] = uid
            upper[v] = k >= half
            touch[v] = False
        n_lo = 0
        n_up = 0
        for k in range(m):
            v = part[k]
            for q in range(indptr[v], indptr[v + 1]):
                w = indices[q]
                if mark[w] == uid and upper[w] != upper[v]:
                    touch[v] = True
                    break
            if touch[v]:
                if upper[v]:
                    n_up += 1
                else:
                    n_lo += 1
        sep_upper = n_up < n_lo  # the smaller one-sided separator
        i = s
        for k in range(m):  # lower half without separator
            v = part[k]
            if not upper[v] and not (touch[v] and not sep_upper):
                work[i] = v
                i += 1
        n_l = i - s
        for k in range(m):  # upper half without separator
            v = part[k]
            if upper[v] and not (touch[v] and sep_upper):
                work[i] = v
                i += 1
        n_u = i - s - n_l
        for k in range(m):  # separator
            v = part[k]
            if touch[v] and upper[v] == sep_upper:
                work[i] = v
                i += 1
        uid += 1
        if n_l > 0:
            stack[top, 0] = s
            stack[top, 1] = s + n_l
            top += 1
        if n_u > 0:
            stack[top, 0] = s + n_l
            stack[top, 1] = s + n_l + n_u
            top += 1


@numba.njit(cache=True)
def _argsort(key):  # pragma: no cover - compiled
    """Indices that sort ``key`` (heap sort; numba's own sorts cost seconds to compile)."""
    n = key.shape[0]
    idx = np.arange(n)
    for start in range(n // 2 - 1, -1, -1):
        _sift(key, idx, start, n)
    for end in range(n - 1, 0, -1):
        idx[0], idx[end] = idx[end], idx[0]
        _sift(key, idx, 0, end)
    return idx


@numba.njit(cache=True)
def _sift(key, idx, root, end):  # pragma: no cover - compiled
    while True:
        child = 2 * root + 1
        if child >= end:
            return
        if child + 1 < end and key[idx[child + 1]] > key[idx[child]]:
            child += 1
        if key[idx[root]] >= key[idx[child]]:
            return
        idx[root], idx[child] = idx[child], idx[root]
        root = child


__all__ = ["nested_dissection"]
