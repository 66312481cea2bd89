"""Semi-smooth Newton method with active-set update for frictionless mortar contact.

Algorithm of one load step (Hüeber & Wohlmuth 2005; Popp et al. 2009, Alg. 1):

1. apply the prescribed displacements of the step; search candidate pairs once, with
   a radius per slave segment that follows its length and the prescribed motion;
2. at the current state: segment the pairs, assemble D, M, the weighted gap and their
   linearisation;
3. active set of the enforcement (:mod:`mortar_contact.solvers.enforcement`):
   :math:`\\mathcal A = \\{j : s\\lambda_j - \\varepsilon_j\\tilde g_j/D_{jj} > 0\\}`
   (ALM, min-type NCP function) or :math:`\\{j : \\tilde g_j < 0\\}` (penalty);
4. stop when the active set did not change, the force and gap residuals are below their
   tolerances and the last correction is small;
5. the enforcement's correction: the linearised system with the multipliers condensed
   out; update, go to 2.

With current kinematics (the default) steps 2–5 start from the solution of the
geometrically linear system. The interface back end solves that system exactly as an LCP
(one iteration); otherwise it runs through steps 2–5 with reference kinematics. The driver
does not branch on the enforcement: the parameter, the active set, the multipliers of a
state, the constraint rows and the correction are the enforcement object's.

In ``"nested"`` mode the active set of step 3 is frozen during an inner Newton loop and
updated only between passes. After convergence, slave nodes that penetrate the master
without a pair are detected; the step is then repeated with a doubled search radius.
"""

from __future__ import annotations

import logging
import time
from collections import defaultdict
from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np
import scipy.sparse as sp

from mortar_contact.conditions.operators import with_derivative_rows
from mortar_contact.errors import ConvergenceError
from mortar_contact.search import find_pairs, penetrating_unpaired
from mortar_contact.segmentation import segment_line2
from mortar_contact.solvers.condensation import MIN_FREE_NORMAL
from mortar_contact.solvers.enforcement import normal_enforcement
from mortar_contact.solvers.linear import make_linear_solver

if TYPE_CHECKING:
    from mortar_contact.results import StepResult
    from mortar_contact.system import DiscreteSystem

log = logging.getLogger(__name__)

#: A slave node with D_jj below this fraction of its tributary length (area in 3D) carries
#: no multiplier.
MIN_COVERAGE = 1e-10

#: The displacement criterion compares |du| with max(|u|, DU_FLOOR h_min sqrt(n)): near
#: u = 0 a relative test would chase round-off.
DU_FLOOR = 1e-10
MAX_RESEARCH = 3
#: A relative force residual above this stops the step as diverged.
DIVERGED = 1e8
#: The step stops as diverged when the residual grows by more than GROWTH_FACTOR in this
#: many successive iterations of one kinematics phase.
GROWTH_LIMIT = 3
GROWTH_FACTOR = 2.0
#: The geometrically linear predictor (iterated, when no exact LCP solve is available)
#: hands over once a solve changes at most this share of its active set: the current
#: kinematics move the contact edge by more than that anyway.
PREDICTOR_SETTLED = 0.05
#: The force residual counts as converged below this many eps |K| |u| (round-off level).
ROUNDOFF_FACTOR = 1e3


@dataclass
class _PairData:
    """Per-pair arrays fixed during a step."""

    s_nodes: np.ndarray
    m_nodes: np.ndarray
    s_dofs: np.ndarray
    m_dofs: np.ndarray
    sf: np.ndarray
    mf: np.ndarray
    #: candidate pairs, sorted by slave facet, then master facet (find_pairs; the extra
    #: pairs of a repeated step are merged by np.unique)
    cand_s: np.ndarray
    cand_m: np.ndarray
    h: np.ndarray
    #: local mesh size of every slave node (Surface.element_sizes, reference geometry)
    h_elem: np.ndarray
    w: np.ndarray
    eps: np.ndarray
    #: slave facet sizes (length, area) in the reference configuration
    size0: np.ndarray
    #: the nodal normals of the reference configuration, weighted by its coverage (set by
    #: the first evaluation there, :func:`_reference_base`)
    normals0: np.ndarray | None = None
    #: per slave node: the axis of the symmetry plane it lies on, or -1
    #: (conditions.normals.symmetry_plane_nodes)
    planes: np.ndarray | None = None
    #: the smoothed master (conditions.smoothing.MasterCurve), or None for the faceted one
    master_curve: object | None = None
    #: quadratic surfaces (SurfaceLine3, QuadraticSurface3D): the quadratic facets of the slave
    #: and the master, of which ``sf`` and ``mf`` are the flat pieces (a linear side of a
    #: 3D quadratic pair: its facets); None for linear pairs
    sf3: np.ndarray | None = None
    mf3: np.ndarray | None = None
    #: the facet families (slave, master) of a pair with a quadratic side ("tri6", "line3", ...)
    families: tuple[str, str] | None = None
    #: axisymmetric pair (r–z plane): the mortar integrals weighted by the radius
    radial: bool = False


def _normal_rule(surface, xs: np.ndarray, s_dofs: np.ndarray, n_dofs: int, derivative: bool,
                 planes: np.ndarray | None = None):  # fmt: skip
    """The covered-area weighted nodal normals of a slave surface at the coordinates
    ``xs`` (:mod:`mortar_contact.conditions.normals`), as the rule the assemblers call
    with the coverage of their segmentation; with ``derivative`` it also returns the
    sparse derivative of the normals. The nodes on a symmetry plane (``planes``,
    :func:`~mortar_contact.conditions.normals.symmetry_plane_nodes`) have their normals
    turned into it."""
    from mortar_contact.conditions.normals import (
        facet3_normals,
        in_symmetry_planes,
        line2_normals,
    )

    dofs = s_dofs if derivative else None
    if xs.shape[1] == 3:
        rule = lambda cov: facet3_normals(surface.facets, xs, cov, dofs, n_dofs)  # noqa: E731
    else:
        rule = lambda cov: line2_normals(surface, xs, cov, dofs, n_dofs)  # noqa: E731
    if planes is None or not np.any(planes >= 0):
        return rule
    return lambda cov: in_symmetry_planes(*rule(cov), planes)


#: Wall time of the phases of the step being solved (search, segmentation, kernels,
#: factorisation: the linear back end's set-up, linear_solve), reset by ``solve_step``.
_TIMINGS: dict = defaultdict(float)


