"""The README usage example and the hertz2d example (smallest level) run, with checked results."""

import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import mortar_contact as mc

ROOT = Path(__file__).resolve().parent.parent


def test_readme_usage_example():
    text = (ROOT / "README.md").read_text()
    code = re.search(r"## Usage\n\n```python\n(.*?)```", text, re.S).group(1)
    ns: dict = {}
    exec(compile(code, "README.md", "exec"), ns)
    # the nominal pressure of the patch test is the applied traction, and so are the
    # multipliers of the geometrically linear default
    np.testing.assert_allclose(ns["pressure"], 7.0, rtol=1e-10)
    np.testing.assert_allclose(ns["result"].multipliers[0], 7.0, rtol=1e-10)


def test_hertz2d_smallest_builtin_level():
    from examples import hertz2d

    (rec,) = hertz2d.main(["--levels", "1"])
    keys = (
        "mesh method n_nodes n_dofs n_slave_nodes newton_iterations converged time_first_s "
        "time_solve_s P_bottom P_top a p0 pmax e_p0 e_L2 a_h e_a e_p0_force e_L2_force"
    )
    assert set(keys.split()) <= set(rec)  # the JSON record of the benchmark specification
    assert rec["converged"]
    # the two reactions balance (equilibrium of the whole model)
    assert rec["dP_rel"] < 1e-8
    # Hertz: P for d = 0.3 lies near 14.7 kN/mm (a ~ 0.13 R)
    assert 0.12 * 10 < rec["a"] < 0.14 * 10
    # coarse level (h_c = a/5): errors of a few percent, contact edge within one element
    assert rec["e_L2_force"] < 0.03
    assert rec["e_p0_force"] < 0.03
    assert abs(rec["a_h"] - rec["a"]) < 0.25 + 1e-12
    # sum of tributary-weighted multipliers is P/2 to within the discretisation error
    assert rec["sum_wp"] == pytest.approx(rec["P_bottom"] / 2, rel=0.03)


def test_cylinders2d_smallest_level():
    from examples import cylinders2d

    (rec,) = cylinders2d.main(["--levels", "1"])
    assert rec["converged"] and rec["newton_iterations"] <= 6
    assert rec["dP_rel"] < 1e-8
    # two curved surfaces: Hertz with R* = (1/10 + 1/20)^-1, coarse level (a ~ 3.4 h_c)
    assert rec["e_p0"] < 0.03 and rec["e_L2"] < 0.03
    assert abs(rec["a_h"] - rec["a"]) < rec["h_c"]


def test_dual_projection_reproduces_linear_functions():
    from examples.hertz2d_floor import nodal_projection

    x = np.sort(np.random.default_rng(0).uniform(0.0, 2.0, 9))
    p = lambda s: 3.0 - 1.2 * s  # noqa: E731
    np.testing.assert_allclose(nodal_projection(x, p, 10.0, dual=True), p(x), rtol=1e-12)
    # the hat average is exact at interior nodes only for uniform spacing
    xu = np.linspace(0.0, 2.0, 9)
    hat = nodal_projection(xu, p, 10.0, dual=False)
    np.testing.assert_allclose(hat[1:-1], p(xu[1:-1]), rtol=1e-12)


def test_nodal_projection_integrates_across_given_kinks():
    from examples.hertz2d_floor import nodal_projection

    x = np.linspace(0.0, 2.0, 9)
    kinks = np.array([0.77, 1.1])  # inside two elements
    p = lambda s: np.maximum(0.0, 1.0 - s / 0.77) + np.maximum(0.0, s - 1.1)  # noqa: E731

    def weighted_integral(j, k, dual):
        """int p w over the element (x_j, x_k), w = N_j or the dual 2 N_j - N_k; the
        integrand is quadratic between kinks, where Simpson's rule is exact."""
        lo, hi = sorted((x[j], x[k]))
        ends = np.concatenate([[lo], kinks[(kinks > lo) & (kinks < hi)], [hi]])
        total = 0.0
        for s0, s1 in zip(ends[:-1], ends[1:], strict=True):
            s = np.array([s0, 0.5 * (s0 + s1), s1])
            nj = 1.0 - np.abs(s - x[j]) / (hi - lo)
            w = 2.0 * nj - (1.0 - nj) if dual else nj
            total += (s1 - s0) / 6.0 * np.dot([1.0, 4.0, 1.0], p(s) * w)
        return total

    for dual in (False, True):
        expected = np.zeros(x.size)
        for j in range(x.size):
            ks = [k for k in (j - 1, j + 1) if 0 <= k < x.size]
            num = sum(weighted_integral(j, k, dual) for k in ks)
            expected[j] = num / sum(0.5 * abs(x[k] - x[j]) for k in ks)
        got = nodal_projection(x, p, kinks, dual=dual)
        np.testing.assert_allclose(got, expected, rtol=0, atol=1e-13)


