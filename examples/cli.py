"""The command line of the example scripts, also when they run as notebooks.

Every example is a script whose ``main(argv)`` takes its command-line arguments; opened
as a notebook (``jupytext --to notebook examples/NAME.py``) the last cell calls it with
:func:`script_arguments`, which are none inside a Jupyter kernel (the kernel's own ``-f``
argument is not the example's), so that the notebook runs the example's defaults.
"""

from __future__ import annotations

import sys


def in_kernel() -> bool:
    """Whether this code runs inside a Jupyter kernel (an IPython shell of a kernel app)."""
    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None else None
    return shell is not None and "IPKernelApp" in getattr(shell, "config", {})


def script_arguments() -> list[str]:
    """``sys.argv[1:]``, or no arguments inside a Jupyter kernel."""
    return [] if in_kernel() else sys.argv[1:]
