"""Load histories: conditions and loads as functions of the pseudo-time, solved step by
step with the converged state carried from one step to the next."""

import numpy as np
import pytest

import mortar_contact as mc
from mortar_contact.errors import ContactInputError, ConvergenceError
from tests.test_patch import P, block


def pushed_then_slid(settings=None, slide=0.02):
    """The README patch: the upper block's top pushed down by 0.01 in [0, 1], then moved
    sideways by ``slide`` in [1, 2] at fixed depth (its left side free)."""
    lo = mc.Solid(block(-1, 0, 5, 4, False), E=1e3, nu=0.3, name="lower")
    up = mc.Solid(block(0, 1, 7, 6, False), E=1e3, nu=0.3, name="upper")
    return mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))],
        dirichlet=[
            mc.DirichletBC(lo, "bottom"),
            mc.DirichletBC(up, "top", (1,), -0.01, history=mc.Ramp(0.0, 1.0)),
            mc.DirichletBC(up, "top", (0,), slide, history=mc.Ramp(1.0, 2.0)),
        ],
        settings=settings,
    )


def test_ramp_and_table():
    r = mc.Ramp(1.0, 3.0)
    assert [r(t) for t in (0.0, 1.0, 2.0, 3.0, 4.0)] == [0.0, 0.0, 0.5, 1.0, 1.0]
    tab = mc.Table((0.0, 1.0, 2.0), (0.0, 1.0, -1.0))
    assert [tab(t) for t in (-1.0, 0.5, 1.5, 3.0)] == [0.0, 0.5, 0.0, -1.0]
    with pytest.raises(ContactInputError, match="Ramp field 'end' = 1.0: must be greater"):
        mc.Ramp(1.0, 1.0)
    with pytest.raises(ContactInputError, match="'times' = \\(0.0, 0.0\\): must be strictly"):
        mc.Table((0.0, 0.0), (1.0, 2.0))
    with pytest.raises(ContactInputError, match="same length"):
        mc.Table((0.0, 1.0), (1.0,))


def test_push_then_slide_follows_the_history():
    pr = pushed_then_slid()
    up = pr.solids[1]
    top = up.boundary_dofs("top", (0,)) + pr.dof_offset[1]
    top_y = up.boundary_dofs("top", (1,)) + pr.dof_offset[1]
    results = pr.solve_history([0.5, 1.0, 1.5, 2.0])
    assert [r.load_factor for r in results] == [0.5, 1.0, 1.5, 2.0]
    for r, ux, uy in zip(results, (0.0, 0.0, 0.01, 0.02), (-0.005, -0.01, -0.01, -0.01),
                         strict=True):  # fmt: skip
        np.testing.assert_allclose(r.u[top], ux, atol=1e-15)
        np.testing.assert_allclose(r.u[top_y], uy, atol=1e-15)
    # frictionless and geometrically linear: the sliding leaves the contact force alone
    f1, f2 = results[1].contact[0].resultant, results[3].contact[0].resultant
    np.testing.assert_allclose(f2, f1, rtol=1e-10)
    # path independence of this model: the history's end state is the one-step state at t = 2
    one = pushed_then_slid().solve(2.0)
    np.testing.assert_allclose(results[-1].u, one.u, rtol=0, atol=1e-12 * np.abs(one.u).max())
    # each result owns its arrays: a later step does not change an earlier one
    assert not np.shares_memory(results[0].u, results[1].u)
    assert pr.load_factor == 2.0


def test_loads_follow_their_histories():
    lo = mc.Solid(block(-1, 0, 5, 4, False), E=1e3, nu=0.3)
    up = mc.Solid(block(0, 1, 7, 6, False), E=1e3, nu=0.3)
    corner = np.flatnonzero(np.isclose(up.mesh.p[0], 1.0) & np.isclose(up.mesh.p[1], 1.0))
    pr = mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))],
        dirichlet=[mc.DirichletBC(lo, "bottom"), mc.DirichletBC(up, "left", (0,))],
        loads=[mc.TractionLoad(up, "top", (0.0, -P), history=mc.Ramp(0.0, 1.0)),
               mc.PointLoad(up, corner, (0.0, -1.0), history=mc.Table((1.0, 2.0), (0.0, 2.0)))],
    )  # fmt: skip
    f_t, f_p = (ld.force() for ld in pr.loads)
    off = pr.dof_offset[1]
    for t, a, b in ((0.5, 0.5, 0.0), (1.0, 1.0, 0.0), (1.5, 1.0, 1.0), (3.0, 1.0, 2.0)):
        np.testing.assert_allclose(pr.force_at(t)[off:], a * f_t + b * f_p, atol=1e-14)
    r1, r2 = pr.solve_history([1.0, 2.0])
    # the slave is the upper block: the force on it points up, the traction plus 2 x 1
    np.testing.assert_allclose(r1.contact[0].resultant, [0.0, P], rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(r2.contact[0].resultant, [0.0, P + 2.0], rtol=1e-12, atol=1e-12)


def test_a_failed_step_keeps_the_history_and_says_where():
    """With one Newton iteration the current kinematics converge at t = 0 (nothing
    applied) and not at t = 1: the error carries the converged step and the time, and the
    problem keeps its state."""
    pr = pushed_then_slid(mc.NewtonSettings(geometry="current", max_iterations=1))
    with pytest.raises(ConvergenceError) as info:
        pr.solve_history([0.0, 1.0, 2.0])
    assert info.value.time == 1.0
    assert [r.load_factor for r in info.value.results] == [0.0]
    assert pr.load_factor == 0.0
    np.testing.assert_array_equal(pr.u, info.value.results[0].u)


def test_bad_histories_are_named():
    s = mc.Solid(block(0, 1, 2, 2, False), E=1.0, nu=0.3)
    with pytest.raises(ContactInputError, match="DirichletBC on 'top' field 'history' = 'x'"):
        mc.DirichletBC(s, "top", (1,), 1.0, history="x")
    with pytest.raises(ContactInputError, match=r"history\(0.0\) = nan: must be a finite"):
        mc.TractionLoad(s, "top", (0.0, 1.0), history=lambda t: float("nan"))
    with pytest.raises(ContactInputError, match="conflicts with an earlier condition on 3"):
        mc.ContactProblem(s, [], dirichlet=[
            mc.DirichletBC(s, "top", (1,), 1.0), mc.DirichletBC(s, "top", (1,), 1.0,
                                                               history=mc.Ramp(0, 1))])  # fmt: skip
    pr = mc.ContactProblem(s, [], dirichlet=[mc.DirichletBC(s, "bottom")])
    with pytest.raises(ContactInputError, match="times = \\[\\]: must be a non-empty"):
        pr.solve_history([])
    with pytest.raises(ContactInputError, match="times = 'ab': must be a sequence"):
        pr.solve_history("ab")
