"""``import mortar_contact`` stays light, and a 2D frictionless run needs only 2D kernels."""

import json
import subprocess
import sys

HEAVY = ["meshio", "matplotlib", "tqdm", "pyamg", "sympy", "numba"]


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


def test_the_solvers_take_the_discrete_system_and_never_import_the_problem():
    """Data flows down the layers: every module of mortar_contact.solvers imports without
    mortar_contact.problem, and a step solved on the problem's DiscreteSystem alone is the
    problem's step."""
    import pkgutil

    import numpy as np

    import mortar_contact as mc
    import mortar_contact.solvers as solvers
    from mortar_contact.system import DiscreteSystem

    names = [f"mortar_contact.solvers.{m.name}" for m in pkgutil.iter_modules(solvers.__path__)]
    mods = modules_after("\n".join(f"import {n}" for n in names))
    assert "mortar_contact.problem" not in mods
    from examples import hertz2d
    from mortar_contact.solvers.newton import solve_step

    cyl, block = mc.meshing.hertz2d_meshes(0.25)
    pr, _, _ = hertz2d.build_problem(cyl, block, "alm")
    ref = pr.solve()
    again, _, _ = hertz2d.build_problem(cyl, block, "alm")
    assert isinstance(again.system, DiscreteSystem)
    again.stiffness()
    r = solve_step(again.system, 1.0)
    np.testing.assert_array_equal(r.u, ref.u)
    np.testing.assert_array_equal(r.multipliers[0], ref.multipliers[0])
