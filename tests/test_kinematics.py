"""What the default small-strain kinematics mean, checked on the set-ups users write first.

* The nodal normals are those of the reference configuration, weighted by the covered
  area of each facet: a slave surface that wraps a corner (top and side, only the top
  touches) gives the solution of the top alone, and a sloped interface that rotates under
  a 10 % strain gives the same answer in one load step and in ten.
* ``StepResult.pressure`` is the nominal pressure (force per reference area); patch tests
  report the applied traction to round-off in it. The multipliers are per current area.
"""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from tests import test_patch as patch2d
from tests import test_patch3d as patch3d_blocks

P = 7.0


def block2d(y0, y1, n, quad=False):
    """The patch test's block with a slave boundary that wraps its top right corner."""
    m = patch2d.block(y0, y1, n, n, quad)
    return m.with_boundaries({"top_right": lambda x: np.isclose(x[1], y1) | np.isclose(x[0], 1.0)})


def readme_problem(slave: str, E=1000.0, settings=None, quad=False, method="alm"):
    """The README's usage problem; ``slave`` names the lower block's slave boundary."""
    lower = mc.Solid(block2d(-1.0, 0.0, 4, quad), E=E, nu=0.3, name="lower")
    upper = mc.Solid(block2d(0.0, 1.0, 7, quad), E=E, nu=0.3, name="upper")
    return mc.ContactProblem(
        [lower, upper],
        [mc.ContactPair(slave=(lower, slave), master=(upper, "bottom"))],
        dirichlet=[
            mc.DirichletBC(lower, "bottom", (1,)),
            mc.DirichletBC(lower, "left", (0,)),
            mc.DirichletBC(upper, "left", (0,)),
        ],
        loads=[mc.TractionLoad(upper, "top", (0.0, -P))],
        settings=settings,
        method=method,
    )


@pytest.mark.parametrize("geometry", ["current", "reference"])
@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
def test_corner_wrapping_slave_gives_the_solution_of_the_top_alone_2d(geometry, quad):
    settings = mc.NewtonSettings(geometry=geometry)
    top = readme_problem("top", settings=settings, quad=quad)
    wrap = readme_problem("top_right", settings=settings, quad=quad)
    rt, rw = top.solve(), wrap.solve()
    np.testing.assert_allclose(rw.u, rt.u, rtol=0, atol=1e-10 * np.abs(rt.u).max())
    X = wrap.X[wrap.surface_nodes(wrap.pairs[0].slave)]
    on_top = np.isclose(X[:, 1], 0.0)
    # the applied traction, per reference length, at every node of the top (the corner too)
    np.testing.assert_allclose(rw.pressure[0][on_top], P, rtol=1e-10)
    np.testing.assert_allclose(rt.pressure[0], P, rtol=1e-10)
    assert not rw.active[0][~on_top].any()
    assert np.all(rw.pressure[0][~on_top] == 0.0)


def block3d(z0, z1, n, kind):
    """The 3D patch test's block with a slave boundary over its top and two sides."""
    m = patch3d_blocks.block(z0, z1, n, kind)
    return m.with_boundaries({
        "top_sides": lambda x: np.isclose(x[2], z1) | np.isclose(x[0], 1.0)
        | np.isclose(x[1], 1.0),
    })  # fmt: skip


def patch3d(lower_kind, upper_kind, slave, n=(3, 4), moduli=(1000.0, 1000.0)):
    """Lower block (slave ``slave``) under an upper block pressed by P; rollers at x = 0,
    y = 0 and under the lower block."""
    lo = mc.Solid(block3d(-1, 0, n[0], lower_kind), E=moduli[0], nu=0.3, name="lower")
    up = mc.Solid(block3d(0, 1, n[1], upper_kind), E=moduli[1], nu=0.3, name="upper")
    bcs = [mc.DirichletBC(lo, "bottom", (2,))]
    for s in (lo, up):
        bcs += [mc.DirichletBC(s, "x0", (0,)), mc.DirichletBC(s, "y0", (1,))]
    return mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(lo, slave), master=(up, "bottom"))],
        dirichlet=bcs,
        loads=[mc.TractionLoad(up, "top", (0.0, 0.0, -P))],
    )


