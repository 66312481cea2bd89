"""A smooth master curve for 2D mortar contact: Hermite segments with nodal tangents.

The faceted master is the polyline of its nodes; its kinks at the nodes make the contact
pressure of a finer slave ripple at the master period. The smoothed master replaces each
segment :math:`(a, b)` by the cubic Hermite curve

.. math::
    \\hat x(t) = H_{00}(t)\\,x_a + H_{10}(t)\\,m_a + H_{01}(t)\\,x_b + H_{11}(t)\\,m_b,
    \\qquad t = (1 + \\eta)/2 \\in [0, 1],

with the nodal derivatives :math:`m = h_e\\,\\partial x/\\partial s` taken from the
parabola through the node and its two neighbours in the reference arc length :math:`s`
(the Bessel tangent): at :math:`a`, with the previous node :math:`p`, the reference
lengths :math:`h_- = |X_a - X_p|` and :math:`h_e = |X_b - X_a|`,

.. math::
    \\frac{\\partial x}{\\partial s}\\Big|_a =
    \\frac{h_e}{h_-(h_- + h_e)}\\,(x_a - x_p) + \\frac{h_-}{h_e(h_- + h_e)}\\,(x_b - x_a),

and likewise at :math:`b` with the next node :math:`q`. At an end of the master, or where
the reference polyline turns by more than :data:`CORNER_ANGLE` (a corner stays a
corner), the derivative is that of the parabola through the end and the next two nodes
on its side (at :math:`a`: :math:`a, b, q`, with :math:`h_+ = |X_q - X_b|`),

.. math::
    \\frac{\\partial x}{\\partial s}\\Big|_a = -\\frac{2 h_e + h_+}{h_e (h_e + h_+)}\\,x_a
    + \\frac{h_e + h_+}{h_e h_+}\\,x_b - \\frac{h_e}{h_+ (h_e + h_+)}\\,x_q,

exact for parabolas (an end on a symmetry line, where the deformed master is even in
:math:`s`, meets the line at a right angle to third order); a segment with no such
neighbour on either side takes the chord :math:`m = x_b - x_a`.

The weights depend on the reference lengths only, so the curve is a fixed linear
combination of the current coordinates of the four nodes :math:`(p, a, b, q)`:
:math:`\\hat x(\\eta) = \\sum_k \\sum_p c_{kp}\\,\\eta^p\\,x_k`. Its weights sum to one and
reproduce every affine field of the reference arc length (a master that is straight in
the reference and deformed homogeneously is exactly its faceted self), and every
parabola of it; neighbouring segments share the tangent at their common node (the
curve is :math:`C^1` in :math:`s`).

**What the curve changes: the normal gap, not the forces.** The weighted gap is
measured on the curve,

.. math::
    \\tilde g_j = n_j\\cdot\\Big(\\sum_l \\tilde M_{jl}\\,x_l - D_{jj}\\,x_j\\Big),\\qquad
    \\tilde M_{jl} = \\sum_e \\int \\Phi_j\\,C_l(\\eta)\\,ds,

with four master nodes per segment, while the contact force stays that of the facets,
:math:`f = B^T\\lambda` with the faceted :math:`M_{jl}` (as the smooth-surface contact of
Puso and Laursen's Gregory patches is applied in Sierra/SM: gap on the smooth surface,
forces through the linear shape functions of the face). If the forces went through the
curve's weights too, a uniform pressure would put :math:`\\int C_l\\,ds` on the master
nodes instead of the consistent :math:`\\int \\hat N_l\\,ds`: they differ by
:math:`\\tfrac{1}{12}\\sum_e h_e (W^a_{e,l} - W^b_{e,l})` (the weights of the segment's two
end derivatives) at free ends, on graded spacing and on partly covered segments, and
the patch test would fail. With the faceted forces it holds: the gap of a straight
master is exact on the curve, the forces are the consistent ones. The Newton matrix is
then not symmetric (the gap's constraint matrix ``Bg`` is not ``Bt`` transposed); its
linearisation stays exact (the gap's through the fixed weights, the force's that of
the facets). The tangential slip of friction is measured on the facets.

The overlap of a slave and a master segment and the affine map :math:`\\eta(\\xi)` stay
those of the faceted segmentation: the curve passes through the master nodes, so the
ends of the overlaps are the same points.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: Reference turn of the master polyline at a node (radians) above which the node is a
#: corner: both segments take the chord as the end derivative there.
CORNER_ANGLE = np.pi / 6

#: Hermite basis (H00, H10, H01, H11) as polynomials of eta = 2 t - 1, coefficients of
#: eta^0 .. eta^3 per row.
_HERMITE_ETA = (
    np.array(
        [
            [4.0, -6.0, 0.0, 2.0],  # 2t^3 - 3t^2 + 1
            [1.0, -1.0, -1.0, 1.0],  # t^3 - 2t^2 + t
            [4.0, 6.0, 0.0, -2.0],  # -2t^3 + 3t^2
            [-1.0, -1.0, 1.0, 1.0],  # t^3 - t^2
        ]
    )
    / 8.0
)


@dataclass
class MasterCurve:
    """The smoothed master: per master segment the stencil of nodes ``(p, a, b, q)``
    (``stencil`` (n_mf, 4), into the master surface nodes; a missing neighbour is its
    segment's own end node, with zero weight) and ``coeff`` (n_mf, 4, 4): the curve is
    :math:`\\hat x(\\eta) = \\sum_k \\sum_p c_{kp}\\,\\eta^p\\,x_k` with
    :math:`c_{kp}` = ``coeff[e, k, p]`` and :math:`x_k` = ``x[stencil[e, k]]``."""

    stencil: np.ndarray
    coeff: np.ndarray

    def points(self, xm: np.ndarray, eta: np.ndarray) -> np.ndarray:
        """Points of every segment at the master coordinates ``eta`` (n_eta,):
        (n_mf, n_eta, 2)."""
        powers = np.asarray(eta, dtype=float)[:, None] ** np.arange(4)
        w = np.einsum("ekp,tp->etk", self.coeff, powers)
        return np.einsum("etk,ekc->etc", w, xm[self.stencil])

    def moments(self, R: np.ndarray, dR: np.ndarray, pair_master: np.ndarray):
        """The moments :math:`Q_{ik} = \\sum_p c_{kp} R_{ip}` of the pairs and their
        derivatives, from the power moments ``R`` (n_p, 2, 4) and ``dR`` (n_p, 2, 4, nc)
        of :func:`codegen.generate_smooth_line2.power_moments`."""
        c = self.coeff[pair_master]
        return np.einsum("nkp,nip->nik", c, R), np.einsum("nkp,nipc->nikc", c, dR)


def _neighbours(master_facets: np.ndarray, n_nodes: int) -> np.ndarray:
    """(n_nodes, 2): the other nodes of the (up to two) segments at every node, ``-1``
    where a node has fewer than two (an end) or more (a branch)."""
    ends = master_facets.ravel()
    other = master_facets[:, ::-1].ravel()
    count = np.bincount(ends, minlength=n_nodes)
    order = np.argsort(ends, kind="stable")
    start = np.concatenate([[0], np.cumsum(count)])
    nb = np.full((n_nodes, 2), -1, dtype=np.int64)
    two = np.flatnonzero(count == 2)
    nb[two, 0] = other[order[start[two]]]
    nb[two, 1] = other[order[start[two] + 1]]
    return nb


def hermite_master_curve(
    X: np.ndarray, master_facets: np.ndarray, corner_angle: float = CORNER_ANGLE
) -> MasterCurve:
    """The smoothed master of the segments ``master_facets`` (n_mf, 2) over the nodes at
    the reference coordinates ``X`` (n_master, 2)."""
    X = np.asarray(X, dtype=float)
    mf = np.asarray(master_facets, dtype=np.int64)
    nb = _neighbours(mf, X.shape[0])
    a, b = mf[:, 0], mf[:, 1]
    # the neighbour of a that is not b, and of b that is not a
    p = np.where(nb[a, 0] == b, nb[a, 1], nb[a, 0])
    q = np.where(nb[b, 0] == a, nb[b, 1], nb[b, 0])
    p = np.where((nb[a] < 0).any(axis=1), -1, p)
    q = np.where((nb[b] < 0).any(axis=1), -1, q)
    h_e = np.linalg.norm(X[b] - X[a], axis=1)

    def smooth(has, u, v):
        # a neighbour that exists and a polyline that turns by less than corner_angle
        i = np.flatnonzero(has)
        cos = np.einsum("ij,ij->i", u[i], v[i]) / (
            np.linalg.norm(u[i], axis=1) * np.linalg.norm(v[i], axis=1)
        )
        out = np.zeros(has.shape, dtype=bool)
        out[i] = cos > np.cos(corner_angle)
        return out

    pp = np.where(p >= 0, p, a)
    qq = np.where(q >= 0, q, b)
    has_p = smooth(p >= 0, X[a] - X[pp], X[b] - X[a])
    has_q = smooth(q >= 0, X[b] - X[a], X[qq] - X[b])
    h_m = np.linalg.norm(X[a] - X[pp], axis=1)
    h_p = np.linalg.norm(X[qq] - X[b], axis=1)
    n = mf.shape[0]
    # weights of (p, a, b, q) in each Hermite term (H00, H10, H01, H11)
    W = np.zeros((n, 4, 4))
    W[:, 1, 0] = 1.0
    W[:, 2, 2] = 1.0
    chord = np.array([0.0, -1.0, 1.0, 0.0])
    W[:, :, 1] = chord
    W[:, :, 3] = chord
    # at a: central (p, a, b), or one-sided (a, b, q) at an end or corner
    i = np.flatnonzero(has_p)
    w1 = h_e[i] / (h_m[i] * (h_m[i] + h_e[i]))
    w2 = h_m[i] / (h_e[i] * (h_m[i] + h_e[i]))
    W[i, :, 1] = h_e[i, None] * np.stack([-w1, w1 - w2, w2, 0 * w1], axis=1)
    i = np.flatnonzero(~has_p & has_q)
    he, hp = h_e[i], h_p[i]
    W[i, :, 1] = he[:, None] * np.stack(
        [0 * he, -(2 * he + hp) / (he * (he + hp)), (he + hp) / (he * hp),
         -he / (hp * (he + hp))], axis=1,
    )  # fmt: skip
    # at b: central (a, b, q), or one-sided (p, a, b)
    i = np.flatnonzero(has_q)
    v1 = h_p[i] / (h_e[i] * (h_e[i] + h_p[i]))
    v2 = h_e[i] / (h_p[i] * (h_e[i] + h_p[i]))
    W[i, :, 3] = h_e[i, None] * np.stack([0 * v1, -v1, v1 - v2, v2], axis=1)
    i = np.flatnonzero(~has_q & has_p)
    he, hm = h_e[i], h_m[i]
    W[i, :, 3] = he[:, None] * np.stack(
        [he / (hm * (he + hm)), -(he + hm) / (he * hm), (2 * he + hm) / (he * (he + hm)),
         0 * he], axis=1,
    )  # fmt: skip
    stencil = np.stack([pp, a, b, qq], axis=1)
    return MasterCurve(stencil=stencil, coeff=W @ _HERMITE_ETA)


def smooth_master_moments(
    vals: np.ndarray,
    jac: np.ndarray,
    xsp: np.ndarray,
    xmp: np.ndarray,
    case: np.ndarray,
    pair_master: np.ndarray,
    curve: MasterCurve,
) -> tuple[np.ndarray, np.ndarray]:
    """The pair moments of the faceted master in the element assembler's layout,
    ``vals`` (n_p, 10) = [Me (2 x 2), De (2), Q (2 x 2)] and ``jac`` (n_p, 10, 8), turned
    into those of the smoothed master: [Me, De, Q (2 x 4)] (n_p, 14) and their derivatives
    (n_p, 14, 12) with respect to (s1, s2, p, a, b, q). The curve's weights are fixed, so
    the neighbours p and q enter the moments only through the product with their
    coordinates (their columns are zero). ``xsp``, ``xmp`` (n_p, 4) and ``case`` are the
    pair coordinates and overlap flags of :func:`line2_pair_moments`."""
    from mortar_contact.conditions.operators import vectorised

    n_p = vals.shape[0]
    if vectorised(n_p):
        from mortar_contact.conditions._generated import smooth_line2_ref as ref

        R, dR = ref.line2_pair_power_moments(xsp, xmp, case)
    else:
        from mortar_contact.conditions._generated import smooth_line2 as gen

        R = np.empty((n_p, 8))
        dR = np.empty((n_p, 8, 8))
        gen.line2_pair_power_moments(xsp, xmp, case, R, dR)
    Q, dQ = curve.moments(R.reshape(n_p, 2, 4), dR.reshape(n_p, 2, 4, 8), pair_master)
    out = np.concatenate([vals[:, :6], Q.reshape(n_p, 8)], axis=1)
    d = np.zeros((n_p, 14, 12))
    # columns: slave (0..3) as before; the faceted master nodes a, b are stencil 1, 2
    cols = np.r_[0:4, 6:10]
    d[:, :6, cols] = jac[:, :6]
    d[:, 6:, cols] = dQ.reshape(n_p, 8, 8)
    return out, d
