"""Small-strain elasticity stiffness of linear tetrahedra and trilinear hexahedra,
assembled by numba kernels.

For a 4-node tetrahedron with barycentric gradients :math:`\\nabla\\lambda_a` (constant)
and volume :math:`V`, the stiffness of node pair :math:`(a, b)` is

.. math:: K^e_{(a,i),(b,j)} = V\\big(\\lambda\\,\\partial_i\\lambda_a\\,\\partial_j\\lambda_b
          + \\mu\\,(\\nabla\\lambda_a\\cdot\\nabla\\lambda_b\\,\\delta_{ij}
          + \\partial_j\\lambda_a\\,\\partial_i\\lambda_b)\\big),

the same bilinear form as :func:`skfem.models.elasticity.linear_elasticity` with the exact
one-point rule, written once per element instead of once per entry of the local matrix
(the scikit-fem assembly of 3D elements is a budget item at 1e5 DOFs and above). The
hexahedron uses the same form at the 2 x 2 x 2 Gauss points of scikit-fem's reference cube
[0, 1]^3 with its node order. The DOF of node a, component i is ``element_dofs[3 a + i]``,
scikit-fem's vector ordering.

The node adjacency of meshes up to ``NUMPY_PATTERN_MAX_ELEMENTS`` elements is built by a
NumPy sort instead of the compiled :func:`node_pattern` (0.06 s against 0.007 s at 42000
tetrahedra, and no 1.5-2 s of first compilation).
"""

from __future__ import annotations

import numba
import numpy as np
import scipy.sparse as sp

from mortar_contact.sparse import bucket

#: Meshes up to this many elements take their node adjacency from a NumPy sort
NUMPY_PATTERN_MAX_ELEMENTS = 60_000


@numba.njit(cache=True)
def _adjugate3(J, out):
    """Adjugate of the 3 x 3 matrix ``J`` into ``out`` (:math:`J^{-1} = \\mathrm{adj}\\,J /
    \\det J`); returns :math:`\\det J`."""
    out[0, 0] = J[1, 1] * J[2, 2] - J[1, 2] * J[2, 1]
    out[0, 1] = J[0, 2] * J[2, 1] - J[0, 1] * J[2, 2]
    out[0, 2] = J[0, 1] * J[1, 2] - J[0, 2] * J[1, 1]
    out[1, 0] = J[1, 2] * J[2, 0] - J[1, 0] * J[2, 2]
    out[1, 1] = J[0, 0] * J[2, 2] - J[0, 2] * J[2, 0]
    out[1, 2] = J[0, 2] * J[1, 0] - J[0, 0] * J[1, 2]
    out[2, 0] = J[1, 0] * J[2, 1] - J[1, 1] * J[2, 0]
    out[2, 1] = J[0, 1] * J[2, 0] - J[0, 0] * J[2, 1]
    out[2, 2] = J[0, 0] * J[1, 1] - J[0, 1] * J[1, 0]
    return J[0, 0] * out[0, 0] + J[0, 1] * out[1, 0] + J[0, 2] * out[2, 0]


@numba.njit(cache=True)
def _add_isotropic(Ke, grad, lam, mu, w):
    """``Ke[3 a + i, 3 b + j] += w (lam g_ai g_bj + mu (g_a . g_b delta_ij + g_aj g_bi))``
    for the nodal gradients ``grad`` (nodes, 3) at one integration point."""
    k = grad.shape[0]
    for a in range(k):
        for b in range(k):
            gg = grad[a, 0] * grad[b, 0] + grad[a, 1] * grad[b, 1] + grad[a, 2] * grad[b, 2]
            for i in range(3):
                for j in range(3):
                    v = lam * grad[a, i] * grad[b, j] + mu * grad[a, j] * grad[b, i]
                    if i == j:
                        v += mu * gg
                    Ke[3 * a + i, 3 * b + j] += w * v