@pytest.mark.parametrize(
    ("preset", "numpy_first", "expected"),
    [(None, False, "1"), (None, True, "None"), ("2", False, "2"), ("2", True, "2")],
)
def test_hertz2d_blas_threads(preset, numpy_first, expected):
    # one BLAS thread only where it can still take effect (before numpy loads its BLAS),
    # and never over the caller's setting
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    if preset is not None:
        env["OPENBLAS_NUM_THREADS"] = preset
    code = (("import numpy; " if numpy_first else "")
            + f"import sys; sys.path.insert(0, {str(ROOT / 'examples')!r}); import hertz2d, os; "
            "print(hertz2d.BLAS_THREADS, os.environ.get('OPENBLAS_NUM_THREADS'))")  # fmt: skip
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True,
                         check=True).stdout.split()  # fmt: skip
    assert out == [expected, expected]


def test_hertz2d_floor_runs_on_the_smallest_level():
    from examples import hertz2d_floor

    (rec,) = hertz2d_floor.main(["--levels", "1"])
    # the exact pressure made nodal is not exact at the square-root edge
    assert 0.0 < rec["e_L2_force_floor"] < 0.1 and 0.0 < rec["e_L2_dual_floor"] < 0.1


def test_converged_pressure_continues_a_square_root_edge():
    from examples.hertz2d_truth import converged_pressure

    a, p0, h = 1.3, 7000.0, 1.3 / 97.3  # the edge between two nodes
    x = np.arange(0.0, 1.5 * a, h)
    p = p0 * np.sqrt(np.clip(1.0 - x**2 / a**2, 0.0, None))
    value, edge = converged_pressure(x, p, k=4)
    # the fitted edge: p^2 is linear in x up to a relative O((a - x)/a), here up to 5 h/a
    # over the four fitted nodes (measured 3.6e-4 a)
    assert abs(edge - a) < 5e-4 * a
    s = np.linspace(0.9 * a, 1.1 * a, 401)
    exact = p0 * np.sqrt(np.clip(1.0 - s**2 / a**2, 0.0, None))
    got = np.array([value(t) for t in s])
    # away from the edge itself (where p' is unbounded) within 1 % of p0; over the whole
    # range 0.2 % of p0 in the mean square (measured 1.5e-3)
    away = np.abs(s - a) > 3e-3 * a
    assert np.abs(got - exact)[away].max() < 0.01 * p0
    assert np.sqrt(np.mean((got - exact) ** 2)) < 2e-3 * p0


def test_hertz2d_truth_runs_on_the_smallest_level():
    from examples import hertz2d, hertz2d_truth

    (rec,) = hertz2d_truth.main(["--levels", "1", "--reference-h", "0.125"])
    (base,) = hertz2d.main(["--levels", "1"])
    # the discrete measure is hertz2d's own
    assert rec["e_L2"] == pytest.approx(base["e_L2"], rel=1e-9)
    # the reference (h_c = a/10) ends near the Hertz edge; its sampled pressure is a
    # few per cent from Hertz at this resolution, and so is the discrete one from it
    assert abs(rec["a_truth_over_a"] - 1.0) < 0.1
    assert 0.0 < rec["e_L2_truth"] < 0.05 and 0.0 < rec["e_L2_vs_truth"] < 0.05
    # made nodal like a discrete solution, the reference scores a few per cent as well
    # (measured 4.0 / 6.9 %; 2.1 / 4.0 % with an h_c/8 reference, like the analytic
    # floors 2.2 / 4.1 % of hertz2d_floor on this mesh)
    assert 0.0 < rec["e_L2_truth_dual"] < 0.1 and 0.0 < rec["e_L2_truth_force"] < 0.1
    assert rec["e_L2_no_edge"] <= rec["e_L2"] + 1e-15


