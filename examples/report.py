"""Error against run time of every route: the benchmark page ``docs/benchmarks.md``.

What it shows: each benchmark over its mesh levels and methods, one fresh process per row,
with the Newton iterations, the first-call and the warm wall time (median of
``--repeat`` warm solves), the peak resident memory and the errors; a log-log plot of
error against warm time, one curve per benchmark and method; and the table of the stiff
and extreme cases (``examples/extreme.py``).

Rows:

* ``hertz2d``: the shared meshes ``hertz2d_L1..L3`` (``--full``: and L4), ALM, penalty and
  MPC. Errors against the Hertz formula (``e_p0``, ``e_L2``, ``e_a``, as in
  ``examples/hertz2d.py``) and against the converged solution of the same finite problem
  (``e_L2_ref``, ``e_p0_ref``): the overkill pressure stored in
  ``docs/data/hertz2d_reference.json`` by ``examples/hertz2d_truth.py --write-reference``,
  sampled at the slave nodes (the square-root law at its edge).
* ``hertz3d``: the quarter model on the built-in tetrahedra, levels 1 and 2 (``--full``:
  and 3), ALM, penalty and MPC; errors against Hertz.
* ``cattaneo2d``: Coulomb friction (mu = 0.2) on the shared meshes L1 and L2 (``--full``:
  and L3): push, then five sliding steps; the pressure errors and those of the tangential
  traction (``e_q_L2``) and of the stick radius (``e_c``) against Cattaneo–Mindlin.
* ``ironing2d``: finite strain with friction (mu = 0.3) on the shared ``ironing2d_L1``
  (``--full``: and L2), 220 steps, one run after a two-step warm-up; its error is the
  SPEC's oscillation of the normal force (``Fy_osc``) and ``|Fx/Fy| - mu``.
* ``hertz_axisym``: the hertz3d sphere as a body of revolution, built-in levels 4 and 5
  (``--full``: and 6), ALM and MPC; errors against the 3D Hertz solution.
* ``tying_elasticity``: a column cut into two non-matching hexahedral parts and tied by
  dual mortar, n = 6 and 8 cells (``--full``: and 10); the tip displacement against the
  uncut column of twice the finer size, beside the mesh error of the uncut coarse column.

Usage::

    python examples/report.py                  # the default set, about 6 minutes
    python examples/report.py --full           # adds the finest levels
    python examples/report.py --only hertz2d --out /tmp/page.md --plot /tmp/page.png

The shared meshes are read from ``--benchmarks`` (default ``../shared/benchmarks`` beside
the repository); rows whose meshes are missing are listed as skipped.
"""

from __future__ import annotations

import argparse
import contextlib
import datetime
import io
import json
import multiprocessing as mp
import os
import platform
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

if "OPENBLAS_NUM_THREADS" not in os.environ:
    os.environ["OPENBLAS_NUM_THREADS"] = "1"  # as in every example (docs/usage.md, "Threads")

#: this file's folder (the working folder in a notebook, which has no __file__)
HERE = Path(__file__).resolve().parent if "__file__" in globals() else Path.cwd()
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

#: the measure each benchmark plots against the warm time
PLOTTED = {"hertz2d": "e_L2", "hertz3d": "e_L2", "cattaneo2d": "e_q_L2", "ironing2d": "Fy_osc",
           "hertz_axisym": "e_p0", "tying_elasticity": "e_tip"}  # fmt: skip


@dataclass
class Row:
    """One row of the report: a benchmark, a method and a mesh (a shared file or a level)."""

    benchmark: str
    method: str
    mesh: str
    level: str
    repeat: int = 3
    extra: dict = field(default_factory=dict)


#: contact-zone cell size of the built-in hertz2d mesh standing in for a shared level
#: (``--builtin``)
BUILTIN_H2 = {1: 0.25, 2: 0.125, 3: 0.0625, 4: 0.03125}


