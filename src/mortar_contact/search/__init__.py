"""Contact search: candidate (slave facet, master facet) pairs."""

from mortar_contact.search.pairs import find_pairs, penetrating_unpaired

__all__ = ["find_pairs", "penetrating_unpaired"]