def _operators(pd: _PairData, xs, xm, normals, n_dofs: int, basis: str,
               values_only: bool = False, seg=None):  # fmt: skip
    """Segment the candidate pairs at the current coordinates and assemble the values of
    the mortar operators (2D line2 or 3D tri3 / quad4): no rows of G and dD and no C, which
    :meth:`_Contact.with_rows` and :meth:`_Contact.with_multipliers` add from the stored
    pair moments for a state that goes on to a solve. ``normals``: the nodal normals, or
    the rule that computes them (and their derivative) from the coverage of this
    segmentation. ``values_only``: a state whose derivatives are never asked for (the
    reference operators), which a 3D interface may then assemble without compiling.
    ``seg``: the segmentation of these coordinates when it is at hand (it does not depend
    on the normals); the operators keep theirs as ``mo.segmentation``."""
    rows = np.zeros(pd.s_nodes.shape[0], dtype=bool)
    t0 = time.perf_counter()
    if xs.shape[1] == 3:
        from mortar_contact.conditions.mortar_facet3 import assemble_mortar_facet3
        from mortar_contact.segmentation.facet3 import segment_candidates

        if seg is None:
            seg = segment_candidates(xs, pd.sf, xm, pd.mf, pd.cand_s, pd.cand_m)
        t1 = time.perf_counter()
        if pd.sf3 is not None:
            from mortar_contact.conditions.mortar_quadratic3 import assemble_mortar_quadratic3

            out = assemble_mortar_quadratic3(
                xs, xm, pd.sf3, pd.mf3, pd.families, seg, normals, pd.s_dofs, pd.m_dofs,
                n_dofs, rows=rows, reference_sizes=pd.size0, derivatives=not values_only,
            )  # fmt: skip
        else:
            out = assemble_mortar_facet3(
                xs, xm, pd.sf, pd.mf, seg, normals, pd.s_dofs, pd.m_dofs, n_dofs,
                basis=basis, rows=rows, reference_sizes=pd.size0, derivatives=not values_only,
                master_surface=pd.master_curve,
            )  # fmt: skip
    else:
        from mortar_contact.conditions.mortar_line2 import assemble_mortar_line2

        if seg is None:
            seg = segment_line2(xs[pd.sf[pd.cand_s]], xm[pd.mf[pd.cand_m]], pd.cand_s,
                                pd.cand_m)  # fmt: skip
        t1 = time.perf_counter()
        if pd.sf3 is not None:
            from mortar_contact.conditions.mortar_line3 import assemble_mortar_line3

            out = assemble_mortar_line3(
                xs, xm, pd.sf3, pd.mf3, seg.slave_facet, seg.master_facet, seg.case, normals,
                pd.s_dofs, pd.m_dofs, n_dofs, rows=rows, reference_sizes=pd.size0,
                families=pd.families,
            )  # fmt: skip
        else:
            out = assemble_mortar_line2(
                xs, xm, pd.sf, pd.mf, seg.slave_facet, seg.master_facet, seg.case, normals,
                pd.s_dofs, pd.m_dofs, n_dofs, basis=basis, rows=rows,
                reference_sizes=pd.size0, master_curve=pd.master_curve, radial=pd.radial,
            )  # fmt: skip
    t2 = time.perf_counter()
    _TIMINGS["segmentation"] += t1 - t0
    _TIMINGS["kernels"] += t2 - t1
    out.segmentation = seg
    return out


def _tributary(surface, x: np.ndarray, radial: bool = False) -> np.ndarray:
    """Integral of each nodal shape function over the surface (length in 2D, area in 3D;
    ``radial``: weighted by the radius, the area per radian of an axisymmetric surface)."""
    if radial:
        from mortar_contact.conditions.radial import radial_tributary

        return radial_tributary(surface.facets, x)
    return surface.tributary_areas(x) if x.shape[1] == 3 else surface.tributary_lengths(x)


def _pair_data(system, pair, u0: np.ndarray, reach, extra=None) -> _PairData:
    """Candidate pairs at ``u0`` within ``reach = (radius, margin)`` (plus the ``extra``
    pairs ``(cs, cm)`` found missing at the end of an earlier attempt) and the per-node
    data of one contact pair."""
    x = system.contact_coordinates(u0)
    s_nodes = system.surface_nodes(pair.slave)
    m_nodes = system.surface_nodes(pair.master)
    xs, xm = x[s_nodes], x[m_nodes]
    t0 = time.perf_counter()
    cs, cm = find_pairs(xs, pair.slave.facets, xm, pair.master.facets, reach[0],
                        margin=reach[1])  # fmt: skip
    if extra is not None:
        both = np.unique(np.concatenate([np.stack([cs, cm]), np.stack(extra)], axis=1), axis=1)
        cs, cm = both[0], both[1]
    _TIMINGS["search"] += time.perf_counter() - t0
    w = _tributary(pair.slave, system.X[s_nodes])
    h_elem = pair.slave.element_sizes(system.X[s_nodes])
    # a length per slave node: the tributary length in 2D, the local facet size in 3D
    h = w if xs.shape[1] == 2 else h_elem
    radial = bool(getattr(pair.slave.solid, "axisymmetric", False))
    if radial and system.settings.geometry != "reference":
        from mortar_contact.errors import ContactInputError

        raise ContactInputError(
            f"NewtonSettings field 'geometry' = {system.settings.geometry!r}: axisymmetric "
            "contact takes geometry='reference' (small strain, reference mortar integrals)"
        )
    if radial:
        # the tributary of the weighted D (area per radian); h stays a length
        w = _tributary(pair.slave, system.X[s_nodes], True)
    eps = normal_enforcement(system.formulation).parameter(pair.e_min, h_elem, h)
    adapted = system.adapted_parameters.get(id(pair))
    if adapted is not None and adapted.shape == eps.shape:
        # ALM(adaptive=True): the parameters the last converged step left
        eps = adapted
    X = system.X[s_nodes]
    size0 = pair.slave.facet_areas(X) if xs.shape[1] == 3 else pair.slave.facet_lengths(X)
    from mortar_contact.conditions.normals import symmetry_plane_nodes

    s_dofs = system.node_dofs[s_nodes]
    return _PairData(
        s_nodes=s_nodes, m_nodes=m_nodes, s_dofs=s_dofs,
        m_dofs=system.node_dofs[m_nodes], sf=pair.slave.facets, mf=pair.master.facets,
        cand_s=cs, cand_m=cm, h=h, h_elem=h_elem, w=w, eps=eps, size0=size0,
        planes=symmetry_plane_nodes(pair.slave, s_dofs, system.dof_to_free),
        master_curve=_master_curve(system, pair, m_nodes),
        sf3=_quadratic_facets(pair, "slave"), mf3=_quadratic_facets(pair, "master"),
        families=(pair.slave.family, pair.master.family), radial=radial,
    )  # fmt: skip


