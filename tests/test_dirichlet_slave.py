"""Slave nodes whose displacement along the normal is prescribed.

The upper block (slave) is pressed onto the lower one (master) by a traction on its top,
and its side x = 0 is moved down by a prescribed displacement: the slave nodes on that
side have their normal displacement prescribed. The Dirichlet condition holds there, the
nodes carry no pressure, and the other nodes keep the contact. The master then receives
exactly the slave's nodal contact forces :math:`D_{jj}\\lambda_j n_j`, which the reaction
at the master's bottom balances. If such nodes were kept in the active set the step could
not converge: the gap of a node whose position is prescribed cannot close.
"""

import logging

import numpy as np
import pytest
import skfem

import mortar_contact as mc

E, NU, DROP, P = 1.0e3, 0.3, 0.01, 5.0


def _block(mesh_class, z0, z1, n, dim):
    g = np.linspace(0.0, 1.0, n + 1)
    axes = [g] * (dim - 1) + [np.linspace(z0, z1, n + 1)]
    mesh = mesh_class.init_tensor(*axes)
    up = dim - 1
    return mesh.with_boundaries({
        "bottom": lambda x: np.isclose(x[up], z0),
        "top": lambda x: np.isclose(x[up], z1),
        "side": lambda x: np.isclose(x[0], 0.0),
        "back": lambda x: np.isclose(x[1], 0.0) if dim == 3 else np.zeros(x.shape[1], bool),
    })  # fmt: skip


def _problem(mesh_class, dim, method):
    lo = mc.Solid(_block(mesh_class, -1.0, 0.0, 3, dim), E=E, nu=NU, name="lower")
    up = mc.Solid(_block(mesh_class, 0.0, 1.0, 4, dim), E=E, nu=NU, name="upper")
    z = dim - 1
    bcs = [
        mc.DirichletBC(lo, "bottom"),
        mc.DirichletBC(lo, "side", (0,)),
        mc.DirichletBC(up, "side", (0,)),
        mc.DirichletBC(up, "side", (z,), -DROP),
    ]
    if dim == 3:
        bcs += [mc.DirichletBC(lo, "back", (1,)), mc.DirichletBC(up, "back", (1,))]
    traction = tuple(-P if c == z else 0.0 for c in range(dim))
    pair = mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))
    loads = [mc.TractionLoad(up, "top", traction)]
    return mc.ContactProblem([lo, up], [pair], bcs, loads, method=method), lo, up


@pytest.mark.parametrize(
    "mesh_class, dim, method",
    [(skfem.MeshTri, 2, "alm"), (skfem.MeshTri, 2, "penalty"), (skfem.MeshHex, 3, "alm")],
)
def test_prescribed_normal_displacement_wins_and_forces_balance(mesh_class, dim, method, caplog):
    problem, lo, up = _problem(mesh_class, dim, method)
    with caplog.at_level(logging.WARNING, logger="mortar_contact.solvers.newton"):
        r = problem.solve()
    assert r.converged and r.newton_iterations <= 6
    warned = [m for m in caplog.messages if "along the normal prescribed" in m]
    assert len(warned) == 1
    slave = problem.pairs[0].slave
    nodes = problem.surface_nodes(slave)
    X = problem.X[nodes]
    z = dim - 1
    on_side = np.isclose(X[:, 0], 0.0)
    u = r.u[problem.node_dofs[nodes]]
    # the prescribed nodes keep their value and carry no pressure
    np.testing.assert_allclose(u[on_side, z], -DROP, rtol=0, atol=1e-15)
    assert not r.active[0][on_side].any() and np.all(r.multipliers[0][on_side] == 0.0)
    assert r.active[0][~on_side].sum() >= 2 and np.all(r.multipliers[0][r.active[0]] > 0)
    # the master's bottom reaction balances the slave's nodal contact forces D_jj lam_j
    # along the step's nodal normals (those of the flat bottom at the start, -e_z)
    lower = problem.solids.index(lo)
    bottom = lo.boundary_dofs("bottom", (z,)) + problem.dof_offset[lower]
    reaction = float((problem.stiffness() @ r.u)[bottom].sum())
    contact = float(np.sum(r.weights[0] * r.multipliers[0]))
    assert contact > 0.5 * P  # most of the load goes through the contact
    assert reaction == pytest.approx(contact, rel=1e-10)
