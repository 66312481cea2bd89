"""Isotropic linear elastic material."""

from __future__ import annotations

import math
from dataclasses import dataclass

from mortar_contact.errors import ContactInputError


@dataclass(frozen=True)
class ElasticMaterial:
    """Isotropic linear elasticity, Young's modulus ``E`` and Poisson ratio ``nu``.

    ``plane`` is ``"strain"`` (default) or ``"stress"`` for 2D problems.
    """

    E: float
    nu: float
    plane: str = "strain"

    def __post_init__(self) -> None:
        if not (isinstance(self.E, int | float) and math.isfinite(self.E) and self.E > 0):
            raise ContactInputError(f"material field 'E' = {self.E!r}: must be a finite number > 0")
        if not (isinstance(self.nu, int | float) and -1.0 < self.nu < 0.5):
            raise ContactInputError(
                f"material field 'nu' = {self.nu!r}: must lie in the open interval (-1, 0.5)"
            )
        if self.plane not in ("strain", "stress"):
            raise ContactInputError(
                f"material field 'plane' = {self.plane!r}: allowed 'strain' or 'stress'"
            )

    def lame(self) -> tuple[float, float]:
        """Lamé parameters (lambda, mu); plane stress uses the reduced lambda."""
        lam = self.E * self.nu / ((1 + self.nu) * (1 - 2 * self.nu))
        mu = self.E / (2 * (1 + self.nu))
        if self.plane == "stress":
            lam = 2 * lam * mu / (lam + 2 * mu)
        return lam, mu
