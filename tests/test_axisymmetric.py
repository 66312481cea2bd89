"""Axisymmetric solids (r–z plane): the hoop term and the radius weight in the bulk, the
loads and the mortar integrals.

A uniaxial stress :math:`\\sigma_{zz} = -p` in a cylinder (or annulus) has the linear
displacement :math:`u_r = \\nu p r / E`, :math:`u_z = -p (z + 1)/E` (hoop strain
:math:`\\nu p/E`), which P1 and Q1 contain: it must be reproduced to round-off by the bulk,
and across a non-matching contact interface by the radius-weighted dual mortar method.
"""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from mortar_contact.conditions._generated import mortar_line2_ref as ref
from mortar_contact.conditions.radial import line2_pair_moments_radial, radial_tributary
from mortar_contact.errors import ContactInputError
from mortar_contact.segmentation.line2 import segment_line2

E, NU, P = 1.0e3, 0.3, 7.0


def block(y0, y1, nx, ny, quad=False, r0=0.0):
    M = skfem.MeshQuad if quad else skfem.MeshTri
    m = M.init_tensor(np.linspace(r0, 1 + r0, nx + 1), np.linspace(y0, y1, ny + 1))
    return m.with_boundaries({
        "bottom": lambda x: np.isclose(x[1], y0),
        "top": lambda x: np.isclose(x[1], y1),
        "inner": lambda x: np.isclose(x[0], r0),
    })  # fmt: skip


def exact(X):
    return np.stack([NU * P / E * X[:, 0], -P / E * (X[:, 1] + 1)], axis=1)


def _axis_bcs(solid, r0):
    # the axis (r0 = 0): u_r = 0; an annulus: the exact u_r on its inner face
    return [mc.DirichletBC(solid, "inner", (0,), NU * P * r0 / E)]


@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
@pytest.mark.parametrize("r0", [0.0, 0.5], ids=["axis", "annulus"])
def test_bulk_uniaxial_stress_is_exact(quad, r0):
    s = mc.Solid(block(-1, 1, 5, 8, quad, r0), E=E, nu=NU, axisymmetric=True)
    bcs = [mc.DirichletBC(s, "bottom", (1,)), *_axis_bcs(s, r0)]
    pr = mc.ContactProblem([s], [], dirichlet=bcs, loads=[mc.TractionLoad(s, "top", (0.0, -P))])
    r = pr.solve()
    ue = exact(pr.X)
    assert np.abs(r.u[pr.node_dofs] - ue).max() < 1e-12 * np.abs(ue).max()
    K = s.stiffness()
    assert abs(K - K.T).max() < 1e-12 * abs(K).max()


def test_radial_moments():
    """Unweighted, they are the generated line2 moments; weighted, the exact integrals of
    the linear radius (checked by their sums over a fully covered slave)."""
    rng = np.random.default_rng(0)
    xs = np.array([[0.2, 0.0, 1.2, 0.1]] * 4) + rng.normal(0, 0.05, (4, 4))
    xm = np.array([[0.0, 0.05, 0.6, 0.0], [0.5, 0.0, 0.9, 0.05], [0.8, 0.1, 1.7, 0.1],
                   [-0.1, 0.0, 1.8, 0.1]])  # fmt: skip
    seg = segment_line2(xs.reshape(4, 2, 2), xm.reshape(4, 2, 2), np.arange(4), np.arange(4))
    a = line2_pair_moments_radial(xs[seg.slave_facet], xm[seg.master_facet], seg.case, False)
    b = ref.line2_pair_moments(xs[seg.slave_facet], xm[seg.master_facet], seg.case)[0]
    np.testing.assert_allclose(a, b, atol=1e-14)
    # the last master covers its slave segment: De_i = L (2 r_i + r_k) / 6, sum_l Q_il = De_i
    k = np.flatnonzero(seg.master_facet == 3)[0]
    m = line2_pair_moments_radial(xs[seg.slave_facet[k : k + 1]], xm[3:4], seg.case[k : k + 1])[0]
    x = xs[seg.slave_facet[k]].reshape(2, 2)
    L = np.linalg.norm(x[1] - x[0])
    np.testing.assert_allclose(m[3:5], [L * (2 * x[0, 0] + x[1, 0]) / 6,
                                        L * (x[0, 0] + 2 * x[1, 0]) / 6], rtol=1e-14)  # fmt: skip
    np.testing.assert_allclose([m[5] + m[6], m[7] + m[8]], m[3:5], rtol=1e-14)
    np.testing.assert_allclose([m[0] + m[1], m[1] + m[2]], m[3:5], rtol=1e-14)
    np.testing.assert_allclose(radial_tributary(np.array([[0, 1]]), x), m[3:5], rtol=1e-14)


