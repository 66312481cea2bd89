"""Sympy derivations that emit the numba contact kernels (see README in this folder)."""
