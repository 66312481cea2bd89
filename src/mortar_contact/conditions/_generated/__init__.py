"""Kernels emitted by ``codegen/``: do not edit, regenerate."""
