"""Elimination of the active slave DOFs through the mortar relation (multipoint
constraints, no multiplier unknowns).

The linearised system of one Newton iteration is

.. math::
    A\\,\\Delta u - B^T_{\\mathcal A}\\lambda_{\\mathcal A} = r, \\qquad
    G_{\\mathcal A}\\,\\Delta u = -\\tilde g_{\\mathcal A}.

Each active slave node j gives up one DOF, its *slot* s_j: the free component of the node
along which its normal is largest. Splitting the DOFs into the slots S and the kept DOFs K,
the gap rows fix the slots as an affine function of the kept DOFs,

.. math:: \\Delta u = T\\,v + t_0, \\qquad
    T = \\begin{bmatrix} I \\\\ -G_{SS}^{-1} G_{SK} \\end{bmatrix},\\quad
    t_0 = \\begin{bmatrix} 0 \\\\ -G_{SS}^{-1}\\tilde g \\end{bmatrix},

and the force rows of the slots give the multipliers,
:math:`\\lambda_{\\mathcal A} = B_{SS}^{-T}(A\\Delta u - r)_S` (the mapped reaction), so
that the kept rows combined by :math:`S = [\\,I,\\; -B^T_{KA} B_{SS}^{-T}\\,]` are free of
them:

.. math:: S A T\\, v = S\\,(r - A\\,t_0).

With the geometrically linear kinematics the gap's derivative is the force operator
(:math:`G = B`), so :math:`S = T^T` and the reduced matrix is symmetric (positive definite
when A is), of the size of the kept DOFs. For dual multipliers :math:`G_{SS}` and
:math:`B_{SS}` are diagonal unless a slot is also a master DOF of another active node.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from mortar_contact.solvers.condensation import MIN_FREE_NORMAL


@dataclass
class Eliminated:
    """The reduced system ``matrix @ v = rhs`` and what recovers Δu and the multipliers."""

    matrix: sp.csr_matrix | np.ndarray
    rhs: np.ndarray
    T: sp.csr_matrix  # (n, n_kept)
    t0: np.ndarray  # (n,)
    active: np.ndarray  # slave indices with a slot
    slots: np.ndarray  # (n_active,) eliminated DOF of each, within the unknowns
    Bss: sp.csr_matrix  # (n_active, n_active): B_SS (row: node, column: slot)


def slots(normals: np.ndarray, sdof: np.ndarray, active: np.ndarray):
    """``(act, slot_dofs)``: the active slave nodes that have a free normal component, and
    for each the DOF of its largest free normal component (``sdof``: the unknown of each
    slave node component, -1 where fixed)."""
    act = np.flatnonzero(active)
    free = sdof[act] >= 0
    d = normals[act] * free
    slot = np.argmax(np.abs(d), axis=1)
    ok = d[np.arange(act.size), slot] ** 2 > MIN_FREE_NORMAL
    act, slot = act[ok], slot[ok]
    return act, sdof[act, slot]


def _inverse(Xss: sp.csr_matrix) -> sp.csr_matrix | sp.linalg.SuperLU:
    """The inverse of a small square block: diagonal in the usual case, else factorised."""
    off = Xss - sp.diags(Xss.diagonal())
    if off.count_nonzero() == 0:
        return sp.diags(1.0 / Xss.diagonal()).tocsr()
    from scipy.sparse.linalg import splu

    return splu(sp.csc_matrix(Xss))


def _solve_with(inv, X):
    """``inv @ X`` for a diagonal inverse or a factorisation (X sparse or dense)."""
    if sp.issparse(inv):
        return inv @ X
    Xd = X.toarray() if sp.issparse(X) else X
    return sp.csr_matrix(inv.solve(np.asarray(Xd, dtype=float)))


def eliminate(A, r: np.ndarray, Bt: sp.csr_matrix, G: sp.csr_matrix, gap: np.ndarray,
              normals: np.ndarray, active: np.ndarray, sdof: np.ndarray) -> Eliminated:  # fmt: skip
    """Eliminate the slots of the active slave nodes.

    ``A`` (n, n) sparse or dense, ``r`` (n,), ``Bt`` (n, n_slave) and ``G`` (n_slave, n) on
    the unknowns, ``gap`` the weighted gaps, ``sdof`` (n_slave, dim) the unknown of each
    slave node component (-1: fixed).
    """
    n = r.shape[0]
    act, sl = slots(normals, sdof, active)
    na = act.size
    kept = np.ones(n, dtype=bool)
    kept[sl] = False
    K = np.flatnonzero(kept)
    Ga = G[act].tocsc()
    Ba = Bt[:, act].T.tocsc()
    Gss, Gsk = Ga[:, sl].tocsr(), Ga[:, K].tocsr()
    Bss, Bsk = Ba[:, sl].tocsr(), Ba[:, K].tocsr()
    gi = _inverse(Gss)
    Tsk = -_solve_with(gi, Gsk)
    ts = -np.asarray(_solve_with(gi, sp.csr_matrix(gap[act][:, None])).toarray()).ravel()
    # T: identity on the kept DOFs, -Gss^-1 Gsk on the slots
    sel = sp.csr_matrix((np.ones(K.size), (K, np.arange(K.size))), shape=(n, K.size))
    put = sp.csr_matrix((np.ones(na), (sl, np.arange(na))), shape=(n, na))
    T = (sel + put @ Tsk).tocsr()
    t0 = np.zeros(n)
    t0[sl] = ts
    # S = [I, -B_KA B_SS^-T] = T_B^T, with T_B built from B as T is from G
    Ssk = -_solve_with(_inverse(Bss), Bsk)
    St = (sel + put @ Ssk).T.tocsr()
    rhs = St @ (r - A @ t0)
    if sp.issparse(A):
        M = (St @ A @ T).tocsr()
    else:
        M = np.asarray((T.T @ np.asarray(St @ A).T).T)
    return Eliminated(matrix=M, rhs=np.asarray(rhs).ravel(), T=T, t0=t0, active=act, slots=sl,
                      Bss=Bss)  # fmt: skip


def recover(el: Eliminated, A, v: np.ndarray, r: np.ndarray, n_slave: int):
    """``(Δu, λ)`` from the reduced solution: :math:`\\Delta u = T v + t_0` and the mapped
    reaction :math:`\\lambda_{\\mathcal A} = B_{SS}^{-T}(A\\Delta u - r)_S` (zero where
    inactive)."""
    du = el.T @ v + el.t0
    lam = np.zeros(n_slave)
    if el.active.size:
        res = (A @ du - r)[el.slots]
        bi = _inverse(el.Bss.T.tocsr())
        lam[el.active] = np.asarray(_solve_with(bi, sp.csr_matrix(res[:, None])).toarray()).ravel()
    return du, lam
