"""Frictional contact (Coulomb, Tresca) with the geometrically linear kinematics: patch
tests in stick and in slip on non-matching meshes (2D and 3D, all facet pairings), the
frictionless limit, the slip reaction of a pressed block, and the errors of unsupported
set-ups."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from mortar_contact.errors import ContactInputError

E, P = 1000.0, 7.0
G = E / 2  # nu = 0: uniform compression and simple shear need no lateral restraint


def block2d(y0, y1, nx, ny, quad):
    M = skfem.MeshQuad if quad else skfem.MeshTri
    m = M.init_tensor(np.linspace(0, 1, nx + 1), np.linspace(y0, y1, ny + 1))
    return m.with_boundaries({
        "bottom": lambda x: np.isclose(x[1], y0), "top": lambda x: np.isclose(x[1], y1),
        "x0": lambda x: np.isclose(x[0], 0.0), "x1": lambda x: np.isclose(x[0], 1.0),
    })  # fmt: skip


def block3d(z0, z1, n, kind):
    M = {"tet": skfem.MeshTet, "hex": skfem.MeshHex}[kind]
    g = np.linspace(0, 1, n + 1)
    m = M.init_tensor(g, g, np.linspace(z0, z1, n + 1))
    return m.with_boundaries({
        "bottom": lambda x: np.isclose(x[2], z0), "top": lambda x: np.isclose(x[2], z1),
        "x0": lambda x: np.isclose(x[0], 0.0), "x1": lambda x: np.isclose(x[0], 1.0),
    })  # fmt: skip


def patch(lower, upper, law, shear=None, delta=None, nu=0.0, smooth_master=False):
    """Two non-matching blocks, the lower clamped at its bottom, the pressure P on the
    upper top. ``shear``: a tangential traction on the upper top with the side tractions
    of the uniform shear stress (held by stick alone); ``delta``: the upper top moved by
    delta along x, with the side tractions of the shear stress mu P of full slip."""
    lo, up = (mc.Solid(m, E=E, nu=nu, name=n) for m, n in ((lower, "lower"), (upper, "upper")))
    dim = lo.dim
    tau = shear if shear is not None else law.mu * P

    def vec(x, z):
        return (x, z) if dim == 2 else (x, 0.0, z)

    loads = [mc.TractionLoad(up, "top", vec(shear or 0.0, -P))]
    for s in (lo, up):
        loads += [mc.TractionLoad(s, "x1", vec(0.0, tau)), mc.TractionLoad(s, "x0", vec(0.0, -tau))]
    bcs = [mc.DirichletBC(lo, "bottom")]
    if delta is not None:
        bcs.append(mc.DirichletBC(up, "top", (0,), delta))
        if dim == 3:
            bcs.append(mc.DirichletBC(up, "top", (1,), 0.0))
    pair = mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"), friction=law,
                          smooth_master=smooth_master)  # fmt: skip
    return mc.ContactProblem([lo, up], [pair], dirichlet=bcs, loads=loads)


def exact(pr, tau, delta=None):
    """u_x = tau / G (z + 1) below (and above in stick); in slip the upper block is moved
    by delta at its top; u_z = -P / E (z + 1)."""
    X = pr.X
    z = X[:, -1]
    u = np.zeros_like(X)
    u[:, 0] = tau / G * (z + 1)
    u[:, -1] = -P / E * (z + 1)
    if delta is not None:
        up = np.arange(pr.solids[0].n_nodes, X.shape[0])
        u[up, 0] = delta + tau / G * (z[up] - 1)
    return u


def traction_vectors(c):
    return np.einsum("na,nac->nc", c.tangential, c.tangents)


CASES_2D = [(q, nx) for q in (False, True) for nx in ((5, 7), (7, 3))]


@pytest.mark.parametrize("smooth", [False, True], ids=["faceted", "smoothed"])
@pytest.mark.parametrize("quad, nx", CASES_2D, ids=["P1-fine", "P1-coarse", "Q1-fine", "Q1-coarse"])
def test_patch_2d_stick_and_slip_are_exact(quad, nx, smooth):
    """Also on the smoothed master, whose gap is measured on its curve (exact on the
    straight master) and whose slip and forces are the facets'."""
    law = mc.Coulomb(0.5)
    lo, up = block2d(-1, 0, nx[0], 4, quad), block2d(0, 1, nx[1], 6, quad)
    # stick: shear 2 < mu P = 3.5, the upper block held sideways by friction alone
    pr = patch(lo, up, law, shear=2.0, smooth_master=smooth)
    r = pr.solve()
    c = r.contact[0]
    u = r.u[pr.node_dofs]
    ue = exact(pr, 2.0)
    assert np.abs(u - ue).max() <= 1e-10 * np.abs(ue).max()
    assert c.stick.all() and c.active.all()
    np.testing.assert_allclose(c.multiplier, P, rtol=1e-10)
    np.testing.assert_allclose(traction_vectors(c), [[2.0, 0.0]] * len(c.nodes), atol=1e-10)
    np.testing.assert_allclose(c.resultant, [-2.0, P], rtol=1e-10)  # on the slave
    # slip: the top moved by 0.05; the friction traction is mu P, against the slip
    pr = patch(lo, up, law, delta=0.05, smooth_master=smooth)
    r = pr.solve()
    c = r.contact[0]
    u = r.u[pr.node_dofs]
    ue = exact(pr, 3.5, delta=0.05)
    assert np.abs(u - ue).max() <= 1e-10 * np.abs(ue).max()
    assert c.active.all() and not c.stick.any()
    np.testing.assert_allclose(c.multiplier, P, rtol=1e-10)
    np.testing.assert_allclose(traction_vectors(c), [[3.5, 0.0]] * len(c.nodes), atol=1e-10)
    assert r.newton_iterations <= 6