@pytest.mark.parametrize("kind", ["tet", "hex"])
def test_hertz3d_smallest_builtin_level(kind):
    from examples import hertz3d

    (rec,) = hertz3d.main(["--levels", "1", "--kind", kind])
    keys = (
        "mesh method n_nodes n_dofs n_slave_nodes newton_iterations converged time_first_s "
        "time_solve_s P_bottom P_top a p0 pmax e_p0 e_L2 a_h e_a e_p0_force e_L2_force"
    )
    assert set(keys.split()) <= set(rec)
    assert rec["converged"] and rec["newton_iterations"] <= 8
    assert rec["dP_rel"] < 1e-8
    # Hertz: the approach 0.1 of the sphere's top gives a ~ 1 (a^2 / R is the approach of
    # a half-space pair; the finite bodies and the loaded top make it somewhat smaller)
    assert 0.9 < rec["a"] < 1.1
    # coarse level (h_c = a / 4, four elements across the contact radius): peak within
    # 5 %, e_L2 dominated by the nodes next to the contact edge, edge within one element
    assert rec["e_p0"] < 0.05 and rec["e_L2"] < 0.2
    assert abs(rec["a_h"] - rec["a"]) < rec["h_zone"]
    assert rec["slave_facet_type"] == {"tet": "tri3", "hex": "quad4"}[kind]
    # the exact pressure read as nodal values is not exact at the square-root edge either
    assert 0.01 < rec["e_L2_floor_dual"] < 0.2 and 0.01 < rec["e_L2_floor_force"] < 0.3


def test_hertz3d_finer_master_option():
    from examples import hertz3d

    (rec,) = hertz3d.main(["--levels", "1"])  # tet: a block twice as fine by default
    (matched,) = hertz3d.main(["--levels", "1", "--master-ratio", "1"])
    assert rec["master_ratio"] == 0.5 and rec["converged"] and rec["newton_iterations"] <= 8
    # the same sphere (slave), a finer block
    assert rec["n_slave_nodes"] == matched["n_slave_nodes"]
    assert rec["n_dofs"] > matched["n_dofs"]
    assert rec["dP_rel"] < 1e-8 and 0.9 < rec["a"] < 1.1
    assert rec["e_p0"] < 0.05 and rec["e_L2"] < 0.2


def test_hertz3d_builtin_meshes_follow_the_approach():
    """The built-in sizes are multiples of a_d = sqrt(R d): at d = 0.3 (a = 1.8) the fine
    core still holds the contact zone, and the smallest level keeps its a / h and its
    accuracy (fixed sizes gave e_L2 13 % there, the contact edge outside the core)."""
    from examples import hertz3d

    try:
        (rec,) = hertz3d.main(["--levels", "1", "--approach", "0.3"])
    finally:
        hertz3d.APPROACH = 0.1
    assert rec["converged"] and 1.6 < rec["a"] < 2.0
    assert 3.5 < rec["a_over_h"] < 4.5  # 4.0 at the default approach
    assert rec["e_p0"] < 0.05 and rec["e_L2"] < 0.07  # measured 2.9 % and 4.7 %
    assert abs(rec["a_h"] - rec["a"]) < rec["h_zone"]


@pytest.mark.parametrize("kind", ["tet", "hex"])
def test_hertz3d_nodal_projections_are_exact_for_linear_fields(kind):
    """The dual coefficients of a field linear in x are its nodal values (tri3 and the
    isoparametric quad4); the force-consistent values are exact for constants only."""
    from examples import hertz3d

    problem, _, _ = hertz3d.build_problem(*mc.meshing3d.hertz3d_meshes(0.5, kind), "alm")
    slave = problem.pairs[0].slave
    X = problem.X[problem.surface_nodes(slave)]

    def linear(x):
        return 1.0 + 0.3 * x[..., 0] - 0.2 * x[..., 1] + 0.1 * x[..., 2]

    force, dual = hertz3d.nodal_projections(X, slave.facets, linear)
    assert np.abs(dual - linear(X)).max() < 1e-12
    assert np.abs(force - linear(X)).max() > 1e-2  # averages over the node's support
    const, _ = hertz3d.nodal_projections(X, slave.facets, lambda x: 2.0 + 0.0 * x[..., 0])
    assert np.abs(const - 2.0).max() < 1e-12


def _write_hertz3d_msh(path, h):
    """Both built-in hertz3d bodies in one gmsh file with the named physical groups."""
    import meshio

    s, b = mc.meshing3d.hertz3d_meshes(h, "tet")
    pts = np.concatenate([s.p.T, b.p.T])
    cells, phys, names, tag = [], [], {}, 1
    for name, m, o in (("sphere", s, 0), ("block", b, s.p.shape[1])):
        cells.append(("tetra", m.t.T + o))
        phys.append(np.full(m.t.shape[1], tag))
        names[name] = np.array([tag, 3])
        tag += 1
    for m, o in ((s, 0), (b, s.p.shape[1])):
        for name, f in m.boundaries.items():
            cells.append(("triangle", m.facets[:, f].T + o))
            phys.append(np.full(len(f), tag))
            names[name] = np.array([tag, 2])
            tag += 1
    mesh = meshio.Mesh(pts, cells, cell_data={"gmsh:physical": phys, "gmsh:geometrical": phys},
                       field_data=names)  # fmt: skip
    meshio.write(path, mesh, file_format="gmsh22", binary=False)


