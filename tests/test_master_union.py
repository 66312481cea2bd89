"""A slave surface on several master surfaces (``ContactPair(master=[...])``).

A slave node carries one multiplier, so a body resting on two supports is one pair whose
master is the union of both support surfaces. Checks: (1) held flat masters give the same
slave solution whether the flat master is one surface, two boundaries of one solid that
share a node, or the surfaces of two solids (2D and 3D; the gap of every slave point is
the same in all three); (2) two elastic supports carry the load with the contact forces
in balance with both supports' reactions; (3) a slave surface given to two pairs, and a
master union of triangle and quadrilateral facets, are refused with a clear error.
"""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from mortar_contact.errors import ContactInputError

#: the supports reach to x = WIDTH, beyond the slave (x <= 1) as it expands under load
E, NU, P, SPLIT, WIDTH = 1.0e3, 0.3, 5.0, 0.4, 1.2


def _mesh(kind, x0, x1, z0, z1, n, dim, y1=WIDTH):
    cls = {"tri": skfem.MeshTri, "quad": skfem.MeshQuad, "hex": skfem.MeshHex,
           "tet": skfem.MeshTet}[kind]  # fmt: skip
    gx = np.linspace(x0, x1, n + 1)
    axes = [gx] + ([np.linspace(0.0, y1, n + 1)] if dim == 3 else []) + [
        np.linspace(z0, z1, n + 1)]  # fmt: skip
    m = cls.init_tensor(*axes)
    up = dim - 1
    return m.with_boundaries({
        "bottom": lambda x: np.isclose(x[up], z0),
        "top": lambda x: np.isclose(x[up], z1),
        "top_a": lambda x: np.isclose(x[up], z1) & (x[0] < SPLIT + 1e-9),
        "top_b": lambda x: np.isclose(x[up], z1) & (x[0] > SPLIT - 1e-9),
        "x0": lambda x: np.isclose(x[0], x0),
        "y0": lambda x: np.isclose(x[1], 0.0) if dim == 3 else np.zeros(x.shape[1], bool),
    })  # fmt: skip


def _slave(kind, dim):
    return mc.Solid(_mesh(kind, 0.0, 1.0, 0.0, 1.0, 4, dim, y1=1.0), E=E, nu=NU, name="slave")


def _solve(slave, masters, pairs_master, held: bool, dim):
    """The slave pressed by P on its top onto ``masters`` (held in place, or fixed at the
    bottom only); rollers at x = 0 (and y = 0 in 3D)."""
    z = dim - 1
    bcs = [mc.DirichletBC(slave, "x0", (0,))]
    if dim == 3:
        bcs.append(mc.DirichletBC(slave, "y0", (1,)))
    for m in masters:
        bcs.append(mc.DirichletBC(m, "bottom"))
        if held:
            bcs.append(mc.DirichletBC(m, "top"))
        elif dim == 3:
            bcs.append(mc.DirichletBC(m, "y0", (1,)))
    traction = tuple(-P if c == z else 0.0 for c in range(dim))
    problem = mc.ContactProblem(
        [slave, *masters],
        [mc.ContactPair(slave=(slave, "bottom"), master=pairs_master)],
        bcs,
        [mc.TractionLoad(slave, "top", traction)],
        settings=mc.NewtonSettings(linear_solver="direct"),
    )
    return problem, problem.solve()


@pytest.mark.parametrize("slave_kind, master_kind, dim",
                         [("tri", "quad", 2), ("hex", "hex", 3)])  # fmt: skip
