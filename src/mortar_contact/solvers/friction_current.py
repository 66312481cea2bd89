"""One load step of frictional contact on the current geometry (``geometry="current"``).

The mortar operators, the nodal normals and tangents are those of the current
coordinates; the weighted slip of the step is the objective one of
:func:`~mortar_contact.conditions.tangential.objective_slip`, measured against the
operators D^n, M^n of the last converged configuration. Every iteration linearises at the
iterate u_k (``normal_variation=True``: with the variation of normals and tangents):

.. math::
    \\tilde g(u) \\approx \\tilde g_k + G_k (u - u_k), \\qquad
    s(u) \\approx s_k + S_k (u - u_k),

and solves the semi-smooth Newton system of the nodal conditions
(:mod:`mortar_contact.solvers.ncp`, the sets decided at u_k by
:class:`~mortar_contact.solvers.friction.SetUpdate`) with the equilibrium

.. math::
    K u - C_k (u - u_k) - F_{n,k} \\lambda_n - F_{t,k} \\lambda_t = f,

:math:`F` the force operators (:math:`B^T` along the normals and the tangents) and
:math:`C_k` their derivative at the multipliers of u_k, as one sparse saddle-point system
on the free DOFs (SuperLU, or GMRES with the zone/AMG preconditioner of the linear route).
The iteration starts from the geometrically linear frictional step. The step has
converged when the sets and slip directions repeat, the force residual is below
``tol_residual`` and the last correction below ``tol_displacement``.
"""

from __future__ import annotations

import time

import numpy as np
import scipy.sparse as sp

from mortar_contact.errors import ConvergenceError
from mortar_contact.friction import Coulomb
from mortar_contact.solvers.enforcement import normal_enforcement
from mortar_contact.solvers.ncp import NodalSets, enforcement

#: the loosest relative tolerance of a GMRES correction (inexact Newton)
FORCING_MAX = 1e-3


def _node_major(blocks: list[sp.spmatrix], axis: int) -> sp.csr_matrix:
    """Stack the per-tangent blocks (n rows or columns each) node-major: index nt j + a."""
    nt = len(blocks)
    M = sp.vstack(blocks) if axis == 0 else sp.hstack(blocks)
    n = blocks[0].shape[axis]
    order = (np.arange(nt)[None, :] * n + np.arange(n)[:, None]).ravel()
    M = M.tocsr() if axis == 0 else M.tocsc()
    return (M[order] if axis == 0 else M[:, order]).tocsr()