def test_hertz3d_reads_gmsh_files_with_both_bodies(tmp_path):
    from examples import hertz3d

    path = tmp_path / "hertz3d.msh"
    _write_hertz3d_msh(str(path), 0.5)
    (from_file,) = hertz3d.main(["--mesh", str(path)])
    # the same meshes built in: the library's default core, a matched block
    (builtin,) = hertz3d.main(["--h", "0.5", "--core", "2.0", "--master-ratio", "1"])
    assert from_file["n_dofs"] == builtin["n_dofs"]
    for key in ("P_bottom", "a", "p0", "e_p0", "e_L2", "a_h"):
        assert from_file[key] == pytest.approx(builtin[key], rel=1e-8, abs=1e-12)


def test_hertz3d_bulk_floor_hex_has_no_plane_bias():
    from examples import hertz3d_bulk

    tet, hex_ = hertz3d_bulk.main(["--h", "0.25", "--kind", "tet", "hex"])
    # Q1 reactions under the Hertz indentation are the same on the symmetry planes and
    # inside (measured 0.11 %), within 5 % of the half-space pressure at a / h = 4 (the
    # finite block reads high); the P1 tetrahedra of the same mesh show a plane bias of
    # several per cent, the floor hertz3d inherits with tetrahedra
    assert abs(hex_["bias"]) < 0.005
    assert 0.0 < hex_["inside"]["mean"] < 0.05 and 0.0 < hex_["plane"]["mean"] < 0.05
    assert tet["bias"] < -0.03
    assert hex_["n_dofs"] == tet["n_dofs"] and tet["plane"]["n"] > 0 and tet["inside"]["n"] > 0


def test_hertz3d_first_active_set_is_the_hertz_zone():
    """Half the prescribed approach bounds the first active set (g0(a) = delta / 2 for a
    Hertz contact): on the h_c = 0.25 sphere the geometrically linear predictor needs no
    active-set change, and the step takes one predictor and two current iterations (with
    the geometrically linear default, the predictor's exact LCP is the step)."""
    from examples import hertz3d

    meshes = mc.meshing3d.hertz3d_meshes(0.25, "tet")
    problem, ss, sb = hertz3d.build_problem(*meshes, "alm")
    result = problem.solve()
    assert result.converged and result.newton_iterations == 1
    settings = mc.NewtonSettings(geometry="current")
    problem, ss, sb = hertz3d.build_problem(*meshes, "alm", settings=settings)
    result = problem.solve()
    assert result.converged
    reference = [h for h in result.history if h["kinematics"] == "reference"]
    assert len(reference) == 2 and reference[1]["n_changed"] == 0
    assert reference[0]["n_active"] == reference[1]["n_active"] > 0
    assert result.newton_iterations == 3


def test_hertz3d_on_an_unstructured_gmsh_mesh():
    """hertz3d on a coarse unstructured tet mesh written by examples/hertz3d_gmsh.py
    (gmsh 4.15, h_c 0.4, 3153 DOFs): one load step, the two reactions in balance, and a
    peak pressure near Hertz, with the default back end and with AMG."""
    from examples import hertz3d

    path = Path(__file__).parent / "data" / "hertz3d_gmsh_h0.4.msh"
    (rec,) = hertz3d.main(["--mesh", str(path)])
    (amg,) = hertz3d.main(["--mesh", str(path), "--linear-solver", "amg"])
    assert rec["converged"] and rec["newton_iterations"] <= 8
    assert rec["n_dofs"] == 3153 and amg["linear_solver"] == "amg"
    assert rec["dP_rel"] < 1e-8  # block bottom and sphere top carry the same force
    assert rec["e_p0"] < 0.05  # a/h 2.9: the peak within 5 %
    assert rec["e_L2"] < 0.3
    assert amg["e_L2"] == pytest.approx(rec["e_L2"], rel=1e-6)


def test_hertz2d_builtin_block_size():
    """``--block`` sizes the built-in block; the contact patch and the cylinder stay."""
    cyl, block = mc.meshing.hertz2d_meshes(0.25, block=80.0)
    cyl40, block40 = mc.meshing.hertz2d_meshes(0.25)
    assert block.p[0].max() == 80.0 and block.p[1].min() == -80.0
    bottom = block.p[:, block.facets[:, block.boundaries["block_bottom"]].ravel()]
    assert np.all(bottom[1] == -80.0)
    np.testing.assert_array_equal(cyl.p, cyl40.p)
    n_contact = len(block.boundaries["block_contact"])
    assert n_contact == len(block40.boundaries["block_contact"])
    with pytest.raises(ValueError, match="block = 5.0"):
        mc.meshing.hertz2d_meshes(0.25, block=5.0)


