"""Nonlinear and linear solvers: semi-smooth Newton, condensation, linear back ends."""

from mortar_contact.solvers.settings import NewtonSettings

__all__ = ["NewtonSettings"]
