"""Settings of the semi-smooth Newton driver."""

from __future__ import annotations

from dataclasses import dataclass

from mortar_contact.errors import ContactInputError


@dataclass(frozen=True)
class NewtonSettings:
    """Semi-smooth Newton with active-set update.

    Parameters
    ----------
    mode
        ``"full"`` (active set updated in every iteration) or ``"nested"`` (frozen
        active set inside a Newton loop, at most ``max_passes`` outer passes).
    tol_residual
        force residual relative to the step's reference force.
    tol_gap
        nodal gap residual of the active set relative to the slave element size.
    tol_displacement
        last correction relative to the displacement.
    geometry
        ``"reference"`` (default): D, M and the gap of the undeformed
        configuration, the gap linear in u (:math:`\\tilde g(u) = \\tilde g(X) + B\\,u`):
        the geometrically linear contact of small-strain theory, consistent with the
        linear bulk (patch tests exact for any moduli and lateral strain, a converged
        step independent of how the load was split). ``"current"``: D, M and the gap in
        the deformed configuration with their full consistent linearisation (the exact
        non-penetration of the displaced surfaces and their relative sliding; with
        ``normal_variation=True`` the finite-deformation kinematics). See
        ``docs/usage.md``, "Kinematics".
    normal_variation
        nodal normals of the current configuration, with their consistent
        linearisation (finite-deformation kinematics, only with ``geometry="current"``:
        the multiplier is then the Cauchy pressure on the turned interface). Otherwise
        (default) the normals are those of the reference configuration, fixed within and
        between steps. Either way a slave node's normal weights its facets by their
        covered area (:mod:`mortar_contact.conditions.normals`).
    normals
        where the reference normals come from. ``"master"``: the master's normals
        projected onto each slave node through the mortar operator,
        :math:`n_j \\propto -\\sum_l M_{jl}\\,\\hat n_l` (the slave normal where no master
        covers the node); with ``geometry="reference"`` the contact force acts along the
        obstacle's normal, as in the linear (Signorini) theory. ``"slave"``: the slave
        surface's own nodal normals. None (default): ``"master"`` with
        ``geometry="reference"``, ``"slave"`` with ``geometry="current"``
        (:attr:`normal_source` is the resolved value).
    active_check_factor
        in the first iteration of a step, slave nodes with a nodal gap
        below this fraction of their element size, or below half the step's largest
        prescribed displacement increment, are predicted active.
    search_radius
        one reach for all slave segments, along the normal and along the
        surface; None gives each slave segment its length plus 1.5 times the largest
        prescribed displacement increment of the step along the normal, and a quarter of
        its length plus that increment along the surface.
    linear_solver
        ``"interface"`` (bulk factorised once with the contact-surface DOFs
        last; Newton iterates on the dense interface system), ``"direct"`` (condensed sparse
        system factorised in every iteration), ``"amg"`` (GMRES with a smoothed aggregation
        preconditioner, dual multipliers only) or ``"auto"`` (amg for 3D problems with more
        than 3000 free DOFs and dual multipliers, 20000 with a penalty of 1e5 E/h or
        more; else interface when there are contact pairs and at most
        min(4000, 4 sqrt(n_free)) free surface DOFs; direct otherwise).
    max_splits
        a load step that does not converge is split in two halves, each solved
        from the last converged state (and split again when it fails), down to this many
        levels (a step becomes at most 2**max_splits sub-steps); 0 (default): no splitting.
        The result of a split step is that of its end; ``StepResult.substeps`` counts its
        sub-steps and ``newton_iterations`` their iterations. When a sub-step fails at the
        deepest level the problem keeps the state from before the step.
    """

    max_iterations: int = 30
    mode: str = "full"
    max_passes: int = 10
    tol_residual: float = 1e-10
    tol_gap: float = 1e-10
    tol_displacement: float = 1e-6
    normal_variation: bool = False
    search_radius: float | None = None
    linear_solver: str = "auto"
    geometry: str = "reference"
    active_check_factor: float = 1e-3
    normals: str | None = None
    max_splits: int = 0

    @property
    def normal_source(self) -> str:
        """``normals`` resolved: ``"master"`` or ``"slave"``."""
        if self.normals is not None:
            return self.normals
        return "master" if self.geometry == "reference" else "slave"

    def __post_init__(self) -> None:
        if self.mode not in ("full", "nested"):
            raise ContactInputError(
                f"NewtonSettings field 'mode' = {self.mode!r}: allowed 'full', 'nested'"
            )
        if self.geometry not in ("reference", "current"):
            raise ContactInputError(
                f"NewtonSettings field 'geometry' = {self.geometry!r}: "
                "allowed 'reference', 'current'"
            )
        if self.normals not in (None, "slave", "master"):
            raise ContactInputError(
                f"NewtonSettings field 'normals' = {self.normals!r}: "
                "allowed None, 'slave', 'master'"
            )
        if self.normal_variation and self.geometry == "reference":
            raise ContactInputError(
                "NewtonSettings field 'normal_variation' = True needs geometry='current' "
                "(the reference geometry keeps the normals of the undeformed configuration)"
            )
        if self.normals == "master" and self.normal_variation:
            raise ContactInputError(
                "NewtonSettings field 'normals' = 'master' takes the reference normals; it "
                "does not combine with normal_variation=True"
            )
        if self.linear_solver not in ("auto", "direct", "interface", "amg"):
            raise ContactInputError(
                f"NewtonSettings field 'linear_solver' = {self.linear_solver!r}: "
                "allowed 'auto', 'direct', 'interface', 'amg'"
            )
        if not isinstance(self.normal_variation, bool):
            raise ContactInputError(
                f"NewtonSettings field 'normal_variation' = {self.normal_variation!r}: "
                "allowed True, False"
            )
        if not (isinstance(self.max_splits, int) and not isinstance(self.max_splits, bool)
                and 0 <= self.max_splits <= 20):  # fmt: skip
            raise ContactInputError(
                f"NewtonSettings field 'max_splits' = {self.max_splits!r}: must be an integer "
                "from 0 to 20"
            )
        for name in ("max_iterations", "max_passes"):
            v = getattr(self, name)
            if not (isinstance(v, int) and v >= 1):
                raise ContactInputError(
                    f"NewtonSettings field {name!r} = {v!r}: must be an integer >= 1"
                )
        for name in ("tol_residual", "tol_gap", "tol_displacement"):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and v > 0):
                raise ContactInputError(f"NewtonSettings field {name!r} = {v!r}: must be > 0")
        if self.search_radius is not None and not self.search_radius > 0:
            raise ContactInputError(
                f"NewtonSettings field 'search_radius' = {self.search_radius!r}: "
                "must be > 0 or None"
            )
