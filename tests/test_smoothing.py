"""The smoothed 2D master (conditions.smoothing): its curve, its pair kernel and the
assembled operators on it, against exact values and central differences."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from mortar_contact.conditions._generated import smooth_line2 as gen
from mortar_contact.conditions._generated import smooth_line2_ref as ref
from mortar_contact.conditions.mortar_line2 import assemble_mortar_line2
from mortar_contact.conditions.normals import line2_normals
from mortar_contact.conditions.smoothing import hermite_master_curve
from mortar_contact.segmentation.line2 import segment_line2
from tests.test_finite_strain import test_deformed_frictional_patch_is_exact as deformed_patch
from tests.test_kernels import random_pairs
from tests.test_mortar_linearization import M_DOFS, MF, S_DOFS, SF, chain, configuration2d

RNG = np.random.default_rng(7)


def open_chain(n: int) -> np.ndarray:
    return np.stack([np.arange(n - 1), np.arange(1, n)], axis=1)


def arc_lengths(n: int) -> np.ndarray:
    return np.cumsum(np.r_[0.0, RNG.uniform(0.5, 1.5, n - 1)])


def along_segments(s: np.ndarray, facets: np.ndarray, eta: np.ndarray) -> np.ndarray:
    """Reference arc length at the master coordinates eta of every segment."""
    a, b = s[facets[:, 0]], s[facets[:, 1]]
    return a[:, None] + (eta[None, :] + 1) / 2 * (b - a)[:, None]


def test_curve_reproduces_affine_fields_and_parabolas():
    """On a straight reference master with uneven spacing, every affine field of the arc
    length is the faceted master itself, and a parabola of it is reproduced exactly (the
    end segments with their one-sided tangents too)."""
    n = 9
    s = arc_lengths(n)
    X = np.stack([s, 0 * s], axis=1) @ np.array([[0.8, 0.6], [-0.6, 0.8]])  # inclined
    mf = open_chain(n)
    curve = hermite_master_curve(X, mf)
    eta = np.linspace(-1, 1, 7)
    np.testing.assert_allclose(curve.coeff.sum(axis=1), np.tile([1.0, 0, 0, 0], (n - 1, 1)),
                               atol=1e-14)  # fmt: skip
    A = np.array([[1.1, 0.2], [-0.3, 0.9]])
    x = X @ A.T + np.array([0.4, -2.0])
    faceted = (1 - eta)[None, :, None] / 2 * x[mf[:, 0], None] + (1 + eta)[None, :, None] / 2 * x[
        mf[:, 1], None
    ]
    np.testing.assert_allclose(curve.points(x, eta), faceted, rtol=0, atol=1e-13)
    x = np.stack([s, 0.05 * s**2 - 0.1 * s], axis=1)
    se = along_segments(s, mf, eta)
    exact = np.stack([se, 0.05 * se**2 - 0.1 * se], axis=2)
    pts = curve.points(x, eta)
    np.testing.assert_allclose(pts, exact, rtol=0, atol=1e-13)
    # a single segment has chords at both ends: the faceted segment
    one = hermite_master_curve(X[:2], open_chain(2))
    np.testing.assert_allclose(one.points(x[:2], eta)[0], (1 - eta)[:, None] / 2 * x[0]
                               + (1 + eta)[:, None] / 2 * x[1], atol=1e-14)  # fmt: skip


def test_symmetric_end_meets_the_line_at_a_right_angle():
    """A master ending on the symmetry line x = 0 whose deformed shape is even in x (the
    indented top of a half model): the curve leaves the line horizontally, up to the
    quartic term of the shape: its slope there is that of the parabola through the first
    three nodes, -6 c h^3 for c s^4."""
    h = 0.2
    s = h * np.arange(11)
    X = np.stack([s, 0 * s], axis=1)
    curve = hermite_master_curve(X, open_chain(11))
    for c in (0.0, 0.3):
        x = np.stack([s, -0.1 * s**2 + c * s**4], axis=1)
        d_eta = np.einsum("kp,p,kc->c", curve.coeff[0], [0.0, 1.0, -2.0, 3.0],
                          x[curve.stencil[0]])  # fmt: skip
        assert abs(d_eta[1] / d_eta[0] - (-6 * c * h**3)) <= 1e-13


def test_curve_is_c1_and_keeps_corners():
    """Neighbouring segments share the tangent at their node; a node where the reference
    polyline turns by more than CORNER_ANGLE keeps its kink."""
    t = np.linspace(0, 1.2, 8)
    X = np.stack([np.cos(t), np.sin(t)], axis=1)
    X = np.vstack([X, X[-1] + [-0.1, -0.3], X[-1] + [-0.2, -0.6]])  # a 93 deg turn
    mf = open_chain(X.shape[0])
    curve = hermite_master_curve(X, mf)
    x = X + 0.02 * RNG.standard_normal(X.shape)
    powers_d = lambda e: np.array([0.0, 1.0, 2 * e, 3 * e**2])  # noqa: E731
    dx = lambda k, e: np.einsum("kp,p,kc->c", curve.coeff[k], powers_d(e),  # noqa: E731
                                x[curve.stencil[k]])  # fmt: skip
    h = np.linalg.norm(X[mf[:, 1]] - X[mf[:, 0]], axis=1)
    for k in range(6):  # the smooth part: dx/ds continuous (dx/deta = h/2 dx/ds)
        left = dx(k, 1.0) / h[k]
        right = dx(k + 1, -1.0) / h[k + 1]
        np.testing.assert_allclose(left, right, rtol=1e-12, atol=1e-14)

    # the corner node 7: each side takes the derivative of the parabola through its own
    # nodes (5, 6, 7) and (7, 8, 9), so the kink stays
    def parabola_slope(k0, k1, k2, at):
        s_ref = np.r_[0.0, np.cumsum(np.linalg.norm(np.diff(X[[k0, k1, k2]], axis=0), axis=1))]
        coef = np.polyfit(s_ref, x[[k0, k1, k2]], 2)
        return 2 * coef[0] * s_ref[at] + coef[1]

    np.testing.assert_allclose(dx(6, 1.0), h[6] / 2 * parabola_slope(5, 6, 7, 2), atol=1e-12)
    np.testing.assert_allclose(dx(7, -1.0), h[7] / 2 * parabola_slope(7, 8, 9, 0), atol=1e-12)
    assert np.linalg.norm(dx(6, 1.0) / h[6] - dx(7, -1.0) / h[7]) > 0.5


def test_power_moments_twin_fd_and_by_hand():
    xs, xm, case = random_pairs(200)
    n = xs.shape[0]
    val, jac = np.empty((n, 8)), np.empty((n, 8, 8))
    gen.line2_pair_power_moments(xs, xm, case, val, jac)
    rv, rj = ref.line2_pair_power_moments(xs, xm, case)
    np.testing.assert_allclose(val, rv, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(jac, rj, rtol=1e-13, atol=1e-15)
    x = np.hstack([xs, xm])
    h = 1e-6
    fd = np.empty_like(jac)
    for k in range(8):
        e = np.zeros(8)
        e[k] = h
        vp, _ = ref.line2_pair_power_moments((x + e)[:, :4], (x + e)[:, 4:], case)
        vm, _ = ref.line2_pair_power_moments((x - e)[:, :4], (x - e)[:, 4:], case)
        fd[:, :, k] = (vp - vm) / (2 * h)
    assert np.abs(fd - jac).max() <= 1e-7 * np.abs(jac).max()
    # slave (0,0)-(2,0), master (1.5,1)-(0.5,1): xi in [-0.5, 0.5], eta = -2 xi, L = 2:
    # R_ip = int_{-1/2}^{1/2} N_i (-2 xi)^p dxi
    v, _ = ref.line2_pair_power_moments(
        np.array([[0.0, 0, 2, 0]]), np.array([[1.5, 1, 0.5, 1]]), np.array([[0.0, 1, 1, 0]])
    )
    g = np.polynomial.legendre.leggauss(6)
    xi, w = g[0] / 2, g[1] / 2
    by_hand = [
        np.sum(w * N * (-2 * xi) ** p) for N in ((1 - xi) / 2, (1 + xi) / 2) for p in range(4)
    ]
    np.testing.assert_allclose(v[0], by_hand, rtol=1e-14, atol=1e-15)


def smoothed_operators(xs, xm, u, normal_variation, n_fixed, lam):
    """The operators of the test chains on the master smoothed in its configuration
    ``xm`` (the reference)."""
    curve = hermite_master_curve(xm, MF)
    X, Y = xs + u[S_DOFS], xm + u[M_DOFS]
    cs, cm = np.repeat(np.arange(2), 3), np.tile(np.arange(3), 2)
    seg = segment_line2(X[SF[cs]], Y[MF[cm]], cs, cm)
    if normal_variation:
        normals = lambda cov: line2_normals(chain(SF), X, cov, S_DOFS, 14)  # noqa: E731
    else:
        normals = n_fixed
    out = assemble_mortar_line2(X, Y, SF, MF, seg.slave_facet, seg.master_facet, seg.case,
                                normals, S_DOFS, M_DOFS, 14, lam=lam,
                                master_curve=curve)  # fmt: skip
    return out, seg


@pytest.mark.parametrize("seed", [0, 1, 2])
@pytest.mark.parametrize("normal_variation", [False, True])
@pytest.mark.parametrize("overhang", [False, True])
def test_smoothed_tangent_matches_finite_differences(seed, normal_variation, overhang):
    xs, xm, rng = configuration2d(seed, overhang)
    lam = rng.uniform(0.2, 1.5, 3)
    n_fixed = line2_normals(chain(SF), xs)[0]
    o, seg = smoothed_operators(xs, xm, np.zeros(14), normal_variation, n_fixed, lam)
    assert o.M.shape == (3, 4)
    h = 1e-6
    Gfd, Cfd, Dfd = np.zeros((3, 14)), np.zeros((14, 14)), np.zeros((3, 14))
    for k in range(14):
        e = np.zeros(14)
        e[k] = h
        op, sp_ = smoothed_operators(xs, xm, e, normal_variation, n_fixed, lam)
        om, sm = smoothed_operators(xs, xm, -e, normal_variation, n_fixed, lam)
        np.testing.assert_array_equal(sp_.case, sm.case)
        Gfd[:, k] = (op.gap - om.gap) / (2 * h)
        Cfd[:, k] = (op.Bt @ lam - om.Bt @ lam) / (2 * h)
        Dfd[:, k] = (op.D - om.D) / (2 * h)
    assert np.abs(Gfd - o.G.toarray()).max() <= 1e-6 * np.abs(Gfd).max()
    assert np.abs(Cfd - o.C.toarray()).max() <= 1e-6 * np.abs(Cfd).max()
    assert np.abs(Dfd - o.dD.toarray()).max() <= 1e-6 * np.abs(Dfd).max()


@pytest.mark.parametrize("kinds", [("quad", "tri"), ("tri", "quad")], ids=["Q1-P1", "P1-Q1"])
@pytest.mark.parametrize("case", ["stick", "slip"])
def test_deformed_frictional_patch_on_the_smoothed_master_is_exact(kinds, case):
    """The finite-strain frictional patch (tests/test_finite_strain.py) on the smoothed
    master: its base is straight and deformed homogeneously, which the curve reproduces
    exactly, so displacements and both tractions stay exact to 1e-10."""
    deformed_patch(2, kinds, case, smooth_master=True)


def test_master_loads_of_a_uniform_pressure():
    """The nodal loads a uniform traction puts on the smoothed master,
    :math:`\\int C_l\\,ds`: the consistent ones :math:`\\int \\hat N_l\\,ds` of the faceted
    master on evenly spaced interior nodes and at a symmetry end (zero end derivative),
    but not at a free end (one-sided derivative; the defect is
    :math:`\\tfrac{1}{12}\\sum_e h_e (W^a_{e,l} - W^b_{e,l})` with :math:`W^{a,b}` the weights
    of the end derivatives): there the smoothed master does not pass the patch test."""
    n = 9
    h = 0.2
    X = np.stack([h * np.arange(n), np.zeros(n)], axis=1)
    planes = np.full(n, -1)
    planes[0] = 0  # node 0 on the symmetry line x = 0
    curve = hermite_master_curve(X, open_chain(n), planes=planes)
    # int_{-1}^{1} eta^p d eta * h / 2
    moments = h / 2 * np.array([2.0, 0.0, 2.0 / 3.0, 0.0])
    loads = np.zeros(n)
    np.add.at(loads, curve.stencil.ravel(), (curve.coeff @ moments).ravel())
    consistent = np.full(n, h)
    consistent[[0, -1]] = h / 2
    np.testing.assert_allclose(loads[:-3], consistent[:-3], rtol=1e-13)
    # free end: m_N = (x_{N-2} - 4 x_{N-1} + 3 x_N) / 2 shifts -h/24, h/6, -h/8 onto the
    # last three nodes
    np.testing.assert_allclose(loads[-3:], [h - h / 24, h + h / 6, 3 / 8 * h], rtol=1e-13)
    np.testing.assert_allclose(loads.sum(), h * (n - 1), rtol=1e-13)


def test_a_smoothed_master_is_refused_in_3d():
    m = skfem.MeshTet.init_tensor(*[np.linspace(0, 1, 2)] * 3).with_boundaries(
        {"top": lambda x: np.isclose(x[2], 1), "bottom": lambda x: np.isclose(x[2], 0)}
    )
    a, b = mc.Solid(m, E=1.0, nu=0.3, name="a"), mc.Solid(m, E=1.0, nu=0.3, name="b")
    with pytest.raises(mc.ContactInputError, match="smooth_master"):
        mc.ContactPair(slave=(a, "bottom"), master=(b, "top"), smooth_master=True)
    with pytest.raises(mc.ContactInputError, match="smooth_master"):
        mc.ContactPair(slave=(a, "bottom"), master=(b, "top"), smooth_master="yes")