def rows(benchmarks: Path | None, full: bool, repeat: int) -> list[Row]:
    """The rows of the default (or ``full``) report; ``benchmarks`` None: the built-in
    meshes in place of the shared files (levels named ``b1``, ``b2``, ...)."""
    out = []

    def source(bench: str, level: int) -> tuple[str, str]:
        if benchmarks is None:
            return "", f"b{level}"
        return str(benchmarks / bench / f"{bench}_L{level}.msh"), f"L{level}"

    for level in (1, 2, 3, 4) if full else (1, 2, 3):
        for method in ("alm", "penalty", "mpc"):
            out.append(Row("hertz2d", method, *source("hertz2d", level), repeat))
    for level in (1, 2, 3) if full else (1, 2):
        for method in ("alm", "penalty", "mpc"):
            out.append(Row("hertz3d", method, "", f"{level}", repeat))
    for level in (1, 2, 3) if full else (1, 2):
        out.append(Row("cattaneo2d", "alm", *source("hertz2d", level), repeat, dict(mu=0.2)))
    for level in (1, 2) if full else (1,):
        out.append(Row("ironing2d", "alm", *source("ironing2d", level), 1, dict(mu=0.3)))
    for level in (4, 5, 6) if full else (4, 5):
        for method in ("alm", "mpc"):
            out.append(Row("hertz_axisym", method, "", f"{level}", repeat))
    for n in (6, 8, 10) if full else (6, 8):
        out.append(Row("tying_elasticity", "mortar tie", "", f"n{n}", repeat))
    return out


def _builtin_level(row: Row) -> int:
    return int(row.level.lstrip("Lb"))


# --- one row, in a fresh process ----------------------------------------------------------
def _status_mb(key: str) -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith(key):
            return float(line.split()[1]) / 1024
    return float("nan")


def _quiet():
    """Silence the examples' own prints (meshio's blank line, progress lines)."""
    return contextlib.redirect_stdout(io.StringIO())


def run_hertz2d(row: Row) -> dict:
    import hertz2d
    import hertz2d_truth

    with _quiet():
        mesh = row.mesh or BUILTIN_H2[_builtin_level(row)]
        rec = hertz2d.run_case(hertz2d._loader(mesh), row.method, row.repeat, profile=True)
    import numpy as np

    truth, breaks, _ = hertz2d_truth.load_reference()
    x, w, p = (np.asarray(rec.pop(k)) for k in ("slave_x", "slave_w", "slave_p"))
    cmp = hertz2d_truth.compare(dict(x=x, w=w, p=p), truth, breaks, rec["a"], rec["p0"])
    rec["e_L2_ref"] = cmp["e_L2_vs_truth"]
    # against the reference made nodal by its dual coefficients: the multiplier of an
    # exact dual-mortar solution on this mesh
    from hertz2d_floor import nodal_projection

    dual = nodal_projection(x, truth, breaks, True)
    sel = x <= 1.5 * rec["a"]
    rec["e_L2_ref_dual"] = float(np.sqrt(np.sum(w[sel] * (p[sel] - dual[sel]) ** 2)
                                         / np.sum(w[sel] * dual[sel] ** 2)))  # fmt: skip
    rec["e_p0_ref"] = abs(float(p.max()) - truth(0.0)) / truth(0.0)
    return rec


def run_hertz3d(row: Row) -> dict:
    import hertz3d

    with _quiet():
        return hertz3d.run_case(hertz3d._loader((hertz3d.LEVELS[int(row.level)], "tet")),
                                row.method, row.repeat)  # fmt: skip


def run_cattaneo2d(row: Row) -> dict:
    import cattaneo2d

    mu = row.extra["mu"]
    with _quiet():
        mesh = row.mesh or BUILTIN_H2[_builtin_level(row)]
        rec, _ = cattaneo2d.run_case(mesh, mu, 0.048 * mu / 0.2, row.repeat, None, str(mesh))
    rec["newton_iterations"] = sum(rec["newton_iterations"])
    return rec


def run_ironing2d(row: Row) -> dict:
    import ironing2d

    mu = row.extra["mu"]
    t0 = time.perf_counter()
    with _quiet():
        mesh, level = row.mesh or None, _builtin_level(row)
        ironing2d.run(mesh, level, mu, 2 * ironing2d.DT, verbose=False)  # two steps: JIT
        t_first = time.perf_counter() - t0
        rec = ironing2d.run(mesh, level, mu, row.extra.get("t_end", ironing2d.T_END),
                            verbose=False)  # fmt: skip
    rec["time_first_s"] = t_first
    rec["time_solve_s"] = rec["time_total_s"]
    rec["newton_iterations"] = int(sum(rec["newton_iterations"]))
    if "ratio_Fx_Fy" in rec:  # (a history that ends before the sliding window has none)
        rec["ratio_error"] = abs(abs(rec["ratio_Fx_Fy"]) - mu)
    return rec


def run_hertz_axisym(row: Row) -> dict:
    import hertz_axisym

    with _quiet():
        return hertz_axisym.run_level(int(row.level), row.method, row.repeat)


