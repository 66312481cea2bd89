"""Tied interfaces as a pair type of ``ContactProblem`` (``mc.TiedPair``).

The tie eliminates the slave DOFs through the dual-mortar relation, so a uniform stress
state passes a non-matching tied interface exactly, beside a contact interface in the same
problem; a tie-only problem is one linear solve of the condensed system, with no contact
machinery.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from mortar_contact.errors import ContactInputError
from tests.test_patch import block

E, NU, P = 1.0e3, 0.3, 7.0


def stack(quad, n, method="alm"):
    """Three blocks: the middle one tied onto the lower, the upper in contact with the
    middle; pressure on the top, rollers on x = 0 (crosspoints of the tie)."""
    lo = mc.Solid(block(-2, -1, n[0], 4, quad), E=E, nu=NU, name="lower")
    mid = mc.Solid(block(-1, 0, n[1], 4, quad), E=E, nu=NU, name="middle")
    up = mc.Solid(block(0, 1, n[2], 6, quad), E=E, nu=NU, name="upper")
    pairs = [mc.TiedPair(slave=(mid, "bottom"), master=(lo, "top")),
             mc.ContactPair(slave=(up, "bottom"), master=(mid, "top"))]  # fmt: skip
    bcs = [mc.DirichletBC(lo, "bottom", (1,))] + [
        mc.DirichletBC(s, "left", (0,)) for s in (lo, mid, up)
    ]
    load = mc.TractionLoad(up, "top", (0.0, -P))
    return mc.ContactProblem([lo, mid, up], pairs, dirichlet=bcs, loads=[load], method=method)


def plane_strain_exact(X, y0):
    return np.stack(
        [NU * P * (1 + NU) / E * X[:, 0], -P * (1 - NU**2) / E * (X[:, 1] - y0)], axis=1
    )


@pytest.mark.parametrize("method", ["alm", "mpc"])
@pytest.mark.parametrize("quad", [False, True], ids=["P1", "Q1"])
@pytest.mark.parametrize("n", [(3, 9, 5), (9, 3, 7)], ids=["1:3", "3:1"])
def test_tie_beside_contact_patch_is_exact(method, quad, n):
    pr = stack(quad, n, method)
    r = pr.solve()
    u = r.u[pr.node_dofs]
    ue = plane_strain_exact(pr.X, -2.0)
    assert np.abs(u - ue).max() < 1e-10 * np.abs(ue).max()
    np.testing.assert_allclose(r.multipliers[0], P, rtol=1e-10)
    # the tied slave DOFs hold their masters' values (u_s = P u after the step)
    assert len(r.multipliers) == 1  # the tie carries no multipliers


def part(z0, z1, n, kind):
    M = {"tet": skfem.MeshTet, "hex": skfem.MeshHex}[kind]
    g = np.linspace(0, 1, n + 1)
    return M.init_tensor(g, g, np.linspace(z0, z1, n + 1)).with_boundaries({
        "bottom": lambda x: np.isclose(x[2], z0), "top": lambda x: np.isclose(x[2], z1),
        "x0": lambda x: np.isclose(x[0], 0.0), "y0": lambda x: np.isclose(x[1], 0.0),
    })  # fmt: skip


def column(kind, n_lower, n_upper):
    lo = mc.Solid(part(-1, 0, n_lower, kind), E=E, nu=NU, name="lower")
    up = mc.Solid(part(0, 1, n_upper, kind), E=E, nu=NU, name="upper")
    bcs = [mc.DirichletBC(lo, "bottom", (2,))]
    for s in (lo, up):
        bcs += [mc.DirichletBC(s, "x0", (0,)), mc.DirichletBC(s, "y0", (1,))]
    tie = mc.TiedPair(slave=(up, "bottom"), master=(lo, "top"))
    load = mc.TractionLoad(up, "top", (0.0, 0.0, -P))
    return mc.ContactProblem([lo, up], [tie], dirichlet=bcs, loads=[load])


@pytest.mark.parametrize("kind", ["tet", "hex"])
@pytest.mark.parametrize("n", [(2, 5), (5, 2)], ids=["fine-slave", "coarse-slave"])
def test_tie_only_3d_uniform_stress_is_exact(kind, n):
    pr = column(kind, *n)
    r = pr.solve()
    X = pr.X
    ue = np.stack([NU * P / E * X[:, 0], NU * P / E * X[:, 1], -P / E * (X[:, 2] + 1)], axis=1)
    assert np.abs(r.u[pr.node_dofs] - ue).max() < 1e-10 * np.abs(ue).max()
    assert r.multipliers == [] and r.newton_iterations == 1


def test_tied_pair_is_the_tie_of_mc_tying():
    """The problem's elimination is that of mortar_tie on the same bases: the same
    displacements."""
    pr = column("tet", 2, 3)
    r = pr.solve()
    lo, up = pr.solids
    off = int(pr.dof_offset[1])
    dirichlet = np.setdiff1d(pr.fixed, pr._tied)
    fixed = dirichlet[(dirichlet >= off) & (dirichlet < off + up.n_dofs)] - off
    tie = mc.tying.mortar_tie(up.basis, "bottom", lo.basis, "top", fixed=fixed)
    np.testing.assert_array_equal(np.sort(pr._tied), np.sort(off + tie.slave_dofs))
    u_up, u_lo = r.u[off:], r.u[:off]  # mortar_tie's vector: the slave basis first
    np.testing.assert_allclose(u_up[tie.slave_dofs], tie.P @ np.concatenate([u_up, u_lo]),
                               atol=1e-14)  # fmt: skip


def test_tie_only_problem_builds_no_contact_machinery():
    root = Path(__file__).resolve().parent.parent
    script = (
        "import json, sys\n"
        "from numba.core.registry import CPUDispatcher\n"
        "from tests.test_tied_pair import column\n"
        "r = column('hex', 2, 3).solve()\n"
        "compiled = sorted(f'{m}.{k}' for m, mod in list(sys.modules.items())\n"
        "    if m.startswith(('mortar_contact.conditions', 'mortar_contact.solvers'))\n"
        "    for k, v in vars(mod).items() if isinstance(v, CPUDispatcher) and v.signatures)\n"
        "print(json.dumps(dict(compiled=compiled, lam=len(r.multipliers),\n"
        "                      solver=r.linear_solver)))\n"
    )
    env = dict(os.environ, PYTHONPATH=str(root))
    out = subprocess.run([sys.executable, "-c", script], env=env, cwd=root, check=True,
                         capture_output=True, text=True).stdout  # fmt: skip
    rec = json.loads(out.strip().splitlines()[-1])
    # no multipliers, one linear solve of the condensed system, and no contact kernel
    # compiled (the tie's D and M are integrated once, without them)
    assert rec["lam"] == 0 and rec["solver"] == "direct"
    assert rec["compiled"] == []


def test_tied_pair_refusals():
    lo = mc.Solid(block(-1, 0, 3, 2, False), E=E, nu=NU, name="lower")
    up = mc.Solid(block(0, 1, 4, 2, False), E=E, nu=NU, name="upper")
    with pytest.raises(ContactInputError, match="TiedPair field 'slave'"):
        mc.TiedPair(slave=up, master=(lo, "top"))
    tie = mc.TiedPair(slave=(up, "bottom"), master=(lo, "top"))
    contact = mc.ContactPair(slave=(up, "bottom"), master=(lo, "top"))
    with pytest.raises(ContactInputError, match="a tied slave node may not lie on a contact"):
        mc.ContactProblem([lo, up], [tie, contact], dirichlet=[mc.DirichletBC(lo, "bottom")])
    # the same interface tied both ways: each side's slaves are the other's masters
    chain = [tie, mc.TiedPair(slave=(lo, "top"), master=(up, "bottom"))]
    with pytest.raises(ContactInputError, match="slave of one tie and the master of another"):
        mc.ContactProblem([lo, up], chain, dirichlet=[mc.DirichletBC(lo, "bottom")])
    twice = [tie, mc.TiedPair(slave=(up, "bottom"), master=(lo, "top"))]
    with pytest.raises(ContactInputError, match="a slave DOF is tied by two pairs"):
        mc.ContactProblem([lo, up], twice, dirichlet=[mc.DirichletBC(lo, "bottom")])
    soft = mc.Solid(block(0, 1, 4, 2, False), material=mc.NeoHookean(E=E, nu=NU), name="soft")
    with pytest.raises(ContactInputError, match="is hyperelastic; tied pairs take small-strain"):
        mc.ContactProblem([lo, soft], [mc.TiedPair(slave=(soft, "bottom"), master=(lo, "top"))],
                          dirichlet=[mc.DirichletBC(lo, "bottom")])  # fmt: skip
