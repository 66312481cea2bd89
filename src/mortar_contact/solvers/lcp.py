"""Dense linear complementarity problems of geometrically linear contact.

With the bulk condensed onto the interface (flexibility F) and the mortar operators of the
reference configuration, frictionless contact reduces to an LCP in the slave multipliers:

.. math:: w = q + M\\lambda \\ge 0,\\quad \\lambda \\ge 0,\\quad \\lambda^T w = 0,
          \\qquad M = B F B^T \\;(+\\,\\mathrm{diag}(D_{jj}/\\varepsilon_j)\\text{ for penalty}),

where w is the weighted gap and q the weighted gap of the contact-free state. M is
symmetric positive definite, so the LCP is a strictly convex QP with a unique solution.
It is solved by the primal-dual active-set method (Hintermüller, Ito, Kunisch 2002), whose
passes cost one dense solve of the active block each. The first active set comes from an
accelerated projected gradient iteration on the same QP (matrix-vector products only),
which on contact problems finds the set of the solution, or one within a node of it.
"""

from __future__ import annotations

import numpy as np

#: Projected gradient start: at least this many iterations, then stop once the predicted
#: active set has not changed for SETTLE iterations, or after MAX_GRADIENT.
MIN_GRADIENT = 20
SETTLE = 10
MAX_GRADIENT = 500


def gradient_start(M: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Active-set guess from the accelerated projected gradient method (FISTA, Beck and
    Teboulle 2009, with gradient restart) on

    .. math:: \\min_{\\mu \\ge 0}\\ \\tfrac12\\,\\mu^T \\hat M \\mu + \\hat q^T \\mu,
              \\qquad \\hat M = S M S,\\ \\hat q = S q,\\ S = \\mathrm{diag}(M_{jj})^{-1/2},

    the Jacobi-scaled form of the LCP (:math:`\\lambda = S\\mu`), with the step
    :math:`1/\\|\\hat M\\|_\\infty` (a bound of its largest eigenvalue). Returns the set
    :math:`\\{j : \\mu_j - (\\hat q + \\hat M\\mu)_j > 0\\}`. One product with
    :math:`\\hat M` per iteration: that of the extrapolated point y is the same
    combination of the last two products.
    """
    s = 1.0 / np.sqrt(np.diag(M))
    Ms = M * s[:, None] * s[None, :]
    qs = q * s
    step = 1.0 / np.abs(Ms).sum(axis=1).max()
    x = y = Mx = My = np.zeros_like(qs)
    t = 1.0
    active = np.zeros(qs.shape[0], dtype=bool)
    same = 0
    for k in range(1, MAX_GRADIENT + 1):
        x_new = np.maximum(0.0, y - step * (My + qs))
        Mx_new = Ms @ x_new
        if np.dot(y - x_new, x_new - x) > 0.0:
            t = 1.0  # the momentum points uphill: restart it
        t_new = 0.5 * (1.0 + np.sqrt(1.0 + 4.0 * t * t))
        beta = (t - 1.0) / t_new
        y = x_new + beta * (x_new - x)
        My = Mx_new + beta * (Mx_new - Mx)
        x, Mx, t = x_new, Mx_new, t_new
        new = x - (Mx + qs) > 0.0
        same = same + 1 if np.array_equal(new, active) else 0
        active = new
        if k >= MIN_GRADIENT and same >= SETTLE:
            break
    return active


def solve_lcp(
    M: np.ndarray, q: np.ndarray, max_passes: int = 100, start: np.ndarray | None = None
) -> tuple[np.ndarray, int, bool]:
    """Primal-dual active set for ``w = q + M lam``; returns ``(lam, passes, converged)``.

    Active set update :math:`\\mathcal A = \\{j : \\lambda_j - c_j w_j > 0\\}` with the
    diagonal scaling :math:`c_j = 1/M_{jj}`; stops when the set repeats (a pass that
    confirms its own set counts: ``passes = 1`` means the start was the solution's set).
    The start is ``start`` (boolean), by default :func:`gradient_start`. A singular active
    block (dependent constraints) or ``max_passes`` without a repeat gives
    ``converged=False``.
    """
    n = q.shape[0]
    lam = np.zeros(n)
    if n == 0:
        return lam, 0, True
    c = 1.0 / np.diag(M)
    active = gradient_start(M, q) if start is None else np.asarray(start, dtype=bool).copy()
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


__all__ = ["gradient_start", "solve_lcp"]
