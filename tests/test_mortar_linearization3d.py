"""3D mortar operators: kernels against central differences, the assembled linearisation
(G, C, dD) against central differences, and consistency of D and M."""

import numpy as np
import pytest

from mortar_contact.conditions import mortar_facet3
from mortar_contact.conditions.mortar_facet3 import (
    assemble_mortar_facet3,
    nodal_normals,
    pair_moments,
)
from mortar_contact.conditions.normals import facet3_normals
from mortar_contact.search import find_pairs
from mortar_contact.segmentation.facet3 import segment_facets3


def grid(n, lo, hi, z, tri, rng, amp, flip):
    """Structured patch on [lo, hi]^2 at height z, interior nodes perturbed in 3D."""
    g = np.linspace(lo, hi, n + 1)
    X, Y = np.meshgrid(g, g, indexing="ij")
    x = np.column_stack([X.ravel(), Y.ravel(), np.full(X.size, z)])
    x += amp * rng.standard_normal(x.shape) * (hi - lo) / n
    q = []
    for i in range(n):
        for j in range(n):
            a, b = i * (n + 1) + j, (i + 1) * (n + 1) + j
            q.append([a, b, b + 1, a + 1])
    f = np.array(q)
    if tri:
        f = np.concatenate([f[:, [0, 1, 2]], f[:, [0, 2, 3]]])
    if flip:
        f = f[:, ::-1].copy()
    return x, f


def configuration(ks, km, seed, overhang=False):
    """A perturbed slave patch on [0, 1]^2 and a master facing it, on [-0.2, 1.3]^2 or,
    with ``overhang``, on [-0.2, 0.62]^2 (the slave's outer facets partly covered)."""
    rng = np.random.default_rng(seed)
    xs, sf = grid(2, 0.0, 1.0, 0.0, ks == 3, rng, 0.06, False)  # normal +z
    hi = 0.62 if overhang else 1.3
    xm, mf = grid(3, -0.2, hi, 0.02, km == 3, rng, 0.05, True)  # faces the slave
    return xs, sf, xm, mf


def evaluate(xs, sf, xm, mf, u, s_dofs, m_dofs, n_dofs, lam, nv, basis):
    """Operators at ``u``; with ``nv`` the normals are those of the current configuration
    weighted by the coverage of its segmentation, with their derivative (through the
    coverage too); otherwise fixed at the start."""
    X = xs + u[s_dofs]
    Y = xm + u[m_dofs]
    cs, cm = find_pairs(X, sf, Y, mf, 0.5)
    seg = segment_facets3(X[sf[cs]], Y[mf[cm]], cs, cm)
    if nv:
        n = lambda cov: facet3_normals(sf, X, cov, s_dofs, n_dofs)  # noqa: E731
    else:
        n = nodal_normals(xs, sf)[0]
    out = assemble_mortar_facet3(X, Y, sf, mf, seg, n, s_dofs, m_dofs, n_dofs, lam=lam,
                                 basis=basis)  # fmt: skip
    return out, seg


