"""Generated kernels: numba against the NumPy twin, derivatives against central differences,
and values against hand-computed mortar integrals."""

import numpy as np
import pytest

from mortar_contact.conditions._generated import mortar_line2 as gen
from mortar_contact.conditions._generated import mortar_line2_ref as ref
from mortar_contact.segmentation.line2 import segment_line2

RNG = np.random.default_rng(42)


def random_pairs(n):
    """Slave segments near (0,0)-(1,0), master segments above them, random partial overlap."""
    s1 = RNG.normal(0, 0.05, (n, 2))
    s2 = np.array([1.0, 0.0]) + RNG.normal(0, 0.05, (n, 2))
    c = RNG.uniform(-0.3, 1.3, n)
    ln = RNG.uniform(0.4, 1.2, n)
    m1 = np.stack([c + ln / 2, 0.05 + RNG.normal(0, 0.05, n)], 1)
    m2 = np.stack([c - ln / 2, 0.05 + RNG.normal(0, 0.05, n)], 1)
    seg = segment_line2(np.stack([s1, s2], 1), np.stack([m1, m2], 1), np.arange(n), np.arange(n))
    ok = seg.xi_b - seg.xi_a > 0.1  # non-degenerate: at least 5 % of the segment covered
    k = seg.slave_facet[ok]
    return np.hstack([s1, s2])[k], np.hstack([m1, m2])[k], seg.case[ok]


def moments(xs, xm, case):
    val = np.empty((xs.shape[0], 9))
    jac = np.empty((xs.shape[0], 9, 8))
    gen.line2_pair_moments(xs, xm, case, val, jac)
    return val, jac


