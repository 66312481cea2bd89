"""Mesh tying of two non-matching scikit-fem meshes for any nodal field (dual mortar).

Two bodies meshed independently meet on an interface: the boundary ``slave_boundary``
of the first and ``master_boundary`` of the second. With the dual multiplier basis
:math:`\\psi_j` of the slave side (biorthogonal to its nodal basis), the weak continuity
:math:`\\int \\psi_j (u_s - u_m) = 0` reads

.. math:: D_{jj}\\,u_{s,j} = \\sum_k M_{jk}\\,u_{m,k},\\qquad
          D_{jj} = \\int N_j,\\quad M_{jk} = \\int \\psi_j \\hat N_k,

so every slave value is an explicit combination of master values,
:math:`u_s = P u_m` with :math:`P = D^{-1} M` (Wohlmuth 2000). The tied system is then the
conforming one with the slave DOFs eliminated: :math:`u = T y`, :math:`T` the identity on
the kept DOFs and :math:`P` on the slave rows, :math:`\\hat A = T^T A T`,
:math:`\\hat b = T^T b` -- as sparse as a conforming mesh, with no multiplier unknowns and
no saddle point. D and M come from the segmentation and the mortar integrals of the
contact code (computed once: the interface does not move).

The field lives on the bodies' own bases: ``slave`` and ``master`` are scikit-fem
``CellBasis`` objects of P1 / Q1 elements (scalar or ``ElementVector``), and the global
vector is ``(u_slave_body, u_master_body)``, the first basis's DOFs first::

    tie = mc.tying.mortar_tie(basis_a, "right", basis_b, "left")
    A = scipy.sparse.block_diag([Ka, Kb]); b = np.concatenate([fa, fb])
    A_t, b_t = tie.condense(A, b)           # then Dirichlet conditions on the kept DOFs
    u = tie.expand(y)                       # y: the solution of the tied system
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from types import SimpleNamespace

import numpy as np
import scipy.sparse as sp

from mortar_contact.errors import ContactInputError

#: slave nodes whose covered part of int N_j is below this fraction of its facets' size
#: are left untied (they lie beyond the master: the interface ends there)
UNCOVERED = 1e-10


@dataclass
class MortarTie:
    """The tying constraint :math:`u_s = P u` of a dual-mortar interface.

    ``slave_dofs`` (n_tied,): the eliminated DOFs; ``P`` (n_tied, n_dofs): their values
    from the master DOFs; ``n_dofs``: size of the global vector; ``D`` (n_nodes,) and ``M``
    (n_nodes, n_master_nodes): the nodal mortar matrices of the interface;
    ``tied_nodes``: the slave-surface nodes (rows of D) that are tied."""

    slave_dofs: np.ndarray
    P: sp.csr_matrix
    n_dofs: int
    D: np.ndarray
    M: sp.csr_matrix
    tied_nodes: np.ndarray

    @cached_property
    def kept(self) -> np.ndarray:
        """The DOFs of the tied system (all but the slave DOFs), in order."""
        mask = np.ones(self.n_dofs, dtype=bool)
        mask[self.slave_dofs] = False
        return np.flatnonzero(mask)

    def transformation(self) -> sp.csr_matrix:
        """(n_dofs, n_kept) :math:`T`: ``u = T y`` for the kept DOFs ``y`` (built once)."""
        return self._T

    @cached_property
    def _T(self) -> sp.csr_matrix:
        kept = self.kept
        col = np.full(self.n_dofs, -1)
        col[kept] = np.arange(kept.shape[0])
        Pc = self.P.tocoo()
        if np.any(col[Pc.col] < 0):
            raise ContactInputError(
                "mortar tie: a slave DOF depends on another slave DOF (the master "
                "surface shares nodes with the slave surface)"
            )
        rows = np.concatenate([kept, self.slave_dofs[Pc.row]])
        cols = np.concatenate([np.arange(kept.shape[0]), col[Pc.col]])
        vals = np.concatenate([np.ones(kept.shape[0]), Pc.data])
        return sp.csr_matrix((vals, (rows, cols)), shape=(self.n_dofs, kept.shape[0]))

    def condense(self, A: sp.spmatrix, b: np.ndarray) -> tuple[sp.csr_matrix, np.ndarray]:
        """The tied system :math:`(T^T A T, T^T b)` on the kept DOFs."""
        T = self.transformation()
        return (T.T @ sp.csr_matrix(A) @ T).tocsr(), T.T @ np.asarray(b, dtype=float)

    def expand(self, y: np.ndarray) -> np.ndarray:
        """The global vector :math:`u = T y` of a solution ``y`` on the kept DOFs."""
        return self.transformation() @ y

    def reduce(self, dofs: np.ndarray) -> np.ndarray:
        """Positions in the tied system of global DOFs (e.g. a Dirichlet set); a slave
        DOF among them is refused by name."""
        dofs = np.asarray(dofs, dtype=np.int64)
        pos = np.full(self.n_dofs, -1)
        pos[self.kept] = np.arange(self.kept.shape[0])
        out = pos[dofs]
        if np.any(out < 0):
            raise ContactInputError(
                f"mortar tie: DOFs {dofs[out < 0][:5].tolist()} are slave DOFs of the tie "
                "(eliminated); constrain the master side instead"
            )
        return out


def _surface(basis, boundary: str, name: str):
    """Coordinates (n, dim) of the field nodes of a named boundary, its facets into them
    (oriented outward; the corners first, then the edge nodes and the centre of quadratic
    facets), their family (line2, line3, tri3, quad4, tri6, quad8, quad9) and the (n,
    components) DOFs of every node."""
    from mortar_contact.surface import oriented_segments
    from mortar_contact.surface3d import outward_facets

    mesh = basis.mesh
    dim = mesh.dim()
    elem = getattr(basis.elem, "elem", basis.elem)
    edge = getattr(elem, "edge_dofs", 0) if dim == 3 else 0
    quadratic = (dim == 2 and elem.facet_dofs == 1) or (dim == 3 and edge == 1)
    if not quadratic and (elem.facet_dofs or edge):
        raise ContactInputError(
            f"mortar_tie {name} basis: element {type(elem).__name__} has DOFs the tie "
            "does not know; allowed: P1 / Q1, P2 / Q2 and serendipity elements (scalar or "
            "ElementVector)"
        )
    b = mesh.boundaries or {}
    if boundary not in b or len(b[boundary]) == 0:
        raise ContactInputError(
            f"mortar_tie {name} boundary {boundary!r}: not a non-empty boundary of the "
            f"mesh; available: {sorted(b)}"
        )
    facets = np.asarray(b[boundary])
    if dim == 2:
        fn = oriented_segments(mesh, facets)
    else:
        fn = outward_facets(SimpleNamespace(mesh=mesh, name=name), boundary, facets)
    k = fn.shape[1]
    # the DOFs (n_facets, k_nodes, components) of every node of every facet
    dofs = [basis.nodal_dofs[:, fn].transpose(1, 2, 0)]
    if not quadratic:
        family = {2: "line2", 3: "tri3", 4: "quad4"}[k]
    elif dim == 2:
        family = "line3"
        dofs.append(basis.facet_dofs[:, facets].T[:, None, :])
    else:
        from mortar_contact.surface_quadratic3 import side_edges

        sides = side_edges(mesh, fn, facets)
        dofs.append(basis.edge_dofs[:, sides].transpose(1, 2, 0))
        family = "tri6" if k == 3 else ("quad9" if elem.facet_dofs else "quad8")
        if family == "quad9":
            dofs.append(basis.facet_dofs[:, facets].T[:, None, :])
    dofs = np.concatenate(dofs, axis=1)  # (n_facets, nodes per facet, components)
    key = dofs[:, :, 0]
    nodes, inv = np.unique(key, return_inverse=True)
    node_dofs = np.empty((nodes.shape[0], dofs.shape[2]), dtype=np.int64)
    node_dofs[inv.ravel()] = dofs.reshape(-1, dofs.shape[2])
    x = np.ascontiguousarray(basis.doflocs[:, nodes].T)
    return x, inv.reshape(key.shape), family, node_dofs


def mortar_matrices(xs: np.ndarray, sf: np.ndarray, xm: np.ndarray, mf: np.ndarray,
                    families: tuple[str, str] | None = None,
                    ) -> tuple[np.ndarray, sp.csr_matrix]:  # fmt: skip
    """The nodal dual-mortar matrices of an interface: ``D`` (n_s,) the diagonal of the
    slave block (:math:`\\int \\tilde N_j` over the covered part; on the transformed basis
    of tri6 and quad8 slaves) and ``M`` (n_s, n_m) :math:`\\int \\psi_j \\hat N_k`, from
    the segmentation of the slave facets ``sf`` (into ``xs``) against the master facets
    ``mf`` (into ``xm``) within one facet size. ``families``: the facet families (default
    line2 in 2D, tri3 / quad4 in 3D)."""
    from mortar_contact.search.pairs import find_pairs

    dim = xs.shape[1]
    linear = {"line2", "tri3", "quad4"}
    fs, fm = families or ("line2", "line2")
    quadratic = families is not None and (fs not in linear or fm not in linear)
    n_s, n_m = xs.shape[0], xm.shape[0]
    s_dofs = np.arange(dim * n_s).reshape(n_s, dim)
    m_dofs = dim * n_s + np.arange(dim * n_m).reshape(n_m, dim)
    n_dofs = dim * (n_s + n_m)
    if dim == 2:
        from mortar_contact.conditions.mortar_line3 import piece_facets
        from mortar_contact.segmentation.line2 import segment_line2

        ps = piece_facets(sf, fs)[0] if quadratic else sf
        pm = piece_facets(mf, fm)[0] if quadratic else mf
    else:
        from mortar_contact.conditions.mortar_quadratic3 import piece_facets as pieces3

        ps = pieces3(sf, fs)[0] if quadratic else sf
        pm = pieces3(mf, fm)[0] if quadratic else mf
    size = max(float(np.linalg.norm(xs[ps[:, 1]] - xs[ps[:, 0]], axis=1).max()),
               float(np.linalg.norm(xm[pm[:, 1]] - xm[pm[:, 0]], axis=1).max()))  # fmt: skip
    cs, cm = find_pairs(xs, ps, xm, pm, size)
    if dim == 2:
        seg = segment_line2(xs[ps[cs]], xm[pm[cm]], cs, cm)
        t = xs[ps[:, 1]] - xs[ps[:, 0]]
        normals = _nodal_average(np.stack([t[:, 1], -t[:, 0]], axis=1), ps, n_s)
        if quadratic:
            from mortar_contact.conditions.mortar_line3 import assemble_mortar_line3

            mo = assemble_mortar_line3(xs, xm, sf, mf, seg.slave_facet, seg.master_facet,
                                       seg.case, normals, s_dofs, m_dofs, n_dofs,
                                       families=(fs, fm))  # fmt: skip
        else:
            from mortar_contact.conditions.mortar_line2 import assemble_mortar_line2

            mo = assemble_mortar_line2(xs, xm, sf, mf, seg.slave_facet, seg.master_facet,
                                       seg.case, normals, s_dofs, m_dofs, n_dofs)  # fmt: skip
    else:
        from mortar_contact.segmentation.facet3 import segment_candidates
        from mortar_contact.surface3d import facet_area_vectors

        seg = segment_candidates(xs, ps, xm, pm, cs, cm)
        normals = _nodal_average(facet_area_vectors(xs, ps), ps, n_s)
        if quadratic:
            from mortar_contact.conditions.mortar_quadratic3 import assemble_mortar_quadratic3

            mo = assemble_mortar_quadratic3(xs, xm, sf, mf, (fs, fm), seg, normals, s_dofs,
                                            m_dofs, n_dofs, derivatives=False)  # fmt: skip
        else:
            from mortar_contact.conditions.mortar_facet3 import assemble_mortar_facet3

            mo = assemble_mortar_facet3(xs, xm, sf, mf, seg, normals, s_dofs, m_dofs, n_dofs,
                                        derivatives=False)  # fmt: skip
    return np.asarray(mo.D, dtype=float), sp.csr_matrix(mo.M)


def _nodal_average(v: np.ndarray, facets: np.ndarray, n: int) -> np.ndarray:
    out = np.zeros((n, v.shape[1]))
    for k in range(facets.shape[1]):
        np.add.at(out, facets[:, k], v)
    return out / np.linalg.norm(out, axis=1)[:, None]


def _shares(adjacency: sp.csr_matrix, tied: np.ndarray, held: np.ndarray) -> sp.csr_matrix:
    """(n_tied, n_held) :math:`w_{jf}`: the share of the prescribed node f given to the
    tied node j, each column summing to one: the tied nodes of f's facets, weighted by the
    facet sizes; a prescribed node whose facets hold no tied node (a coarse slave at a
    corner of the interface) reaches further along the facets, one ring at a time."""
    reach = adjacency.copy()
    W = reach[tied][:, held].tocsc()
    for _ in range(8):
        total = np.asarray(W.sum(axis=0)).ravel()
        if np.all(total > 0) or not held.size:
            break
        reach = (reach @ adjacency).tocsr()
        wider = reach[tied][:, held].tocsc()
        W = (W + wider @ sp.diags((total == 0).astype(float))).tocsc()
    total = np.asarray(W.sum(axis=0)).ravel()
    return (W @ sp.diags(np.where(total > 0, 1.0 / np.where(total > 0, total, 1.0), 0.0))).tocsr()


def mortar_tie(slave, slave_boundary: str, master, master_boundary: str,
               fixed: np.ndarray | None = None) -> MortarTie:  # fmt: skip
    """The dual-mortar tie of ``slave_boundary`` of the basis ``slave`` to
    ``master_boundary`` of ``master`` (scikit-fem bases on their own, non-matching meshes;
    the same field, scalar or vector; P1 / Q1 elements, and P2 / Q2 / serendipity ones
    with the quadratic facets of the contact code: line3, tri6, quad8, quad9). The global
    vector is the slave basis's DOFs, then the master's. Slave nodes the master does not
    cover (beyond the end of the interface) stay free.

    ``fixed``: DOFs of the slave basis that Dirichlet conditions prescribe (where the
    interface meets a Dirichlet boundary). They are not tied; the dual basis function of
    such a node is added to those of the tied nodes of its facets (weighted by the facet
    sizes), so that the tied nodes' functions still sum to one on the interface
    (Wohlmuth's modification at crosspoints; a node without tied facet neighbours passes
    its share on to the nearest ones) and the prescribed values enter the tie:
    :math:`D_{jj} u_j + \\sum_f w_{jf} D_{ff} u_f = M'_j u_m` with
    :math:`M'_j = M_j + \\sum_f w_{jf} M_f`."""
    if slave.mesh.dim() != master.mesh.dim():
        raise ContactInputError(
            f"mortar_tie: the slave mesh is {slave.mesh.dim()}D and the master "
            f"{master.mesh.dim()}D; both must have the same dimension"
        )
    xs, sf, fs, s_dofs = _surface(slave, slave_boundary, "slave")
    xm, mf, fm, m_dofs = _surface(master, master_boundary, "master")
    if s_dofs.shape[1] != m_dofs.shape[1]:
        raise ContactInputError(
            f"mortar_tie: the slave field has {s_dofs.shape[1]} components per node and "
            f"the master {m_dofs.shape[1]}; both must carry the same field"
        )
    linear = {"line2", "tri3", "quad4"}
    if fs in linear and fm in linear:
        D, M = mortar_matrices(xs, sf, xm, mf)
        transformed = None
    else:
        from mortar_contact.conditions.mortar_quadratic3 import EDGE_NODES, PAIRS

        allowed = PAIRS + [("line3", "line3"), ("line3", "line2"), ("line2", "line3")]
        if (fs, fm) not in allowed:
            raise ContactInputError(
                f"mortar_tie: a {fs} slave on {fm} master facets is not supported; allowed "
                f"(slave, master) families: {allowed} and any pair of linear ones"
            )
        D, M = mortar_matrices(xs, sf, xm, mf, (fs, fm))
        transformed = fs if fs in EDGE_NODES else None
    n_s = xs.shape[0]
    # the nodal share of the slave facets: a node is tied when the master covers it
    share = np.zeros(n_s)
    size = np.linalg.norm(xs[sf[:, 1]] - xs[sf[:, 0]], axis=1)  # a corner-to-corner length
    for k in range(sf.shape[1]):
        np.add.at(share, sf[:, k], size)
    covered = D > UNCOVERED * share
    if transformed is not None:
        # the dual basis of tri6 / quad8 lives on the transformed slave basis: the tie
        # is D u~ = M u_m in u~ = T^-T u, so u_s = T^T D^-1 M u_m needs every node tied
        if not covered.all() or (fixed is not None and len(fixed)):
            raise ContactInputError(
                f"mortar_tie: a {transformed} slave surface must lie on the master "
                "everywhere and have no prescribed DOFs ('fixed'): its transformed basis "
                "couples corners and edge nodes; make the master the side that meets the "
                "Dirichlet boundary, or use quad9 / line3 / linear slaves"
            )
    # node adjacency on the slave facets, weighted by the facet sizes
    k = sf.shape[1]
    r = np.repeat(sf, k, axis=1).ravel()
    c = np.tile(sf, (1, k)).ravel()
    adjacency = sp.csr_matrix((np.repeat(size, k * k), (r, c)), shape=(n_s, n_s))
    fixed_dofs = np.zeros(slave.N, dtype=bool)
    if fixed is not None:
        fixed_dofs[np.asarray(fixed, dtype=np.int64)] = True
    n_c = s_dofs.shape[1]
    n_dofs = slave.N + master.N
    rows, cols, vals, slave_dofs, tied_nodes = [], [], [], [], []
    for comp in range(n_c):
        held = covered & fixed_dofs[s_dofs[:, comp]]
        tied = np.flatnonzero(covered & ~held)
        held = np.flatnonzero(held)
        if held.size:
            W = _shares(adjacency, tied, held)
            Mt = (M[tied] + W @ M[held]).tocsr()
        else:
            W, Mt = sp.csr_matrix((tied.size, 0)), M[tied].tocsr()
        if transformed is not None:  # u_s = T^T u~ (every node tied, none held)
            from mortar_contact.conditions.mortar_quadratic3 import slave_nodes_transform

            inv = slave_nodes_transform(sf, transformed, n_s, inverse=False) @ sp.diags(
                1.0 / D[tied]
            )
            Pm = (inv @ Mt).tocoo()  # on the master nodes
            Pf = (-(inv @ W @ sp.diags(D[held]))).tocoo()  # on the prescribed slave nodes
        else:
            # rows scaled by 1 / D_jj
            scale = (1.0 / D[tied])[:, None]
            Pm = sp.coo_matrix(Mt.multiply(scale))
            Pf = sp.coo_matrix(-(W.multiply(scale)).multiply(D[held][None, :]))
        base = len(np.concatenate(slave_dofs)) if slave_dofs else 0
        rows += [base + Pm.row, base + Pf.row]
        cols += [slave.N + m_dofs[Pm.col, comp], s_dofs[held[Pf.col], comp]]
        vals += [Pm.data, Pf.data]
        slave_dofs.append(s_dofs[tied, comp])
        tied_nodes.append(tied)
    slave_dofs = np.concatenate(slave_dofs)
    P = sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(slave_dofs.shape[0], n_dofs))  # fmt: skip
    return MortarTie(slave_dofs=slave_dofs, P=P, n_dofs=n_dofs, D=D, M=M,
                     tied_nodes=np.unique(np.concatenate(tied_nodes)))  # fmt: skip


def stacked_ties(ties: list, offsets: dict, n_dofs: int, fixed: np.ndarray):
    """The ties of several body pairs in one global numbering: ``(tied, P)`` with the
    eliminated DOFs ``tied`` and their rows ``P`` (n_tied, n_dofs), :math:`u_{tied} = P u`.

    ``ties``: ``(slave_basis, slave_boundary, master_basis, master_boundary, key_s, key_m)``
    with ``offsets[key]`` the first global DOF of each basis; ``fixed``: the globally
    prescribed DOFs (the crosspoints of each tie). A DOF tied twice, or tied and the
    master of another tie, is refused."""
    fixed = np.asarray(fixed, dtype=np.int64)
    tied, rows = [], []
    for sb, sname, mb, mname, ks, km in ties:
        o_s, o_m = offsets[ks], offsets[km]
        n_s, n_m = sb.N, mb.N
        local_fixed = fixed[(fixed >= o_s) & (fixed < o_s + n_s)] - o_s
        tie = mortar_tie(sb, sname, mb, mname, fixed=local_fixed)
        cols = np.concatenate([o_s + np.arange(n_s), o_m + np.arange(n_m)])
        Pc = tie.P.tocoo()
        rows.append(sp.csr_matrix((Pc.data, (Pc.row, cols[Pc.col])),
                                  shape=(tie.slave_dofs.shape[0], n_dofs)))  # fmt: skip
        tied.append(o_s + tie.slave_dofs)
    tied_all = np.concatenate(tied)
    P = sp.vstack(rows).tocsr()
    if np.unique(tied_all).shape[0] != tied_all.shape[0]:
        raise ContactInputError(
            "TiedPair: a slave DOF is tied by two pairs; a node may follow one master only"
        )
    chained = np.intersect1d(tied_all, np.unique(P.indices[P.data != 0.0]))
    if chained.size:
        raise ContactInputError(
            f"TiedPair: {chained.size} DOFs are the slave of one tie and the master of another; "
            "swap slave and master of one of the pairs"
        )
    return tied_all, P
