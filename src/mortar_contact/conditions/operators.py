"""Mortar operators D, M, the weighted gap and their linearisation, in 2D and 3D.

For slave node :math:`j` with nodal normal :math:`n_j` (Popp, Gee, Wall 2009; Wohlmuth 2000):

.. math::
    D_{jj} = \\sum_e \\int_{\\gamma_e^{c}} N_j\\,dA,\\qquad
    M_{jl} = \\sum_e \\int_{\\gamma_e^{c}} \\Phi_j\\,\\hat N_l\\,dA,\\qquad
    \\tilde g_j = n_j\\cdot\\Big(\\sum_l M_{jl}\\,x_l - D_{jj}\\,x_j\\Big),

where :math:`\\gamma_e^c` is the part of slave element :math:`e` covered by master facets
and :math:`\\Phi_j = A_e N` is the dual basis built on that part,
:math:`A_e = D_e M_e^{-1}` with :math:`(M_e)_{ik} = \\int N_i N_k`, :math:`(D_e)_{ii} = \\int
N_i` (Popp et al. 2010, eq. 25), so D stays diagonal on partly covered elements. The
contact force of multipliers :math:`\\lambda_j` (pressure, positive in compression) is
:math:`f = B^T\\lambda` with :math:`B^T_{(j),j} = -D_{jj} n_j` on the slave node and
:math:`B^T_{(l),j} = M_{jl} n_j` on the master nodes.

The element assembler works on the pair moments of any facet type, laid out per pair as
``[Me (ks x ks, row-major), De (ks), Q (ks x km, row-major)]`` with
:math:`Q_{il} = \\int N_i \\hat N_l`, and their derivatives with respect to the
``dim (ks + km)`` pair coordinates (slave nodes first). The linearisation includes the
variation of D, M and of the integration domain and, optionally, of the nodal normals.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numba
import numpy as np
import scipy.sparse as sp

from mortar_contact.conditions.assembly_numpy import assemble_numpy
from mortar_contact.sparse import csr_from_triplets

#: 2D interfaces up to this many segmented pairs, and 3D ones whose derivatives are not
#: needed (the geometrically linear kinematics), are assembled by the vectorised NumPy
#: loop (:mod:`mortar_contact.conditions.assembly_numpy`), larger ones and the other 3D
#: ones by the compiled element loop, whose compilation costs seconds
NUMPY_MAX_PAIRS = 20000
NUMPY_DIMS = (2,)


def vectorised(n_pairs: int, dim: int = 2, values_only: bool = False) -> bool:
    """Whether an interface of ``n_pairs`` segmented pairs in ``dim`` dimensions takes the
    NumPy implementations (the assembly and the NumPy twins of the generated kernels,
    equal to them to round-off) instead of the compiled ones: in 2D, and in 3D for the
    values alone (``values_only``), up to ``NUMPY_MAX_PAIRS``."""
    return (dim in NUMPY_DIMS or values_only) and n_pairs <= NUMPY_MAX_PAIRS


@dataclass
class MortarOperators:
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
    #: slave nodes whose rows of ``G`` and ``dD`` were assembled (None: all)
    rows: np.ndarray | None = None
    #: builds ``(G, dD)`` with the rows of a given slave-node mask from the stored moments
    derivatives: Callable[[np.ndarray], tuple[sp.csr_matrix, sp.csr_matrix]] | None = None
    #: builds ``C`` at other multipliers from the stored moments (the geometry is the same)
    force_tangent: Callable[[np.ndarray], sp.csr_matrix] | None = None
    #: the covered parts :math:`\int N_j` measured in reference facet sizes (the area of
    #: the nominal pressure), when the assembler was given them
    D_ref: np.ndarray | None = None
    #: the nodal normals the operators were assembled with
    normals: np.ndarray | None = None
    #: covered fraction of every slave facet (the covered part of its area over its area)
    facet_coverage: np.ndarray | None = None
    #: the segmentation the operators were integrated on (set by the driver)
    segmentation: object | None = None
    #: the derivative of ``normals`` (dim n_slave, n_dofs) when they vary, else None
    normal_derivative: sp.spmatrix | None = None
    #: the constraint matrix of the gap at fixed operators, (n_dofs, n_slave), where it is
    #: not ``Bt``: a smoothed master's gap is measured on its curve while the forces act
    #: through its facets (None: the gap's is ``Bt``)
    Bg: sp.csr_matrix | None = None
    #: the mortar matrix of the gap, (n_slave, n_master), where it is not ``M`` (the
    #: smoothed master's, :math:`\tilde M_{jl} = \sum_e \int \Phi_j C_l`)
    Mg: sp.csr_matrix | None = None
    #: ``along(directions, d_directions, lam)``: the same operators contracted with
    #: another nodal vector field (a tangent instead of the normal; ``d_directions`` its
    #: derivative, as ``normal_derivative``; set by the 2D assembly)
    along: Callable | None = None
    #: (n_dofs, n_dofs) row transformation P that makes the slave block of ``P Bt``
    #: diagonal, where the dual basis is built on a transformed slave basis (quadratic 3D
    #: facets, :mod:`mortar_contact.conditions.mortar_quadratic3`); None: Bt's is
    slave_rows: sp.csr_matrix | None = None


def reference_weights(
    de: np.ndarray, pair_slave: np.ndarray, slave_facets: np.ndarray, scale: np.ndarray,
    n_nodes: int,
) -> np.ndarray:  # fmt: skip
    """:math:`D^0_j = \\sum_e (A^0_e / A_e) \\sum_{\\text{pairs of } e} D^e_j`: the covered
    part of every slave node's shape function with each facet's area taken in the
    reference configuration (``scale`` (n_sf,) = reference / current facet size). The
    nodal force :math:`D_{jj}\\lambda_j` divided by it is the nominal pressure, force per
    reference area; ``de`` (n_pairs, ks) are the pair moments :math:`\\int N_i`."""
    out = np.zeros(n_nodes)
    np.add.at(out, slave_facets[pair_slave].ravel(), (de * scale[pair_slave, None]).ravel())
    return out


def with_derivative_rows(mo: MortarOperators, rows: np.ndarray) -> MortarOperators:
    """``mo`` with the rows of ``G`` and ``dD`` of (at least) the slave nodes ``rows``
    (boolean mask). Only these rows enter a Newton system whose constraints are the
    active nodes, so they are built once that set is known."""
    if mo.rows is None or not np.any(rows & ~mo.rows):
        return mo
    want = rows | mo.rows
    G, dD = mo.derivatives(want)
    return replace(mo, G=G, dD=dD, rows=want)


@numba.njit(cache=True)
def dual_coefficients(me, ks, a, da):
    """Dual coefficients :math:`A = D_e M_e^{-1}` of every element from its moments
    ``me = [Me (ks*ks), De (ks)]`` and their derivative
    :math:`\\partial A_{ir}/\\partial (M_e)_{ab} = -A_{ia} (M_e^{-1})_{br}`,
    :math:`\\partial A_{ir}/\\partial (D_e)_a = \\delta_{ia} (M_e^{-1})_{ar}`."""
    nmom = ks * ks + ks
    for e in range(me.shape[0]):
        Me = np.empty((ks, ks))
        for i in range(ks):
            for k in range(ks):
                Me[i, k] = me[e, i * ks + k]
        Mi = np.linalg.inv(Me)
        for i in range(ks):
            for r in range(ks):
                a[e, i, r] = me[e, ks * ks + i] * Mi[i, r]
        for i in range(ks):
            for r in range(ks):
                row = i * ks + r
                for c in range(nmom):
                    da[e, row, c] = 0.0
                for aa in range(ks):
                    for b in range(ks):
                        da[e, row, aa * ks + b] = -a[e, i, aa] * Mi[b, r]
                da[e, row, ks * ks + i] = Mi[i, r]


@numba.njit(cache=True)
def _assemble(
    dim, ks, km, ptr, p_mf, vals, jac, a, da, sf, mf, xs, xm, nrm, lam, s_dofs, m_dofs, with_c,
    standard, rows, with_ops, mark, D, gap, Mr, Mc, Mv, Gr, Gc, Gv, Br, Bc, Bv, dDr, dDc, dDv,
    Cr, Cc, Cv, Dsr, Dsc, Dsv,
):  # fmt: skip
    """Loop over slave elements: D, M, weighted gap and their derivatives as COO triplets.

    The rows of ``G`` and ``dD`` are written only for the slave nodes with ``rows[j]``;
    ``M``, ``B^T`` and ``D_jk`` only when ``with_ops``. The derivative entries of one
    element are first summed on its distinct DOFs (its slave nodes and the master nodes of
    all its pairs; ``mark`` (n_dofs,) holds -1 and maps a DOF to its local index), so G
    and dD get one triplet per row and distinct DOF and C one per pair of distinct DOFs:
    the dual coefficients of an element depend on all of its pairs, which would otherwise
    repeat every column once per pair."""
    nc = dim * (ks + km)
    kk2 = ks * ks
    qoff = kk2 + ks
    nmom = kk2 + ks
    ids = 0
    im = 0
    ig = 0
    ib = 0
    idd = 0
    ic = 0
    # scratch of one element, sized for the element with the most pairs
    max_pairs = 1
    for e in range(ptr.shape[0] - 1):
        max_pairs = max(max_pairs, ptr[e + 1] - ptr[e])
    cap = nc * max_pairs
    loc = np.empty(cap, dtype=np.int64)
    ud = np.empty(cap, dtype=np.int64)
    gl = np.zeros(cap)
    dl = np.zeros(cap)
    crow = np.zeros(cap, dtype=np.bool_)
    Cl = np.zeros((cap, cap))
    H = np.empty((ks, dim, nmom))
    # derivative of the element moments m = [Me, De] (summed over its pairs) w.r.t. its
    # distinct DOFs, and H applied to it
    S = np.empty((nmom, cap))
    EH = np.empty((ks, dim, cap))
    Wg = np.empty(ks)
    vg = np.empty(nmom)
    mmark = np.full(xm.shape[0], -1, dtype=np.int64)
    mnode = np.empty(km * max_pairs, dtype=np.int64)
    Wm = np.empty((km * max_pairs, ks))
    for e in range(ptr.shape[0] - 1):
        p0 = ptr[e]
        p1 = ptr[e + 1]
        npair = p1 - p0
        if npair == 0:
            continue
        # C has entries only for an element with a loaded node
        loaded = False
        for i in range(ks):
            if with_c and lam[sf[e, i]] != 0.0:
                loaded = True
        # global DOF of each local coordinate (q, k) and its distinct index
        nu = 0
        for q in range(npair):
            p = p0 + q
            for k in range(nc):
                if k < dim * ks:
                    dof = s_dofs[sf[e, k // dim], k % dim]
                else:
                    dof = m_dofs[mf[p_mf[p], (k - dim * ks) // dim], k % dim]
                if mark[dof] < 0:
                    mark[dof] = nu
                    ud[nu] = dof
                    nu += 1
                loc[nc * q + k] = mark[dof]
        if loaded:
            for r in range(nu):
                crow[r] = False
                for u in range(nu):
                    Cl[r, u] = 0.0
        any_row = False
        for i in range(ks):
            if rows[sf[e, i]]:
                any_row = True
        if not standard and (loaded or any_row):
            for c in range(nmom):
                for u in range(nu):
                    S[c, u] = 0.0
            for q in range(npair):
                for c in range(nmom):
                    for k in range(nc):
                        S[c, loc[nc * q + k]] += jac[p0 + q, c, k]
        for i in range(ks):
            j = sf[e, i]
            lj = lam[j] if with_c else 0.0
            rj = rows[j]
            De = 0.0
            for q in range(npair):
                De += vals[p0 + q, kk2 + i]
            D[j] += De
            if rj:
                for u in range(nu):
                    gl[u] = 0.0
                    dl[u] = 0.0
                for q in range(npair):
                    for k in range(nc):
                        dl[loc[nc * q + k]] += jac[p0 + q, kk2 + i, k]
                for u in range(nu):
                    dDr[idd] = j
                    dDc[idd] = ud[u]
                    dDv[idd] = dl[u]
                    idd += 1
            # slave part of the gap: -sum_k D_jk n_j . x_k; dual: D_jk = delta_jk De,
            # standard: D_jk = int N_j N_k
            for kk in range(ks if standard else 1):
                if standard:
                    inode = kk
                    col = i * ks + kk
                else:
                    inode = i
                    col = kk2 + i
                kn = sf[e, inode]
                w = 0.0
                for q in range(npair):
                    w += vals[p0 + q, col]
                if with_ops:
                    Dsr[ids] = j
                    Dsc[ids] = kn
                    Dsv[ids] = w
                    ids += 1
                nxs = 0.0
                for c in range(dim):
                    nxs += nrm[j, c] * xs[kn, c]
                gap[j] -= w * nxs
                for c in range(dim):
                    if rj:
                        gl[mark[s_dofs[kn, c]]] -= w * nrm[j, c]
                    if with_ops:
                        Br[ib] = s_dofs[kn, c]
                        Bc[ib] = j
                        Bv[ib] = -w * nrm[j, c]
                        ib += 1
                if not (rj or lj != 0.0):
                    continue
                for q in range(npair):
                    for k in range(nc):
                        dd = jac[p0 + q, col, k]
                        u = loc[nc * q + k]
                        if rj:
                            gl[u] -= nxs * dd
                        if lj != 0.0:
                            for c in range(dim):
                                r = mark[s_dofs[kn, c]]
                                Cl[r, u] -= lj * nrm[j, c] * dd
                                crow[r] = True
            # master part: M_jl = sum_r a_ir Q_rl per pair, gap += M_jl n_j . x_l. Its
            # derivative has the own-pair term a_ir dQ_rl and the dual-basis term
            # dA_ir Q_rl; the latter is summed before it is spread: for G over all
            # (pair, l) with weight n_j . x_l (through da, with no dA), for C per element
            # after this loop
            need_d = rj or lj != 0.0
            if need_d:
                for r in range(ks):
                    Wg[r] = 0.0
            for pp in range(npair):
                p = p0 + pp
                for l in range(km):  # noqa: E741
                    ml = mf[p_mf[p], l]
                    mv = 0.0
                    for r in range(ks):
                        mv += a[e, i, r] * vals[p, qoff + r * km + l]
                    if with_ops:
                        Mr[im] = j
                        Mc[im] = ml
                        Mv[im] = mv
                        im += 1
                    nxm = 0.0
                    for c in range(dim):
                        nxm += nrm[j, c] * xm[ml, c]
                    gap[j] += mv * nxm
                    for c in range(dim):
                        if rj:
                            gl[mark[m_dofs[ml, c]]] += mv * nrm[j, c]
                        if with_ops:
                            Br[ib] = m_dofs[ml, c]
                            Bc[ib] = j
                            Bv[ib] = mv * nrm[j, c]
                            ib += 1
                    if not need_d:
                        continue
                    for r in range(ks):
                        Wg[r] += nxm * vals[p, qoff + r * km + l]
                    for k in range(nc):
                        dm = 0.0
                        for r in range(ks):
                            dm += a[e, i, r] * jac[p, qoff + r * km + l, k]
                        u = loc[nc * pp + k]
                        if rj:
                            gl[u] += nxm * dm
                        if lj != 0.0:
                            for c in range(dim):
                                r = mark[m_dofs[ml, c]]
                                Cl[r, u] += lj * nrm[j, c] * dm
                                crow[r] = True
            if need_d and not standard:
                if rj:
                    for c in range(nmom):
                        s = 0.0
                        for r in range(ks):
                            s += da[e, i * ks + r, c] * Wg[r]
                        vg[c] = s
                    for u in range(nu):
                        s = 0.0
                        for c in range(nmom):
                            s += vg[c] * S[c, u]
                        gl[u] += s
            if rj:
                for u in range(nu):
                    Gr[ig] = j
                    Gc[ig] = ud[u]
                    Gv[ig] = gl[u]
                    ig += 1
        if loaded and not standard:
            # dual-basis term of C: sum_i lam_i n_i,c sum_r dA_ir Q_rl, summed per distinct
            # master node (W_mr = sum of Q_rl over the (pair, l) at that node, the same for
            # every row i) and through H_rcc' = sum_i lam_i n_i,c da_ir,c' (no dA is formed),
            # applied to the element-moment derivative S once per distinct DOF;
            # mmark maps a master node to its index among the element's distinct ones
            nmn = 0
            for pp in range(npair):
                p = p0 + pp
                for l in range(km):  # noqa: E741
                    ml = mf[p_mf[p], l]
                    if mmark[ml] < 0:
                        mmark[ml] = nmn
                        mnode[nmn] = ml
                        for r in range(ks):
                            Wm[nmn, r] = 0.0
                        nmn += 1
                    mi = mmark[ml]
                    for r in range(ks):
                        Wm[mi, r] += vals[p, qoff + r * km + l]
            for r in range(ks):
                for c in range(dim):
                    for cc in range(nmom):
                        s = 0.0
                        for i in range(ks):
                            j = sf[e, i]
                            s += lam[j] * nrm[j, c] * da[e, i * ks + r, cc]
                        H[r, c, cc] = s
            for u in range(nu):
                for r in range(ks):
                    for c in range(dim):
                        s = 0.0
                        for cc in range(nmom):
                            s += H[r, c, cc] * S[cc, u]
                        EH[r, c, u] = s
            for mi in range(nmn):
                ml = mnode[mi]
                for c in range(dim):
                    row = mark[m_dofs[ml, c]]
                    crow[row] = True
                    for u in range(nu):
                        s = 0.0
                        for r in range(ks):
                            s += EH[r, c, u] * Wm[mi, r]
                        Cl[row, u] += s
            for mi in range(nmn):
                mmark[mnode[mi]] = -1
        if loaded:
            for r in range(nu):
                if not crow[r]:
                    continue
                for u in range(nu):
                    Cr[ic] = ud[r]
                    Cc[ic] = ud[u]
                    Cv[ic] = Cl[r, u]
                    ic += 1
        for u in range(nu):
            mark[ud[u]] = -1
    return im, ig, ib, idd, ic, ids


def _distinct_dofs(
    npair: np.ndarray,
    pair_master: np.ndarray,
    master_facets: np.ndarray,
    n_master: int,
    dim: int,
    ks: int,
) -> np.ndarray:
    """Upper bound of the distinct DOFs of every slave element: its slave nodes and the
    distinct master nodes of its pairs (pairs sorted by slave element)."""
    elem = np.repeat(np.arange(npair.shape[0], dtype=np.int64), npair)
    nodes = master_facets[pair_master]  # (n_pairs, km)
    key = np.unique((elem[:, None] * n_master + nodes).ravel())
    n_mn = np.bincount(key // n_master, minlength=npair.shape[0])
    return dim * (ks + n_mn)


def _counts(
    npair: np.ndarray, nu: np.ndarray, dim: int, ks: int, km: int, standard: bool,
    loaded: np.ndarray, nrows: np.ndarray, with_ops: bool,
) -> tuple[int, ...]:  # fmt: skip
    """Triplet counts (upper bounds) of M, G, B^T, dD, C and the slave block D_jk;
    ``nu`` (n_sf,) bounds the distinct DOFs of each slave element, ``loaded`` (n_sf,) is
    the number of its nodes with a non-zero multiplier (only those contribute to C),
    ``nrows`` the number with a row of G and dD."""
    P = npair.astype(np.int64)
    nz = P > 0
    nl = loaded[nz].astype(np.int64)
    nr = nrows[nz].astype(np.int64)
    U = nu[nz].astype(np.int64)
    P = P[nz]
    nk = ks if standard else 1  # slave nodes coupled to each multiplier in one element
    ops = int(with_ops)
    n_m = ops * int(np.sum(ks * km * P))
    n_g = int(np.sum(nr * U))
    n_b = ops * int(np.sum(ks * (nk * dim + P * km * dim)))
    n_d = int(np.sum(nr * U))
    n_c = int(np.sum((nl > 0) * U * U))
    n_s = ops * int(ks * nk * P.shape[0])
    return n_m, n_g, n_b, n_d, n_c, n_s


def assemble_operators(
    vals: np.ndarray,
    jac: np.ndarray,
    a: np.ndarray,
    da: np.ndarray,
    xs: np.ndarray,
    xm: np.ndarray,
    slave_facets: np.ndarray,
    master_facets: np.ndarray,
    pair_slave: np.ndarray,
    pair_master: np.ndarray,
    normals: np.ndarray,
    s_dofs: np.ndarray,
    m_dofs: np.ndarray,
    n_dofs: int,
    lam: np.ndarray | None,
    standard: bool,
    rows: np.ndarray | None = None,
    fill_jac: Callable[[np.ndarray], None] | None = None,
    values_only: bool = False,
) -> MortarOperators:
    """Sum the pair moments into D, M, the weighted gap and their linearisation.

    ``vals`` (n_pairs, nv) and ``jac`` (n_pairs, nv, nc) are the pair moments and their
    derivatives, sorted by slave facet (``pair_slave`` non-decreasing); ``a`` (n_sf, ks, ks)
    and ``da`` (n_sf, ks*ks, ks*ks + ks) the dual coefficients of every slave element and
    their derivative with respect to its summed moments ``[Me, De]`` (identity and zero
    for standard multipliers). ``rows`` (n_slave,) bool restricts the rows of ``G`` and
    ``dD`` to those slave nodes (the others are zero; :func:`with_derivative_rows` adds
    them later). ``jac`` then needs only the pairs of slave elements with such a node or
    a loaded one; ``fill_jac(mask)`` completes it in place for the elements of the slave
    nodes in ``mask`` before later rows are built. ``values_only``: no derivatives will be
    asked for (``jac`` and ``da`` are not read; see :func:`vectorised`).
    """
    dim = xs.shape[1]
    ks = slave_facets.shape[1]
    km = master_facets.shape[1]
    n_s = xs.shape[0]
    n_sf = slave_facets.shape[0]
    npair = np.bincount(pair_slave, minlength=n_sf)
    ptr = np.concatenate([[0], np.cumsum(npair)]).astype(np.int64)
    with_c = lam is not None
    lam_arr = np.zeros(n_s) if lam is None else np.ascontiguousarray(lam, dtype=float)
    if fill_jac is not None and not jac.flags.c_contiguous:
        raise ValueError("jac must be C-contiguous when fill_jac completes it in place")
    args = (
        dim, ks, km, ptr, np.ascontiguousarray(pair_master, dtype=np.int64),
        np.ascontiguousarray(vals), np.ascontiguousarray(jac),
        np.ascontiguousarray(a), np.ascontiguousarray(da),
        np.ascontiguousarray(slave_facets, dtype=np.int64),
        np.ascontiguousarray(master_facets, dtype=np.int64),
        np.ascontiguousarray(xs, dtype=float), np.ascontiguousarray(xm, dtype=float),
        np.ascontiguousarray(normals, dtype=float),
    )  # fmt: skip
    dofs = (np.ascontiguousarray(s_dofs, dtype=np.int64),
            np.ascontiguousarray(m_dofs, dtype=np.int64))  # fmt: skip

    nu = _distinct_dofs(
        npair,
        np.asarray(pair_master, dtype=np.int64),
        np.asarray(master_facets, dtype=np.int64),
        xm.shape[0],
        dim,
        ks,
    )
    mark = np.full(n_dofs, -1, dtype=np.int64)

    numpy_loop = vectorised(pair_slave.shape[0], dim, values_only)

    def run(mask: np.ndarray, c: bool, ops: bool, lam_c: np.ndarray = lam_arr):
        if numpy_loop:
            return assemble_numpy(
                dim, ks, km, args[5], args[6], args[7], args[8], args[9], args[10],
                np.asarray(pair_slave, dtype=np.int64), args[4], args[11], args[12], args[13],
                lam_c, *dofs, c, standard, np.asarray(mask, dtype=bool), ops, n_dofs,
            )  # fmt: skip
        loaded = np.count_nonzero(lam_c[slave_facets] != 0.0, axis=1) if c else npair * 0
        nrows = np.count_nonzero(mask[slave_facets], axis=1)
        n_m, n_g, n_b, n_d, n_c, n_ds = _counts(npair, nu, dim, ks, km, standard, loaded,
                                                nrows, ops)  # fmt: skip
        D = np.zeros(n_s)
        gap = np.zeros(n_s)
        t = [
            (np.empty(k, np.int64), np.empty(k, np.int64), np.empty(k))
            for k in (n_m, n_g, n_b, n_d, n_c, n_ds)
        ]
        (Mr, Mc, Mv), (Gr, Gc, Gv), (Br, Bc, Bv), (dDr, dDc, dDv), (Cr, Cc, Cv), (Sr, Sc, Sv) = t
        counts = _assemble(
            *args, lam_c, *dofs, c, standard, mask.astype(np.bool_), ops, mark, D, gap,
            Mr, Mc, Mv, Gr, Gc, Gv, Br, Bc, Bv, dDr, dDc, dDv, Cr, Cc, Cv, Sr, Sc, Sv,
        )  # fmt: skip
        shapes = ((n_s, xm.shape[0]), (n_s, n_dofs), (n_dofs, n_s), (n_s, n_dofs),
                  (n_dofs, n_dofs), (n_s, n_s))  # fmt: skip
        mats = [
            csr_from_triplets(v[:k], r[:k], cc[:k], shape)
            for (r, cc, v), k, shape in zip(t, counts, shapes, strict=True)
        ]
        return D, gap, mats

    def derivatives(mask: np.ndarray) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        mask = np.asarray(mask, dtype=bool)
        if fill_jac is not None:
            fill_jac(mask)
        _, _, mats = run(mask, False, False)
        return mats[1], mats[3]

    def force_tangent(lam_new: np.ndarray) -> sp.csr_matrix:
        lam_new = np.ascontiguousarray(lam_new, dtype=float)
        if fill_jac is not None:
            fill_jac(lam_new != 0.0)
        _, _, mats = run(np.zeros(n_s, dtype=bool), True, False, lam_new)
        return mats[4]

    rows_arr = np.ones(n_s, dtype=bool) if rows is None else np.asarray(rows, dtype=bool)
    D, gap, (M, G, Bt, dD, C, Ds) = run(rows_arr, with_c, True)
    return MortarOperators(
        D=D, gap=gap, M=M, G=G, Bt=Bt, dD=dD, C=C if with_c else None, Ds=Ds,
        rows=None if rows is None else rows_arr.copy(), derivatives=derivatives,
        force_tangent=force_tangent,
    )  # fmt: skip


def add_normal_variation(
    mo: MortarOperators,
    dn: sp.spmatrix,
    xs: np.ndarray,
    xm: np.ndarray,
    lam: np.ndarray | None,
    s_dofs: np.ndarray,
    m_dofs: np.ndarray,
) -> MortarOperators:
    """Add the nodal-normal variation to ``G`` and ``C``.

    ``dn`` (dim n_slave, n_dofs): derivative of the nodal normals, row ``dim j + c`` for
    component c of :math:`n_j`. With the gap vector :math:`v_j = \\sum_l M_{jl} x_l -
    \\sum_k D_{jk} x_k`: :math:`\\delta\\tilde g_j \\mathrel{+}= v_j\\cdot\\delta n_j` and
    :math:`\\delta f \\mathrel{+}= \\lambda_j (-D_{jk}, M_{jl})\\,\\delta n_j`.
    """
    dim = xs.shape[1]
    n_s = xs.shape[0]
    n_dofs = mo.G.shape[1]
    v = mo.M @ xm - mo.Ds @ xs  # (n_s, dim) gap vectors
    dn = sp.csr_matrix(dn)

    def variation(mask: np.ndarray | None) -> sp.csr_matrix:
        # v_j . dn_j on the rows of the slave nodes in mask (all when None)
        w = v if mask is None else v * mask[:, None]
        rows = np.repeat(np.arange(n_s), dim)
        V = sp.csr_matrix((w.ravel(), (rows, np.arange(n_s * dim))), shape=(n_s, n_s * dim))
        return V @ dn

    G = (mo.G + variation(mo.rows)).tocsr()
    derivatives = None
    if mo.derivatives is not None:
        inner = mo.derivatives

        def derivatives(mask: np.ndarray) -> tuple[sp.csr_matrix, sp.csr_matrix]:
            G_rows, dD_rows = inner(mask)
            return (G_rows + variation(mask)).tocsr(), dD_rows

    Dc = mo.Ds.tocoo()
    Mc = mo.M.tocoo()
    comp = np.arange(dim)
    r_s = s_dofs[Dc.col][:, comp].ravel()
    c_s = (dim * Dc.row[:, None] + comp).ravel()
    r_m = m_dofs[Mc.col][:, comp].ravel()
    c_m = (dim * Mc.row[:, None] + comp).ravel()

    def normal_part(lam_c: np.ndarray) -> sp.csr_matrix:
        # B_n (n_dofs, dim n_s): -lam_j D_jk at (dof(k, c), dim j + c), lam_j M_jl at
        # (dof(l, c), dim j + c); its product with dn is the normal part of C
        v_s = np.repeat(-lam_c[Dc.row] * Dc.data, dim)
        v_m = np.repeat(lam_c[Mc.row] * Mc.data, dim)
        Bn = sp.csr_matrix(
            (np.concatenate([v_s, v_m]), (np.concatenate([r_s, r_m]), np.concatenate([c_s, c_m]))),
            shape=(n_dofs, n_s * dim),
        )
        return Bn @ dn

    C = mo.C
    if lam is not None and C is not None:
        C = (C + normal_part(lam)).tocsr()
    force_tangent = None
    if mo.force_tangent is not None:
        inner_c = mo.force_tangent

        def force_tangent(lam_new: np.ndarray) -> sp.csr_matrix:
            lam_new = np.asarray(lam_new, dtype=float)
            return (inner_c(lam_new) + normal_part(lam_new)).tocsr()

    return replace(mo, G=G, C=C, derivatives=derivatives, force_tangent=force_tangent)


def with_smoothed_gap(mo: MortarOperators, ms: MortarOperators) -> MortarOperators:
    """The operators ``mo`` of the facets with the gap, its derivative ``G``, its
    constraint matrix ``Bg`` and its ``Mg`` taken from ``ms``, those of the smoothed
    master (:mod:`mortar_contact.conditions.smoothing`, ``smoothing3d``): the gap is
    measured on the smooth surface, the contact forces act through the facets."""
    inner, inner_s = mo.derivatives, ms.derivatives

    def derivatives(mask: np.ndarray) -> tuple[sp.csr_matrix, sp.csr_matrix]:
        return inner_s(mask)[0], inner(mask)[1]

    return replace(mo, gap=ms.gap, G=ms.G, Bg=ms.Bt, Mg=ms.M, derivatives=derivatives)
