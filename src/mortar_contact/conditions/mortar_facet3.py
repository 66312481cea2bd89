"""Dual-mortar operators of 3D facet contact (tri3 / quad4) and their linearisation.

The pair moments :math:`M_e, D_e, Q` of every segmented (slave facet, master facet) pair are
integrated on the cells of its clip polygon (``codegen/generate_mortar_facet3.py``) with a
triangle rule exact for the integrands of flat facets: degree 2 for tri3 on tri3, degree 4
when a quad4 takes part. Their derivatives include the variation of the auxiliary plane, of
the clip polygon and of the back projection. :mod:`mortar_contact.conditions.operators` then
builds the dual basis, D, M and the weighted gap.

Nodal normals are the normalised sums of the adjacent facet area vectors weighted by the
covered part of each facet (:mod:`mortar_contact.conditions.normals`).
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import scipy.sparse as sp

from mortar_contact.conditions._generated import mortar_facet3 as gen
from mortar_contact.conditions.normals import (
    FacetCoverage,
    NormalRule,
    facet3_normals,
    pair_coverage_derivative,
)
from mortar_contact.conditions.operators import (
    MortarOperators,
    add_normal_variation,
    assemble_operators,
    dual_coefficients,
    reference_weights,
    with_smoothed_gap,
)
from mortar_contact.segmentation.facet3 import Segmentation3D

#: Covered fraction of a slave element below which it carries no dual basis.
SLIVER = 1e-10

FACET_NAMES = {3: "tri3", 4: "quad4"}

#: Pair drivers run on two row blocks in parallel (they release the GIL) from this many
#: pairs on; below it one call is cheaper than the thread hand-over.
PARALLEL_MIN_PAIRS = 2000
_POOL: tuple[int, ThreadPoolExecutor] | None = None  # (pid that made it, pool)


def _threads() -> int:
    """Threads for the pair drivers: the cores this process may use, at most 2."""
    try:
        n = len(os.sched_getaffinity(0))
    except AttributeError:  # not on every platform
        n = os.cpu_count() or 1
    return min(2, n)


def _run_blocks(kernel, work: np.ndarray, args: tuple, shared: tuple[int, ...]) -> None:
    """``kernel(*args)`` on all rows, as one call or on two row blocks in parallel
    threads, split where half of the ``work`` rows (bool) lie behind. Every argument but
    those at the positions ``shared`` is sliced by rows; every row is written by one
    block, so the result is the same as one call's."""
    global _POOL
    count = int(np.count_nonzero(work))
    if count < PARALLEL_MIN_PAIRS or _threads() < 2:
        kernel(*args)
        return
    cut = int(np.flatnonzero(work)[count // 2])
    if _POOL is None or _POOL[0] != os.getpid():  # a forked child gets its own pool
        _POOL = (os.getpid(), ThreadPoolExecutor(max_workers=2))
    jobs = []
    for block in (slice(0, cut), slice(cut, work.shape[0])):
        sliced = [a if k in shared else a[block] for k, a in enumerate(args)]
        jobs.append(_POOL[1].submit(kernel, *sliced))
    for job in jobs:
        job.result()


# Symmetric triangle rules on the reference triangle {xi, eta >= 0, xi + eta <= 1}, weights
# summing to 1/2: degree 2 (3 points) and degree 4 (6 points, Dunavant 1985).
_A4 = (0.445948490915965, 0.091576213509771)
_W4 = (0.223381589678011, 0.109951743655322)


def _rule(degree: int) -> tuple[np.ndarray, np.ndarray]:
    if degree <= 2:
        p = np.array([[1 / 6, 1 / 6], [2 / 3, 1 / 6], [1 / 6, 2 / 3]])
        return p, np.full(3, 1 / 6)
    pts, w = [], []
    for a, wa in zip(_A4, _W4, strict=True):
        b = 1 - 2 * a
        pts += [[a, a], [b, a], [a, b]]
        w += [wa] * 3
    w = np.array(w)
    return np.array(pts), 0.5 * w / w.sum()


def pair_moments(
    xs_pairs: np.ndarray,
    xm_pairs: np.ndarray,
    seg: Segmentation3D,
    need: np.ndarray | None = None,
    out: tuple[np.ndarray, np.ndarray] | None = None,
    values: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """Moments ``[Me (ks*ks), De (ks), Q (ks*km)]`` of every segmented pair and their
    derivatives w.r.t. the ``3 (ks + km)`` pair coordinates.

    ``xs_pairs`` (n, ks, 3), ``xm_pairs`` (n, km, 3): current coordinates of each pair.
    ``need`` (n,) bool: the pairs whose derivatives are computed (default all; the other
    rows of ``jac`` are not written). ``out = (vals, jac)`` receives the result in place;
    ``values=False`` leaves the rows of ``vals`` with ``need`` False unwritten.
    """
    n, ks = xs_pairs.shape[:2]
    km = xm_pairs.shape[1]
    pair = f"{FACET_NAMES[ks]}_{FACET_NAMES[km]}"
    gp, gw = _rule(2 if ks == km == 3 else 4)
    nv = ks * ks + ks + ks * km
    if out is None:
        vals, jac = np.empty((n, nv)), np.empty((n, nv, 3 * (ks + km)))
    else:
        vals, jac = out
    need = np.ones(n, dtype=np.bool_) if need is None else np.asarray(need, dtype=np.bool_)
    if not n:
        return vals, jac
    args = (
        np.ascontiguousarray(xs_pairs.reshape(n, -1)),
        np.ascontiguousarray(xm_pairs.reshape(n, -1)),
        seg.n_vertices, seg.kind, seg.a, seg.b, gp, gw, need,
    )  # fmt: skip
    rule = (6, 7)  # gp, gw: the same for every row
    if need.any():
        _run_blocks(getattr(gen, f"pair_moments_{pair}"), need, (*args, vals, jac), rule)
    if values and not need.all():
        # the rows with need False
        _run_blocks(getattr(gen, f"pair_values_{pair}"), ~need, (*args, vals), rule)
    return vals, jac


def assemble_mortar_facet3(
    xs: np.ndarray,
    xm: np.ndarray,
    slave_facets: np.ndarray,
    master_facets: np.ndarray,
    seg: Segmentation3D,
    normals: np.ndarray | NormalRule,
    s_dofs: np.ndarray,
    m_dofs: np.ndarray,
    n_dofs: int,
    lam: np.ndarray | None = None,
    normal_derivative: sp.spmatrix | None = None,
    basis: str = "dual",
    rows: np.ndarray | None = None,
    reference_sizes: np.ndarray | None = None,
    derivatives: bool = True,
    master_surface=None,
) -> MortarOperators:
    """Assemble D, M, the weighted gap and their linearisation of a 3D interface.

    Parameters
    ----------
    xs, xm : (n_slave, 3), (n_master, 3)
        Current coordinates of the slave and master surface nodes.
    slave_facets, master_facets : (n_sf, 3 or 4), (n_mf, 3 or 4)
        Facet connectivity into the node arrays.
    seg : Segmentation3D
        Clip polygons of the candidate pairs at ``xs``, ``xm``.
    normals : (n_slave, 3) array, or a callable
        Nodal normals, or a rule that returns ``(normals, normal_derivative or None)``
        from the :class:`~mortar_contact.conditions.normals.FacetCoverage` of this
        segmentation.
    s_dofs, m_dofs : (n_slave, 3), (n_master, 3)
        Global DOFs of the surface nodes.
    lam : (n_slave,), optional
        Multipliers at which the force tangent ``C`` is evaluated.
    normal_derivative : (3 n_slave, n_dofs) sparse, optional
        Derivative of the nodal normals (:func:`nodal_normals`): adds the normal
        variation to ``G`` and ``C``.
    basis : ``"dual"`` or ``"standard"``
    rows : (n_slave,) bool, optional
        Slave nodes whose rows of ``G`` and ``dD`` are assembled (default all; see
        :func:`~mortar_contact.conditions.operators.with_derivative_rows`).
    reference_sizes : (n_sf,), optional
        Slave facet areas in the reference configuration: ``D_ref`` of the result then
        holds the covered parts :math:`\\int N_j` measured in the reference areas.
    derivatives : bool
        False: the values alone (D, M, the gap, B^T; no G, dD or C, now or later). Up to
        :data:`~mortar_contact.conditions.operators.NUMPY_MAX_PAIRS` pairs they are then
        computed in NumPy (:mod:`mortar_contact.conditions.facet3_numpy`), with no
        compiled kernel.
    master_surface : optional
        The smoothed master (``smoothing3d.quadratic_master_surface``): the gap and
        its derivative are then those of its patches, the forces the facets' (all pair
        derivatives are computed, by the kernels of
        ``codegen/generate_smooth_facet3.py``).
    """
    standard = basis == "standard"
    sub = seg.take(np.argsort(seg.slave_facet, kind="stable"))
    ps = np.ascontiguousarray(sub.slave_facet)
    pm = np.ascontiguousarray(sub.master_facet)
    xs_pairs, xm_pairs = xs[slave_facets[ps]], xm[master_facets[pm]]
    smoothed = None
    if master_surface is not None:
        from mortar_contact.conditions.smoothing3d import power_moments, split_moments

        faceted, smoothed = split_moments(
            *power_moments(xs_pairs, xm_pairs, sub), pm, master_surface,
            slave_facets.shape[1], master_facets.shape[1],
        )  # fmt: skip
    elif not derivatives:
        return _assemble_values(xs, xm, slave_facets, master_facets, sub, xs_pairs, xm_pairs,
                                normals, s_dofs, m_dofs, n_dofs, standard,
                                reference_sizes)  # fmt: skip
    # derivatives of the pairs of slave facets with a derivative row or a loaded node only
    hot = np.ones(xs.shape[0], dtype=bool) if rows is None else np.array(rows, dtype=bool)
    if lam is not None:
        hot |= np.asarray(lam) != 0.0
    have = np.any(hot[slave_facets[ps]], axis=1)
    if smoothed is None:
        vals, jac = pair_moments(xs_pairs, xm_pairs, sub, have)
    else:
        (vals, jac), have[:] = faceted, True

    def fill_jac(want: np.ndarray) -> None:
        """Derivatives of the pairs of the slave facets with a node in ``want``."""
        missing = np.any(want[slave_facets[ps]], axis=1) & ~have
        if missing.any():
            # in place, with the values of those pairs written to scratch: the operators
            # keep the values they were assembled from
            scratch = np.empty_like(vals)
            pair_moments(xs_pairs, xm_pairs, sub, missing, out=(scratch, jac), values=False)
            have[missing] = True

    ks = slave_facets.shape[1]
    n_sf = slave_facets.shape[0]
    nmom = ks * ks + ks
    me = np.zeros((n_sf, nmom))
    np.add.at(me, ps, vals[:, :nmom])
    if callable(normals):
        kk = ks * ks

        def d_covered() -> sp.csr_matrix:
            fill_jac(np.ones(xs.shape[0], dtype=bool))
            return pair_coverage_derivative(
                ps, pm, jac[:, kk : kk + ks].sum(axis=1), slave_facets, master_facets,
                s_dofs, m_dofs, n_dofs,
            )  # fmt: skip

        normals, normal_derivative = normals(
            FacetCoverage(covered=me[:, kk : kk + ks].sum(axis=1), d_covered=d_covered)
        )
    from mortar_contact.surface3d import facet_area_vectors

    area = np.linalg.norm(facet_area_vectors(xs, slave_facets), axis=1)
    covered = me[:, ks * ks :].sum(axis=1) > SLIVER * area
    a = np.zeros((n_sf, ks, ks))
    da = np.zeros((n_sf, ks * ks, nmom))
    if standard:
        a[:] = np.eye(ks)
    elif covered.any():
        ac = np.empty((int(covered.sum()), ks, ks))
        dac = np.empty((int(covered.sum()), ks * ks, nmom))
        dual_coefficients(np.ascontiguousarray(me[covered]), ks, ac, dac)
        a[covered] = ac
        da[covered] = dac

    def along_moments(directions, d_directions, lam_d, rows_d, moments, facets, fill):
        lam_arr = None if lam_d is None else np.asarray(lam_d, dtype=float)
        if rows_d is None and fill is not None:
            fill(np.ones(xs.shape[0], dtype=bool))
        out = assemble_operators(
            *moments, a, da, xs, xm, slave_facets, facets, ps, pm, directions,
            s_dofs, m_dofs, n_dofs, lam_arr, standard, rows=rows_d, fill_jac=fill,
        )  # fmt: skip
        if d_directions is not None:
            out = add_normal_variation(out, d_directions, xs, xm, lam_arr, s_dofs, m_dofs)
        return out

    def along(directions, d_directions=None, lam_d=None, rows_d=None):
        """The operators along ``directions`` (n_slave, 3): the weighted gap
        :math:`d_j\\cdot(\\sum_l M_{jl} x_l - \\sum_k D_{jk} x_k)`, its derivative (rows
        ``rows_d``, default all; with the variation ``d_directions``), the force per unit
        multiplier and the force tangent at ``lam_d``: along the normals, or a tangent.
        With a smoothed master the gap and its derivative are those of the patches."""
        out = along_moments(directions, d_directions, lam_d, rows_d, (vals, jac),
                            master_facets, fill_jac if smoothed is None else None)  # fmt: skip
        if smoothed is None:
            return out
        ms = along_moments(directions, d_directions, None, rows_d, smoothed,
                           master_surface.stencil, None)  # fmt: skip
        return with_smoothed_gap(out, ms)

    mo = along(normals, normal_derivative, lam, rows)
    mo.along = along
    mo.normal_derivative = normal_derivative
    return _with_coverage(mo, vals, me, ps, slave_facets, area, normals, reference_sizes)


def _with_coverage(mo, vals, me, ps, slave_facets, area, normals, reference_sizes):
    """``mo`` with the nodal normals it was assembled with, the covered fraction of every
    slave facet (from the element moments ``me``) and, given the reference facet areas,
    ``D_ref``: the covered parts of the shape-function integrals in reference sizes."""
    ks = slave_facets.shape[1]
    if reference_sizes is not None:
        mo.D_ref = reference_weights(vals[:, ks * ks : ks * ks + ks], ps, slave_facets,
                                     reference_sizes / area, mo.D.shape[0])  # fmt: skip
    mo.normals = normals
    mo.facet_coverage = np.minimum(me[:, ks * ks :].sum(axis=1) / area, 1.0)
    return mo


def _no_derivative():
    raise ValueError("assemble_mortar_facet3(derivatives=False) has no coverage derivative")


def _assemble_values(
    xs,
    xm,
    slave_facets,
    master_facets,
    sub,
    xs_pairs,
    xm_pairs,
    normals,
    s_dofs,
    m_dofs,
    n_dofs,
    standard,
    reference_sizes,
) -> MortarOperators:
    """The values of :func:`assemble_mortar_facet3` (``derivatives=False``): the pair
    moments, the dual coefficients :math:`A = D_e M_e^{-1}` and the operators, in NumPy up
    to ``NUMPY_MAX_PAIRS`` pairs, else by the compiled kernels."""
    from mortar_contact.conditions.operators import vectorised
    from mortar_contact.surface3d import facet_area_vectors

    n, ks = xs_pairs.shape[:2]
    km = xm_pairs.shape[1]
    ps, pm = np.ascontiguousarray(sub.slave_facet), np.ascontiguousarray(sub.master_facet)
    numpy_path = vectorised(n, 3, values_only=True)
    if numpy_path:
        from mortar_contact.conditions.facet3_numpy import pair_values

        gp, gw = _rule(2 if ks == km == 3 else 4)
        vals = pair_values(xs_pairs.reshape(n, 3 * ks), xm_pairs.reshape(n, 3 * km),
                           sub.n_vertices, sub.kind, sub.a, sub.b, gp, gw)  # fmt: skip
    else:
        vals, _ = pair_moments(xs_pairs, xm_pairs, sub, np.zeros(n, dtype=bool),
                               out=(np.empty((n, ks * ks + ks + ks * km)), None))  # fmt: skip
    n_sf = slave_facets.shape[0]
    nmom = ks * ks + ks
    me = np.zeros((n_sf, nmom))
    np.add.at(me, ps, vals[:, :nmom])
    if callable(normals):
        normals, _ = normals(FacetCoverage(covered=me[:, ks * ks :].sum(axis=1),
                                           d_covered=_no_derivative))  # fmt: skip
    area = np.linalg.norm(facet_area_vectors(xs, slave_facets), axis=1)
    covered = me[:, ks * ks :].sum(axis=1) > SLIVER * area
    a = np.zeros((n_sf, ks, ks))
    if standard:
        a[:] = np.eye(ks)
    elif covered.any():
        Me = me[covered, : ks * ks].reshape(-1, ks, ks)
        a[covered] = me[covered, ks * ks :, None] * np.linalg.inv(Me)
    no_jac = np.empty((n, 0, 0))
    da = np.zeros((n_sf, ks * ks, nmom)) if not numpy_path else np.empty((n_sf, 0, 0))
    mo = assemble_operators(
        vals, no_jac, a, da, xs, xm, slave_facets, master_facets, ps, pm, normals,
        s_dofs, m_dofs, n_dofs, None, standard, rows=np.zeros(xs.shape[0], dtype=bool),
        values_only=True,
    )  # fmt: skip
    return _with_coverage(mo, vals, me, ps, slave_facets, area, normals, reference_sizes)


def nodal_normals(
    x: np.ndarray,
    facets: np.ndarray,
    dofs: np.ndarray | None = None,
    n_dofs: int = 0,
) -> tuple[np.ndarray, sp.csr_matrix | None]:
    """Unit nodal normals of a tri3 / quad4 surface with every facet counted fully
    (:func:`~mortar_contact.conditions.normals.facet3_normals` without a coverage) and,
    when ``dofs`` (n_nodes, 3) is given, their derivative as a sparse (3 n_nodes, n_dofs)
    matrix (row 3 j + c)."""
    return facet3_normals(facets, x, None, dofs, n_dofs)