def test_hertz2d_gmsh_writes_the_benchmark_recipe(tmp_path):
    """The SPEC's recipe at h_c = 0.5: every physical group, node and triangle counts near
    the shared L0 (623 nodes, 299 + 820 triangles, 20 slave and 11 master nodes; gmsh
    versions differ in the last few elements), and hertz2d solves it."""
    pytest.importorskip("gmsh")
    import contextlib
    import io

    import meshio

    from examples import hertz2d, hertz2d_gmsh

    (rec,) = hertz2d_gmsh.main(["--h", "0.5", "--out", str(tmp_path)])
    with contextlib.redirect_stdout(io.StringIO()):
        m = meshio.read(rec["path"])
    sets = {k: sum(len(v) for v in d.values()) for k, d in m.cell_sets_dict.items()}
    assert {name for _, name in hertz2d_gmsh.GROUPS_1D + hertz2d_gmsh.GROUPS_2D} <= set(sets)
    assert sets["cylinder"] == 299 and abs(sets["block"] - 820) <= 0.02 * 820
    assert abs(rec["n_nodes"] - 623) <= 0.02 * 623
    # the arc's 19 and the contact edge's 10 segments, as in L0
    assert sets["cyl_contact"] == 19 and sets["block_contact"] == 10
    (out,) = hertz2d.main(["--mesh", rec["path"]])
    assert out["converged"] and out["newton_iterations"] <= 6 and out["dP_rel"] < 1e-10


def test_hertz2d_writes_vtu(tmp_path):
    """--vtu DIR: the converged benchmark as one VTU file per solid, with the nominal
    contact pressure on the slave nodes."""
    meshio = pytest.importorskip("meshio")
    from examples import hertz2d

    (rec,) = hertz2d.main(["--levels", "1", "--vtu", str(tmp_path)])
    files = sorted(tmp_path.glob("*.vtu"))
    assert [f.name.split("_")[-2] for f in files] == ["cylinder", "block"]
    m = meshio.read(files[0])
    p = m.point_data["contact_pressure"]
    assert abs(p.max() - rec["pmax"]) <= 1e-9 * rec["pmax"]
    assert int(m.point_data["active"].sum()) > 0


def test_hertz2d_names_its_kinematics():
    """The default (geometrically linear contact along the master's normals): the exact
    LCP is the whole step (one iteration); ``--geometry current`` takes the slave's
    normals; the record names the kinematics."""
    from examples import hertz2d

    try:
        (cur,) = hertz2d.main(["--levels", "1", "--geometry", "current"])
        (rec,) = hertz2d.main(["--levels", "1"])
    finally:
        hertz2d.KINEMATICS.update(geometry="reference", normals=None)
    assert cur["geometry"] == "current" and cur["normals"] == "slave"
    assert cur["newton_iterations"] >= 2
    assert rec["geometry"] == "reference" and rec["normals"] == "master"
    assert rec["newton_iterations"] == 1 and rec["dP_rel"] < 1e-8
    # built-in L1: e_p0 0.32 % (default 1.40 %), e_L2 1.13 % (default 1.05 %)
    assert rec["e_p0"] < 0.005 and rec["e_L2"] < 0.015


def test_friction_block_slides_at_mu_n(tmp_path):
    """examples/friction_block.py: the pressed block dragged through its history reaches
    gross slip with T = mu N (measured: 2D 0 to 1.6e-16, 3D 0 to 3e-12)."""
    import json

    from examples import friction_block

    out = tmp_path / "fb.json"
    for dim in (2, 3):
        png = tmp_path / f"fb{dim}.png"
        recs = friction_block.main(["--dim", str(dim), "--mu", "0.5", "2", "--repeat", "0",
                                    "--json", str(out), "--plot", str(png)])  # fmt: skip
        assert png.read_bytes()[:4] == b"\x89PNG" and png.stat().st_size > 10_000
        assert [r["mu"] for r in json.loads(out.read_text())] == [0.5, 2.0]
        for rec in recs:
            assert rec["gross_slip"] and abs(rec["e_slip"]) < 1e-8
            assert max(rec["newton_iterations"]) <= 10 and len(rec["newton_iterations"]) == 11
            np.testing.assert_allclose(rec["N"], friction_block.PRESSURE, rtol=1e-10)


