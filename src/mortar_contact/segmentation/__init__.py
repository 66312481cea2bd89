"""Mortar segmentation: overlap of slave and master facets and integration points on it."""

from mortar_contact.segmentation.line2 import Segmentation2D, segment_line2

__all__ = ["Segmentation2D", "segment_line2"]
