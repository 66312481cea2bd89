"""Friction laws of a contact pair: the slip bound of each slave node.

At an active slave node j with the augmented normal pressure
:math:`\\hat\\lambda_{n,j} = \\lambda_{n,j} - \\varepsilon_j \\tilde g_j / D_{jj}` and the
trial tangential traction :math:`\\sigma_j = \\lambda_{t,j} + \\varepsilon_j s_j / D_{jj}`
(:math:`s_j` the weighted slip increment of the step), the node sticks when
:math:`|\\sigma_j| \\le b_j` and slips otherwise, with :math:`\\lambda_{t,j} = b_j\\,
\\sigma_j / |\\sigma_j|` (the complementarity function of Hüeber, Stadler and Wohlmuth,
2008, in its primal-dual active-set form). The law gives the bound :math:`b_j`:

* :class:`Coulomb`: :math:`b_j = \\mu \\max(0, \\hat\\lambda_{n,j})`, and in the slip
  equations :math:`\\lambda_{t,j} = \\mu \\lambda_{n,j} \\xi_j`;
* :class:`Tresca`: :math:`b_j = g` (a given slip traction), :math:`\\lambda_{t,j} = g \\xi_j`.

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

    def bound(self, lam_n_hat: np.ndarray) -> np.ndarray:
        """Slip bound :math:`b_j = \\mu \\max(0, \\hat\\lambda_{n,j})`."""
        return self.mu * np.maximum(lam_n_hat, 0.0)

    def slip_coefficients(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """The slip equation :math:`\\lambda_{t,j} = a_j \\lambda_{n,j} \\xi_j + c_j \\xi_j`
        as ``(a, c)``: here :math:`a = \\mu`, :math:`c = 0`."""
        return np.full(n, self.mu), np.zeros(n)


@dataclass(frozen=True)
class Tresca:
    """Tresca friction: slip when the tangential traction reaches ``bound`` (a traction,
    force per area; per length in 2D), whatever the normal pressure."""

    slip_traction: float

    def __post_init__(self) -> None:
        _finite_nonnegative("Tresca", "slip_traction", self.slip_traction)

    def bound(self, lam_n_hat: np.ndarray) -> np.ndarray:
        """Slip bound :math:`b_j = g`."""
        return np.full(np.shape(lam_n_hat), self.slip_traction)

    def slip_coefficients(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """:math:`\\lambda_{t,j} = g\\,\\xi_j`: ``(a, c) = (0, g)``."""
        return np.zeros(n), np.full(n, self.slip_traction)


#: the friction laws a ContactPair takes
LAWS = (Coulomb, Tresca)
