"""Stiff and extreme parameters on the coarse built-in Hertz problem.

The ALM solution does not depend on its parameter; extreme moduli ratios and a large
approach still converge in one load step with the reactions in balance.
"""

import numpy as np
import pytest

import mortar_contact as mc


@pytest.fixture(scope="module")
def meshes():
    return mc.meshing.hertz2d_meshes(0.25)


def _solve(meshes, method="alm", E_cyl=None, approach=None, settings=None):
    from examples import hertz2d

    cyl, block = meshes
    old = hertz2d.APPROACH
    try:
        if approach is not None:
            hertz2d.APPROACH = approach
        pr, sc, sb = hertz2d.build_problem(cyl, block, method, settings=settings)
        if E_cyl is not None:
            sc.material = mc.ElasticMaterial(E=E_cyl, nu=hertz2d.NU)
        r = pr.solve()
        return pr, r, hertz2d.hertz_errors(pr, r, sc, sb)
    finally:
        hertz2d.APPROACH = old


def test_alm_solution_does_not_depend_on_its_parameter(meshes):
    _, ref, _ = _solve(meshes)
    for k in (1e-4, 1e8):
        _, r, _ = _solve(meshes, mc.ALM(penalty_factor=k))
        assert r.newton_iterations <= 6
        assert np.abs(r.u - ref.u).max() <= 1e-10 * np.abs(ref.u).max()


@pytest.mark.parametrize("E_cyl", [2.0e3, 2.0e7])
def test_moduli_ratio_of_1e2(meshes, E_cyl):
    _, _, e0 = _solve(meshes)
    _, r, e = _solve(meshes, E_cyl=E_cyl)
    assert r.converged and r.newton_iterations <= 8
    assert e["dP_rel"] < 1e-8
    # the force follows the effective modulus: E* drops ~50x (soft) or at most doubles
    ratio = e["P_bottom"] / e0["P_bottom"]
    assert (ratio < 0.1) if E_cyl < 2e5 else (1.2 < ratio < 2.0)


def test_large_approach(meshes):
    # d = R / 10: contact half-width about a quarter of the radius
    _, r, e = _solve(meshes, approach=1.0)
    assert r.newton_iterations <= 8
    assert e["dP_rel"] < 1e-8
    assert 0.2 < e["a"] / 10.0 < 0.35


def test_stiff_penalty_converges(meshes):
    # kappa = 1e6: the active set of each step is made consistent with its linearisation
    _, r, e = _solve(meshes, mc.Penalty(penalty_factor=1e6))
    assert r.newton_iterations <= 8
    assert e["dP_rel"] < 1e-8
    _, ra, _ = _solve(meshes)
    # penetration lam / eps is O(1e-6) of the ALM solution's scale
    assert np.abs(r.u - ra.u).max() < 1e-4 * np.abs(ra.u).max()


def test_too_stiff_penalty_fails_with_a_hint(meshes):
    from examples import hertz2d

    pr, _, _ = hertz2d.build_problem(*meshes, mc.Penalty(penalty_factor=1e9))
    with pytest.raises(mc.ConvergenceError, match="penalty 1e\\+09 E/h.*method='alm'") as exc:
        pr.solve()
    assert exc.value.history
    assert not pr.u.any()  # the previous (initial) state is intact


def test_quadratic_convergence_once_the_active_set_is_fixed(meshes):
    _, r, _ = _solve(meshes, settings=mc.NewtonSettings(geometry="current"))
    cur = [h for h in r.history if h["kinematics"] == "current"]
    assert all(h["n_changed"] == 0 for h in cur[1:])  # the active set is fixed
    res = [h["res"] for h in cur]
    # order of convergence log(r_{k+1}) / log(r_k) of a quadratic method is about 2
    assert np.log(res[1]) / np.log(res[0]) > 1.8
    assert res[-1] < 1e-13


@pytest.mark.parametrize("method", ["alm", "penalty"])
def test_tangent_is_built_only_for_states_that_are_solved_from(meshes, method, monkeypatch):
    """The converged state gets values only: C and the derivative rows are built once per
    current-kinematics solve, not for the final evaluation that ends the step."""
    from mortar_contact.solvers import newton

    built = []
    original = newton._Contact.with_multipliers

    def counting(self, lam):
        built.append(self.parts is not None)
        return original(self, lam)

    monkeypatch.setattr(newton._Contact, "with_multipliers", counting)
    _, r, rec = _solve(meshes, method, settings=mc.NewtonSettings(geometry="current"))
    current = [h for h in r.history if h["kinematics"] == "current"]
    assert len(current) >= 2
    # one tangent per current-kinematics solve: every current entry but the last
    assert sum(built) == len(current) - 1
    assert rec["dP_rel"] < 1e-8


