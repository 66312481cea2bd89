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
from tests.test_patch import EXX, EYY, P, make_problem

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
    # the same statements in another order of evaluation: round-off of the cancelling
    # terms, relative to the largest entry
    np.testing.assert_allclose(val, rv, rtol=0, atol=1e-13 * np.abs(rv).max())
    np.testing.assert_allclose(jac, rj, rtol=0, atol=1e-13 * np.abs(rj).max())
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


@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
@pytest.mark.parametrize("nx", [(5, 7), (7, 3)], ids=["fine-slave", "coarse-slave"])
@pytest.mark.parametrize("geometry", ["reference", "current"])
def test_small_strain_patch_on_the_smoothed_master_is_exact(quad, nx, geometry):
    """The small-strain patch of tests/test_patch.py on the smoothed master (one end on
    the symmetry line x = 0, the other free): the gap of the straight master is exact on
    the curve and the forces act through the facets, so the uniform pressure and strain
    hold to 1e-10."""
    pr, _, _ = make_problem(quad, "alm", nx, settings=mc.NewtonSettings(geometry=geometry),
                            smooth_master=True)  # fmt: skip
    r = pr.solve()
    u = r.u[pr.node_dofs]
    ue = np.stack([EXX * pr.X[:, 0], EYY * (pr.X[:, 1] + 1)], axis=1)
    assert np.abs(u - ue).max() <= 1e-10 * np.abs(ue).max()
    np.testing.assert_allclose(r.pressure[0], P, rtol=1e-10)


def test_the_gap_is_smoothed_and_the_forces_are_not():
    """On a curved master the smoothed operators keep the facets' force matrix B^T and
    change the gap: its constraint matrix Bg is that of the curve, and the gap of a slave
    node on the curve is zero where the faceted one is not."""
    t = np.linspace(-0.6, 0.6, 7)
    xm = np.stack([np.sin(t), np.cos(t) - 1.0], axis=1)[::-1]  # a unit circle's top
    mf = open_chain(7)
    curve = hermite_master_curve(xm, mf)
    # slave nodes on the curve of the middle segments, eight per segment
    pts = curve.points(xm, np.linspace(-1, 1, 9)[:-1])[2:4].reshape(-1, 2)
    xs = pts[np.argsort(pts[:, 0])]
    sf = open_chain(xs.shape[0])
    cs = np.repeat(np.arange(sf.shape[0]), mf.shape[0])
    cm = np.tile(np.arange(mf.shape[0]), sf.shape[0])
    seg = segment_line2(xs[sf[cs]], xm[mf[cm]], cs, cm)
    n_s, n_m = xs.shape[0], xm.shape[0]
    s_dofs = np.arange(2 * n_s).reshape(n_s, 2)
    m_dofs = 2 * n_s + np.arange(2 * n_m).reshape(n_m, 2)
    normals = np.tile([0.0, -1.0], (n_s, 1))
    args = (xs, xm, sf, mf, seg.slave_facet, seg.master_facet, seg.case, normals, s_dofs,
            m_dofs, 2 * (n_s + n_m))  # fmt: skip
    flat = assemble_mortar_line2(*args)
    smooth = assemble_mortar_line2(*args, master_curve=curve)
    assert (flat.Bt != smooth.Bt).nnz == 0 and flat.Bg is None
    covered = smooth.D > 0.5 * smooth.D.max()
    # the curve passes through the slave nodes, not the slave chords between them: the
    # weighted gap is their distance, (h_m / 8)^2 / 8 against the facets' h_m^2 / 8
    assert np.abs(flat.gap[covered]).max() > 1e-3 * smooth.D.max()
    assert np.abs(smooth.gap[covered]).max() < 0.05 * np.abs(flat.gap[covered]).max()
    assert abs(smooth.Bg - smooth.Bt).max() > 1e-3


def test_a_smoothed_master_takes_only_true_or_false():
    m = skfem.MeshTet.init_tensor(*[np.linspace(0, 1, 2)] * 3).with_boundaries(
        {"top": lambda x: np.isclose(x[2], 1), "bottom": lambda x: np.isclose(x[2], 0)}
    )
    a, b = mc.Solid(m, E=1.0, nu=0.3, name="a"), mc.Solid(m, E=1.0, nu=0.3, name="b")
    with pytest.raises(mc.ContactInputError, match="smooth_master"):
        mc.ContactPair(slave=(a, "bottom"), master=(b, "top"), smooth_master="yes")


@pytest.mark.parametrize("geometry", ["reference", "current"])
def test_the_coarse_master_ripple_of_the_hertz_cylinder_is_halved(geometry):
    """The built-in Hertz cylinder (h_c 0.125) on a block four times coarser (0.5): the
    faceted master leaves a pressure ripple at its node spacing, which the smoothed one
    at least halves (measured 39 % -> 11 % of p0 over x <= 0.8 a), and the peak pressure
    comes within 1.5 % of Hertz's p0 (faceted 8 %)."""
    from examples import hertz2d

    cyl = mc.meshing.hertz2d_meshes(0.125)[0]
    block = mc.meshing.hertz2d_meshes(0.5)[1]
    settings = mc.NewtonSettings(geometry=geometry)
    recs = []
    for smooth in (False, True):
        hertz2d.SMOOTH_MASTER = smooth
        try:
            pr, sc, sb = hertz2d.build_problem(cyl, block, "alm", settings)
        finally:
            hertz2d.SMOOTH_MASTER = False
        assert pr.pairs[0].smooth_master is smooth
        recs.append(hertz2d.hertz_errors(pr, pr.solve(), sc, sb))
    faceted, smoothed = recs
    assert faceted["ripple"] > 0.3
    assert smoothed["ripple"] <= 0.5 * faceted["ripple"]
    assert smoothed["e_p0"] < 0.015 < faceted["e_p0"]
