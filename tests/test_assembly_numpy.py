"""The vectorised NumPy assembly of the mortar operators equals the compiled element loop
(2D and 3D, dual and standard multipliers, with multipliers and row subsets)."""

import numpy as np
import pytest

from mortar_contact.conditions import mortar_facet3, mortar_line2, operators
from mortar_contact.search import find_pairs
from mortar_contact.segmentation.facet3 import segment_facets3
from mortar_contact.segmentation.line2 import segment_line2
from tests.test_mortar_linearization3d import configuration


def both(monkeypatch, build):
    """``build()`` with the compiled loop and with the NumPy one."""
    monkeypatch.setattr(operators, "NUMPY_DIMS", ())
    compiled = build()
    monkeypatch.setattr(operators, "NUMPY_DIMS", (2, 3))
    vectorised = build()
    return compiled, vectorised


def check(a, b):
    for name in ("D", "gap"):
        x, y = getattr(a, name), getattr(b, name)
        assert np.abs(x - y).max() <= 1e-13 * max(np.abs(x).max(), 1e-300)
    for name in ("M", "G", "Bt", "dD", "C", "Ds"):
        x, y = getattr(a, name), getattr(b, name)
        if x is None:
            assert y is None
            continue
        x, y = x.toarray(), y.toarray()
        assert np.abs(x - y).max() <= 1e-12 * max(np.abs(x).max(), 1e-300), name


@pytest.mark.parametrize("basis", ["dual", "standard"])
@pytest.mark.parametrize("seed", [0, 1])
def test_line2(monkeypatch, basis, seed):
    rng = np.random.default_rng(seed)
    xs = np.array([[0.0, 0.05], [1.0, 0.0], [2.1, 0.08], [3.0, 0.1]])
    xs += 0.03 * rng.standard_normal(xs.shape)
    xm = np.array([[2.5, -0.01], [1.6, 0.0], [0.7, -0.02], [-0.3, 0.01]])
    xm += 0.03 * rng.standard_normal(xm.shape)
    sf = np.array([[0, 1], [1, 2], [2, 3]])
    mf = np.array([[0, 1], [1, 2], [2, 3]])
    s_dofs = np.arange(8).reshape(4, 2)
    m_dofs = 8 + np.arange(8).reshape(4, 2)
    lam = rng.uniform(0.2, 1.5, 4)
    lam[0] = 0.0
    n = np.tile([0.0, 1.0], (4, 1)) + 0.05 * rng.standard_normal((4, 2))
    cs, cm = np.repeat(np.arange(3), 3), np.tile(np.arange(3), 3)
    seg = segment_line2(xs[sf[cs]], xm[mf[cm]], cs, cm)
    rows = np.array([True, False, True, True])

    def build():
        return mortar_line2.assemble_mortar_line2(
            xs, xm, sf, mf, seg.slave_facet, seg.master_facet, seg.case, n, s_dofs, m_dofs,
            16, lam=lam, basis=basis, rows=rows,
        )  # fmt: skip

    a, b = both(monkeypatch, build)
    check(a, b)
    # the later rows and the force tangent at other multipliers agree too
    check(operators.with_derivative_rows(a, ~rows), operators.with_derivative_rows(b, ~rows))
    lam2 = rng.uniform(0.1, 2.0, 4)
    np.testing.assert_allclose(b.force_tangent(lam2).toarray(), a.force_tangent(lam2).toarray(),
                               rtol=0, atol=1e-12 * np.abs(a.C.toarray()).max())  # fmt: skip


@pytest.mark.parametrize("ks, km", [(3, 3), (4, 4), (3, 4), (4, 3)])
@pytest.mark.parametrize("basis", ["dual", "standard"])
def test_facet3(monkeypatch, ks, km, basis):
    xs, sf, xm, mf = configuration(ks, km, seed=ks + 2 * km, overhang=True)
    ns, nm = xs.shape[0], xm.shape[0]
    s_dofs = np.arange(3 * ns).reshape(ns, 3)
    m_dofs = 3 * ns + np.arange(3 * nm).reshape(nm, 3)
    lam = np.random.default_rng(5).uniform(0.2, 1.5, ns)
    lam[::4] = 0.0
    cs, cm = find_pairs(xs, sf, xm, mf, 0.5)
    seg = segment_facets3(xs[sf[cs]], xm[mf[cm]], cs, cm)
    n = mortar_facet3.nodal_normals(xs, sf)[0]

    def build():
        return mortar_facet3.assemble_mortar_facet3(
            xs, xm, sf, mf, seg, n, s_dofs, m_dofs, 3 * (ns + nm), lam=lam, basis=basis
        )

    check(*both(monkeypatch, build))
