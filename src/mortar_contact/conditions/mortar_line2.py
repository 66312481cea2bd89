"""Dual-mortar operators of 2D line2 contact and their consistent linearisation.

For slave node :math:`j` with nodal normal :math:`n_j`, the discrete mortar quantities are
(Popp, Gee, Wall 2009; Wohlmuth 2000)

.. math::
    D_{jj} = \\sum_e \\int_{\\gamma_e^{c}} N_j\\,ds,\\qquad
    M_{jl} = \\sum_e \\int_{\\gamma_e^{c}} \\Phi_j\\,\\hat N_l\\,ds,\\qquad
    \\tilde g_j = n_j\\cdot\\Big(\\sum_l M_{jl}\\,x_l - D_{jj}\\,x_j\\Big),

where :math:`\\gamma_e^c` is the part of slave element :math:`e` covered by master segments
and :math:`\\Phi_j = A_e N` is the dual basis built on that part, so D stays diagonal on
partly covered elements. The contact force of multipliers :math:`\\lambda_j` (pressure,
positive in compression) is :math:`f = B^T\\lambda` with
:math:`B^T_{(j),j} = -D_{jj} n_j` on the slave node and :math:`B^T_{(l),j} = M_{jl} n_j` on the
master nodes. The linearisation includes the variation of D, M and of the integration
domain (through the pair kernels) and, optionally, of the nodal normals.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp

from mortar_contact.conditions._generated import mortar_line2 as gen
from mortar_contact.conditions._generated import mortar_line2_ref as ref
from mortar_contact.conditions.normals import (
    FacetCoverage,
    NormalRule,
    pair_coverage_derivative,
)
from mortar_contact.conditions.operators import (
    MortarOperators,
    add_normal_variation,
    assemble_operators,
    reference_weights,
    vectorised,
    with_smoothed_gap,
)

if TYPE_CHECKING:
    from mortar_contact.conditions.smoothing import MasterCurve

#: Covered fraction of a slave element below which it carries no dual basis.
SLIVER = 1e-10


#: The operators of a line2 interface (the generic mortar operators).
MortarLine2 = MortarOperators

#: Position of the general moment layout [Me11, Me12, Me21, Me22, De1, De2, Q11..Q22] in
#: the line2 pair kernel's [Me11, Me12, Me22, De1, De2, Q11, Q12, Q21, Q22].
_LAYOUT = np.array([0, 1, 1, 2, 3, 4, 5, 6, 7, 8])


def assemble_mortar_line2(
    xs: np.ndarray,
    xm: np.ndarray,
    slave_facets: np.ndarray,
    master_facets: np.ndarray,
    pair_slave: np.ndarray,
    pair_master: np.ndarray,
    case: np.ndarray,
    normals: np.ndarray | NormalRule,
    s_dofs: np.ndarray,
    m_dofs: np.ndarray,
    n_dofs: int,
    lam: np.ndarray | None = None,
    normal_derivative: sp.spmatrix | None = None,
    basis: str = "dual",
    rows: np.ndarray | None = None,
    reference_sizes: np.ndarray | None = None,
    master_curve: MasterCurve | None = None,
    radial: bool = False,
) -> MortarLine2:
    """Assemble D, M, the weighted gap and their linearisation.

    Parameters
    ----------
    xs, xm : (n_slave, 2), (n_master, 2)
        Current coordinates of the slave and master surface nodes.
    slave_facets, master_facets : (n_sf, 2), (n_mf, 2)
        Surface facet connectivity into the node arrays.
    pair_slave, pair_master, case :
        The segmentation (pairs with a non-empty overlap and their overlap case flags).
    normals : (n_slave, 2) array, or a callable
        Nodal normals, or a rule that returns ``(normals, normal_derivative or None)``
        from the :class:`~mortar_contact.conditions.normals.FacetCoverage` of this
        segmentation (the covered-area weighted normals of
        :mod:`mortar_contact.conditions.normals`).
    s_dofs, m_dofs : (n_slave, 2), (n_master, 2)
        Global DOFs of the surface nodes (``-1`` is not allowed; use a dummy DOF).
    lam : (n_slave,), optional
        Multipliers at which the force tangent ``C`` is evaluated.
    normal_derivative : (2 n_slave, n_dofs) sparse, optional
        Derivative of the nodal normals (row 2 j + c): adds the normal variation to ``G``
        and ``C``.
    basis : ``"dual"`` (biorthogonal multipliers, D diagonal) or ``"standard"``
        (:math:`\\Phi_j = N_j`: :math:`D_{jk} = \\int N_j N_k`, :math:`M_{jl} = \\int N_j
        \\hat N_l`; ``D`` then holds the row sums :math:`\\int N_j` and ``Ds`` the matrix).
    rows : (n_slave,) bool, optional
        Slave nodes whose rows of ``G`` and ``dD`` are assembled (default all; see
        :func:`~mortar_contact.conditions.operators.with_derivative_rows`).
    reference_sizes : (n_sf,), optional
        Slave segment lengths in the reference configuration: ``D_ref`` of the result
        then holds the covered parts :math:`\\int N_j` measured in the reference lengths
        (the area of the nominal pressure).
    master_curve : optional
        The smoothed master (:func:`~mortar_contact.conditions.smoothing.hermite_master_curve`):
        ``M`` then integrates the dual basis against its Hermite weights, four master
        nodes per segment; the segmentation stays that of the faceted master.
    radial : bool
        Axisymmetric (r–z plane): every integral weighted by the slave radius
        (:mod:`mortar_contact.conditions.radial`); values only (the moments' derivatives are
        zero), for the reference configuration.
    """
    standard = basis == "standard"
    order = np.argsort(pair_slave, kind="stable")
    pair_slave = np.ascontiguousarray(pair_slave[order])
    pair_master = np.ascontiguousarray(pair_master[order])
    case = np.ascontiguousarray(case[order])
    n_sf = slave_facets.shape[0]
    npair = np.bincount(pair_slave, minlength=n_sf)
    n_p = pair_slave.shape[0]
    xsp = np.ascontiguousarray(xs[slave_facets[pair_slave]].reshape(n_p, 4))
    xmp = np.ascontiguousarray(xm[master_facets[pair_master]].reshape(n_p, 4))
    if radial:
        from mortar_contact.conditions.radial import line2_pair_moments_radial

        vals = line2_pair_moments_radial(xsp, xmp, case)
        jac = np.zeros((n_p, 9, 8))
    elif vectorised(n_p):
        vals, jac = (np.ascontiguousarray(v) for v in ref.line2_pair_moments(xsp, xmp, case))
    else:
        vals = np.empty((n_p, 9))
        jac = np.empty((n_p, 9, 8))
        gen.line2_pair_moments(xsp, xmp, case, vals, jac)
    me = np.zeros((n_sf, 5))
    np.add.at(me, pair_slave, vals[:, :5])
    if callable(normals):
        normals, normal_derivative = normals(
            FacetCoverage(
                covered=me[:, 3] + me[:, 4],
                d_covered=lambda: pair_coverage_derivative(
                    pair_slave, pair_master, jac[:, 3] + jac[:, 4], slave_facets,
                    master_facets, s_dofs, m_dofs, n_dofs,
                ),
            )
        )  # fmt: skip
    # an element covered on a sliver (below 1e-10 of its length) gets no dual basis: its
    # moment matrix is singular to round-off, and its share of D and M is negligible
    d = xs[slave_facets[:, 1]] - xs[slave_facets[:, 0]]
    length = np.hypot(d[:, 0], d[:, 1])
    # the measure of each slave facet (with the radius: its area per radian)
    measure = length * (0.5 * (xs[slave_facets[:, 0], 0] + xs[slave_facets[:, 1], 0])
                        if radial else 1.0)  # fmt: skip
    covered = (npair > 0) & (me[:, 3] + me[:, 4] > SLIVER * measure)
    a = np.zeros((n_sf, 2, 2))
    da = np.zeros((n_sf, 4, 6))
    if standard:
        a[:, 0, 0] = a[:, 1, 1] = 1.0  # Phi = N
    elif covered.any():
        nc = int(covered.sum())
        if vectorised(n_p):
            ac, dac = ref.line2_dual_coefficients(np.ascontiguousarray(me[covered]))
        else:
            ac = np.empty((nc, 4))
            dac = np.empty((nc, 4, 5))
            gen.line2_dual_coefficients(np.ascontiguousarray(me[covered]), ac, dac)
        a[covered] = ac.reshape(nc, 2, 2)
        # symmetric Me12 = Me21: its derivative is carried by the Me12 column alone
        da[covered] = np.stack(
            [dac[:, :, 0], dac[:, :, 1], np.zeros_like(dac[:, :, 0]), dac[:, :, 2],
             dac[:, :, 3], dac[:, :, 4]], axis=2,
        )  # fmt: skip

    # the moments in the layout of the element assembler, with the master nodes of each
    # pair: the faceted segment's two, and for the gap of a smoothed master the curve's
    # stencil of four
    faceted = (vals[:, _LAYOUT], jac[:, _LAYOUT], master_facets)
    smoothed = None
    if master_curve is not None:
        from mortar_contact.conditions.smoothing import smooth_master_moments

        smoothed = (
            *smooth_master_moments(*faceted[:2], xsp, xmp, case, pair_master, master_curve),
            master_curve.stencil,
        )

    def along_moments(directions, d_directions, lam_d, rows_d, moments):
        """The operators of :func:`along` from the pair ``moments`` (faceted or
        smoothed)."""
        lam_arr = None if lam_d is None else np.asarray(lam_d, dtype=float)
        op_vals, op_jac, op_mf = moments
        out = assemble_operators(
            op_vals, op_jac, a, da, xs, xm, slave_facets, op_mf,
            pair_slave, pair_master, directions, s_dofs, m_dofs, n_dofs, lam_arr, standard,
            rows=rows_d,
        )  # fmt: skip
        if d_directions is not None:
            out = add_normal_variation(out, d_directions, xs, xm, lam_arr, s_dofs, m_dofs)
        return out

    def along(directions, d_directions=None, lam_d=None, rows_d=None):
        """D, M, the weighted gap along ``directions`` (n_slave, 2),
        :math:`\\tilde g^d_j = d_j\\cdot(\\sum_l M_{jl} x_l - \\sum_k D_{jk} x_k)`, its
        derivative G (rows ``rows_d``, default all; with the variation ``d_directions`` of
        the directions when given), the force per unit multiplier and the force tangent C
        at ``lam_d``: the operators along the normals, or along a tangent. With a
        smoothed master the gap and G are those of the curve, the forces the facets'."""
        out = along_moments(directions, d_directions, lam_d, rows_d, faceted)
        if smoothed is None:
            return out
        return with_smoothed_gap(
            out, along_moments(directions, d_directions, None, rows_d, smoothed)
        )

    mo = along(normals, normal_derivative, lam, rows)
    if reference_sizes is not None:
        mo.D_ref = reference_weights(vals[:, 3:5], pair_slave, slave_facets,
                                     reference_sizes / length, xs.shape[0])  # fmt: skip
    mo.normals = normals
    mo.normal_derivative = normal_derivative
    mo.facet_coverage = np.minimum((me[:, 3] + me[:, 4]) / np.where(measure > 0, measure, 1.0),
                                   1.0)  # fmt: skip
    mo.along = along
    return mo