KINDS_3D = [("tet", "tet"), ("hex", "hex"), ("tet", "hex"), ("hex", "tet")]


@pytest.mark.parametrize("kinds", KINDS_3D, ids=["tri-tri", "quad-quad", "quad-tri", "tri-quad"])
@pytest.mark.parametrize("smooth", [False, True], ids=["faceted", "smoothed"])
def test_patch_3d_stick_and_slip_are_exact(kinds, smooth):
    law = mc.Coulomb(0.5)
    lo, up = block3d(-1, 0, 3, kinds[0]), block3d(0, 1, 4, kinds[1])
    pr = patch(lo, up, law, shear=2.0, smooth_master=smooth)
    r = pr.solve()
    c = r.contact[0]
    ue = exact(pr, 2.0)
    assert np.abs(r.u[pr.node_dofs] - ue).max() <= 1e-10 * np.abs(ue).max()
    assert c.stick.all()
    np.testing.assert_allclose(c.multiplier, P, rtol=1e-10)
    np.testing.assert_allclose(traction_vectors(c), [[2.0, 0.0, 0.0]] * len(c.nodes), atol=1e-10)
    pr = patch(lo, up, law, delta=0.05, smooth_master=smooth)
    r = pr.solve()
    c = r.contact[0]
    ue = exact(pr, 3.5, delta=0.05)
    assert np.abs(r.u[pr.node_dofs] - ue).max() <= 1e-10 * np.abs(ue).max()
    assert not c.stick.any()
    np.testing.assert_allclose(c.multiplier, P, rtol=1e-10)
    np.testing.assert_allclose(traction_vectors(c), [[3.5, 0.0, 0.0]] * len(c.nodes), atol=1e-10)
    assert r.newton_iterations <= 10


@pytest.mark.parametrize("dim", [2, 3])
def test_tresca_slips_at_its_traction(dim):
    if dim == 2:
        lo, up = block2d(-1, 0, 5, 4, False), block2d(0, 1, 7, 6, False)
        along = [[1.5, 0.0]]
    else:
        lo, up = block3d(-1, 0, 3, "hex"), block3d(0, 1, 4, "tet")
        along = [[1.5, 0.0, 0.0]]
    ref = patch(lo, up, mc.Coulomb(1.5 / P), delta=0.05).solve()  # the same slip traction
    pr = patch(lo, up, mc.Coulomb(1.5 / P), delta=0.05)
    pr.pairs[0].friction = mc.Tresca(1.5)
    r = pr.solve()
    c = r.contact[0]
    np.testing.assert_allclose(traction_vectors(c), along * len(c.nodes), atol=1e-10)
    np.testing.assert_allclose(r.u, ref.u, rtol=0, atol=1e-12 * np.abs(ref.u).max())


def test_zero_friction_is_the_frictionless_solution():
    from examples import hertz2d

    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    ref, sc, sb = hertz2d.build_problem(cyl, block, "alm")
    r0 = ref.solve()
    pr, _, _ = hertz2d.build_problem(cyl, block, "alm")
    pr.pairs[0].friction = mc.Coulomb(0.0)
    r = pr.solve()
    scale = np.abs(r0.u).max()
    np.testing.assert_allclose(r.u, r0.u, rtol=0, atol=1e-12 * scale)
    lam = r0.multipliers[0]
    np.testing.assert_allclose(r.multipliers[0], lam, rtol=0, atol=1e-12 * lam.max())
    assert not np.any(r.contact[0].tangential)
    assert r0.contact[0].tangential is None  # the frictionless route has no tangential part


