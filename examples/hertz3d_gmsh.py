"""Unstructured tetrahedral meshes of the hertz3d problem, made with gmsh.

What it shows: the input that ``examples/hertz3d.py --mesh`` reads, on meshes without the
regular pattern of the built-in ones. gmsh (``pip install gmsh``) is needed only to run
this script; mortar_contact does not depend on it.

The geometry is that of hertz3d: the quarter of the lower half sphere (R = 10, centre
(0, 0, R)) and the block [0, 40] x [0, 40] x [-40, 0], two separate volumes that touch at
the origin. The block's top face is split into the master patch [0, P] x [0, P]
(``block_contact``, P = ``--patch``) and the rest (``block_top_free``). The mesh size is a
gmsh ``Threshold`` field on the distance r to the origin: h_c for r <= ``--zone``, growing
linearly to ``--hfar`` at r = ``--rfar``; the block's zone size is ``--master-ratio`` h_c
(Frontal-Delaunay surfaces, Delaunay volumes, gmsh's optimiser on). Every physical group
that hertz3d reads is written (MSH 4.1).

Usage::

    python examples/hertz3d_gmsh.py --h 0.125 0.1 0.07 --out meshes/
    python examples/hertz3d_gmsh.py --h 0.1 --master-ratio 0.5 --out meshes/  # finer block
    python examples/hertz3d.py --mesh meshes/hertz3d_gmsh_h0.1.msh --repeat 3
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

R = 10.0
BLOCK = 40.0
#: mesh-size field: h_c up to ZONE from the origin, growing linearly to HFAR at RFAR;
#: master patch [0, PATCH]^2
ZONE, HFAR, RFAR, PATCH = 1.6, 3.0, 12.0, 5.0
#: physical surfaces of each body, as hertz3d reads them
SPHERE_GROUPS = ("sph_contact", "sph_top", "sph_symx", "sph_symy")
BLOCK_GROUPS = ("block_contact", "block_top_free", "block_symx", "block_symy", "block_bottom",
                "block_sides")  # fmt: skip


def _classify(gmsh, faces, patch: float, tol: float = 1e-6) -> dict[str, list[int]]:
    """Physical group of every boundary surface, from its bounding box."""
    out: dict[str, list[int]] = {}
    for body, tags in faces.items():
        for t in tags:
            x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(2, t)
            if body == "sphere":
                if x1 - x0 < tol:
                    name = "sph_symx"
                elif y1 - y0 < tol:
                    name = "sph_symy"
                elif z1 - z0 < tol:
                    name = "sph_top"
                else:
                    name = "sph_contact"
            elif z1 - z0 < tol and abs(z0) < tol:
                inside = x1 <= patch + tol and y1 <= patch + tol
                name = "block_contact" if inside else "block_top_free"
            elif z1 - z0 < tol:
                name = "block_bottom"
            elif x1 - x0 < tol and abs(x0) < tol:
                name = "block_symx"
            elif y1 - y0 < tol and abs(y0) < tol:
                name = "block_symy"
            else:
                name = "block_sides"
            out.setdefault(name, []).append(t)
    return out


def make_mesh(h_c: float, path: str, zone: float = ZONE, hfar: float = HFAR,
              rfar: float = RFAR, patch: float = PATCH,
              master_ratio: float = 1.0, order: int = 1) -> int:  # fmt: skip
    """Write the mesh of contact-zone size ``h_c`` to ``path``; returns its node count.
    The block (master) gets ``master_ratio`` times the sphere's contact-zone size;
    ``order`` 2 writes 10-node tetrahedra whose edge nodes gmsh places on the geometry
    (the sphere's surface on the sphere)."""
    import gmsh

    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        occ = gmsh.model.occ
        sphere = occ.addSphere(0.0, 0.0, R, R)
        quarter = occ.addBox(0.0, 0.0, 0.0, R, R, R)
        occ.intersect([(3, sphere)], [(3, quarter)])
        block = occ.addBox(0.0, 0.0, -BLOCK, BLOCK, BLOCK, BLOCK)
        occ.fragment([(3, block)], [(2, occ.addRectangle(0.0, 0.0, 0.0, patch, patch))])
        origin = occ.addPoint(0.0, 0.0, 0.0)
        occ.synchronize()
        volumes = {"sphere": [], "block": []}
        for _, t in gmsh.model.getEntities(3):
            z = occ.getCenterOfMass(3, t)[2]
            volumes["sphere" if z > 0.0 else "block"].append(t)
        faces = {
            body: [t for d, t in gmsh.model.getBoundary([(3, v) for v in tags], oriented=False)
                   if d == 2]
            for body, tags in volumes.items()
        }  # fmt: skip
        groups = _classify(gmsh, faces, patch)
        for name, tags in volumes.items():
            gmsh.model.setPhysicalName(3, gmsh.model.addPhysicalGroup(3, tags), name)
        for name in SPHERE_GROUPS + BLOCK_GROUPS:
            if name not in groups:
                raise RuntimeError(f"no surface found for the physical group {name!r}")
            gmsh.model.setPhysicalName(2, gmsh.model.addPhysicalGroup(2, groups[name]), name)
        field = gmsh.model.mesh.field
        field.add("Distance", 1)
        field.setNumbers(1, "PointsList", [origin])
        # one size threshold per body (zone size h_c on the sphere, master_ratio h_c on
        # the block), each restricted to its volume with its boundary; their minimum
        restricted = []
        for k, (body, factor) in enumerate((("sphere", 1.0), ("block", master_ratio))):
            th, rs = 2 + 2 * k, 3 + 2 * k
            field.add("Threshold", th)
            field.setNumber(th, "InField", 1)
            field.setNumber(th, "SizeMin", factor * h_c)
            field.setNumber(th, "SizeMax", hfar)
            field.setNumber(th, "DistMin", zone)
            field.setNumber(th, "DistMax", rfar)
            field.add("Restrict", rs)
            field.setNumber(rs, "InField", th)
            field.setNumbers(rs, "VolumesList", volumes[body])
            field.setNumbers(rs, "SurfacesList", faces[body])
            restricted.append(rs)
        field.add("Min", 6)
        field.setNumbers(6, "FieldsList", restricted)
        field.setAsBackgroundMesh(6)
        for option, value in (("Mesh.MeshSizeExtendFromBoundary", 0),
                              ("Mesh.MeshSizeFromPoints", 0),
                              ("Mesh.MeshSizeFromCurvature", 0), ("Mesh.Algorithm", 6),
                              ("Mesh.Algorithm3D", 1), ("Mesh.Optimize", 1),
                              ("Mesh.MshFileVersion", 4.1)):  # fmt: skip
            gmsh.option.setNumber(option, value)
        gmsh.model.mesh.generate(3)
        if order == 2:
            gmsh.model.mesh.setOrder(2)
        gmsh.write(path)
        return len(gmsh.model.mesh.getNodes()[0])
    finally:
        gmsh.finalize()


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--h", type=float, nargs="+", default=[0.125, 0.1, 0.07])
    ap.add_argument("--out", default=".", help="directory of the .msh files")
    ap.add_argument("--vtu", metavar="DIR", help="also write every mesh as VTU to DIR")
    ap.add_argument("--zone", type=float, default=ZONE, help="radius of the h_c zone")
    ap.add_argument("--hfar", type=float, default=HFAR, help="far-field cell size")
    ap.add_argument("--rfar", type=float, default=RFAR, help="radius where hfar is reached")
    ap.add_argument("--patch", type=float, default=PATCH, help="edge of the master patch")
    ap.add_argument("--master-ratio", type=float, default=1.0,
                    help="block zone size / sphere zone size (below 1: finer master)")  # fmt: skip
    ap.add_argument(
        "--order",
        type=int,
        default=1,
        choices=[1, 2],
        help="2: second-order (10-node) tetrahedra, curved on the sphere",
    )
    args = ap.parse_args(argv)
    for name, value in (("--zone", args.zone), ("--hfar", args.hfar), ("--patch", args.patch),
                        ("--master-ratio", args.master_ratio)):  # fmt: skip
        if not value > 0:
            ap.error(f"{name} {value}: must be > 0")
    if not args.rfar > args.zone:
        ap.error(f"--rfar {args.rfar}: must exceed --zone {args.zone}")
    if any(not h > 0 for h in args.h):
        ap.error(f"--h {args.h}: every size must be > 0")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    records = []
    for h in args.h:
        tag = "" if args.master_ratio == 1.0 else f"_m{args.master_ratio:g}"
        tag += "_o2" if args.order == 2 else ""
        path = out / f"hertz3d_gmsh_h{h:g}{tag}.msh"
        t0 = time.perf_counter()
        n = make_mesh(h, str(path), args.zone, args.hfar, args.rfar, args.patch,
                      args.master_ratio, args.order)  # fmt: skip
        records.append(dict(h_c=h, path=str(path), n_nodes=n, time_s=time.perf_counter() - t0))
        print(f"{path}: {n} nodes, {records[-1]['time_s']:.1f} s")
        if args.vtu:
            from mortar_contact.io import mesh_to_vtu

            print(f"wrote {mesh_to_vtu(path, args.vtu)}")
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
