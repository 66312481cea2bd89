"""The command line of the example scripts, also when they run as notebooks.

Every example is a script whose ``main(argv)`` takes its command-line arguments; opened
as a notebook (``jupytext --to notebook examples/NAME.py``) the last cell calls it with
:func:`script_arguments`, which are none inside a Jupyter kernel (the kernel's own ``-f``
argument is not the example's), so that the notebook runs the example's defaults.
"""

from __future__ import annotations

import sys


def script_arguments() -> list[str]:
    """``sys.argv[1:]``, or no arguments inside a Jupyter kernel."""
    if "ipykernel" in sys.modules:
        return []
    return sys.argv[1:]
