"""Plots users draw after every contact run (matplotlib, the ``plot`` extra).

- :func:`contact_profile`: the pressure and the gap along the slave surface of one pair,
  with an analytic pressure beside them;
- :func:`force_history`: the contact force of one pair against the pseudo-time;
- :func:`convergence_history`: the relative residual of every Newton iteration, one curve
  per step.

Each takes results (:class:`~mortar_contact.results.StepResult`,
:class:`~mortar_contact.results.ContactResult`) and an optional matplotlib ``Axes`` and
returns the axes it drew on; nothing here is imported by ``import mortar_contact``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from mortar_contact.errors import ContactInputError
from mortar_contact.results import ContactResult, StepResult


def _axes(ax):
    """``ax``, or the axes of a new figure."""
    if ax is not None:
        return ax
    try:
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise ContactInputError(
            "mortar_contact.plot needs matplotlib; install it with "
            "pip install 'mortar_contact[plot]'"
        ) from exc
    return plt.subplots()[1]


def _check_axis(name: str, axis: int, dim: int) -> None:
    if not isinstance(axis, int | np.integer) or not 0 <= axis < dim:
        raise ContactInputError(f"{name}: axis = {axis!r}: must be an integer in [0, {dim})")


def contact_profile(
    contact: ContactResult,
    analytic: Callable[[np.ndarray], np.ndarray] | None = None,
    *,
    axis: int = 0,
    ax: Any = None,
    gap: bool = True,
    label: str = "mortar",
) -> Any:
    """The nodal pressure :math:`p_j` of ``contact`` against the slave nodes' coordinate
    ``axis`` (reference position :math:`X_j`), sorted along it, with ``analytic(s)`` (a
    pressure of the coordinate) as a line over the same range, and, when ``gap`` is true,
    the nodal gap :math:`\\tilde g_j / D_{jj}` on a second axis to the right.

    In 3D pass the nodes of one section: ``contact_profile(c, axis=0)`` draws every slave
    node, so a profile through the centre is clearest when the section is selected first
    (for instance a result restricted with :func:`section`)."""
    dim = contact.X.shape[1]
    _check_axis("contact_profile", axis, dim)
    ax = _axes(ax)
    s = contact.X[:, axis]
    order = np.argsort(s, kind="stable")
    ax.plot(s[order], contact.pressure[order], "o-", ms=3, label=f"{label} pressure")
    if analytic is not None:
        fine = np.linspace(s.min(), s.max(), 400)
        ax.plot(fine, analytic(fine), "k--", label="analytic pressure")
    ax.set_xlabel("xyz"[axis] if dim <= 3 else f"x{axis}")
    ax.set_ylabel("contact pressure")
    ax.set_title(f"pair {contact.slave} / {contact.master}")
    handles, labels = ax.get_legend_handles_labels()
    if gap:
        g = contact.gap[order]
        right = ax.twinx()
        right.plot(s[order], g, "s:", ms=2, color="tab:red", label="gap")
        right.set_ylabel("gap")
        h2, l2 = right.get_legend_handles_labels()
        handles, labels = handles + h2, labels + l2
    ax.legend(handles, labels, loc="best")
    return ax


def section(contact: ContactResult, axis: int, value: float = 0.0, tol: float | None = None):
    """The slave nodes of ``contact`` whose reference coordinate ``axis`` lies within
    ``tol`` of ``value`` (default: half the smallest nonzero node spacing along that axis),
    as a :class:`ContactResult` of those nodes only (for a 3D profile through a plane)."""
    dim = contact.X.shape[1]
    _check_axis("section", axis, dim)
    c = contact.X[:, axis]
    if tol is None:
        spacing = np.diff(np.unique(np.round(c, 12)))
        scale = max(float(np.abs(contact.X).max()), 1e-300)
        tol = 0.5 * spacing[spacing > 0].min() if np.any(spacing > 0) else 1e-9 * scale
    keep = np.flatnonzero(np.abs(c - value) <= tol)
    if keep.size == 0:
        raise ContactInputError(
            f"section: no slave node of pair {contact.slave}/{contact.master} has "
            f"coordinate {axis} within {tol:.3g} of {value:.6g} "
            f"(the nodes span [{c.min():.6g}, {c.max():.6g}])"
        )
    fields = {}
    n = contact.X.shape[0]
    for name, value_ in vars(contact).items():
        if isinstance(value_, np.ndarray) and value_.shape[:1] == (n,) and name != "facets":
            fields[name] = value_[keep]
        else:
            fields[name] = value_
    fields["facets"] = np.zeros((0, contact.facets.shape[1]), dtype=contact.facets.dtype)
    fields["facet_coverage"] = np.zeros(0)
    return ContactResult(**fields)


def force_history(
    results: Sequence[StepResult],
    pair: int = 0,
    *,
    component: int | None = None,
    ax: Any = None,
    reference: tuple[Sequence[float], Sequence[float]] | None = None,
    label: str = "contact force",
) -> Any:
    """The contact force of ``pair`` at every step of ``results`` against the step's
    pseudo-time: the normal force :math:`\\sum_j D_{jj}\\lambda_j` by default, or one
    global component of the resultant :math:`\\sum_j f_j` (``component``). ``reference``
    = (times, forces) adds a curve to compare with."""
    if not results:
        raise ContactInputError("force_history: results is empty; pass the steps of a run")
    n_pairs = len(results[0].contact)
    if not isinstance(pair, int | np.integer) or not 0 <= pair < n_pairs:
        raise ContactInputError(
            f"force_history: pair = {pair!r}: must be an integer in [0, {n_pairs})"
        )
    ax = _axes(ax)
    t = np.array([r.load_factor for r in results])
    if component is None:
        force = np.array([r.contact[pair].normal_force for r in results])
        ylabel = "normal contact force"
    else:
        _check_axis("force_history", component, results[0].contact[pair].X.shape[1])
        force = np.array([r.contact[pair].resultant[component] for r in results])
        ylabel = f"contact force, component {'xyz'[component]}"
    ax.plot(t, force, "o-", ms=3, label=label)
    if reference is not None:
        ax.plot(reference[0], reference[1], "k--", label="reference")
    ax.set_xlabel("pseudo-time (load factor)")
    ax.set_ylabel(ylabel)
    ax.legend(loc="best")
    return ax


def convergence_history(results: StepResult | Sequence[StepResult], *, ax: Any = None) -> Any:
    """The relative residual :math:`\\|r\\| / \\|r_0\\|` of every Newton iteration against
    the iteration number, one curve per step (logarithmic axis; iterations that record no
    residual, such as the exact linear predictor, are left out)."""
    steps = [results] if isinstance(results, StepResult) else list(results)
    if not steps:
        raise ContactInputError("convergence_history: results is empty")
    ax = _axes(ax)
    for k, r in enumerate(steps):
        its = [(h["it"], h["res"]) for h in r.history if np.isfinite(h.get("res", np.nan))]
        if not its:
            continue
        it, res = np.array(its).T
        res = np.maximum(res, np.finfo(float).tiny)  # a zero residual on a log axis
        ax.semilogy(it, res, "o-", ms=3, label=f"t = {r.load_factor:.3g}" if k < 10 else None)
    ax.set_xlabel("Newton iteration")
    ax.set_ylabel("relative residual")
    if len(steps) <= 10:
        ax.legend(loc="best")
    return ax