def pressed_block(dim: int, mu: float, nu: float = 0.3, pushed_first: bool = False):
    """The flat block of ``examples/friction_block.py`` (1 x 0.2, free sides) pressed by
    P onto a stiff held base and moved along x by 0.05 at its top (held in y in 3D)."""
    from examples.friction_block import build_problem

    return build_problem(dim, mu, slide=0.05, nu=nu, pushed_first=pushed_first)


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("mu", [0.1, 0.5, 1.0, 2.0])
def test_a_pressed_block_slides_at_mu_times_the_normal_force(dim, mu):
    """In gross slip every active node slips with |lam_t| = mu lam_n, and the tangential
    reaction is mu times the normal one (3D with nu = 0: with lateral strain the block's
    edges slip slightly sideways, and the x reaction is 3e-5 to 1e-4 below mu N)."""
    for nu in (0.3, 0.0) if dim == 3 else (0.3,):
        r = pressed_block(dim, mu, nu=nu).solve()
        c = r.contact[0]
        assert c.active.sum() >= 3 and not c.stick[c.active].any()  # gross slip
        size = np.linalg.norm(c.tangential, axis=1)
        np.testing.assert_allclose(size[c.active], mu * c.multiplier[c.active], rtol=1e-10)
        assert r.newton_iterations <= 10
    T, N = -c.resultant[0], c.resultant[-1]
    np.testing.assert_allclose(N, P, rtol=1e-10)
    np.testing.assert_allclose(T, mu * N, rtol=1e-8)


def test_push_then_slide_goes_from_stick_to_slip():
    """The load history of a Cattaneo test on the pressed block: pushed in [0, 1], its top
    then moved along x in [1, 2]: the first sliding step sticks, the last slips at mu P."""
    pr = pressed_block(2, 0.5, pushed_first=True)
    results = pr.solve_history([1.0, 1.002, 1.1, 2.0])
    shear = [-r.contact[0].resultant[0] for r in results]
    # pressed only: the block's lateral expansion against stick leaves a net shear of
    # 0.1 % of P on the (not mirror-symmetric) triangulated base
    assert abs(shear[0]) < 2e-3 * P
    first = results[1].contact[0]
    assert first.stick.sum() >= 3  # the middle sticks, the edges may slip
    assert 0.0 < shear[1] < shear[2] <= 3.5 + 1e-10
    np.testing.assert_allclose(shear[3], 3.5, rtol=1e-10)  # gross slip: mu P
    assert not results[3].contact[0].stick.any()


def test_unsupported_frictional_set_ups_are_named():
    lo, up = block2d(-1, 0, 2, 2, False), block2d(0, 1, 2, 2, False)
    with pytest.raises(ContactInputError, match="'friction' = 0.3: must be mc.Coulomb"):
        mc.ContactPair(slave=(mc.Solid(up, E=1.0, nu=0.0), "bottom"),
                       master=(mc.Solid(lo, E=1.0, nu=0.0), "top"), friction=0.3)  # fmt: skip
    with pytest.raises(ContactInputError, match="Coulomb field 'mu' = -0.1: must be"):
        mc.Coulomb(-0.1)
    pr = patch(lo, up, mc.Coulomb(0.5), delta=0.01)
    pr.formulation = mc.ALM(basis="standard")
    pr.settings = mc.NewtonSettings(geometry="current")
    with pytest.raises(ContactInputError, match="needs dual multipliers .nodal stick/slip"):
        pr.solve()
    pr.settings = mc.NewtonSettings()
    with pytest.raises(ContactInputError, match="field 'basis' = 'standard': allowed 'dual'"):
        pr.solve()


@pytest.mark.parametrize("dim", [2, 3])
def test_penalty_friction_regularises_stick_and_slips_exactly(dim):
    """Penalty: lam_n = eps max(0, -g) and a stick spring lam_t = lam_t(prev) + eps s;
    in the patch the tractions are those of equilibrium (stick 2, slip mu P = 3.5, normal
    P), the penetration and the elastic stick slip O(1 / eps)."""
    if dim == 2:
        lo, up = block2d(-1, 0, 5, 4, False), block2d(0, 1, 7, 6, True)
        t_stick, t_slip = [[2.0, 0.0]], [[3.5, 0.0]]
    else:
        lo, up = block3d(-1, 0, 3, "tet"), block3d(0, 1, 4, "hex")
        t_stick, t_slip = [[2.0, 0.0, 0.0]], [[3.5, 0.0, 0.0]]
    for k in (100.0, 1000.0):
        pr = patch(lo, up, mc.Coulomb(0.5), shear=2.0)
        pr.formulation = mc.Penalty(penalty_factor=k)
        c = pr.solve().contact[0]
        assert c.stick.all()
        np.testing.assert_allclose(c.multiplier, P, rtol=1e-10)
        np.testing.assert_allclose(traction_vectors(c), t_stick * len(c.nodes), atol=1e-9)
        pr = patch(lo, up, mc.Coulomb(0.5), delta=0.05)
        pr.formulation = mc.Penalty(penalty_factor=k)
        r = pr.solve()
        c = r.contact[0]
        assert not c.stick.any()
        np.testing.assert_allclose(c.multiplier, P, rtol=1e-10)
        np.testing.assert_allclose(traction_vectors(c), t_slip * len(c.nodes), atol=1e-9)
        # the upper block sits lower by the penetration P / eps (eps = k E / h, h the
        # facet size at the node); every other error is round-off
        gap = c.gap[c.active]
        assert np.all(gap < 0) and np.abs(gap).max() < 10 * P / (k * E)


