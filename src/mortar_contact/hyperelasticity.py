"""Finite-strain hyperelasticity in the total-Lagrangian form: internal force, consistent
tangent and strain energy of compressible Neo-Hookean and St. Venant–Kirchhoff bodies,
plane strain (2D) and 3D, on any scikit-fem Lagrange element.

With the deformation gradient :math:`F = I + \\nabla_X u`, :math:`C = F^T F`,
:math:`J = \\det F` and the second Piola–Kirchhoff stress :math:`S = 2\\,\\partial W/\\partial C`:

* Neo-Hookean: :math:`W = \\tfrac{\\lambda}{2}(\\ln J)^2 - \\mu\\ln J
  + \\tfrac{\\mu}{2}(\\mathrm{tr}\\,C - 3)`, :math:`S = \\lambda\\ln J\\,C^{-1}
  + \\mu(I - C^{-1})`, :math:`\\mathbb C_{KLMN} = \\lambda C^{-1}_{KL}C^{-1}_{MN}
  + (\\mu - \\lambda\\ln J)(C^{-1}_{KM}C^{-1}_{LN} + C^{-1}_{KN}C^{-1}_{LM})`;
* St. Venant–Kirchhoff: :math:`E = (C - I)/2`, :math:`W = \\tfrac{\\lambda}{2}(\\mathrm{tr}\\,E)^2
  + \\mu E:E`, :math:`S = \\lambda\\,\\mathrm{tr}E\\,I + 2\\mu E`,
  :math:`\\mathbb C_{KLMN} = \\lambda\\delta_{KL}\\delta_{MN} + \\mu(\\delta_{KM}\\delta_{LN}
  + \\delta_{KN}\\delta_{LM})`.

Plane strain has :math:`F_{33} = 1`: the in-plane 2 x 2 tensors obey the same formulas
(:math:`\\mathrm{tr}\\,C - 3 = C_{11} + C_{22} - 2`, :math:`E_{33} = 0`). At a node a of an
element with reference gradient :math:`\\nabla_X N_a` and the first Piola–Kirchhoff stress
:math:`P = FS`,

.. math::
    f_{ai} = \\int P_{iK}\\,\\partial_K N_a\\,dX, \\qquad
    K_{ai,bj} = \\int \\partial_K N_a\\,\\big(\\delta_{ij}S_{KL}
    + F_{iM}\\,\\mathbb C_{MKNL}\\,F_{jN}\\big)\\,\\partial_L N_b\\,dX.

Linearised at u = 0 both laws are the small-strain elasticity of the same λ, μ. The
element arrays come from one numba kernel over the integration points; the reference
gradients and weights are those of the solid's scikit-fem basis, computed once.
"""

from __future__ import annotations

import numba
import numpy as np
import scipy.sparse as sp

from mortar_contact.elasticity import _adjugate3

#: law codes of the kernel
NEO_HOOKEAN = 0
ST_VENANT_KIRCHHOFF = 1


@numba.njit(cache=True)
def _inverse(A, out):
    """Inverse of the 2 x 2 or 3 x 3 matrix ``A`` into ``out``; returns det A."""
    d = A.shape[0]
    if d == 2:
        det = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
        out[0, 0] = A[1, 1] / det
        out[1, 1] = A[0, 0] / det
        out[0, 1] = -A[0, 1] / det
        out[1, 0] = -A[1, 0] / det
        return det
    det = _adjugate3(A, out)
    for i in range(3):
        for j in range(3):
            out[i, j] /= det
    return det


