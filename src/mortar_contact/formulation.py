"""Contact formulations (frictionless): augmented Lagrangian (ALM) and penalty.

Both use the dual-mortar weighted gap :math:`\\tilde g_j` and the nodal mortar weight
:math:`D_{jj}`; the nodal gap is :math:`\\tilde g_j / D_{jj}` (a length), so the parameters
below have the dimension of a stiffness per area (pressure per length), like E/h.

* ALM: unknown multipliers :math:`\\lambda_j` (pressure, positive in compression); the active
  set is where the augmented pressure :math:`\\hat\\lambda_j = s\\,\\lambda_j -
  \\varepsilon_j\\,\\tilde g_j/D_{jj}` is positive (min-type NCP function). The converged
  solution does not depend on :math:`\\varepsilon_j` or :math:`s`.
* Penalty: :math:`\\lambda_j = \\varepsilon_j \\max(0, -\\tilde g_j/D_{jj})`; the error is
  O(1/ε).

Default :math:`\\varepsilon_j = \\kappa\\,E_{min}/h_j` with the smaller Young's modulus of the
two bodies and the slave tributary length :math:`h_j` (κ = 1 for ALM, 100 for penalty).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from mortar_contact.errors import ContactInputError


def _positive(owner: str, name: str, value: float | None) -> None:
    if value is None:
        return
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
        raise ContactInputError(f"{owner} field {name!r} = {value!r}: must be a finite number > 0")


@dataclass(frozen=True)
class ALM:
    """Augmented Lagrangian with mortar multipliers.

    ``penalty``: ε (stiffness per area); None derives ``penalty_factor * E_min / h_j``. The
    constraint is exact for any ε, which only steers the active-set test; values above
    ``1e4 E_min / h_j`` are capped there (a larger ε makes the test follow the round-off and
    linearisation error of the gap, and the semi-smooth Newton method cycles).
    ``scale_factor``: s in the augmented pressure.
    ``basis``: ``"dual"`` (biorthogonal, the multipliers are condensed out node by node) or
    ``"standard"`` (:math:`\\Phi_j = N_j`; the Newton system keeps the active multipliers as
    unknowns, see :mod:`mortar_contact.solvers.saddle`). The NCP function uses the row sum
    :math:`D_j = \\int N_j` of the slave block in both cases.
    """

    penalty: float | None = None
    penalty_factor: float = 1.0
    scale_factor: float = 1.0
    basis: str = "dual"

    def __post_init__(self) -> None:
        _positive("ALM", "penalty", self.penalty)
        _positive("ALM", "penalty_factor", self.penalty_factor)
        _positive("ALM", "scale_factor", self.scale_factor)
        if self.basis not in ("dual", "standard"):
            raise ContactInputError(
                f"ALM field 'basis' = {self.basis!r}: allowed 'dual', 'standard'"
            )


@dataclass(frozen=True)
class Penalty:
    """Penalty method: ``penalty`` ε or None for ``penalty_factor * E_min / h_j``."""

    penalty: float | None = None
    penalty_factor: float = 100.0
    #: weights of the weighted gap: ``"dual"`` or ``"standard"`` (as for ALM)
    basis: str = "dual"

    def __post_init__(self) -> None:
        _positive("Penalty", "penalty", self.penalty)
        _positive("Penalty", "penalty_factor", self.penalty_factor)
        if self.basis not in ("dual", "standard"):
            raise ContactInputError(
                f"Penalty field 'basis' = {self.basis!r}: allowed 'dual', 'standard'"
            )


def formulation_from_method(method: str) -> ALM | Penalty:
    """``"alm"`` or ``"penalty"`` with default parameters."""
    if method == "alm":
        return ALM()
    if method == "penalty":
        return Penalty()
    raise ContactInputError(f"method {method!r}: allowed 'alm' or 'penalty'")
