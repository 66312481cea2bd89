"""Solid.field_nodes: every node of the displacement field with its coordinates and DOFs,
the ground the quadratic contact surfaces stand on."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc

CASES = [
    (skfem.MeshTri, skfem.ElementTriP1, 1),
    (skfem.MeshTri, skfem.ElementTriP2, 2),
    (skfem.MeshQuad, skfem.ElementQuad2, 2),
    (skfem.MeshTet, skfem.ElementTetP2, 2),
    (skfem.MeshHex, skfem.ElementHex1, 1),
]


@pytest.mark.parametrize("mesh, element, order", CASES,
                         ids=[c[1].__name__ for c in CASES])  # fmt: skip
def test_field_nodes_cover_every_dof_once_and_sit_where_the_field_is_interpolated(
    mesh, element, order
):
    """Vertices first (equal to mesh.p and node_dofs), every DOF exactly once, and the
    field of a quadratic function interpolated by the basis takes at each node the
    function's value there (the nodes are the DOF locations)."""
    m = mesh().refined(1)
    s = mc.Solid(m, E=1.0, nu=0.3, element=element())
    X, dofs = s.field_nodes()
    n_v = m.p.shape[1]
    np.testing.assert_array_equal(X[:n_v], m.p.T)
    np.testing.assert_array_equal(dofs[:n_v], s.node_dofs)
    assert np.unique(dofs).size == dofs.size == s.n_dofs
    if order == 2:
        assert X.shape[0] > n_v
        # a quadratic field, interpolated: its nodal values are the DOFs
        f = lambda x: np.stack([x[0] ** 2 + 0.3 * x[1], x[0] * x[1] - 0.2 * x[0]])  # noqa: E731
        # (an exact L2 projection: the mass matrix integrated exactly)
        basis = skfem.Basis(m, s.element, intorder=6)
        u = basis.project(lambda x: f(x) if s.dim == 2 else np.concatenate(
            [f(x), (x[2] ** 2)[None]]))  # fmt: skip
        expected = f(X.T).T if s.dim == 2 else np.column_stack([f(X.T).T, X[:, 2] ** 2])
        np.testing.assert_allclose(u[dofs], expected, atol=1e-10)
