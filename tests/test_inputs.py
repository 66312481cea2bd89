"""Bad input is rejected with a message that names the field and what is allowed."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from mortar_contact.errors import ContactInputError, ConvergenceError


def mesh():
    m = skfem.MeshTri.init_tensor(np.linspace(0, 1, 3), np.linspace(0, 1, 3))
    return m.with_boundaries(
        {"bottom": lambda x: np.isclose(x[1], 0), "top": lambda x: np.isclose(x[1], 1)}
    )


def test_unknown_boundary():
    s = mc.Solid(mesh(), E=1.0, nu=0.3)
    with pytest.raises(
        ContactInputError, match=r"boundary 'arc' not found.*available: \['bottom', 'top'\]"
    ):
        mc.Surface(s, "arc")


def test_slave_and_master_the_same():
    s = mc.Solid(mesh(), E=1.0, nu=0.3)
    with pytest.raises(ContactInputError, match="same boundary 'top'"):
        mc.ContactPair(slave=(s, "top"), master=(s, "top"))


def test_boundary_without_facets():
    m = mesh()
    m = m.with_boundaries({"empty": lambda x: x[0] > 5}, boundaries_only=True)
    s = mc.Solid(m, E=1.0, nu=0.3)
    with pytest.raises(ContactInputError, match="'empty'.*has no facets"):
        mc.Surface(s, "empty")


def test_mismatched_dimension():
    with pytest.raises(ContactInputError, match="mesh dimension 1.*allowed: 2, 3"):
        mc.Solid(skfem.MeshLine(), E=1.0, nu=0.3)


@pytest.mark.parametrize("E", [0.0, -1.0, float("nan"), float("inf")])
def test_bad_young_modulus(E):
    with pytest.raises(ContactInputError, match="'E'.*> 0"):
        mc.ElasticMaterial(E=E, nu=0.3)


@pytest.mark.parametrize("nu", [-1.0, 0.5, 0.7, float("nan")])
def test_bad_poisson_ratio(nu):
    with pytest.raises(ContactInputError, match=r"'nu'.*\(-1, 0.5\)"):
        mc.ElasticMaterial(E=1.0, nu=nu)


def test_non_finite_coordinates():
    m = mesh()
    p = m.p.copy()
    p[0, 3] = np.nan
    with pytest.raises(ContactInputError, match="non-finite"):
        mc.Solid(skfem.MeshTri(p, m.t), E=1.0, nu=0.3)


def test_non_finite_loads_and_values():
    s = mc.Solid(mesh(), E=1.0, nu=0.3)
    with pytest.raises(ContactInputError, match="'traction'"):
        mc.TractionLoad(s, "top", (0.0, float("inf")))
    with pytest.raises(ContactInputError, match="'value'"):
        mc.DirichletBC(s, "top", (1,), float("nan"))


def test_bad_settings_and_method():
    with pytest.raises(ContactInputError, match="'mode'.*'full', 'nested'"):
        mc.NewtonSettings(mode="fast")
    with pytest.raises(ContactInputError, match="method 'lagrange'.*'alm', 'penalty' or 'mpc'"):
        s = mc.Solid(mesh(), E=1.0, nu=0.3)
        mc.ContactProblem(s, [], method="lagrange")
    with pytest.raises(ContactInputError, match="'penalty'"):
        mc.ALM(penalty=-3.0)
    with pytest.raises(ContactInputError, match="ALM field 'basis' = 'mixed'.*'dual', 'standard'"):
        mc.ALM(basis="mixed")
    with pytest.raises(ContactInputError, match="'linear_solver'.*'interface', 'amg'"):
        mc.NewtonSettings(linear_solver="pardiso")


def test_step_that_does_not_converge_keeps_the_previous_state():
    from tests.test_patch import block

    lo = mc.Solid(block(-1, 0, 5, 4, False), E=1e3, nu=0.3)
    up = mc.Solid(block(0, 1, 7, 6, False), E=1e3, nu=0.3)
    pr = mc.ContactProblem(
        [lo, up], [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))],
        dirichlet=[mc.DirichletBC(lo, "bottom", (1,)), mc.DirichletBC(lo, "left", (0,)),
                   mc.DirichletBC(up, "left", (0,))],
        loads=[mc.TractionLoad(up, "top", (0.0, -7.0))],
    )  # fmt: skip
    pr.solve(0.5)
    u_ok = pr.u.copy()
    lam_ok = pr.multipliers[0].copy()
    # the current kinematics need more than the one iteration of the linear solve
    pr.settings = mc.NewtonSettings(max_iterations=1, geometry="current")
    with pytest.raises(ConvergenceError) as info:
        pr.solve(1.0)
    assert len(info.value.history) >= 1 and "res" in info.value.history[0]
    np.testing.assert_array_equal(pr.u, u_ok)
    np.testing.assert_array_equal(pr.multipliers[0], lam_ok)
    assert pr.load_factor == 0.5


def test_unsupported_body_gives_a_clear_error():
    from tests.test_patch import block

    lo = mc.Solid(block(-1, 0, 5, 4, False), E=1e3, nu=0.3)
    up = mc.Solid(block(0.5, 1, 7, 6, False), E=1e3, nu=0.3)  # gap 0.5: no contact
    pr = mc.ContactProblem(
        [lo, up], [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))],
        dirichlet=[mc.DirichletBC(lo, "bottom"), mc.DirichletBC(up, "left", (0,))],
        loads=[mc.TractionLoad(up, "top", (0.0, -7.0))],
        settings=mc.NewtonSettings(search_radius=0.1),
    )  # fmt: skip
    with pytest.raises(ConvergenceError, match="singular linear system"):
        pr.solve()


def test_quadratic_contact_surfaces_are_line3_in_2d_and_tri6_in_3d():
    m = skfem.MeshTri().refined(2).with_boundaries({"top": lambda x: np.isclose(x[1], 1.0)})
    s = mc.Solid(m, skfem.ElementTriP2(), E=1.0, nu=0.3)
    surface = mc.Surface(s, "top")
    assert surface.facets3.shape == (4, 3) and surface.facets.shape == (8, 2)
    # the middle nodes are the edge midpoints, numbered after the vertices
    X, _ = s.field_nodes()
    x = X[surface.nodes]
    ends = 0.5 * (x[surface.facets3[:, 0]] + x[surface.facets3[:, 1]])
    np.testing.assert_allclose(x[surface.facets3[:, 2]], ends)
    m3 = skfem.MeshTet().refined(1).with_boundaries({"top": lambda x: np.isclose(x[2], 1.0)})
    s3 = mc.Solid(m3, skfem.ElementTetP2(), E=1.0, nu=0.3)
    top = mc.Surface(s3, "top")
    # the edge nodes are the midpoints of their corners, and every facet faces up (+z)
    X3 = s3.field_nodes()[0][top.nodes]
    f = top.facets3
    for k, (i, j) in enumerate(((0, 1), (1, 2), (2, 0))):
        np.testing.assert_allclose(X3[f[:, 3 + k]], 0.5 * (X3[f[:, i]] + X3[f[:, j]]))
    a = np.cross(X3[f[:, 1]] - X3[f[:, 0]], X3[f[:, 2]] - X3[f[:, 0]])
    assert np.all(a[:, 2] > 0)


def test_problem_without_contact_pairs_is_a_linear_elastic_solve():
    from tests.test_patch import block

    lo = mc.Solid(block(-1, 0, 5, 4, False), E=1e3, nu=0.3)
    bcs = [mc.DirichletBC(lo, "bottom", (1,)), mc.DirichletBC(lo, "left", (0,))]
    pr = mc.ContactProblem([lo], [], dirichlet=bcs, loads=[mc.TractionLoad(lo, "top", (0, -7.0))])
    r = pr.solve()
    u = r.u[pr.node_dofs]
    X = pr.X
    ue = np.stack([0.3 * 7 * 1.3 / 1e3 * X[:, 0], -7 * 0.91 / 1e3 * (X[:, 1] + 1)], axis=1)
    assert np.abs(u - ue).max() < 1e-12 * np.abs(ue).max()
    assert r.newton_iterations == 1 and r.multipliers == []


def test_dirichlet_components_must_be_a_tuple():
    s = mc.Solid(mesh(), E=1.0, nu=0.3)
    with pytest.raises(ContactInputError, match=r"'components' = 1: must be a tuple .*\(1,\)"):
        mc.DirichletBC(s, "bottom", 1)
    with pytest.raises(ContactInputError, match=r"'components': 2; allowed 0 \(x\), 1 \(y\)"):
        mc.DirichletBC(s, "bottom", (2,))


def test_dirichlet_on_a_node_set():
    """Single nodes and node masks are held like a boundary; bad ids are named."""
    m = mesh()
    s = mc.Solid(m, E=1.0, nu=0.3)
    corner = int(np.flatnonzero((m.p[0] == 0) & (m.p[1] == 0))[0])
    bc = mc.DirichletBC(s, [corner], (0, 1))
    np.testing.assert_array_equal(bc.dofs(), np.sort(s.node_dofs[corner]))
    left = np.isclose(m.p[0], 0.0)
    bc = mc.DirichletBC(s, left, (0,))
    np.testing.assert_array_equal(bc.dofs(), np.sort(s.node_dofs[left, 0]))
    with pytest.raises(ContactInputError, match=rf"vertex id {m.p.shape[1]} is outside"):
        mc.DirichletBC(s, [m.p.shape[1]])
    with pytest.raises(ContactInputError, match="must be a non-empty array of mesh vertex ids"):
        mc.DirichletBC(s, [])
    with pytest.raises(ContactInputError, match=r"node mask .* has shape \(3,\)"):
        mc.DirichletBC(s, np.ones(3, dtype=bool))
    with pytest.raises(ContactInputError, match="field 'value' = '1': must be a number"):
        mc.DirichletBC(s, "bottom", (0,), "1")