@pytest.mark.parametrize("kinds", [("hex", "tet"), ("tet", "hex")])
def test_corner_wrapping_slave_gives_the_solution_of_the_top_alone_3d(kinds):
    top = patch3d(*kinds, "top")
    wrap = patch3d(*kinds, "top_sides")
    rt, rw = top.solve(), wrap.solve()
    np.testing.assert_allclose(rw.u, rt.u, rtol=0, atol=1e-10 * np.abs(rt.u).max())
    X = wrap.X[wrap.surface_nodes(wrap.pairs[0].slave)]
    on_top = np.isclose(X[:, 2], 0.0)
    np.testing.assert_allclose(rw.pressure[0][on_top], P, rtol=1e-10)
    np.testing.assert_allclose(rt.pressure[0], P, rtol=1e-10)


@pytest.mark.parametrize("geometry", ["reference", "current"])
def test_readme_problem_reports_the_applied_traction(geometry):
    """The nominal pressure is P; the multiplier is P with the geometrically linear
    kinematics (default) and the pressure per deformed length, P / (1 + eps_xx), with
    the current ones."""
    pr = readme_problem("top", settings=mc.NewtonSettings(geometry=geometry))
    r = pr.solve()
    exx = 0.3 * P * 1.3 / 1000.0
    np.testing.assert_allclose(r.pressure[0], P, rtol=1e-12)
    lam = P if geometry == "reference" else P / (1 + exx)
    np.testing.assert_allclose(r.multipliers[0], lam, rtol=1e-12)


def sloped_meshes(n_lower, n_upper):
    """The two bodies of a 45-degree sloped interface: below (0, 0)-(1, 0)-(1, 1.5)-(0, 0.5),
    above (0, 0.5)-(1, 1.5)-(1, 2)-(0, 2), Q1 quads mapped from a tensor grid."""

    def mapped(n, lower):
        m = skfem.MeshQuad.init_tensor(np.linspace(0, 1, n + 1), np.linspace(0, 1, n + 1))
        s, t = m.p
        slope = 0.5 + s
        y = t * slope if lower else slope + t * (2.0 - slope)
        m = skfem.MeshQuad(np.stack([s, y]), m.t)
        names = {"slope": lambda x: np.isclose(x[1], 0.5 + x[0])}
        names["bottom" if lower else "top"] = lambda x: np.isclose(x[1], 0.0 if lower else 2.0)
        return m.with_boundaries(names)

    return mapped(n_lower, True), mapped(n_upper, False)


def sloped_problem(E, settings=None, method="alm"):
    """Every node held in x, the lower block fixed below, a downward traction P_s on the
    upper top: the interface force has the vertical component P_s per unit width, so the
    pressure per reference length is P_s (its normal turns under the vertical strain)."""
    a, b = sloped_meshes(3, 4)
    lo = mc.Solid(a, E=E, nu=0.29, name="lower")
    up = mc.Solid(b, E=E, nu=0.29, name="upper")
    return mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "slope"), master=(lo, "slope"))],
        dirichlet=[
            mc.DirichletBC(lo, "bottom"),
            mc.DirichletBC(lo, np.arange(lo.n_nodes), (0,)),
            mc.DirichletBC(up, np.arange(up.n_nodes), (0,)),
        ],
        loads=[mc.TractionLoad(up, "top", (0.0, -1e11))],
        settings=settings,
        method=method,
    )


@pytest.mark.parametrize("geometry", ["reference", "current"])
@pytest.mark.parametrize("steps", [1, 10])
def test_sloped_patch_gives_the_same_pressure_in_one_step_and_in_ten(steps, geometry):
    """The default kinematics and the current geometry with reference normals."""
    E = 7.6e11  # a vertical strain of 10 % in the lower body
    pr = sloped_problem(E, mc.NewtonSettings(geometry=geometry))
    for k in range(1, steps + 1):
        r = pr.solve(k / steps)
    u = r.u[pr.node_dofs]
    X = pr.X
    lower = np.arange(pr.solids[0].n_nodes)
    strain = -u[lower, 1] / np.where(X[lower, 1] > 0, X[lower, 1], 1.0)
    assert 0.09 < strain[X[lower, 1] > 0].max() < 0.11
    np.testing.assert_allclose(r.pressure[0], 1e11, rtol=1e-10)


