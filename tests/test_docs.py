"""The documentation builds without a warning, its how-to recipes run and print what the
page says, and the narrated example executes as a notebook."""

import contextlib
import io
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
DOCS = ROOT / "docs"


def test_docs_build_without_warnings(tmp_path):
    pytest.importorskip("sphinx")
    pytest.importorskip("myst_parser")
    pytest.importorskip("jupytext")
    out = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "--keep-going", "-b", "html", "-q",
         "-d", str(tmp_path / "doctrees"), str(DOCS), str(tmp_path / "html")],
        capture_output=True, text=True,
    )  # fmt: skip
    assert out.returncode == 0, out.stderr[-3000:]
    for page in ("index", "howto", "theory", "api", "benchmarks", "_generated/getting_started"):
        assert (tmp_path / "html" / f"{page}.html").exists()
    api = (tmp_path / "html" / "api.html").read_text()
    for name in ("ContactProblem", "ContactPair", "NewtonSettings", "contact_profile"):
        assert name in api


def howto_blocks() -> list[str]:
    return re.findall(r"```python\n(.*?)```", (DOCS / "howto.md").read_text(), re.S)


def test_howto_recipes_run_and_give_what_the_page_states(tmp_path, monkeypatch):
    pytest.importorskip("matplotlib")
    monkeypatch.chdir(tmp_path)
    ns: dict = {}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        for k, block in enumerate(howto_blocks()):
            exec(compile(block, f"docs/howto.md block {k}", "exec"), ns)  # noqa: S102
    printed = out.getvalue()
    import logging

    import matplotlib.pyplot as plt

    logging.getLogger("mortar_contact.problem").setLevel(logging.NOTSET)
    plt.close("all")
    alm, mpc, pen, hertz_p0 = ns["alm"], ns["mpc"], ns["pen"], ns["hertz_p0"]
    # frictionless: ALM within 0.5 % of Hertz, MPC = ALM to round-off, the stiff penalty
    # within 1e-3
    assert abs(alm.pressure.max() / hertz_p0(alm) - 1) < 5e-3
    assert np.abs(mpc.pressure - alm.pressure).max() < 1e-10 * alm.pressure.max()
    assert np.abs(pen.pressure - alm.pressure).max() < 1e-3 * alm.pressure.max()
    # adaptive: from the second step on fewer iterations than the fixed parameter, same u
    fixed, adapted = ns["fixed"], ns["adapted"]
    assert sum(s.newton_iterations for s in adapted[1:]) < sum(
        s.newton_iterations for s in fixed[1:]
    )
    du = np.abs(fixed[-1].u - adapted[-1].u).max()
    assert du < 1e-8 * np.abs(fixed[-1].u).max()
    # load history: ratios below 0.25 and 0.5
    f = [s.contact[0].normal_force for s in ns["steps"]]
    assert 0.15 < f[0] / f[-1] < 0.25 and 0.4 < f[1] / f[-1] < 0.5
    # friction in gross slip: |Fx| = mu Fy
    fx, fy = ns["last"].resultant
    assert abs(abs(fx) / fy - 0.3) < 1e-8
    # finite strain within 1 % of linear at this approach; P2 within 0.5 % of Hertz
    assert abs(ns["finite"].normal_force / alm.normal_force - 1) < 1e-2
    assert abs(ns["p2"].pressure.max() / hertz_p0(ns["p2"]) - 1) < 5e-3
    # 3D on AMG
    assert ns["result"].linear_solver == "amg"
    # axisymmetric: within 5 % of Hertz's p0 on this coarse mesh
    assert abs(ns["sphere"].pressure.max() / ns["p0"] - 1) < 5e-2
    # the tied column: uniform strain, top displacement -2 (1 - nu^2) / E
    uy = ns["uy_top"]
    np.testing.assert_allclose(uy, -2 * (1 - 0.3**2) / 1e3, rtol=1e-10)
    assert "2 VTU files" in printed


def test_getting_started_executes_as_a_notebook(tmp_path):
    jupytext = pytest.importorskip("jupytext")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("ipykernel")
    nb = jupytext.read(ROOT / "examples" / "getting_started.py")
    assert sum(c.cell_type == "markdown" for c in nb.cells) >= 5
    client = nbclient.NotebookClient(nb, timeout=300, kernel_name="python3",
                                     resources={"metadata": {"path": str(tmp_path)}})  # fmt: skip
    client.execute()
    text = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code"
                   for o in c.get("outputs", []))  # fmt: skip
    m = re.search(r"e_p0 = ([0-9.]+) %, e_L2 = ([0-9.]+) %", text)
    assert m, text[-2000:]
    assert float(m.group(1)) < 0.5 and float(m.group(2)) < 5.0
    assert (tmp_path / "getting_started.png").exists()


def test_every_example_opens_as_a_notebook_that_runs_its_defaults(monkeypatch):
    """Each example script is a jupytext percent notebook whose last cell calls main()
    with the script's arguments, which are none inside a Jupyter kernel."""
    jupytext = pytest.importorskip("jupytext")
    from examples import cli

    scripts = sorted(p for p in (ROOT / "examples").glob("*.py")
                     if p.name not in ("__init__.py", "cli.py"))  # fmt: skip
    assert len(scripts) >= 20
    for path in scripts:
        nb = jupytext.read(path)
        code = [c.source for c in nb.cells if c.cell_type == "code"]
        assert len(code) >= 2, path.name
        if path.name != "getting_started.py":
            assert "main(script_arguments())" in code[-1], path.name
    import types

    monkeypatch.setattr(sys, "argv", ["hertz2d.py", "--levels", "1"])
    assert cli.script_arguments() == ["--levels", "1"]  # (IPython not running here)
    shell = types.SimpleNamespace(config={"IPKernelApp": {}})
    fake = types.SimpleNamespace(get_ipython=lambda: shell)
    monkeypatch.setitem(sys.modules, "IPython", fake)
    assert cli.script_arguments() == []
    shell.config = {}  # a terminal IPython session keeps the command line
    assert cli.script_arguments() == ["--levels", "1"]


def test_a_benchmark_script_runs_as_a_notebook(tmp_path):
    """cylinders2d.py (a command-line script that imports its neighbours) executes as a
    notebook from the examples folder and prints its table with its default levels."""
    jupytext = pytest.importorskip("jupytext")
    nbclient = pytest.importorskip("nbclient")
    pytest.importorskip("ipykernel")
    nb = jupytext.read(ROOT / "examples" / "cylinders2d.py")
    where = {"metadata": {"path": str(ROOT / "examples")}}
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources=where).execute()
    text = "".join(o.get("text", "") for c in nb.cells if c.cell_type == "code"
                   for o in c.get("outputs", []))  # fmt: skip
    assert "0.0625" in text and "%" in text, text[-1500:]