def _quadratic_facets(pair, side: str):
    """The quadratic facets of a pair's slave or master (SurfaceLine3, QuadraticSurface3D), or
    None for linear surfaces; a linear side of a pair with a quadratic one gives its
    facets (line2, tri3; ContactPair refuses the other mixed pairs)."""
    surface = pair.slave if side == "slave" else pair.master
    if hasattr(surface, "facets3"):
        return surface.facets3
    other = pair.master if side == "slave" else pair.slave
    if hasattr(other, "facets3"):
        return surface.facets
    return None


def _master_curve(system, pair, m_nodes: np.ndarray):
    """The smoothed master of a pair with ``smooth_master`` over the reference
    coordinates of its nodes ``m_nodes`` (2D: the Hermite curve of
    :mod:`mortar_contact.conditions.smoothing`; 3D: the quadratic patches of
    :mod:`mortar_contact.conditions.smoothing3d`), built once per system, else None."""
    if not pair.smooth_master:
        return None
    cache = system.master_surfaces
    if id(pair) not in cache:
        Xm = system.X[m_nodes]
        if Xm.shape[1] == 2:
            from mortar_contact.conditions.smoothing import hermite_master_curve as build
        else:
            from mortar_contact.conditions.smoothing3d import quadratic_master_surface as build
        cache[id(pair)] = build(Xm, pair.master.facets)
    return cache[id(pair)]


@dataclass
class _Contact:
    """Stacked mortar quantities of all pairs at one state."""

    D: np.ndarray
    #: the covered parts of the slave shape functions in reference facet sizes (the area
    #: of the nominal pressure, MortarOperators.D_ref)
    D_ref: np.ndarray
    gap: np.ndarray
    normals: np.ndarray
    Bt: sp.csr_matrix
    G: sp.csr_matrix
    dD: sp.csr_matrix
    C: sp.csr_matrix | None  # None until with_multipliers (a converged state needs none)
    sdofs: np.ndarray
    h: np.ndarray
    w: np.ndarray
    eps: np.ndarray
    #: the operators of each pair, from which with_rows and with_multipliers build the
    #: tangent (None for the reference kinematics, whose G and C are fixed)
    parts: list | None = None
    #: the mortar operators of each pair at this state's pairing (the reference ones for
    #: the reference kinematics), for the results
    mortar: list | None = None
    #: per pair: the covered fraction of every slave facet
    facet_coverage: list | None = None
    #: ALM: the coverage penalty of the slave nodes covered on a sliver, inf where the
    #: constraint is exact (formulation.coverage_penalty); None for penalty
    #: (set by the enforcement, ncp.AugmentedNormal.with_coverage)
    eps_soft: np.ndarray | None = None
    #: its derivative with respect to the covered share (0 where exact)
    eps_soft_slope: np.ndarray | None = None
    #: the gap's constraint matrix where it is not Bt (MortarOperators.Bg: a smoothed
    #: master), stacked over the pairs; None when every pair's is Bt
    Bg: sp.csr_matrix | None = None
    #: the row transformation that makes the slave block of Bt diagonal where a pair's
    #: dual basis is built on a transformed slave basis (MortarOperators.slave_rows, all
    #: pairs in one (n_dofs, n_dofs) matrix); None when no pair has one
    slave_rows: sp.csr_matrix | None = None

    def with_rows(self, rows: np.ndarray) -> _Contact:
        """This state with the rows of G and dD of the slave nodes ``rows`` (stacked
        mask): the constraint rows of a Newton system, known only after the active-set
        update. Derivative rows of nodes far from contact are never built."""
        if self.parts is None:
            return self
        t0 = time.perf_counter()
        parts, off = [], 0
        for mo in self.parts:
            n = mo.D.shape[0]
            parts.append(with_derivative_rows(mo, rows[off : off + n]))
            off += n
        _TIMINGS["kernels"] += time.perf_counter() - t0
        return replace(
            self, G=sp.vstack([m.G for m in parts]).tocsr(),
            dD=sp.vstack([m.dD for m in parts]).tocsr(), parts=parts,
        )  # fmt: skip

    def with_multipliers(self, lam: np.ndarray) -> _Contact:
        """This state with the force tangent C = d(B^T lam)/du at the multipliers ``lam``,
        from the stored pair moments (only a state that goes on to a solve needs it)."""
        if self.parts is None:
            return self
        n_dofs = self.Bt.shape[0]
        if not np.any(lam):
            return replace(self, C=sp.csr_matrix((n_dofs, n_dofs)))
        t0 = time.perf_counter()
        Cs, off = [], 0
        for mo in self.parts:
            n = mo.D.shape[0]
            Cs.append(mo.force_tangent(lam[off : off + n]))
            off += n
        _TIMINGS["kernels"] += time.perf_counter() - t0
        return replace(self, C=sum(Cs[1:], Cs[0]).tocsr())


def _evaluate(system, pdata: list[_PairData], pairs, u, nv: bool, base=None) -> _Contact:
    """Values of the mortar quantities at ``u``: D, gap, B^T (no rows of G and dD, no C;
    the iteration adds them for a state it solves from)."""
    if base is not None:
        return _evaluate_reference(system, base, u)
    return _evaluate_current(system, pdata, pairs, u, nv)


