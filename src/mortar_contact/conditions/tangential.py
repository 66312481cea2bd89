"""Tangential mortar quantities of frictional contact: nodal tangent frames and the
weighted relative tangential displacement.

Each slave node j carries the frame :math:`(n_j, \\tau_{j,1}[, \\tau_{j,2}])` of its
nodal normal (2D: :math:`\\tau = (n_y, -n_x)`; 3D: :math:`\\tau_1 = n \\times e / |n \\times
e|` with e the axis least aligned with n, :math:`\\tau_2 = n \\times \\tau_1`). With the
mortar operators D and M the weighted tangential displacement of the master relative to
the slave is

.. math:: v_{j,a} = \\tau_{j,a} \\cdot \\Big(\\sum_l M_{jl}\\, u_l - \\sum_k D_{jk}\\, u_k\\Big)
          = (G_t u)_{j,a},

the tangential counterpart of the weighted gap's :math:`B = n\\,(M - D)`. The weighted
slip of the slave against the master over a step is
:math:`s_j = -G_t\\,(u - u_{\\text{prev}})`, and the tangential multipliers
:math:`\\lambda_t` act on the bodies as the force :math:`G_t^T \\lambda_t`, which on the
slave is :math:`-D_{jj}\\,\\tau_j\\lambda_{t,j}` (against the slip when
:math:`\\lambda_t` points along it).
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def frame_axes(normals: np.ndarray) -> np.ndarray:
    """(n,) the axis least aligned with each unit normal (3D): the ``axes`` that keep the
    frames of :func:`tangent_frames` continuous while the normals move (a normal near an
    axis would otherwise switch its construction axis between two iterates)."""
    return np.argmin(np.abs(np.asarray(normals, dtype=float)), axis=1)


def tangent_frames(normals: np.ndarray, axes: np.ndarray | None = None) -> np.ndarray:
    """(n, dim - 1, dim) unit tangents of the unit nodal normals (n, dim); in 3D built on
    the construction ``axes`` (default :func:`frame_axes` of these normals)."""
    n = np.asarray(normals, dtype=float)
    if n.shape[1] == 2:
        return np.stack([n[:, 1], -n[:, 0]], axis=1)[:, None, :]
    e = np.eye(3)[frame_axes(n) if axes is None else axes]
    t1 = np.cross(n, e)
    t1 /= np.linalg.norm(t1, axis=1)[:, None]
    t2 = np.cross(n, t1)
    return np.stack([t1, t2], axis=1)


def tangent_frame_derivative(normals: np.ndarray, dn: sp.spmatrix,
                             axes: np.ndarray | None = None) -> list[sp.csr_matrix]:  # fmt: skip
    """The derivatives of the tangents of :func:`tangent_frames` from that of the unit
    normals ``dn`` (dim n, n_dofs; row dim j + c for component c of n_j): one
    (dim n, n_dofs) matrix per tangent, in the layout of ``dn``.

    2D: :math:`\\tau = (n_y, -n_x)`, so :math:`\\delta\\tau = (\\delta n_y, -\\delta n_x)`.
    3D: :math:`\\tau_1 = w/|w|` with :math:`w = n \\times e` (e fixed per node),
    :math:`\\delta\\tau_1 = (I - \\tau_1\\tau_1^T)(\\delta n \\times e)/|w|`, and
    :math:`\\tau_2 = n \\times \\tau_1`,
    :math:`\\delta\\tau_2 = \\delta n \\times \\tau_1 + n \\times \\delta\\tau_1`."""
    n = np.asarray(normals, dtype=float)
    n_s, dim = n.shape
    dn = sp.csr_matrix(dn)
    if dim == 2:
        # row 2j of dtau is row 2j+1 of dn, row 2j+1 is minus row 2j
        perm = np.arange(2 * n_s).reshape(n_s, 2)[:, ::-1].ravel()
        sign = np.tile([1.0, -1.0], n_s)
        return [sp.csr_matrix(sp.diags(sign) @ dn[perm])]
    e = np.eye(3)[frame_axes(n) if axes is None else axes]
    w = np.cross(n, e)
    size = np.linalg.norm(w, axis=1)
    t1 = w / size[:, None]

    def cross_with(v: np.ndarray, left: bool) -> sp.csr_matrix:
        # block-diagonal matrix of a -> a x v (left) or a -> v x a, per node
        K = np.zeros((n_s, 3, 3))
        K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -v[:, 2], v[:, 1], -v[:, 0]
        K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = v[:, 2], -v[:, 1], v[:, 0]
        return _blocks(-K if left else K)

    P = (np.eye(3)[None] - t1[:, :, None] * t1[:, None, :]) / size[:, None, None]
    dt1 = (_blocks(P) @ cross_with(e, True) @ dn).tocsr()
    dt2 = (cross_with(t1, True) @ dn + cross_with(n, False) @ dt1).tocsr()
    return [dt1, dt2]


def _blocks(b: np.ndarray) -> sp.csr_matrix:
    """The block-diagonal sparse matrix of the (n, 3, 3) blocks ``b``."""
    n = b.shape[0]
    base = 3 * np.arange(n)[:, None, None]
    rows = np.broadcast_to(base + np.arange(3)[None, :, None], b.shape)
    cols = np.broadcast_to(base + np.arange(3)[None, None, :], b.shape)
    return sp.csr_matrix((b.ravel(), (rows.ravel(), cols.ravel())), shape=(3 * n, 3 * n))


def tangential_operator(
    mo, frames: np.ndarray, s_dofs: np.ndarray, m_dofs: np.ndarray, n_dofs: int,
    gap: bool = False,
) -> sp.csr_matrix:  # fmt: skip
    """:math:`G_t` (n_slave (dim - 1), n_dofs), row :math:`(dim - 1) j + a`, from the
    mortar operators ``mo`` (``M`` (n_s, n_m), the slave block ``Ds`` (n_s, n_s)) and the
    tangent ``frames`` (n_s, dim - 1, dim); with ``gap`` the gap's ``Mg`` where the
    master is smoothed."""
    n_s, nt, dim = frames.shape
    parts = []
    M = mo.Mg if gap and mo.Mg is not None else mo.M
    for block, dofs, sign in ((M, m_dofs, 1.0), (mo.Ds, s_dofs, -1.0)):
        b = sp.coo_matrix(block)
        # entry (j, l) times tau_{j,a,c} at row nt j + a, column dofs[l, c]
        rows = nt * b.row[:, None, None] + np.arange(nt)[None, :, None]
        rows = np.broadcast_to(rows, (b.nnz, nt, dim))
        cols = np.broadcast_to(dofs[b.col][:, None, :], (b.nnz, nt, dim))
        vals = sign * b.data[:, None, None] * frames[b.row]
        parts.append((vals.ravel(), rows.ravel(), cols.ravel()))
    vals, rows, cols = (np.concatenate(x) for x in zip(*parts, strict=True))
    return sp.csr_matrix((vals, (rows, cols)), shape=(n_s * nt, n_dofs))


def objective_slip(mo, frames: np.ndarray, dframes: list | None, previous, xs: np.ndarray,
                   xm: np.ndarray, s_dofs: np.ndarray, m_dofs: np.ndarray, n_dofs: int,
                   lam_t: np.ndarray | None = None):  # fmt: skip
    """The weighted slip of a step on the current geometry and its derivative.

    With the mortar operators ``mo`` of the current coordinates ``xs``, ``xm`` (slave,
    master surface nodes), those of the last converged step ``previous`` (D^n, M^n,
    evaluated there) and the current tangents :math:`\\tau_{j,a}` (``frames`` (n, nt,
    dim), their derivatives ``dframes`` as from :func:`tangent_frame_derivative`, or
    None for fixed tangents),

    .. math:: s_{j,a} = \\tau_{j,a}\\cdot\\Big[\\sum_l (M_{jl} - M^n_{jl})\\, y_l
              - \\sum_k (D_{jk} - D^n_{jk})\\, x_k\\Big]

    is the weighted relative tangential motion of the slave over the master since the
    last step, measured by how the mortar projection moved (frame-indifferent: a rigid
    motion of both bodies leaves D, M and so s unchanged; it is zero at the start of the
    step; a slave sliding by :math:`\\delta` along a flat master gives
    :math:`D_{jj}\\delta`). Returns ``s`` (n, nt), :math:`\\partial s/\\partial u`
    ((n nt, n_dofs), row nt j + a) and the operators along each tangent (``mo.along``;
    with ``lam_t`` (n, nt) their force tangent C at those tangential multipliers).
    """
    n_s, nt, dim = frames.shape
    # (n_s, dim): M^n y - D^n x at the current x, y (the gap's M^n: a smoothed master's
    # slip is measured on its curve, as its gap)
    Mg = previous.M if previous.Mg is None else previous.Mg
    v_prev = Mg @ xm - previous.Ds @ xs
    s = np.zeros((n_s, nt))
    rows, ops = [], []
    for a in range(nt):
        tau = frames[:, a, :]
        dtau = None if dframes is None else sp.csr_matrix(dframes[a])
        cur = mo.along(tau, dtau, None if lam_t is None else lam_t[:, a])
        ops.append(cur)
        # h = tau . (M^n y - D^n x): its derivative through x, y (the previous operators)
        # and through tau
        h = np.einsum("jc,jc->j", tau, v_prev)
        dh = tangential_operator(previous, tau[:, None, :], s_dofs, m_dofs, n_dofs, gap=True)
        if dtau is not None:
            rows_v = np.repeat(np.arange(n_s), dim)
            V = sp.csr_matrix((v_prev.ravel(), (rows_v, np.arange(n_s * dim))),
                              shape=(n_s, n_s * dim))  # fmt: skip
            dh = dh + V @ dtau
        s[:, a] = cur.gap - h
        rows.append((cur.G - dh).tocsr())
    S = sp.vstack(rows).tocsr()
    # interleave to row nt j + a
    order = (np.arange(nt)[None, :] * n_s + np.arange(n_s)[:, None]).ravel()
    return s, S[order], ops
