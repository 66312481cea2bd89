"""Isotropic elastic materials: linear (small strain) and the hyperelastic laws of finite
strain (Neo-Hookean, St. Venant–Kirchhoff), all given by E and nu."""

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

    #: the law needs the finite-strain bulk (its stiffness is only the linearisation at 0)
    finite_strain = False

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


@dataclass(frozen=True)
class _Hyperelastic(ElasticMaterial):
    """A hyperelastic law with Young's modulus ``E`` and Poisson ratio ``nu`` of its
    linearisation (total Lagrangian, :mod:`mortar_contact.hyperelasticity`); 2D is plane
    strain (plane stress needs the thickness stretch as an unknown and is not offered)."""

    #: the kernel's law code
    law_code = -1
    finite_strain = True

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.plane != "strain":
            raise ContactInputError(
                f"{type(self).__name__} field 'plane' = {self.plane!r}: finite strain is "
                "plane strain in 2D; allowed 'strain'"
            )


@dataclass(frozen=True)
class NeoHookean(_Hyperelastic):
    """Compressible Neo-Hookean: :math:`W = \\tfrac{\\lambda}{2}(\\ln J)^2 - \\mu\\ln J
    + \\tfrac{\\mu}{2}(\\mathrm{tr}\\,C - 3)`, λ and μ the Lamé parameters of E and nu."""

    law_code = 0


@dataclass(frozen=True)
class StVenantKirchhoff(_Hyperelastic):
    """St. Venant–Kirchhoff: :math:`W = \\tfrac{\\lambda}{2}(\\mathrm{tr}\\,E)^2 + \\mu E:E`,
    :math:`E = (F^TF - I)/2`."""

    law_code = 1
