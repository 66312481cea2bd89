"""Derive the pair kernel of quadratic (line3) 2D mortar contact with sympy and emit it.

Run from the repository root::

    python -m codegen.generate_mortar_line3

A line3 facet (corners :math:`a, b`, middle node :math:`c`) is integrated on its two
straight pieces :math:`(a, c)` and :math:`(c, b)` (the segment-wise integration of Puso and
Popp: the linear segmentation on the pieces, the quadratic shape functions evaluated
exactly on each). For one slave piece and one master piece, with the overlap and the
affine master coordinate :math:`\\eta(\\xi)` of :mod:`codegen.generate_mortar_line2` (the
same projection and case flags), the kernel gives the moments

.. math:: S_{ab} = \\tfrac{L}{2}\\int_{\\xi_a}^{\\xi_b} \\xi^a\\,\\eta(\\xi)^b\\,d\\xi,
          \\qquad a = 0 \\ldots 4,\\ b = 0 \\ldots 2,

integrated exactly, and their derivatives with respect to the eight piece coordinates.
Every line3 moment (:math:`\\int N_i N_k`, :math:`\\int N_i`, :math:`\\int N_i \\hat N_l` over
the parent coordinates, which are affine in the piece coordinates) is a fixed combination
of them (:mod:`mortar_contact.conditions.mortar_line3`).
"""

from __future__ import annotations

import sys
from pathlib import Path

import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from codegen._emit import Kernel, render, source_hash
from codegen.generate_mortar_line2 import pair_geometry

GENERATOR = "codegen/generate_mortar_line3.py"
COMMAND = "python -m codegen.generate_mortar_line3"
ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "src" / "mortar_contact" / "conditions" / "_generated"

#: Highest powers of the slave and master piece coordinates (quadratic shape functions:
#: N_i N_k of degree 4 in xi, N_i Nm_l of degree 2 in each).
SLAVE_DEGREE, MASTER_DEGREE = 4, 2


def bipower_moments() -> Kernel:
    g = pair_geometry()
    L, xi1, xi2, xia, xib = g.inter
    xi = sp.Symbol("xi", real=True)
    eta = (2 * xi - xi1 - xi2) / (xi2 - xi1)
    vals = [
        sp.factor(sp.integrate(sp.expand(L / 2 * xi**a * eta**b), (xi, xia, xib)))
        for a in range(SLAVE_DEGREE + 1)
        for b in range(MASTER_DEGREE + 1)
    ]
    return Kernel(
        name="line2_pair_bipower_moments",
        doc=(
            "Moments S(a, b) = L/2 int xi^a eta^b (row-major, a = 0..4, b = 0..2) of one "
            "slave/master piece pair and their derivatives w.r.t. (s1, s2, m1, m2)."
        ),
        inputs=[("xs", g.xs), ("xm", g.xm), ("case", g.case)],
        outputs=[
            ("val", (len(vals),), {(r,): e for r, e in enumerate(vals)}),
            ("jac", (len(vals), 8), g.chain(vals)),
        ],  # fmt: skip
        steps=g.steps,
    )


def kernels() -> list[Kernel]:
    return [bipower_moments()]


def generate() -> dict[str, str]:
    """Return ``{filename: text}`` of the generated modules (nothing is written)."""
    here = Path(__file__)
    digest = source_hash(here, here.with_name("_emit.py"),
                         here.with_name("generate_mortar_line2.py"))  # fmt: skip
    ks = kernels()
    return {
        "mortar_line3.py": render(ks, GENERATOR, COMMAND, digest, twin=False),
        "mortar_line3_ref.py": render(ks, GENERATOR, COMMAND, digest, twin=True),
    }


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for name, text in generate().items():
        (OUT / name).write_text(text)
        print(f"wrote {OUT / name}")


if __name__ == "__main__":
    main()