def test_penalty_friction_keeps_its_stick_spring_between_steps():
    """Two steps of a growing shear below mu P: the penalty stick traction of the second
    step starts from the first's, so it reaches the applied shear, not only its
    increment."""
    lo, up = block2d(-1, 0, 5, 4, False), block2d(0, 1, 7, 6, True)
    pr = patch(lo, up, mc.Coulomb(0.5), shear=2.0)
    pr.formulation = mc.Penalty()
    r1, r2 = pr.solve_history([0.5, 1.0])
    np.testing.assert_allclose(traction_vectors(r1.contact[0])[:, 0], 1.0, rtol=1e-9)
    np.testing.assert_allclose(traction_vectors(r2.contact[0])[:, 0], 2.0, rtol=1e-9)


@pytest.mark.parametrize("nt", [1, 2])
def test_slip_condition_derivatives_match_finite_differences(nt):
    """The derivatives of F = lam_t - b sigma / |sigma| that the slip rows use, against
    central differences (2D: one tangent, dF/dsigma = 0; 3D: two)."""
    from mortar_contact.solvers.friction import slip_condition

    rng = np.random.default_rng(3)
    n = 6
    lam_t, sigma = rng.normal(size=(n, nt)), rng.normal(size=(n, nt)) * 3.0
    b = rng.uniform(0.5, 2.0, n)
    F, dF_db, dF_ds = slip_condition(lam_t, b, sigma)
    h = 1e-6

    def f(lt, bb, sg):
        return slip_condition(lt, bb, sg)[0]

    fd_b = (f(lam_t, b + h, sigma) - f(lam_t, b - h, sigma)) / (2 * h)
    np.testing.assert_allclose(dF_db, fd_b, rtol=1e-6, atol=1e-9)
    for k in range(nt):
        e = np.zeros(nt)
        e[k] = h
        fd = (f(lam_t, b, sigma + e) - f(lam_t, b, sigma - e)) / (2 * h)
        np.testing.assert_allclose(dF_ds[:, :, k], fd, rtol=1e-6, atol=1e-9)
    # dF/dlam_t is the identity
    fd = (f(lam_t + h, b, sigma) - f(lam_t - h, b, sigma)) / (2 * h)
    np.testing.assert_allclose(fd, 1.0, rtol=1e-9)
    # the Newton row at the iterate: dF/dsigma annihilates sigma (P sigma = 0)
    assert np.abs(np.einsum("nab,nb->na", dF_ds, sigma)).max() < 1e-12
    if nt == 1:
        assert not np.any(dF_ds)


def test_a_block_held_sideways_by_stick_alone_is_legitimate():
    """The stick patch's upper block has no Dirichlet condition along x: frictionless, the
    rigid-motion check refuses it (it would slide); with friction it is held."""
    lo, up = block2d(-1, 0, 5, 4, False), block2d(0, 1, 7, 6, False)
    pr = patch(lo, up, mc.Coulomb(0.5), shear=2.0)
    pr.pairs[0].friction = None
    with pytest.raises(ContactInputError, match="can move rigidly"):
        pr.solve()
    pr = patch(lo, up, mc.Coulomb(0.5), shear=2.0)
    assert pr.solve().contact[0].stick.all()


