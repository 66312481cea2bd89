"""Interface conditions: mortar operators, weighted gaps and their linearisation."""

from mortar_contact.conditions.mortar_line2 import MortarLine2, assemble_mortar_line2

__all__ = ["MortarLine2", "assemble_mortar_line2"]