def test_sloped_patch_with_normal_variation_follows_the_turned_normal():
    """With current normals (NewtonSettings(normal_variation=True)) the multiplier, per
    current length, is the load: the vertical force P_s on the turned interface."""
    pr = sloped_problem(7.6e11, mc.NewtonSettings(geometry="current", normal_variation=True))
    r = pr.solve()
    np.testing.assert_allclose(r.multipliers[0], 1e11, rtol=1e-10)


def rotate(mesh, angle):
    c, s = np.cos(angle), np.sin(angle)
    R = np.array([[c, -s], [s, c]])
    return type(mesh)(R @ mesh.p, mesh.t), R


ANGLE = np.radians(20.0)


def inclined_problem(E_slave, E_master, nu=0.3, angle=ANGLE, p=1.0, settings=None,
                     method="alm"):  # fmt: skip
    """The patch test of a tri slave block [0, 1]^2 (4 x 4 cells) on a quad master block
    [0, 1] x [-1, 0] (3 x 3), rotated by ``angle``: pressure p on the slave top and on the
    master bottom, the rigid motions held by prescribing the exact displacement at three
    nodes. Both blocks are in uniaxial stress p along the rotated normal; the returned
    exact displacement is in global components."""

    def strains(E):
        return p * nu * (1 + nu) / E, -p * (1 - nu**2) / E  # tangential, normal

    et_m, en_m = strains(E_master)
    et_s, en_s = strains(E_slave)
    lo = skfem.MeshQuad.init_tensor(np.linspace(0, 1, 4), np.linspace(-1, 0, 4))
    up = skfem.MeshTri.init_tensor(np.linspace(0, 1, 5), np.linspace(0, 1, 5))

    def exact_local(x, master):
        if master:
            return np.stack([et_m * x[0], en_m * (x[1] + 1)])
        return np.stack([et_s * x[0], en_s * x[1] + en_m])

    meshes, exact = [], []
    for m, master in ((lo, True), (up, False)):
        X = m.p.copy()
        mr, R = rotate(m, angle)
        y0, y1 = X[1].min(), X[1].max()
        mr = mr.with_boundaries({
            "bottom": lambda x, R=R, y0=y0: np.isclose((R.T @ x)[1], y0),
            "top": lambda x, R=R, y1=y1: np.isclose((R.T @ x)[1], y1),
        })  # fmt: skip
        meshes.append(mr)
        exact.append((R @ exact_local(X, master)).T)  # (n_nodes, 2)
    n_t = R @ np.array([0.0, 1.0])
    ms = mc.Solid(meshes[0], E=E_master, nu=nu, name="master")
    ss = mc.Solid(meshes[1], E=E_slave, nu=nu, name="slave")
    X_m, X_s = lo.p, up.p
    origin = int(np.flatnonzero((X_m[0] == 0) & (X_m[1] == -1))[0])
    right = int(np.flatnonzero(np.isclose(X_m[0], 1) & (X_m[1] == -1))[0])
    left = int(np.flatnonzero((X_s[0] == 0) & np.isclose(X_s[1], 0.5))[0])
    bcs = [
        mc.DirichletBC(ms, [origin]),
        mc.DirichletBC(ms, [right], (1,), float(exact[0][right, 1])),
        mc.DirichletBC(ss, [left], (0,), float(exact[1][left, 0])),
    ]
    pr = mc.ContactProblem(
        [ms, ss],
        [mc.ContactPair(slave=(ss, "bottom"), master=(ms, "top"))],
        dirichlet=bcs,
        loads=[
            mc.TractionLoad(ss, "top", tuple(-p * n_t)),
            mc.TractionLoad(ms, "bottom", tuple(p * n_t)),
        ],
        settings=settings,
        method=method,
    )
    return pr, np.concatenate(exact)


