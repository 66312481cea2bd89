"""The smoothed 3D master (conditions.smoothing3d): its patches, its pair kernels and the
assembled operators on it, against exact values and central differences."""

import numpy as np
import pytest

from mortar_contact.conditions.mortar_facet3 import (
    assemble_mortar_facet3,
    nodal_normals,
    pair_moments,
)
from mortar_contact.conditions.normals import facet3_normals
from mortar_contact.conditions.smoothing3d import (
    power_moments,
    quadratic_master_surface,
    split_moments,
)
from mortar_contact.search import find_pairs
from mortar_contact.segmentation.facet3 import segment_facets3
from tests.test_mortar_linearization3d import configuration, grid
from tests.test_patch3d import CASES, P, solve

TRI_POINTS = (np.array([0.2, 0.5, 0.1, 1 / 3]), np.array([0.3, 0.1, 0.6, 1 / 3]))
QUAD_POINTS = (np.array([-0.5, 0.3, 0.7, 0.0]), np.array([0.2, -0.6, 0.4, 0.0]))


def facet_shapes(k, xi, eta):
    if k == 3:
        return np.stack([1 - xi - eta, xi, eta], axis=1)
    return np.stack([(1 - xi) * (1 - eta), (1 + xi) * (1 - eta), (1 + xi) * (1 + eta),
                     (1 - xi) * (1 + eta)], axis=1) / 4  # fmt: skip


def quadratic_field(P):
    x, y = P[..., 0], P[..., 1]
    return np.stack([x + 0.1 * y, y - 0.05 * x * y,
                     0.3 * x * x - 0.2 * x * y + 0.1 * y * y + 0.05 * x], axis=-1)  # fmt: skip


@pytest.mark.parametrize("tri", [True, False], ids=["tri3", "quad4"])
def test_patches_reproduce_affine_and_quadratic_fields(tri):
    """On a flat reference master (perturbed triangles, a regular quad grid) every affine
    field is the faceted master itself, and a quadratic field of the reference plane is
    reproduced exactly, on the boundary too (whose nodes fit over two rings)."""
    rng = np.random.default_rng(0)
    X, f = grid(6, 0.0, 1.0, 0.0, tri, rng, 0.1 if tri else 0.0, False)
    X[:, 2] = 0.0
    surf = quadratic_master_surface(X, f)
    k = f.shape[1]
    xi, eta = TRI_POINTS if tri else QUAD_POINTS
    N = facet_shapes(k, xi, eta)
    np.testing.assert_allclose(surf.coeff.sum(axis=1)[:, 0], 1.0, atol=1e-13)
    np.testing.assert_allclose(surf.coeff.sum(axis=1)[:, 1:], 0.0, atol=1e-13)
    A = np.array([[1.1, 0.2, 0.1], [-0.3, 0.9, 0.2], [0.05, 0.0, 1.0]])
    xa = X @ A.T + 1.0
    linear = np.einsum("tk,ekc->etc", N, xa[f])
    np.testing.assert_allclose(surf.points(xa, xi, eta), linear, rtol=0, atol=1e-13)
    exact = quadratic_field(np.einsum("tk,ekc->etc", N, X[f]))
    err = np.abs(surf.points(quadratic_field(X), xi, eta) - exact).max()
    assert err < 1e-13
    # a cubic field is not reproduced: the patches are quadratic
    cubic = quadratic_field(X) + np.array([0.0, 0.0, 1.0]) * X[:, :1] ** 3
    exact3 = (
        exact + np.array([0.0, 0.0, 1.0]) * np.einsum("tk,ek->et", N, X[f][..., 0])[..., None] ** 3
    )
    assert np.abs(surf.points(cubic, xi, eta) - exact3).max() > 1e-5


