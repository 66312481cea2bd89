"""Derive the pair kernels of quadratic 3D mortar surfaces (tri6) with sympy and emit them.

Run from the repository root::

    python -m codegen.generate_mortar_quadratic3

A quadratic facet is integrated on its flat triangular pieces
(:mod:`mortar_contact.conditions.mortar_quadratic3`): the clip polygon, its cells, the
back projections and all their derivatives are those of a tri3 piece on a tri3 piece
(the pair driver templates of :mod:`codegen.generate_mortar_facet3`, instantiated here
with their compiled pieces). On a piece the parent coordinates of its facet are affine in
the piece coordinates, :math:`\\xi = c + A\\,\\xi_p`, with ``(c, A)`` of the slave piece and of
the master piece given per pair (``pmap``, 12 numbers); the point kernel evaluates the
parent facet's shape functions there:

.. math::
    M^e_{ik} = \\sum w\\,J\\,N_i N_k,\\qquad D^e_i = \\sum w\\,J\\,N_i,\\qquad
    Q_{il} = \\sum w\\,J\\,N_i\\,\\hat N_l,

with :math:`N_i = N_i(c_s + A_s\\xi_s)` and :math:`\\hat N_l = \\hat N_l(c_m + A_m\\xi_m)`.
Both back projections of a tri3 piece pair are affine, so the integrands are polynomials
of the point on the auxiliary plane; a tri6 slave needs the degree 4 rule. A linear facet
(tri3) takes part in a mixed pair as its own single piece (c = 0, A = I).
"""

from __future__ import annotations

import sys
from pathlib import Path

import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from codegen import generate_mortar_facet3 as facet3
from codegen._emit import Kernel, render, source_hash

GENERATOR = "codegen/generate_mortar_quadratic3.py"
COMMAND = "python -m codegen.generate_mortar_quadratic3"
ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "src" / "mortar_contact" / "conditions" / "_generated"

#: facet families and their node counts; pairs with at least one quadratic side
FAMILIES = {"tri3": 3, "tri6": 6}
PAIRS = [("tri6", "tri6"), ("tri6", "tri3"), ("tri3", "tri6")]


def parent_shape_functions(family: str, r, s) -> list:
    """Shape functions of a facet family in its parent coordinates (r, s): tri3
    :math:`(L_0, L_1, L_2)` with :math:`L_0 = 1 - r - s, L_1 = r, L_2 = s`; tri6 corners
    :math:`L_i (2 L_i - 1)`, middles :math:`4 L_0 L_1, 4 L_1 L_2, 4 L_2 L_0`."""
    L = [1 - r - s, r, s]
    if family == "tri3":
        return L
    if family == "tri6":
        return [L[i] * (2 * L[i] - 1) for i in range(3)] + [
            4 * L[0] * L[1], 4 * L[1] * L[2], 4 * L[2] * L[0],
        ]  # fmt: skip
    raise ValueError(f"unknown facet family {family!r}")


def point_moments_kernel(slave: str, master: str) -> Kernel:
    xi, eta, mxi, meta, w = sp.symbols("xi eta mxi meta w", real=True)
    cs = sp.symbols("cs0:2", real=True)
    As = sp.symbols("As0:4", real=True)
    cm = sp.symbols("cm0:2", real=True)
    Am = sp.symbols("Am0:4", real=True)
    r_s = cs[0] + As[0] * xi + As[1] * eta
    s_s = cs[1] + As[2] * xi + As[3] * eta
    r_m = cm[0] + Am[0] * mxi + Am[1] * meta
    s_m = cm[1] + Am[2] * mxi + Am[3] * meta
    N = parent_shape_functions(slave, r_s, s_s)
    NM = parent_shape_functions(master, r_m, s_m)
    ks, km = len(N), len(NM)
    vals = [w * N[i] * N[k] for i in range(ks) for k in range(ks)]
    vals += [w * N[i] for i in range(ks)]
    vals += [w * N[i] * NM[l] for i in range(ks) for l in range(km)]  # noqa: E741
    args = [xi, eta, mxi, meta, w]
    return Kernel(
        name=f"point_moments_{slave}_{master}_pieces",
        doc=(
            f"Increments of Me ({ks} x {ks}), De ({ks}), Q ({ks} x {km}) of a {slave} slave "
            f"/ {master} master at one point of a piece pair, w N_i N_k, w N_i, w N_i Nm_l "
            "with the parent coordinates c + A xi of both pieces (pmap: cs, As row-major, "
            "cm, Am), and their derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."
        ),
        inputs=[("q", args), ("pmap", [*cs, *As, *cm, *Am])],
        outputs=[
            ("val", (len(vals),), {(r,): e for r, e in enumerate(vals)}),
            ("dval", (len(vals), 5), facet3._jacobian_entries(vals, args)),
        ],  # fmt: skip
        pointwise=True,
    )


