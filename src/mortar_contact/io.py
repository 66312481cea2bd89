"""Write converged steps as VTU files (one per solid) and load histories as a ``.pvd``
series that ParaView opens, through meshio (imported here only).

Fields of every solid's file:

* point data: ``displacement`` (3 components; z = 0 in 2D), and on the slave nodes of its
  contact pairs ``contact_pressure`` (nominal), ``contact_multiplier`` (per current area),
  ``gap`` (nodal gap), ``active`` (1 in contact), ``slave`` (1 on a slave surface) and
  ``slip`` (tangential displacement relative to the master, 3 components); the contact
  fields are 0 (``gap``: nan) on the other nodes;
* cell data: ``stress`` (the cell average of the small-strain stress, 3 x 3; plane strain
  adds :math:`\\sigma_{zz} = \\lambda\\,(\\varepsilon_{xx} + \\varepsilon_{yy})`) and
  ``von_mises``.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from xml.sax.saxutils import quoteattr

import numpy as np

from mortar_contact.results import StepResult


def cell_stress(solid, u: np.ndarray) -> np.ndarray:
    """(n_cells, 3, 3) cell averages of the small-strain stress of ``solid`` for its DOF
    vector ``u``, :math:`\\sigma = \\lambda\\,\\mathrm{tr}\\,\\varepsilon\\,I + 2\\mu\\,
    \\varepsilon`."""
    basis = solid.basis
    grad = basis.interpolate(u).grad  # (dim, dim, n_cells, n_qp)
    dx = basis.dx  # (n_cells, n_qp)
    g = np.einsum("ijeq,eq->eij", grad, dx) / dx.sum(axis=1)[:, None, None]
    eps = 0.5 * (g + np.swapaxes(g, 1, 2))
    lam, mu = solid.material.lame()
    dim = solid.dim
    tr = np.trace(eps, axis1=1, axis2=2)
    sigma = np.zeros((eps.shape[0], 3, 3))
    sigma[:, :dim, :dim] = 2 * mu * eps + lam * tr[:, None, None] * np.eye(dim)
    if dim == 2 and solid.material.plane == "strain":
        sigma[:, 2, 2] = lam * tr
    return sigma


def von_mises(sigma: np.ndarray) -> np.ndarray:
    """Von Mises stress of (n, 3, 3) stress tensors."""
    dev = sigma - np.trace(sigma, axis1=1, axis2=2)[:, None, None] * np.eye(3) / 3
    return np.sqrt(1.5 * np.einsum("nij,nij->n", dev, dev))


def bulk_fields(solid, u: np.ndarray) -> tuple[dict, dict]:
    """``(point_data, cell_data)`` of a solid and its DOF vector ``u``: the displacement
    (3 components) and the cell stress and von Mises stress."""
    disp = np.zeros((solid.n_nodes, 3))
    disp[:, : solid.dim] = u[solid.dofs.nodal_dofs].T
    sigma = cell_stress(solid, u)
    return {"displacement": disp}, {"stress": [sigma.reshape(-1, 9)],
                                    "von_mises": [von_mises(sigma)]}  # fmt: skip


def write_solid(path: str | Path, solid, u: np.ndarray, point_data: dict | None = None) -> Path:
    """Write one solid with its DOF vector ``u`` (the solid's scikit-fem numbering) as a
    ``.vtu`` file: displacement, cell stress, von Mises, and ``point_data`` (arrays per
    mesh vertex) beside them. Returns the path."""
    import meshio  # noqa: F401  (skfem's writer needs it; imported only here)
    from skfem.io.meshio import to_meshio

    point, cell = bulk_fields(solid, u)
    point.update(point_data or {})
    mesh = solid.mesh
    if mesh.p.shape[1] != solid.n_nodes:
        # a second-order mesh (MeshTri2, ...): its vertices and cells, the linear mesh that
        # the point data (per vertex) belongs to
        import skfem

        linear = getattr(skfem, type(mesh).__name__[:-1] + "1")
        mesh = linear(mesh.p[:, : solid.n_nodes], mesh.t)
    m = to_meshio(mesh, point_data=point, cell_data=cell, encode_cell_data=False)
    if solid.dim == 2:  # VTK points have three coordinates
        m.points = np.hstack([m.points, np.zeros((m.points.shape[0], 1))])
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    m.write(path)
    return path


def contact_fields(result: StepResult, k: int) -> dict:
    """Point data of the contact pairs whose slave surface belongs to solid ``k``."""
    n = result.solids[k].n_nodes
    point = {
        "contact_pressure": np.zeros(n),
        "contact_multiplier": np.zeros(n),
        "gap": np.full(n, np.nan),
        "active": np.zeros(n),
        "slave": np.zeros(n),
        "slip": np.zeros((n, 3)),
    }
    for c in result.contact:
        if c.solid_index != k:
            continue
        # the mesh vertices among the slave nodes (a quadratic surface's middle nodes are
        # not points of the VTU mesh)
        on = c.nodes < n
        nodes = c.nodes[on]
        point["contact_pressure"][nodes] = c.pressure[on]
        point["contact_multiplier"][nodes] = c.multiplier[on]
        point["gap"][nodes] = c.gap[on]
        point["active"][nodes] = c.active[on]
        point["slave"][nodes] = 1.0
        point["slip"][nodes, : c.slip.shape[1]] = c.slip[on]
    return point


def write_vtu(result: StepResult, directory: str | Path, name: str = "step", step: int = 0):
    """Write one ``.vtu`` per solid of a converged step into ``directory`` (created when
    missing): ``{name}_{k}_{solid name}_{step:04d}.vtu`` for solid k. Returns the paths."""
    if not result.solids:
        raise ValueError("write_vtu: the result carries no solids (a StepResult of solve())")
    out = Path(directory)
    return [
        write_solid(
            out / f"{name}_{k}_{_safe(solid.name)}_{step:04d}.vtu",
            solid,
            result.displacement(k),
            contact_fields(result, k),
        )  # fmt: skip
        for k, solid in enumerate(result.solids)
    ]


def write_pvd(results: Sequence[StepResult], directory: str | Path, name: str = "step") -> Path:
    """Write every step of a history (``.vtu`` per solid and step) and the ``{name}.pvd``
    collection that lists them by load factor (ParaView: one time step per result, one
    part per solid). Returns the ``.pvd`` path."""
    out = Path(directory)
    entries = []
    for step, result in enumerate(results):
        for part, path in enumerate(write_vtu(result, out, name, step)):
            entries.append(
                f'    <DataSet timestep="{result.load_factor!r}" part="{part}" '
                f"file={quoteattr(path.name)}/>"
            )
    pvd = out / f"{name}.pvd"
    pvd.write_text(
        '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n'
        + "\n".join(entries)
        + "\n  </Collection>\n</VTKFile>\n"
    )
    return pvd


def _safe(name: str) -> str:
    """A solid's name as part of a file name."""
    return "".join(ch if ch.isalnum() or ch in "-_" else "_" for ch in name)


def mesh_to_vtu(msh: str | Path, directory: str | Path) -> Path:
    """A mesh file that meshio reads (a gmsh ``.msh``) as ``directory/<stem>.vtu``, its
    element blocks with their cell data (gmsh: the physical group of every cell)."""
    import meshio

    out = Path(directory) / (Path(msh).stem + ".vtu")
    out.parent.mkdir(parents=True, exist_ok=True)
    meshio.read(msh).write(out)
    return out