@numba.njit(cache=True)
def tet4_element_matrices(p, t, lam, mu, Ke):
    """Element stiffness matrices ``Ke`` (n, 12, 12) of P1 tetrahedra, local DOF
    ``3 a + i`` for node a, component i."""
    g = np.empty((4, 3))
    J = np.empty((3, 3))
    inv = np.empty((3, 3))
    for e in range(t.shape[1]):
        for k in range(3):
            for c in range(3):
                J[c, k] = p[c, t[k + 1, e]] - p[c, t[0, e]]
        # rows of J^-1 are the gradients of lambda_1..3
        det = _adjugate3(J, inv)
        for c in range(3):
            s = 0.0
            for k in range(3):
                g[k + 1, c] = inv[k, c] / det
                s += g[k + 1, c]
            g[0, c] = -s
        Ke[e] = 0.0
        _add_isotropic(Ke[e], g, lam, mu, abs(det) / 6.0)


#: skfem's hexahedron node order as reference-cube corners
_HEX_CORNERS = np.array([(0, 0, 0), (0, 0, 1), (0, 1, 0), (1, 0, 0), (0, 1, 1), (1, 0, 1),
                         (1, 1, 0), (1, 1, 1)], dtype=np.float64)  # fmt: skip


@numba.njit(cache=True)
def hex8_element_matrices(p, t, corners, lam, mu, Ke):
    """Element stiffness matrices ``Ke`` (n, 24, 24) of trilinear hexahedra, 2x2x2 Gauss,
    local DOF ``3 a + i`` for node a, component i."""
    g = np.array([0.5 - 0.5 / np.sqrt(3.0), 0.5 + 0.5 / np.sqrt(3.0)])
    # shape-function derivatives on the reference cube at the 8 Gauss points
    dNq = np.empty((8, 8, 3))
    for q in range(8):
        xi = (g[q // 4], g[(q // 2) % 2], g[q % 2])
        for a in range(8):
            f0 = xi[0] if corners[a, 0] == 1.0 else 1.0 - xi[0]
            f1 = xi[1] if corners[a, 1] == 1.0 else 1.0 - xi[1]
            f2 = xi[2] if corners[a, 2] == 1.0 else 1.0 - xi[2]
            d0 = 1.0 if corners[a, 0] == 1.0 else -1.0
            d1 = 1.0 if corners[a, 1] == 1.0 else -1.0
            d2 = 1.0 if corners[a, 2] == 1.0 else -1.0
            dNq[q, a, 0] = d0 * f1 * f2
            dNq[q, a, 1] = f0 * d1 * f2
            dNq[q, a, 2] = f0 * f1 * d2
    J = np.empty((3, 3))  # J[c, k] = d x_c / d xi_k
    Ji = np.empty((3, 3))
    grad = np.empty((8, 3))
    for e in range(t.shape[1]):
        Ke[e] = 0.0
        for q in range(8):
            for c in range(3):
                for k in range(3):
                    s = 0.0
                    for a in range(8):
                        s += p[c, t[a, e]] * dNq[q, a, k]
                    J[c, k] = s
            det = _adjugate3(J, Ji)  # J^-1 = Ji / det
            for a in range(8):
                for c in range(3):
                    s = 0.0
                    for k in range(3):
                        s += dNq[q, a, k] * Ji[k, c]
                    grad[a, c] = s / det
            _add_isotropic(Ke[e], grad, lam, mu, abs(det) * 0.125)


@numba.njit(cache=True)
def node_pattern(t, n_nodes):
    """Node adjacency of the elements ``t`` (nodes per element, n): CSR ``(indptr,
    indices)`` with the sorted neighbours of every node, itself included."""
    k, n = t.shape
    count, order = bucket(t.T.copy().ravel(), n_nodes)  # position e k + a: element e
    elems = order // k
    mark = -np.ones(n_nodes, dtype=np.int64)
    indptr = np.zeros(n_nodes + 1, dtype=np.int64)
    # first pass: the number of neighbours; second pass: the sorted neighbours
    for i in range(n_nodes):
        c = 0
        for q in range(count[i], count[i + 1]):
            for a in range(k):
                b = t[a, elems[q]]
                if mark[b] != i:
                    mark[b] = i
                    c += 1
        indptr[i + 1] = indptr[i] + c
    indices = np.empty(indptr[-1], dtype=np.int64)
    mark[:] = -1
    for i in range(n_nodes):
        c = indptr[i]
        for q in range(count[i], count[i + 1]):
            for a in range(k):
                b = t[a, elems[q]]
                if mark[b] != i:
                    mark[b] = i
                    # insertion into the sorted row
                    j = c
                    while j > indptr[i] and indices[j - 1] > b:
                        indices[j] = indices[j - 1]
                        j -= 1
                    indices[j] = b
                    c += 1
    return indptr, indices


def node_pattern_numpy(t: np.ndarray, n_nodes: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`node_pattern` by one sort of the keys ``n_nodes * a + b`` of every node pair
    (a, b) of every element: the same ``(indptr, indices)``."""
    k = t.shape[0]
    rows = np.repeat(t.T, k, axis=1).ravel()  # element e: pairs (t[a, e], t[b, e])
    cols = np.tile(t.T, (1, k)).ravel()
    keys = np.sort(rows * n_nodes + cols)
    keys = keys[np.concatenate([[True], keys[1:] != keys[:-1]])]
    indptr = np.zeros(n_nodes + 1, dtype=np.int64)
    np.cumsum(np.bincount(keys // n_nodes, minlength=n_nodes), out=indptr[1:])
    return indptr, keys % n_nodes


@numba.njit(cache=True)
def block_sum(t, Ke, indptr, indices, dim):
    """Sum the element matrices ``Ke`` (n, m, m), m = dim x nodes per element, local DOF
    ``dim a + i`` of node a, component i, into the (dim x dim) blocks of the node pattern
    ``(indptr, indices)``."""
    k, n = t.shape
    data = np.zeros((indices.shape[0], dim, dim))
    for e in range(n):
        for a in range(k):
            row = t[a, e]
            for b in range(k):
                col = t[b, e]
                lo, hi = indptr[row], indptr[row + 1] - 1
                while lo < hi:  # binary search of col in the sorted row
                    mid = (lo + hi) // 2
                    if indices[mid] < col:
                        lo = mid + 1
                    else:
                        hi = mid
                for i in range(dim):
                    for j in range(dim):
                        data[lo, i, j] += Ke[e, dim * a + i, dim * b + j]
    return data


def _assembled(kernel, mesh, element_dofs, n_dofs, lam, mu, *extra):
    """CSR matrix of the element matrices ``Ke`` (n, m, m) that ``kernel`` writes.

    With scikit-fem's vertex-interleaved DOFs (DOF ``dim * node + i``) they are summed into
    the dim x dim blocks of the node adjacency (:func:`node_pattern`, :func:`block_sum`),
    which avoids sorting m^2 n triplets; any other numbering goes through a COO matrix.
    """
    t = np.ascontiguousarray(mesh.t, dtype=np.int64)
    m, n = element_dofs.shape
    Ke = np.empty((n, m, m))
    kernel(np.ascontiguousarray(mesh.p, dtype=float), t, *extra, float(lam), float(mu), Ke)
    dim = m // t.shape[0]
    n_nodes = mesh.p.shape[1]
    interleaved = (
        n_dofs == dim * n_nodes
        and np.array_equal(element_dofs, (dim * t[:, None, :] + np.arange(dim)[None, :, None])
                           .reshape(-1, n))
    )  # fmt: skip
    if not interleaved:
        dofs = element_dofs.T
        rows = np.broadcast_to(dofs[:, :, None], Ke.shape).ravel()
        cols = np.broadcast_to(dofs[:, None, :], Ke.shape).ravel()
        return sp.coo_matrix((Ke.ravel(), (rows, cols)), shape=(n_dofs, n_dofs)).tocsr()
    pattern = node_pattern_numpy if n <= NUMPY_PATTERN_MAX_ELEMENTS else node_pattern
    indptr, indices = pattern(t, n_nodes)
    K = sp.bsr_matrix((block_sum(t, Ke, indptr, indices, dim), indices, indptr),
                      shape=(n_dofs, n_dofs)).tocsr()  # fmt: skip
    K.has_sorted_indices = True
    return K


def tet4_stiffness(mesh, element_dofs: np.ndarray, n_dofs: int, lam: float, mu: float):
    """Assembled (n_dofs, n_dofs) CSR stiffness of a P1 tetrahedral mesh."""
    return _assembled(tet4_element_matrices, mesh, element_dofs, n_dofs, lam, mu)


def hex8_stiffness(mesh, element_dofs: np.ndarray, n_dofs: int, lam: float, mu: float):
    """Assembled (n_dofs, n_dofs) CSR stiffness of a trilinear hexahedral mesh."""
    return _assembled(hex8_element_matrices, mesh, element_dofs, n_dofs, lam, mu, _HEX_CORNERS)
