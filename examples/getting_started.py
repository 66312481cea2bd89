# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Getting started: a cylinder pressed onto a block
#
# This script is the Hertz benchmark of `examples/hertz2d.py` written out step by step.
# It runs as a script (`python examples/getting_started.py`) and opens as a notebook
# (`jupytext --to notebook examples/getting_started.py`). A quarter of a cylinder of radius
# R = 10 is pressed by d = 0.3 onto a 40 × 40 block, in plane strain, both bodies of steel
# (E = 200000, ν = 0.3): the half model of a line contact whose pressure Hertz's formula
# gives. We solve it with dual-mortar contact and compare the pressure with that formula,
# and we time it.

# %%
import time

import numpy as np

import mortar_contact as mc

R, E, NU, APPROACH = 10.0, 200000.0, 0.3, 0.3
t_start = time.perf_counter()

# %% [markdown]
# ## Meshes
#
# `mc.meshing.hertz2d_meshes(h)` returns two scikit-fem triangle meshes, graded to the cell
# size `h` in the contact zone, with named boundaries: `cyl_contact`, `cyl_top` and
# `cyl_sym` on the cylinder, `block_contact`, `block_bottom` and `block_sym` on the
# block. Any scikit-fem mesh with named boundaries works the same way
# (`mesh.with_boundaries({...})`, or the physical groups of a gmsh file).

# %%
H = 0.125  # cell size at the contact; 0.25 for a first look, 0.0625 for 0.3 % errors
cylinder_mesh, block_mesh = mc.meshing.hertz2d_meshes(H)
print(cylinder_mesh)

# %% [markdown]
# ## Bodies
#
# A `Solid` is one scikit-fem mesh with its basis and material: P1 on triangles here
# (pass an element such as `skfem.ElementTriP2()` for quadratic bodies).

# %%
cylinder = mc.Solid(cylinder_mesh, E=E, nu=NU, name="cylinder")
block = mc.Solid(block_mesh, E=E, nu=NU, name="block")

# %% [markdown]
# ## The contact pair
#
# The slave surface carries the Lagrange multipliers (the contact pressure) on its
# nodes; the master surface is integrated against it through the mortar operators D and M.
# The curved, finer surface is the slave here. The default formulation is the augmented
# Lagrangian (ALM) with dual multipliers, which the solver condenses out.

# %%
pair = mc.ContactPair(slave=(cylinder, "cyl_contact"), master=(block, "block_contact"))

# %% [markdown]
# ## Dirichlet conditions
#
# The block's bottom is fixed, the symmetry lines hold x, and the cylinder's top moves
# down by d. A `DirichletBC` names a solid, a boundary, the components it holds (0 = x,
# 1 = y) and their value (0 by default).

# %%
dirichlet = [
    mc.DirichletBC(block, "block_bottom"),
    mc.DirichletBC(cylinder, "cyl_sym", (0,)),
    mc.DirichletBC(block, "block_sym", (0,)),
    mc.DirichletBC(cylinder, "cyl_top", (1,), -APPROACH),
]

# %% [markdown]
# ## Solve
#
# `ContactProblem` collects the bodies, pairs and conditions. `solve()` runs one load
# step to the load factor 1: search, segmentation, mortar integrals and the semi-smooth
# Newton method with its active set. With the default geometrically linear kinematics the
# step is one exact linear complementarity problem on the contact interface. The result
# holds the displacement and, per pair, a `ContactResult`.

# %%
problem = mc.ContactProblem([cylinder, block], [pair], dirichlet)
t0 = time.perf_counter()
result = problem.solve()
t_solve = time.perf_counter() - t0
contact = result.contact[0]
print(f"{problem.n_dofs} DOFs, {result.newton_iterations} Newton iteration(s), "
      f"{int(contact.active.sum())} active slave nodes, {t_solve:.2f} s")  # fmt: skip

# %% [markdown]
# ## Compare with Hertz
#
# The half model carries half the line load: P = 2 × the force on the slave. With the
# plane-strain contact modulus 1/E* = 2 (1 − ν²)/E, Hertz gives the half-width
# a = √(4PR / (πE*)), the peak p₀ = 2P / (πa) and p(x) = p₀ √(1 − x²/a²).
# `contact.pressure` is the nodal pressure (force per reference length) at the slave
# nodes `contact.X`.

# %%
P = 2.0 * contact.normal_force
e_star = 1.0 / (2.0 * (1.0 - NU**2) / E)
a = np.sqrt(4.0 * P * R / (np.pi * e_star))
p0 = 2.0 * P / (np.pi * a)


def hertz(x):
    return p0 * np.sqrt(np.clip(1.0 - x**2 / a**2, 0.0, None))


x = contact.X[:, 0]
e_p0 = abs(contact.pressure.max() - p0) / p0
inside = x <= 1.5 * a
w = contact.tributary[inside]
e_l2 = np.sqrt(np.sum(w * (contact.pressure[inside] - hertz(x[inside])) ** 2)
               / np.sum(w * hertz(x[inside]) ** 2))  # fmt: skip
wall = time.perf_counter() - t_start
print(f"a = {a:.4f}, p0 = {p0:.1f}: e_p0 = {100 * e_p0:.2f} %, e_L2 = {100 * e_l2:.2f} %")
print(f"solve {t_solve:.2f} s, whole script {wall:.2f} s")

# %% [markdown]
# The peak pressure is within a fraction of a percent of Hertz; `e_L2` is larger because
# the nodal pressure cannot follow the square-root edge of the Hertz profile at the one
# node just inside it (see the benchmark pages). Refine `H` to watch both fall.
#
# ## Look at it
#
# `mortar_contact.plot` draws the pressure and the gap along the slave against the
# analytic curve (`pip install "mortar_contact[plot]"`), and `mc.write_vtu(result, "out")`
# writes ParaView files of both bodies with the contact fields.

# %%
try:
    import matplotlib

    matplotlib.use("Agg")
    from mortar_contact import plot

    ax = plot.contact_profile(contact, hertz)
    ax.set_xlim(0.0, 2.0 * a)
    ax.figure.savefig("getting_started.png", dpi=100)
    print("wrote getting_started.png")
except ImportError:
    print("matplotlib is not installed: no plot")
