"""Emit numba kernels and their NumPy reference twins from sympy expressions.

A kernel is a list of input arrays (each of shape ``(n, k)``, unpacked into scalar symbols),
an ordered list of intermediate assignments, and output arrays (each of shape ``(n, ...)``)
filled from expressions. The emitter runs one common-subexpression elimination over all
expressions of a kernel and prints the same statement list twice:

* a ``@numba.njit(cache=True)`` function that loops over the ``n`` rows and writes into
  preallocated output arrays (the production kernel; a *pointwise* kernel instead takes
  one row, 1D inputs, and fills outputs of exactly ``shape``, to be called from other
  numba code), and
* a vectorised NumPy function that evaluates the same statements on whole columns and
  returns freshly allocated outputs (the reference twin the tests compare against).
"""

from __future__ import annotations

import hashlib
import itertools
from dataclasses import dataclass, field
from pathlib import Path

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter


@dataclass
class Kernel:
    """One generated kernel.

    ``inputs``: ``(name, [symbols])`` per input array; column ``k`` of the array is
    ``symbols[k]``. ``steps``: ``(symbol, expression)`` assignments, in order.
    ``outputs``: ``(name, shape, {index_tuple: expression})``; missing entries are zero.
    """

    name: str
    doc: str
    inputs: list[tuple[str, list[sp.Symbol]]]
    outputs: list[tuple[str, tuple[int, ...], dict[tuple[int, ...], sp.Expr]]]
    steps: list[tuple[sp.Symbol, sp.Expr]] = field(default_factory=list)
    pointwise: bool = False


def _statements(kernel: Kernel):
    """CSE over steps and outputs; return (assignments, output assignments)."""
    exprs = [e for _, e in kernel.steps]
    keys = []
    for name, _shape, entries in kernel.outputs:
        for idx in sorted(entries):
            keys.append((name, idx))
            exprs.append(entries[idx])
    tmp = sp.numbered_symbols("t")
    repl, reduced = sp.cse(exprs, symbols=tmp, order="canonical")
    nsteps = len(kernel.steps)
    # Steps are kept as named assignments so that later expressions can refer to them.
    assigns = list(repl)
    for (sym, _), red in zip(kernel.steps, reduced[:nsteps], strict=True):
        assigns.append((sym, red))
    outs = list(zip(keys, reduced[nsteps:], strict=True))
    return _dependency_order(assigns), outs


def _dependency_order(assigns):
    """Order assignments so that every symbol is assigned before it is read (stable)."""
    targets = {sym for sym, _ in assigns}
    pending = list(assigns)
    done: set = set()
    ordered = []
    while pending:
        for k, (sym, e) in enumerate(pending):
            if all(s in done for s in sp.sympify(e).free_symbols if s in targets):
                ordered.append((sym, e))
                done.add(sym)
                del pending[k]
                break
        else:
            raise ValueError("cyclic assignments in generated kernel")
    return ordered


def _fmt(printer, expr) -> str:
    return printer.doprint(sp.sympify(expr))


def _emit_numba(kernel: Kernel, assigns, outs) -> str:
    pr = PythonCodePrinter({"fully_qualified_modules": True})
    args = [n for n, _ in kernel.inputs] + [n for n, _, _ in kernel.outputs]
    lines = ["@numba.njit(cache=True)", f"def {kernel.name}({', '.join(args)}):"]
    lines.append(f'    """{kernel.doc}"""')
    if kernel.pointwise:
        ind, row = "    ", ""
    else:
        first = kernel.inputs[0][0]
        lines.append(f"    for i in range({first}.shape[0]):")
        ind, row = "        ", "i, "
    for name, syms in kernel.inputs:
        for k, s in enumerate(syms):
            lines.append(f"{ind}{s} = {name}[{row}{k}]")
    for sym, e in assigns:
        lines.append(f"{ind}{sym} = {_fmt(pr, e)}")
    written = {(name, idx) for (name, idx), _ in outs}
    for name, shape, _ in kernel.outputs:
        for idx in itertools.product(*[range(s) for s in shape]):
            if kernel.pointwise and (name, idx) in written:
                continue
            lines.append(f"{ind}{name}[{row}{', '.join(map(str, idx))}] = 0.0")
    for (name, idx), e in outs:
        lines.append(f"{ind}{name}[{row}{', '.join(map(str, idx))}] = {_fmt(pr, e)}")
    return "\n".join(lines) + "\n"


def _emit_numpy(kernel: Kernel, assigns, outs) -> str:
    pr = NumPyPrinter({"fully_qualified_modules": True})
    args = [n for n, _ in kernel.inputs]
    lines = [f"def {kernel.name}({', '.join(args)}):"]
    lines.append(f'    """{kernel.doc} (NumPy reference twin; returns the outputs)."""')
    first = kernel.inputs[0][0]
    lines.append(f"    n_rows = {first}.shape[0]")
    for name, syms in kernel.inputs:
        for k, s in enumerate(syms):
            lines.append(f"    {s} = {name}[:, {k}]")
    for sym, e in assigns:
        lines.append(f"    {sym} = {_fmt(pr, e)}")
    for name, shape, _ in kernel.outputs:
        lines.append(f"    {name} = numpy.zeros((n_rows, {', '.join(map(str, shape))}))")
    for (name, idx), e in outs:
        lines.append(f"    {name}[:, {', '.join(map(str, idx))}] = {_fmt(pr, e)}")
    names = ", ".join(n for n, _, _ in kernel.outputs)
    lines.append(f"    return {names}")
    return "\n".join(lines) + "\n"


def source_hash(*paths: Path) -> str:
    """SHA-256 (first 16 hex digits) of the generator sources."""
    h = hashlib.sha256()
    for p in paths:
        h.update(Path(p).read_bytes())
    return h.hexdigest()[:16]


def render(
    kernels: list[Kernel],
    generator: str,
    command: str,
    digest: str,
    twin: bool,
    extra: str = "",
    imports: tuple[str, ...] = (),
) -> str:
    """Module text: header, imports, every kernel (numba, or the NumPy twin), then
    ``extra`` source (numba drivers composed from the kernels)."""
    kind = "NumPy reference twins" if twin else "numba kernels"
    head = [
        f'"""Generated {kind}: DO NOT EDIT.',
        "",
        f"Generator: {generator}",
        f"Command: {command}",
        f"sympy: {sp.__version__}",
        f"Generator source hash: {digest}",
        '"""',
        "",
        "# fmt: off",
        "import math  # noqa: F401" if not twin else "",
        "",
        "import numpy" if twin else "import numba",
        *imports,
        "",
        "",
    ]
    body = []
    for k in kernels:
        assigns, outs = _statements(k)
        body.append((_emit_numpy if twin else _emit_numba)(k, assigns, outs))
    if extra:
        body.append(extra)
    return "\n".join(line for line in head if line is not None) + "\n\n".join(body)
