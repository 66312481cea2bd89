"""Exact segmentation of straight 2D segments (line2 slave on line2 master).

The master nodes are projected onto the slave line along the slave *segment* normal
(the 2D auxiliary plane),

.. math:: \\xi_l = \\frac{2\\,(x_{m_l} - x_{s_1})\\cdot(x_{s_2} - x_{s_1})}{L^2} - 1,

and the overlap in slave parametric space is
:math:`[\\xi_a, \\xi_b] = [\\max(-1, \\min \\xi_l), \\min(1, \\max \\xi_l)]`. On it the master
coordinate is affine in the slave one, :math:`\\eta(\\xi) = (2\\xi-\\xi_1-\\xi_2)/(\\xi_2-\\xi_1)`,
so every mortar integrand of linear segments is a polynomial and Gauss quadrature on the
overlap is exact (no collocation). Each overlap end is either a slave node or a projected
master node; the case flags record which, so the kernels differentiate the integration
domain consistently.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Overlaps shorter than this fraction of the slave segment are dropped (touching segments).
MIN_OVERLAP = 1e-12


@dataclass(frozen=True)
class Segmentation2D:
    """Flat arrays describing the overlaps of candidate (slave facet, master facet) pairs.

    Attributes
    ----------
    slave_facet, master_facet : (n_pairs,) int
        Facet indices (into the slave and master surfaces) of the pairs that overlap.
    xi1, xi2 : (n_pairs,) float
        Projections of the two master nodes onto the slave parametric line.
    xi_a, xi_b : (n_pairs,) float
        Overlap ends in slave parametric space, ``-1 <= xi_a < xi_b <= 1``.
    case : (n_pairs, 4) float
        0/1 flags ``(ka1, ka2, kb1, kb2)``: ``xi_a`` is master node 1 / 2 (else slave
        node 1), ``xi_b`` is master node 1 / 2 (else slave node 2).
    """

    slave_facet: np.ndarray
    master_facet: np.ndarray
    xi1: np.ndarray
    xi2: np.ndarray
    xi_a: np.ndarray
    xi_b: np.ndarray
    case: np.ndarray

    @property
    def n_pairs(self) -> int:
        return int(self.slave_facet.shape[0])

    def integration_points(self, order: int = 2):
        """Gauss points on every overlap.

        Returns ``(pair, xi_slave, xi_master, weight)`` flat arrays; ``weight`` is in the
        slave parametric measure (multiply by ``L/2`` for arc length).
        """
        z, w = np.polynomial.legendre.leggauss(order)
        c = 0.5 * (self.xi_a + self.xi_b)
        h = 0.5 * (self.xi_b - self.xi_a)
        xs = c[:, None] + h[:, None] * z[None, :]
        xm = (2 * xs - self.xi1[:, None] - self.xi2[:, None]) / (self.xi2 - self.xi1)[:, None]
        ww = h[:, None] * w[None, :]
        pair = np.repeat(np.arange(self.n_pairs), order)
        return pair, xs.ravel(), xm.ravel(), ww.ravel()


def project_on_slave_line(s1: np.ndarray, s2: np.ndarray, x: np.ndarray) -> np.ndarray:
    """Slave parametric coordinate of the orthogonal projection of ``x`` on line ``s1 s2``."""
    d = s2 - s1
    return 2.0 * np.einsum("ij,ij->i", x - s1, d) / np.einsum("ij,ij->i", d, d) - 1.0


def segment_line2(
    slave_x: np.ndarray,
    master_x: np.ndarray,
    slave_facet: np.ndarray,
    master_facet: np.ndarray,
) -> Segmentation2D:
    """Segment candidate pairs of straight segments.

    Parameters
    ----------
    slave_x, master_x : (n_cand, 2, 2)
        Current coordinates ``[pair, node, component]`` of the slave and master segments.
    slave_facet, master_facet : (n_cand,)
        Facet ids carried through to the result for the pairs that overlap.

    Pairs whose master segment projects to a point (orthogonal master), or whose overlap
    is shorter than ``MIN_OVERLAP`` (disjoint or touching at one point), are dropped.
    """
    s1, s2 = slave_x[:, 0], slave_x[:, 1]
    xi1 = project_on_slave_line(s1, s2, master_x[:, 0])
    xi2 = project_on_slave_line(s1, s2, master_x[:, 1])
    lo = np.minimum(xi1, xi2)
    hi = np.maximum(xi1, xi2)
    xi_a = np.maximum(-1.0, lo)
    xi_b = np.minimum(1.0, hi)
    keep = (xi_b - xi_a > 2.0 * MIN_OVERLAP) & (hi - lo > 2.0 * MIN_OVERLAP)
    first_is_lo = xi1 <= xi2
    a_master = lo > -1.0
    b_master = hi < 1.0
    case = np.zeros((xi1.shape[0], 4))
    case[:, 0] = a_master & first_is_lo
    case[:, 1] = a_master & ~first_is_lo
    case[:, 2] = b_master & ~first_is_lo
    case[:, 3] = b_master & first_is_lo
    return Segmentation2D(
        slave_facet=np.asarray(slave_facet)[keep],
        master_facet=np.asarray(master_facet)[keep],
        xi1=xi1[keep],
        xi2=xi2[keep],
        xi_a=xi_a[keep],
        xi_b=xi_b[keep],
        case=case[keep],
    )