def test_cattaneo2d_runs_its_history_and_finds_the_stick_zone(tmp_path):
    """examples/cattaneo2d.py on the built-in level 2 (mirrored into the full model): every
    step converges in a few active-set iterations, Q is near half of mu P, and the
    computed stick/slip boundary lies within one slave element of Cattaneo's c."""
    import json

    from examples import cattaneo2d

    out = tmp_path / "cm.json"
    png = tmp_path / "cm.png"
    (rec,) = cattaneo2d.main(["--levels", "2", "--json", str(out), "--plot", str(png)])
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    keys = ("mesh mu Q P a c c_h e_c h_slave e_q_L2 e_L2 e_p0 newton_iterations converged "
            "time_solve_s n_dofs")  # fmt: skip
    assert set(keys.split()) <= set(json.loads(out.read_text())[0])
    assert len(rec["newton_iterations"]) == cattaneo2d.PUSH_STEPS["frictionless"] + 5
    assert max(rec["newton_iterations"]) <= 8
    assert 0.45 < rec["Q_over_muP"] < 0.55
    assert abs(rec["c_h"] - rec["c"]) <= rec["h_slave"]
    assert rec["e_p0"] < 0.01  # the pressure keeps the frictionless accuracy
    # pressed without friction (the theory's assumption), the traction follows
    # Cattaneo-Mindlin to the discretisation error of level 2 (measured 3.8 %; 9.4 % on
    # level 1, whose stick zone holds 7 slave nodes)
    assert rec["e_q_L2"] < 0.05


def test_cattaneo2d_on_the_current_geometry(tmp_path):
    """examples/cattaneo2d.py --geometry current --normal-variation (built-in level 1):
    every step converges, the record names its kinematics, the stick/slip boundary lies
    within a slave element of Cattaneo's c (measured 0.62) and Q is that of the linear
    kinematics' run within 1 %."""
    import json

    from examples import cattaneo2d

    out = tmp_path / "cur.json"
    (cur,) = cattaneo2d.main(["--levels", "1", "--geometry", "current", "--normal-variation",
                              "--json", str(out)])  # fmt: skip
    (lin,) = cattaneo2d.main(["--levels", "1"])
    rec = json.loads(out.read_text())[0]
    assert rec["geometry"] == "current" and rec["normal_variation"] is True
    assert max(cur["newton_iterations"]) <= 10
    assert abs(cur["c_h"] - cur["c"]) <= cur["h_slave"]
    assert abs(cur["Q_over_muP"] - lin["Q_over_muP"]) < 0.01
    with pytest.raises(SystemExit):
        cattaneo2d.main(["--levels", "1", "--normal-variation"])


def test_hertz2d_neo_hookean_agrees_with_small_strain():
    """``--law neo-hookean`` on level 1: the finite-strain reaction is within 0.5 % of the
    linear one of the same kinematics (measured 0.14 %; the strain a/R is 0.13), and the
    Hertz errors stay those of the mesh."""
    from examples import hertz2d

    try:
        (rec,) = hertz2d.main(["--levels", "1", "--law", "neo-hookean"])
    finally:
        hertz2d.set_law("linear")
        hertz2d.KINEMATICS.update(geometry="reference", normals=None)
    assert rec["law"] == "neo-hookean" and rec["normal_variation"]
    assert 0 < rec["dP_small_strain"] < 5e-3
    assert rec["e_L2_force"] < 0.03 and rec["dP_rel"] < 1e-8


def test_error_time_plot_tabulates_records_in_time_order(tmp_path, capsys):
    """The table of error_time_plot lists every record of every series, fastest first,
    with its errors in percent; a series argument without a file is refused."""
    import json

    from examples import error_time_plot

    recs = [dict(mesh=f"m{k}.msh", n_dofs=100 * k, a_over_h=2.0 * k, newton_iterations=k,
                 time_solve_s=t, e_p0=0.01 * k, e_L2=0.02 * k)
            for k, t in ((1, 3.0), (2, 1.0))]  # fmt: skip
    path = tmp_path / "r.json"
    path.write_text(json.dumps(recs))
    error_time_plot.main([f"P2:{path}"])
    rows = [r for r in capsys.readouterr().out.splitlines() if r.startswith("| P2")]
    assert rows == ["| P2 | m2.msh | 200 | 4.0 | 2 | 1.00 | 2.00 % | 4.00 % |",
                    "| P2 | m1.msh | 100 | 2.0 | 1 | 3.00 | 1.00 % | 2.00 % |"]  # fmt: skip
    with pytest.raises(SystemExit, match="LABEL:FILE"):
        error_time_plot.main(["nofile"])


