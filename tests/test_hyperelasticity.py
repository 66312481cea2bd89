"""Finite-strain bulk (mortar_contact.hyperelasticity): the tangent against central
differences of the internal force, the force against differences of the energy, the
linearisation at u = 0 against small-strain elasticity, and closed-form stresses of
homogeneous deformations."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc

LAWS = [mc.NeoHookean, mc.StVenantKirchhoff]


def meshes():
    """(name, mesh, scalar element) of every element type with a finite-strain bulk."""
    return [
        ("tri P1", skfem.MeshTri().refined(1), skfem.ElementTriP1()),
        ("tri P2", skfem.MeshTri().refined(1), skfem.ElementTriP2()),
        ("quad Q1", skfem.MeshQuad().refined(1), skfem.ElementQuad1()),
        ("tet P1", skfem.MeshTet().refined(1), skfem.ElementTetP1()),
        ("tet P2", skfem.MeshTet(), skfem.ElementTetP2()),
        ("hex Q1", skfem.MeshHex().refined(1), skfem.ElementHex1()),
    ]


def random_displacement(solid, size, seed=0):
    """A smooth stretch and shear plus a random perturbation of relative size ``size``."""
    rng = np.random.default_rng(seed)
    X = solid.dof_locations()  # (dim, n_dofs): the location of each DOF
    comp = np.arange(solid.n_dofs) % solid.dim  # vector DOFs are interleaved
    grad = np.array([[0.15, 0.2, -0.1], [-0.1, -0.12, 0.05], [0.05, 0.1, 0.2]])[: solid.dim]
    u = np.einsum("ik,ki->i", grad[comp][:, : solid.dim], X)
    return u + size * rng.standard_normal(solid.n_dofs)


@pytest.mark.parametrize("law", LAWS, ids=lambda c: c.__name__)
@pytest.mark.parametrize("case", meshes(), ids=lambda c: c[0])
def test_tangent_and_force_match_finite_differences(case, law):
    name, mesh, elem = case
    solid = mc.Solid(mesh, elem, material=law(E=3.0, nu=0.3))
    bulk = solid.hyperelastic()
    u = random_displacement(solid, 0.01)
    f, K = bulk.force_and_tangent(u)
    assert bulk.inverted == 0
    np.testing.assert_allclose(bulk.force(u), f, rtol=0, atol=1e-14 * abs(f).max())
    rng = np.random.default_rng(1)
    v = rng.standard_normal(solid.n_dofs)
    h = 1e-6
    # K v against central differences of f along v (error O(h^2 |f'''|) ~ 1e-12)
    Kv_fd = (bulk.force(u + h * v) - bulk.force(u - h * v)) / (2 * h)
    assert np.linalg.norm(K @ v - Kv_fd) <= 1e-7 * np.linalg.norm(K @ v)
    # f . v against central differences of the energy
    dW = (bulk.energy(u + h * v) - bulk.energy(u - h * v)) / (2 * h)
    assert abs(f @ v - dW) <= 1e-6 * abs(f @ v)
    # the tangent of a hyperelastic law is symmetric
    assert abs(K - K.T).max() <= 1e-12 * abs(K).max()


@pytest.mark.parametrize("law", LAWS, ids=lambda c: c.__name__)
@pytest.mark.parametrize("case", meshes(), ids=lambda c: c[0])
def test_linearisation_at_zero_is_small_strain_elasticity(case, law):
    name, mesh, elem = case
    solid = mc.Solid(mesh, elem, material=law(E=3.0, nu=0.3))
    f, K = solid.hyperelastic().force_and_tangent(np.zeros(solid.n_dofs))
    assert abs(f).max() == 0.0
    K0 = solid.stiffness()
    assert abs(K - K0).max() <= 1e-12 * abs(K0).max()


def lame(E, nu):
    return E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))


@pytest.mark.parametrize("dim", [2, 3])
def test_homogeneous_stretch_gives_the_closed_form_stress(dim):
    """u = (F - I) X with a constant F: the nodal forces are those of the constant first
    Piola-Kirchhoff stress P = F S on the boundary, and the energy is W(F) |Omega|:
    Neo-Hookean S = lam ln J C^-1 + mu (I - C^-1), SVK S = lam tr E I + 2 mu E."""
    E, nu = 5.0, 0.25
    lam, mu = lame(E, nu)
    F = np.array([[1.3, 0.2, 0.0], [-0.1, 0.8, 0.1], [0.05, 0.0, 1.1]])[:dim, :dim]
    C = F.T @ F
    J = np.linalg.det(F)
    Ci = np.linalg.inv(C)
    I = np.eye(dim)  # noqa: E741
    Ee = 0.5 * (C - I)
    lnJ = np.log(J)
    expected = {
        mc.NeoHookean: (lam * lnJ * Ci + mu * (I - Ci),
                        0.5 * lam * lnJ**2 - mu * lnJ + 0.5 * mu * (np.trace(C) - dim)),
        mc.StVenantKirchhoff: (lam * np.trace(Ee) * I + 2 * mu * Ee,
                               0.5 * lam * np.trace(Ee) ** 2 + mu * np.sum(Ee * Ee)),
    }  # fmt: skip
    mesh = (skfem.MeshTri() if dim == 2 else skfem.MeshTet()).refined(2)
    for law, (S, W) in expected.items():
        solid = mc.Solid(mesh, material=law(E=E, nu=nu))
        X = mesh.p  # unit square or cube
        u = ((F - I) @ X).T.ravel()  # interleaved nodal DOFs
        bulk = solid.hyperelastic()
        assert bulk.energy(u) == pytest.approx(W, rel=1e-13)
        # the force of a constant P on a node: -int P grad N = boundary traction P N; its
        # sum over the face x_0 = 1 is P e_0 times the face area 1
        f = bulk.force(u).reshape(-1, dim)
        face = np.isclose(X[0], 1.0)
        np.testing.assert_allclose(f[face].sum(axis=0), (F @ S)[:, 0], rtol=1e-12, atol=1e-13)
        interior = np.all((X > 1e-9) & (X < 1 - 1e-9), axis=0)
        assert abs(f[interior]).max() <= 1e-12 * abs(F @ S).max()


def test_an_inverted_element_has_infinite_energy():
    solid = mc.Solid(skfem.MeshTri(), material=mc.NeoHookean(E=1.0, nu=0.3))
    X = solid.mesh.p
    u = (np.diag([-2.0, 0.0]) @ X).T.ravel()  # F = diag(-1, 1): J = -1
    bulk = solid.hyperelastic()
    assert bulk.energy(u) == np.inf and bulk.inverted == 2
    # St. Venant-Kirchhoff is defined for any F (and does not see the inversion)
    svk = mc.Solid(solid.mesh, material=mc.StVenantKirchhoff(E=1.0, nu=0.3)).hyperelastic()
    assert svk.energy(u) == pytest.approx(0.0, abs=1e-14)


def test_finite_strain_material_fields_are_checked():
    with pytest.raises(mc.ContactInputError, match="'plane' = 'stress'"):
        mc.NeoHookean(E=1.0, nu=0.3, plane="stress")
    with pytest.raises(mc.ContactInputError, match="'nu' = 0.5"):
        mc.StVenantKirchhoff(E=1.0, nu=0.5)
    linear = mc.Solid(skfem.MeshTri(), E=1.0, nu=0.3)
    assert linear.hyperelastic() is None and not linear.finite_strain


def test_the_kernel_equals_the_scikit_fem_forms():
    """examples/hyperelastic_assembly.py: the Neo-Hookean tangent and force written as
    scikit-fem forms and the numba kernel agree to round-off (2D and 3D P1)."""
    from examples import hyperelastic_assembly

    for rec in hyperelastic_assembly.main(["--sizes", "1", "--repeat", "1"]):
        assert rec["rel_diff_K"] < 1e-12 and rec["rel_diff_f"] < 1e-12