def run_tying_elasticity(row: Row) -> dict:
    import tying_elasticity

    with _quiet():
        rec = tying_elasticity.run(int(row.level.lstrip("n")), row.repeat)
    rec["time_conforming_over_tied"] = rec["time_conforming_s"] / rec["time_solve_s"]
    return rec


RUNNERS = {"hertz2d": run_hertz2d, "hertz3d": run_hertz3d, "cattaneo2d": run_cattaneo2d,
           "ironing2d": run_ironing2d, "hertz_axisym": run_hertz_axisym,
           "tying_elasticity": run_tying_elasticity}  # fmt: skip
#: the columns of the record a row keeps (beside the timings and memory)
KEEP = ("n_dofs", "newton_iterations", "converged", "time_first_s", "time_solve_s",
        "e_p0", "e_L2", "e_a", "e_L2_ref", "e_L2_ref_dual", "e_p0_ref", "e_c", "e_q_L2", "n_steps",
        "Fy_osc", "ratio_Fx_Fy", "ratio_error", "steps_converged", "e_a_fit", "e_tip",
        "e_tip_mesh", "time_conforming_s", "n_dofs_conforming")  # fmt: skip


def _child(row: Row, queue) -> None:
    import numpy  # noqa: F401  (the baseline: the interpreter and the stack imported)
    import scipy.sparse  # noqa: F401
    import skfem  # noqa: F401

    import mortar_contact  # noqa: F401

    base = _status_mb("VmRSS")
    try:
        rec = RUNNERS[row.benchmark](row)
        out = {k: rec[k] for k in KEEP if k in rec}
        out.update(peak_memory_mb=_status_mb("VmHWM"), base_memory_mb=base, error="")
    except Exception as exc:  # the row reports it; the report goes on
        out = dict(error=f"{type(exc).__name__}: {str(exc).splitlines()[0][:200]}")
    queue.put(out)


def run_row(row: Row) -> dict:
    """One row in a fresh (spawned) process: its record with the row's fields."""
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=_child, args=(row, queue))
    t0 = time.perf_counter()
    proc.start()
    out = _result_of(proc, queue)
    out.update(benchmark=row.benchmark, method=row.method, level=row.level,
               repeat=row.repeat, wall_s=time.perf_counter() - t0)  # fmt: skip
    return out


def _result_of(proc, queue):
    """What the child put on ``queue``; when it ended without (killed, out of memory), a
    record that says so."""
    import queue as queues

    while True:
        try:
            out = queue.get(timeout=2.0)
            break
        except queues.Empty:
            if not proc.is_alive():
                out = dict(error=f"the process ended with exit code {proc.exitcode} and no "
                                 "result (killed, e.g. out of memory)")  # fmt: skip
                break
    proc.join()
    return out


def run_extreme() -> tuple[list[dict], float]:
    """The extreme suite in a fresh process: its records and wall time."""
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=_extreme_child, args=(queue,))
    t0 = time.perf_counter()
    proc.start()
    recs = _result_of(proc, queue)
    if isinstance(recs, dict):  # the suite's process died: one row that says so
        recs = [dict(group="extreme", case="the whole suite", converged=False,
                     outcome=recs["error"], warnings=0)]  # fmt: skip
    return recs, time.perf_counter() - t0


def _extreme_child(queue) -> None:
    import extreme

    with _quiet():
        recs = extreme.main([])
    queue.put([{k: v for k, v in r.items() if not k.startswith("_")} for r in recs])


# --- the page -------------------------------------------------------------------------
def machine() -> str:
    """CPU model, cores, memory, Python and the versions of the stack."""
    import numba
    import numpy
    import scipy
    import skfem

    cpu = platform.processor() or "unknown CPU"
    with contextlib.suppress(OSError):
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    mem = ""
    with contextlib.suppress(OSError, ValueError, IndexError):
        kb = float(Path("/proc/meminfo").read_text().split()[1])
        mem = f", {kb / 1024**2:.0f} GB"
    return (f"{cpu}, {os.cpu_count()} cores{mem}; Python {platform.python_version()}, "
            f"numpy {numpy.__version__}, scipy {scipy.__version__}, scikit-fem "
            f"{skfem.__version__}, numba {numba.__version__}; "
            f"OPENBLAS_NUM_THREADS={os.environ.get('OPENBLAS_NUM_THREADS')}")  # fmt: skip


def _pct(rec: dict, key: str) -> str:
    v = rec.get(key)
    return "—" if v is None else f"{100 * v:.2f} %"


