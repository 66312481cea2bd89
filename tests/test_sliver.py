"""A slave element covered on a sliver at the master's edge: the solution is continuous
as the sliver shrinks to nothing (ALM), 2D and 3D.

The slave block's top is longer than the master block pressed onto it; the master's edge
is swept across a slave element so that the covered part of the element's outer node
falls from a fifth of its support to zero. With the dual basis built on the covered part
alone, the exact constraint of such a node holds the gap extrapolated from the sliver and
keeps a finite force as the sliver vanishes (the force then jumps to zero, and Newton
cycles near it); the coverage penalty of ``formulation.coverage_penalty`` makes it fade."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from mortar_contact.formulation import COVERAGE_EXACT


def problem2d(width: float, geometry: str = "current") -> mc.ContactProblem:
    lo = skfem.MeshTri.init_tensor(np.linspace(0, 1, 5), np.linspace(-1, 0, 5))
    up = skfem.MeshTri.init_tensor(np.linspace(0, width, 4), np.linspace(0, 1, 5))
    names = {
        "bottom": lambda x: np.isclose(x[1], x[1].min()),
        "top": lambda x: np.isclose(x[1], x[1].max()),
        "left": lambda x: np.isclose(x[0], 0),
    }
    a = mc.Solid(lo.with_boundaries(names), E=1000.0, nu=0.3, name="slave")
    b = mc.Solid(up.with_boundaries(names), E=1000.0, nu=0.3, name="master")
    return mc.ContactProblem(
        [a, b],
        [mc.ContactPair(slave=(a, "top"), master=(b, "bottom"))],
        dirichlet=[
            mc.DirichletBC(a, "bottom"),
            mc.DirichletBC(a, "left", (0,)),
            mc.DirichletBC(b, "left", (0,)),
        ],  # fmt: skip
        loads=[mc.TractionLoad(b, "top", (0.0, -7.0))],
        settings=mc.NewtonSettings(geometry=geometry),
    )


def sweep(make, widths, node_x):
    """Displacements, Newton iterations and the slave node's force and covered share."""
    out = []
    for w in widths:
        pr = make(w)
        r = pr.solve()
        c = r.contact[0]
        j = int(np.flatnonzero(np.all(np.isclose(c.X[:, : len(node_x)], node_x), axis=1))[0])
        out.append((r.u.copy(), r.newton_iterations, float(np.linalg.norm(c.force[j])),
                    float(c.weight_ref[j] / c.tributary[j])))  # fmt: skip
    return out


def check_continuous(runs, widths):
    u = np.array([r[0] for r in runs])
    its = [r[1] for r in runs]
    step = float(np.abs(np.diff(widths)).max())
    jumps = np.abs(np.diff(u, axis=0)).max(axis=1) / np.abs(u).max()
    # the largest jump of any displacement between neighbouring sweep points is of the
    # order of the sweep step (relative to the largest displacement and the master width)
    assert jumps.max() <= 2.0 * step
    assert max(its) <= 5
    return jumps


def test_sliver_sweep_to_zero_is_continuous_2d():
    """The master's edge (its deformed end moves out by 1.4e-3) crosses x = 0.5, so the
    element [0.5, 0.75] goes from a sliver to uncovered; its outer node's force fades."""
    widths = 0.5 + np.linspace(0.0, -0.003, 7)
    runs = sweep(problem2d, widths, [0.75, 0.0])
    check_continuous(runs, widths)
    force, share = np.array([r[2] for r in runs]), np.array([r[3] for r in runs])
    assert share[0] > 0 and share[-1] == 0.0 and force[-1] == 0.0
    # below the exact share the force falls with the covered share, to nothing
    assert np.all(np.diff(force) <= 0) and force[0] < 1e-5 * 7.0 * 0.25


