"""Contact formulations (frictionless): augmented Lagrangian (ALM), penalty, and
multipoint constraints (MPC, :class:`MPC`).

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

**Nodes covered on a sliver (ALM).** A slave node whose support the master covers only on
a small part, :math:`\\rho_j = D^0_j / \\int N_j <` ``COVERAGE_EXACT`` (at the master's
edge; both in reference sizes), has a dual basis function built on that part alone. Its
constraint :math:`\\tilde g_j = 0` then holds the gap extrapolated from the sliver to the
node, with a finite force while :math:`D_{jj} \\to 0`, and the force jumps to zero when the
sliver vanishes. Such a node takes the perturbed constraint
:math:`\\tilde g_j/D_{jj} + \\kappa_j\\lambda_j \\ge 0` with the compliance
:math:`\\kappa_j = (\\rho_0/\\rho_j - 1)/(100\\,\\varepsilon_j)`: exact at :math:`\\rho_0`,
below it a penalty :math:`100\\,\\varepsilon_j \\rho_j / (\\rho_0 - \\rho_j)` whose force
:math:`D_{jj}\\lambda_j` vanishes with the sliver (:func:`coverage_penalty`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from mortar_contact.errors import ContactInputError

#: Covered share of a slave node's support from which ALM holds its constraint exactly.
COVERAGE_EXACT = 0.1
#: Scale of the coverage penalty, in units of the ALM parameter (the default penalty of
#: ``Penalty`` against the ALM default: 100 E/h at half the exact share).
COVERAGE_PENALTY_FACTOR = 100.0


def coverage_penalty(
    D_ref: np.ndarray, w: np.ndarray, eps: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Penalty :math:`100\\,\\varepsilon_j\\rho_j/(\\rho_0 - \\rho_j)` of the ALM nodes covered on
    less than ``COVERAGE_EXACT`` of their support, :math:`\\rho_j = D^0_j / w_j` (``D_ref``
    the covered part in reference sizes, ``w`` the reference tributary), and its derivative
    with respect to the covered share, :math:`100\\,\\varepsilon_j\\rho_0/(\\rho_0 -
    \\rho_j)^2`: ``(eps, slope)`` with eps inf and slope 0 where the constraint is exact
    (:math:`\\rho_j \\ge \\rho_0`), eps 0 where nothing is covered."""
    rho = D_ref / np.where(w > 0, w, 1.0)
    out = np.full(rho.shape, np.inf)
    slope = np.zeros(rho.shape)
    soft = rho < COVERAGE_EXACT
    gap = COVERAGE_EXACT - rho[soft]
    base = COVERAGE_PENALTY_FACTOR * eps[soft]
    out[soft] = base * rho[soft] / gap
    slope[soft] = base * COVERAGE_EXACT / gap**2
    return out, slope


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
    ``adaptive``: after every converged step each slave node takes the secant contact
    stiffness of that step as its parameter, :math:`\\varepsilon_j = \\Delta\\lambda_j /
    (g^0_j - g_j)` where it closed (its pressure grew while its gap closed by more than
    1e-8 h_j), the pair's median of it (in units of E_min / h_j) elsewhere, within
    [1e-6, 1e4] E_min / h_j (:meth:`~mortar_contact.solvers.enforcement.AugmentedNormal.adapted`):
    a parameter far from the stiffness of the contact (a value in other units, a factor of
    1e3 or more) is corrected from the second step on.
    """

    penalty: float | None = None
    penalty_factor: float = 1.0
    scale_factor: float = 1.0
    basis: str = "dual"
    adaptive: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.adaptive, bool):
            raise ContactInputError(
                f"ALM field 'adaptive' = {self.adaptive!r}: allowed True, False"
            )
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


@dataclass(frozen=True)
class MPC:
    """Multipoint-constraint contact: no multiplier unknowns. At every active slave node
    the mortar relation :math:`\\tilde g_j = 0` eliminates the node's largest free normal
    component (:mod:`mortar_contact.solvers.elimination`), the relation rebuilt in every
    iteration; the pressure is the mapped reaction of the eliminated component. A node
    is released when that pressure is a tension and taken in when its gap is negative
    (the test :math:`\\lambda_j - \\varepsilon_j g_j > 0` of ALM, which reduces to these
    two on the exact constraint; ε = E_min/h_j only makes the units agree).

    The reduced system is symmetric with the geometrically linear kinematics
    (``geometry="reference"``), and has the size of the displacement unknowns minus one
    per active node. Frictionless only; ``basis`` must be ``"dual"``.
    """

    basis: str = "dual"
    #: the parameter of the active-set test (units only, see above)
    penalty = None
    penalty_factor = 1.0
    scale_factor = 1.0

    def __post_init__(self) -> None:
        if self.basis != "dual":
            raise ContactInputError(
                f"MPC field 'basis' = {self.basis!r}: allowed 'dual' (the elimination needs "
                "the diagonal D of the dual basis)"
            )


def formulation_from_method(method: str) -> ALM | Penalty | MPC:
    """``"alm"``, ``"penalty"`` or ``"mpc"`` with default parameters."""
    if method == "alm":
        return ALM()
    if method == "penalty":
        return Penalty()
    if method == "mpc":
        return MPC()
    raise ContactInputError(f"method {method!r}: allowed 'alm', 'penalty' or 'mpc'")
