"""Patch tests of quadratic bodies in contact (2D, line3 surfaces): P2 triangles and Q2
quadrilaterals, non-matching, both kinematics, against the uniform stress state."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from tests.test_patch import EXX, EYY, NU, E, P, block


def quadratic_patch(quad, nx, geometry, method="alm"):
    element = skfem.ElementQuad2 if quad else skfem.ElementTriP2
    lo = mc.Solid(block(-1, 0, nx[0], 4, quad), E=E, nu=NU, name="lower", element=element())
    up = mc.Solid(block(0, 1, nx[1], 6, quad), E=E, nu=NU, name="upper", element=element())
    return mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))],
        dirichlet=[
            mc.DirichletBC(lo, "bottom", (1,)),
            mc.DirichletBC(lo, "left", (0,)),
            mc.DirichletBC(up, "left", (0,)),
        ],
        loads=[mc.TractionLoad(up, "top", (0.0, -P))],
        method=method,
        settings=mc.NewtonSettings(geometry=geometry),
    )


@pytest.mark.parametrize("geometry", ["reference", "current"])
@pytest.mark.parametrize("quad", [False, True], ids=["P2", "Q2"])
@pytest.mark.parametrize("nx", [(5, 7), (7, 3)], ids=["fine-slave", "coarse-slave"])
def test_quadratic_patch_is_exact(quad, nx, geometry):
    """Every node of the quadratic fields (vertices and edge midpoints, Q2 centres too)
    moves as the uniform strain, and the nominal pressure at every slave node (corners
    and middles, dual multipliers over int N_j = L/6, 2L/3) is the applied traction, to
    1e-10."""
    pr = quadratic_patch(quad, nx, geometry)
    assert pr.X.shape[0] > sum(s.n_nodes for s in pr.solids)  # midpoints are nodes
    assert type(pr.pairs[0].slave).__name__ == "SurfaceLine3"
    r = pr.solve()
    u = r.u[pr.node_dofs]
    ue = np.stack([EXX * pr.X[:, 0], EYY * (pr.X[:, 1] + 1)], axis=1)
    assert np.abs(u - ue).max() <= 1e-10 * np.abs(ue).max()
    assert r.active[0].all()
    np.testing.assert_allclose(r.pressure[0], P, rtol=1e-10)
    # the slave nodes of one line3 facet: two corners and its middle
    assert r.pressure[0].shape[0] == 2 * nx[1] + 1


def test_a_quadratic_surface_against_a_linear_one_is_refused_by_name():
    lo = mc.Solid(block(-1, 0, 5, 4, False), E=E, nu=NU, name="lower")
    up = mc.Solid(block(0, 1, 7, 6, False), E=E, nu=NU, name="upper",
                  element=skfem.ElementTriP2())  # fmt: skip
    with pytest.raises(mc.ContactInputError, match="quadratic"):
        mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))


def test_a_quadratic_patch_writes_its_vtu(tmp_path):
    """The VTU export of a P2 contact result: the vertices carry the contact fields (the
    middle nodes are not points of the mesh)."""
    meshio = pytest.importorskip("meshio")
    pr = quadratic_patch(False, (5, 7), "reference")
    r = pr.solve()
    paths = mc.write_vtu(r, tmp_path)
    m = meshio.read(paths[1])
    p = m.point_data["contact_pressure"]
    slave = m.point_data["slave"] > 0
    assert slave.sum() == 8  # the vertices of the upper block's bottom
    np.testing.assert_allclose(p[slave], P, rtol=1e-10)