def _evaluate_current(system, pdata, pairs, u, nv: bool = False,
                      values_only: bool = False) -> _Contact:  # fmt: skip
    """Values of the mortar quantities at the current coordinates (see :func:`_operators`;
    C is None until :meth:`_Contact.with_multipliers`; ``values_only``: never)."""
    x = system.contact_coordinates(u)
    parts = []
    for pd, pair in zip(pdata, pairs, strict=True):
        xs, xm = x[pd.s_nodes], x[pd.m_nodes]
        if nv or pd.normals0 is None:
            # current normals (with their derivative), or the reference ones at the first
            # evaluation of a step, which is at the reference configuration
            normals = _normal_rule(pair.slave, xs, pd.s_dofs, system.n_dofs, nv, pd.planes)
        else:
            normals = pd.normals0
        basis = system.formulation.basis
        mo = _operators(pd, xs, xm, normals, system.n_dofs, basis, values_only)
        if not nv and pd.normals0 is None and system.settings.normal_source == "master":
            # the master's normals through the mortar projection of this configuration
            n = _master_normals(pair.master, xm, mo)
            mo = _operators(pd, xs, xm, n, system.n_dofs, basis, values_only, mo.segmentation)
        n = mo.normals
        if not nv and pd.normals0 is None:
            pd.normals0 = n
        parts.append((mo, n))
    c = _Contact(
        D=np.concatenate([m.D for m, _ in parts]),
        D_ref=np.concatenate([m.D_ref for m, _ in parts]),
        gap=np.concatenate([m.gap for m, _ in parts]),
        normals=np.concatenate([n for _, n in parts]),
        Bt=sp.hstack([m.Bt for m, _ in parts]).tocsr(),
        G=sp.vstack([m.G for m, _ in parts]).tocsr(),
        dD=sp.vstack([m.dD for m, _ in parts]).tocsr(),
        C=None,
        sdofs=np.concatenate([pd.s_dofs for pd in pdata]),
        h=np.concatenate([pd.h for pd in pdata]),
        w=np.concatenate([pd.w for pd in pdata]),
        eps=np.concatenate([pd.eps for pd in pdata]),
        parts=[m for m, _ in parts],
        mortar=[m for m, _ in parts],
        facet_coverage=[m.facet_coverage for m, _ in parts],
        Bg=None if all(m.Bg is None for m, _ in parts)
        else sp.hstack([m.Bt if m.Bg is None else m.Bg for m, _ in parts]).tocsr(),
        slave_rows=_slave_rows([m for m, _ in parts], system.n_dofs),
    )  # fmt: skip
    return normal_enforcement(system.formulation).with_coverage(c)


def _slave_rows(parts: list, n_dofs: int) -> sp.csr_matrix | None:
    """The pairs' slave row transformations in one matrix, :math:`I + \\sum_p (P_p - I)`
    (they act on the DOFs of different slave surfaces), or None when no pair has one."""
    rows = [m.slave_rows for m in parts if getattr(m, "slave_rows", None) is not None]
    if not rows:
        return None
    eye = sp.identity(n_dofs, format="csr")
    return (eye + sum((P - eye for P in rows[1:]), rows[0] - eye)).tocsr()


def _master_normals(master, xm: np.ndarray, mo) -> np.ndarray:
    r"""Slave nodal normals from the master surface: :math:`n_j = -v_j/|v_j|`,
    :math:`v_j = \sum_l M_{jl}\,\hat n_l` with the master's geometric nodal normals
    :math:`\hat n_l` (of each part of a union); the slave normal of ``mo`` where the row
    of M is empty (no master covers the node)."""
    from mortar_contact.conditions.normals import facet3_normals, line2_normals
    from mortar_contact.surface import surface_parts

    parts, off = [], 0
    for part in surface_parts(master):
        x = xm[off : off + part.n_nodes]
        off += part.n_nodes
        parts.append(facet3_normals(part.facets, x)[0] if xm.shape[1] == 3
                     else line2_normals(part, x)[0])  # fmt: skip
    v = -(mo.M @ np.concatenate(parts))
    size = np.linalg.norm(v, axis=1)
    ok = size > 0.0
    return np.where(ok[:, None], v / np.where(ok, size, 1.0)[:, None], mo.normals)


def _reference_base(system, pdata, pairs):
    """Mortar quantities at the undeformed configuration (computed once per step)."""
    for pd in pdata:
        pd.normals0 = None  # weighted by the coverage of this step's candidate pairs
    u0 = np.zeros(system.n_dofs)
    c0 = _evaluate_current(system, pdata, pairs, u0, values_only=True)
    return c0, (c0.Bt if c0.Bg is None else c0.Bg).T.tocsr()


def _evaluate_reference(system, base, u) -> _Contact:
    """Geometrically linear kinematics: D, M, normals at the undeformed configuration X,
    so :math:`\\tilde g(u) = \\tilde g(X) + B\\,u` with :math:`B = (B^T)^T` (that of the
    smoothed gap, ``Bg``, where a master is smoothed), and no geometric stiffness (C = 0,
    dD = 0)."""
    c0, B = base
    n = system.n_dofs
    return _Contact(
        D=c0.D, D_ref=c0.D_ref, gap=c0.gap + B @ u, normals=c0.normals, Bt=c0.Bt, G=B,
        dD=sp.csr_matrix((c0.D.shape[0], n)), C=sp.csr_matrix((n, n)),
        sdofs=c0.sdofs, h=c0.h, w=c0.w, eps=c0.eps, eps_soft=c0.eps_soft,
        eps_soft_slope=c0.eps_soft_slope, facet_coverage=c0.facet_coverage, mortar=c0.mortar,
        Bg=c0.Bg, slave_rows=c0.slave_rows,
    )  # fmt: skip


def search_radii(system, u0: np.ndarray, u_target: np.ndarray) -> list[tuple]:
    """Search reach ``(radius, margin)`` of every slave segment of each pair.

    Along the slave normal: the segment length (the tilt of a curved surface over one
    segment) plus 1.5 times the largest prescribed motion of the step, which bounds how
    far a gap can close (``settings.search_radius`` replaces both). Along the surface: a
    quarter of the segment length plus that motion, for the sliding within the step (a
    master facet whose projection meets the slave facet at a normal distance below the
    radius is found with no margin at all). Pairs that the converged state overlaps but
    the search missed are added by :func:`solve_step`, which then repeats the step."""
    x = system.contact_coordinates(u0)
    du = (u_target - u0)[system.fixed]
    motion = float(np.abs(du).max()) if du.size else 0.0
    out = []
    for p in system.pairs:
        if system.settings.search_radius is not None:
            radius = np.full(p.slave.n_facets, float(system.settings.search_radius))
            out.append((radius, radius))
            continue
        xs = x[system.surface_nodes(p.slave)]
        length = p.slave.facet_sizes(xs) if xs.shape[1] == 3 else p.slave.facet_lengths(xs)
        out.append((length + 1.5 * motion, 0.25 * length + motion))
    return out