def test_pair_moments_twin_and_fd():
    xs, xm, case = random_pairs(200)
    assert case[:, :2].sum() > 10 and case[:, 2:].sum() > 10  # partial overlaps present
    val, jac = moments(xs, xm, case)
    rv, rj = ref.line2_pair_moments(xs, xm, case)
    np.testing.assert_allclose(val, rv, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(jac, rj, rtol=1e-13, atol=1e-15)
    x = np.hstack([xs, xm])
    h = 1e-6
    fd = np.empty_like(jac)
    for k in range(8):
        e = np.zeros(8)
        e[k] = h
        vp, _ = moments(
            np.ascontiguousarray((x + e)[:, :4]), np.ascontiguousarray((x + e)[:, 4:]), case
        )
        vm, _ = moments(
            np.ascontiguousarray((x - e)[:, :4]), np.ascontiguousarray((x - e)[:, 4:]), case
        )
        fd[:, :, k] = (vp - vm) / (2 * h)
    err = np.abs(fd - jac).max() / np.abs(jac).max()
    assert err < 1e-6


def test_pair_moments_by_hand():
    # slave (0,0)-(2,0), master (1.5,1)-(0.5,1): overlap xi in [-0.5, 0.5], L = 2
    xs = np.array([[0.0, 0.0, 2.0, 0.0]])
    xm = np.array([[1.5, 1.0, 0.5, 1.0]])
    seg = segment_line2(xs.reshape(1, 2, 2), xm.reshape(1, 2, 2), [0], [0])
    val, _ = moments(xs, xm, seg.case)
    # x in [0.5, 1.5], N1 = 1 - x/2, N2 = x/2, master N1 = x - 0.5 (node 1 at x=1.5), N2 = 1.5 - x
    xg, wg = np.polynomial.legendre.leggauss(4)
    x = 1.0 + 0.5 * xg
    w = 0.5 * wg
    N = [1 - x / 2, x / 2]
    NM = [x - 0.5, 1.5 - x]
    expect = [
        np.sum(w * N[0] * N[0]), np.sum(w * N[0] * N[1]), np.sum(w * N[1] * N[1]),
        np.sum(w * N[0]), np.sum(w * N[1]),
        np.sum(w * N[0] * NM[0]), np.sum(w * N[0] * NM[1]),
        np.sum(w * N[1] * NM[0]), np.sum(w * N[1] * NM[1]),
    ]  # fmt: skip
    np.testing.assert_allclose(val[0], expect, rtol=1e-14)


def test_dual_basis_is_biorthogonal_on_partial_coverage():
    xs, xm, case = random_pairs(50)
    n = xs.shape[0]
    val, _ = moments(xs, xm, case)
    a = np.empty((n, 4))
    da = np.empty((n, 4, 5))
    gen.line2_dual_coefficients(np.ascontiguousarray(val[:, :5]), a, da)
    for i in range(n):
        Me = np.array([[val[i, 0], val[i, 1]], [val[i, 1], val[i, 2]]])
        A = a[i].reshape(2, 2)
        np.testing.assert_allclose(A @ Me, np.diag(val[i, 3:5]), rtol=1e-10, atol=1e-13)
    ra, rda = ref.line2_dual_coefficients(np.ascontiguousarray(val[:, :5]))
    np.testing.assert_allclose(a, ra, rtol=1e-12)
    np.testing.assert_allclose(da, rda, rtol=1e-12)
    me = val[:, :5].copy()
    step = 1e-7 * np.abs(me).max(axis=1)  # per element: overlaps range over many scales
    scale = np.abs(da).max(axis=(1, 2))
    for k in range(5):
        e = np.zeros_like(me)
        e[:, k] = step
        ap, _ = ref.line2_dual_coefficients(me + e)
        am, _ = ref.line2_dual_coefficients(me - e)
        fd = (ap - am) / (2 * step[:, None])
        rel = np.abs(fd - da[:, :, k]).max(axis=1) / scale
        assert rel.max() <= 1e-6


def test_full_coverage_gives_standard_dual_basis():
    # A = [[2, -1], [-1, 2]] is the dual basis of a fully covered linear segment
    val = np.array([[1 / 3, 1 / 6, 1 / 3, 0.5, 0.5]])
    a = np.empty((1, 4))
    da = np.empty((1, 4, 5))
    gen.line2_dual_coefficients(val, a, da)
    np.testing.assert_allclose(a[0], [2, -1, -1, 2], rtol=1e-14)


@pytest.mark.parametrize("flags", [(1.0, 1.0), (0.0, 1.0), (1.0, 0.0)])
def test_nodal_normal_fd_and_circle(flags):
    R = 3.0
    th0 = RNG.uniform(0.2, 0.5, 40)
    th1 = th0 + RNG.uniform(0.05, 0.3, 40)
    th = np.stack([th0, th1, th1 + RNG.uniform(0.05, 0.3, 40)], axis=1)
    x = np.concatenate(
        [np.stack([R * np.cos(th[:, k]), R * np.sin(th[:, k])], 1) for k in (0, 1, 2)], 1
    )
    w = np.tile(np.array(flags), (40, 1))
    n = np.empty((40, 2))
    dn = np.empty((40, 2, 6))
    dnw = np.empty((40, 2, 2))
    gen.line2_nodal_normal(x, w, n, dn, dnw)
    rn, rdn, rdnw = ref.line2_nodal_normal(x, w)
    np.testing.assert_allclose(n, rn, rtol=1e-13)
    np.testing.assert_allclose(dn, rdn, rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(dnw, rdnw, rtol=1e-12, atol=1e-14)
    h = 1e-6
    for k in range(6):
        e = np.zeros(6)
        e[k] = h
        npl = ref.line2_nodal_normal(x + e, w)[0]
        nmi = ref.line2_nodal_normal(x - e, w)[0]
        assert np.abs((npl - nmi) / (2 * h) - dn[:, :, k]).max() <= 1e-6 * np.abs(dn).max()
    # the derivative with respect to the weights (the covered fractions of the segments),
    # at weights inside (0, 1)
    wc = np.where(w > 0, RNG.uniform(0.2, 0.9, w.shape), 0.0)
    _, _, dnw = ref.line2_nodal_normal(x, wc)
    for k in range(2):
        if not w[0, k]:
            continue
        e = np.zeros(2)
        e[k] = h
        npl = ref.line2_nodal_normal(x, wc + e)[0]
        nmi = ref.line2_nodal_normal(x, wc - e)[0]
        assert np.abs((npl - nmi) / (2 * h) - dnw[:, :, k]).max() <= 1e-6 * np.abs(dnw).max()
    if flags == (1.0, 1.0):
        # circle traversed counter-clockwise: outward radial normal, exact to second order
        radial = x[:, 2:4] / R
        ang = np.arccos(np.clip(np.einsum("ij,ij->i", n, radial), -1, 1))
        dth = np.maximum(th[:, 2] - th[:, 1], th[:, 1] - th[:, 0])
        assert np.all(ang <= dth**2)
