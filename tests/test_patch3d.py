"""3D mortar patch test: non-matching blocks (tet4 / hex8, tri3 and quad4 facets) under
uniform pressure.

The exact solution is the uniform uniaxial stress sigma_zz = -p (u = (nu p x / E,
nu p y / E, -p (z + 1) / E)), which every discrete space contains; with dual multipliers
(ALM) it is reproduced to round-off. The multiplier is the applied traction p with the
default (geometrically linear) kinematics and the uniform Cauchy pressure
p / (1 + eps_xx)^2 on the deformed interface with ``geometry="current"``.
"""

import numpy as np
import pytest
import skfem

import mortar_contact as mc

E, NU, P = 1.0e3, 0.3, 7.0
EXX = NU * P / E
#: the multiplier of the patch test per kinematics: per reference and per deformed area
MULTIPLIER = {"reference": P, "current": P / (1 + EXX) ** 2}
GEOMETRIES = pytest.mark.parametrize("geometry", ["reference", "current"])


def block(z0, z1, n, kind):
    M = {"tet": skfem.MeshTet, "hex": skfem.MeshHex}[kind]
    g = np.linspace(0, 1, n + 1)
    m = M.init_tensor(g, g, np.linspace(z0, z1, n + 1))
    return m.with_boundaries({
        "bottom": lambda x: np.isclose(x[2], z0),
        "top": lambda x: np.isclose(x[2], z1),
        "x0": lambda x: np.isclose(x[0], 0.0),
        "y0": lambda x: np.isclose(x[1], 0.0),
    })  # fmt: skip