@numba.njit(cache=True)
def _stress(law, lam, mu, F, C, Ci, S, CC):
    """S and the material tangent CC (d, d, d, d) of the law at F; returns W, or inf where
    J <= 0 (Neo-Hookean)."""
    d = F.shape[0]
    for i in range(d):
        for j in range(d):
            s = 0.0
            for k in range(d):
                s += F[k, i] * F[k, j]
            C[i, j] = s
    if law == NEO_HOOKEAN:
        J = _inverse(F, Ci)  # (Ci is F^-1 here, overwritten below)
        if J <= 0.0:
            return np.inf
        _inverse(C, Ci)
        lnJ = np.log(J)
        trC = 0.0
        for i in range(d):
            trC += C[i, i]
        W = 0.5 * lam * lnJ * lnJ - mu * lnJ + 0.5 * mu * (trC - d)
        g = mu - lam * lnJ
        for k in range(d):
            for l in range(d):  # noqa: E741
                S[k, l] = lam * lnJ * Ci[k, l] + mu * ((1.0 if k == l else 0.0) - Ci[k, l])
                for m in range(d):
                    for n in range(d):
                        CC[k, l, m, n] = lam * Ci[k, l] * Ci[m, n] + g * (
                            Ci[k, m] * Ci[l, n] + Ci[k, n] * Ci[l, m]
                        )
        return W
    # St. Venant-Kirchhoff
    trE = 0.0
    EE = 0.0
    for i in range(d):
        trE += 0.5 * (C[i, i] - 1.0)
        for j in range(d):
            e = 0.5 * (C[i, j] - (1.0 if i == j else 0.0))
            EE += e * e
    W = 0.5 * lam * trE * trE + mu * EE
    for k in range(d):
        for l in range(d):  # noqa: E741
            dkl = 1.0 if k == l else 0.0
            S[k, l] = lam * trE * dkl + mu * (C[k, l] - dkl)
            for m in range(d):
                for n in range(d):
                    CC[k, l, m, n] = lam * dkl * (1.0 if m == n else 0.0) + mu * (
                        (1.0 if k == m else 0.0) * (1.0 if l == n else 0.0)
                        + (1.0 if k == n else 0.0) * (1.0 if l == m else 0.0)
                    )
    return W


@numba.njit(cache=True)
def element_arrays(law, lam, mu, dN, dx, ue, fe, Ke, We, tangent):
    """Element internal forces ``fe`` (n, m), tangents ``Ke`` (n, m, m) when ``tangent``,
    and energies ``We`` (n,) for the reference gradients ``dN`` (n, q, k, d), the weights
    ``dx`` (n, q) and the nodal displacements ``ue`` (n, k, d); local DOF ``d a + i``.
    Returns the number of integration points with J <= 0 (their energy is inf)."""
    n, nq, k, d = dN.shape
    F = np.empty((d, d))
    C = np.empty((d, d))
    Ci = np.empty((d, d))
    S = np.empty((d, d))
    P = np.empty((d, d))
    CC = np.empty((d, d, d, d))
    A = np.empty((d, d, d, d))  # A[i, K, j, L]
    inverted = 0
    for e in range(n):
        fe[e] = 0.0
        if tangent:
            Ke[e] = 0.0
        We[e] = 0.0
        for q in range(nq):
            w = dx[e, q]
            for i in range(d):
                for K in range(d):
                    s = 1.0 if i == K else 0.0
                    for a in range(k):
                        s += ue[e, a, i] * dN[e, q, a, K]
                    F[i, K] = s
            W = _stress(law, lam, mu, F, C, Ci, S, CC)
            if not np.isfinite(W):
                inverted += 1
                We[e] = np.inf
                continue
            We[e] += w * W
            for i in range(d):
                for K in range(d):
                    s = 0.0
                    for L in range(d):
                        s += F[i, L] * S[L, K]
                    P[i, K] = s
            for a in range(k):
                for i in range(d):
                    s = 0.0
                    for K in range(d):
                        s += P[i, K] * dN[e, q, a, K]
                    fe[e, d * a + i] += w * s
            if not tangent:
                continue
            for i in range(d):
                for K in range(d):
                    for j in range(d):
                        for L in range(d):
                            s = S[K, L] if i == j else 0.0
                            for M in range(d):
                                for N in range(d):
                                    s += F[i, M] * CC[M, K, N, L] * F[j, N]
                            A[i, K, j, L] = s
            for a in range(k):
                for b in range(k):
                    for i in range(d):
                        for j in range(d):
                            s = 0.0
                            for K in range(d):
                                for L in range(d):
                                    s += dN[e, q, a, K] * A[i, K, j, L] * dN[e, q, b, L]
                            Ke[e, d * a + i, d * b + j] += w * s
    return inverted


