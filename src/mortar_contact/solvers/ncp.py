"""Nodal conditions of frictional contact and their linearisation, one object per
enforcement (augmented Lagrangian, penalty); the normal condition of frictionless contact
has its own objects (:mod:`mortar_contact.solvers.enforcement`), so that a frictionless run
never imports this module.

At a covered slave node j the back end gives the weighted gap
:math:`\\tilde g_j = (B_n u)_j + g^0_j` and the weighted slip of the step
:math:`s_j = -(G_t u)_j + s^0_j` (:math:`n_t` components), affine in the unknowns u. An
enforcement turns them and the multipliers into

* the trial values of the complementarity functions of Hüeber, Stadler and Wohlmuth
  (2008): the augmented pressure :math:`\\hat\\lambda_{n,j}` and the trial traction
  :math:`\\sigma_j` (:meth:`trial`); the driver decides from them which nodes are
  inactive, stick or slip, with the law's slip bound
  :math:`b_j = a_j \\max(0, \\hat\\lambda_{n,j}) + c_j`;
* the rows of one semi-smooth Newton step for given sets, :math:`C u + L\\lambda = r`
  with :math:`C = [\\mathrm{diag}(c_n) B_n;\\ \\mathrm{blockdiag}(c_t) G_t]` and
  :math:`\\lambda = (\\lambda_n, \\lambda_t)` node-major (:meth:`rows`):

  - inactive: :math:`\\lambda_{n,j} = 0`, :math:`\\lambda_{t,j} = 0`;
  - stick: :math:`\\tilde g_j = 0` and :math:`s_j = 0` (ALM) or the regularised
    :math:`\\lambda_{n,j} = -\\varepsilon_j\\tilde g_j/D_{jj}`,
    :math:`\\lambda_{t,j} = \\lambda^{prev}_{t,j} + \\varepsilon_j s_j/D_{jj}` (penalty);
  - slip: the normal row of stick and the Newton step of
    :math:`F = \\lambda_t - b\\,\\sigma/|\\sigma| = 0` at the last iterate
    (:func:`slip_condition`);
  - a tangent along which the node and its master points are held by Dirichlet
    conditions carries no multiplier (its force is a reaction).

The back ends (:mod:`mortar_contact.solvers.friction_systems`) only see these rows; the
laws only their coefficients (a, c).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp


def slip_condition(lam_t: np.ndarray, bound: np.ndarray, sigma: np.ndarray):
    """The slip condition of each node, :math:`F = \\lambda_t - b\\,\\xi(\\sigma)` with
    :math:`\\xi = \\sigma/|\\sigma|`, and its derivatives: ``(F (n, nt), dF/db (n, nt),
    dF/dsigma (n, nt, nt))``, :math:`\\partial F/\\partial b = -\\xi`,
    :math:`\\partial F/\\partial\\sigma = -(b/|\\sigma|)(I - \\xi\\xi^T)`
    (:math:`\\partial F/\\partial\\lambda_t = I`)."""
    size = np.linalg.norm(sigma, axis=1)
    xi = sigma / np.where(size > 0, size, 1.0)[:, None]
    nt = sigma.shape[1]
    P = np.eye(nt)[None] - xi[:, :, None] * xi[:, None, :]
    dF_dsigma = -(bound / np.where(size > 0, size, 1.0))[:, None, None] * P
    return lam_t - bound[:, None] * xi, -xi, dF_dsigma


@dataclass
class NodalSets:
    """The state of the covered slave nodes that the rows are linearised at."""

    active: np.ndarray  # (n_c,) bool
    stick: np.ndarray  # (n_c,) bool, meaningful where active
    sigma: np.ndarray  # (n_c, nt) trial traction of the last iterate
    bound: np.ndarray  # (n_c,) slip bound of the last iterate, >= 0


@dataclass
class NodalRows:
    """:math:`C u + L \\lambda = r`, :math:`C = [\\mathrm{diag}(c_n) B_n;\\
    \\mathrm{blockdiag}(c_t) G_t]`."""

    cn: np.ndarray  # (n_c,)
    ct: np.ndarray  # (n_c, nt, nt)
    L: sp.csr_matrix  # (n_l, n_l), n_l = n_c (1 + nt)
    r: np.ndarray  # (n_l,)

    def constraint_matrix(self, Bn, Gt):
        """C for the operators ``Bn`` (n_c, n) and ``Gt`` (n_c nt, n), dense or sparse."""
        n_c, nt, _ = self.ct.shape
        if sp.issparse(Bn):
            Ct = _block_diagonal(self.ct) @ Gt
            return sp.vstack([sp.diags(self.cn) @ Bn, Ct]).tocsr()
        Ct = np.einsum("jab,jbi->jai", self.ct, Gt.reshape(n_c, nt, -1)).reshape(n_c * nt, -1)
        return np.vstack([self.cn[:, None] * Bn, Ct])


def _block_diagonal(blocks: np.ndarray) -> sp.csr_matrix:
    """The block-diagonal sparse matrix of the (n, k, k) blocks."""
    n, k, _ = blocks.shape
    base = k * np.arange(n)[:, None, None]
    rows = np.broadcast_to(base + np.arange(k)[None, :, None], blocks.shape)
    cols = np.broadcast_to(base + np.arange(k)[None, None, :], blocks.shape)
    return sp.csr_matrix((blocks.ravel(), (rows.ravel(), cols.ravel())), shape=(n * k, n * k))


class _Enforcement:
    """Shared data of both enforcements at the covered slave nodes: D_jj, the parameter
    eps_j, the law's (a_j, c_j), the tangents with a free DOF, the tangential multipliers
    of the last converged step, and ``k``, the scale of the exact constraint rows (the
    stiffness the interface DOFs see)."""

    def __init__(self, D, eps, a, c, t_free, lt_prev, k: float) -> None:
        self.D, self.eps, self.a, self.c = D, eps, a, c
        self.t_free, self.lt_prev, self.k = t_free, lt_prev, float(k)
        self.n_c, self.nt = t_free.shape
        self.rn = np.arange(self.n_c)
        self.rt = self.n_c + self.nt * self.rn[:, None] + np.arange(self.nt)[None, :]

    def bound(self, lam_hat: np.ndarray) -> np.ndarray:
        """The slip bound :math:`b = a \\max(0, \\hat\\lambda_n) + c`."""
        return self.a * np.maximum(lam_hat, 0.0) + self.c

    # the pieces of the rows that depend on the enforcement
    regularised = False

    def rows(self, sets: NodalSets, g0: np.ndarray, s0: np.ndarray) -> NodalRows:
        """The rows of one Newton step with the sets ``sets``, for the gap
        :math:`B_n u + g^0` and the slip :math:`-G_t u + s^0`."""
        n_c, nt, rn, rt = self.n_c, self.nt, self.rn, self.rt
        D, eps = self.D, self.eps
        active, stick = sets.active, sets.stick
        cn = np.zeros(n_c)
        ct = np.zeros((n_c, nt, nt))
        r = np.zeros(n_c * (1 + nt))
        Li, Lj, Lv = [], [], []

        def entries(i, j, v):
            i, j = np.broadcast_arrays(np.asarray(i), np.asarray(j))
            Li.append(i.ravel())
            Lj.append(j.ravel())
            Lv.append(np.broadcast_to(v, i.shape).ravel())

        e = eps / D
        # normal rows
        if self.regularised:
            cn[active] = e[active]
            entries(rn[active], rn[active], 1.0)
            r[rn[active]] = -e[active] * g0[active]
        else:
            cn[active] = self.k
            r[rn[active]] = -self.k * g0[active]
        entries(rn[~active], rn[~active], 1.0)
        # stick rows on the tangents with a free DOF
        keep = self.t_free & (active & stick)[:, None]
        j_k, a_k = np.nonzero(keep)
        if self.regularised:
            ct[j_k, a_k, a_k] = e[j_k]
            entries(rt[keep], rt[keep], 1.0)
            r[rt[keep]] = self.lt_prev[keep] + e[j_k] * s0[keep]
        else:
            ct[j_k, a_k, a_k] = self.k
            r[rt[keep]] = self.k * s0[keep]
        entries(rt[~active].ravel(), rt[~active].ravel(), 1.0)
        # slip rows: the Newton step of F = lam_t - b(lam_n) xi(sigma) at the last iterate,
        # b = a lam_n + c and sigma = lam_t + eps s / D (penalty: lam_t of the last step +
        # eps s / D): with P sigma_old = 0 it reads
        # lam_t - a xi lam_n + dF/dsigma sigma = c xi (dF/dsigma = 0 in 2D)
        sl = np.flatnonzero(active & ~stick)
        if sl.size:
            _, dF_db, dF_ds = slip_condition(np.zeros((sl.size, nt)), sets.bound[sl],
                                             sets.sigma[sl])  # fmt: skip
            xi = -dF_db
            own = 0.0 if self.regularised else 1.0  # does sigma hold this step's lam_t
            blk = np.eye(nt)[None] + own * dF_ds
            entries(rt[sl][:, :, None], rt[sl][:, None, :], blk)
            w = -dF_ds * e[sl][:, None, None]  # sigma's u part: -(eps/D) G_t u
            ct[sl] = w
            entries(rt[sl], rn[sl][:, None], -self.a[sl][:, None] * xi)
            r[rt[sl]] = self.c[sl][:, None] * xi + np.einsum("jab,jb->ja", w, s0[sl])
            if self.regularised:
                r[rt[sl]] -= np.einsum("jab,jb->ja", dF_ds, self.lt_prev[sl])
        n_l = n_c * (1 + nt)
        L = sp.csr_matrix((np.concatenate(Lv), (np.concatenate(Li), np.concatenate(Lj))),
                          shape=(n_l, n_l))  # fmt: skip
        held = ~self.t_free & active[:, None]
        if held.any():
            # a held tangent: lam_t = 0 (its row of C and L replaced)
            j_h, a_h = np.nonzero(held)
            ct[j_h, a_h, :] = 0.0
            rows_h = rt[held]
            keep_rows = np.ones(n_l)
            keep_rows[rows_h] = 0.0
            unit = np.zeros(n_l)
            unit[rows_h] = 1.0
            L = (sp.diags(keep_rows) @ L + sp.diags(unit)).tocsr()
            r[rows_h] = 0.0
        return NodalRows(cn=cn, ct=ct, L=L, r=r)


class AugmentedNCP(_Enforcement):
    """ALM: the multipliers are unknowns, the conditions hold exactly;
    :math:`\\hat\\lambda_n = \\lambda_n - \\varepsilon\\tilde g/D`,
    :math:`\\sigma = \\lambda_t + \\varepsilon s/D`."""

    regularised = False

    def trial(self, lam_n, lam_t, gap, slip):
        e = self.eps / self.D
        return lam_n - e * gap, lam_t + e[:, None] * slip


class PenaltyNCP(_Enforcement):
    """Penalty: :math:`\\hat\\lambda_n = -\\varepsilon\\tilde g/D` is the pressure and the
    stick traction a spring from the last step, :math:`\\sigma = \\lambda^{prev}_t +
    \\varepsilon s/D`."""

    regularised = True

    def trial(self, lam_n, lam_t, gap, slip):
        e = self.eps / self.D
        return -e * gap, self.lt_prev + e[:, None] * slip


def enforcement(formulation, *args, **kwargs) -> _Enforcement:
    """The enforcement of a formulation (:class:`~mortar_contact.formulation.ALM` or
    :class:`~mortar_contact.formulation.Penalty`)."""
    from mortar_contact.formulation import ALM

    cls = AugmentedNCP if isinstance(formulation, ALM) else PenaltyNCP
    return cls(*args, **kwargs)
