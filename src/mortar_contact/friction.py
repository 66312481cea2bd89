"""Friction laws of a contact pair: the slip bound of each slave node.

At an active slave node j with the augmented normal pressure
:math:`\\hat\\lambda_{n,j} = \\lambda_{n,j} - \\varepsilon_j \\tilde g_j / D_{jj}` and the
trial tangential traction :math:`\\sigma_j = \\lambda_{t,j} + \\varepsilon_j s_j / D_{jj}`
(:math:`s_j` the weighted slip increment of the step), the node sticks when
:math:`|\\sigma_j| \\le b_j` and slips otherwise, with :math:`\\lambda_{t,j} = b_j\\,
\\sigma_j / |\\sigma_j|` (the complementarity function of Hüeber, Stadler and Wohlmuth,
2008, in its primal-dual active-set form). A law gives the slip bound as
:math:`b_j = a \\max(0, \\hat\\lambda_{n,j}) + c` through its ``coefficients`` (a, c):

* :class:`Coulomb`: :math:`(a, c) = (\\mu, 0)`;
* :class:`Tresca`: :math:`(a, c) = (0, g)`, g a given slip traction.

A pair without a law (``friction=None``) is frictionless and takes none of this.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mortar_contact.errors import ContactInputError


def _finite_nonnegative(owner: str, field: str, value) -> float:
    if (
        not isinstance(value, int | float | np.number)
        or isinstance(value, bool)
        or not np.isfinite(value)
        or value < 0
    ):
        raise ContactInputError(
            f"{owner} field {field!r} = {value!r}: must be a finite number >= 0"
        )
    return float(value)


@dataclass(frozen=True)
class Coulomb:
    """Coulomb friction: slip when the tangential traction reaches ``mu`` times the
    normal pressure."""

    mu: float

    def __post_init__(self) -> None:
        _finite_nonnegative("Coulomb", "mu", self.mu)

    def coefficients(self) -> tuple[float, float]:
        """The slip bound :math:`b = a \\max(0, \\hat\\lambda_n) + c` as ``(a, c)``:
        :math:`(\\mu, 0)`."""
        return float(self.mu), 0.0


@dataclass(frozen=True)
class Tresca:
    """Tresca friction: slip when the tangential traction reaches ``bound`` (a traction,
    force per area; per length in 2D), whatever the normal pressure."""

    slip_traction: float

    def __post_init__(self) -> None:
        _finite_nonnegative("Tresca", "slip_traction", self.slip_traction)

    def coefficients(self) -> tuple[float, float]:
        """The slip bound :math:`b = g` as ``(a, c) = (0, g)``."""
        return 0.0, float(self.slip_traction)


#: the friction laws a ContactPair takes
LAWS = (Coulomb, Tresca)
