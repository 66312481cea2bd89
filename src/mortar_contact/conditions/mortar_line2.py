"""Dual-mortar operators of 2D line2 contact and their consistent linearisation.

For slave node :math:`j` with nodal normal :math:`n_j`, the discrete mortar quantities are
(Popp, Gee, Wall 2009; Wohlmuth 2000)

.. math::
    D_{jj} = \\sum_e \\int_{\\gamma_e^{c}} N_j\\,ds,\\qquad
    M_{jl} = \\sum_e \\int_{\\gamma_e^{c}} \\Phi_j\\,\\hat N_l\\,ds,\\qquad
    \\tilde g_j = n_j\\cdot\\Big(\\sum_l M_{jl}\\,x_l - D_{jj}\\,x_j\\Big),

where :math:`\\gamma_e^c` is the part of slave element :math:`e` covered by master segments
and :math:`\\Phi_j = A_e N` is the dual basis built on that part, so D stays diagonal on
partly covered elements. The contact force of multipliers :math:`\\lambda_j` (pressure,
positive in compression) is :math:`f = B^T\\lambda` with
:math:`B^T_{(j),j} = -D_{jj} n_j` on the slave node and :math:`B^T_{(l),j} = M_{jl} n_j` on the
master nodes. The linearisation includes the variation of D, M and of the integration
domain (through the pair kernels) and, optionally, of the nodal normals.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
import scipy.sparse as sp

from mortar_contact.conditions._generated import mortar_line2 as gen

#: Covered fraction of a slave element below which it carries no dual basis.
SLIVER = 1e-10


@dataclass
class MortarLine2:
    """Mortar operators and their derivatives at one configuration.

    ``D`` (n_slave,), ``gap`` (n_slave,) weighted gap, ``M`` (n_slave, n_master) csr,
    ``G = d gap / d u`` (n_slave, n_dofs), ``Bt`` (n_dofs, n_slave) force per unit multiplier,
    ``dD = d D / d u`` (n_slave, n_dofs), ``C = d (Bt lam) / d u`` at the given multipliers
    (n_dofs, n_dofs), or None when no multipliers were given; ``Ds`` (n_slave, n_slave) the
    slave block :math:`D_{jk}` (diagonal, equal to ``D``, for dual multipliers).
    """

    D: np.ndarray
    gap: np.ndarray
    M: sp.csr_matrix
    G: sp.csr_matrix
    Bt: sp.csr_matrix
    dD: sp.csr_matrix
    C: sp.csr_matrix | None
    Ds: sp.csr_matrix


@numba.njit(cache=True)
def _assemble(
    ptr, p_mf, vals, jac, a, da, sf, mf, xs, xm, nrm, lam, s_dofs, m_dofs, with_c, standard,
    D, gap, Mr, Mc, Mv, Gr, Gc, Gv, Br, Bc, Bv, dDr, dDc, dDv, Cr, Cc, Cv, Dsr, Dsc, Dsv,
):  # fmt: skip
    """Loop over slave elements: D, M, weighted gap and their derivatives as COO triplets."""
    ids = 0
    im = 0
    ig = 0
    ib = 0
    idd = 0
    ic = 0
    kd = np.empty(8 * 8, dtype=np.int64)
    dA = np.empty((8 * 8, 2, 2))
    for e in range(ptr.shape[0] - 1):
        p0 = ptr[e]
        p1 = ptr[e + 1]
        npair = p1 - p0
        if npair == 0:
            continue
        nk = 8 * npair
        if kd.shape[0] < nk:
            kd = np.empty(nk, dtype=np.int64)
            dA = np.empty((nk, 2, 2))
        # global DOF of each local coordinate (q, k) and dA/d(q, k)
        for q in range(npair):
            p = p0 + q
            for k in range(8):
                if k < 4:
                    dof = s_dofs[sf[e, k // 2], k % 2]
                else:
                    dof = m_dofs[mf[p_mf[p], (k - 4) // 2], k % 2]
                kd[8 * q + k] = dof
                for i in range(2):
                    for r in range(2):
                        s = 0.0
                        for c in range(5):
                            s += da[e, 2 * i + r, c] * jac[p, c, k]
                        dA[8 * q + k, i, r] = s
        for i in range(2):
            j = sf[e, i]
            nj0 = nrm[j, 0]
            nj1 = nrm[j, 1]
            lj = lam[j]
            De = 0.0
            for q in range(npair):
                De += vals[p0 + q, 3 + i]
            D[j] += De
            for q in range(npair):
                for k in range(8):
                    dDr[idd] = j
                    dDc[idd] = kd[8 * q + k]
                    dDv[idd] = jac[p0 + q, 3 + i, k]
                    idd += 1
            # slave part of the gap: -sum_k D_jk n_j . x_k; dual: D_jk = delta_jk De,
            # standard: D_jk = int N_j N_k (moments 0: 11, 1: 12, 2: 22)
            for kk in range(2 if standard else 1):
                if standard:
                    inode = kk
                    col = i + kk
                else:
                    inode = i
                    col = 3 + i
                kn = sf[e, inode]
                w = 0.0
                for q in range(npair):
                    w += vals[p0 + q, col]
                Dsr[ids] = j
                Dsc[ids] = kn
                Dsv[ids] = w
                ids += 1
                nxs = nj0 * xs[kn, 0] + nj1 * xs[kn, 1]
                gap[j] -= w * nxs
                for c in range(2):
                    ncomp = nj0 if c == 0 else nj1
                    Gr[ig] = j
                    Gc[ig] = s_dofs[kn, c]
                    Gv[ig] = -w * ncomp
                    ig += 1
                    Br[ib] = s_dofs[kn, c]
                    Bc[ib] = j
                    Bv[ib] = -w * ncomp
                    ib += 1
                for q in range(npair):
                    for k in range(8):
                        dd = jac[p0 + q, col, k]
                        Gr[ig] = j
                        Gc[ig] = kd[8 * q + k]
                        Gv[ig] = -nxs * dd
                        ig += 1
                        if with_c:
                            for c in range(2):
                                ncomp = nj0 if c == 0 else nj1
                                Cr[ic] = s_dofs[kn, c]
                                Cc[ic] = kd[8 * q + k]
                                Cv[ic] = -lj * ncomp * dd
                                ic += 1
            for pp in range(npair):
                p = p0 + pp
                for l in range(2):
                    ml = mf[p_mf[p], l]
                    mv = a[e, 2 * i] * vals[p, 5 + l] + a[e, 2 * i + 1] * vals[p, 7 + l]
                    Mr[im] = j
                    Mc[im] = ml
                    Mv[im] = mv
                    im += 1
                    nxm = nj0 * xm[ml, 0] + nj1 * xm[ml, 1]
                    gap[j] += mv * nxm
                    for c in range(2):
                        ncomp = nj0 if c == 0 else nj1
                        Gr[ig] = j
                        Gc[ig] = m_dofs[ml, c]
                        Gv[ig] = mv * ncomp
                        ig += 1
                        Br[ib] = m_dofs[ml, c]
                        Bc[ib] = j
                        Bv[ib] = mv * ncomp
                        ib += 1
                    for q in range(npair):
                        for k in range(8):
                            qk = 8 * q + k
                            dm = dA[qk, i, 0] * vals[p, 5 + l] + dA[qk, i, 1] * vals[p, 7 + l]
                            if q == pp:
                                dm += a[e, 2 * i] * jac[p, 5 + l, k]
                                dm += a[e, 2 * i + 1] * jac[p, 7 + l, k]
                            Gr[ig] = j
                            Gc[ig] = kd[qk]
                            Gv[ig] = nxm * dm
                            ig += 1
                            if with_c:
                                for c in range(2):
                                    ncomp = nj0 if c == 0 else nj1
                                    Cr[ic] = m_dofs[ml, c]
                                    Cc[ic] = kd[qk]
                                    Cv[ic] = lj * ncomp * dm
                                    ic += 1
    return im, ig, ib, idd, ic, ids


def _counts(npair: np.ndarray, standard: bool) -> tuple[int, ...]:
    """Triplet counts of M, G, B^T, dD, C and the slave block D_jk."""
    P = npair.astype(np.int64)
    P = P[P > 0]
    nk = 2 if standard else 1  # slave nodes coupled to each multiplier in one element
    n_m = int(np.sum(4 * P))
    n_g = int(np.sum(2 * (nk * (2 + 8 * P) + P * 2 * (2 + 8 * P))))
    n_b = int(np.sum(2 * (2 * nk + 4 * P)))
    n_d = int(np.sum(16 * P))
    n_c = int(np.sum(2 * (nk * 16 * P + P * 2 * 16 * P)))
    n_s = int(2 * nk * P.shape[0])
    return n_m, n_g, n_b, n_d, n_c, n_s


def assemble_mortar_line2(
    xs: np.ndarray,
    xm: np.ndarray,
    slave_facets: np.ndarray,
    master_facets: np.ndarray,
    pair_slave: np.ndarray,
    pair_master: np.ndarray,
    case: np.ndarray,
    normals: np.ndarray,
    s_dofs: np.ndarray,
    m_dofs: np.ndarray,
    n_dofs: int,
    lam: np.ndarray | None = None,
    normal_derivative: tuple[np.ndarray, np.ndarray] | None = None,
    basis: str = "dual",
) -> MortarLine2:
    """Assemble D, M, the weighted gap and their linearisation.

    Parameters
    ----------
    xs, xm : (n_slave, 2), (n_master, 2)
        Current coordinates of the slave and master surface nodes.
    slave_facets, master_facets : (n_sf, 2), (n_mf, 2)
        Surface facet connectivity into the node arrays.
    pair_slave, pair_master, case :
        The segmentation (pairs with a non-empty overlap and their overlap case flags).
    normals : (n_slave, 2)
        Nodal normals.
    s_dofs, m_dofs : (n_slave, 2), (n_master, 2)
        Global DOFs of the surface nodes (``-1`` is not allowed; use a dummy DOF).
    lam : (n_slave,), optional
        Multipliers at which the force tangent ``C`` is evaluated.
    normal_derivative : (dn, stencil_nodes), optional
        ``dn`` (n_slave, 2, 6) derivative of the nodal normals w.r.t. the coordinates of
        (prev, node, next) and ``stencil_nodes`` (n_slave, 3) slave indices (-1 missing):
        adds the normal variation to ``G`` and ``C``.
    basis : ``"dual"`` (biorthogonal multipliers, D diagonal) or ``"standard"``
        (:math:`\\Phi_j = N_j`: :math:`D_{jk} = \\int N_j N_k`, :math:`M_{jl} = \\int N_j
        \\hat N_l`; ``D`` then holds the row sums :math:`\\int N_j` and ``Ds`` the matrix).
    """
    standard = basis == "standard"
    n_s = xs.shape[0]
    order = np.argsort(pair_slave, kind="stable")
    pair_slave = np.ascontiguousarray(pair_slave[order])
    pair_master = np.ascontiguousarray(pair_master[order])
    case = np.ascontiguousarray(case[order])
    n_sf = slave_facets.shape[0]
    npair = np.bincount(pair_slave, minlength=n_sf)
    ptr = np.concatenate([[0], np.cumsum(npair)]).astype(np.int64)
    n_p = pair_slave.shape[0]
    xsp = np.ascontiguousarray(xs[slave_facets[pair_slave]].reshape(n_p, 4))
    xmp = np.ascontiguousarray(xm[master_facets[pair_master]].reshape(n_p, 4))
    vals = np.empty((n_p, 9))
    jac = np.empty((n_p, 9, 8))
    gen.line2_pair_moments(xsp, xmp, case, vals, jac)
    me = np.zeros((n_sf, 5))
    np.add.at(me, pair_slave, vals[:, :5])
    # an element covered on a sliver (below 1e-10 of its length) gets no dual basis: its
    # moment matrix is singular to round-off, and its share of D and M is negligible
    d = xs[slave_facets[:, 1]] - xs[slave_facets[:, 0]]
    covered = (npair > 0) & (me[:, 3] + me[:, 4] > SLIVER * np.hypot(d[:, 0], d[:, 1]))
    a = np.zeros((n_sf, 4))
    da = np.zeros((n_sf, 4, 5))
    if standard:
        a[:, 0] = a[:, 3] = 1.0  # Phi = N
    elif covered.any():
        ac = np.empty((int(covered.sum()), 4))
        dac = np.empty((int(covered.sum()), 4, 5))
        gen.line2_dual_coefficients(np.ascontiguousarray(me[covered]), ac, dac)
        a[covered] = ac
        da[covered] = dac
    with_c = lam is not None
    lam_arr = np.zeros(n_s) if lam is None else np.ascontiguousarray(lam, dtype=float)
    n_m, n_g, n_b, n_d, n_c, n_ds = _counts(npair, standard)
    if not with_c:
        n_c = 0
    D = np.zeros(n_s)
    gap = np.zeros(n_s)
    Mr, Mc, Mv = np.empty(n_m, np.int64), np.empty(n_m, np.int64), np.empty(n_m)
    Gr, Gc, Gv = np.empty(n_g, np.int64), np.empty(n_g, np.int64), np.empty(n_g)
    Br, Bc, Bv = np.empty(n_b, np.int64), np.empty(n_b, np.int64), np.empty(n_b)
    dDr, dDc, dDv = np.empty(n_d, np.int64), np.empty(n_d, np.int64), np.empty(n_d)
    Cr, Cc, Cv = np.empty(n_c, np.int64), np.empty(n_c, np.int64), np.empty(n_c)
    Sr, Sc, Sv = np.empty(n_ds, np.int64), np.empty(n_ds, np.int64), np.empty(n_ds)
    im, ig, ib, idd, ic, ids = _assemble(
        ptr, pair_master, vals, jac, a, da,
        np.ascontiguousarray(slave_facets, dtype=np.int64),
        np.ascontiguousarray(master_facets, dtype=np.int64),
        np.ascontiguousarray(xs, dtype=float), np.ascontiguousarray(xm, dtype=float),
        np.ascontiguousarray(normals, dtype=float), lam_arr,
        np.ascontiguousarray(s_dofs, dtype=np.int64), np.ascontiguousarray(m_dofs, dtype=np.int64),
        with_c, standard, D, gap, Mr, Mc, Mv, Gr, Gc, Gv, Br, Bc, Bv, dDr, dDc, dDv, Cr, Cc, Cv,
        Sr, Sc, Sv,
    )  # fmt: skip
    Ds = sp.csr_matrix((Sv[:ids], (Sr[:ids], Sc[:ids])), shape=(n_s, n_s))
    M = sp.csr_matrix((Mv[:im], (Mr[:im], Mc[:im])), shape=(n_s, xm.shape[0]))
    G = sp.coo_matrix((Gv[:ig], (Gr[:ig], Gc[:ig])), shape=(n_s, n_dofs))
    Bt = sp.csr_matrix((Bv[:ib], (Br[:ib], Bc[:ib])), shape=(n_dofs, n_s))
    dD = sp.csr_matrix((dDv[:idd], (dDr[:idd], dDc[:idd])), shape=(n_s, n_dofs))
    C = sp.coo_matrix((Cv[:ic], (Cr[:ic], Cc[:ic])), shape=(n_dofs, n_dofs)) if with_c else None
    if normal_derivative is not None:
        dn, stencil = normal_derivative
        G, C = _add_normal_variation(
            G, C, dn, stencil, Ds, M, xs, xm, lam_arr, s_dofs, m_dofs, n_dofs, with_c
        )
    return MortarLine2(
        D=D, gap=gap, M=M, G=G.tocsr(), Bt=Bt, dD=dD, C=None if C is None else C.tocsr(), Ds=Ds
    )


def _add_normal_variation(G, C, dn, stencil, Ds, M, xs, xm, lam, s_dofs, m_dofs, n_dofs, with_c):
    """Terms of the normal variation: dg_j += v_j . dn_j, dC += lam_j (-D_jk, M_jl) dn_j."""
    n_s = xs.shape[0]
    v = M @ xm - Ds @ xs  # (n_s, 2): gap vector
    valid = stencil >= 0  # (n_s, 3)
    node = np.where(valid, stencil, 0)
    cols = s_dofs[node]  # (n_s, 3, 2) -> coordinate k = 2*slot + comp
    cols = cols.reshape(n_s, 6)
    mask = np.repeat(valid, 2, axis=1)  # (n_s, 6)
    gvals = np.einsum("jc,jck->jk", v, dn) * mask
    rows = np.repeat(np.arange(n_s), 6)
    Gn = sp.coo_matrix((gvals.ravel(), (rows, cols.ravel())), shape=(n_s, n_dofs))
    G = (G.tocsr() + Gn.tocsr()).tocoo()
    if with_c:
        # slave rows of node k: -lam_j D_jk dn_j[c, k]
        Dc = Ds.tocoo()
        js, ks, dv = Dc.row, Dc.col, Dc.data
        sv = (-(lam[js] * dv))[:, None, None] * dn[js] * mask[js][:, None, :]
        sr = np.broadcast_to(s_dofs[ks][:, :, None], sv.shape)
        sc = np.broadcast_to(cols[js][:, None, :], sv.shape)
        Mc = M.tocoo()
        j, l, mv = Mc.row, Mc.col, Mc.data
        mvals = (lam[j] * mv)[:, None, None] * dn[j] * mask[j][:, None, :]
        mr = np.broadcast_to(m_dofs[l][:, :, None], mvals.shape)
        mc = np.broadcast_to(cols[j][:, None, :], mvals.shape)
        Cn = sp.coo_matrix(
            (
                np.concatenate([sv.ravel(), mvals.ravel()]),
                (
                    np.concatenate([sr.ravel(), mr.ravel()]),
                    np.concatenate([sc.ravel(), mc.ravel()]),
                ),
            ),
            shape=(n_dofs, n_dofs),
        )
        C = (C.tocsr() + Cn.tocsr()).tocoo()
    return G, C