@pytest.mark.parametrize(
    "E_slave, E_master, nu",
    [(10.0, 10.0, 0.3), (1000.0, 1000.0, 0.3), (1000.0, 10.0, 0.0), (10.0, 1000.0, 0.0)],
    ids=["soft", "stiff", "stiff-on-soft", "soft-on-stiff"],
)
def test_inclined_nonmatching_patch_reports_the_applied_traction(E_slave, E_master, nu):
    """20 degrees, tri on quad, strains up to 9 % (E = 10): exact whenever the two
    surfaces stretch alike along the interface (equal moduli, or no lateral strain with
    moduli 100 apart)."""
    pr, exact = inclined_problem(E_slave, E_master, nu)
    r = pr.solve()
    u = r.u[pr.node_dofs]
    assert np.abs(u - exact).max() <= 1e-10 * np.abs(exact).max()
    np.testing.assert_allclose(r.pressure[0], 1.0, rtol=1e-10)
    assert r.active[0].all()


@pytest.mark.parametrize("E_slave, E_master", [(1000.0, 10.0), (10.0, 1000.0)])
def test_inclined_patch_with_different_lateral_stretch(E_slave, E_master):
    """With nu = 0.3 the soft block stretches 3.9 % along the interface, the stiff one
    0.04 %: in the deformed configuration the softer surface reaches beyond the other, so
    with current kinematics the load crosses the deformed overlap only (uniform stress is
    not their solution: the pressure varies by several percent); the geometrically linear
    contact (the default, geometry="reference") pairs the reference surfaces and is
    exact."""
    current = mc.NewtonSettings(geometry="current")
    pr, exact = inclined_problem(E_slave, E_master, settings=current)
    r = pr.solve()
    assert np.ptp(r.pressure[0][r.active[0]]) > 0.02
    pr, exact = inclined_problem(E_slave, E_master)
    r = pr.solve()
    u = r.u[pr.node_dofs]
    assert np.abs(u - exact).max() <= 1e-10 * np.abs(exact).max()
    np.testing.assert_allclose(r.pressure[0], 1.0, rtol=1e-10)


def soft_hex_on_stiff_tet(wide: bool, settings: mc.NewtonSettings | None = None):
    """A soft hex block (E = 20, slave) pressed by p = 1 onto a stiff tet block (E = 1e4,
    master) held at its bottom; ``wide``: the master reaches 0.2 beyond the slave on the
    sides that the slave's lateral strain (1.5 %) moves outwards, and all its nodes are
    held (a rigid foundation), so the slave's stress stays uniform."""
    lo_x = np.linspace(0.0, 1.2 if wide else 1.0, 4)
    lo = skfem.MeshTet.init_tensor(lo_x, lo_x, np.linspace(-1, 0, 4))
    lo = lo.with_boundaries({
        "bottom": lambda x: np.isclose(x[2], -1.0),
        "top": lambda x: np.isclose(x[2], 0.0),
        "x0": lambda x: np.isclose(x[0], 0.0),
        "y0": lambda x: np.isclose(x[1], 0.0),
    })  # fmt: skip
    ms = mc.Solid(lo, E=1e4, nu=0.3, name="stiff tet")
    ss = mc.Solid(block3d(0.0, 1.0, 3, "hex"), E=20.0, nu=0.3, name="soft hex")
    bcs = [mc.DirichletBC(ss, "x0", (0,)), mc.DirichletBC(ss, "y0", (1,))]
    if wide:
        bcs.append(mc.DirichletBC(ms, np.arange(ms.n_nodes)))
    else:
        bcs += [mc.DirichletBC(ms, "bottom", (2,)), mc.DirichletBC(ms, "x0", (0,)),
                mc.DirichletBC(ms, "y0", (1,))]  # fmt: skip
    return mc.ContactProblem(
        [ms, ss],
        [mc.ContactPair(slave=(ss, "bottom"), master=(ms, "top"))],
        dirichlet=bcs,
        loads=[mc.TractionLoad(ss, "top", (0.0, 0.0, -1.0))],
        settings=settings,
    )


