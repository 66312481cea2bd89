"""The assembled mortar linearisation (G, C, dD) matches central finite differences."""

import numpy as np
import pytest

from mortar_contact.conditions._generated import mortar_line2_ref as ref
from mortar_contact.conditions.mortar_line2 import assemble_mortar_line2
from mortar_contact.segmentation.line2 import segment_line2


def normals(xs):
    idx = [(None, 0, 1), (0, 1, 2), (1, 2, None)]
    x = np.zeros((3, 6))
    w = np.zeros((3, 2))
    for a, (p, c, q) in enumerate(idx):
        xp = xs[p] if p is not None else 2 * xs[c] - xs[q]
        xq = xs[q] if q is not None else 2 * xs[c] - xs[p]
        x[a] = np.r_[xp, xs[c], xq]
        w[a] = [p is not None, q is not None]
    n, dn = ref.line2_nodal_normal(x, w)
    return n, dn, np.array([[-1, 0, 1], [0, 1, 2], [1, 2, -1]])


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("normal_variation", [False, True])
@pytest.mark.parametrize("basis", ["dual", "standard"])
def test_tangent_matches_finite_differences(seed, normal_variation, basis):
    rng = np.random.default_rng(seed)
    xs = np.array([[0.0, 0.05], [1.0, 0.0], [2.1, 0.08]]) + 0.03 * rng.standard_normal((3, 2))
    xm = np.array([[2.5, -0.01], [1.6, 0.0], [0.7, -0.02], [-0.3, 0.01]])
    xm += 0.03 * rng.standard_normal((4, 2))
    sf = np.array([[0, 1], [1, 2]])
    mf = np.array([[0, 1], [1, 2], [2, 3]])
    s_dofs = np.arange(6).reshape(3, 2)
    m_dofs = 6 + np.arange(8).reshape(4, 2)
    lam = rng.uniform(0.2, 1.5, 3)

    def evaluate(u):
        X = xs + u[s_dofs]
        Y = xm + u[m_dofs]
        cs, cm = np.repeat(np.arange(2), 3), np.tile(np.arange(3), 2)
        seg = segment_line2(X[sf[cs]], Y[mf[cm]], cs, cm)
        n, dn, st = normals(X if normal_variation else xs)
        nd = (dn, st) if normal_variation else None
        out = assemble_mortar_line2(
            X, Y, sf, mf, seg.slave_facet, seg.master_facet, seg.case,
            n, s_dofs, m_dofs, 14, lam=lam, normal_derivative=nd, basis=basis,
        )  # fmt: skip
        return out, seg

    o, seg = evaluate(np.zeros(14))
    assert seg.case.sum() > 0  # partial overlaps are part of the test
    h = 1e-6
    Gfd, Cfd, Dfd = np.zeros((3, 14)), np.zeros((14, 14)), np.zeros((3, 14))
    for k in range(14):
        e = np.zeros(14)
        e[k] = h
        op, sp_ = evaluate(e)
        om, sm = evaluate(-e)
        np.testing.assert_array_equal(sp_.case, sm.case)
        Gfd[:, k] = (op.gap - om.gap) / (2 * h)
        Cfd[:, k] = (op.Bt @ lam - om.Bt @ lam) / (2 * h)
        Dfd[:, k] = (op.D - om.D) / (2 * h)
    assert np.abs(Gfd - o.G.toarray()).max() <= 1e-6 * np.abs(Gfd).max()
    assert np.abs(Cfd - o.C.toarray()).max() <= 1e-6 * np.abs(Cfd).max()
    assert np.abs(Dfd - o.dD.toarray()).max() <= 1e-6 * np.abs(Dfd).max()
    # B^T is the force per unit multiplier: it equals the gap gradient without the
    # variation of D, M and normals, i.e. its slave block is -D_jk n_j
    Bt = o.Bt.toarray()
    Ds = o.Ds.toarray()
    n0 = normals(xs)[0]
    for j in range(3):
        for k in range(3):
            np.testing.assert_allclose(Bt[s_dofs[k], j], -Ds[j, k] * n0[j], rtol=1e-12, atol=0)
    # D holds the row sums of the slave block (int N_j over the covered part)
    np.testing.assert_allclose(Ds.sum(axis=1), o.D, rtol=1e-12)
    if basis == "dual":
        assert np.count_nonzero(Ds - np.diag(np.diag(Ds))) == 0
    else:
        assert np.count_nonzero(Ds - np.diag(np.diag(Ds))) == 4  # tridiagonal chain