def kernels() -> list[Kernel]:
    leaves = [point_moments_kernel(s, m) for s, m in PAIRS]
    return leaves + [facet3.values_only(k) for k in leaves]


def drivers() -> str:
    out = []
    for s, m in PAIRS:
        ks, km = FAMILIES[s], FAMILIES[m]
        nv = ks * ks + ks + ks * km
        pair = f"{s} slave / {m} master"
        point = f"point_moments_{s}_{m}_pieces"
        # the tri3 piece drivers, with the per-pair parent maps handed to the point kernel
        # and the moment count of the parent facets
        common = {
            "ks * ks + ks + ks * Q_COLUMNS": str(nv),
            "CLIP_VERTICES": "_clip_vertices_tri3_tri3",
            "SLAVE_NODES": "3",
            "MASTER_NODES": "3",
        }
        moments = {
            "gp, gw, need, val, jac)": "gp, gw, need, pmap, val, jac)",
            "POINT_MOMENTS(q, pv, dpv)": f"{point}(q, pmap[i], pv, dpv)",
            "PLANE": "plane_tri3",
            "AFFINE": "True",
            "BACK_PROJECT_SLAVE": "_back_project_tri3",
            "BACK_PROJECT_MASTER": "_back_project_tri3",
        }
        values = {
            "gp, gw, skip, val)": "gp, gw, skip, pmap, val)",
            "POINT_MOMENTS_VAL(q, pv)": f"{point}_val(q, pmap[i], pv)",
            "PLANE_VAL": "plane_tri3_val",
            "FRAME_SLAVE": "_frame_tri3",
            "FRAME_MASTER": "_frame_tri3",
            "POINT_SLAVE": "_point_tri3",
            "POINT_MASTER": "_point_tri3",
        }
        out += [
            facet3._instantiate(
                facet3._pair_moments_template, f"pair_moments_{s}_{m}_pieces",
                {**moments, **common},
                f"Moments Me, De, Q of the {pair} piece pairs with need[i] (val: (n, {nv})) "
                "and their derivatives w.r.t. the 18 coordinates of the two tri3 pieces "
                "(jac: (n, nv, 18)); pmap (n, 12): the pieces' parent maps; other rows "
                "untouched.", nogil=True,
            ),
            facet3._instantiate(
                facet3._pair_values_template, f"pair_values_{s}_{m}_pieces",
                {**values, **common},
                f"Moments Me, De, Q of the {pair} piece pairs with skip[i] False (val: "
                f"(n, {nv}); other rows untouched), without derivatives.", nogil=True,
            ),
        ]  # fmt: skip
    return "\n\n".join(out)


def _imports() -> tuple[str, ...]:
    names = ["_fan", "cell_jacobian", "cell_jacobian_val", "plane_tri3", "plane_tri3_val",
             "_back_project_tri3", "_frame_tri3", "_point_tri3",
             "_clip_vertices_tri3_tri3"]  # fmt: skip
    body = "".join(f"    {n},\n" for n in names)
    return (
        "import numpy as np",
        "",
        "from mortar_contact.conditions._generated.mortar_facet3 import (  # noqa: F401",
        body.rstrip("\n"),
        ")",
    )


def generate() -> dict[str, str]:
    """Return ``{filename: text}`` of the generated modules (nothing is written)."""
    here = Path(__file__)
    digest = source_hash(here, here.with_name("_emit.py"),
                         here.with_name("generate_mortar_facet3.py"))  # fmt: skip
    ks = kernels()
    return {
        "mortar_quadratic3.py": render(
            ks, GENERATOR, COMMAND, digest, twin=False, extra=drivers(), imports=_imports()
        ),  # fmt: skip
        "mortar_quadratic3_ref.py": render(ks, GENERATOR, COMMAND, digest, twin=True),
    }


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for name, text in generate().items():
        (OUT / name).write_text(text)
        print(f"wrote {OUT / name}")


if __name__ == "__main__":
    main()