@pytest.mark.parametrize("wide", [True, False])
def test_soft_hex_on_a_stiff_tet_block(wide):
    """With the default (geometrically linear) kinematics the slave keeps its reference
    coverage: exact whether the master reaches beyond the slave or not."""
    pr = soft_hex_on_stiff_tet(wide=wide)
    r = pr.solve()
    np.testing.assert_allclose(r.pressure[0], 1.0, rtol=1e-10)
    X = pr.X[pr.surface_nodes(pr.pairs[0].slave)]
    u = r.u[pr.surface_dofs(pr.pairs[0].slave)]
    exx = 0.3 / 20.0
    np.testing.assert_allclose(u[:, :2], exx * X[:, :2], rtol=0, atol=1e-12)


def sloped_problem3d(E):
    """The 3D sloped patch: the 2D bodies extruded along y (hexahedra, 3 x 2 x 3 below and
    4 x 3 x 4 above), every node held in x and y, the lower block fixed below, a
    downward traction 1e11 on the upper top."""

    def mapped(n, ny, lower):
        g = np.linspace(0, 1, n + 1)
        m = skfem.MeshHex.init_tensor(g, np.linspace(0, 1, ny + 1), g)
        s, y, t = m.p
        slope = 0.5 + s
        z = t * slope if lower else slope + t * (2.0 - slope)
        m = skfem.MeshHex(np.stack([s, y, z]), m.t)
        names = {"slope": lambda x: np.isclose(x[2], 0.5 + x[0])}
        names["bottom" if lower else "top"] = lambda x: np.isclose(x[2], 0.0 if lower else 2.0)
        return m.with_boundaries(names)

    lo = mc.Solid(mapped(3, 2, True), E=E, nu=0.29, name="lower")
    up = mc.Solid(mapped(4, 3, False), E=E, nu=0.29, name="upper")
    return mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "slope"), master=(lo, "slope"))],
        dirichlet=[
            mc.DirichletBC(lo, "bottom"),
            mc.DirichletBC(lo, np.arange(lo.n_nodes), (0, 1)),
            mc.DirichletBC(up, np.arange(up.n_nodes), (0, 1)),
        ],
        loads=[mc.TractionLoad(up, "top", (0.0, 0.0, -1e11))],
    )


@pytest.mark.parametrize("steps", [1, 10])
def test_sloped_patch_3d_gives_the_same_pressure_in_one_step_and_in_ten(steps):
    pr = sloped_problem3d(7.6e11)
    for k in range(1, steps + 1):
        r = pr.solve(k / steps)
    u = r.u[pr.node_dofs]
    X = pr.X
    lower = np.arange(pr.solids[0].n_nodes)
    up = X[lower, 2] > 0
    assert 0.09 < (-u[lower, 2][up] / X[lower, 2][up]).max() < 0.11  # 10 % vertical strain
    np.testing.assert_allclose(r.pressure[0], 1e11, rtol=1e-10)


def test_self_weight_on_a_foundation():
    """A Q1 block (nu = 0, height 1) under its weight rho g = 2.5 on a wider held
    foundation: the nominal pressure is rho g H at every slave node and the resultant the
    weight. With nu = 0 the block deforms along y only, which Q1 reproduces at the nodes.
    Its bottom stays at u = 0 on the held foundation: the interface back end, whose
    unknowns are the interface DOFs, must not wait for a relative correction there
    (it stalled at |du|/|u| 1e-6 with the residual at round-off)."""
    f = skfem.MeshQuad.init_tensor(np.linspace(-0.2, 1.2, 6), np.linspace(-1, 0, 4))
    f = f.with_boundaries({"top": lambda x: np.isclose(x[1], 0)})
    lower = mc.Solid(f, E=1000.0, nu=0.3, name="foundation")
    upper = mc.Solid(block2d(0.0, 1.0, 7, True), E=1000.0, nu=0.0, name="block")
    pr = mc.ContactProblem(
        [lower, upper],
        [mc.ContactPair(slave=(upper, "bottom"), master=(lower, "top"))],
        dirichlet=[
            mc.DirichletBC(lower, np.arange(lower.n_nodes)),
            mc.DirichletBC(upper, "left", (0,)),
        ],  # fmt: skip
        loads=[mc.BodyForce(upper, (0.0, -2.5))],
    )
    r = pr.solve()
    assert r.linear_solver == "interface" and r.newton_iterations <= 3
    np.testing.assert_allclose(r.pressure[0], 2.5, rtol=1e-10)
    np.testing.assert_allclose(r.contact[0].resultant, [0.0, 2.5], atol=1e-12)


