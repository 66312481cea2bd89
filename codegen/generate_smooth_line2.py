"""Derive the pair kernel of the smoothed 2D master with sympy and emit it.

Run from the repository root::

    python -m codegen.generate_smooth_line2

``line2_pair_power_moments``
    For one slave segment ``s1 s2`` and one master segment ``m1 m2`` (current
    coordinates) with the overlap ``[xi_a, xi_b]`` and the affine master coordinate
    :math:`\\eta(\\xi) = (2\\xi - \\xi_1 - \\xi_2)/(\\xi_2 - \\xi_1)` of
    :mod:`codegen.generate_mortar_line2` (the same projection and case flags), the power
    moments

    .. math:: R_{ip} = \\tfrac{L}{2}\\int_{\\xi_a}^{\\xi_b} N_i(\\xi)\\,\\eta(\\xi)^p\\,d\\xi,
        \\qquad i = 1, 2,\\ p = 0 \\ldots 3,

    integrated exactly, and their derivatives with respect to the eight coordinates. A
    master curve that is a cubic in :math:`\\eta` on each segment,
    :math:`\\hat x(\\eta) = \\sum_k \\sum_p c_{kp}\\,\\eta^p\\,x_k`, then has the moments
    :math:`Q_{ik} = \\sum_p c_{kp} R_{ip}` (:mod:`mortar_contact.conditions.smoothing`).
"""

from __future__ import annotations

import sys
from pathlib import Path

import sympy as sp

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from codegen._emit import Kernel, render, source_hash
from codegen.generate_mortar_line2 import pair_geometry

GENERATOR = "codegen/generate_smooth_line2.py"
COMMAND = "python -m codegen.generate_smooth_line2"
ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "src" / "mortar_contact" / "conditions" / "_generated"

#: Highest power of the master coordinate (a cubic master curve per segment).
DEGREE = 3


def power_moments() -> Kernel:
    g = pair_geometry()
    L, xi1, xi2, xia, xib = g.inter
    xi = sp.Symbol("xi", real=True)
    N = [(1 - xi) / 2, (1 + xi) / 2]
    eta = (2 * xi - xi1 - xi2) / (xi2 - xi1)
    vals = [
        sp.factor(sp.integrate(sp.expand(L / 2 * N[i] * eta**p), (xi, xia, xib)))
        for i in range(2)
        for p in range(DEGREE + 1)
    ]
    val = {(r,): e for r, e in enumerate(vals)}
    return Kernel(
        name="line2_pair_power_moments",
        doc=(
            "Power moments R(i, p) = L/2 int N_i eta^p (row-major, p = 0..3) of one "
            "slave/master segment pair and their derivatives w.r.t. (s1, s2, m1, m2)."
        ),
        inputs=[("xs", g.xs), ("xm", g.xm), ("case", g.case)],
        outputs=[("val", (len(vals),), val), ("jac", (len(vals), 8), g.chain(vals))],
        steps=g.steps,
    )


def kernels() -> list[Kernel]:
    return [power_moments()]


def generate() -> dict[str, str]:
    """Return ``{filename: text}`` of the generated modules (nothing is written)."""
    here = Path(__file__)
    digest = source_hash(
        here, here.with_name("_emit.py"), here.with_name("generate_mortar_line2.py")
    )
    ks = kernels()
    return {
        "smooth_line2.py": render(ks, GENERATOR, COMMAND, digest, twin=False),
        "smooth_line2_ref.py": render(ks, GENERATOR, COMMAND, digest, twin=True),
    }


def main() -> None:
    OUT.mkdir(parents=True, exist_ok=True)
    for name, text in generate().items():
        (OUT / name).write_text(text)
        print(f"wrote {OUT / name}")


if __name__ == "__main__":
    main()
