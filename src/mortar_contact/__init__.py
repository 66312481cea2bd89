"""mortar_contact: dual-mortar finite-element contact mechanics on scikit-fem.

The public names are loaded lazily, so ``import mortar_contact`` stays light: the numba
kernels, meshio and pyamg are imported only by the code paths that use them.
"""

from __future__ import annotations

import importlib
from typing import Any

__version__ = "0.1.0"

_EXPORTS = {
    "Solid": "mortar_contact.solid",
    "ElasticMaterial": "mortar_contact.material",
    "NeoHookean": "mortar_contact.material",
    "StVenantKirchhoff": "mortar_contact.material",
    "Surface": "mortar_contact.surface",
    "ContactProblem": "mortar_contact.problem",
    "ContactPair": "mortar_contact.problem",
    "TiedPair": "mortar_contact.problem",
    "DirichletBC": "mortar_contact.problem",
    "TractionLoad": "mortar_contact.loads",
    "BodyForce": "mortar_contact.loads",
    "PointLoad": "mortar_contact.loads",
    "PressureLoad": "mortar_contact.loads",
    "Ramp": "mortar_contact.history",
    "Step": "mortar_contact.history",
    "Coulomb": "mortar_contact.friction",
    "Tresca": "mortar_contact.friction",
    "Table": "mortar_contact.history",
    "StepResult": "mortar_contact.results",
    "ContactResult": "mortar_contact.results",
    "write_vtu": "mortar_contact.io",
    "write_pvd": "mortar_contact.io",
    "ALM": "mortar_contact.formulation",
    "Penalty": "mortar_contact.formulation",
    "MPC": "mortar_contact.formulation",
    "NewtonSettings": "mortar_contact.solvers.settings",
    "ConvergenceError": "mortar_contact.errors",
    "ContactInputError": "mortar_contact.errors",
}
_SUBMODULES = {
    "meshing",
    "meshing3d",
    "segmentation",
    "conditions",
    "search",
    "solvers",
    "io",
    "tying",
    "plot",
}

__all__ = sorted(_EXPORTS) + sorted(_SUBMODULES)


def __getattr__(name: str) -> Any:
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name]), name)
    if name in _SUBMODULES:
        return importlib.import_module(f"mortar_contact.{name}")
    raise AttributeError(f"module 'mortar_contact' has no attribute {name!r}")


def __dir__() -> list[str]:
    return __all__