def _s(rec: dict, key: str) -> str:
    v = rec.get(key)
    if v is None:
        return "—"
    return f"{v:.3f}" if v < 1 else f"{v:.2f}" if v < 10 else f"{v:.1f}"


def _mb(rec: dict) -> str:
    v = rec.get("peak_memory_mb")
    return "—" if v is None else f"{v:.0f}"


COLUMNS = {
    "hertz2d": (("e_p0", "e_p0"), ("e_L2", "e_L2"), ("e_a", "e_a"),
                ("e_L2_ref", "e_L2 vs ref."), ("e_L2_ref_dual", "e_L2 vs ref. (dual)"),
                ("e_p0_ref", "e_p0 vs ref.")),
    "hertz3d": (("e_p0", "e_p0"), ("e_L2", "e_L2"), ("e_a", "e_a")),
    "cattaneo2d": (("e_p0", "e_p0"), ("e_L2", "e_L2"), ("e_q_L2", "e_q_L2"), ("e_c", "e_c")),
    "ironing2d": (("Fy_osc", "Fy_osc"), ("ratio_error", "\\|Fx/Fy\\| − μ")),
    "hertz_axisym": (("e_p0", "e_p0"), ("e_L2", "e_L2"), ("e_a", "e_a"), ("e_a_fit", "e_a_fit")),
    "tying_elasticity": (("e_tip", "e_tip"), ("e_tip_mesh", "e_tip of the uncut mesh")),
}  # fmt: skip

TITLES = {
    "hertz2d": "Hertz cylinder on a block (2D, plane strain, shared meshes)",
    "hertz3d": "Hertz sphere on a block (3D quarter model, built-in tetrahedra)",
    "cattaneo2d": "Cattaneo–Mindlin (2D, Coulomb friction μ = 0.2, shared hertz2d meshes)",
    "ironing2d": "Ironing (2D, Neo-Hookean, Coulomb friction μ = 0.3, shared meshes, 220 steps)",
    "hertz_axisym": "Axisymmetric Hertz (the hertz3d sphere in the r–z plane, built-in levels)",
    "tying_elasticity": "Tied elasticity (a column cut in two non-matching hexahedral parts)",
}


def table(records: list[dict], benchmark: str) -> str:
    cols = COLUMNS[benchmark]
    head = ["level", "DOFs", "method", "Newton", "first call (s)", "warm (s)",
            "peak memory (MiB)"] + [c[1] for c in cols]  # fmt: skip
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in records:
        if r["benchmark"] != benchmark:
            continue
        if r["error"]:
            lines.append(f"| {r['level']} | — | {r['method']} | {r['error']} |"
                         + " |" * (len(head) - 4))  # fmt: skip
            continue
        cells = [r["level"], str(r.get("n_dofs", "—")), r["method"],
                 str(r.get("newton_iterations", "—")), _s(r, "time_first_s"),
                 _s(r, "time_solve_s"), _mb(r)] + [_pct(r, c[0]) for c in cols]  # fmt: skip
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def extreme_table(recs: list[dict]) -> str:
    lines = ["| group | case | outcome | Newton | warnings | errors |", "|---|---|---|---|---|---|"]
    from extreme import error_text

    for r in recs:
        err = error_text(r)
        outcome = "converged" if r["converged"] else r["outcome"].replace("|", "\\|")
        its = r.get("newton_iterations", "—")
        lines.append(f"| {r['group']} | {r['case']} | {outcome} | {its} | {r['warnings']} | "
                     f"{err or '—'} |")  # fmt: skip
    return "\n".join(lines)


def plot(records: list[dict], path: Path) -> None:
    """Error against warm time, log-log, one curve per benchmark and method; hertz2d also
    against the converged reference (dashed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    markers = {"alm": "o", "penalty": "s", "mpc": "^"}
    for bench, key in PLOTTED.items():
        for method in dict.fromkeys(r["method"] for r in records if r["benchmark"] == bench):
            pts = [(r["time_solve_s"], r[key]) for r in records
                   if r["benchmark"] == bench and r["method"] == method and not r["error"]
                   and r.get(key)]  # fmt: skip
            if not pts:
                continue
            t, e = zip(*sorted(pts), strict=True)
            (line,) = ax.loglog(t, e, marker=markers.get(method, "D"),
                                label=f"{bench} {method} {key}")  # fmt: skip
            if bench == "hertz2d":
                ref = [(r["time_solve_s"], r["e_L2_ref"]) for r in records
                       if r["benchmark"] == bench and r["method"] == method
                       and not r["error"]]  # fmt: skip
                t, e = zip(*sorted(ref), strict=True)
                ax.loglog(t, e, ls="--", marker=markers[method], color=line.get_color(),
                          label=f"{bench} {method} e_L2 vs reference")  # fmt: skip
    ax.set_xlabel("warm wall time (s)")
    ax.set_ylabel("relative error")
    ax.grid(True, which="both", alpha=0.3)
    if ax.lines:
        ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=110)
    plt.close(fig)


PAGE = """# Benchmarks

