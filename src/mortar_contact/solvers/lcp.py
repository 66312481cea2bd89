"""Dense linear complementarity problems of geometrically linear contact.

With the bulk condensed onto the interface (flexibility F) and the mortar operators of the
reference configuration, frictionless contact reduces to an LCP in the slave multipliers:

.. math:: w = q + M\\lambda \\ge 0,\\quad \\lambda \\ge 0,\\quad \\lambda^T w = 0,
          \\qquad M = B F B^T \\;(+\\,\\mathrm{diag}(D_{jj}/\\varepsilon_j)\\text{ for penalty}),

where w is the weighted gap and q the weighted gap of the contact-free state. M is
symmetric positive definite, so the LCP is a strictly convex QP with a unique solution.
It is solved by the primal-dual active-set method (Hintermüller, Ito, Kunisch 2002), whose
passes cost one dense solve of the active block each.
"""

from __future__ import annotations

import numpy as np


def solve_lcp(
    M: np.ndarray, q: np.ndarray, max_passes: int = 100, start: np.ndarray | None = None
) -> tuple[np.ndarray, int, bool]:
    """Primal-dual active set for ``w = q + M lam``; returns ``(lam, passes, converged)``.

    Active set update :math:`\\mathcal A = \\{j : \\lambda_j - c_j w_j > 0\\}` with the
    diagonal scaling :math:`c_j = 1/M_{jj}`; stops when the set repeats. The start is
    ``start`` (boolean), by default the set of nodes that penetrate in the contact-free
    state (q < 0). A singular active block (dependent constraints) or ``max_passes``
    without a repeat gives ``converged=False``.
    """
    n = q.shape[0]
    lam = np.zeros(n)
    if n == 0:
        return lam, 0, True
    c = 1.0 / np.diag(M)
    active = q < 0 if start is None else np.asarray(start, dtype=bool).copy()
    for k in range(1, max_passes + 1):
        lam = np.zeros(n)
        a = np.flatnonzero(active)
        if a.size:
            try:
                lam[a] = np.linalg.solve(M[np.ix_(a, a)], -q[a])
            except np.linalg.LinAlgError:  # dependent constraints: leave it to the caller
                return lam, k, False
        w = q + M @ lam
        new = lam - c * w > 0
        if np.array_equal(new, active):
            return lam, k, True
        active = new
    return lam, max_passes, False


__all__ = ["solve_lcp"]