@pytest.mark.parametrize("ratio", [1e-3, 1e3])
def test_3d_moduli_ratio_of_1e3(ratio):
    """A sphere 1000 times stiffer or softer than its block converges in one step, with
    the reactions in balance and the Hertz contact radius of the combined modulus."""
    from examples import hertz3d

    E, nu, R, d = hertz3d.E, hertz3d.NU, hertz3d.R, hertz3d.APPROACH
    # the residual is relative to the step's force scale |K u|, which the stiff sphere's
    # prescribed approach makes ~1e3 times the contact force: tol_residual 1e-12 holds
    # the reactions to 1e-9 of it (1e-10 left them at 4.6e-8)
    settings = mc.NewtonSettings(tol_residual=1e-12)
    pr, ss, sb = hertz3d.build_problem(*mc.meshing3d.hertz3d_meshes(0.5, "tet"), "alm",
                                       settings=settings)  # fmt: skip
    ss.material = mc.ElasticMaterial(E=E * ratio, nu=nu)
    r = pr.solve()
    assert r.converged and r.newton_iterations <= 8
    f = pr.stiffness() @ r.u
    bottom = f[sb.boundary_dofs("block_bottom", (2,)) + pr.dof_offset[1]].sum()
    top = f[ss.boundary_dofs("sph_top", (2,))].sum()
    assert abs(bottom + top) < 1e-8 * abs(bottom)  # measured 6.6e-10 (AMG-GMRES tolerance)
    e_star = 1.0 / ((1 - nu**2) / (E * ratio) + (1 - nu**2) / E)
    a = (3 * 4 * bottom * R / (4 * e_star)) ** (1 / 3)
    # as for equal moduli (a = 1.04 on this coarse mesh; sqrt(R d) = 1): measured 1.03, 1.05
    assert 0.9 * np.sqrt(R * d) < a < 1.1 * np.sqrt(R * d)
    assert r.active[0].sum() >= 3


@pytest.mark.parametrize("dim", [2, 3])
def test_unloading_releases_the_contact_and_reloading_repeats_the_step(dim):
    """Load, unload to the touching state (load factor 0) and load again: the unloaded
    state is u = 0 with no pressure (the bodies touch at one point, with zero gap), and
    the reloaded one repeats the first (3D: the AMG back end, through an empty active set
    and a displacement criterion at u = 0)."""
    if dim == 2:
        from examples import hertz2d as example

        meshes = mc.meshing.hertz2d_meshes(0.25)
    else:
        from examples import hertz3d as example

        meshes = mc.meshing3d.hertz3d_meshes(0.5, "tet")
    pr, _, _ = example.build_problem(*meshes, "alm")
    first = pr.solve(1.0)
    unloaded = pr.solve(0.0)
    scale = np.abs(first.u).max()
    # 3D: the AMG-GMRES tolerance bounds what is left of u (measured 1.3e-11 relative)
    assert unloaded.converged and np.abs(unloaded.u).max() < 1e-10 * scale
    assert np.abs(unloaded.multipliers[0]).max() < 1e-10 * first.multipliers[0].max()
    again = pr.solve(1.0)
    if dim == 3:
        assert again.linear_solver == "amg"
    # the GMRES tolerance bounds the difference (measured 2e-11 relative in 3D)
    np.testing.assert_allclose(again.u, first.u, rtol=0, atol=1e-8 * scale)


@pytest.mark.parametrize("dim", [2, 3])
def test_a_model_far_from_the_origin_gives_the_same_contact(dim):
    """The same Hertz problem moved by 1e5 (100000 times the contact radius): the contact
    works in coordinates centred on the model, so the multipliers agree with the
    untranslated ones to the round-off of the bulk stiffness at that position (measured
    2e-10 in 2D, 4e-12 in 3D; with uncentred coordinates the 2D step does not converge)."""
    if dim == 2:
        from examples import hertz2d as example

        meshes = mc.meshing.hertz2d_meshes(0.25)
    else:
        from examples import hertz3d as example

        meshes = mc.meshing3d.hertz3d_meshes(0.5, "tet")
    shift = np.array([1e5, -1e5, 1e5][:dim])[:, None]
    moved = [type(m)(m.p + shift, m.t, _boundaries=m._boundaries) for m in meshes]
    results = []
    for ms in (meshes, moved):
        pr, _, _ = example.build_problem(*ms, "alm")
        results.append(pr.solve())
    ref, far = results
    assert far.newton_iterations == ref.newton_iterations
    np.testing.assert_array_equal(far.active[0], ref.active[0])
    np.testing.assert_allclose(far.multipliers[0], ref.multipliers[0], rtol=0,
                               atol=1e-8 * ref.multipliers[0].max())  # fmt: skip