@pytest.mark.parametrize("method", ["alm", "mpc", "penalty"])
@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
@pytest.mark.parametrize("nx", [(5, 7), (7, 3)], ids=["fine-slave", "coarse-slave"])
@pytest.mark.parametrize("r0", [0.0, 0.5], ids=["axis", "annulus"])
def test_contact_patch_is_exact(method, quad, nx, r0):
    lo = mc.Solid(block(-1, 0, nx[0], 4, quad, r0), E=E, nu=NU, name="lower", axisymmetric=True)
    up = mc.Solid(block(0, 1, nx[1], 6, quad, r0), E=E, nu=NU, name="upper", axisymmetric=True)
    bcs = [mc.DirichletBC(lo, "bottom", (1,)), *_axis_bcs(lo, r0), *_axis_bcs(up, r0)]
    pr = mc.ContactProblem(
        [lo, up], [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))], dirichlet=bcs,
        loads=[mc.TractionLoad(up, "top", (0.0, -P))], method=method,
    )  # fmt: skip
    r = pr.solve()
    u = r.u[pr.node_dofs]
    ue = exact(pr.X)
    if method == "penalty":
        # the penetration lam / eps, eps = 100 E / h_j, shifts the upper block
        h = 1.0 / nx[1]
        ue[lo.n_nodes :, 1] -= P / (100 * E / h)
        tol = 1e-8
    else:
        tol = 1e-10
    assert np.abs(u - ue).max() < tol * np.abs(ue).max()
    np.testing.assert_allclose(r.multipliers[0], P, rtol=1e-10)
    np.testing.assert_allclose(r.pressure[0], P, rtol=1e-10)
    # the contact force per radian is the load per radian, P (r1^2 - r0^2) / 2
    total = np.sum(r.weights[0] * r.multipliers[0])
    np.testing.assert_allclose(total, P * ((1 + r0) ** 2 - r0**2) / 2, rtol=1e-12)


def test_hertz_axisym_converges_to_the_3d_solution():
    from examples import hertz_axisym

    recs = hertz_axisym.main(["--levels", "1", "2"])
    assert all(r["converged"] for r in recs)
    # the force from the reaction and from the contact pressure agree
    for r in recs:
        assert abs(r["sum_2pi_wp"] - r["F"]) < 1e-8 * r["F"]
    assert recs[1]["e_p0"] < recs[0]["e_p0"] < 0.05
    # the contact radius read between the nodes converges; at the last loaded node it is
    # within one node spacing (h / a = 0.23 and 0.12)
    assert recs[1]["e_a_fit"] < recs[0]["e_a_fit"] < 0.05
    assert all(r["e_a"] < 1.0 / r["a_over_h"] for r in recs)


def test_refusals():
    m = block(0, 1, 2, 2)
    with pytest.raises(ContactInputError, match="'axisymmetric' = 1: allowed True, False"):
        mc.Solid(m, E=E, nu=NU, axisymmetric=1)
    with pytest.raises(ContactInputError, match="radius x must be >= 0"):
        mc.Solid(block(0, 1, 2, 2, r0=-0.5), E=E, nu=NU, axisymmetric=True)
    with pytest.raises(ContactInputError, match="needs a 2D mesh"):
        mc.Solid(skfem.MeshTet(), E=E, nu=NU, axisymmetric=True)
    with pytest.raises(ContactInputError, match="small strain"):
        mc.Solid(m, material=mc.NeoHookean(E=E, nu=NU), axisymmetric=True)
    lo = mc.Solid(block(-1, 0, 2, 2), E=E, nu=NU, name="lower", axisymmetric=True)
    up = mc.Solid(block(0, 1, 3, 2), E=E, nu=NU, name="upper")
    pair = mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))
    with pytest.raises(ContactInputError, match="solid 'upper' is not axisymmetric"):
        mc.ContactProblem([lo, up], [pair], dirichlet=[mc.DirichletBC(lo, "bottom")])
    up = mc.Solid(block(0, 1, 3, 2), E=E, nu=NU, name="upper", axisymmetric=True)
    rough = mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"), friction=mc.Coulomb(0.2))
    with pytest.raises(ContactInputError, match="'friction' .* axisymmetric contact"):
        mc.ContactProblem([lo, up], [rough], dirichlet=[mc.DirichletBC(lo, "bottom")])
    pair = mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))
    pr = mc.ContactProblem([lo, up], [pair], dirichlet=[mc.DirichletBC(lo, "bottom"),
                           mc.DirichletBC(up, "top", (1,), -0.01),
                           mc.DirichletBC(up, "inner", (0,)), mc.DirichletBC(lo, "inner", (0,))],
                           settings=mc.NewtonSettings(geometry="current"))  # fmt: skip
    with pytest.raises(ContactInputError, match="axisymmetric contact takes geometry='reference'"):
        pr.solve()