def _missed_pairs(pd: _PairData, x: np.ndarray, reach, active: np.ndarray):
    """Overlapping pairs ``(cs, cm)`` of the state ``x`` that are not candidates of ``pd``,
    on slave facets with an active node (None when there are none)."""
    xs, xm = x[pd.s_nodes], x[pd.m_nodes]
    t0 = time.perf_counter()
    hot = np.flatnonzero(np.any(active[pd.sf], axis=1))
    if hot.size == 0:
        return None
    # at the state itself no sliding is left to cover: an overlapping master facet meets
    # the slave facet's prism of half-height r, so the search needs no surface margin
    cs, cm = find_pairs(xs, pd.sf[hot], xm, pd.mf, reach[0][hot], margin=0.0)
    cs = hot[cs]
    n_mf = pd.mf.shape[0]
    keys = pd.cand_s * n_mf + pd.cand_m  # sorted, as the candidates are
    query = cs * n_mf + cm
    if keys.size:
        new = keys[np.minimum(np.searchsorted(keys, query), keys.size - 1)] != query
    else:
        new = np.ones(query.shape, dtype=bool)
    _TIMINGS["search"] += time.perf_counter() - t0
    if not new.any():
        return None
    cs, cm = cs[new], cm[new]
    if xs.shape[1] == 3:
        from mortar_contact.segmentation.facet3 import segment_candidates

        seg = segment_candidates(xs, pd.sf, xm, pd.mf, cs, cm)
    else:
        seg = segment_line2(xs[pd.sf[cs]], xm[pd.mf[cm]], cs, cm)
    if seg.slave_facet.size == 0:
        return None
    return seg.slave_facet, seg.master_facet


def _merge_pairs(a, b):
    """Union of two optional pair lists ``(cs, cm)``."""
    if a is None or b is None:
        return b if a is None else a
    return np.concatenate([a[0], b[0]]), np.concatenate([a[1], b[1]])


def solve_step(system: DiscreteSystem, load_factor: float) -> StepResult:
    """Solve one load step; returns a StepResult or raises ConvergenceError."""
    from mortar_contact.results import StepResult

    _TIMINGS.clear()
    u0 = system.u.copy()
    target = u0.copy()
    target[system.fixed] = system.prescribed(load_factor)[system.fixed]
    if not system.pairs:
        return _elastic_step(system, target, load_factor)
    linear = system.settings.geometry == "reference"
    # the reference kinematics pair the undeformed surfaces: search there, with the reach
    # of the whole prescribed motion from X
    u_search = np.zeros_like(u0) if linear else u0
    radii = search_radii(system, u_search, target)
    extra = [None] * len(system.pairs)
    if system.finite_strain:
        from mortar_contact.solvers.finite_strain import first_iterate

        target = first_iterate(system, u0, target)
    for attempt in range(MAX_RESEARCH + 1):
        pdata = [_pair_data(system, p, u_search, r, e)
                 for p, r, e in zip(system.pairs, radii, extra, strict=True)]  # fmt: skip
        st, active, c = _newton(system, pdata, target, load_factor)
        u, lam, history = st.u, st.lam, st.history
        x = system.contact_coordinates(u)
        offs = np.cumsum([0] + [pd.s_nodes.shape[0] for pd in pdata])
        found = [
            None if linear else _missed_pairs(pd, x, r, active[offs[k] : offs[k + 1]])
            for k, (pd, r) in enumerate(zip(pdata, radii, strict=True))
        ]
        if any(f is not None for f in found):
            n_new = sum(f[0].size for f in found if f is not None)
            if attempt < MAX_RESEARCH:
                log.warning("%d overlapping pairs of the converged state were not candidates; "
                            "step repeated with them", n_new)  # fmt: skip
                extra = [_merge_pairs(e, f) for e, f in zip(extra, found, strict=True)]
                continue
            log.warning("%d overlapping pairs of the converged state are still not candidates "
                        "after %d repeats; the step keeps the last solution",
                        n_new, MAX_RESEARCH)  # fmt: skip
        missing = []
        for pd in pdata:
            covered = np.zeros(pd.s_nodes.shape[0], dtype=bool)
            covered[pd.sf[pd.cand_s].ravel()] = True
            cand = np.flatnonzero(~covered)
            tol = 1e-6 * float(pd.h.min())
            bad = penetrating_unpaired(x[pd.s_nodes], cand, x[pd.m_nodes], pd.mf, tol)
            missing.extend(bad.tolist())
        if not missing:
            break
        r_max = max(float(r.max()) for r, _ in radii)
        if attempt == MAX_RESEARCH:
            raise ConvergenceError(
                f"{len(missing)} slave nodes penetrate the master without a contact pair even "
                f"with search radii up to {r_max:.3g}; set NewtonSettings(search_radius=...)",
                history,
            )
        log.warning("%d slave nodes penetrate without a pair; search radii doubled (max %.3g)",
                    len(missing), 2 * r_max)  # fmt: skip
        radii = [(2.0 * r, 2.0 * m) for r, m in radii]
    contact = _contact_results(system, pdata, c, lam, active, u, st.gap_start)
    return StepResult(
        u=u,
        multipliers=[r.multiplier for r in contact],
        active=[r.active for r in contact],
        newton_iterations=st.n_solves,
        predictor_passes=st.predictor_passes,
        linear_solver=st.linear_solver,
        timings=dict(_TIMINGS),
        history=history,
        weights=[r.weight for r in contact],
        pressure=[r.pressure for r in contact],
        size_ratio=[
            _size_ratio(system, pair, pd, x, active[offs[k] : offs[k + 1]])
            for k, (pair, pd) in enumerate(zip(system.pairs, pdata, strict=True))
        ],
        contact=contact,
    )


def adapt_parameters(system, contact: list, lam_start: list) -> None:
    """``ALM(adaptive=True)``: the parameters of every pair's slave nodes for the next
    step, from the converged ``contact`` results of this one and the multipliers
    ``lam_start`` it started from (:meth:`AugmentedNormal.adapted`), kept in
    ``system.adapted_parameters``."""
    enf = normal_enforcement(system.formulation)
    for pair, res, lam0 in zip(system.pairs, contact, lam_start, strict=True):
        X = system.X[system.surface_nodes(pair.slave)]
        h_elem = pair.slave.element_sizes(X)
        eps = system.adapted_parameters.get(id(pair))
        if eps is None or eps.shape != h_elem.shape:
            eps = enf.parameter(pair.e_min, h_elem, h_elem)
        if res.gap_start is None:
            continue
        system.adapted_parameters[id(pair)] = enf.adapted(
            eps, lam0, res.multiplier, res.gap_start, res.gap, res.active, pair.e_min, h_elem
        )


