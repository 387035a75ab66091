"""Build hullblend's API reference (HTML) from its numpydoc docstrings with pdoc.

Usage (from the repository root, after ``pip install -e ".[docs]"``)::

    python docs/build_api.py                 # writes docs/_build/api/index.html
    python docs/build_api.py OUT_DIR         # anywhere else

One HTML page per module (``hullblend/seakeeping.html``, ``hullblend/hydrodynamics.html``, ...), with a
search box, read straight from the installed package's docstrings; the numpydoc sections (Parameters,
Returns, Raises) are rendered as such (``docformat="numpy"``). Private modules and names (``_x``) are left
out, as pdoc does by default.

Why pdoc and not Sphinx: the reference is the docstrings and nothing else, and pdoc turns them into pages
with no configuration (no ``conf.py``, no ``.rst`` stubs per module to keep in step with the code, no
extensions for numpydoc or autodoc), one small pure-Python dependency and a build of a few seconds. The
narrative documents (``docs/*.md``) stay Markdown, readable on the repository host as they are; Sphinx would
pay off only if they were to be woven into one cross-referenced manual.
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path

log = logging.getLogger("hullblend.docs")

#: Where the pages go by default (ignored by git).
DEFAULT_OUTPUT = Path(__file__).resolve().parent / "_build" / "api"


def modules() -> list[str]:
    """``hullblend`` and every public submodule (walked explicitly: a package's ``__all__`` hides its
    submodules from pdoc's own walk)."""
    import pkgutil

    import hullblend

    names = ["hullblend"]
    for info in pkgutil.walk_packages(hullblend.__path__, "hullblend."):
        if not any(part.startswith("_") for part in info.name.split(".")):
            names.append(info.name)
    return names


def build(output_directory: str | Path = DEFAULT_OUTPUT) -> Path:
    """Render the ``hullblend`` package and its public submodules into ``output_directory``.

    Parameters
    ----------
    output_directory : str or Path
        Folder for the HTML pages (created if missing).

    Returns
    -------
    Path
        The folder, holding ``index.html`` and ``hullblend/*.html``.
    """
    try:
        import pdoc
        import pdoc.render
    except ImportError:
        raise SystemExit("the API reference needs pdoc: pip install -e '.[docs]'") from None
    out = Path(output_directory)
    out.mkdir(parents=True, exist_ok=True)
    pdoc.render.configure(docformat="numpy", show_source=True, search=True,
                          footer_text="hullblend API reference")
    pdoc.pdoc(*modules(), output_directory=out)
    log.info("API reference written to %s", out)
    return out


def main(argv: list[str] | None = None) -> int:
    """``python docs/build_api.py [OUT_DIR]``."""
    args = sys.argv[1:] if argv is None else argv
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    out = build(args[0] if args else DEFAULT_OUTPUT)
    print(f"wrote {out / 'index.html'}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