def test_held_flat_master_split_any_way_gives_one_solution(slave_kind, master_kind, dim):
    one = mc.Solid(_mesh(master_kind, 0.0, WIDTH, -1.0, 0.0, 5, dim), E=E, nu=NU, name="one")
    _, ref = _solve(_slave(slave_kind, dim), [one], (one, "top"), True, dim)

    # two boundaries of one solid that share the nodes on x = SPLIT
    same = mc.Solid(_mesh(master_kind, 0.0, WIDTH, -1.0, 0.0, 6, dim), E=E, nu=NU, name="same")
    s1 = _slave(slave_kind, dim)
    _, r1 = _solve(s1, [same], [(same, "top_a"), (same, "top_b")], True, dim)

    # the surfaces of two solids, meshed differently, meeting at x = SPLIT
    a = mc.Solid(_mesh(master_kind, 0.0, SPLIT, -1.0, 0.0, 3, dim), E=E, nu=NU, name="a")
    b = mc.Solid(_mesh(master_kind, SPLIT, WIDTH, -1.0, 0.0, 3, dim), E=E, nu=NU, name="b")
    s2 = _slave(slave_kind, dim)
    _, r2 = _solve(s2, [a, b], [(a, "top"), (b, "top")], True, dim)

    n = s1.n_dofs  # the slave is the first solid: its DOFs come first
    scale = np.abs(ref.u[:n]).max()
    for r in (r1, r2):
        assert r.converged
        np.testing.assert_allclose(r.u[:n], ref.u[:n], rtol=0, atol=1e-10 * scale)
        np.testing.assert_allclose(r.multipliers[0], ref.multipliers[0], rtol=1e-10)
        # uniform stress: the default (geometrically linear) kinematics carry P per
        # reference area
        np.testing.assert_allclose(r.multipliers[0], P, rtol=1e-10)


@pytest.mark.parametrize("kind, dim", [("tri", 2), ("hex", 3)])
def test_two_elastic_supports_balance_the_load(kind, dim):
    a = mc.Solid(_mesh(kind, 0.0, SPLIT, -1.0, 0.0, 3, dim), E=E, nu=NU, name="a")
    b = mc.Solid(_mesh(kind, SPLIT, 1.0, -1.0, 0.0, 3, dim), E=E, nu=NU, name="b")
    problem, r = _solve(_slave(kind, dim), [a, b], [(a, "top"), (b, "top")], False, dim)
    assert r.converged and r.newton_iterations <= 6
    z = dim - 1
    Ku = problem.stiffness() @ r.u
    reactions = [
        float(Ku[s.boundary_dofs("bottom", (z,)) + problem.dof_offset[problem.solids.index(s)]]
              .sum())
        for s in (a, b)
    ]  # fmt: skip
    contact = float(np.sum(r.weights[0] * r.multipliers[0]))
    assert contact == pytest.approx(P, rel=1e-10)  # the slave's top area is 1
    assert sum(reactions) == pytest.approx(P, rel=1e-10)
    # each support carries a share near its width
    assert reactions[0] / P == pytest.approx(SPLIT, abs=0.1)


def test_slave_surface_in_two_pairs_is_refused():
    slave = _slave("tri", 2)
    a = mc.Solid(_mesh("tri", 0.0, SPLIT, -1.0, 0.0, 3, 2), E=E, nu=NU, name="a")
    b = mc.Solid(_mesh("tri", SPLIT, 1.0, -1.0, 0.0, 3, 2), E=E, nu=NU, name="b")
    pairs = [mc.ContactPair(slave=(slave, "bottom"), master=(a, "top")),
             mc.ContactPair(slave=(slave, "bottom"), master=(b, "top"))]  # fmt: skip
    with pytest.raises(ContactInputError, match=r"share 5 slave nodes.*master=\["):
        mc.ContactProblem([slave, a, b], pairs)


def test_master_union_of_triangles_and_quadrilaterals_is_refused():
    a = mc.Solid(_mesh("tet", 0.0, SPLIT, -1.0, 0.0, 2, 3), E=E, nu=NU, name="a")
    b = mc.Solid(_mesh("hex", SPLIT, 1.0, -1.0, 0.0, 2, 3), E=E, nu=NU, name="b")
    slave = _slave("hex", 3)
    with pytest.raises(ContactInputError, match="facets of one type"):
        mc.ContactPair(slave=(slave, "bottom"), master=[(a, "top"), (b, "top")])