def test_sliver_sweep_to_zero_is_continuous_with_the_reference_geometry():
    """The linear kinematics pair the undeformed surfaces: the master's reference edge
    sweeps from 0.503 to 0.5, where the element [0.5, 0.75] is no longer covered."""
    widths = 0.5 + np.linspace(0.003, 0.0, 7)
    runs = sweep(lambda w: problem2d(w, "reference"), widths, [0.75, 0.0])
    check_continuous(runs, widths)
    force, share = np.array([r[2] for r in runs]), np.array([r[3] for r in runs])
    assert share[0] > 0 and share[-1] == 0.0 and force[-1] == 0.0
    assert np.all(np.diff(force) <= 0) and force[0] < 1e-5 * 7.0 * 0.25


def test_exact_share_crossing_is_continuous_2d():
    """The outer node's covered share crosses COVERAGE_EXACT (exact constraint above,
    coverage penalty below): no jump either."""
    widths = 0.5 + np.linspace(0.09, 0.13, 9)
    runs = sweep(problem2d, widths, [0.75, 0.0])
    share = np.array([r[3] for r in runs])
    assert share.min() < COVERAGE_EXACT < share.max()
    check_continuous(runs, widths)


def problem3d(width: float, geometry: str = "current") -> mc.ContactProblem:
    g = np.linspace(0, 1, 5)
    lo = skfem.MeshHex.init_tensor(g, g, np.linspace(-1, 0, 3))
    up = skfem.MeshHex.init_tensor(np.linspace(0, width, 4), np.linspace(0, 1, 4),
                                   np.linspace(0, 1, 3))  # fmt: skip
    names = {
        "bottom": lambda x: np.isclose(x[2], x[2].min()),
        "top": lambda x: np.isclose(x[2], x[2].max()),
        "x0": lambda x: np.isclose(x[0], 0),
        "y0": lambda x: np.isclose(x[1], 0),
    }
    a = mc.Solid(lo.with_boundaries(names), E=1000.0, nu=0.3, name="slave")
    b = mc.Solid(up.with_boundaries(names), E=1000.0, nu=0.3, name="master")
    bcs = [mc.DirichletBC(a, "bottom")]
    bcs += [mc.DirichletBC(b, "x0", (0,)), mc.DirichletBC(b, "y0", (1,))]
    return mc.ContactProblem(
        [a, b],
        [mc.ContactPair(slave=(a, "top"), master=(b, "bottom"))],
        dirichlet=bcs,
        loads=[mc.TractionLoad(b, "top", (0.0, 0.0, -7.0))],
        settings=mc.NewtonSettings(geometry=geometry),
    )


@pytest.mark.parametrize("widths", [0.5 + np.linspace(0.0, -0.006, 7)], ids=["to-zero"])
def test_sliver_sweep_to_zero_is_continuous_3d(widths):
    runs = sweep(problem3d, widths, [0.75, 0.5])
    force = np.array([r[2] for r in runs])
    assert force[-1] == 0.0
    check_continuous(runs, widths)


def test_every_back_end_treats_sliver_nodes_alike():
    """The coverage penalty in the standard-basis saddle system (2D) and in the AMG /
    GMRES back end (3D) gives the default back end's solution, at a width where the
    outer node is covered on a sliver."""
    ref = problem2d(0.499).solve()
    pr = problem2d(0.499)
    pr.settings = mc.NewtonSettings(linear_solver="direct", geometry="current")
    np.testing.assert_allclose(pr.solve().u, ref.u, rtol=0, atol=1e-12 * np.abs(ref.u).max())
    pr = problem2d(0.499)
    pr.formulation = mc.ALM(basis="standard")
    r = pr.solve()
    share = r.contact[0].weight_ref / r.contact[0].tributary
    assert np.any((share > 0) & (share < COVERAGE_EXACT))  # a node covered on a sliver
    assert r.newton_iterations <= 4
    ref = problem3d(0.498).solve()
    pr = problem3d(0.498)
    pr.settings = mc.NewtonSettings(linear_solver="amg", geometry="current")
    r = pr.solve()
    assert r.linear_solver == "amg"
    np.testing.assert_allclose(r.u, ref.u, rtol=0, atol=1e-9 * np.abs(ref.u).max())
