"""The NumPy values of the 3D pair moments and operators (the geometrically linear path)
equal the compiled kernels' to round-off, on random facet pairs and on a whole interface."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from mortar_contact.conditions import facet3_numpy
from mortar_contact.conditions._generated import mortar_facet3 as gen
from mortar_contact.conditions.mortar_facet3 import FACET_NAMES, _rule, assemble_mortar_facet3
from mortar_contact.segmentation.facet3 import segment_candidates, segment_facets3
from tests.test_segmentation3d import facet_pair


def _compiled_values(xsp, xmp, s, ks, km):
    gp, gw = _rule(2 if ks == km == 3 else 4)
    vals = np.zeros((s.n_pairs, ks * ks + ks + ks * km))
    kernel = getattr(gen, f"pair_values_{FACET_NAMES[ks]}_{FACET_NAMES[km]}")
    kernel(xsp, xmp, s.n_vertices, s.kind, s.a, s.b, gp, gw, np.zeros(s.n_pairs, bool), vals)
    return vals, gp, gw


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(facet_pair())
def test_pair_values_equal_the_compiled_kernel(case):
    xs, xm, R, t = case
    xs, xm = xs @ R.T + t, xm @ R.T + t
    ks, km = xs.shape[0], xm.shape[0]
    s = segment_facets3(xs[None], xm[None], np.array([0]), np.array([0]))
    if s.n_pairs == 0:
        return
    xsp, xmp = xs.reshape(1, -1), xm.reshape(1, -1)
    ref, gp, gw = _compiled_values(xsp, xmp, s, ks, km)
    got = facet3_numpy.pair_values(xsp, xmp, s.n_vertices, s.kind, s.a, s.b, gp, gw)
    # the facets sit up to 100 from the origin: round-off of the coordinates there
    assert np.abs(got - ref).max() <= 1e-12 * np.abs(ref).max()
    # De sums to the overlap area, as the moments of the compiled kernel
    np.testing.assert_allclose(got[0, ks * ks : ks * ks + ks].sum(),
                               ref[0, ks * ks : ks * ks + ks].sum(), rtol=1e-12)  # fmt: skip


def _interface(kind_s, kind_m):
    """The curved slave of a coarse Hertz sphere on its block (tet or hex surfaces)."""
    import mortar_contact as mc
    from examples.hertz3d import build_problem

    sphere, _ = mc.meshing3d.hertz3d_meshes(0.5, kind_s)
    _, block = mc.meshing3d.hertz3d_meshes(0.5, kind_m)
    pr, _, _ = build_problem(sphere, block, "alm")
    return pr


@pytest.mark.parametrize("kinds", [("tet", "tet"), ("hex", "hex"), ("tet", "hex"),
                                   ("hex", "tet")])  # fmt: skip
@pytest.mark.parametrize("basis", ["dual", "standard"])
def test_values_only_operators_equal_the_compiled_ones(kinds, basis, monkeypatch):
    from mortar_contact.conditions import operators

    pr = _interface(*kinds)
    pair = pr.pairs[0]
    x = pr.X
    s_nodes, m_nodes = pr.surface_nodes(pair.slave), pr.surface_nodes(pair.master)
    xs, xm = x[s_nodes], x[m_nodes]
    sf, mf = pair.slave.facets, pair.master.facets
    cs = np.repeat(np.arange(sf.shape[0]), mf.shape[0])
    cm = np.tile(np.arange(mf.shape[0]), sf.shape[0])
    seg = segment_candidates(xs, sf, xm, mf, cs, cm)
    assert seg.n_pairs > 10
    normals = np.tile([0.0, 0.0, -1.0], (xs.shape[0], 1))
    s_dofs, m_dofs = pr.surface_dofs(pair.slave), pr.surface_dofs(pair.master)
    args = (xs, xm, sf, mf, seg, normals, s_dofs, m_dofs, pr.n_dofs)
    full = assemble_mortar_facet3(*args, basis=basis)
    fast = assemble_mortar_facet3(*args, basis=basis, derivatives=False)
    monkeypatch.setattr(operators, "NUMPY_MAX_PAIRS", 0)  # the compiled values path
    compiled = assemble_mortar_facet3(*args, basis=basis, derivatives=False)
    for mo in (fast, compiled):
        scale = np.abs(full.D).max()
        assert np.abs(mo.D - full.D).max() <= 1e-13 * scale
        assert np.abs(mo.gap - full.gap).max() <= 1e-13 * scale * np.abs(xs).max()
        for name in ("M", "Bt", "Ds"):
            diff = getattr(mo, name) - getattr(full, name)
            assert abs(diff).max() <= 1e-13 * scale
