"""Finite-strain contact (hyperelastic bodies, contact on the deformed configuration):
frictional patch tests on deformed non-matching meshes, the small-load limit against
small strain, quadratic convergence, and the settings a hyperelastic problem takes."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc

E, NU = 100.0, 0.3


def pk1(F: np.ndarray) -> np.ndarray:
    """First Piola-Kirchhoff stress of the compressible Neo-Hookean law at F."""
    lam, mu = E * NU / ((1 + NU) * (1 - 2 * NU)), E / (2 * (1 + NU))
    C = F.T @ F
    Ci = np.linalg.inv(C)
    return F @ (lam * np.log(np.linalg.det(F)) * Ci + mu * (np.eye(len(F)) - Ci))


def _plane(d: int, v: float):
    return lambda x: np.isclose(x[d], v)


def box(kind: str, lo, hi, n):
    """A tensor mesh of [lo, hi] with the boundaries x0, x1, y0, y1 (, z0, z1)."""
    M = {"tri": skfem.MeshTri, "quad": skfem.MeshQuad, "tet": skfem.MeshTet,
         "hex": skfem.MeshHex}[kind]  # fmt: skip
    m = M.init_tensor(*[np.linspace(a, b, k + 1) for a, b, k in zip(lo, hi, n, strict=True)])
    names = {}
    for d, ax in enumerate("xyz"[: len(lo)]):
        names[f"{ax}0"] = _plane(d, lo[d])
        names[f"{ax}1"] = _plane(d, hi[d])
    return m.with_boundaries(names)


def prescribed(solid, nodes, F, shift=0.0):
    """Dirichlet conditions u = (F - I) X (+ shift along x) on the vertices ``nodes``."""
    X = solid.mesh.p[:, nodes]
    U = (F - np.eye(len(F))) @ X
    U[0] += shift
    return [mc.DirichletBC(solid, [node], (c,), float(U[c, k]))
            for k, node in enumerate(nodes) for c in range(len(F))]  # fmt: skip


def homogeneous_patch(dim, kinds, F, mu, delta, smooth_master=False):
    """A block on a wider base, both Neo-Hookean, non-matching. The base has the
    deformation diag(F) at every node; the block the deformation F, the top prescribed
    (moved by ``delta`` along x in addition: gross slip), the sides loaded by the nominal
    tractions P N of the uniform stress. Its interface stays flat, so the contact
    traction of the exact solution is the uniform Cauchy traction sigma e_n."""
    n_t = [5 if dim == 2 else 3] * (dim - 1)
    base = mc.Solid(box(kinds[0], [-0.5] * (dim - 1) + [-1.0], [1.5] * (dim - 1) + [0.0],
                        [8] * (dim - 1) + [2]),
                    material=mc.NeoHookean(E=E, nu=NU), name="base")  # fmt: skip
    block = mc.Solid(box(kinds[1], [0.0] * dim, [1.0] * dim, n_t + [3]),
                     material=mc.NeoHookean(E=E, nu=NU), name="block")  # fmt: skip
    ax_n = "xyz"[dim - 1]
    top = np.unique(block.mesh.facets[:, block.mesh.boundaries[f"{ax_n}1"]])
    bcs = prescribed(base, np.arange(base.n_nodes), np.diag(np.diag(F)))
    bcs += prescribed(block, top, F, delta)
    P = pk1(F)
    loads = []
    for d in range(dim - 1):
        ax = "xyz"[d]
        loads += [mc.TractionLoad(block, f"{ax}1", tuple(P[:, d])),
                  mc.TractionLoad(block, f"{ax}0", tuple(-P[:, d]))]  # fmt: skip
    pair = mc.ContactPair(slave=(block, f"{ax_n}0"), master=(base, f"{ax_n}1"),
                          friction=mc.Coulomb(mu), smooth_master=smooth_master)  # fmt: skip
    return mc.ContactProblem([base, block], [pair], dirichlet=bcs, loads=loads), block


KINDS = [(2, ("quad", "tri")), (2, ("tri", "quad")), (3, ("hex", "tet")), (3, ("tet", "hex"))]


@pytest.mark.parametrize("dim, kinds", KINDS, ids=["Q1-P1", "P1-Q1", "hex-tet", "tet-hex"])
@pytest.mark.parametrize("case", ["stick", "slip"])
def test_deformed_frictional_patch_is_exact(dim, kinds, case, smooth_master=False):
    """The block compressed by 10 %, stretched sideways and sheared (F upper triangular):
    in stick (mu twice the traction ratio) and in gross slip (the top moved by 0.05
    more, mu the traction ratio itself) the displacement is (F - I) X (+ 0.05) and the
    normal and tangential multipliers the uniform Cauchy tractions, to 1e-10."""
    F = np.eye(dim)
    F[-1, -1], F[0, 0], F[0, -1] = 0.9, 1.03, 0.08
    if dim == 3:
        F[1, 1] = 0.98
    P = pk1(F)
    sigma = P @ F.T / np.linalg.det(F)
    ratio = sigma[0, -1] / -sigma[-1, -1]
    mu, delta = (2.0 * ratio, 0.0) if case == "stick" else (ratio, 0.05)
    pr, block = homogeneous_patch(dim, kinds, F, mu, delta, smooth_master)
    r = pr.solve()
    c = r.contact[0]
    assert c.active.all()
    assert c.stick.all() if case == "stick" else not c.stick.any()
    u = r.u[pr.node_dofs][pr.solids[0].n_nodes :]
    ue = ((F - np.eye(dim)) @ block.mesh.p).T
    ue[:, 0] += delta
    assert np.abs(u - ue).max() <= 1e-10 * np.abs(ue).max()
    np.testing.assert_allclose(c.multiplier, -sigma[-1, -1], rtol=1e-10)
    traction = np.einsum("na,nac->nc", c.tangential, c.tangents)
    expected = np.zeros(dim)
    expected[0] = sigma[0, -1]
    np.testing.assert_allclose(traction, np.tile(expected, (len(c.nodes), 1)), rtol=0,
                               atol=1e-10 * abs(sigma[0, -1]))  # fmt: skip


def hertz(law, approach):
    """The Hertz half model of examples/hertz2d (level 1) pressed by ``approach``,
    contact on the current geometry with normal variation."""
    from examples import hertz2d

    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    solids, sc, sb = hertz2d.body_solids(cyl, block, ("cylinder", "block"), hertz2d.E,
                                         hertz2d.NU)  # fmt: skip
    if law is not None:
        for s in solids:
            s.material = law(E=hertz2d.E, nu=hertz2d.NU)
    bcs = [mc.DirichletBC(sb, "block_bottom"), mc.DirichletBC(sc, "cyl_sym", (0,)),
           mc.DirichletBC(sb, "block_sym", (0,)),
           mc.DirichletBC(sc, "cyl_top", (1,), -approach)]  # fmt: skip
    pair = mc.ContactPair(slave=(sc, "cyl_contact"), master=(sb, "block_contact"))
    settings = mc.NewtonSettings(geometry="current", normal_variation=True)
    pr = mc.ContactProblem(solids, [pair], bcs, settings=settings)
    r = pr.solve()
    f = pr.internal_force(r.u)
    bottom = sb.boundary_dofs("block_bottom", (1,)) + pr.dof_offset[pr.solids.index(sb)]
    return r, float(f[bottom].sum())


def test_small_loads_agree_with_small_strain_to_the_order_of_the_strain():
    """Hertz with Neo-Hookean and St. Venant-Kirchhoff bodies against linear elasticity
    (the same contact kinematics): the reaction differs by less than the strain a/R and
    the difference falls with the load (measured: 1.2e-4 at approach 0.03, 1.4e-3 at
    0.3)."""
    out = {}
    for approach in (0.03, 0.3):
        _, P_lin = hertz(None, approach)
        for law in (mc.NeoHookean, mc.StVenantKirchhoff):
            r, P = hertz(law, approach)
            a = np.sqrt(4 * P * 10.0 / (np.pi * hertz_estar()))
            out[(law, approach)] = abs(P - P_lin) / P_lin
            assert out[(law, approach)] < a / 10.0
    for law in (mc.NeoHookean, mc.StVenantKirchhoff):
        assert out[(law, 0.03)] < 0.3 * out[(law, 0.3)]


def hertz_estar():
    from examples import hertz2d

    return hertz2d.E_STAR


def test_finite_strain_newton_converges_quadratically():
    """Once the active set has settled the residual falls quadratically (the tangent of
    the bulk and of the contact on the deformed geometry is consistent)."""
    r, _ = hertz(mc.NeoHookean, 0.3)
    res = [h["res"] for h in r.history]
    changed = [h["n_changed"] for h in r.history]
    settled = [k for k in range(1, len(res)) if changed[k] == 0 and changed[k - 1] == 0]
    pairs = [(res[k - 1], res[k]) for k in settled if 1e-13 < res[k] and res[k - 1] < 1e-2]
    assert pairs, res
    for a, b in pairs:
        assert b <= 10.0 * a**2 + 1e-13, res


def test_hyperelastic_problems_take_the_deformed_configuration():
    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    s = mc.Solid(cyl, material=mc.NeoHookean(E=1.0, nu=0.3))
    b = mc.Solid(block, E=1.0, nu=0.3)
    pair = mc.ContactPair(slave=(s, "cyl_contact"), master=(b, "block_contact"))
    pr = mc.ContactProblem([s, b], [pair], [mc.DirichletBC(b, "block_bottom")])
    assert pr.settings.geometry == "current" and pr.settings.normal_variation
    with pytest.raises(mc.ContactInputError, match="'geometry' = 'reference'"):
        mc.ContactProblem([s, b], [pair], [mc.DirichletBC(b, "block_bottom")],
                          settings=mc.NewtonSettings())  # fmt: skip
    with pytest.raises(mc.ContactInputError, match="'linear_solver' = 'interface'"):
        bad = mc.NewtonSettings(geometry="current", linear_solver="interface")
        mc.ContactProblem(
            [s, b],
            [pair],
            [mc.DirichletBC(b, "block_bottom"), mc.DirichletBC(s, "cyl_top", (1,), -0.1)],
            settings=bad,
        ).solve()


def compressed_block(dim: int, c: float):
    m = (skfem.MeshTri if dim == 2 else skfem.MeshTet).init_tensor(*[np.linspace(0, 1, 5)] * dim)
    m = m.with_boundaries({"bottom": lambda x: np.isclose(x[-1], 0.0),
                           "top": lambda x: np.isclose(x[-1], 1.0)})  # fmt: skip
    s = mc.Solid(m, material=mc.NeoHookean(E=1.0, nu=0.3))
    bcs = [mc.DirichletBC(s, "bottom"), mc.DirichletBC(s, "top", (dim - 1,), -c)]
    return mc.ContactProblem([s], [], bcs), s


@pytest.mark.parametrize("dim", [2, 3])
def test_the_energy_line_search_holds_a_block_compressed_by_half_in_one_step(dim, monkeypatch):
    """Newton's full steps invert elements of a Neo-Hookean block compressed by 50 % in
    one step; the backtracking line search on the potential energy converges, to the
    solution reached in ten steps (hyperelasticity is path independent)."""
    from mortar_contact.solvers import finite_strain

    pr, s = compressed_block(dim, 0.5)
    r = pr.solve()
    assert min(h["step_length"] for h in r.history[:-1]) < 1.0
    ref, _ = compressed_block(dim, 0.5)
    for t in np.linspace(0.1, 1.0, 10):
        r10 = ref.solve(float(t))
    np.testing.assert_allclose(r.u, r10.u, rtol=0, atol=1e-9 * np.abs(r10.u).max())
    monkeypatch.setattr(finite_strain, "LINE_SEARCH", False)
    pr, _ = compressed_block(dim, 0.5)
    with pytest.raises(mc.ConvergenceError, match="inverted"):
        pr.solve()


def test_a_failed_step_is_split_and_the_state_kept_when_splitting_is_off():
    """The Neo-Hookean cylinder pressed by 3 (a third of its radius) in one step does not
    converge; NewtonSettings(max_splits=2) solves it in sub-steps, to the state of four
    explicit steps. Without splitting the error leaves the problem's state as it was."""
    from examples import hertz2d

    def problem(splits):
        cyl, block = mc.meshing.hertz2d_meshes(0.25)
        solids, sc, sb = hertz2d.body_solids(cyl, block, ("cylinder", "block"), hertz2d.E,
                                             hertz2d.NU)  # fmt: skip
        for s in solids:
            s.material = mc.NeoHookean(E=hertz2d.E, nu=hertz2d.NU)
        bcs = [
            mc.DirichletBC(sb, "block_bottom"),
            mc.DirichletBC(sc, "cyl_sym", (0,)),
            mc.DirichletBC(sb, "block_sym", (0,)),
            mc.DirichletBC(sc, "cyl_top", (1,), -3.0),
        ]
        pair = mc.ContactPair(slave=(sc, "cyl_contact"), master=(sb, "block_contact"))
        settings = mc.NewtonSettings(geometry="current", normal_variation=True,
                                     max_splits=splits)  # fmt: skip
        return mc.ContactProblem(solids, [pair], bcs, settings=settings)

    pr = problem(0)
    with pytest.raises(mc.ConvergenceError):
        pr.solve()
    assert not pr.u.any() and pr.load_factor == 0.0
    r = problem(2).solve()
    assert r.substeps >= 2
    ref = problem(0)
    for t in (0.25, 0.5, 0.75, 1.0):
        r4 = ref.solve(t)
    np.testing.assert_allclose(r.u, r4.u, rtol=0, atol=1e-8 * np.abs(r4.u).max())
    with pytest.raises(mc.ContactInputError, match="'max_splits' = -1"):
        mc.NewtonSettings(max_splits=-1)