@pytest.mark.parametrize("ks, km", [(3, 3), (4, 4), (3, 4), (4, 3)])
def test_pair_moments_match_finite_differences(ks, km, monkeypatch):
    rng = np.random.default_rng(ks * 7 + km)
    n = 40

    def poly(k, c, r, z):
        th = np.arange(k) * 2 * np.pi / k + rng.uniform(-0.3, 0.3, k)
        return np.column_stack(
            [c[0] + r * np.cos(th), c[1] + r * np.sin(th), z + rng.normal(0, 0.05, k)]
        )

    xs = np.array([poly(ks, (0, 0), 1.0, 0.0) for _ in range(n)])
    xm = np.array(
        [poly(km, rng.uniform(-0.8, 0.8, 2), rng.uniform(0.5, 1.2), 0.05)[::-1] for _ in range(n)]
    )
    seg = segment_facets3(xs, xm, np.arange(n), np.arange(n))
    k = seg.slave_facet
    assert np.any(seg.kind == 2) and len(k) > 30  # edge crossings: partial overlaps
    vals, jac = pair_moments(xs[k], xm[k], seg)
    # sum of De is the clip-polygon area; Q rows sum to De (partition of unity)
    np.testing.assert_allclose(vals[:, ks * ks : ks * ks + ks].sum(1), seg.polygon_areas(),
                               rtol=1e-13)  # fmt: skip
    Q = vals[:, ks * ks + ks :].reshape(-1, ks, km)
    np.testing.assert_allclose(Q.sum(2), vals[:, ks * ks : ks * ks + ks], rtol=1e-12, atol=1e-15)
    # the value-only kernel (the pairs without need; affine back projection on tri3) gives
    # the same moments, alone and mixed with derivative rows
    none = np.zeros(len(k), dtype=bool)
    scale = np.abs(vals).max()
    only, _ = pair_moments(xs[k], xm[k], seg, none)
    assert np.abs(only - vals).max() <= 1e-14 * scale
    half = np.arange(len(k)) % 2 == 0
    mixed, jm = pair_moments(xs[k], xm[k], seg, half)
    assert np.abs(mixed - vals).max() <= 1e-14 * scale
    np.testing.assert_array_equal(jm[half], jac[half])
    # the same in two row blocks on parallel threads (forced at this size): bit for bit
    monkeypatch.setattr(mortar_facet3, "PARALLEL_MIN_PAIRS", 1)
    monkeypatch.setattr(mortar_facet3, "_threads", lambda: 2)
    for need in (None, half, none):
        vt, jt = pair_moments(xs[k], xm[k], seg, need)
        vs = vals if need is None else (mixed if need is half else only)
        np.testing.assert_array_equal(vt, vs)
        if need is not None and need.any():
            np.testing.assert_array_equal(jt[need], jac[need])
    monkeypatch.undo()
    h = 1e-6
    x = np.concatenate([xs[k].reshape(len(k), -1), xm[k].reshape(len(k), -1)], axis=1)
    nc = 3 * (ks + km)
    for j in range(nc):
        e = np.zeros(nc)
        e[j] = h
        vp, _ = pair_moments((x + e)[:, : 3 * ks].reshape(-1, ks, 3),
                             (x + e)[:, 3 * ks :].reshape(-1, km, 3), seg, none)  # fmt: skip
        vm, _ = pair_moments((x - e)[:, : 3 * ks].reshape(-1, ks, 3),
                             (x - e)[:, 3 * ks :].reshape(-1, km, 3), seg, none)  # fmt: skip
        fd = (vp - vm) / (2 * h)
        assert np.abs(fd - jac[:, :, j]).max() <= 1e-6 * np.abs(jac).max()


@pytest.mark.parametrize("ks, km", [(3, 3), (4, 4), (3, 4), (4, 3)])
@pytest.mark.parametrize("normal_variation", [False, True])
@pytest.mark.parametrize("basis", ["dual", "standard"])
@pytest.mark.parametrize("overhang", [False, True])
def test_tangent_matches_finite_differences(ks, km, normal_variation, basis, overhang):
    if overhang and basis == "standard":
        pytest.skip("the coverage weights do not depend on the basis")
    xs, sf, xm, mf = configuration(ks, km, seed=ks + 2 * km, overhang=overhang)
    ns, nm = xs.shape[0], xm.shape[0]
    s_dofs = np.arange(3 * ns).reshape(ns, 3)
    m_dofs = 3 * ns + np.arange(3 * nm).reshape(nm, 3)
    n_dofs = 3 * (ns + nm)
    rng = np.random.default_rng(5)
    lam = rng.uniform(0.2, 1.5, ns)
    args = (xs, sf, xm, mf)
    o, seg = evaluate(*args, np.zeros(n_dofs), s_dofs, m_dofs, n_dofs, lam, normal_variation,
                      basis)  # fmt: skip
    assert np.any(seg.kind == 2)
    if overhang and normal_variation:
        # the normals of the partly covered facets' nodes follow the coverage
        assert np.abs(o.normals - nodal_normals(xs, sf)[0]).max() > 1e-3
    h = 1e-6
    Gfd = np.zeros((ns, n_dofs))
    Cfd = np.zeros((n_dofs, n_dofs))
    Dfd = np.zeros((ns, n_dofs))
    for k in range(n_dofs):
        e = np.zeros(n_dofs)
        e[k] = h
        op, sp_ = evaluate(*args, e, s_dofs, m_dofs, n_dofs, lam, normal_variation, basis)
        om, sm = evaluate(*args, -e, s_dofs, m_dofs, n_dofs, lam, normal_variation, basis)
        np.testing.assert_array_equal(sp_.kind, sm.kind)  # same topology on both sides
        Gfd[:, k] = (op.gap - om.gap) / (2 * h)
        Cfd[:, k] = (op.Bt @ lam - om.Bt @ lam) / (2 * h)
        Dfd[:, k] = (op.D - om.D) / (2 * h)
    assert np.abs(Gfd - o.G.toarray()).max() <= 1e-6 * np.abs(Gfd).max()
    assert np.abs(Cfd - o.C.toarray()).max() <= 1e-6 * np.abs(Cfd).max()
    assert np.abs(Dfd - o.dD.toarray()).max() <= 1e-6 * np.abs(Dfd).max()
    Ds = o.Ds.toarray()
    np.testing.assert_allclose(Ds.sum(axis=1), o.D, rtol=1e-12)
    # M reproduces constants: sum_l M_jl = D_jj (dual basis and master partition of unity)
    covered = o.D > 1e-12
    np.testing.assert_allclose(np.asarray(o.M.sum(axis=1)).ravel()[covered],
                               Ds.sum(axis=1)[covered], rtol=1e-11)  # fmt: skip
    if basis == "dual":
        assert np.count_nonzero(Ds - np.diag(np.diag(Ds))) == 0


