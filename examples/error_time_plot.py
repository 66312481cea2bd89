"""Error against warm run time of benchmark records, one curve per series.

What it shows: how much accuracy each route buys per second, from the JSON records the
Hertz examples write (``--json``): e_L2 and e_p0 against ``time_solve_s`` on log-log
axes, one curve per file, and the same numbers as a table.

Usage::

    python examples/hertz3d.py --mesh m1.msh m2.msh --order 2 --repeat 3 --json p2.json
    python examples/hertz3d.py --mesh m1.msh m2.msh --repeat 3 --json p1.json
    python examples/error_time_plot.py "P2:p2.json" "P1:p1.json" --out docs/img/x.png

Each argument is ``LABEL:FILE``. The plot needs matplotlib (``pip install matplotlib``);
without ``--out`` only the table is printed.
"""

from __future__ import annotations

import argparse
import json


def load(series: list[str]) -> list[tuple[str, list[dict]]]:
    out = []
    for item in series:
        label, _, path = item.partition(":")
        if not path:
            raise SystemExit(f"series {item!r}: expected LABEL:FILE")
        with open(path) as f:
            recs = json.load(f)
        out.append((label, sorted(recs, key=lambda r: r["time_solve_s"])))
    return out


def table(data) -> str:
    rows = ["| series | mesh | DOFs | a/h | Newton | t_solve (s) | e_p0 | e_L2 |",
            "|---|---|---|---|---|---|---|---|"]  # fmt: skip
    for label, recs in data:
        for r in recs:
            mesh = str(r.get("mesh", r.get("level", ""))).rsplit("/", 1)[-1]
            rows.append(f"| {label} | {mesh} | {r['n_dofs']} | {r['a_over_h']:.1f} | "
                        f"{r['newton_iterations']} | {r['time_solve_s']:.2f} | "
                        f"{100 * r['e_p0']:.2f} % | {100 * r['e_L2']:.2f} % |")  # fmt: skip
    return "\n".join(rows)


def plot(data, out: str, title: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FormatStrFormatter

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    for ax, key in zip(axes, ("e_L2", "e_p0"), strict=True):
        for label, recs in data:
            t = [r["time_solve_s"] for r in recs]
            e = [100 * r[key] for r in recs]
            ax.loglog(t, e, "o-", label=label)
        ax.set_xlabel("warm solve time [s]")
        ax.set_ylabel(f"{key} [%]")
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_formatter(FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(FormatStrFormatter("%g"))
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle(title)
    fig.savefig(out, dpi=110)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("series", nargs="+", help="LABEL:FILE (a JSON list of records)")
    ap.add_argument("--out", help="PNG file of the plot")
    ap.add_argument("--title", default="error against warm solve time")
    args = ap.parse_args(argv)
    data = load(args.series)
    print(table(data))
    if args.out:
        plot(data, args.out, args.title)
        print(f"wrote {args.out}")


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