This page is written by `{command}`: every number on it comes from that command, run on
{date} on this machine: {machine}. The whole run took {total:.0f} s. The measures, the
meshes and the studies behind them are described in [studies.md](studies.md).

Each row runs in a fresh process. *First call* is the first solve of that process (it
includes loading the cached numba kernels, or compiling them when the cache is cold);
*warm* is the median of {repeat} further solves of the same mesh, from the problem's
set-up to convergence (for the load histories, every step). *Peak memory* is the peak
resident memory of the process (the interpreter with numpy, scipy, scikit-fem and
mortar_contact imported, about {base:.0f} MiB, included). Errors are relative; each
section defines its own. The machine is shared: read times as ±30 %.

![error against warm run time]({plot})

*Error against warm run time.* Solid: against the analytic solution (Hertz, Cattaneo–
Mindlin; for ironing the SPEC's oscillation measure). Dashed: the hertz2d pressure against
the converged solution of the same finite problem.
"""

SECTIONS = {
    "hertz2d": """`e_p0`, `e_L2`, `e_a`: the nodal multiplier pressure against the Hertz
half-space formula (SPEC section 4). `e_L2 vs ref.` and `e_p0 vs ref.`: the same pressure
against the converged pressure of the same finite problem, which the Hertz formula is not
(a/R = 0.13, a 40 × 40 block): the reference is the ALM solution on the built-in mesh of
contact size {ref_h} ({ref_dofs} DOFs), stored in `docs/data/hertz2d_reference.json` by
`{ref_command}`. `e_L2 vs ref.` samples it at the slave nodes (with the square-root law
fitted at its edge), the measure of `e_L2` with the converged pressure in place of Hertz's;
`e_L2 vs ref. (dual)` makes it nodal by its dual coefficients ∫p ψ_i / ∫N_i, the
multiplier an exact dual-mortar solution would have on the mesh. Both `e_L2` and the
sampled measure are floored by the nodal representation of the square-root edge
(studies.md, "The contact edge dominates e_L2"); the dual one is not, and falls with the
mesh size once the edge is resolved.""",
    "hertz3d": """Errors against Hertz, measured as in 2D on the slave nodes
(`examples/hertz3d.py`).""",
    "cattaneo2d": """`e_q_L2`: the tangential multiplier against the Cattaneo–Mindlin
traction over |x| ≤ 1.5a, normalised by μp; `e_c`: the stick radius, in a
(`examples/cattaneo2d.py`). Newton: the iterations of all six steps.""",
    "hertz_axisym": """The sphere of `examples/hertz3d.py` as a body of revolution
(`mc.Solid(..., axisymmetric=True)`), on the built-in 2D meshes of contact size
0.25 / 2^(level − 1); errors against the 3D Hertz solution of the total force
(`examples/hertz_axisym.py`; `e_a_fit` reads the edge from the square root through the last
two loaded nodes).""",
    "tying_elasticity": """A column under a lateral load, cut at mid-height into two
hexahedral parts of n and n + 2 cells across, tied by dual mortar (`mc.tying`), against
the uncut column of twice the finer size (`examples/tying_elasticity.py`): `e_tip` the
lateral tip displacement of the tied column, `e_tip of the uncut mesh` that of an uncut
column of the coarser part's size (the mesh error the tie should not exceed). *Warm*: the
tied solve (assembly, tie, elimination, sparse solve); DOFs: the tied system's; the peak
memory includes the reference solves of the uncut columns in the same process.""",
    "ironing2d": """One run of the 220 steps after a two-step warm-up in the same
process (*first call*: the warm-up). Newton: all steps. `Fy_osc`: the spread of Fy about
its quadratic fit over t ∈ [3, 10], over |mean Fy| (SPEC); `|Fx/Fy| − μ`: the mean
friction ratio of the sliding window against μ.""",
}


def page(records, extreme, args, total, plot_rel, reference) -> str:
    cmd = " ".join(["python examples/report.py", *args.argv])
    bases = [r["base_memory_mb"] for r in records if r.get("base_memory_mb")]
    out = [PAGE.format(command=cmd, date=datetime.date.today().isoformat(), machine=machine(),
                       total=total, repeat=args.repeat, plot=plot_rel,
                       base=statistics.median(bases) if bases else float("nan"))]  # fmt: skip
    for bench in COLUMNS:
        if not any(r["benchmark"] == bench for r in records):
            continue
        text = SECTIONS[bench].format(ref_h=reference.get("reference_h"),
                                      ref_dofs=reference.get("n_dofs"),
                                      ref_command=reference.get("command"))  # fmt: skip
        out.append(f"## {TITLES[bench]}\n\n{text}\n\n{table(records, bench)}\n")
    if extreme is not None:
        recs, seconds = extreme
        out.append(
            "## Stiff and extreme cases (`examples/extreme.py`)\n\n"
            f"Every case converges or stops with a specific error ({seconds:.0f} s). "
            "The cases are defined in `examples/extreme.py`; `e_p0` against the Hertz "
            "p0 of the computed force, `e_ref` against the same problem posed another way "
            "(units), `e_patch` the patch test's displacement error, `dP_ref` the force "
            "against the base case.\n\n" + extreme_table(recs) + "\n"
        )
    return "\n".join(out)


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--full", action="store_true", help="add the finest levels")
    ap.add_argument("--repeat", type=int, default=3, help="warm solves per row (median)")
    ap.add_argument("--only", nargs="+", choices=sorted(RUNNERS), help="these benchmarks")
    ap.add_argument("--no-extreme", action="store_true", help="leave out the extreme table")
    ap.add_argument("--levels", nargs="+", help="only these levels (L1, 2, b1, ...)")
    ap.add_argument(
        "--benchmarks",
        default=str(ROOT.parent / "shared" / "benchmarks"),
        help="the folder of the shared meshes (hertz2d/, ironing2d/)",
    )
    ap.add_argument(
        "--builtin", action="store_true", help="the built-in meshes in place of the shared files"
    )
    ap.add_argument("--t-end", type=float, help="ironing: end the history here (SPEC: 11)")
    ap.add_argument("--out", default=str(ROOT / "docs" / "benchmarks.md"))
    ap.add_argument("--plot", default=str(ROOT / "docs" / "img" / "error_time.png"))
    ap.add_argument("--json", help="also write the records to this file")
    args = ap.parse_args(argv)
    args.argv = list(sys.argv[1:] if argv is None else argv)
    if args.repeat < 1:
        ap.error(f"--repeat {args.repeat}: must be at least 1")
    t0 = time.perf_counter()
    selected = [r for r in rows(None if args.builtin else Path(args.benchmarks), args.full,
                                args.repeat)
                if (not args.only or r.benchmark in args.only)
                and (not args.levels or r.level in args.levels)]  # fmt: skip
    for r in selected:
        if r.benchmark == "ironing2d" and args.t_end is not None:
            r.extra["t_end"] = args.t_end
    records = []
    for row in selected:
        if row.mesh and not Path(row.mesh).exists():
            print(f"skipped {row.benchmark} {row.level}: no {row.mesh}")
            continue
        rec = run_row(row)
        records.append(rec)
        status = rec["error"] or (f"{rec.get('newton_iterations', '—')} its, warm "
                                  f"{rec.get('time_solve_s', 0):.3f} s, "
                                  f"{PLOTTED[row.benchmark]} "
                                  f"{100 * rec.get(PLOTTED[row.benchmark], 0):.3f} %")  # fmt: skip
        print(f"{row.benchmark:>10} {row.level:>3} {row.method:>8}: {status} "
              f"({rec['wall_s']:.0f} s)", flush=True)  # fmt: skip
    extreme = None if args.no_extreme else run_extreme()
    if extreme is not None:
        print(f"extreme: {len(extreme[0])} cases ({extreme[1]:.0f} s)")
    import hertz2d_truth

    reference = json.loads(hertz2d_truth.REFERENCE.read_text())
    reference.pop("x"), reference.pop("p")
    out, png = Path(args.out), Path(args.plot)
    plot(records, png)
    rel = os.path.relpath(png, out.parent)
    out.write_text(page(records, extreme, args, time.perf_counter() - t0, rel, reference))
    print(f"wrote {out} and {png} ({time.perf_counter() - t0:.0f} s)")
    if args.json:
        Path(args.json).write_text(json.dumps(records, indent=1))
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