def test_friction_switched_on_after_the_push_starts_from_the_frictionless_state():
    """Coulomb(mu, history=Step(1)): the push is the frictionless solution (to 1e-12), the
    sliding steps count their slip from it, and gross slip is again mu P."""
    free = pressed_block(2, 0.5, pushed_first=True)
    free.pairs[0].friction = None
    r_free = free.solve(1.0)
    pr = pressed_block(2, 0.5, pushed_first=True)
    pr.pairs[0].friction = mc.Coulomb(0.5, history=mc.Step(1.0))
    results = pr.solve_history([1.0, 1.002, 2.0])
    scale = np.abs(r_free.u).max()
    np.testing.assert_allclose(results[0].u, r_free.u, rtol=0, atol=1e-12 * scale)
    assert not np.any(results[0].contact[0].tangential)
    # pressed without friction, the block expands freely: the first sliding step sticks
    # in the middle and carries a shear below mu P, the last slips at mu P
    first = results[1].contact[0]
    assert first.stick.sum() >= 3 and 0.0 < -first.resultant[0] < 3.5
    np.testing.assert_allclose(-results[2].contact[0].resultant[0], 3.5, rtol=1e-10)
    # the law's coefficient follows its history; a negative factor is refused by name
    assert mc.Coulomb(0.5, history=mc.Step(1.0)).coefficients(1.0) == (0.0, 0.0)
    assert mc.Tresca(2.0, history=mc.Ramp(0.0, 2.0)).coefficients(1.0) == (0.0, 1.0)
    with pytest.raises(ContactInputError, match="Coulomb field .history.: history\\(0.75\\)"):
        mc.Coulomb(0.5, history=lambda t: 1.0 - 2 * t).coefficients(0.75)
    with pytest.raises(ContactInputError, match="Step field 'at' = nan"):
        mc.Step(float("nan"))


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("method", ["alm", "penalty"])
def test_every_linear_back_end_gives_the_same_frictional_step(dim, method):
    """The dense interface system, the sparse saddle system (SuperLU) and GMRES with the
    zone/AMG preconditioner solve the same semi-smooth Newton steps: the same state to
    1e-9 relative, through stick and slip, in the same iterations (GMRES: one more, the
    exact solve of the sets that its loose solves found)."""
    from examples.friction_block import build_problem

    out = {}
    for solver in ("interface", "direct", "amg"):
        pr = build_problem(dim, 0.5, slide=0.05, method=method)
        pr.settings = mc.NewtonSettings(linear_solver=solver)
        rs = pr.solve_history([1.0, 1.01, 2.0])
        assert [r.linear_solver for r in rs] == [solver] * 3
        out[solver] = rs
    ref = out["interface"]
    for solver in ("direct", "amg"):
        for a, b in zip(ref, out[solver], strict=True):
            extra = b.newton_iterations - a.newton_iterations
            assert extra == (0 if solver == "direct" else 1) or (solver == "amg" and extra == 0)
            ca, cb = a.contact[0], b.contact[0]
            np.testing.assert_array_equal(ca.stick, cb.stick)
            np.testing.assert_allclose(b.u, a.u, rtol=0, atol=1e-9 * np.abs(a.u).max())
            scale = np.abs(ca.multiplier).max()
            np.testing.assert_allclose(cb.multiplier, ca.multiplier, rtol=0, atol=1e-9 * scale)
            np.testing.assert_allclose(cb.tangential, ca.tangential, rtol=0, atol=1e-9 * scale)
    assert ref[1].contact[0].stick.any() and not ref[2].contact[0].stick.any()


@pytest.mark.parametrize("method", ["alm", "penalty"])
@pytest.mark.parametrize("dim,mu", [(2, 2.0), (3, 1.0), (3, 2.0)])
def test_the_dragged_block_converges_every_step_at_high_friction(dim, mu, method):
    """The friction block pressed, then dragged by 0.05 in ten small steps, in which
    the stick/slip transition happens: the block tips at high mu, its leading nodes lift
    and touch, slip directions reverse. Every step converges (measured: at most 4
    iterations in 2D, 7 at mu = 1 and 9-10 at mu = 2 in 3D) and every slipping node has
    |lam_t| = mu lam_n. Without the re-touch rule (RETOUCH_SLIPS) these histories stop
    unconverged; penalty at mu = 2 in 3D also needs the reversal rule (REVERSAL_COS)."""
    from examples.friction_block import build_problem

    pr = build_problem(dim, mu, slide=0.05, method=method)
    results = pr.solve_history([1.0] + list(1 + np.arange(1, 11) / 10))
    assert max(r.newton_iterations for r in results) <= (4 if dim == 2 else 10)
    c = results[-1].contact[0]
    slipping = c.active & ~c.stick
    assert slipping.sum() >= 3
    size = np.linalg.norm(c.tangential, axis=1)
    np.testing.assert_allclose(size[slipping], mu * c.multiplier[slipping], rtol=1e-10)