def test_an_edge_of_the_master_surface_stays_an_edge():
    """Two flat quad faces meeting at 90 degrees: the nodes on the ridge take chords, so
    the patches of the facets along it are the flat facets themselves."""
    g = np.linspace(0.0, 1.0, 4)
    A, B = np.meshgrid(g, g, indexing="ij")
    top = np.column_stack([A.ravel(), B.ravel(), np.ones(A.size)])  # z = 1, x in [0, 1]
    side = np.column_stack([np.ones(A.size), B.ravel(), 1.0 - A.ravel()])  # x = 1
    X = np.vstack([top, side[4:]])  # the ridge x = 1, z = 1 is shared
    idx = np.arange(16).reshape(4, 4)
    sidx = np.vstack([idx[3], 16 + np.arange(12).reshape(3, 4)])
    quads = [[m[i, j], m[i + 1, j], m[i + 1, j + 1], m[i, j + 1]] for m in (idx, sidx)
             for i in range(3) for j in range(3)]  # fmt: skip
    f = np.array(quads)
    surf = quadratic_master_surface(X, f)
    x = X + 0.01 * np.random.default_rng(3).standard_normal(X.shape)
    xi, eta = QUAD_POINTS
    pts = surf.points(x, xi, eta)
    ridge = np.isclose(X[f][:, :, 0], 1.0) & np.isclose(X[f][:, :, 2], 1.0)
    along = ridge.sum(axis=1) == 2  # facets with an edge on the ridge
    # on those facets' ridge edges the patch is the straight edge: check its midpoint
    for e in np.flatnonzero(along):
        nodes = f[e]
        on = np.flatnonzero(ridge[e])
        mid = surf.points(x, *edge_midpoint(on))[e, 0]
        np.testing.assert_allclose(mid, x[nodes[on]].mean(axis=0), atol=1e-14)
    assert np.isfinite(pts).all()


def edge_midpoint(corners):
    """Master coordinates of the midpoint of the quad edge between two corners."""
    c = np.array([[-1.0, -1.0], [1.0, -1.0], [1.0, 1.0], [-1.0, 1.0]])
    m = c[corners].mean(axis=0)
    return np.array([m[0]]), np.array([m[1]])