@pytest.mark.parametrize(
    "lower, upper", [("hex", "hex"), ("hex", "tet"), ("tet", "hex"), ("tet", "tet")]
)
def test_initial_penetration_alone_drives_the_step(lower, upper):
    """A block placed 0.01 into another, with no load and nothing prescribed but zeros:
    the step's only driver is the initial gap, so the residual has no scale at u = 0.
    The scale is taken at the first iterate that moves; a tiny fixed floor would make the
    next residual read as 1e286 and stop the step as diverged. On tets both surfaces have
    diagonals along x = y, so clip polygons have vertices at crossings of nearly parallel
    edges (see test_nearly_parallel_edge_crossing_keeps_the_exact_moments)."""
    from tests.test_patch3d import block

    lo = mc.Solid(block(-1.0, 0.0, 3, lower), E=1e3, nu=0.3, name="lower")
    up = mc.Solid(block(-0.01, 0.99, 4, upper), E=1e3, nu=0.3, name="upper")
    bcs = [mc.DirichletBC(lo, "bottom"), mc.DirichletBC(up, "top", (2,))]
    bcs += [mc.DirichletBC(b, "x0", (0,)) for b in (lo, up)]
    bcs += [mc.DirichletBC(b, "y0", (1,)) for b in (lo, up)]
    pr = mc.ContactProblem(
        [lo, up], [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))], bcs,
        settings=mc.NewtonSettings(linear_solver="direct"),
    )  # fmt: skip
    r = pr.solve()
    assert r.converged and r.newton_iterations <= 6  # measured 3
    assert r.active[0].all()
    reaction = float((pr.stiffness() @ r.u)[lo.boundary_dofs("bottom", (2,))].sum())
    contact = float(np.sum(r.weights[0] * r.multipliers[0]))
    # closing 0.01 over two unit blocks: about E 0.01 / 2 on the unit area
    assert 4.5 < contact < 5.5
    assert reaction == pytest.approx(contact, rel=1e-8)


def _rotated_blocks(dim, lower, upper, Q):
    """Two unit blocks, the upper one shifted so that it overhangs in x (and y), both
    rotated by Q about (0.37, ...): lower bottom held, upper top moved by Q (0.005, ...,
    -0.02), prescribed in every component, so that the problem is the image under Q."""
    import skfem

    cls = {"tri": skfem.MeshTri, "quad": skfem.MeshQuad, "tet": skfem.MeshTet,
           "hex": skfem.MeshHex}  # fmt: skip
    c = np.full(dim, 0.37)[:, None]

    def block(z0, z1, n, kind, shift):
        g = np.linspace(0.0, 1.0, n + 1)
        m = cls[kind].init_tensor(*([g + s for s in shift] + [np.linspace(z0, z1, n + 1)]))
        m = m.with_boundaries({"bottom": lambda x: np.isclose(x[dim - 1], z0),
                               "top": lambda x: np.isclose(x[dim - 1], z1)})  # fmt: skip
        return type(m)(Q @ (m.p - c) + c, m.t, _boundaries=m.boundaries)

    lo = mc.Solid(block(-1.0, 0.0, 3, lower, [0.0] * (dim - 1)), E=1e3, nu=0.3, name="lower")
    up = mc.Solid(block(0.0, 1.0, 4, upper, [0.13, 0.07][: dim - 1]), E=1e3, nu=0.3,
                  name="upper")  # fmt: skip
    d = Q @ np.r_[0.005, [0.0] * (dim - 2), -0.02]
    bcs = [mc.DirichletBC(lo, "bottom")]
    bcs += [mc.DirichletBC(up, "top", (k,), float(d[k])) for k in range(dim)]
    return mc.ContactProblem(
        [lo, up], [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))], bcs,
        settings=mc.NewtonSettings(linear_solver="direct"),
    )  # fmt: skip


@pytest.mark.parametrize(
    "dim, lower, upper",
    [(2, "tri", "tri"), (2, "tri", "quad"), (3, "tet", "tet"), (3, "tet", "hex")],  # fmt: skip
)
def test_a_rotated_model_gives_the_rotated_solution(dim, lower, upper):
    """Nothing in the search, segmentation or kernels prefers the coordinate axes: the
    same overhanging contact rotated by Q gives u_Q = Q u at every node and the same
    multipliers, to round-off (measured 1e-14 and 1e-13)."""
    from scipy.spatial.transform import Rotation

    if dim == 2:
        Q = np.array([[np.cos(0.5), -np.sin(0.5)], [np.sin(0.5), np.cos(0.5)]])
    else:
        Q = Rotation.from_rotvec([0.3, -0.5, 0.4]).as_matrix()
    results = []
    for R in (np.eye(dim), Q):
        pr = _rotated_blocks(dim, lower, upper, R)
        r = pr.solve()
        assert r.converged and r.newton_iterations <= 5
        results.append((pr.node_dofs, r))
    (dofs0, r0), (dofs1, r1) = results
    u0, u1 = r0.u[dofs0], r1.u[dofs1]
    # the slave overhangs the master by 0.13 (and 0.07): its covered measure sum D_jj is
    # the overlap 0.87 (0.87 x 0.93) of the unit face, up to the deformation
    overlap = 0.87 if dim == 2 else 0.87 * 0.93
    assert r0.weights[0].sum() == pytest.approx(overlap, rel=0.02)
    np.testing.assert_array_equal(r1.active[0], r0.active[0])
    np.testing.assert_allclose(u1, u0 @ Q.T, rtol=0, atol=1e-11 * np.abs(u0).max())
    np.testing.assert_allclose(r1.multipliers[0], r0.multipliers[0], rtol=0,
                               atol=1e-10 * r0.multipliers[0].max())  # fmt: skip
