"""Warnings when a step leaves its range of validity, and the errors of the likeliest
set-up mistakes: each provoked here, its message asserted."""

import logging

import numpy as np
import pytest

import mortar_contact as mc
from mortar_contact.errors import ContactInputError, ConvergenceError
from tests.test_kinematics import block2d, readme_problem, soft_hex_on_stiff_tet


def blocks(slave="top", master="bottom", gap=0.0, method="alm"):
    lower = mc.Solid(block2d(-1.0, 0.0, 4), E=1000.0, nu=0.3, name="lower")
    upper = mc.Solid(block2d(gap, 1.0 + gap, 7), E=1000.0, nu=0.3, name="upper")
    return mc.ContactProblem(
        [lower, upper],
        [mc.ContactPair(slave=(lower, slave), master=(upper, master))],
        dirichlet=[
            mc.DirichletBC(lower, "bottom", (1,)),
            mc.DirichletBC(lower, "left", (0,)),
            mc.DirichletBC(upper, "left", (0,)),
        ],
        loads=[mc.TractionLoad(upper, "top", (0.0, -7.0))],
        method=method,
    )


def warnings_of(caplog, problem, load_factor=1.0):
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="mortar_contact.problem"):
        result = problem.solve(load_factor)
    return result, [r.getMessage() for r in caplog.records]


def test_a_soft_penalty_that_lets_a_block_sink_is_warned_about(caplog):
    r, msgs = warnings_of(caplog, blocks(method=mc.Penalty(penalty_factor=1e-3)))
    depth = -np.nanmin(r.contact[0].gap)
    assert depth > 1.7  # more than the element size 0.25 (the block sinks)
    (msg,) = [m for m in msgs if "penetrates" in m]
    assert f"penetrates the master by {depth:.4g}" in msg
    assert "times its element size 0.25" in msg and "method='alm'" in msg
    # the default penalty keeps the penetration at 1e-4 of the element size: no warning
    _, msgs = warnings_of(caplog, blocks(method="penalty"))
    assert not [m for m in msgs if "penetrates" in m]


def test_strains_beyond_the_small_strain_range_are_warned_about(caplog):
    pr = readme_problem("top")
    pr.loads[0] = mc.TractionLoad(pr.solids[1], "top", (0.0, -1e4))
    r, msgs = warnings_of(caplog, pr)
    strain = [m for m in msgs if "small-strain range" in m]
    assert len(strain) == 2  # one per solid, once in the step
    u = r.u[pr.node_dofs]
    assert f"largest |u| {np.linalg.norm(u[pr.solids[0].n_nodes :], axis=1).max():.4g}" in "".join(
        strain
    )
    assert any("solid 'upper': the displacement changes by 9.1 times" in m for m in strain)
    _, msgs = warnings_of(caplog, readme_problem("top"))  # 0.7 % strain
    assert not msgs


def test_a_slave_edge_beyond_the_master_is_warned_about(caplog):
    """The soft hex block on the stiff tet block of equal footprint: the slave's lateral
    strain moves its edge beyond the master's."""
    current = mc.NewtonSettings(geometry="current")
    r, msgs = warnings_of(caplog, soft_hex_on_stiff_tet(wide=False, settings=current))
    (msg,) = [m for m in msgs if "beyond the master's edge" in m]
    c = r.contact[0]
    share = 1 - c.weight / c.tributary
    assert f"{int((c.active & (share > 1e-3)).sum())} active slave nodes" in msg
    assert f"up to {100 * share[c.active].max():.3g} %" in msg
    assert 0.1 < share.max() < 0.2  # the corner node: about 2 x 1.5 % of its 1/3 support
    _, msgs = warnings_of(caplog, soft_hex_on_stiff_tet(wide=True, settings=current))
    assert not [m for m in msgs if "beyond the master's edge" in m]