@pytest.mark.parametrize("solver", ["direct", "amg"])
def test_frictionless_finite_strain_patch_with_each_back_end(solver):
    """The 3D block compressed by 10 % and stretched sideways on its base, frictionless:
    both finite-strain back ends (SuperLU of K_T - C, and GMRES with the AMG hierarchy of
    the first tangent) give (F - I) X and the uniform Cauchy pressure."""
    F = np.diag([1.03, 0.98, 0.9])
    pr, block = homogeneous_patch(3, ("hex", "tet"), F, 0.5, 0.0)
    pr.pairs[0].friction = None
    pr.settings = mc.NewtonSettings(geometry="current", normal_variation=True,
                                    linear_solver=solver)  # fmt: skip
    r = pr.solve()
    assert r.linear_solver == solver
    sigma = pk1(F) @ F.T / np.linalg.det(F)
    u = r.u[pr.node_dofs][pr.solids[0].n_nodes :]
    ue = ((F - np.eye(3)) @ block.mesh.p).T
    tol = 1e-10 if solver == "direct" else 1e-8
    assert np.abs(u - ue).max() <= tol * np.abs(ue).max()
    np.testing.assert_allclose(r.multipliers[0][r.active[0]], -sigma[2, 2], rtol=tol)
    assert r.active[0].all()


