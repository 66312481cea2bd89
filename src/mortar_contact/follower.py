"""Follower pressure: a pressure on the deformed boundary, and its load stiffness.

A pressure p (positive when it pushes into the body) on a boundary of the current
configuration exerts the nodal forces

.. math:: f_a = -p \\int_\\gamma N_a\\,n\\,da = -p \\int_{\\hat\\Gamma} N_a\\,
          (x_{,\\xi} \\times x_{,\\eta})\\,d\\xi\\,d\\eta

(3D; :math:`x_{,\\xi}\\times x_{,\\eta}` the outward area vector of the facet
parametrisation) and, in 2D, :math:`f_a = -\\tfrac p2\\,(t_y, -t_x)` on both nodes of a
segment with :math:`t = x_2 - x_1` (outward normal on the right). The forces change with
the coordinates; their derivative is the load stiffness
:math:`\\partial f_a/\\partial x_b` (not symmetric in general).
"""

from __future__ import annotations

import numpy as np

#: 2 x 2 Gauss points on the reference square [0, 1]^2 and the quad4 shape functions
_G = np.array([0.5 - 0.5 / np.sqrt(3.0), 0.5 + 0.5 / np.sqrt(3.0)])
_QUAD_PTS = np.array([(a, b) for a in _G for b in _G])
_QUAD_W = np.full(4, 0.25)
_TRI_PTS = np.array([(1.0 / 3.0, 1.0 / 3.0)])
_TRI_W = np.array([0.5])


def _shape(k: int, pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Values (q, k) and parametric derivatives (q, k, 2) of the tri3 / quad4 shape
    functions (corners (0,0), (1,0), (0,1) / (0,0), (1,0), (1,1), (0,1))."""
    x, y = pts[:, 0], pts[:, 1]
    if k == 3:
        N = np.stack([1 - x - y, x, y], axis=1)
        dN = np.broadcast_to(np.array([[-1.0, -1.0], [1.0, 0.0], [0.0, 1.0]]), (len(x), 3, 2))
        return N, dN.copy()
    N = np.stack([(1 - x) * (1 - y), x * (1 - y), x * y, (1 - x) * y], axis=1)
    dN = np.stack([np.stack([-(1 - y), -(1 - x)], axis=1), np.stack([1 - y, -x], axis=1),
                   np.stack([y, x], axis=1), np.stack([-y, 1 - x], axis=1)], axis=1)  # fmt: skip
    return N, dN


def _skew(v: np.ndarray) -> np.ndarray:
    """[v]_x with [v]_x w = v x w, for v (..., 3)."""
    z = np.zeros(v.shape[:-1])
    return np.stack([np.stack([z, -v[..., 2], v[..., 1]], -1),
                     np.stack([v[..., 2], z, -v[..., 0]], -1),
                     np.stack([-v[..., 1], v[..., 0], z], -1)], -2)  # fmt: skip


def pressure_forces(x: np.ndarray, p: float) -> tuple[np.ndarray, np.ndarray]:
    """Nodal forces ``f`` (n, k, d) of the pressure ``p`` on the oriented facets with
    current coordinates ``x`` (n, k, d) (2D segments, tri3 or quad4) and their derivative
    ``df`` (n, k, d, k, d), ``df[e, a, i, b, j]`` = d f_ai / d x_bj (module docstring)."""
    n, k, d = x.shape
    if d == 2:
        R = np.array([[0.0, 1.0], [-1.0, 0.0]])  # (t_y, -t_x) = R t
        t = x[:, 1] - x[:, 0]
        f = np.repeat((-0.5 * p * (t @ R.T))[:, None, :], 2, axis=1)
        df = np.zeros((n, 2, 2, 2, 2))
        for a in range(2):
            df[:, a, :, 1, :] = -0.5 * p * R
            df[:, a, :, 0, :] = 0.5 * p * R
        return f, df
    pts, w = (_TRI_PTS, _TRI_W) if k == 3 else (_QUAD_PTS, _QUAD_W)
    N, dN = _shape(k, pts)
    xs = np.einsum("qa,nai->nqi", dN[:, :, 0], x)  # x_,xi (n, q, 3)
    xe = np.einsum("qa,nai->nqi", dN[:, :, 1], x)
    area = np.cross(xs, xe)
    f = -p * np.einsum("q,qa,nqi->nai", w, N, area)
    # d(x_xi x x_eta)/dx_b = dN_b,xi (-[x_eta]_x) + dN_b,eta [x_xi]_x
    dA = (np.einsum("qb,nqij->nqibj", dN[:, :, 0], -_skew(xe))
          + np.einsum("qb,nqij->nqibj", dN[:, :, 1], _skew(xs)))  # fmt: skip
    df = -p * np.einsum("q,qa,nqibj->naibj", w, N, dA)
    return f, df


class FollowerPressure:
    """A follower pressure on oriented facets of the discrete system: ``nodes`` (n, k)
    global node ids, ``dofs`` (n, k, d) their DOFs, ``pressure`` times ``history(t)``."""

    def __init__(self, nodes: np.ndarray, dofs: np.ndarray, pressure: float, history) -> None:
        self.nodes, self.dofs = nodes, dofs
        self.pressure, self.history = float(pressure), history

    def force_and_tangent(self, x_nodes: np.ndarray, t: float, n_dofs: int):
        """The global force (n_dofs,) at the node coordinates ``x_nodes`` and its
        derivative (CSR) at the pseudo-time ``t``."""
        import scipy.sparse as sp

        p = self.pressure * self.history(t)
        f_e, df_e = pressure_forces(x_nodes[self.nodes], p)
        f = np.bincount(self.dofs.ravel(), weights=f_e.ravel(), minlength=n_dofs)
        n, k, d = self.dofs.shape
        rows = np.broadcast_to(self.dofs[:, :, :, None, None], df_e.shape).ravel()
        cols = np.broadcast_to(self.dofs[:, None, None, :, :], df_e.shape).ravel()
        K = sp.csr_matrix((df_e.ravel(), (rows, cols)), shape=(n_dofs, n_dofs))
        return f, K
