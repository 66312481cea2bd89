"""Saddle-point Newton system for standard (non-dual) multipliers.

With the standard basis :math:`\\Phi_j = N_j` the slave block :math:`D_{jk}` is not
diagonal, so the multipliers cannot be condensed node by node. The linearised system of one
semi-smooth Newton iteration is then solved with the active multipliers as unknowns,

.. math::
    \\begin{bmatrix} A & -B^T_{\\mathcal A} S \\\\ S\\,G_{\\mathcal A} & 0 \\end{bmatrix}
    \\begin{bmatrix} \\Delta u \\\\ \\mu \\end{bmatrix} =
    \\begin{bmatrix} r \\\\ -S\\,\\tilde g_{\\mathcal A} \\end{bmatrix},
    \\qquad \\lambda_{\\mathcal A} = S\\mu,\\quad \\lambda_{\\mathcal I} = 0,

where the diagonal S (stiffness over mortar weight per node) only balances the rows and
columns of the two blocks.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp


def saddle_system(
    A: np.ndarray | sp.spmatrix,
    r: np.ndarray,
    Bt: sp.spmatrix,
    G: sp.spmatrix,
    gap: np.ndarray,
    active: np.ndarray,
    scale: np.ndarray,
) -> tuple[np.ndarray | sp.csc_matrix, np.ndarray, np.ndarray, np.ndarray]:
    """Matrix and right-hand side of the scaled saddle-point system (dense if A is dense).

    ``A`` (n, n), ``r`` (n,), ``Bt`` (n, n_slave), ``G`` (n_slave, n), ``gap`` (n_slave,),
    ``active`` (n_slave,) bool, ``scale`` (n_slave,). Returns ``(K, rhs, act, s)``.
    """
    act = np.flatnonzero(active)
    s = scale[act]
    Bs = sp.csr_matrix(Bt[:, act]) @ sp.diags(s)
    Gs = sp.diags(s) @ sp.csr_matrix(G[act])
    rhs = np.concatenate([r, -s * gap[act]])
    if sp.issparse(A):
        K = sp.bmat([[A, -Bs], [Gs, None]], format="csc")
    else:
        na = act.shape[0]
        K = np.block([[A, -Bs.toarray()], [Gs.toarray(), np.zeros((na, na))]])
    return K, rhs, act, s


def split_solution(
    x: np.ndarray, n: int, act: np.ndarray, s: np.ndarray, n_slave: int
) -> tuple[np.ndarray, np.ndarray]:
    """``(du, lam)`` from the saddle-point solution."""
    lam = np.zeros(n_slave)
    lam[act] = s * x[n:]
    return x[:n], lam


__all__ = ["saddle_system", "split_solution"]
