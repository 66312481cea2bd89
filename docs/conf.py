"""Sphinx configuration of the mortar_contact documentation (Sphinx + MyST).

Build: ``pip install ".[docs]" && sphinx-build -W -b html docs docs/_build/html``.
The narrated examples (jupytext percent scripts in ``examples/``) become pages under
``_generated/`` when the build starts: their Markdown cells as text, their code cells as
code blocks.
"""

from __future__ import annotations

import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(ROOT / "src"))

project = "mortar_contact"
author = "the mortar_contact developers"
copyright = "the mortar_contact developers"
release = version = "0.1.0"

extensions = [
    "myst_parser",
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
]
myst_enable_extensions = ["dollarmath", "amsmath"]
myst_heading_anchors = 3
source_suffix = {".md": "markdown"}
exclude_patterns = ["_build", "data", "Thumbs.db", ".DS_Store"]
html_theme = "alabaster"
html_static_path: list[str] = []
autodoc_member_order = "bysource"
autodoc_typehints = "description"
autodoc_default_options = {"members": True, "undoc-members": False}
napoleon_numpy_docstring = True
napoleon_google_docstring = False
napoleon_use_ivar = True
# the package's docstrings name arrays by shape, e.g. "(n, dim)": no cross-references
napoleon_preprocess_types = False

#: narrated examples that become pages: (script in examples/, page name)
NARRATED = [("getting_started.py", "getting_started")]


def narrated_page(script: Path) -> str:
    """The Markdown page of a jupytext percent script: Markdown cells as they are, code
    cells as ``python`` code blocks."""
    import jupytext

    nb = jupytext.read(script)
    parts = []
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            parts.append(cell.source)
        elif cell.cell_type == "code" and cell.source.strip():
            parts.append(f"```python\n{cell.source}\n```")
    name = script.relative_to(ROOT).as_posix()
    parts.append(f"*This page is `{name}`: run it with `python {name}`, or open it as a "
                 f"notebook with `jupytext --to notebook {name}`.*")  # fmt: skip
    return "\n\n".join(parts) + "\n"


def _write_narrated(app) -> None:
    out = DOCS / "_generated"
    out.mkdir(exist_ok=True)
    for script, page in NARRATED:
        text = narrated_page(ROOT / "examples" / script)
        target = out / f"{page}.md"
        if not target.exists() or target.read_text() != text:
            target.write_text(text)


def setup(app):
    app.connect("builder-inited", _write_narrated)
