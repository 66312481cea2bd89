"""``import mortar_contact`` stays light, and a 2D frictionless run needs only 2D kernels."""

import json
import subprocess
import sys

HEAVY = ["meshio", "matplotlib", "pyamg", "sympy", "numba"]


def modules_after(code: str) -> set[str]:
    out = subprocess.run(
        [sys.executable, "-c", code + "\nimport sys, json; print(json.dumps(sorted(sys.modules)))"],
        check=True, capture_output=True, text=True,
    ).stdout  # fmt: skip
    return set(json.loads(out.strip().splitlines()[-1]))


def test_import_is_light():
    mods = modules_after("import mortar_contact")
    for name in HEAVY:
        assert name not in mods, f"import mortar_contact imported {name}"


def test_solid_and_problem_do_not_import_meshio_pyamg_sympy():
    mods = modules_after(
        "import mortar_contact as mc, skfem\n"
        "m = skfem.MeshTri().refined(2).with_boundaries({'b': lambda x: x[1] < 1e-9})\n"
        "mc.Solid(m, E=1.0, nu=0.3).stiffness()"
    )
    for name in ["meshio", "matplotlib", "pyamg", "sympy"]:
        assert name not in mods
