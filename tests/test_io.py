"""VTU export: a load history written by the API and read back by meshio."""

import xml.etree.ElementTree as ET

import numpy as np
import pytest

import mortar_contact as mc
from tests.test_kinematics import P, readme_problem, soft_hex_on_stiff_tet

meshio = pytest.importorskip("meshio")


def test_a_load_history_is_written_and_read_back(tmp_path):
    pr = readme_problem("top_right")
    results = [pr.solve(0.5), pr.solve(1.0)]
    pvd = mc.write_pvd(results, tmp_path, name="readme")
    root = ET.parse(pvd).getroot()
    sets = root.find("Collection").findall("DataSet")
    assert [(d.get("timestep"), d.get("part")) for d in sets] == [
        ("0.5", "0"),
        ("0.5", "1"),
        ("1.0", "0"),
        ("1.0", "1"),
    ]
    lower, upper = pr.solids
    for d, (result, k) in zip(sets, [(r, k) for r in results for k in (0, 1)], strict=True):
        m = meshio.read(tmp_path / d.get("file"))
        solid = pr.solids[k]
        np.testing.assert_allclose(m.points[:, :2], solid.mesh.p.T)
        u = m.point_data["displacement"]
        np.testing.assert_allclose(u[:, :2], result.nodal_displacement(solid).T, rtol=1e-15)
        assert np.all(u[:, 2] == 0.0)
        # uniaxial stress -P (times the load factor) in every cell, plane strain zz
        s = m.cell_data["stress"][0].reshape(-1, 3, 3)
        lf = result.load_factor
        np.testing.assert_allclose(s[:, 1, 1], -P * lf, rtol=1e-9)
        np.testing.assert_allclose(s[:, 0, 0], 0.0, atol=1e-9 * P)
        np.testing.assert_allclose(s[:, 2, 2], -0.3 * P * lf, rtol=1e-9)
        np.testing.assert_allclose(m.cell_data["von_mises"][0], np.sqrt(0.79) * P * lf, rtol=1e-9)
        c = result.contact[0]
        if k == 0:  # the slave solid: top and right side
            np.testing.assert_array_equal(np.flatnonzero(m.point_data["slave"]), np.sort(c.nodes))
            p = m.point_data["contact_pressure"][c.nodes]
            np.testing.assert_allclose(p[c.active], P * lf, rtol=1e-10)
            np.testing.assert_array_equal(m.point_data["active"][c.nodes], c.active)
            np.testing.assert_allclose(m.point_data["gap"][c.nodes][c.active], 0.0, atol=1e-12)
            np.testing.assert_allclose(m.point_data["contact_multiplier"][c.nodes], c.multiplier)
        else:
            assert not m.point_data["slave"].any()
            assert np.all(np.isnan(m.point_data["gap"]))


def test_a_3d_hex_step_is_written(tmp_path):
    pr = soft_hex_on_stiff_tet(wide=True)
    r = pr.solve()
    paths = mc.write_vtu(r, tmp_path)
    assert [p.name for p in paths] == ["step_0_stiff_tet_0000.vtu", "step_1_soft_hex_0000.vtu"]
    m = meshio.read(paths[1])
    assert list(m.cells_dict) == ["hexahedron"]
    np.testing.assert_allclose(m.point_data["displacement"], r.nodal_displacement(1).T)
    s = m.cell_data["stress"][0].reshape(-1, 3, 3)
    np.testing.assert_allclose(s[:, 2, 2], -1.0, rtol=1e-9)  # the pressure on the slave
    # skfem's hexahedra reordered for VTK: every cell has a positive volume in meshio's order
    pts = m.points[m.cells_dict["hexahedron"]]
    vol = np.einsum("ij,ij->i", pts[:, 1] - pts[:, 0],
                    np.cross(pts[:, 3] - pts[:, 0], pts[:, 4] - pts[:, 0]))  # fmt: skip
    assert np.all(vol > 0)


def test_a_gmsh_file_is_converted(tmp_path):
    """The mesh writers' --vtu: a gmsh file as VTU with its physical groups."""
    import skfem

    from mortar_contact.io import mesh_to_vtu

    m = skfem.MeshTri.init_tensor(np.linspace(0, 1, 3), np.linspace(0, 1, 3))
    m = m.with_boundaries({"top": lambda x: np.isclose(x[1], 1.0)})
    msh = tmp_path / "square.msh"
    m.save(msh)
    out = mesh_to_vtu(msh, tmp_path / "vtu")
    back = meshio.read(out)
    assert out.name == "square.vtu"
    np.testing.assert_allclose(back.points[:, :2], m.p.T)
    assert back.cells_dict["triangle"].shape == (m.t.shape[1], 3)
