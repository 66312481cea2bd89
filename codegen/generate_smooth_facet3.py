"""Derive the pair kernels of the smoothed 3D master with sympy and emit them.

Run from the repository root::

    python -m codegen.generate_smooth_facet3

The smoothed master facet is a quadratic patch over the master coordinates
:math:`\\xi_m = (\\xi, \\eta)` of the faceted facet
(:mod:`mortar_contact.conditions.smoothing3d`), a combination of the monomials

.. math:: P = (1, \\xi, \\eta, \\xi^2, \\xi\\eta, \\eta^2) \\ \\text{(tri3)},\\qquad
          P = (1, \\xi, \\eta, \\xi^2, \\xi\\eta, \\eta^2, \\xi^2\\eta, \\xi\\eta^2)
          \\ \\text{(quad4, the serendipity span)},

so its mortar moments need the power moments

.. math:: R_{ip} = \\sum_{\\text{cells}}\\sum_g w_g J_c\\,N_i(\\xi_s)\\,P_p(\\xi_m)

beside :math:`M_e` and :math:`D_e`, on the same clip polygons, cells, back projections and
derivatives as the faceted moments of :mod:`codegen.generate_mortar_facet3` (whose pair
driver templates are instantiated here with the power-moment point kernel, and whose
compiled pieces the emitted module imports). The quadrature is the faceted one's degree 4
rule: exact for the tri3 integrands (degree 3) and, as for the faceted quad moments, for
the polynomial part of the quad4 ones.
"""

from __future__ import annotations

import sys
from pathlib import Path

import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from codegen import generate_mortar_facet3 as facet3
from codegen._emit import Kernel, render, source_hash

GENERATOR = "codegen/generate_smooth_facet3.py"
COMMAND = "python -m codegen.generate_smooth_facet3"
ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "src" / "mortar_contact" / "conditions" / "_generated"


def powers(master: str, xi, eta) -> list:
    """The monomials of the quadratic patch on a ``master`` facet."""
    p = [sp.Integer(1), xi, eta, xi**2, xi * eta, eta**2]
    if master == "quad4":
        p += [xi**2 * eta, xi * eta**2]
    return p


def point_power_moments_kernel(slave: str, master: str) -> Kernel:
    (xi, eta), N = facet3.shape_functions(slave)
    mxi, meta = sp.symbols("mxi meta", real=True)
    P = powers(master, mxi, meta)
    w = sp.Symbol("w", real=True)
    ks = len(N)
    vals = [w * N[i] * N[k] for i in range(ks) for k in range(ks)]
    vals += [w * N[i] for i in range(ks)]
    vals += [w * N[i] * p for i in range(ks) for p in P]
    args = [xi, eta, mxi, meta, w]
    return Kernel(
        name=f"point_power_moments_{slave}_{master}",
        doc=(
            f"Increments of Me (ks x ks), De (ks), R (ks x {len(P)}) at one point of a "
            f"{slave} slave / {master} master pair, w N_i N_k, w N_i, w N_i P_p, and their "
            "derivatives w.r.t. (xi_s, eta_s, xi_m, eta_m, w)."
        ),
        inputs=[("q", args)],
        outputs=[
            ("val", (len(vals),), {(r,): e for r, e in enumerate(vals)}),
            ("dval", (len(vals), 5), facet3._jacobian_entries(vals, args)),
        ],  # fmt: skip
        pointwise=True,
    )


def kernels() -> list[Kernel]:
    leaves = [point_power_moments_kernel(s, m) for s in facet3.FACETS for m in facet3.FACETS]
    return leaves + [facet3.values_only(k) for k in leaves]


def drivers() -> str:
    out = []
    for s, ks in facet3.FACETS.items():
        for m, km in facet3.FACETS.items():
            pair = f"{s} slave / {m} master"
            n_p = len(powers(m, *sp.symbols("a b")))
            common = {
                "CLIP_VERTICES": f"_clip_vertices_{s}_{m}",
                "SLAVE_NODES": str(ks),
                "MASTER_NODES": str(km),
                "Q_COLUMNS": str(n_p),
            }
            moments = {
                "PLANE": f"plane_{s}",
                "AFFINE": str(ks == km == 3),
                "POINT_MOMENTS": f"point_power_moments_{s}_{m}",
                "BACK_PROJECT_SLAVE": f"_back_project_{s}",
                "BACK_PROJECT_MASTER": f"_back_project_{m}",
            }
            values = {
                "PLANE_VAL": f"plane_{s}_val",
                "POINT_MOMENTS_VAL": f"point_power_moments_{s}_{m}_val",
                "FRAME_SLAVE": f"_frame_{s}",
                "FRAME_MASTER": f"_frame_{m}",
                "POINT_SLAVE": f"_point_{s}",
                "POINT_MASTER": f"_point_{m}",
            }
            out += [
                facet3._instantiate(
                    facet3._pair_moments_template, f"pair_power_moments_{s}_{m}",
                    {**common, **moments},
                    f"Moments Me, De and the power moments R of the {pair} pairs with "
                    "need[i] (val: (n, nv)) and their derivatives w.r.t. the 3 (ks + km) "
                    "facet coordinates (jac: (n, nv, nc)); other rows untouched.", nogil=True,
                ),
                facet3._instantiate(
                    facet3._pair_values_template, f"pair_power_values_{s}_{m}",
                    {**common, **values},
                    f"Moments Me, De, R of the {pair} pairs with skip[i] False (val: "
                    "(n, nv); other rows untouched), without derivatives.", nogil=True,
                ),
            ]  # fmt: skip
    return "\n\n".join(out)


def _imports() -> tuple[str, ...]:
    names = ["_fan", "cell_jacobian", "cell_jacobian_val"]
    for f in facet3.FACETS:
        names += [f"plane_{f}", f"plane_{f}_val", f"_back_project_{f}", f"_frame_{f}",
                  f"_point_{f}"]  # fmt: skip
        names += [f"_clip_vertices_{f}_{m}" for m in facet3.FACETS]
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
        "smooth_facet3.py": render(
            ks, GENERATOR, COMMAND, digest, twin=False, extra=drivers(), imports=_imports()
        ),  # fmt: skip
    }


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for name, text in generate().items():
        (OUT / name).write_text(text)
        print(f"wrote {OUT / name}")


if __name__ == "__main__":
    main()
