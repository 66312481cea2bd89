"""Radius-weighted mortar moments of line2 segment pairs (axisymmetric analyses, r–z plane).

On a surface of revolution the mortar integrals carry the circumference:
:math:`\\int_{\\Gamma} f\\,d\\Gamma = 2\\pi\\int f\\,r\\,ds` over the generating curve, with
the radius r the first coordinate. All integrals of an axisymmetric problem (bulk, loads,
contact) drop the common factor 2π, so forces are per radian. The pair moments are those of
:mod:`mortar_contact.conditions.mortar_line2` with the slave's radius
:math:`r(\\xi) = N_1(\\xi) r_1 + N_2(\\xi) r_2` in the integrand,

.. math::
    M^e_{ik} = \\int N_i N_k\\, r\\, ds,\\quad D^e_i = \\int N_i\\, r\\, ds,\\quad
    Q_{il} = \\int N_i \\hat N_l\\, r\\, ds,

over the overlap of the slave segment with the master segment projected onto it. The dual
basis built from them, :math:`A = D^e (M^e)^{-1}`, is biorthogonal in the weighted product,
so D stays diagonal. The integrands are cubic in ξ: three Gauss points are exact.

Only the values are computed (the geometrically linear kinematics, where D, M and the
normals are those of the reference configuration).
"""

from __future__ import annotations

import numpy as np

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(3)


def line2_pair_moments_radial(xs: np.ndarray, xm: np.ndarray, case: np.ndarray,
                              weighted: bool = True) -> np.ndarray:  # fmt: skip
    """The nine moments ``(Me11, Me12, Me22, De1, De2, Q11, Q12, Q21, Q22)`` of each pair,
    weighted by the slave radius (``weighted=False``: unweighted, the moments of
    :func:`~mortar_contact.conditions._generated.mortar_line2_ref.line2_pair_moments`).

    ``xs``, ``xm``: (n, 4) the slave and master segment coordinates ``(x1, y1, x2, y2)``;
    ``case``: (n, 4) the overlap flags of :mod:`mortar_contact.segmentation.line2`.
    """
    s1, s2 = xs[:, 0:2], xs[:, 2:4]
    m1, m2 = xm[:, 0:2], xm[:, 2:4]
    d = s2 - s1
    L2 = np.einsum("ij,ij->i", d, d)
    L = np.sqrt(L2)
    xi1 = 2.0 * np.einsum("ij,ij->i", m1 - s1, d) / L2 - 1.0
    xi2 = 2.0 * np.einsum("ij,ij->i", m2 - s1, d) / L2 - 1.0
    ka1, ka2, kb1, kb2 = case.T
    xia = -(1.0 - ka1 - ka2) + ka1 * xi1 + ka2 * xi2
    xib = (1.0 - kb1 - kb2) + kb1 * xi1 + kb2 * xi2
    half = 0.5 * (xib - xia)
    xi = 0.5 * (xia + xib)[:, None] + half[:, None] * _GAUSS_X[None, :]  # (n, 3)
    w = (half * 0.5 * L)[:, None] * _GAUSS_W[None, :]
    N0, N1 = 0.5 * (1.0 - xi), 0.5 * (1.0 + xi)
    if weighted:
        w = w * (N0 * s1[:, :1] + N1 * s2[:, :1])
    eta = (2.0 * xi - (xi1 + xi2)[:, None]) / (xi2 - xi1)[:, None]
    M0, M1 = 0.5 * (1.0 - eta), 0.5 * (1.0 + eta)
    terms = (N0 * N0, N0 * N1, N1 * N1, N0, N1, N0 * M0, N0 * M1, N1 * M0, N1 * M1)
    return np.stack([np.sum(w * t, axis=1) for t in terms], axis=1)


def radial_tributary(facets: np.ndarray, x: np.ndarray) -> np.ndarray:
    """:math:`\\int N_j\\, r\\, ds` of every node of a line2 surface (``facets`` (n_f, 2)
    into the node coordinates ``x``): :math:`L(2 r_a + r_b)/6` from each facet."""
    a, b = facets[:, 0], facets[:, 1]
    L = np.linalg.norm(x[b] - x[a], axis=1)
    out = np.zeros(x.shape[0])
    np.add.at(out, a, L * (2.0 * x[a, 0] + x[b, 0]) / 6.0)
    np.add.at(out, b, L * (x[a, 0] + 2.0 * x[b, 0]) / 6.0)
    return out
