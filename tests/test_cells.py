"""Flat and folded cells are refused before assembly (:mod:`mortar_contact.cells`):
scikit-fem integrates with |det J|, so such a mesh would otherwise give the stiffness of
another body, or a singular one, without a word."""

import numpy as np
import pytest
import skfem

import mortar_contact as mc
from mortar_contact.errors import ContactInputError

MESHES = {
    "tri": lambda: skfem.MeshTri.init_tensor(np.linspace(0, 1, 7), np.linspace(0, 1, 7)),
    "quad": lambda: skfem.MeshQuad.init_tensor(np.linspace(0, 1, 7), np.linspace(0, 1, 7)),
    "tet": lambda: skfem.MeshTet.init_tensor(*[np.linspace(0, 1, 5)] * 3),
    "hex": lambda: skfem.MeshHex.init_tensor(*[np.linspace(0, 1, 5)] * 3),
}


@pytest.mark.parametrize("kind", sorted(MESHES))
def test_valid_meshes_pass(kind):
    m = MESHES[kind]()
    mc.Solid(m, E=1.0, nu=0.3)
    # either orientation of the cells (scikit-fem's own meshes mix them)
    mc.Solid(type(m)(m.p, m.t[::-1].copy()) if kind in ("tri", "tet") else m, E=1.0, nu=0.3)


@pytest.mark.parametrize("kind", sorted(MESHES))
def test_a_folded_cell_is_refused(kind):
    m = MESHES[kind]()
    p = m.p.copy()
    centre = np.argmin(np.linalg.norm(p - 0.5, axis=0))
    p[0, centre] += 0.3  # across the neighbouring cells' opposite facets
    with pytest.raises(ContactInputError, match="folded"):
        mc.Solid(type(m)(p, m.t), E=1.0, nu=0.3, name="bent")


@pytest.mark.parametrize("kind", sorted(MESHES))
def test_a_flat_cell_is_refused(kind):
    m = MESHES[kind]()
    p = m.p.copy()
    t = m.t
    p[:, t[1, 0]] = p[:, t[0, 0]]  # two vertices of cell 0 on each other
    with pytest.raises(ContactInputError, match=r"Solid 'thin': cell \d+ .* is flat"):
        mc.Solid(type(m)(p, t), E=1.0, nu=0.3, name="thin")


def test_a_sliver_is_a_valid_cell():
    """A cell 1e-6 as thick as it is long is not flat: it is kept (the extreme suite
    measures what it does to a solve)."""
    m = MESHES["tri"]()
    p = m.p.copy()
    inner = np.flatnonzero(np.isclose(p[1], 5 / 6))
    p[1, inner] = 1.0 - 1e-6 / 6  # the last row of cells 1e-6 of the others' height
    mc.Solid(skfem.MeshTri(p, m.t), E=1.0, nu=0.3)


@pytest.mark.parametrize("kind", sorted(MESHES))
def test_perturbed_meshes_pass(kind):
    """Every vertex moved by up to 15 % of the cell size (warped quadrilateral facets of
    the hexahedra, whose vertices scikit-fem keeps in index order) is still a valid mesh."""
    m = MESHES[kind]()
    h = 1.0 / (6 if kind in ("tri", "quad") else 4)
    p = m.p + 0.15 * h * np.random.default_rng(1).uniform(-1.0, 1.0, m.p.shape)
    mc.Solid(type(m)(p, m.t), E=1.0, nu=0.3)
