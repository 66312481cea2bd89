"""The mortar operator assembly of :mod:`mortar_contact.conditions.operators` in NumPy,
vectorised over the segmented pairs (no compilation).

It sums the same pair moments into the same quantities as the compiled element loop
(``operators._assemble``): :math:`D_{jj}`, :math:`M_{jl} = \\sum_r A_{ir} Q_{rl}`, the
weighted gap, :math:`B^T`, the slave block :math:`D_{jk}`, and the derivatives
:math:`G = \\partial\\tilde g/\\partial u`, :math:`\\partial D/\\partial u` and
:math:`C = \\partial(B^T\\lambda)/\\partial u`, including the variation of the dual
coefficients through :math:`\\partial A/\\partial(M_e, D_e)` times the derivative of the
element moments summed over all pairs of the element. Small interfaces (the 2D ones) use
it: they then need no compiled assembly at all, and the compiled loop, which costs
seconds to compile, only serves the large 3D ones.
"""

from __future__ import annotations

import numpy as np

from mortar_contact.sparse import csr_from_triplets


def _triplets(rows, cols, vals, keep=None):
    r, c, v = np.broadcast_arrays(rows, cols, vals)
    if keep is not None:
        k = np.broadcast_to(keep, r.shape)
        return r[k], c[k], v[k]
    return r.ravel(), c.ravel(), v.ravel()