@pytest.mark.parametrize("ks, km", [(3, 3), (4, 4), (3, 4), (4, 3)])
def test_power_moments_give_the_faceted_moments_and_their_derivatives(ks, km):
    """The faceted Q recombined from the power moments equals the faceted kernel's, and
    the power moments' derivatives match central differences."""
    xs, sf, xm, mf = configuration(ks, km, seed=ks + 2 * km)
    cs, cm = find_pairs(xs, sf, xm, mf, 0.5)
    seg = segment_facets3(xs[sf[cs]], xm[mf[cm]], cs, cm)
    sub = seg.take(np.argsort(seg.slave_facet, kind="stable"))
    XS, XM = xs[sf[sub.slave_facet]], xm[mf[sub.master_facet]]
    vals, jac = power_moments(XS, XM, sub)
    surf = quadratic_master_surface(xm, mf)
    (fv, fj), _ = split_moments(vals, jac, sub.master_facet, surf, ks, km)
    ref_v, ref_j = pair_moments(XS, XM, sub)
    scale = np.abs(ref_v).max()
    np.testing.assert_allclose(fv, ref_v, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(fj, ref_j, rtol=0, atol=1e-11 * np.abs(ref_j).max())
    h = 1e-6
    n = XS.shape[0]
    x = np.concatenate([XS.reshape(n, -1), XM.reshape(n, -1)], axis=1)
    fd = np.empty_like(jac)
    for k in range(x.shape[1]):
        e = np.zeros(x.shape[1])
        e[k] = h
        vp, _ = power_moments((x + e)[:, : 3 * ks].reshape(n, ks, 3),
                              (x + e)[:, 3 * ks :].reshape(n, km, 3), sub)  # fmt: skip
        vm, _ = power_moments((x - e)[:, : 3 * ks].reshape(n, ks, 3),
                              (x - e)[:, 3 * ks :].reshape(n, km, 3), sub)  # fmt: skip
        fd[:, :, k] = (vp - vm) / (2 * h)
    assert np.abs(fd - jac).max() <= 1e-6 * np.abs(jac).max()


def smoothed_evaluate(xs, sf, xm, mf, surf, u, s_dofs, m_dofs, n_dofs, lam, nv):
    X, Y = xs + u[s_dofs], xm + u[m_dofs]
    cs, cm = find_pairs(X, sf, Y, mf, 0.5)
    seg = segment_facets3(X[sf[cs]], Y[mf[cm]], cs, cm)
    if nv:
        n = lambda cov: facet3_normals(sf, X, cov, s_dofs, n_dofs)  # noqa: E731
    else:
        n = nodal_normals(xs, sf)[0]
    out = assemble_mortar_facet3(X, Y, sf, mf, seg, n, s_dofs, m_dofs, n_dofs, lam=lam,
                                 master_surface=surf)  # fmt: skip
    return out, seg


@pytest.mark.parametrize("ks, km", [(3, 3), (4, 4), (3, 4), (4, 3)])
@pytest.mark.parametrize("normal_variation", [False, True])
def test_smoothed_tangent_matches_finite_differences(ks, km, normal_variation):
    xs, sf, xm, mf = configuration(ks, km, seed=ks + 2 * km, overhang=True)
    surf = quadratic_master_surface(xm, mf)
    ns, nm = xs.shape[0], xm.shape[0]
    s_dofs = np.arange(3 * ns).reshape(ns, 3)
    m_dofs = 3 * ns + np.arange(3 * nm).reshape(nm, 3)
    n_dofs = 3 * (ns + nm)
    lam = np.random.default_rng(5).uniform(0.2, 1.5, ns)
    args = (xs, sf, xm, mf, surf)
    o, seg = smoothed_evaluate(*args, np.zeros(n_dofs), s_dofs, m_dofs, n_dofs, lam,
                               normal_variation)  # fmt: skip
    flat_gap = assemble_mortar_facet3(
        xs, xm, sf, mf, seg, o.normals, s_dofs, m_dofs, n_dofs
    ).gap  # fmt: skip
    assert np.abs(o.gap - flat_gap).max() > 1e-6  # the patches are not the facets
    h = 1e-6
    Gfd, Cfd, Dfd = np.zeros((ns, n_dofs)), np.zeros((n_dofs, n_dofs)), np.zeros((ns, n_dofs))
    for k in range(n_dofs):
        e = np.zeros(n_dofs)
        e[k] = h
        op, sp_ = smoothed_evaluate(*args, e, s_dofs, m_dofs, n_dofs, lam, normal_variation)
        om, sm = smoothed_evaluate(*args, -e, s_dofs, m_dofs, n_dofs, lam, normal_variation)
        np.testing.assert_array_equal(sp_.kind, sm.kind)
        Gfd[:, k] = (op.gap - om.gap) / (2 * h)
        Cfd[:, k] = (op.Bt @ lam - om.Bt @ lam) / (2 * h)
        Dfd[:, k] = (op.D - om.D) / (2 * h)
    assert np.abs(Gfd - o.G.toarray()).max() <= 1e-6 * np.abs(Gfd).max()
    assert np.abs(Cfd - o.C.toarray()).max() <= 1e-6 * np.abs(Cfd).max()
    assert np.abs(Dfd - o.dD.toarray()).max() <= 1e-6 * np.abs(Dfd).max()


@pytest.mark.parametrize("lower, upper, n_lower, n_upper", CASES)
@pytest.mark.parametrize("geometry", ["reference", "current"])
def test_patch_on_the_smoothed_master_is_exact(lower, upper, n_lower, n_upper, geometry):
    """The 3D patch tests of tests/test_patch3d.py on the smoothed master: the flat
    master is its patches, the forces act through the facets, so the uniform pressure
    and strain hold to 1e-10."""
    r, err = solve(lower, upper, n_lower, n_upper, geometry=geometry, smooth_master=True)
    assert err < 1e-10
    np.testing.assert_allclose(r.pressure[0], P, rtol=1e-10)


def test_hertz3d_on_a_coarser_master_gains_from_the_patches():
    """examples/hertz3d.py, built-in hexahedra, level 1, block cells twice the sphere's:
    the peak pressure error falls from 12.9 % to 5.4 % with the smoothed master
    (asserted: at least halved), and e_L2 does not grow."""
    from examples import hertz2d, hertz3d

    args = ["--kind", "hex", "--levels", "1", "--master-ratio", "2"]
    try:
        (faceted,) = hertz3d.main(args)
        (smoothed,) = hertz3d.main([*args, "--smooth-master"])
    finally:
        hertz2d.SMOOTH_MASTER = False
    assert not faceted["smooth_master"] and smoothed["smooth_master"]
    assert smoothed["converged"] and smoothed["dP_rel"] < 1e-8
    assert smoothed["e_p0"] <= 0.5 * faceted["e_p0"]
    assert smoothed["e_L2"] <= faceted["e_L2"]