@pytest.mark.parametrize("angle", [20.0, -35.0])
def test_inclined_nonmatching_patch_sticks_and_slips_exactly(angle):
    """The 2D patch (quad base, tri block, non-matching) rotated by ``angle`` degrees:
    the loads and the prescribed motion turn with it. Stick under the shear 2 < mu P and
    gross slip along the slope reproduce the rotated exact fields to 1e-10, with the
    multiplier P and the tangential traction 2 (stick) or mu P (slip) in the nodal frames
    of the slope."""
    from tests.test_kinematics import rotate

    a = np.radians(angle)
    lo0, up0 = block2d(-1, 0, 5, 4, True), block2d(0, 1, 7, 6, False)
    R = rotate(lo0, a)[1]
    meshes = []
    for m, (y0, y1) in ((lo0, (-1.0, 0.0)), (up0, (0.0, 1.0))):
        meshes.append(rotate(m, a)[0].with_boundaries({
            "bottom": lambda x, y0=y0: np.isclose((R.T @ x)[1], y0),
            "top": lambda x, y1=y1: np.isclose((R.T @ x)[1], y1),
            "x0": lambda x: np.isclose((R.T @ x)[0], 0.0),
            "x1": lambda x: np.isclose((R.T @ x)[0], 1.0),
        }))  # fmt: skip

    def build(shear=None, delta=None):
        lo = mc.Solid(meshes[0], E=E, nu=0.0, name="lower")
        up = mc.Solid(meshes[1], E=E, nu=0.0, name="upper")
        tau = shear if shear is not None else 0.5 * P
        loads = []
        for s in (lo, up):
            loads += [mc.TractionLoad(s, "x1", tuple(R @ [0.0, tau])),
                      mc.TractionLoad(s, "x0", tuple(R @ [0.0, -tau]))]  # fmt: skip
        bcs = [mc.DirichletBC(lo, "bottom")]
        if delta is None:
            loads.append(mc.TractionLoad(up, "top", tuple(R @ [shear, -P])))
        else:  # the top moved along the slope, pressed to the depth of the pressure P
            top = R @ [delta, -2 * P / E]
            bcs += [mc.DirichletBC(up, "top", (0,), float(top[0])),
                    mc.DirichletBC(up, "top", (1,), float(top[1]))]  # fmt: skip
        pair = mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"), friction=mc.Coulomb(0.5))
        return mc.ContactProblem([lo, up], [pair], dirichlet=bcs, loads=loads)

    for shear, delta, tau in ((2.0, None, 2.0), (None, 0.05, 0.5 * P)):
        pr = build(shear, delta)
        r = pr.solve()
        c = r.contact[0]
        # the exact fields of the flat patch in the slope's frame, turned
        X_local = (R.T @ pr.X.T).T
        z = X_local[:, 1]
        ue_local = np.zeros_like(X_local)
        ue_local[:, 0] = tau / G * (z + 1)
        ue_local[:, 1] = -P / E * (z + 1)
        if delta is not None:
            upper = np.arange(pr.solids[0].n_nodes, X_local.shape[0])
            ue_local[upper, 0] = delta + tau / G * (z[upper] - 1)
        ue = (R @ ue_local.T).T
        u = r.u[pr.node_dofs]
        assert np.abs(u - ue).max() <= 1e-10 * np.abs(ue).max()
        assert c.active.all() and (c.stick.all() if delta is None else not c.stick.any())
        np.testing.assert_allclose(c.multiplier, P, rtol=1e-10)
        # the friction traction on the slave along the slope's x direction (against the
        # pull): tau in both cases
        along = traction_vectors(c) @ (R @ [1.0, 0.0])
        np.testing.assert_allclose(along, tau, rtol=1e-10)


CURRENT = [mc.NewtonSettings(geometry="current"),
           mc.NewtonSettings(geometry="current", normal_variation=True)]  # fmt: skip


@pytest.mark.parametrize("settings", CURRENT, ids=["fixed-normals", "normal-variation"])
@pytest.mark.parametrize("case", ["2d", "tet-tet", "hex-tet"])
def test_current_geometry_stick_patch_is_exact(case, settings):
    """Friction on the current geometry (objective slip, normals and tangents of the
    deformed surfaces): the stick patch under the shear 2 < mu P is exact to 1e-10, in a
    few Newton iterations (quadratic: the linearisation is consistent)."""
    if case == "2d":
        lo, up = block2d(-1, 0, 5, 4, True), block2d(0, 1, 7, 6, False)
    else:
        lower = case.split("-")[0]
        lo, up = block3d(-1, 0, 3, lower), block3d(0, 1, 2, "tet")
    pr = patch(lo, up, mc.Coulomb(0.5), shear=2.0)
    pr.settings = settings
    r = pr.solve()
    c = r.contact[0]
    u = r.u[pr.node_dofs]
    ue = exact(pr, 2.0)
    assert np.abs(u - ue).max() <= 1e-10 * np.abs(ue).max()
    assert c.stick.all() and c.active.all() and r.newton_iterations <= 4
    np.testing.assert_allclose(c.multiplier, P, rtol=1e-10)
    np.testing.assert_allclose(traction_vectors(c)[:, 0], 2.0, rtol=1e-10)


