"""The finite-strain bulk assembled two ways: scikit-fem forms against the numba kernel of
``mortar_contact.hyperelasticity``, with their difference and their wall times.

What it shows: the consistent tangent and internal force of the compressible Neo-Hookean
law (total Lagrangian) written once as scikit-fem ``BilinearForm`` / ``LinearForm`` on the
deformation gradient of a given displacement, and once as the package's kernel, agree to
round-off; the kernel is what the package uses because it is faster (the small-strain P1
tetrahedron kernel is the precedent).

Usage::

    python examples/hyperelastic_assembly.py                # 2D P1 and 3D P1, three sizes
    python examples/hyperelastic_assembly.py --json out.json --repeat 5

Times are medians of ``--repeat`` warm assemblies of the tangent and the force at one
displacement (the kernel's first-call compilation or cache load excluded and reported as
``time_first_kernel_s``); ``rel_diff_K`` and ``rel_diff_f`` are max |difference| / max |value|.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import numpy as np
import skfem
from skfem.helpers import grad

import mortar_contact as mc

E, NU = 10.0, 0.3


def lame() -> tuple[float, float]:
    return E * NU / ((1 + NU) * (1 - 2 * NU)), E / (2 * (1 + NU))


def _kinematics(du, dim: int):
    """F, C^-1, ln J and S of the Neo-Hookean law at the integration points of the
    displacement gradient ``du`` (dim, dim, elements, points)."""
    lam, mu = lame()
    F = np.eye(dim)[:, :, None, None] + du
    C = np.einsum("kiep,kjep->ijep", F, F)
    Cm = np.moveaxis(C, (0, 1), (-2, -1))
    Ci = np.moveaxis(np.linalg.inv(Cm), (-2, -1), (0, 1))
    lnJ = np.log(np.linalg.det(np.moveaxis(F, (0, 1), (-2, -1))))
    S = lam * lnJ * Ci + mu * (np.eye(dim)[:, :, None, None] - Ci)
    return F, Ci, lnJ, S


def stress_fields(du, dim: int):
    """The tangent moduli A_iKjL = delta_ij S_KL + F_iM CC_MKNL F_jN and the first
    Piola-Kirchhoff stress P = F S at the integration points (computed once per assembly,
    outside the forms, which scikit-fem calls once per pair of local basis functions)."""
    lam, mu = lame()
    F, Ci, lnJ, S = _kinematics(du, dim)
    g = mu - lam * lnJ
    CC = lam * np.einsum("klep,mnep->klmnep", Ci, Ci) + g * (
        np.einsum("kmep,lnep->klmnep", Ci, Ci) + np.einsum("knep,lmep->klmnep", Ci, Ci)
    )
    A = np.einsum("ij,KLep->iKjLep", np.eye(dim), S) + np.einsum(
        "iMep,MKNLep,jNep->iKjLep", F, CC, F
    )
    return A, np.einsum("iLep,LKep->iKep", F, S)


@skfem.BilinearForm
def tangent(u, v, w):
    return np.einsum("iKjLep,jLep,iKep->ep", w["A"], grad(u), grad(v))


@skfem.LinearForm
def force(v, w):
    return np.einsum("iKep,iKep->ep", w["P"], grad(v))


def displacement(solid, seed: int = 0) -> np.ndarray:
    """A stretch and shear of 15 % plus a small random field."""
    rng = np.random.default_rng(seed)
    X = solid.dof_locations()
    comp = np.arange(solid.n_dofs) % solid.dim
    G = np.array([[0.15, 0.1, -0.05], [-0.1, -0.12, 0.05], [0.05, 0.1, 0.1]])[: solid.dim]
    return np.einsum("ik,ki->i", G[comp][:, : solid.dim], X) + 1e-3 * rng.standard_normal(
        solid.n_dofs
    )


def measure(mesh, repeat: int) -> dict:
    dim = mesh.dim()
    solid = mc.Solid(mesh, material=mc.NeoHookean(E=E, nu=NU))
    u = displacement(solid)
    basis = solid.basis
    bulk = solid.hyperelastic()
    t0 = time.perf_counter()
    f_k, K_k = bulk.force_and_tangent(u)
    first = time.perf_counter() - t0
    t_skfem, t_kernel = [], []
    for _ in range(max(repeat, 1)):
        t0 = time.perf_counter()
        A, P = stress_fields(grad(basis.interpolate(u)), dim)
        K_s = skfem.asm(tangent, basis, A=A).tocsr()
        f_s = skfem.asm(force, basis, P=P)
        t_skfem.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        f_k, K_k = bulk.force_and_tangent(u)
        t_kernel.append(time.perf_counter() - t0)
    ts, tk = statistics.median(t_skfem), statistics.median(t_kernel)
    return dict(
        mesh=f"{type(mesh).__name__} {mesh.t.shape[1]} elements", n_dofs=solid.n_dofs,
        rel_diff_K=float(abs(K_s - K_k).max() / abs(K_s).max()),
        rel_diff_f=float(np.abs(f_s - f_k).max() / np.abs(f_s).max()),
        time_skfem_s=ts, time_kernel_s=tk, speedup=ts / tk, time_first_kernel_s=first,
    )  # fmt: skip


def main(argv=None) -> list[dict]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", help="write the records to this file")
    ap.add_argument("--sizes", type=int, nargs="+", default=[3, 4, 5],
                    help="k: unit square refined k + 2 times, unit cube k times")  # fmt: skip
    args = ap.parse_args(argv)
    records = []
    print(f"{'mesh':>28} {'dofs':>8} {'skfem':>8} {'kernel':>8} {'speedup':>7} {'dK':>8} "
          f"{'df':>8}")  # fmt: skip
    for k in args.sizes:
        for mesh in (skfem.MeshTri().refined(k + 2), skfem.MeshTet().refined(k)):
            rec = measure(mesh, args.repeat)
            records.append(rec)
            print(f"{rec['mesh']:>28} {rec['n_dofs']:>8d} {rec['time_skfem_s']:>8.3f} "
                  f"{rec['time_kernel_s']:>8.3f} {rec['speedup']:>7.1f} "
                  f"{rec['rel_diff_K']:>8.1e} {rec['rel_diff_f']:>8.1e}")  # fmt: skip
    if args.json:
        Path(args.json).write_text(json.dumps(records, indent=1))
        print(f"wrote {args.json}")
    return records


# %%
if __name__ == "__main__":
    from cli import script_arguments

    main(script_arguments())