def test_point_loads_add_to_the_contact_force():
    """Two point loads on the top corners of the README's upper block: the contact
    resultant is their sum plus the traction."""
    pr = readme_problem("top")
    upper = pr.solids[1]
    corners = np.flatnonzero(np.isclose(upper.mesh.p[1], 1.0) & (upper.mesh.p[0] % 1.0 == 0))
    pr.loads.append(mc.PointLoad(upper, corners, (0.0, -0.5)))
    r = pr.solve()
    # the slave is the lower block: the force on it points down
    np.testing.assert_allclose(r.contact[0].resultant, [0.0, -P - 1.0], rtol=1e-12, atol=1e-12)
    with pytest.raises(mc.ContactInputError, match=r"'force_vector' = \(1.0,\): must be 2"):
        mc.PointLoad(upper, corners, (1.0,))
    with pytest.raises(mc.ContactInputError, match=r"BodyForce .* 'density' = 'x'"):
        mc.BodyForce(upper, "x")


#: the defaults, named: geometrically linear contact along the master's normals
LINEAR_MASTER = mc.NewtonSettings(geometry="reference", normals="master")


@pytest.mark.parametrize("E_slave, E_master", [(1000.0, 10.0), (10.0, 1000.0)])
def test_linear_contact_along_master_normals_is_patch_exact(E_slave, E_master):
    """Geometrically linear contact with the master's normals projected onto the slave
    nodes: the inclined patch with moduli 100 apart and lateral strain is exact."""
    pr, exact = inclined_problem(E_slave, E_master, settings=LINEAR_MASTER)
    r = pr.solve()
    u = r.u[pr.node_dofs]
    assert np.abs(u - exact).max() <= 1e-10 * np.abs(exact).max()
    np.testing.assert_allclose(r.pressure[0], 1.0, rtol=1e-10)
    np.testing.assert_allclose(r.contact[0].normals @ np.array([-np.sin(ANGLE), np.cos(ANGLE)]),
                               -1.0, rtol=1e-13)  # the master's normal, flipped  # fmt: skip


def test_master_normals_on_a_flat_master_press_straight_down():
    """A curved slave (the Hertz cylinder, built-in level 1) on a flat master: every
    slave normal is the master's, so the contact force has no tangential resultant (the
    radial slave normals give it a few percent), and the corner-wrapping README slave
    still gives the top's solution."""
    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    from examples import hertz2d

    pr, _, _ = hertz2d.build_problem(cyl, block, "alm", settings=LINEAR_MASTER)
    r = pr.solve()
    c = r.contact[0]
    np.testing.assert_allclose(c.normals[c.weight > 0], [[0.0, -1.0]] * int((c.weight > 0).sum()),
                               atol=1e-14)  # fmt: skip
    assert abs(c.resultant[0]) <= 1e-12 * abs(c.resultant[1])
    top = readme_problem("top", settings=LINEAR_MASTER).solve()
    wrap = readme_problem("top_right", settings=LINEAR_MASTER).solve()
    np.testing.assert_allclose(wrap.u, top.u, rtol=0, atol=1e-10 * np.abs(top.u).max())
    assert mc.NewtonSettings().normal_source == "master"
    assert mc.NewtonSettings(geometry="current").normal_source == "slave"
    with pytest.raises(mc.ContactInputError, match="'normals' = 'master' takes the reference"):
        mc.NewtonSettings(geometry="current", normals="master", normal_variation=True)
    with pytest.raises(mc.ContactInputError, match="'normal_variation' = True needs geometry"):
        mc.NewtonSettings(normal_variation=True)
    with pytest.raises(mc.ContactInputError, match="'normals' = 'both': allowed None, 'slave'"):
        mc.NewtonSettings(normals="both")