@pytest.mark.parametrize("kind", ["tri", "quad", "tet", "hex"])
@pytest.mark.parametrize("follower", [True, False], ids=["follower", "dead"])
def test_hydrostatic_pressure_gives_the_closed_form_stretch(kind, follower):
    """A Neo-Hookean unit square (cube) on symmetry rollers under the pressure p = 0.3 E on
    its other faces compresses uniformly, x = s X. A follower pressure is the Cauchy
    stress sigma = (lam ln J + mu (s^2 - 1)) / J = -p; a dead one the nominal stress
    P = s S = sigma J / s = -p (J = s^dim). Exact to 1e-10 (the linear field is in the
    element space)."""
    from scipy.optimize import brentq

    dim = 2 if kind in ("tri", "quad") else 3
    lam, mu = E * NU / ((1 + NU) * (1 - 2 * NU)), E / (2 * (1 + NU))
    p = 0.3 * E
    mesh = box(kind, [0.0] * dim, [1.0] * dim, [3] * dim)
    s = mc.Solid(mesh, material=mc.NeoHookean(E=E, nu=NU))
    axes = "xyz"[:dim]
    bcs = [mc.DirichletBC(s, f"{a}0", (d,)) for d, a in enumerate(axes)]
    loads = [mc.PressureLoad(s, f"{a}1", p, follower=follower) for a in axes]
    pr = mc.ContactProblem([s], [], bcs, loads=loads)
    r = pr.solve()

    def cauchy(st):
        J = st**dim
        return (lam * np.log(J) + mu * (st**2 - 1.0)) / J

    if follower:
        stretch = brentq(lambda st: cauchy(st) + p, 0.3, 1.0)
    else:
        stretch = brentq(lambda st: cauchy(st) * st ** (dim - 1) + p, 0.3, 1.0)
    u = r.u[s.dofs.nodal_dofs]
    np.testing.assert_allclose(u, (stretch - 1.0) * mesh.p, rtol=0, atol=1e-10)