class HyperelasticBulk:
    """Internal force, tangent and energy of one solid with a hyperelastic law.

    ``element_dofs`` (m, n) are the vector DOFs of each element (local DOF ``d a + i``),
    ``dN`` (n, q, k, d) and ``dx`` (n, q) the reference gradients of the k scalar shape
    functions and the integration weights. The sparse pattern of the tangent is built
    once; each assembly sums the element matrices into it.
    """

    def __init__(self, law: int, lam: float, mu: float, element_dofs: np.ndarray,
                 dN: np.ndarray, dx: np.ndarray, n_dofs: int) -> None:  # fmt: skip
        self.law, self.lam, self.mu = int(law), float(lam), float(mu)
        self.element_dofs = np.ascontiguousarray(element_dofs, dtype=np.int64)
        self.dN = np.ascontiguousarray(dN, dtype=float)
        self.dx = np.ascontiguousarray(dx, dtype=float)
        self.n_dofs = int(n_dofs)
        m, n = self.element_dofs.shape
        dofs = self.element_dofs.T
        rows = np.broadcast_to(dofs[:, :, None], (n, m, m)).ravel()
        cols = np.broadcast_to(dofs[:, None, :], (n, m, m)).ravel()
        keys = rows * np.int64(n_dofs) + cols
        uniq, self._slot = np.unique(keys, return_inverse=True)
        self._indices = (uniq % n_dofs).astype(np.int32)
        self._indptr = np.zeros(n_dofs + 1, dtype=np.int64)
        np.cumsum(np.bincount(uniq // n_dofs, minlength=n_dofs), out=self._indptr[1:])
        self._n_nz = uniq.shape[0]
        #: integration points with J <= 0 at the last evaluation
        self.inverted = 0

    def _elements(self, u: np.ndarray, tangent: bool):
        m, n = self.element_dofs.shape
        k, d = self.dN.shape[2], self.dN.shape[3]
        ue = np.ascontiguousarray(u[self.element_dofs.T].reshape(n, k, d))
        fe = np.empty((n, m))
        Ke = np.empty((n, m, m) if tangent else (1, 1, 1))
        We = np.empty(n)
        self.inverted = element_arrays(self.law, self.lam, self.mu, self.dN, self.dx, ue, fe,
                                       Ke, We, tangent)  # fmt: skip
        return fe, Ke, We

    def _force(self, fe: np.ndarray) -> np.ndarray:
        return np.bincount(self.element_dofs.T.ravel(), weights=fe.ravel(),
                           minlength=self.n_dofs)  # fmt: skip

    def force(self, u: np.ndarray) -> np.ndarray:
        """Internal force :math:`f_{int}(u)` (n_dofs,)."""
        fe, _, _ = self._elements(u, False)
        return self._force(fe)

    def energy(self, u: np.ndarray) -> float:
        """Strain energy :math:`\\int W\\,dX` (inf if an integration point has J <= 0)."""
        _, _, We = self._elements(u, False)
        return float(We.sum())

    def force_and_tangent(self, u: np.ndarray) -> tuple[np.ndarray, sp.csr_matrix]:
        """:math:`f_{int}(u)` and :math:`K_T(u) = \\partial f_{int}/\\partial u` (CSR)."""
        fe, Ke, _ = self._elements(u, True)
        data = np.bincount(self._slot, weights=Ke.ravel(), minlength=self._n_nz)
        K = sp.csr_matrix((data, self._indices, self._indptr), shape=(self.n_dofs, self.n_dofs))
        K.has_sorted_indices = True
        return self._force(fe), K