def test_tying_poisson_converges_at_the_conforming_rate(tmp_path):
    """The smallest two levels of tying_poisson: L2 rate 2 and H1 rate 1 within 0.1, as
    the conforming mesh, and errors below the conforming ones with the finer master."""
    import json

    from examples import tying_poisson

    out = tmp_path / "t.json"
    recs = tying_poisson.main(["--levels", "1", "2", "--repeat", "1", "--json", str(out)])
    assert json.loads(out.read_text()) == recs
    a, b = recs
    for key, rate in (("e_L2", 2.0), ("e_H1", 1.0)):
        assert np.log2(a[key] / b[key]) == pytest.approx(rate, abs=0.1)
        assert b[key] < b[f"{key}_conforming"]
    assert {"level", "n_dofs", "e_L2", "e_H1", "e_L2_conforming", "e_H1_conforming",
            "time_solve_s"} <= set(b)  # fmt: skip


def test_tying_elasticity_matches_the_uncut_column_within_the_mesh_error(tmp_path):
    """The cut column, tied, differs from the uncut one of the slave's size by less than
    the uncut mesh of the master's size does (the discretisation error)."""
    from examples import tying_elasticity

    (rec,) = tying_elasticity.main(["--n", "3", "--repeat", "1"])
    assert 0.0 < rec["e_tip"] < rec["e_tip_mesh"]
    assert abs(rec["n_dofs_conforming"] - rec["n_dofs"]) < 0.2 * rec["n_dofs"]


def test_adaptive_penalty_example_on_its_smallest_case():
    """A stiff cylinder on a soft block with a parameter 1e3 times the default: the
    adaptive parameter takes fewer iterations after the first step, and the same
    solution."""
    from examples import adaptive_penalty

    fixed, adaptive = adaptive_penalty.main(["--ratios", "1e6", "--factors", "1e3",
                                             "--penalties", "--steps", "3"])  # fmt: skip
    assert not fixed["adaptive"] and adaptive["adaptive"]
    assert adaptive["iterations"][0] == fixed["iterations"][0]
    assert adaptive["total_iterations"] < fixed["total_iterations"]
    assert adaptive["du_rel"] < 1e-8


def test_extreme_cases_converge_or_stop_with_a_specific_error():
    """The fast groups of examples/extreme.py: the unit systems give the same pressure,
    an initial gap beyond the search reach closes, slave nodes on master vertices and
    edge midpoints and a row of slivers keep the patch exact, flat and folded cells are
    refused by name, an initial penetration converges."""
    from examples import extreme

    recs = extreme.main(["--groups", "unit system", "gap beyond the search reach",
                         "node positions", "degenerate mesh", "initial penetration"])  # fmt: skip
    by = {r["case"]: r for r in recs}
    assert by["m-N-Pa (lengths 1e-3, E 1e6)"]["e_ref"] < 1e-10
    gap = by["gap 4 elements, approach 0.3 + gap"]
    assert gap["converged"] and gap["e_p0"] < 0.02
    assert by["gap 20, no approach"]["n_active"] == 0
    for case in ("slave nodes on master vertices", "slave nodes on master edge midpoints"):
        assert by[case]["e_patch"] < 1e-10
    assert by["a row of slivers (1e-6 thick)"]["e_patch"] < 1e-8
    assert "is flat" in by["a flat cell in the block"]["outcome"]
    assert "folded" in by["a folded cell in the block"]["outcome"]
    for r in recs:
        assert r["converged"] or r["outcome"].startswith("ContactInputError")
        assert not r["converged"] or r["finite"]
    assert all(by[c]["converged"] for c in by if "element, no approach" in c)


def test_hertz3d_gmsh_writes_a_mesh_hertz3d_solves(tmp_path):
    """The unstructured sphere-on-block recipe at a coarse size: both bodies' groups are
    there and hertz3d converges on the file with balanced reactions."""
    pytest.importorskip("gmsh")
    from examples import hertz3d, hertz3d_gmsh

    (rec,) = hertz3d_gmsh.main(["--h", "0.5", "--out", str(tmp_path)])
    (out,) = hertz3d.main(["--mesh", rec["path"]])
    assert out["converged"] and out["dP_rel"] < 1e-8 and out["e_p0"] < 0.1


def test_cattaneo3d_on_a_coarse_builtin_mesh():
    """cattaneo3d at h_c 0.5: the pull reaches Q near q mu P and a stick zone remains."""
    from examples import cattaneo3d

    (rec,) = cattaneo3d.main(["--h", "0.5"])
    assert 0.4 < rec["Q_over_muP"] < 0.6
    assert 0.0 < rec["c_h"] < rec["a"] and rec["e_c"] < 0.1