def test_generated_pieces_match_their_numpy_twins():
    sympy = pytest.importorskip("sympy")
    del sympy
    from codegen.generate_mortar_facet3 import kernels
    from mortar_contact.conditions._generated import mortar_facet3 as gen
    from mortar_contact.conditions._generated import mortar_facet3_ref as ref

    rng = np.random.default_rng(11)
    n = 20
    for k in kernels():
        ins = [rng.uniform(0.2, 0.8, (n, len(syms))) for _, syms in k.inputs]
        twin = ref.__dict__[k.name](*ins)
        twin = twin if isinstance(twin, tuple) else (twin,)
        f = getattr(gen, k.name)
        if k.pointwise:
            for i in range(n):
                outs = [np.empty(shape) for _, shape, _ in k.outputs]
                f(*[a[i] for a in ins], *outs)
                for o, t in zip(outs, twin, strict=True):
                    np.testing.assert_allclose(o, t[i], rtol=1e-12, atol=1e-14)
        else:
            outs = [np.empty((n, *shape)) for _, shape, _ in k.outputs]
            f(*ins, *outs)
            for o, t in zip(outs, twin, strict=True):
                np.testing.assert_allclose(o, t, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("ks, km", [(3, 3), (4, 3)])
@pytest.mark.parametrize("normal_variation", [False, True])
def test_derivative_rows_built_later_equal_the_full_build(ks, km, normal_variation):
    """G and dD assembled first with no rows, then completed for a node subset (as the
    Newton iteration does once the active set is known), equal the rows of the full
    build; the other rows stay empty, and D, gap, M, B^T and C do not depend on it."""
    from mortar_contact.conditions.operators import with_derivative_rows

    xs, sf, xm, mf = configuration(ks, km, seed=3 * ks + km)
    ns, nm = xs.shape[0], xm.shape[0]
    s_dofs = np.arange(3 * ns).reshape(ns, 3)
    m_dofs = 3 * ns + np.arange(3 * nm).reshape(nm, 3)
    n_dofs = 3 * (ns + nm)
    lam = np.random.default_rng(1).uniform(0.2, 1.5, ns)
    lam[::3] = 0.0
    cs, cm = find_pairs(xs, sf, xm, mf, 0.5)
    seg = segment_facets3(xs[sf[cs]], xm[mf[cm]], cs, cm)
    n, dn = nodal_normals(xs, sf, s_dofs, n_dofs) if normal_variation else (
        nodal_normals(xs, sf)[0], None)  # fmt: skip
    kw = dict(lam=lam, normal_derivative=dn)
    full = assemble_mortar_facet3(xs, xm, sf, mf, seg, n, s_dofs, m_dofs, n_dofs, **kw)
    none = assemble_mortar_facet3(xs, xm, sf, mf, seg, n, s_dofs, m_dofs, n_dofs,
                                  rows=np.zeros(ns, dtype=bool), **kw)  # fmt: skip
    assert none.G.nnz == 0 and none.dD.nnz == 0
    rows = np.zeros(ns, dtype=bool)
    rows[[1, 4, ns - 1]] = True
    part = with_derivative_rows(none, rows)
    for name in ("G", "dD"):
        a, b = getattr(full, name).toarray(), getattr(part, name).toarray()
        np.testing.assert_allclose(b[rows], a[rows], rtol=1e-13, atol=1e-15)
        assert not b[~rows].any()
    for name in ("M", "Bt", "C", "Ds"):
        np.testing.assert_array_equal(getattr(part, name).toarray(), getattr(full, name).toarray())
    np.testing.assert_array_equal(part.gap, full.gap)
    np.testing.assert_array_equal(part.D, full.D)
    # without multipliers no pair derivative is computed at first; the later rows are
    # the same
    bare = assemble_mortar_facet3(xs, xm, sf, mf, seg, n, s_dofs, m_dofs, n_dofs,
                                  normal_derivative=dn, rows=np.zeros(ns, dtype=bool))  # fmt: skip
    late = with_derivative_rows(bare, rows)
    np.testing.assert_allclose(late.G.toarray()[rows], full.G.toarray()[rows], rtol=1e-13,
                               atol=1e-15)  # fmt: skip
    np.testing.assert_allclose(late.dD.toarray()[rows], full.dD.toarray()[rows], rtol=1e-13,
                               atol=1e-15)  # fmt: skip
    # C at other multipliers from the stored moments equals a fresh build with them
    lam2 = np.random.default_rng(2).uniform(0.1, 2.0, ns)
    lam2[::2] = 0.0
    fresh = assemble_mortar_facet3(xs, xm, sf, mf, seg, n, s_dofs, m_dofs, n_dofs, lam=lam2,
                                   normal_derivative=dn)  # fmt: skip
    Cf = fresh.C.toarray()
    assert np.abs(Cf).max() > 0
    for start in (none, bare):
        np.testing.assert_allclose(start.force_tangent(lam2).toarray(), Cf, rtol=1e-13,
                                   atol=1e-15 * np.abs(Cf).max())  # fmt: skip
    # a state built with all rows is returned as it is
    assert with_derivative_rows(full, rows) is full


def test_zero_area_integration_cell_adds_nothing_and_no_division():
    """A slave and a master quad4 that share a corner to the last bit (the pole facets of
    the built-in Hertz meshes on a held flat master, in centred coordinates): the clip
    polygon repeats that corner, so one fan cell has zero area. It adds nothing, its
    derivative is finite, and the derivative driver gives the value-only driver's
    moments."""
    xs = np.array([
        [-5.360969700755287, -5.360969700755287, 1.9912144231633608],
        [-5.360969700755287, -4.866485379592275, 1.9903629636895683],
        [-4.862312327050561, -4.862312327050561, 1.989558308961312],
        [-4.866485379592275, -5.360969700755287, 1.9903629636895666],
    ])[None]  # fmt: skip
    xm = np.array([
        [-4.860969700755287, -5.360969700755287, 1.9912144231633606],
        [-4.860969700755287, -4.860969700755287, 1.9912144231633606],
        [-5.360969700755287, -4.860969700755287, 1.9912144231633606],
        [-5.360969700755287, -5.360969700755287, 1.9912144231633606],
    ])[None]  # fmt: skip
    seg = segment_facets3(xs, xm, np.array([0]), np.array([0]))
    assert seg.slave_facet.size == 1
    vals, jac = pair_moments(xs, xm, seg)
    only, _ = pair_moments(xs, xm, seg, need=np.zeros(1, dtype=bool))
    assert np.all(np.isfinite(vals)) and np.all(np.isfinite(jac))
    np.testing.assert_allclose(vals, only, rtol=1e-13, atol=1e-15)
    # De sums to the overlap area: the slave facet lies inside the master in projection
    De = vals[0, 16:20]
    area = 0.5 * np.linalg.norm(np.cross(xs[0, 2] - xs[0, 0], xs[0, 3] - xs[0, 1]))
    assert De.sum() == pytest.approx(area, rel=1e-12)  # measured 2e-16


def _exact_clip(P, Q):
    """Q (counter-clockwise) clipped by the convex P, in exact rationals."""
    from fractions import Fraction

    poly = [tuple(Fraction(c) for c in q) for q in Q]
    P = [tuple(Fraction(c) for c in p) for p in P]
    for a, b in zip(P, P[1:] + P[:1], strict=True):

        def side(v, a=a, b=b):
            return (b[0] - a[0]) * (v[1] - a[1]) - (b[1] - a[1]) * (v[0] - a[0])

        out = []
        for u, v in zip(poly, poly[1:] + poly[:1], strict=True):
            su, sv = side(u), side(v)
            if su >= 0:
                out.append(u)
            if (su >= 0) != (sv >= 0):
                t = su / (su - sv)
                out.append((u[0] + t * (v[0] - u[0]), u[1] + t * (v[1] - u[1])))
        poly = out
    return poly


def _exact_linear_moments(poly, P):
    """int over the polygon of the linear shape functions of the triangle P, exactly."""
    from fractions import Fraction

    P = [tuple(Fraction(c) for c in p) for p in P]

    def bary(v):
        d = [(P[k][0] - v[0], P[k][1] - v[1]) for k in range(3)]
        w = [d[(k + 1) % 3][0] * d[(k + 2) % 3][1] - d[(k + 2) % 3][0] * d[(k + 1) % 3][1]
             for k in range(3)]  # fmt: skip
        return [wk / sum(w) for wk in w]

    out = [Fraction(0)] * 3
    c = poly[0]
    for a, b in zip(poly[1:-1], poly[2:], strict=True):
        area = ((a[0] - c[0]) * (b[1] - c[1]) - (b[0] - c[0]) * (a[1] - c[1])) / 2
        for i in range(3):
            out[i] += area * (bary(c)[i] + bary(a)[i] + bary(b)[i]) / 3
    return [float(v) for v in out]


@pytest.mark.parametrize("km", [3, 4])
@pytest.mark.parametrize("offset, angle", [(3e-13, 1e-9), (-3e-13, 1e-9), (3e-13, -1e-9),
                                           (2e-12, 1e-9), (0.0, 1e-10)])  # fmt: skip
def test_nearly_parallel_edge_crossing_keeps_the_exact_moments(km, offset, angle):
    """A master edge at an angle of 1e-9 to the slave diagonal, with its end within the clip
    tolerance of that diagonal (both surfaces of a tet block split along x = y): the
    kernel recomputes the crossing of the two lines, which lies up to 1e-3 beyond the
    vertex that the clip kept, so the fan folds over itself there. The signed cell
    Jacobian cancels the fold; |J| counted it twice (errors of 1e-4 in D_e, and a residual
    that jumps as the lines turn by 1e-13). Reference: the overlap clipped in rationals."""
    P = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]])
    out = np.array([-1.0, 1.0]) / np.sqrt(2.0)  # off the diagonal, away from the slave
    q_near = np.array([0.05, 0.05]) + offset * out
    q_far = np.array([0.9, 0.9]) + (offset + angle * 0.85 * np.sqrt(2.0)) * out
    Q = [q_far, q_near, np.array([0.6, -0.3])] + ([np.array([1.3, 0.3])] if km == 4 else [])
    Q = np.array(Q)  # counter-clockwise
    xs = np.c_[P, np.zeros(3)][None]
    xm = np.c_[Q[::-1], np.zeros(km)][None]  # the master faces the slave
    seg = segment_facets3(xs, xm, np.array([0]), np.array([0]))
    assert seg.n_pairs == 1 and np.any(seg.kind[0, : seg.n_vertices[0]] == 2)
    vals, jac = pair_moments(xs, xm, seg)
    exact = _exact_linear_moments(_exact_clip(P.tolist(), Q.tolist()), P.tolist())
    De = vals[0, 9:12]
    # the clip tolerance (1e-12 of the facet size) bounds what may differ
    np.testing.assert_allclose(De, exact, rtol=0, atol=2e-12 * sum(exact))
    assert np.all(np.isfinite(jac))