def _contact_results(system, pdata, c: _Contact, lam, active, u, gap_start=None) -> list:
    r"""One :class:`~mortar_contact.results.ContactResult` per pair at the converged state:
    the slave force :math:`f = B^T\lambda` on the slave DOFs, the nominal pressure
    :math:`p^0_j = -n_j\cdot f_j / D^0_j` (dual multipliers: :math:`D_{jj}\lambda_j /
    D^0_j`; zero where nothing is covered; on a transformed slave basis f are the forces
    of its nodal unknowns, ``slave_rows`` f) and the nodal gap."""
    from mortar_contact.results import ContactResult

    force = c.Bt @ lam
    f = force[c.sdofs]  # (n_slave, dim) force on each slave node
    u_nodes = u[system.node_dofs]
    # a transformed slave basis: the pressure from the forces of its nodal unknowns
    f_dual = f if c.slave_rows is None else (c.slave_rows @ force)[c.sdofs]
    fn = -np.einsum("ij,ij->i", f_dual, c.normals)
    covered = c.D > 0
    pressure = np.where(c.D_ref > 0, fn / np.where(c.D_ref > 0, c.D_ref, 1.0), 0.0)
    gap = np.where(covered, c.gap / np.where(covered, c.D, 1.0), np.nan)
    x_all = system.coordinates(u)
    out, off = [], 0
    for k, (pd, pair) in enumerate(zip(pdata, system.pairs, strict=True)):
        sl = slice(off, off + pd.s_nodes.shape[0])
        off = sl.stop
        xs = x_all[pd.s_nodes]
        out.append(ContactResult(
            slave=pair.slave.boundary, master=pair.master.boundary,
            solid=pair.slave.solid.name,
            solid_index=system.solids.index(pair.slave.solid), nodes=pair.slave.nodes.copy(),
            X=system.X[pd.s_nodes], x=xs, normals=c.normals[sl], pressure=pressure[sl],
            multiplier=lam[sl].copy(), weighted_gap=c.gap[sl], gap=gap[sl],
            active=active[sl].copy(), weight=c.D[sl], weight_ref=c.D_ref[sl],
            tributary=_tributary(pair.slave, xs, pd.radial), force=f[sl],
            facets=pair.slave.facets, facet_coverage=c.facet_coverage[k],
            slip=_slip(c.mortar[k], u_nodes[pd.s_nodes], u_nodes[pd.m_nodes], c.normals[sl]),
            gap_start=None if gap_start is None else gap_start[sl].copy(),
        ))  # fmt: skip
    return out


def _slip(mo, us: np.ndarray, um: np.ndarray, normals: np.ndarray) -> np.ndarray:
    r"""Tangential displacement of each slave node relative to the master points that the
    mortar projection pairs it with, :math:`s_j = (I - n_j n_j^T)\,(u_j - \sum_l M_{jl}
    u_l / D_{jj})` (zero where nothing is covered)."""
    covered = mo.D > 0
    rel = us - (mo.M @ um) / np.where(covered, mo.D, 1.0)[:, None]
    rel -= np.einsum("ij,ij->i", rel, normals)[:, None] * normals
    return np.where(covered[:, None], rel, 0.0)


def _size_ratio(system, pair, pd: _PairData, x: np.ndarray, active: np.ndarray) -> float:
    """Slave / master mesh size over the pair's active slave nodes (resolution.size_ratio)."""
    from mortar_contact.resolution import size_ratio

    h_m = pair.master.element_sizes(system.X[pd.m_nodes])
    return size_ratio(pd.h_elem, h_m, x[pd.s_nodes], x[pd.m_nodes], active)


def _contact_nodes(system, c: _Contact, st: _State) -> np.ndarray:
    r"""Slave nodes that can carry a multiplier: covered by the master
    (:math:`D_{jj}` above ``MIN_COVERAGE`` of the nodal length or area) and with a free
    component along the normal, :math:`d_j\cdot n_j > ` ``MIN_FREE_NORMAL``
    (:math:`d_j` = :math:`n_j` on the free components).

    A node whose displacement along its normal is prescribed keeps its Dirichlet value
    and carries no contact pressure (the condensation has no row left for its
    multiplier); the first time a step meets such covered nodes it says so.
    """
    covered = c.D > MIN_COVERAGE * c.w
    free = system.dof_to_free[c.sdofs] >= 0
    dn = np.einsum("ij,ij->i", c.normals * free, c.normals)
    fixed = covered & ~(dn > MIN_FREE_NORMAL)
    if fixed.any() and not st.warned_fixed_normal:
        st.warned_fixed_normal = True
        log.warning("%d covered slave nodes have their displacement along the normal "
                    "prescribed; the Dirichlet condition holds there and they carry no "
                    "contact pressure", int(fixed.sum()))  # fmt: skip
    return covered & ~fixed


def _active_set(enf, lam, c: _Contact, covered, first: bool, check: float, motion: float = 0.0):
    r"""Active set of the enforcement ``enf``; in the first iteration of a step, nodes whose
    nodal gap is below ``check * h_j`` or below half the step's largest prescribed motion
    ``delta`` are predicted active (the semi-smooth iteration then corrects the guess).

    Half the motion is where a smooth contact ends: two elastic bodies with the gap
    :math:`g_0 = r^2 / (2R)` pressed together by the approach :math:`\delta` touch up to
    :math:`a^2 = R\delta` (Hertz), where :math:`g_0(a) = \delta / 2`. Flat contacts
    (:math:`g_0 = 0`) are predicted active by either bound."""
    act = enf.active_set(lam, c, covered)
    if first:
        act |= covered & (enf.nodal_gap(c, covered) <= np.maximum(check * c.h, 0.5 * motion))
    return act


@dataclass
class _State:
    """Iterate of one load step, carried across the kinematics phases."""

    u: np.ndarray
    lam: np.ndarray
    history: list
    n_solves: int = 0
    predictor_passes: int = 0
    linear_solver: str = ""
    first: bool = True
    #: largest prescribed displacement increment of the step (first active-set guess)
    motion: float = 0.0
    active_prev: np.ndarray | None = None
    ref: float | None = None
    #: covered slave nodes with a prescribed normal displacement were reported
    warned_fixed_normal: bool = False
    #: the nodal gaps (stacked over the pairs) at the first evaluation of the step, nan
    #: where uncovered
    gap_start: np.ndarray | None = None