def test_report_writes_its_page_on_the_smallest_setting(tmp_path):
    """examples/report.py on the built-in level-1 meshes, one warm run, a short ironing
    history: the page carries the command, every row's numbers as the records have them
    (ALM and MPC with the same errors, the stored reference's error beside Hertz's), and
    the plot."""
    pytest.importorskip("matplotlib")
    from examples import report

    md, png = tmp_path / "page.md", tmp_path / "plot.png"
    args = ["--builtin", "--only", "hertz2d", "cattaneo2d", "ironing2d", "--levels", "b1",
            "--repeat", "1", "--t-end", "0.2", "--no-extreme", "--out", str(md),
            "--plot", str(png)]  # fmt: skip
    recs = report.main(args)
    page = md.read_text()
    assert "python examples/report.py " + " ".join(args) in page
    assert png.stat().st_size > 10_000
    by = {(r["benchmark"], r["method"]): r for r in recs}
    assert set(by) == {("hertz2d", m) for m in ("alm", "penalty", "mpc")} | {
        ("cattaneo2d", "alm"), ("ironing2d", "alm")}  # fmt: skip
    assert all(r["error"] == "" for r in recs)
    alm, mpc = by[("hertz2d", "alm")], by[("hertz2d", "mpc")]
    for key in ("e_p0", "e_L2", "e_L2_ref", "e_L2_ref_dual"):
        assert abs(alm[key] - mpc[key]) < 1e-10
    assert 0 < alm["e_L2_ref"] < 0.05 and 0 < alm["e_p0_ref"] < 0.01
    row = (f"| b1 | {alm['n_dofs']} | alm | 1 | {report._s(alm, 'time_first_s')} | "
           f"{report._s(alm, 'time_solve_s')} | {report._mb(alm)} | "
           f"{100 * alm['e_p0']:.2f} % | {100 * alm['e_L2']:.2f} % |")  # fmt: skip
    assert row in page
    assert by[("cattaneo2d", "alm")]["e_q_L2"] < 0.2
    assert by[("ironing2d", "alm")]["n_steps"] == 4


@pytest.mark.slow
def test_every_extreme_case_converges_or_stops_with_a_specific_error():
    """All of examples/extreme.py (about 80 s): the outcome of every case, and the numbers
    that must hold where an exact or analytic value exists."""
    from examples import extreme

    recs = extreme.main([])
    by = {(r["group"], r["case"]): r for r in recs}
    for r in recs:
        assert r["converged"] or r["outcome"].split(":")[0] in ("ContactInputError",
                                                                "ConvergenceError")  # fmt: skip
        assert not r["converged"] or r["finite"]
    group = lambda g: [r for r in recs if r["group"] == g]  # noqa: E731
    assert all(r["converged"] and r["e_p0"] < 0.1 for r in group("moduli ratio"))
    base = by[("ALM parameter", "1 x default")]["e_p0"]
    assert all(abs(r["e_p0"] - base) < 1e-10 for r in group("ALM parameter"))
    pen = by[("penalty parameter", "1e+06 x default")]
    assert not pen["converged"] and "penalty" in pen["outcome"]
    assert abs(by[("penalty parameter", "1000 x default")]["e_p0"] - base) < 1e-4
    # P2 bodies stay within 12 % up to nu = 0.4999; P1 locks (the peak several times p0)
    for nu in ("0.49", "0.499", "0.4999"):
        assert by[("Poisson ratio", f"nu = {nu}, P2")]["e_p0"] < 0.12
    assert by[("Poisson ratio", "nu = 0.4999, P1")]["e_p0"] > 1.0
    assert by[("unit system", "m-N-Pa (lengths 1e-3, E 1e6)")]["e_ref"] < 1e-10
    assert all(r["e_patch"] < 1e-8 for r in group("node positions"))
    slip = [r for r in group("friction") if "gross slip" in r["case"]]
    assert len(slip) == 3 and all(r["e_mu"] < 1e-8 and r["all_slip"] for r in slip)
    assert all(r["converged"] for r in group("friction"))
    one_step = by[("finite strain", "Neo-Hookean, nu = 0.49")]
    assert not one_step["converged"] and "max_splits" in one_step["outcome"]
    assert by[("finite strain", "Neo-Hookean, nu = 0.49, max_splits 3")]["converged"]
    assert all(r["converged"] for r in group("finite strain") if r is not one_step)
    quad = group("3D quadratic")
    assert all(r["converged"] and r["e_p0"] < 0.02 for r in quad)
    assert abs(quad[0]["e_p0"] - quad[2]["e_p0"]) < 1e-8  # MPC = ALM
    assert all(r["e_p0"] < 0.05 for r in group("3D moduli ratio") + group("3D parameters"))
    for defect in ("flat", "folded"):
        rec = by[("degenerate mesh", f"a {defect} cell in the block")]
        assert rec["outcome"].startswith("ContactInputError")