def _same_element_pairs(elem: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """All ordered index pairs (p, q) of pairs p, q of the same slave element (pairs
    sorted by element)."""
    n = elem.shape[0]
    if n == 0:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    counts = np.bincount(elem)
    span = int(counts.max())
    P, Q = [], []
    idx = np.arange(n)
    for s in range(-span + 1, span):
        q = idx + s
        ok = (q >= 0) & (q < n)
        ok[ok] &= elem[q[ok]] == elem[idx[ok]]
        P.append(idx[ok])
        Q.append(q[ok])
    return np.concatenate(P), np.concatenate(Q)


def assemble_numpy(
    dim, ks, km, vals, jac, a, da, sf, mf, ps, pm, xs, xm, nrm, lam, s_dofs, m_dofs,
    with_c, standard, rows, with_ops, n_dofs,
):  # fmt: skip
    """``(D, gap, [M, G, Bt, dD, C, Ds])`` as :func:`operators.assemble_operators`'s
    compiled loop returns them (matrices as csr; the ones not asked for are empty)."""
    n_s, n_m = xs.shape[0], xm.shape[0]
    n_p = vals.shape[0]
    kk2 = ks * ks
    nmom = kk2 + ks
    qoff = nmom
    nc = dim * (ks + km)  # coordinates of a pair
    sn = sf[ps]  # (n_p, ks) slave nodes of each pair
    mn = mf[pm]  # (n_p, km)
    Me = vals[:, :kk2].reshape(n_p, ks, ks)
    De = vals[:, kk2:nmom]
    Q = vals[:, qoff:].reshape(n_p, ks, km)
    A = a[ps]  # (n_p, ks, ks)
    Mp = np.einsum("pir,prl->pil", A, Q)
    n_i = nrm[sn]  # (n_p, ks, dim)
    nxm = np.einsum("pic,plc->pil", n_i, xm[mn])  # n_j . x_l
    nxs = np.einsum("pic,pkc->pik", n_i, xs[sn])  # n_j . x_k
    eye = np.eye(ks, dtype=bool)
    W = Me if standard else De[:, :, None] * eye  # slave block D_jk of the pair
    D = np.bincount(sn.ravel(), De.ravel(), minlength=n_s)
    gap = np.bincount(
        sn.ravel(),
        ((Mp * nxm).sum(axis=2) - (W * nxs).sum(axis=2)).ravel(),
        minlength=n_s,
    )
    rows_i = sn[:, :, None]  # (n_p, ks, 1)
    empty = ([], [], [])
    trip = {k: empty for k in ("M", "G", "Bt", "dD", "C", "Ds")}
    if with_ops:
        trip["M"] = _triplets(rows_i, mn[:, None, :], Mp)
        if standard:
            trip["Ds"] = _triplets(rows_i, sn[:, None, :], Me)
        else:
            trip["Ds"] = _triplets(sn, sn, De)
        # B^T: slave rows (k, c) under multiplier j: -D_jk n_j,c; master rows (l, c): M_jl n_j,c
        bs = _triplets(
            s_dofs[sn][:, None, :, :], sn[:, :, None, None],
            -W[:, :, :, None] * n_i[:, :, None, :],
            None if standard else np.broadcast_to(eye[None, :, :, None], (n_p, ks, ks, dim)),
        )  # fmt: skip
        bm = _triplets(m_dofs[mn][:, None, :, :], sn[:, :, None, None],
                       Mp[:, :, :, None] * n_i[:, :, None, :])  # fmt: skip
        trip["Bt"] = tuple(np.concatenate([x, y]) for x, y in zip(bs, bm, strict=True))
    want = rows[sn]  # (n_p, ks) rows of G and dD
    if want.any() or (with_c and np.any(lam)):  # the derivatives are read only here
        cols_p = np.concatenate(
            [s_dofs[sn].reshape(n_p, ks * dim), m_dofs[mn].reshape(n_p, km * dim)], axis=1
        )  # (n_p, nc) DOF of each pair coordinate
        jDe = jac[:, kk2:nmom]  # (n_p, ks, nc)
        jQ = jac[:, qoff:].reshape(n_p, ks, km, nc)
        jm = jac[:, :nmom]  # (n_p, nmom, nc)
        da4 = da.reshape(da.shape[0], ks, ks, nmom)
    if want.any():
        trip["dD"] = _triplets(rows_i, cols_p[:, None, :], jDe, want[:, :, None])
        g = np.einsum("pil,pir,prlk->pik", nxm, A, jQ)
        if standard:
            g -= np.einsum("pik,pikc->pic", nxs, jac[:, :kk2].reshape(n_p, ks, ks, nc))
        else:
            g -= np.einsum("pi,pik->pik", np.einsum("pii->pi", nxs), jDe)
            # dual coefficients: sum_r dA_ir (sum over the element's pairs of n.x_l Q_rl)
            Wg = np.zeros((a.shape[0], ks, ks))
            np.add.at(Wg, ps, np.einsum("pil,prl->pir", nxm, Q))
            vg = np.einsum("eirc,eir->eic", da4, Wg)
            g += np.einsum("pic,pck->pik", vg[ps], jm)
        gd = _triplets(rows_i, cols_p[:, None, :], g, want[:, :, None])
        gmv = Mp[:, :, :, None] * n_i[:, :, None, :]  # (n_p, ks, km, dim)
        gm = _triplets(rows_i[:, :, :, None], m_dofs[mn][:, None, :, :], gmv,
                       want[:, :, None, None])  # fmt: skip
        gsv = -W[:, :, :, None] * n_i[:, :, None, :]
        keep = want[:, :, None, None] & (True if standard else eye[None, :, :, None])
        gs = _triplets(rows_i[:, :, :, None], s_dofs[sn][:, None, :, :], gsv, keep)
        trip["G"] = tuple(np.concatenate(z) for z in zip(gd, gm, gs, strict=True))
    if with_c and np.any(lam):
        ln = lam[sn][:, :, None] * n_i  # (n_p, ks, dim) lam_j n_j
        loaded = np.any(lam[sn] != 0.0, axis=1)  # pairs of an element with a load
        # slave rows: -sum_j lam_j n_j,c dD_jk
        if standard:
            cs = -np.einsum("pic,pikq->pkcq", ln, jac[:, :kk2].reshape(n_p, ks, ks, nc))
        else:
            cs = -ln[:, :, :, None] * jDe[:, :, None, :]  # (n_p, k, c, q)
        c1 = _triplets(s_dofs[sn][:, :, :, None], cols_p[:, None, None, :], cs,
                       loaded[:, None, None, None])  # fmt: skip
        # master rows: sum_j lam_j n_j,c dM_jl (own pair: A dQ)
        cm = np.einsum("pic,pir,prlq->plcq", ln, A, jQ)
        c2 = _triplets(m_dofs[mn][:, :, :, None], cols_p[:, None, None, :], cm,
                       loaded[:, None, None, None])  # fmt: skip
        parts = [c1, c2]
        if not standard:
            # dual coefficients: sum_j lam_j n_j,c dA_jr Q_rl, dA through every pair q of
            # the element: H_rcm = sum_j lam_j n_j,c da_jrm, applied to its dm/du
            H = np.einsum("eic,eirm->ercm", lam[sf][:, :, None] * nrm[sf], da4)
            EH = np.einsum("qrcm,qmk->qrck", H[ps], jm)  # (n_p, ks, dim, nc)
            P, Qi = _same_element_pairs(ps)
            sel = loaded[P]
            P, Qi = P[sel], Qi[sel]
            cv = np.einsum("prl,prck->plck", Q[P], EH[Qi])
            parts.append(_triplets(m_dofs[mn[P]][:, :, :, None], cols_p[Qi][:, None, None, :],
                                   cv))  # fmt: skip
        trip["C"] = tuple(np.concatenate(z) for z in zip(*parts, strict=True))
    shapes = {"M": (n_s, n_m), "G": (n_s, n_dofs), "Bt": (n_dofs, n_s), "dD": (n_s, n_dofs),
              "C": (n_dofs, n_dofs), "Ds": (n_s, n_s)}  # fmt: skip
    mats = []
    for k in ("M", "G", "Bt", "dD", "C", "Ds"):
        r, c, v = (np.asarray(x) for x in trip[k])
        mats.append(csr_from_triplets(v.astype(float), r.astype(np.int64), c.astype(np.int64),
                                      shapes[k]))  # fmt: skip
    return D, gap, mats