def _newton(system, pdata, u_start, load_factor):
    """Newton iterations of one step. With current kinematics the geometrically linear
    model runs first (robust when the first iterate penetrates deeply); its converged
    state and active set start the iteration with the current kinematics."""
    s = system.settings
    n_slave = sum(p.s_nodes.shape[0] for p in pdata)
    lam = normal_enforcement(system.formulation).start(system.multipliers, n_slave)
    st = _State(u=u_start.copy(), lam=lam, history=[])
    du = (u_start - system.u)[system.fixed]
    st.motion = float(np.abs(du).max()) if du.size else 0.0
    t0 = time.perf_counter()
    solver = make_linear_solver(system)
    _TIMINGS["factorisation"] += time.perf_counter() - t0
    st.linear_solver = solver.name
    t0 = time.perf_counter()
    solver.start(st.u, system.force_at(load_factor))
    _TIMINGS["linear_solve"] += time.perf_counter() - t0
    if system.finite_strain:
        # no geometrically linear predictor: the reference pairing of a body that has slid
        # is not that of its current position
        phases = ("current",)
    else:
        phases = ("reference", "current") if s.geometry == "current" else ("reference",)
    for kinematics in phases:
        base = _reference_base(system, pdata, system.pairs) if kinematics == "reference" else None
        if base is not None and st.gap_start is None:
            c0, B = base
            cov = c0.D > 0
            st.gap_start = np.where(cov, (c0.gap + B @ st.u) / np.where(cov, c0.D, 1.0), np.nan)
        if base is not None and _linear_predictor(system, st, solver, base) and len(phases) > 1:
            continue
        predictor = kinematics == "reference" and len(phases) > 1
        c, active = _iterate(system, pdata, st, solver, load_factor, base, kinematics,
                             predictor)  # fmt: skip
    t0 = time.perf_counter()
    st.u = solver.complete(st.u)
    _TIMINGS["linear_solve"] += time.perf_counter() - t0
    return st, active, c


def _elastic_step(system, u: np.ndarray, load_factor: float) -> StepResult:
    """A system without contact pairs: one linear solve
    :math:`K_{ff} u_f = f_f - K_{fd} u_d`, or Newton's method on
    :math:`f_{int}(u) = f` for finite strain."""
    from mortar_contact.results import StepResult
    from mortar_contact.solvers.linear import solve_checked

    free = system.free
    f = system.force_at(load_factor)
    if system.finite_strain:
        from mortar_contact.solvers.finite_strain import hyperelastic_step

        return hyperelastic_step(system, u, f)
    K = system.stiffness()
    ud = u.copy()
    ud[free] = 0.0
    rhs = (f - K @ ud)[free]
    from mortar_contact.solvers.linear import prefer_amg

    choice = system.settings.linear_solver
    if choice == "amg" or (choice == "auto" and prefer_amg(system)):
        # large 3D bodies: GMRES with the smoothed aggregation hierarchy of the bulk
        from mortar_contact.solvers.krylov import KrylovAMG

        cache = system._linear_solvers
        if "amg" not in cache:
            cache["amg"] = KrylovAMG(system)
        try:
            u[free] = cache["amg"].solve_bulk(rhs)
        except ConvergenceError as exc:
            raise ConvergenceError(exc.reason, []) from exc
        return StepResult(u=u, multipliers=[], active=[], newton_iterations=1, weights=[],
                          linear_solver="amg")  # fmt: skip
    # a tie couples the slave's neighbours to several master nodes each, for which the
    # minimum-degree ordering of A^T + A fills more than COLAMD's (3D column cut at 15.5k
    # DOFs: factorisation 3.2 s against 2.4 s)
    spec = "COLAMD" if system.tie is not None else "MMD_AT_PLUS_A"
    try:
        u[free] = solve_checked(K[free][:, free], rhs, spec)
    except ConvergenceError as exc:
        raise ConvergenceError(exc.reason, []) from exc
    return StepResult(u=u, multipliers=[], active=[], newton_iterations=1, weights=[],
                      linear_solver="direct")  # fmt: skip


def _linear_predictor(system, st: _State, solver, base) -> bool:
    """Solve the geometrically linear system exactly when the back end can (dense LCP on
    the slave multipliers, :meth:`InterfaceSchur.predict`); counts as one Newton iteration,
    its active-set passes are kept in ``st.predictor_passes``."""
    predict = getattr(solver, "predict", None)
    if predict is None or not normal_enforcement(system.formulation).predictor:
        return False
    c0, B = base
    covered = _contact_nodes(system, c0, st)
    compliance = normal_enforcement(system.formulation).compliance(c0, covered)
    t0 = time.perf_counter()
    out = predict(c0, B, st.u, covered, compliance)
    _TIMINGS["linear_solve"] += time.perf_counter() - t0
    if out is None:
        return False
    u, lam, passes = out
    du = u - st.u
    st.u = u
    st.lam = lam  # (a penalty iteration that follows takes the pressure of its state)
    st.active_prev = lam > 0
    st.first = False
    st.n_solves += 1
    st.predictor_passes = passes
    rel = float(np.linalg.norm(du[solver.dofs]) / max(np.linalg.norm(u[solver.dofs]), 1e-300))
    st.history.append(dict(it=len(st.history), res=np.nan, gap=np.nan, du=rel,
                           kinematics="reference (LCP)", n_active=int(st.active_prev.sum()),
                           n_changed=passes))  # fmt: skip
    return True