def patch_problem(lower, upper, n_lower, n_upper, method="alm", settings=None, slide=0.0,
                  smooth_master=False):  # fmt: skip
    """The two blocks, lower (master) fixed in z at its bottom, rollers at x = 0, y = 0,
    pressure P on the upper top; ``slide`` moves the upper block's x = 0 face along x."""
    lo = mc.Solid(block(-1, 0, n_lower, lower), E=E, nu=NU, name="lower")
    up = mc.Solid(block(0, 1, n_upper, upper), E=E, nu=NU, name="upper")
    bcs = [mc.DirichletBC(lo, "bottom", (2,))]
    for s in (lo, up):
        x0 = slide if s is up else 0.0
        bcs += [mc.DirichletBC(s, "x0", (0,), x0), mc.DirichletBC(s, "y0", (1,))]
    pr = mc.ContactProblem(
        [lo, up],
        [mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"), smooth_master=smooth_master)],
        dirichlet=bcs,
        loads=[mc.TractionLoad(up, "top", (0.0, 0.0, -P))],
        method=method,
        settings=settings,
    )
    return pr


def solve(lower, upper, n_lower, n_upper, method="alm", geometry="reference",
          smooth_master=False):  # fmt: skip
    settings = mc.NewtonSettings(geometry=geometry)
    pr = patch_problem(lower, upper, n_lower, n_upper, method, settings,
                       smooth_master=smooth_master)  # fmt: skip
    r = pr.solve()
    X = pr.X
    u = r.u[pr.node_dofs]
    ue = np.stack([EXX * X[:, 0], EXX * X[:, 1], -P / E * (X[:, 2] + 1)], axis=1)
    return r, np.abs(u - ue).max() / np.abs(ue).max()


CASES = [
    ("tet", "tet", 3, 4),  # tri3 slave on tri3 master, finer slave
    ("tet", "tet", 4, 3),  # coarser slave
    ("hex", "hex", 3, 4),  # quad4 on quad4
    ("hex", "hex", 4, 3),
    ("tet", "hex", 3, 4),  # hex8 on tet4: quad4 slave on tri3 master
    ("hex", "tet", 4, 3),  # tri3 slave on quad4 master
]


@GEOMETRIES
@pytest.mark.parametrize("lower, upper, n_lower, n_upper", CASES)
def test_patch_alm_exact(lower, upper, n_lower, n_upper, geometry):
    r, err = solve(lower, upper, n_lower, n_upper, geometry=geometry)
    assert err < 1e-10
    lam = r.multipliers[0][r.active[0]]
    assert r.active[0].all()
    np.testing.assert_allclose(lam, MULTIPLIER[geometry], rtol=1e-10)
    # the nodal contact forces D_jj lam_j carry the load P * (unit reference area)
    np.testing.assert_allclose(np.sum(r.weights[0] * r.multipliers[0]), P, rtol=1e-10)
    # the nominal pressure (per reference area) is the applied traction at every node
    np.testing.assert_allclose(r.pressure[0], P, rtol=1e-10)


@GEOMETRIES
@pytest.mark.parametrize("lower, upper, n_lower, n_upper", CASES[::2])
def test_patch_penalty_within_its_error(lower, upper, n_lower, n_upper, geometry):
    r, err = solve(lower, upper, n_lower, n_upper, method="penalty", geometry=geometry)
    lam = r.multipliers[0][r.active[0]]
    np.testing.assert_allclose(lam, MULTIPLIER[geometry], rtol=1e-8)
    # the only error is the penetration lam / eps, eps = 100 E / h (h: mean facet edge
    # length at the node), against the displacement scale 2 p / E
    h = 1.0 / n_upper
    expect = lam[0] / (100 * E / h) / (2 * P / E)
    if upper == "hex":
        assert err == pytest.approx(expect, rel=1e-6)
    else:  # tet facets: mean edge length between h and sqrt(2) h
        assert expect <= err <= np.sqrt(2) * expect


@pytest.mark.parametrize("lower, upper", [("hex", "hex"), ("tet", "tet")])
def test_pairs_missed_by_the_search_are_added(lower, upper, monkeypatch, caplog):
    """The upper block slides by -0.1 while pressed: with no reach along the surface, the
    search at the start of the step misses master facets that the slid slave facets
    overlap; the step is repeated with them and gives the answer of the default search."""
    from mortar_contact.solvers import newton

    current = mc.NewtonSettings(geometry="current")  # the reference geometry pairs at X
    reference = patch_problem(lower, upper, 3, 4, settings=current, slide=-0.1).solve()
    search = newton.search_radii
    monkeypatch.setattr(newton, "search_radii", lambda p, u0, ut: [
        (r, np.zeros_like(m)) for r, m in search(p, u0, ut)])  # fmt: skip
    with caplog.at_level("WARNING", logger="mortar_contact.solvers.newton"):
        repeated = patch_problem(lower, upper, 3, 4, settings=current, slide=-0.1).solve()
    assert "not candidates; step repeated" in caplog.text
    scale = np.abs(reference.u).max()
    np.testing.assert_allclose(repeated.u, reference.u, rtol=0, atol=1e-10 * scale)


@GEOMETRIES
@pytest.mark.parametrize("linear_solver", ["direct", "interface"])
@pytest.mark.parametrize("lower, upper, n_lower, n_upper", CASES)
def test_patch_standard_multipliers_exact(lower, upper, n_lower, n_upper, linear_solver,
                                          geometry):  # fmt: skip
    """Standard (non-dual) multipliers pass the same patch test (measured 1e-15 to 7e-15)."""
    settings = mc.NewtonSettings(linear_solver=linear_solver, geometry=geometry)
    pr = patch_problem(lower, upper, n_lower, n_upper, mc.ALM(basis="standard"), settings)
    r = pr.solve()
    X = pr.X
    u = r.u[pr.node_dofs]
    ue = np.stack([EXX * X[:, 0], EXX * X[:, 1], -P / E * (X[:, 2] + 1)], axis=1)
    assert np.abs(u - ue).max() / np.abs(ue).max() < 1e-10
    np.testing.assert_allclose(r.multipliers[0], MULTIPLIER[geometry], rtol=1e-10)
