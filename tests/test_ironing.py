"""The ironing examples on short load paths: every step converges in a few Newton
iterations, the reactions balance, friction slides at the Coulomb ratio, and the problem
is mirror equivariant (a mirrored mesh gives the mirrored forces)."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc


def mirrored(mesh):
    """The mesh mirrored about x = 2 (the die's axis), boundaries kept."""
    p = mesh.p.copy()
    p[0] = 4.0 - p[0]
    out = type(mesh)(p, mesh.t)
    return out.with_boundaries({k: v for k, v in mesh.boundaries.items()})


@pytest.mark.parametrize("smooth", [False, True], ids=["faceted", "smoothed"])
def test_ironing2d_slides_at_the_coulomb_ratio(smooth):
    """Built-in level 1, mu = 0.3, to t = 1.6 (the die pressed 0.5, then slid 0.43):
    all 32 steps converge in at most 10 iterations, the die-top and slab-bottom reactions
    balance to 1e-9, and once in gross slip Fx / |Fy| is within 2 % of mu; on the faceted
    slab top and on the smoothed one."""
    from examples import ironing2d

    rec = ironing2d.run(None, 1, 0.3, 1.6, verbose=False, smooth_master=smooth)
    assert rec["smooth_master"] is smooth
    assert rec["converged"] and rec["n_steps"] == 32
    assert max(rec["newton_iterations"]) <= 10
    assert rec["equilibrium_max"] < 1e-9
    Fx, Fy = np.array(rec["Fx"]), np.array(rec["Fy"])
    assert Fy[-1] < 0 and Fx[-1] > 0
    assert Fx[-1] / -Fy[-1] == pytest.approx(0.3, rel=0.02)


@pytest.mark.parametrize("smooth", [False, True], ids=["faceted", "smoothed"])
def test_ironing2d_indentation_is_mirror_equivariant(smooth):
    """The frictionless indentation (five steps to t = 0.25) on the mirrored meshes gives
    Fx of the opposite sign and the same Fy, to 1e-9: the method prefers no direction,
    nor does the smoothed master."""
    from examples import ironing2d

    die, slab = mc.meshing.ironing2d_meshes(1)
    out = []
    for d, s in ((die, slab), (mirrored(die), mirrored(slab))):
        pr, sd, _ = ironing2d.build_problem(d, s, 0.0, smooth_master=smooth)
        for t in ironing2d.step_times(0.25):
            r = pr.solve(float(t))
        f = pr.internal_force(r.u)
        out.append((f[sd.boundary_dofs("die_top", (0,))].sum(),
                    f[sd.boundary_dofs("die_top", (1,))].sum()))  # fmt: skip
    (fx, fy), (gx, gy) = out
    assert abs(fx + gx) <= 1e-9 * abs(fy)
    assert fy == pytest.approx(gy, rel=1e-9)


def test_ironing_meshes_have_the_spec_geometry():
    """The built-in meshes: the die's volume is the half disc plus the block (2D) or the
    half ball plus the cylinder (3D, half model) to the polygonal error, the boundaries of
    the SPEC are named and the arc nodes lie on the circle (sphere)."""
    die, slab = mc.meshing.ironing2d_meshes(1)
    area = skfem.CellBasis(die, skfem.ElementTriP1()).dx.sum()
    assert area == pytest.approx(np.pi / 2 + 2.0, rel=2e-3)
    arc = np.unique(die.facets[:, die.boundaries["die_contact"]])
    np.testing.assert_allclose(np.hypot(die.p[0, arc] - 2, die.p[1, arc] - 5), 1.0, atol=1e-12)
    assert len(slab.boundaries["slab_contact"]) == 120
    _, long = mc.meshing.ironing2d_meshes(1, length=24.0)  # the study of the slab's end
    assert len(long.boundaries["slab_contact"]) == 240
    right = np.unique(long.facets[:, long.boundaries["slab_right"]])
    np.testing.assert_allclose(long.p[0, right], 24.0)
    with pytest.raises(ValueError, match="length"):
        mc.meshing.ironing2d_meshes(1, length=2.0)
    die3, slab3 = mc.meshing3d.ironing3d_meshes(1)
    vol = skfem.CellBasis(die3, skfem.ElementTetP1()).dx.sum()
    assert vol == pytest.approx((2 * np.pi / 3 + np.pi) / 2, rel=2e-2)
    nodes = np.unique(die3.facets[:, die3.boundaries["die_contact"]])
    r = np.linalg.norm(die3.p[:, nodes] - np.array([[2.0], [2.0], [5.0]]), axis=0)
    np.testing.assert_allclose(r, 1.0, atol=1e-12)
    assert {"die_top", "die_sym", "die_side"} <= set(die3.boundaries)
    assert {"slab_contact", "slab_bottom", "slab_sym"} <= set(slab3.boundaries)


def test_ironing3d_first_steps():
    """The 3D half model on its default mesh, the first two indentation steps: they
    converge, the reactions balance to 1e-9, and the die is pushed down (Fz < 0) with Fx
    small against it (friction only resists the slab's lateral bulge)."""
    from examples import ironing3d

    rec = ironing3d.run(1, "tet", 0.3, 0.1, verbose=False)
    assert rec["converged"] and rec["n_steps"] == 2
    assert rec["equilibrium_max"] < 1e-9
    assert rec["Fz"][-1] < rec["Fz"][0] < 0
    assert abs(rec["Fx"][-1]) < 0.1 * abs(rec["Fz"][-1])


def test_ironing2d_writes_its_json_and_plot(tmp_path):
    """The command line: two steps on the built-in level 1 write the JSON record with the
    keys the issue names, and the force plot."""
    import json

    from examples import ironing2d

    out, png = tmp_path / "out.json", tmp_path / "forces.png"
    ironing2d.main(["--t-end", "0.1", "--quiet", "--json", str(out), "--plot", str(png)])
    (rec,) = json.loads(out.read_text())
    for key in ("t", "Fx", "Fy", "newton_iterations", "converged", "n_dofs", "time_total_s"):
        assert key in rec
    assert rec["t"] == [0.05, 0.1] and rec["converged"]
    assert png.stat().st_size > 1000
