"""Static condensation of dual-mortar multipliers (Popp, Gee, Wall 2009, sec. 4; Hüeber 2005).

The linearised system of one semi-smooth Newton iteration is

.. math::
    A\\,\\Delta u - B^T \\lambda = r, \\qquad
    G_{\\mathcal A}\\,\\Delta u = -\\tilde g_{\\mathcal A}, \\qquad
    \\lambda_{\\mathcal I} = 0,

with :math:`B^T_{(j),j} = -D_{jj} n_j` on slave node :math:`j`. Because D is diagonal, the
slave-node row projected on the free part :math:`d_j` of the normal gives the multiplier

.. math:: \\lambda_j = \\frac{d_j^T\\,(r - A\\Delta u)_j}{D_{jj}\\,(d_j\\cdot n_j)},

which is substituted into the master rows; the tangential slave rows stay, and the normal
slave row is replaced by the (scaled) gap constraint. The result has displacement unknowns
only and keeps the sparsity of A plus the mortar coupling.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

#: A slave node whose normal has less than this (squared) length on its free components,
#: :math:`d_j\cdot n_j`, has no row left for its multiplier.
MIN_FREE_NORMAL = 1e-8


@dataclass
class Condensed:
    """Condensed operator pieces; ``matrix`` and ``rhs`` define ``matrix @ du = rhs``."""

    matrix: sp.csr_matrix | np.ndarray
    rhs: np.ndarray
    active: np.ndarray  # slave indices carrying a multiplier
    ehat: sp.csr_matrix  # (n_active, n): lam_a = ehat @ (r - A du)


def condense(
    A,
    r: np.ndarray,
    Bt: sp.csr_matrix,
    G: sp.csr_matrix,
    gap: np.ndarray,
    D: np.ndarray,
    normals: np.ndarray,
    active: np.ndarray,
    sdof: np.ndarray,
    row_scale: np.ndarray,
) -> Condensed:
    """Condense the multipliers of the active slave nodes.

    ``A`` (n, n) sparse or dense, ``r`` (n,), ``Bt`` (n, n_slave), ``G`` (n_slave, n),
    ``sdof`` (n_slave, dim) row indices of the slave node components in A (-1: fixed),
    ``row_scale`` (n_slave,) factor applied to the gap rows (conditioning only).
    """
    n = r.shape[0]
    dim = sdof.shape[1]
    act = np.flatnonzero(active)
    free = sdof[act] >= 0
    d = normals[act] * free
    dn = np.einsum("ij,ij->i", d, normals[act])
    ok = np.abs(dn) > MIN_FREE_NORMAL
    act, d, dn, free = act[ok], d[ok], dn[ok], free[ok]
    na = act.shape[0]
    delta = D[act] * dn
    rows = sdof[act]
    # ehat_j: d_j on the free components of slave node j, divided by D_jj (d_j . n_j)
    er = np.repeat(np.arange(na), dim)[free.ravel()]
    ec = rows.ravel()[free.ravel()]
    ev = (d / delta[:, None]).ravel()[free.ravel()]
    ehat = sp.csr_matrix((ev, (er, ec)), shape=(na, n))
    # B^T without the slave node's own rows (those are handled by the projection)
    Bta = Bt[:, act].tocoo()
    own = np.zeros(Bta.nnz, dtype=bool)
    for c in range(dim):
        own |= Bta.row == rows[Bta.col, c]
    Bm = sp.csr_matrix((Bta.data[~own], (Bta.row[~own], Bta.col[~own])), shape=(n, na))
    N = (Bm @ ehat).tocsr()
    # normal slot: the largest free component; the other free components carry the
    # tangential equations t . (row), with t an orthonormal basis of the free directions
    # orthogonal to d (Gram-Schmidt of the unit vectors of those components)
    slot = np.argmax(np.abs(d), axis=1)
    row_n = rows[np.arange(na), slot]
    keep = np.ones(n)
    keep[row_n] = 0.0
    dh = d / np.linalg.norm(d, axis=1)[:, None]
    tangents = []
    for c in range(dim):
        sel = free[:, c] & (slot != c)
        t = -dh[:, c : c + 1] * dh
        t[:, c] += 1.0
        for tp in tangents:
            t -= np.einsum("ij,ij->i", t, tp)[:, None] * tp
        t *= sel[:, None] / np.maximum(np.linalg.norm(t, axis=1), 1e-300)[:, None]
        tangents.append(t)
        keep[rows[sel, c]] = 0.0
    qr = [np.flatnonzero(keep)]
    qc = [qr[0]]
    qv = [np.ones(qr[0].shape[0])]
    for c, t in enumerate(tangents):
        sel = free[:, c] & (slot != c)
        for c2 in range(dim):
            s2 = sel & (rows[:, c2] >= 0)
            qr.append(rows[s2, c])
            qc.append(rows[s2, c2])
            qv.append(t[s2, c2])
    Q = sp.csr_matrix((np.concatenate(qv), (np.concatenate(qr), np.concatenate(qc))), shape=(n, n))
    QT = (Q + N).tocsr()
    scale = row_scale[act]
    Gs = sp.csr_matrix(G[act].multiply(scale[:, None]))
    E = sp.csr_matrix((np.ones(na), (row_n, np.arange(na))), shape=(n, na))
    if sp.issparse(A):
        K = (QT @ A + E @ Gs).tocsr()
    else:
        K = QT @ A + (E @ Gs).toarray()
    rhs = QT @ r - E @ (scale * gap[act])
    return Condensed(matrix=K, rhs=np.asarray(rhs).ravel(), active=act, ehat=ehat)


def recover_multipliers(
    cond: Condensed, A, du: np.ndarray, r: np.ndarray, n_slave: int
) -> np.ndarray:
    """Multipliers of all slave nodes after the condensed solve (zero where inactive)."""
    lam = np.zeros(n_slave)
    lam[cond.active] = cond.ehat @ (r - A @ du)
    return lam
