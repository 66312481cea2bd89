"""Slave nodes on a symmetry plane of a half or quarter model: their nodal normals lie in
the plane (as the normals of the full model do), with the linearisation of that
projection."""

import numpy as np
import pytest
import scipy.sparse as sp

import mortar_contact as mc
from mortar_contact.conditions.normals import (
    facet3_normals,
    in_symmetry_planes,
    line2_normals,
    symmetry_plane_nodes,
)


def test_projection_and_its_derivative_match_finite_differences_2d():
    cyl, _ = mc.meshing.hertz2d_meshes(0.5)
    s = mc.Solid(cyl, E=1.0, nu=0.3)
    surf = mc.Surface(s, "cyl_contact")
    X = cyl.p.T[surf.nodes]
    rng = np.random.default_rng(0)
    x = X + 0.05 * rng.standard_normal(X.shape)
    dofs = np.arange(2 * surf.n_nodes).reshape(-1, 2)
    dof_to_free = np.arange(2 * surf.n_nodes)
    pole = int(np.argmin(np.abs(X[:, 0])))
    dof_to_free[dofs[pole, 0]] = -1  # u_x held at the pole: the symmetry line x = 0
    axis = symmetry_plane_nodes(surf, dofs, dof_to_free)
    assert axis[pole] == 0 and (axis >= 0).sum() == 1

    def normals(y):
        return in_symmetry_planes(*line2_normals(surf, y, None, dofs, 2 * surf.n_nodes), axis)

    n, dn = normals(x)
    assert abs(n[pole, 0]) < 1e-15 and n[pole, 1] == pytest.approx(-1.0)
    v = rng.standard_normal(x.shape)
    h = 1e-6
    fd = (normals(x + h * v)[0] - normals(x - h * v)[0]).ravel() / (2 * h)
    an = dn @ v.ravel()
    assert np.abs(fd - an).max() <= 1e-7 * np.abs(an).max()


@pytest.mark.parametrize("kind", ["tet", "hex"])
def test_projection_and_its_derivative_match_finite_differences_3d(kind):
    die, _ = mc.meshing3d.ironing3d_meshes(1, kind)
    s = mc.Solid(die, E=1.0, nu=0.3)
    surf = mc.Surface(s, "die_contact")
    X = die.p.T[surf.nodes]
    n_s = surf.n_nodes
    dofs = np.arange(3 * n_s).reshape(-1, 3)
    dof_to_free = np.arange(3 * n_s)
    on = np.isclose(X[:, 1], 2.0)
    dof_to_free[dofs[on, 1]] = -1  # u_y held on the plane y = 2
    assert not np.any(symmetry_plane_nodes(surf, dofs, dof_to_free) >= 0)  # 2D only
    axis = symmetry_plane_nodes(surf, dofs, dof_to_free, dims=(2, 3))
    np.testing.assert_array_equal(axis >= 0, on)
    rng = np.random.default_rng(1)
    x = X + 0.02 * rng.standard_normal(X.shape)

    def normals(y):
        return in_symmetry_planes(*facet3_normals(surf.facets, y, None, dofs, 3 * n_s), axis)

    n, dn = normals(x)
    assert np.abs(n[on, 1]).max() < 1e-15
    np.testing.assert_allclose(np.linalg.norm(n, axis=1), 1.0, rtol=1e-14)
    v = rng.standard_normal(x.shape)
    h = 1e-6
    fd = (normals(x + h * v)[0] - normals(x - h * v)[0]).ravel() / (2 * h)
    an = dn @ v.ravel()
    assert np.abs(fd - an).max() <= 1e-7 * np.abs(an).max()
    assert sp.issparse(dn)


def test_the_hertz_half_model_pole_normal_is_vertical_on_the_current_geometry():
    """hertz2d with the slave's own normals on the current geometry: the pole node (on the
    symmetry line) has the normal (0, -1) of the full model."""
    from examples import hertz2d

    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    pr, sc, _ = hertz2d.build_problem(cyl, block, "alm",
                                      settings=mc.NewtonSettings(geometry="current"))  # fmt: skip
    r = pr.solve()
    c = r.contact[0]
    pole = int(np.argmin(np.abs(c.X[:, 0])))
    np.testing.assert_allclose(c.normals[pole], [0.0, -1.0], atol=1e-14)