@pytest.mark.parametrize("settings", CURRENT, ids=["fixed-normals", "normal-variation"])
def test_current_geometry_slides_exactly_on_a_wide_rigid_base(settings):
    """A block slid by 0.05 over a wider base held at all its nodes, on the current
    geometry: the slave stays covered, so the stress is uniform and gross slip exact:
    pressure P, friction traction mu P, the displacement of uniform compression and
    shear (to 1e-10)."""
    base = skfem.MeshQuad.init_tensor(np.linspace(-0.5, 1.5, 9), np.linspace(-1, 0, 5))
    base = base.with_boundaries({"top": lambda x: np.isclose(x[1], 0.0)})
    lo = mc.Solid(base, E=E, nu=0.0, name="base")
    up = mc.Solid(block2d(0, 1, 7, 6, False), E=E, nu=0.0, name="block")
    mu, delta = 0.5, 0.05
    tau = mu * P
    loads = [mc.TractionLoad(up, "x1", (0.0, tau)), mc.TractionLoad(up, "x0", (0.0, -tau))]
    bcs = [mc.DirichletBC(lo, np.arange(lo.n_nodes)), mc.DirichletBC(up, "top", (0,), delta),
           mc.DirichletBC(up, "top", (1,), -P / E)]  # fmt: skip
    pair = mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"), friction=mc.Coulomb(mu))
    pr = mc.ContactProblem([lo, up], [pair], dirichlet=bcs, loads=loads, settings=settings)
    r = pr.solve()
    c = r.contact[0]
    assert c.active.all() and not c.stick.any()
    np.testing.assert_allclose(c.multiplier, P, rtol=1e-10)
    np.testing.assert_allclose(traction_vectors(c)[:, 0], tau, rtol=1e-10)
    Xu = up.mesh.p.T
    uu = r.u[pr.node_dofs][lo.n_nodes :]
    ue = np.stack([delta + tau / G * (Xu[:, 1] - 1), -P / E * Xu[:, 1]], axis=1)
    assert np.abs(uu - ue).max() <= 1e-10 * np.abs(ue).max()


def test_zero_friction_on_the_current_geometry_is_the_frictionless_solution():
    """mu = 0 through the frictional route on the current geometry gives the frictionless
    current-geometry solution of the Hertz half model (measured: u to 4e-14, multipliers
    to 2e-13 relative)."""
    from examples import hertz2d

    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    current = mc.NewtonSettings(geometry="current")
    ref, _, _ = hertz2d.build_problem(cyl, block, "alm", settings=current)
    r0 = ref.solve()
    pr, _, _ = hertz2d.build_problem(cyl, block, "alm", settings=current)
    pr.pairs[0].friction = mc.Coulomb(0.0)
    r = pr.solve()
    np.testing.assert_allclose(r.u, r0.u, rtol=0, atol=1e-11 * np.abs(r0.u).max())
    lam = r0.multipliers[0]
    np.testing.assert_allclose(r.multipliers[0], lam, rtol=0, atol=1e-10 * lam.max())
    assert not np.any(r.contact[0].tangential)


@pytest.mark.parametrize("solver", ["direct", "amg"])
def test_current_geometry_back_ends_agree(solver):
    """The pressed 3D block (its base and block held only by contact and friction along
    the drag) on the current geometry with normal variation: SuperLU and GMRES with the
    zone/AMG preconditioner give the same history to 1e-9."""
    from examples.friction_block import build_problem

    def run(name):
        pr = build_problem(3, 0.5, slide=0.05)
        pr.settings = mc.NewtonSettings(geometry="current", normal_variation=True,
                                        linear_solver=name)  # fmt: skip
        return pr.solve_history([1.0, 1.02, 1.05])

    ref = run("direct")
    out = run(solver)
    for a, b in zip(ref, out, strict=True):
        assert b.linear_solver == solver
        np.testing.assert_allclose(b.u, a.u, rtol=0, atol=1e-9 * np.abs(a.u).max())
        scale = np.abs(a.multipliers[0]).max()
        np.testing.assert_allclose(b.contact[0].tangential, a.contact[0].tangential, rtol=0,
                                   atol=1e-9 * scale)  # fmt: skip


@pytest.mark.parametrize("settings", CURRENT, ids=["fixed-normals", "normal-variation"])
def test_current_geometry_penalty_friction_holds_the_stick_patch(settings):
    """Penalty friction on the current geometry: the stick patch converges in a few
    iterations; the resultants are those of equilibrium (P, and the shear 2, per unit
    length) to 1e-10, the nodal tractions within 1e-4 of them (the penetration, O(1/eps),
    moves the deformed surfaces)."""
    lo, up = block2d(-1, 0, 5, 4, True), block2d(0, 1, 7, 6, False)
    pr = patch(lo, up, mc.Coulomb(0.5), shear=2.0)
    pr.formulation = mc.Penalty()
    pr.settings = settings
    r = pr.solve()
    c = r.contact[0]
    assert c.stick.all() and c.active.all() and r.newton_iterations <= 6
    np.testing.assert_allclose(c.resultant, [-2.0, P], rtol=1e-10)
    np.testing.assert_allclose(c.multiplier, P, rtol=1e-4)
    np.testing.assert_allclose(traction_vectors(c)[:, 0], 2.0, rtol=1e-4)


