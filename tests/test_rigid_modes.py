"""Bodies that can move rigidly with nothing resisting them are refused before the solve.

Frictionless contact holds a body only along the normals: a block pressed onto a flat
master with no condition along the interface can slide, and its system is singular. The
check names the solid and the motion; constrained problems pass it.
"""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from mortar_contact.errors import ContactInputError
from mortar_contact.rigid_modes import unrestrained_motions


def _blocks(dim, kind):
    """The patch-test blocks: 2D ``bottom, top, left``; 3D ``bottom, top, x0, y0``."""
    if dim == 2:
        from tests.test_patch import block

        return (
            mc.Solid(block(-1.0, 0.0, 2, 2, kind == "quad"), E=1e3, nu=0.3, name="lower"),
            mc.Solid(block(0.0, 1.0, 3, 3, kind == "quad"), E=1e3, nu=0.3, name="upper"),
        )
    from tests.test_patch3d import block

    return (
        mc.Solid(block(-1.0, 0.0, 2, kind), E=1e3, nu=0.3, name="lower"),
        mc.Solid(block(0.0, 1.0, 3, kind), E=1e3, nu=0.3, name="upper"),
    )


def _problem(dim, kind, bcs_upper):
    lo, up = _blocks(dim, kind)
    bcs = [mc.DirichletBC(lo, "bottom")] + [mc.DirichletBC(up, *b) for b in bcs_upper]
    traction = tuple(-5.0 if c == dim - 1 else 0.0 for c in range(dim))
    return mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))],
        bcs,
        [mc.TractionLoad(up, "top", traction)],
    )


@pytest.mark.parametrize(
    "dim, kind, bcs, motion",
    [
        (2, "tri", [], r"centroid displacement \(1, 0\), rotation 0 rad"),
        (3, "hex", [("x0", (0,))], r"centroid displacement \(0, 1, 0\), rotation \(0, 0, 0\)"),
    ],
)
def test_sliding_body_is_refused_with_its_motion(dim, kind, bcs, motion):
    problem = _problem(dim, kind, bcs)
    u0 = problem.u.copy()
    with pytest.raises(ContactInputError, match=r"solid 'upper' .*" + motion):
        problem.solve()
    assert np.array_equal(problem.u, u0)


@pytest.mark.parametrize(
    "dim, kind, bcs",
    [(2, "tri", [("left", (0,))]), (3, "hex", [("x0", (0,)), ("y0", (1,))])],
)
def test_held_bodies_pass(dim, kind, bcs):
    problem = _problem(dim, kind, bcs)
    assert unrestrained_motions(problem) == []
    assert problem.solve().converged


def test_each_part_of_a_solid_is_checked():
    """One solid with two disconnected blocks, the upper one free to slide: the check
    finds the part (the motion of the whole solid alone would be held by the lower)."""
    lo, up = _blocks(2, "tri")
    both = skfem.MeshTri(
        np.concatenate([lo.mesh.p, up.mesh.p], axis=1),
        np.concatenate([lo.mesh.t, up.mesh.t + lo.mesh.p.shape[1]], axis=1),
    )
    n_lo = lo.mesh.p.shape[1]
    both = both.with_boundaries({
        "bottom": lambda x: np.isclose(x[1], -1.0),
        "lower_top": lambda x: np.isclose(x[1], 0.0),
        "upper_bottom": lambda x: np.isclose(x[1], 0.0),
    })  # fmt: skip
    # the facets on y = 0 of each part: split the boundary by the part of the element
    f = both.boundaries["lower_top"]
    owner = both.f2t[0, f]
    lower_el = owner < lo.mesh.t.shape[1]
    both = both.with_boundaries({"lower_top": f[lower_el], "upper_bottom": f[~lower_el]})
    solid = mc.Solid(both, E=1e3, nu=0.3, name="two")
    problem = mc.ContactProblem(
        solid,
        [mc.ContactPair(slave=(solid, "upper_bottom"), master=(solid, "lower_top"))],
        [mc.DirichletBC(solid, "bottom")],
    )
    (found,) = unrestrained_motions(problem)
    assert found[0] == 0 and np.all(found[1] >= n_lo)
    assert np.allclose(found[2][:, 1], 0.0) and np.allclose(np.abs(found[2][:, 0]), 1.0)