def test_a_follower_load_needs_a_finite_strain_solid():
    m = box("tri", [0.0, 0.0], [1.0, 1.0], [2, 2])
    s = mc.Solid(m, E=1.0, nu=0.3)
    with pytest.raises(mc.ContactInputError, match="'follower' = True"):
        mc.ContactProblem([s], [], [mc.DirichletBC(s, "y0")],
                          loads=[mc.PressureLoad(s, "y1", 1.0, follower=True)])  # fmt: skip
    with pytest.raises(mc.ContactInputError, match="'pressure' = nan"):
        mc.PressureLoad(s, "y1", float("nan"))


@pytest.mark.parametrize("kind", ["tri", "quad", "tet", "hex"])
def test_follower_load_stiffness_matches_finite_differences(kind):
    """The residual force f_int(u) - f_follow(u) of a deformed Neo-Hookean block with a
    follower pressure on two faces, and its tangent (bulk minus load stiffness), against
    central differences (<= 1e-7 relative; the load stiffness alone is not symmetric)."""
    dim = 2 if kind in ("tri", "quad") else 3
    mesh = box(kind, [0.0] * dim, [1.0] * dim, [2] * dim)
    s = mc.Solid(mesh, material=mc.NeoHookean(E=E, nu=NU))
    loads = [mc.PressureLoad(s, "x1", 7.0, follower=True),
             mc.PressureLoad(s, f"{'xyz'[dim - 1]}1", -3.0, follower=True)]  # fmt: skip
    pr = mc.ContactProblem([s], [], [mc.DirichletBC(s, "x0")], loads=loads)
    system = pr.system
    system.time = 0.7
    rng = np.random.default_rng(3)
    u = 0.05 * rng.standard_normal(system.n_dofs)
    f, K = system.residual_force_and_tangent(u)
    v = rng.standard_normal(system.n_dofs)
    h = 1e-6
    fd = (system.residual_force_and_tangent(u + h * v)[0]
          - system.residual_force_and_tangent(u - h * v)[0]) / (2 * h)  # fmt: skip
    assert np.linalg.norm(K @ v - fd) <= 1e-7 * np.linalg.norm(K @ v)
    f_bulk, K_bulk = system.internal_force_and_tangent(u)
    assert abs((K - K_bulk) - (K - K_bulk).T).max() > 1e-6  # the load stiffness is there


def test_a_failed_finite_strain_step_says_how_to_split_it():
    """A nearly incompressible Neo-Hookean cylinder (nu = 0.49) pressed by 0.3 in one step:
    without step splitting Newton's method does not converge and the error names
    max_splits; with max_splits=3 the step converges in two halves."""
    from examples import extreme
    from mortar_contact.errors import ConvergenceError

    pr, _, _ = extreme.hertz_problem(material=mc.NeoHookean, nu=0.49)
    with pytest.raises(ConvergenceError, match="max_splits=3"):
        pr.solve()
    assert pr.load_factor == 0.0
    settings = mc.NewtonSettings(geometry="current", normal_variation=True, max_splits=3)
    r = extreme.hertz_problem(material=mc.NeoHookean, nu=0.49, settings=settings)[0].solve()
    assert r.converged and r.substeps >= 2