def test_a_tilted_frame_on_a_symmetry_line_carries_no_friction():
    """The Hertz half model with the slave's own normals: the node on the symmetry line
    has its normal tilted by half a segment angle, so its tangent has a small free
    component whose force is parallel to the normal's. That tangent is held: it carries
    no multiplier, and the interface system and SuperLU converge to the same state to
    1e-9 (before, the interface system refused it and SuperLU gave it mu lam_n after 9
    iterations)."""
    from examples import hertz2d

    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    out = []
    for solver in ("interface", "direct"):
        pr, _, _ = hertz2d.build_problem(
            cyl, block, "alm", settings=mc.NewtonSettings(normals="slave", linear_solver=solver)
        )
        pr.pairs[0].friction = mc.Coulomb(0.2)
        r = pr.solve()
        c = r.contact[0]
        on_axis = np.flatnonzero(c.X[:, 0] == 0.0)
        assert on_axis.size == 1 and c.active[on_axis[0]]
        assert c.tangential[on_axis[0], 0] == 0.0
        assert r.newton_iterations <= 4
        out.append(r)
    a, b = out
    np.testing.assert_allclose(b.u, a.u, rtol=0, atol=1e-9 * np.abs(a.u).max())
    scale = a.multipliers[0].max()
    np.testing.assert_allclose(b.multipliers[0], a.multipliers[0], rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(b.contact[0].tangential, a.contact[0].tangential, rtol=0,
                               atol=1e-9 * scale)  # fmt: skip


@pytest.mark.parametrize("geometry", ["reference", "current"])
def test_one_step_and_ten_steps_and_a_corner_wrapping_slave(geometry):
    """What users set up first: the stick patch loaded in one step or in ten ends in the
    same state (to 1e-12), so does the slip patch dragged in one or in ten; and a
    frictional slave surface that wraps the corner of its block gives the solution of the
    top alone (its side carries neither pressure nor friction)."""
    from tests.test_kinematics import readme_problem

    settings = mc.NewtonSettings(geometry=geometry)
    lo, up = block2d(-1, 0, 5, 4, True), block2d(0, 1, 7, 6, False)
    for kw in (dict(shear=2.0), dict(delta=0.05)):
        ends = []
        for n in (1, 10):
            pr = patch(lo, up, mc.Coulomb(0.5), **kw)
            pr.settings = settings
            ends.append(pr.solve_history(list(np.arange(1, n + 1) / n))[-1].u)
        np.testing.assert_allclose(ends[1], ends[0], rtol=0, atol=1e-12 * np.abs(ends[0]).max())
    top, wrap = (readme_problem(s, settings=settings) for s in ("top", "top_right"))
    for pr in (top, wrap):
        pr.pairs[0].friction = mc.Coulomb(0.3)
    rt, rw = top.solve(), wrap.solve()
    np.testing.assert_allclose(rw.u, rt.u, rtol=0, atol=1e-10 * np.abs(rt.u).max())
    side = ~np.isclose(rw.contact[0].X[:, 1], 0.0)
    assert not rw.contact[0].active[side].any() and not np.any(rw.contact[0].tangential[side])


def test_a_round_off_tangent_column_is_held():
    """free_tangents: a tangent whose force on the free DOFs is round-off (a held slave
    node above a held master node; 1e-17 where the normal column is 0.16) carries no
    multiplier, while a genuine tangent of the same node is free."""
    import scipy.sparse as sp

    from mortar_contact.solvers.friction import free_tangents

    Fn = sp.csc_matrix(np.array([[0.16, 0.16], [0.0, 0.0], [0.0, 0.0]]))
    Ft = sp.csc_matrix(np.array([[0.0, 0.0], [1.4e-17, 0.0], [0.0, 0.05]]))
    np.testing.assert_array_equal(free_tangents(Fn, Ft, 1), [[False], [True]])


def test_neo_hookean_frictional_push_on_a_half_model():
    """A Neo-Hookean cylinder pressed onto its block with Coulomb friction in five steps,
    the half model's symmetry line through the first slave node (held along its tangent,
    as is the master node below it): every step converges, and with equal moduli the
    pressure is the frictionless one to within the locked-in traction's effect (Hertz's
    p0 within 0.5 %)."""
    from examples import extreme

    pr, sc, sb = extreme.hertz_problem(material=mc.NeoHookean, friction=mc.Coulomb(0.3),
                                       push_steps=5)  # fmt: skip
    results = pr.solve_history([0.2, 0.4, 0.6, 0.8, 1.0])
    c = results[-1].contact[0]
    assert np.all(np.isfinite(results[-1].u)) and c.active.sum() > 4
    rec = extreme.hertz_e_p0(pr, results[-1], sc, sb, extreme.E, extreme.E)
    assert rec["e_p0"] < 5e-3
