"""Exceptions raised by mortar_contact."""

from __future__ import annotations

from typing import Any


class ContactInputError(ValueError):
    """Bad input: the message names the field, the value and what is allowed."""


class ConvergenceError(RuntimeError):
    """A load step did not converge.

    Attributes
    ----------
    history : list of dict
        One record per Newton iteration (residual norms, active-set size and changes).
    reason : str
        Why the iteration stopped.
    results, time : list of StepResult, float
        Set by ``ContactProblem.solve_history``: the steps that converged before, and the
        pseudo-time of the step that failed (None otherwise).

    The problem's state is left at the last converged step.
    """

    def __init__(self, reason: str, history: list[dict[str, Any]]):
        self.reason = reason
        self.history = list(history)
        self.results: list | None = None
        self.time: float | None = None
        lines = [f"load step did not converge: {reason}"]
        for h in self.history[-8:]:
            lines.append(
                "  it {it:2d}: |r| = {res:.3e}, |du|/|u| = {du:.3e}, active = {n_active}, "
                "changed = {n_changed}".format(**h)
            )
        super().__init__("\n".join(lines))
