"""Mortar segmentation: overlap of slave and master facets and integration points on it.

``segment_facets3`` (3D) is imported from :mod:`mortar_contact.segmentation.facet3` by the
code that uses it, so a 2D problem does not compile the 3D kernels.
"""

from mortar_contact.segmentation.line2 import Segmentation2D, segment_line2

__all__ = ["Segmentation2D", "segment_line2"]
