"""meshing.mirrored: a half model made full."""

import numpy as np

import mortar_contact as mc


def test_mirrored_half_model_keeps_its_boundaries_on_both_sides():
    cyl, block = mc.meshing.hertz2d_meshes(0.5)
    full = mc.meshing.mirrored(block, drop=("block_sym",))
    n_on = int(np.sum(np.isclose(block.p[0], 0.0)))
    assert full.p.shape[1] == 2 * block.p.shape[1] - n_on  # the plane's nodes are shared
    assert full.t.shape[1] == 2 * block.t.shape[1]
    assert "block_sym" not in full.boundaries
    boundary = set(full.boundary_facets().tolist())
    for name, facets in block.boundaries.items():
        if name == "block_sym":
            continue
        got = full.boundaries[name]
        assert len(got) == 2 * len(facets) and set(got.tolist()) <= boundary
        x = full.p[0, full.facets[:, got]]
        np.testing.assert_allclose(np.sort(x.ravel()), np.sort(-x.ravel()), atol=1e-12)
    # the mirrored body has the same area, and no element is degenerate
    p = full.p[:, full.t]
    area = 0.5 * np.abs((p[0, 1] - p[0, 0]) * (p[1, 2] - p[1, 0])
                        - (p[0, 2] - p[0, 0]) * (p[1, 1] - p[1, 0]))  # fmt: skip
    q = block.p[:, block.t]
    half = 0.5 * np.abs((q[0, 1] - q[0, 0]) * (q[1, 2] - q[1, 0])
                        - (q[0, 2] - q[0, 0]) * (q[1, 1] - q[1, 0]))  # fmt: skip
    np.testing.assert_allclose(area.sum(), 2 * half.sum(), rtol=1e-12)
    assert area.min() > 0
    # the symmetry line is interior: a problem on the full block is held by its bottom
    s = mc.Solid(full, E=1.0, nu=0.3)
    pr = mc.ContactProblem(s, [], dirichlet=[mc.DirichletBC(s, "block_bottom")])
    pr.solve()