def _iterate(system, pdata, st: _State, solver, load_factor, base, kinematics,
             predictor: bool = False):  # fmt: skip
    """Semi-smooth Newton (full or nested) with one kinematics until converged.

    The reference kinematics are linear: once a solve leaves the active set unchanged,
    the residuals vanish and no displacement criterion is needed.
    """
    s = system.settings
    enf = normal_enforcement(system.formulation)
    linear = base is not None
    f = system.force_at(load_factor)
    unknowns = solver.dofs
    h_min = min(float(pd.h.min()) for pd in pdata) if pdata else 1.0
    if hasattr(solver, "predicting"):
        solver.predicting = predictor
    max_solves = s.max_iterations * (s.max_passes if s.mode == "nested" else 1)
    shorten = getattr(solver, "step_length", None)
    du_rel = np.inf
    frozen = None
    solved_in_pass = False
    passes = 0
    growth, res_prev = 0, np.inf
    while True:
        c = _evaluate(system, pdata, system.pairs, st.u, s.normal_variation, base)
        covered = _contact_nodes(system, c, st)
        if st.gap_start is None:
            st.gap_start = np.where(covered, enf.nodal_gap(c, covered), np.nan)
        trial = _active_set(enf, st.lam, c, covered, st.first, s.active_check_factor,
                            st.motion)  # fmt: skip
        st.first = False
        if s.mode == "nested" and frozen is None:
            frozen = trial
        active = trial if s.mode == "full" else frozen
        # the multipliers of this state (penalty: its pressure, at which the geometric
        # stiffness C is taken) and the constraint rows of this iteration
        st.lam = enf.multipliers(st.lam, c, active, covered)
        rows = enf.rows(c, active, covered, st.motion)
        R = solver.residual(st.u, c, st.lam)
        norm_r = float(np.linalg.norm(R[unknowns]))
        if st.ref is None:
            # the force scale of the step: the first of |R|, |K u|, |f| above round-off. A
            # step driven only by an initial penetration (no load, nothing prescribed) has
            # none at u = 0, nor has one that starts in equilibrium after a rigid motion
            # (a finite-strain die moved as a whole); its scale is then taken at the first
            # iterate that moved
            Ku = system.stiffness() @ st.u
            ref = max(norm_r, np.linalg.norm(Ku), np.linalg.norm(f))
            noise = ROUNDOFF_FACTOR * np.finfo(float).eps * solver.residual_scale(st.u, c, st.lam)
            st.ref = ref if ref > noise else None
        res = norm_r / st.ref if st.ref is not None else 0.0
        ng = enf.gap_violation(c, active, h_min)
        prev = st.active_prev
        changed = int(np.sum(trial != prev)) if prev is not None else int(trial.sum())
        rec = dict(it=len(st.history), res=res, gap=ng, du=du_rel, kinematics=kinematics,
                   n_active=int(trial.sum()), n_changed=changed)  # fmt: skip
        st.history.append(rec)
        log.debug("it %(it)2d (%(kinematics)s) |r| %(res).3e gap %(gap).3e |du| %(du).3e "
                 "active %(n_active)d changed %(n_changed)d", rec)  # fmt: skip
        if not np.all(np.isfinite(R)):
            raise ConvergenceError(f"non-finite residual{enf.hint(system, c)}", st.history)
        if res > DIVERGED:
            raise ConvergenceError(
                f"diverged: residual {res:.1e} times the reference force{enf.hint(system, c)}",
                st.history,
            )
        growth = growth + 1 if res > GROWTH_FACTOR * res_prev else 0
        res_prev = res
        if growth >= GROWTH_LIMIT:
            grown = ", ".join(f"{h['res']:.1e}" for h in st.history[-GROWTH_LIMIT - 1 :])
            raise ConvergenceError(
                f"diverged: the residual grew in {GROWTH_LIMIT} successive iterations "
                f"({grown}){enf.hint(system, c)}",
                st.history,
            )
        # round-off floor of the residual: a stiff body riding on a soft one carries a rigid
        # motion whose K u cancels only to eps |K| |u|
        floor = ROUNDOFF_FACTOR * np.finfo(float).eps * solver.residual_scale(st.u, c, st.lam)
        tol = s.tol_residual
        if predictor:
            # a predictor only starts the current-kinematics iteration: an iterative back end
            # may stop it at its own (looser) tolerance
            tol = max(tol, getattr(solver, "predictor_tolerance", 0.0))
        res_ok = res <= max(tol, floor / st.ref) if st.ref is not None else norm_r == 0.0
        tol_gap = max(s.tol_gap, tol) if predictor else s.tol_gap
        # a residual at its round-off floor needs no small correction as well: a correction
        # from there only moves along a direction the system barely resists (a slave held
        # at zero displacement by a rigid master has |u| = 0 on the interface, and the
        # round-off of |du| against the displacement floor stalled such a step)
        at_floor = norm_r <= floor
        du_ok = du_rel <= s.tol_displacement or at_floor
        ok = res_ok and ng <= tol_gap and (linear or du_ok)
        if s.mode == "full":
            if ok and changed == 0 and st.n_solves > 0:
                return c, active
            if (
                predictor
                and res_ok
                and st.n_solves > 0
                and (changed <= PREDICTOR_SETTLED * max(int(trial.sum()), 1))
            ):
                return c, active
        elif ok and solved_in_pass:
            if np.array_equal(trial, frozen):
                return c, frozen
            passes += 1
            if passes >= s.max_passes:
                raise ConvergenceError(f"active set not settled after {passes} passes", st.history)
            frozen = active = trial
            solved_in_pass = False
            du_rel = np.inf
        if st.n_solves >= max_solves:
            raise ConvergenceError(
                f"no convergence in {st.n_solves} Newton iterations{enf.hint(system, c)}",
                st.history,
            )
        # the tangent of the state solved from (a converged state returned above needs none)
        c = c.with_multipliers(st.lam).with_rows(rows)
        if hasattr(solver, "newton_residual"):
            # an iterative back end solves only as accurately as this iterate needs
            solver.newton_residual = (res, tol)
        t0 = time.perf_counter()
        lam_old = st.lam
        try:
            du, st.lam, active = enf.correct(
                solver, c, R, st.lam, active, covered, plain=linear or s.mode == "nested"
            )
        except ConvergenceError as exc:
            raise ConvergenceError(exc.reason + enf.hint(system, c), st.history) from exc
        _TIMINGS["linear_solve"] += time.perf_counter() - t0
        st.n_solves += 1
        solved_in_pass = True
        if not np.all(np.isfinite(du)):
            raise ConvergenceError("linear solve returned non-finite values", st.history)
        if shorten is not None:
            # a back end whose bulk can invert (finite strain) takes the share of the
            # correction that keeps every element's J > 0
            alpha = shorten(st.u, du)
            if alpha < 1.0:
                du = alpha * du
                st.lam = lam_old + alpha * (st.lam - lam_old)
                rec["step_length"] = alpha
        st.u += du
        # relative to |u|, with a floor for states near u = 0 (a step back to no load):
        # lengths of 1e-10 of the smallest slave facet are round-off there
        u_floor = DU_FLOOR * h_min * np.sqrt(max(unknowns.size, 1))
        du_rel = float(np.linalg.norm(du[unknowns]) / max(np.linalg.norm(st.u[unknowns]), u_floor))
        st.active_prev = active


__all__ = ["solve_step"]