def solve_frictional_step_current(system, load_factor: float):
    """Solve one frictional load step on the current geometry; returns a StepResult."""
    from mortar_contact.conditions.tangential import (
        frame_axes,
        objective_slip,
        tangent_frame_derivative,
        tangent_frames,
    )
    from mortar_contact.solvers import newton
    from mortar_contact.solvers.friction import (
        DIRECTION_TOL,
        MAX_RELEASES,
        SetUpdate,
        _amg,
        check_settled,
        free_stiffness,
        free_tangents,
        frictional_result,
        geometrically_linear_step,
        violations,
    )
    from mortar_contact.solvers.friction_systems import RTOL, solve_direct, solve_gmres
    from mortar_contact.solvers.linear import prefer_amg

    settings = system.settings
    finite = system.finite_strain
    if finite:
        # finite strain starts from the last converged state: the reference pairing of a
        # body that has slid is not that of its current position
        predictor = None
        newton._TIMINGS.clear()
    else:
        # the predictor: the step with the geometrically linear kinematics (exact for its
        # sets in a few solves), from which the iteration on the current geometry starts
        predictor = geometrically_linear_step(system, load_factor)
    nv = bool(settings.normal_variation)
    T = newton._TIMINGS  # (cleared by the predictor)
    nt, n_dofs = system.dim - 1, system.n_dofs
    pairs = system.pairs
    u0 = system.u.copy()
    target = u0.copy()
    target[system.fixed] = system.prescribed(load_factor)[system.fixed]
    radii = newton.search_radii(system, u0, target)
    pdata = [newton._pair_data(system, p, u0, r) for p, r in zip(pairs, radii, strict=True)]
    # the reference normals (fixed without normal variation) and the operators D^n, M^n
    # of the last converged configuration. Finite strain takes the normals of that
    # configuration instead: a body that has slid no longer overlaps its partner in the
    # reference configuration
    if finite:
        for pd in pdata:
            pd.normals0 = None
    else:
        newton._reference_base(system, pdata, pairs)
    previous = newton._evaluate_current(system, pdata, pairs, u0, False, values_only=True).parts
    # the construction axes of the 3D tangent frames, from those normals: fixed within the
    # step, so that the frames turn continuously with the normals
    axes = [frame_axes(pd.normals0) for pd in pdata]
    counts = [pd.s_nodes.shape[0] for pd in pdata]
    n_s = int(sum(counts))
    coeffs = [(p.friction or Coulomb(0.0)).coefficients(load_factor) for p in pairs]
    a_slip = np.repeat([a for a, _ in coeffs], counts)
    c_slip = np.repeat([c for _, c in coeffs], counts)
    eps = np.concatenate([pd.eps for pd in pdata])
    w = np.concatenate([pd.w for pd in pdata])
    # the tangential multipliers of the last converged step (the penalty's stick spring)
    lt_prev = np.concatenate([
        t if t is not None and t.shape == (k, nt) else np.zeros((k, nt))
        for t, k in zip(system.tangential_multipliers or [None] * len(pdata), counts,
                        strict=True)
    ])  # fmt: skip
    free = system.free
    K = system.stiffness()
    Kff = free_stiffness(system)
    ud = target.copy()
    ud[free] = 0.0
    f = system.force_at(load_factor)
    fhat = (f - K @ ud)[free]
    kd = K.diagonal()
    # the linear back end: SuperLU, or GMRES with the zone/AMG preconditioner (as the
    # linear route chooses them; the interface system is not used here: K - C changes)
    choice = settings.linear_solver
    if choice == "auto":
        choice = "amg" if prefer_amg(system) else "direct"
    amg = _amg(system) if choice == "amg" else None
    if predictor is None:
        from mortar_contact.solvers.finite_strain import first_iterate, step_length

        u = first_iterate(system, u0, target).copy()
        lam_n = np.concatenate([
            m if m is not None and m.shape == (k,) else np.zeros(k)
            for m, k in zip(system.multipliers or [None] * len(pdata), counts, strict=True)
        ])  # fmt: skip
        lam_t = lt_prev.copy()
        start_active = lam_n > 0
        # nodes at the friction cone of the last step slip on
        start_stick = start_active & (
            np.linalg.norm(lam_t, axis=1) < (1.0 - 1e-8) * (a_slip * lam_n + c_slip)
        )
    else:
        u = predictor.u.copy()
        lam_n = np.concatenate([r.multiplier for r in predictor.contact])
        lam_t = np.concatenate([r.tangential for r in predictor.contact])
        start_active = np.concatenate([r.active for r in predictor.contact])
        start_stick = np.concatenate([r.stick for r in predictor.contact])
    motion = float(np.abs((target - u0)[system.fixed]).max()) if system.fixed.size else 0.0

    def evaluate(u, lam_n, lam_t):
        """The contact quantities at u, linearised there (C at the multipliers)."""
        c = newton._evaluate_current(system, pdata, pairs, u, nv)
        c = c.with_rows(np.ones(n_s, dtype=bool)).with_multipliers(lam_n)
        x = system.contact_coordinates(u)
        s_parts, S_parts, Ft_parts, frames_all = [], [], [], []
        Ct = sp.csr_matrix((n_dofs, n_dofs))
        off = 0
        for k, (pd, mo) in enumerate(zip(pdata, c.parts, strict=True)):
            n = pd.s_nodes.shape[0]
            xs, xm = x[pd.s_nodes], x[pd.m_nodes]
            frames = tangent_frames(mo.normals, axes[k])
            dframes = (tangent_frame_derivative(mo.normals, mo.normal_derivative, axes[k])
                       if nv and mo.normal_derivative is not None else None)  # fmt: skip
            s_k, S_k, ops = objective_slip(mo, frames, dframes, previous[k], xs, xm,
                                           pd.s_dofs, pd.m_dofs, n_dofs,
                                           lam_t[off : off + n])  # fmt: skip
            s_parts.append(s_k)
            S_parts.append(S_k)
            Ft_parts.append(_node_major([op.Bt for op in ops], axis=1))
            for op in ops:
                if op.C is not None:
                    Ct = Ct + op.C
            frames_all.append(frames)
            off += n
        S = sp.vstack(S_parts).tocsr()
        Ft = sp.hstack(Ft_parts).tocsr()
        return c, np.concatenate(s_parts), S, Ft, (c.C + Ct).tocsr(), np.concatenate(frames_all)

    history = [] if predictor is None else list(predictor.history)
    update = SetUpdate(n_s)
    size_t = np.linalg.norm(lam_t, axis=1)
    xi = np.where((start_active & ~start_stick)[:, None],
                  lam_t / np.where(size_t > 0, size_t, 1.0)[:, None], 0.0)  # fmt: skip
    sets = NodalSets(active=start_active, stick=start_stick, sigma=lam_t.copy(),
                     bound=size_t.copy())  # fmt: skip
    du_size = np.inf
    converged = False
    releases = 0
    normal = normal_enforcement(system.formulation)
    t_free = None
    for it in range(settings.max_iterations):
        c, slip, S, Ft, C, frames = evaluate(u, lam_n, lam_t)
        covered = c.D > newton.MIN_COVERAGE * w
        D = np.where(covered, c.D, 1.0)
        if t_free is None:
            t_free = free_tangents(c.Bt[free].tocsc(), Ft[free].tocsc(), nt)
        law = enforcement(system.formulation, D, eps, a_slip, c_slip, t_free, lt_prev,
                          float(kd[free].mean()))  # fmt: skip
        lam_hat, sigma = law.trial(lam_n, lam_t, c.gap, slip)
        lam_hat = np.where(covered, lam_hat, -1.0)
        bound = law.bound(lam_hat)
        if finite:
            # the bulk linearised at u: f_int(u) + K_T (v - u) on the free DOFs
            f_int, K_T = system.residual_force_and_tangent(u)
            Kff = K_T[free][:, free].tocsr()
            fhat = f[free] - f_int[free] + Kff @ u[free]
            R = (f_int - f - c.Bt @ lam_n - Ft @ lam_t.ravel())[free]
            scale = max(float(np.linalg.norm(f[free])), float(np.linalg.norm(f_int)), 1e-300)
        else:
            R = (K @ u - f - c.Bt @ lam_n - Ft @ lam_t.ravel())[free]
            scale = max(float(np.linalg.norm(fhat)), float(np.linalg.norm(Kff @ u[free])),
                        1e-300)  # fmt: skip
        res = float(np.linalg.norm(R)) / scale
        new_active, new_stick, new_xi, turn = update(sets, xi, lam_hat, sigma, bound, True)
        if it == 0 and predictor is None:
            # the nodes in contact keep their state of the last step (at the first iterate
            # their slip is still zero, which makes every node look sticking); the first
            # guess of the frictionless iteration adds nodes closer than half the step's
            # prescribed motion, sticking, when nothing touched before (once in contact
            # the zone moves by a node or less per step: the guess would only add nodes
            # at its edges that the next iteration lifts off)
            kept = new_active & start_active
            new_stick = np.where(kept, start_stick, new_stick)
            reach = 0.0 if start_active.any() else motion
            guess = newton._active_set(normal, lam_n, c, covered, True,
                                       settings.active_check_factor, reach)  # fmt: skip
            new_stick |= guess & ~new_active
            new_active |= guess
        new_active &= covered
        changed = int(np.sum(new_active != sets.active) + np.sum(new_stick != sets.stick))
        slipping = new_active & ~new_stick
        xi = np.where(slipping[:, None], new_xi, xi)
        new_sets = NodalSets(active=new_active, stick=new_stick, sigma=sigma,
                             bound=np.maximum(bound, 0.0))  # fmt: skip
        u_size = max(float(np.abs(u[free]).max(initial=0.0)), 1e-300)
        history.append(dict(it=it, res=res, gap=np.nan, du=du_size / u_size,
                            kinematics="current", n_active=int(new_sets.active.sum()),
                            n_changed=changed,
                            n_stick=int((new_sets.active & new_sets.stick).sum()),
                            n_frozen=int(update.frozen.sum()), turn=turn))  # fmt: skip
        if (changed == 0 and turn <= DIRECTION_TOL
                and res <= settings.tol_residual
                and du_size <= settings.tol_displacement * u_size):  # fmt: skip
            bad = violations(new_active, new_stick, lam_n, lam_hat, sigma, bound, slip,
                             t_free)  # fmt: skip
            frozen_bad = bad & update.frozen & new_active
            if not (frozen_bad.any() and releases < MAX_RELEASES):
                converged = True
                break
            # frozen nodes settled in the state that violates their conditions (a slip node
            # whose trial traction lies inside the cone or against its slip, a stick node
            # beyond it): they take the other state, still frozen, and the iteration goes on
            releases += 1
            new_stick = np.where(frozen_bad, ~new_stick, new_stick)
            slipping = new_active & ~new_stick
            xi = np.where((frozen_bad & slipping)[:, None], new_xi, xi)
            new_sets = NodalSets(active=new_active, stick=new_stick, sigma=sigma,
                                 bound=np.maximum(bound, 0.0))  # fmt: skip
        sets = new_sets
        # the rows of this linearisation on the free DOFs: gap = G u + g0 and
        # slip = -(-S) u + s0, with g0 = g_k - G u_k and s0 = s_k - S u_k
        Gf, Sf = c.G[:, free].tocsr(), S[:, free].tocsr()
        g0 = c.gap - Gf @ u[free]
        s0 = slip - (Sf @ u[free]).reshape(n_s, nt)
        rows = law.rows(sets, g0, s0)
        Crow = rows.constraint_matrix(Gf, -Sf)
        Cff = C[free][:, free]
        F = sp.hstack([c.Bt[free], Ft[free]]).tocsr()
        A = sp.bmat([[Kff - Cff, -F], [Crow, rows.L]], format="csc")
        b = np.concatenate([fhat - Cff @ u[free], rows.r])
        t0 = time.perf_counter()
        nf = free.shape[0]
        try:
            if amg is None:
                x = solve_direct(A, b)
            else:
                # the correction from the iterate, to RTOL of its own residual (the
                # system's right-hand side holds K u, far larger than the force residual
                # near convergence)
                # (inexact Newton: to a tenth of this iterate's relative residual, at most
                # FORCING_MAX, and never below RTOL)
                x0 = np.concatenate([u[free], lam_n, lam_t.ravel()])
                rtol = max(RTOL, min(FORCING_MAX, 0.1 * res))
                dx, _ = solve_gmres(A, b - A @ x0, Crow, amg, np.zeros_like(x0), rtol)
                x = x0 + dx
        except ConvergenceError as exc:
            raise ConvergenceError(exc.reason, history) from exc
        T["linear_solve"] += time.perf_counter() - t0
        if finite:
            # the share of the correction that keeps every element's J > 0
            du = np.zeros(n_dofs)
            du[free] = x[:nf] - u[free]
            alpha = step_length(system, u, du)
            if alpha < 1.0:
                history[-1]["step_length"] = alpha
                x = np.concatenate([u[free], lam_n, lam_t.ravel()]) + alpha * (
                    x - np.concatenate([u[free], lam_n, lam_t.ravel()]))  # fmt: skip
        du_size = float(np.abs(x[:nf] - u[free]).max(initial=0.0))
        u = u.copy()
        u[free] = x[:nf]
        lam_n = x[nf : nf + n_s]
        lam_t = x[nf + n_s :].reshape(n_s, nt)
        if not np.all(np.isfinite(x)):
            raise ConvergenceError("the frictional Newton iteration diverged", history)
    if not converged:
        raise ConvergenceError(
            f"frictional Newton iteration on the current geometry not converged in "
            f"{settings.max_iterations} iterations", history,
        )  # fmt: skip
    active, stick = sets.active, sets.stick
    check_settled(active, stick, lam_n, lam_hat, sigma, bound, slip, t_free, history)
    lam_n = np.where(active, lam_n, 0.0)
    lam_t = np.where(active[:, None], lam_t, 0.0)
    return frictional_result(system, pdata, c, lam_n, lam_t, active, stick,
                             Ft @ lam_t.ravel(), frames, u, history, T,
                             "amg" if amg is not None else "direct")  # fmt: skip