def cylinder_slid_on_block(curved_master: bool, slide: float, geometry="reference"):
    """The Hertz half cylinder pressed by 0.3 into its block and moved along it by
    ``slide``: the block's top (flat) or the cylinder (curved, radius 10) is the master."""
    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    sc = mc.Solid(cyl, E=2e5, nu=0.3, name="cylinder")
    sb = mc.Solid(block, E=2e5, nu=0.3, name="block")
    if curved_master:
        pair = mc.ContactPair(slave=(sb, "block_contact"), master=(sc, "cyl_contact"))
    else:
        pair = mc.ContactPair(slave=(sc, "cyl_contact"), master=(sb, "block_contact"))
    bcs = [mc.DirichletBC(sb, "block_bottom"), mc.DirichletBC(sc, "cyl_top", (1,), -0.3),
           mc.DirichletBC(sc, "cyl_top", (0,), slide)]  # fmt: skip
    return mc.ContactProblem([sc, sb], [pair], bcs, settings=mc.NewtonSettings(geometry=geometry))


def test_sliding_along_a_curved_master_is_warned_about_with_the_linear_kinematics(caplog):
    """Moved by 1.0 along the curved master (curvature 0.1): the master's normal turns by
    0.094 rad across the sliding; the same sliding along the flat master is exact with
    these kinematics, and the current kinematics follow it: no warning."""
    r, msgs = warnings_of(caplog, cylinder_slid_on_block(True, 1.0))
    (msg,) = [m for m in msgs if "slides" in m]
    c = r.contact[0]
    slide = np.linalg.norm(c.slip, axis=1)[c.active].max()
    assert 0.9 < slide < 1.0  # the block's surface follows a little
    assert f"slides {slide:.4g} relative to the master" in msg
    assert "(curvature 0.1; warned above 0.05)" in msg and "geometry='current'" in msg
    _, msgs = warnings_of(caplog, cylinder_slid_on_block(True, 0.3))
    assert not [m for m in msgs if "slides" in m]  # 0.028 rad
    r, msgs = warnings_of(caplog, cylinder_slid_on_block(False, 1.0))
    assert not [m for m in msgs if "slides" in m]
    # on the flat master the contact force does not depend on the sliding
    ref = cylinder_slid_on_block(False, 0.0).solve()
    np.testing.assert_allclose(r.contact[0].resultant, ref.contact[0].resultant, rtol=1e-10)
    np.testing.assert_allclose(r.contact[0].slip[:, 0][r.contact[0].active] -
                               ref.contact[0].slip[:, 0][ref.contact[0].active], 1.0,
                               rtol=1e-10)  # fmt: skip


def test_surfaces_that_face_the_same_way_are_named():
    same_way = r"master 'top'\) has no candidate facet pair: the outward normals .* the same way"
    with pytest.raises(ConvergenceError, match=same_way) as exc:
        blocks(master="top").solve()
    assert "check the boundary names" in exc.value.reason


def test_a_body_under_force_control_that_starts_apart_is_named():
    pr = blocks(gap=0.1)
    with pytest.raises(ConvergenceError, match=r"start 0\.1 apart .* solid 'upper' has no "
                       "Dirichlet condition that holds it before it touches"):  # fmt: skip
        pr.solve()
    np.testing.assert_array_equal(pr.u, 0.0)  # the state before the step


def test_bad_problem_inputs_name_the_field():
    pr = blocks()
    lower, upper = pr.solids
    pairs, bcs = pr.pairs, pr.dirichlet
    dict_settings = r"'settings' = \{'max_iterations': 5\}: must be a mortar_contact.NewtonSe"
    with pytest.raises(ContactInputError, match=dict_settings):
        mc.ContactProblem([lower, upper], pairs, bcs, settings={"max_iterations": 5})
    with pytest.raises(ContactInputError, match="solid 'lower' is listed twice"):
        mc.ContactProblem([lower, upper, lower], pairs, bcs)
    with pytest.raises(ContactInputError, match=r"'dirichlet': entry 0 is a tuple"):
        mc.ContactProblem([lower, upper], pairs, [(lower, "bottom")])
    with pytest.raises(ContactInputError, match=r"solve: load_factor = '1.0': must be a finite"):
        pr.solve("1.0")


def test_a_corner_wrapping_slave_is_not_warned_about(caplog):
    """The side of a slave surface that wraps the corner is not covered by the master at
    all: no facet is cut by the master's edge, so nothing is warned."""
    r, msgs = warnings_of(caplog, readme_problem("top_right"))
    assert r.contact[0].facet_coverage.min() == 0.0  # the side facets
    assert not msgs
