"""A small 2D frictionless run compiles only the narrow phase of the search (its mortar
kernels, assembly and ordering run in NumPy), imports no 3D kernel module, and a new
process loads it from the numba cache instead of compiling again; a larger 2D interface
takes the compiled kernels, which equal the NumPy ones."""

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

SCRIPT = """
import json, time
t0 = time.perf_counter()
from tests.test_patch import make_problem
pr, _, _ = make_problem(False)
pr.solve()
t1 = time.perf_counter()
import sys
modules = sorted(n for n in sys.modules if n.startswith("mortar_contact"))
kernels = {}
for name, mod in list(sys.modules.items()):
    if name.startswith("mortar_contact"):
        for n in vars(mod):
            f = getattr(mod, n)
            if hasattr(f, "stats") and hasattr(f, "signatures"):
                kernels[n] = f
out = {n: [sum(f.stats.cache_hits.values()), sum(f.stats.cache_misses.values()),
           len(f.signatures)] for n, f in kernels.items()}
print(json.dumps(dict(kernels=out, modules=modules, time=t1 - t0)))
"""


def _run(cache_dir):
    env = dict(os.environ, NUMBA_CACHE_DIR=str(cache_dir), PYTHONPATH=str(ROOT))
    out = subprocess.run([sys.executable, "-c", SCRIPT], env=env, cwd=ROOT, check=True,
                         capture_output=True, text=True).stdout  # fmt: skip
    return json.loads(out.strip().splitlines()[-1])


def test_second_process_loads_kernels_from_cache(tmp_path):
    first = _run(tmp_path)
    second = _run(tmp_path)
    used = {"_narrow"}
    compiled = {n for n, (_, _, nsig) in first["kernels"].items() if nsig > 0}
    assert compiled == used  # nothing else is compiled by a small 2D frictionless run
    assert not [m for m in first["modules"] if "3" in m.rsplit(".", 1)[-1]]  # no 3D module
    # nor the frictional route (its solver and the tangential operators) nor finite
    # strain (the hyperelastic kernels, its step control) nor the smoothed master
    left_out = (
        "solvers.friction",
        "solvers.ncp",
        "solvers.friction_systems",
        "conditions.tangential",
        "hyperelasticity",
        "solvers.finite_strain",
        "conditions.smoothing",
        "conditions._generated.smooth_line2_ref",
    )
    for module in left_out:
        assert f"mortar_contact.{module}" not in first["modules"]
    for name in used:
        hits, misses, nsig = first["kernels"][name]
        assert misses == 1 and hits == 0 and nsig == 1  # compiled once, one signature
        hits, misses, nsig = second["kernels"][name]
        assert hits == 1 and misses == 0  # loaded from the cache
    print(f"first process {first['time']:.2f} s (compile), second {second['time']:.2f} s (cache)")


SCRIPT_3D = """
import json, sys
if sys.argv[2] == "p2":
    from tests.test_quadratic3d import p2_patch
    p2_patch(2, 3, sys.argv[1]).solve()
else:
    from tests.test_patch3d import solve
    solve("tet", "tet", 2, 3, geometry=sys.argv[1])
modules = sorted(n for n in sys.modules if n.startswith("mortar_contact"))
compiled = []
for name, mod in list(sys.modules.items()):
    if name.startswith("mortar_contact"):
        for n in vars(mod):
            f = getattr(mod, n)
            if hasattr(f, "signatures") and f.signatures:
                compiled.append(n)
print(json.dumps(dict(compiled=sorted(set(compiled)), modules=modules)))
"""


def _run_3d(cache_dir, geometry: str, order: str = "p1") -> dict:
    """Run SCRIPT_3D in a fresh process; ``cache_dir`` None: the package's own numba cache
    (the kernels it compiles are then there for the tests that follow)."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    if cache_dir is not None:
        env["NUMBA_CACHE_DIR"] = str(cache_dir)
    out = subprocess.run([sys.executable, "-c", SCRIPT_3D, geometry, order], env=env, cwd=ROOT,
                         check=True, capture_output=True, text=True).stdout  # fmt: skip
    return json.loads(out.strip().splitlines()[-1])


def test_tri_only_3d_run_compiles_no_quad_kernel():
    # the geometrically linear default needs the values of the mortar operators alone,
    # which a small interface computes in NumPy: no pair kernel and no compiled assembly.
    # (The package's own cache: a kernel loaded from it has its signature as one compiled
    # in the process, and the kernels compiled here serve the tests that follow.)
    linear = _run_3d(None, "reference")
    assert not [k for k in linear["compiled"] if k.startswith(("pair_", "point_moments"))]
    assert "_assemble" not in linear["compiled"]
    assert "dual_coefficients" not in linear["compiled"]
    assert "_segment" in linear["compiled"]
    # the current kinematics take the derivatives from the compiled kernels
    current = _run_3d(None, "current")
    assert "pair_moments_tri3_tri3" in current["compiled"]
    assert "_assemble" in current["compiled"]
    for rec in (linear, current):
        assert not [k for k in rec["compiled"] if "quad4" in k]
        assert not [k for k in rec["compiled"] if k.startswith("line2")]  # nor a 2D kernel
        # nor anything of the quadratic surfaces (tri6 pieces, their kernels)
        for module in ("surface_quadratic3", "conditions.mortar_quadratic3",
                       "conditions._generated.mortar_quadratic3",
                       "conditions._generated.mortar_quadratic3_quad"):  # fmt: skip
            assert f"mortar_contact.{module}" not in rec["modules"]
        assert not [k for k in rec["compiled"] if "pieces" in k or "tri6" in k]


def test_p2_tet_run_compiles_no_quadrilateral_kernel():
    """P2 tetrahedra take the tri6 kernels and leave the quad8 / quad9 module unread."""
    rec = _run_3d(None, "current", "p2")
    assert "pair_moments_tri6_tri6_pieces" in rec["compiled"]
    assert "mortar_contact.conditions._generated.mortar_quadratic3_quad" not in rec["modules"]
    assert not [k for k in rec["compiled"] if "quad" in k]


def test_compiled_2d_path_equals_the_numpy_one(monkeypatch):
    """Above the NumPy sizes the same 2D patch runs on the compiled mortar kernels, the
    compiled assembly and the compiled ordering, and gives the same solution."""
    import numpy as np

    from mortar_contact.conditions import operators
    from mortar_contact.solvers import ordering
    from tests.test_patch import make_problem

    pr, _, _ = make_problem(False)
    u_numpy = pr.solve().u
    monkeypatch.setattr(operators, "NUMPY_MAX_PAIRS", 0)
    monkeypatch.setattr(ordering, "NUMPY_MAX_VERTICES", 0)
    pr, _, _ = make_problem(False)
    r = pr.solve()
    np.testing.assert_allclose(r.u, u_numpy, rtol=0, atol=1e-13 * np.abs(u_numpy).max())
    from mortar_contact.conditions._generated import mortar_line2 as gen

    assert gen.line2_pair_moments.signatures and operators._assemble.signatures
