"""Unstructured triangle meshes of the hertz2d problem at any size, made with gmsh.

What it shows: meshes of the benchmark's recipe (``benchmarks/hertz2d/SPEC.md`` section 2)
at contact-zone sizes other than the shared L0-L4, so that ``examples/hertz2d.py --mesh``
can be run on meshes that are not nested with them. gmsh (``pip install gmsh``) is needed
only to run this script; mortar_contact does not depend on it.

The recipe: the quarter disc {x >= 0, y <= R, x^2 + (y - R)^2 <= R^2} (cylinder) and the
rectangle [0, 40] x [-40, 0] (block), two separate surfaces with their own vertex at the
origin; gmsh's built-in kernel, Frontal-Delaunay (``Mesh.Algorithm = 6``), and a
``Threshold`` field on the distance r to the origin: h_c for r <= 4, growing linearly to
3.0 at r = 20. Every physical group of the SPEC is written with its fixed tag (MSH 4.1).
With gmsh 4.15.0 the node and triangle counts at the shared sizes come within 1.2 % of
those of the shared meshes (L1 and L4: the same counts; the numbering differs).

Usage::

    python examples/hertz2d_gmsh.py --h 0.1 0.05 0.04 0.02 --out meshes/
    python examples/hertz2d.py --mesh meshes/hertz2d_gmsh_h0.05.msh --repeat 3
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

R = 10.0
BLOCK = 40.0
#: the master part of the block's top edge, 0 <= x <= W_C
W_C = 0.5 * R
#: mesh-size field: h_c up to ZONE from the origin, growing linearly to HFAR at RFAR
ZONE, HFAR, RFAR = 4.0, 3.0, 20.0
#: physical groups (dimension, tag, name) of SPEC section 2
GROUPS_2D = ((1, "cylinder"), (2, "block"))
GROUPS_1D = ((11, "cyl_contact"), (12, "cyl_top"), (13, "cyl_sym"), (21, "block_contact"),
             (22, "block_top_free"), (23, "block_sym"), (24, "block_bottom"),
             (25, "block_right"))  # fmt: skip


def make_mesh(h_c: float, path: str, block_ratio: float = 1.0, order: int = 1) -> int:
    """Write the mesh of contact-zone size ``h_c`` to ``path``; returns its node count.
    ``block_ratio``: the block's contact zone takes ``block_ratio * h_c`` (a master coarser
    than the slave; each body then has its own size field, restricted to its surface)."""
    import gmsh

    gmsh.initialize()
    try:
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.model.add("hertz2d")
        g = gmsh.model.geo
        # cylinder: arc from the origin to (R, R) about (0, R), top edge, symmetry edge
        c_origin, c_centre, c_end = g.addPoint(0, 0, 0), g.addPoint(0, R, 0), g.addPoint(R, R, 0)
        arc = g.addCircleArc(c_origin, c_centre, c_end)
        top = g.addLine(c_end, c_centre)
        sym = g.addLine(c_centre, c_origin)
        cylinder = g.addPlaneSurface([g.addCurveLoop([arc, top, sym])])
        # block, with its own origin vertex: contact part, free part, right, bottom, symmetry
        b = [g.addPoint(*xy, 0) for xy in ((0, 0), (W_C, 0), (BLOCK, 0), (BLOCK, -BLOCK),
                                           (0, -BLOCK))]  # fmt: skip
        lines = [g.addLine(b[k], b[(k + 1) % 5]) for k in range(5)]
        block = g.addPlaneSurface([g.addCurveLoop(lines)])
        g.synchronize()
        field = gmsh.model.mesh.field

        def threshold(points, size):
            dist = field.add("Distance")
            field.setNumbers(dist, "PointsList", points)
            thr = field.add("Threshold")
            for name, value in (("InField", dist), ("SizeMin", size), ("SizeMax", HFAR),
                                ("DistMin", ZONE), ("DistMax", RFAR)):  # fmt: skip
                field.setNumber(thr, name, value)
            return thr

        if block_ratio == 1.0:
            field.setAsBackgroundMesh(threshold([c_origin, b[0]], h_c))
        else:
            parts = []
            for pts, size, surf, crv in (
                ([c_origin], h_c, cylinder, [arc, top, sym]),
                ([b[0]], min(block_ratio * h_c, HFAR), block, lines),
            ):
                res = field.add("Restrict")
                field.setNumber(res, "InField", threshold(pts, size))
                field.setNumbers(res, "SurfacesList", [surf])
                field.setNumbers(res, "CurvesList", crv)
                parts.append(res)
            both = field.add("Min")
            field.setNumbers(both, "FieldsList", parts)
            field.setAsBackgroundMesh(both)
        for name, value in (("Mesh.MeshSizeExtendFromBoundary", 0), ("Mesh.MeshSizeFromPoints", 0),
                            ("Mesh.MeshSizeFromCurvature", 0), ("Mesh.Algorithm", 6),
                            ("Mesh.MshFileVersion", 4.1)):  # fmt: skip
            gmsh.option.setNumber(name, value)
        surfaces = {"cylinder": [cylinder], "block": [block]}
        curves = {"cyl_contact": [arc], "cyl_top": [top], "cyl_sym": [sym],
                  "block_contact": [lines[0]], "block_top_free": [lines[1]],
                  "block_right": [lines[2]], "block_bottom": [lines[3]],
                  "block_sym": [lines[4]]}  # fmt: skip
        for tag, name in GROUPS_2D:
            gmsh.model.addPhysicalGroup(2, surfaces[name], tag, name)
        for tag, name in GROUPS_1D:
            gmsh.model.addPhysicalGroup(1, curves[name], tag, name)
        gmsh.model.mesh.generate(2)
        if order == 2:  # 6-node triangles, the edge nodes of the arc on the circle
            gmsh.model.mesh.setOrder(2)
        n_nodes = len(gmsh.model.mesh.getNodes()[0])
        gmsh.write(path)
    finally:
        gmsh.finalize()
    return n_nodes


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--h", type=float, nargs="+", default=[0.1, 0.05, 0.04, 0.02])
    ap.add_argument("--out", default=".", help="directory of the .msh files")
    ap.add_argument("--block-ratio", type=float, default=1.0,
                    help="the block's contact-zone size over the cylinder's (a coarser "
                    "master: 4 gives the coarse-master case of the smoothing study)")  # fmt: skip
    ap.add_argument("--vtu", metavar="DIR", help="also write every mesh as VTU to DIR")
    ap.add_argument(
        "--order",
        type=int,
        default=1,
        choices=[1, 2],
        help="2: second-order (6-node) triangles, curved on the cylinder",
    )
    args = ap.parse_args(argv)
    if any(not 0 < h <= HFAR for h in args.h):
        ap.error(f"--h {args.h}: every size must be in (0, {HFAR}]")
    if not args.block_ratio > 0:
        ap.error(f"--block-ratio {args.block_ratio}: must be > 0")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    records = []
    for h in args.h:
        ratio = "" if args.block_ratio == 1.0 else f"_block{args.block_ratio:g}"
        ratio += "_o2" if args.order == 2 else ""
        path = out / f"hertz2d_gmsh_h{h:g}{ratio}.msh"
        t0 = time.perf_counter()
        n = make_mesh(h, str(path), args.block_ratio, args.order)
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
