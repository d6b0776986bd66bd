"""The API reference pages (docs/reference/*.md): one mkdocstrings block per module, grouped by family.

    python scripts/api_reference.py [--check]

Every module of ``models/air``, ``models/ground``, ``models/sea``, ``config`` and ``formats`` gets its
block, under the heading of its folder (``models.air.bands``, ``config.safety``), in the order of the
tree; a folder's ``__init__`` docstring introduces its section.  ``--check`` writes nothing and exits 1
when a committed page differs from what the tree gives (tests/pipeline/test_import_graph.py runs it),
so a module that is added or moved is in the reference the day it lands.
"""

from __future__ import annotations

import argparse
import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "reference"

PAGES = {
    "models-air.md": ("Aircraft models", "models/air"),
    "models-ground.md": ("Ground-risk models", "models/ground"),
    "models-sea.md": ("Ship models", "models/sea"),
    "config.md": ("Config schemas and checks", "config"),
    "formats.md": ("Readers of external formats", "formats"),
}

BLOCK = """::: {name}
    options:
      show_root_heading: false
      heading_level: {level}
"""


def _dotted(path: Path) -> str:
    return ".".join(path.relative_to(ROOT).with_suffix("").parts)


def _summary(init: Path) -> str:
    doc = ast.get_docstring(ast.parse(init.read_text())) or ""
    return " ".join(doc.split())


def page(title: str, folder: str) -> str:
    """The page of one folder: its own modules first, then each sub-folder's, headed by its docstring."""
    base = ROOT / folder
    lines = [f"# {title}", "", f"Generated from the docstrings of `{folder}/` (mkdocstrings) by", ""]
    lines[-1:] = ["`python scripts/api_reference.py`.", ""]
    own = sorted(p for p in base.glob("*.py") if p.name != "__init__.py")
    for p in own:
        lines += [f"## `{_dotted(p)}`", "", BLOCK.format(name=_dotted(p), level=3)]
    for sub in sorted(d for d in base.iterdir() if (d / "__init__.py").is_file()):
        lines += [
            f"## `{_dotted(sub / '__init__.py').removesuffix('.__init__')}`",
            "",
            _summary(sub / "__init__.py"),
            "",
        ]
        for p in sorted(q for q in sub.glob("*.py") if q.name != "__init__.py"):
            lines += [f"### `{_dotted(p)}`", "", BLOCK.format(name=_dotted(p), level=4)]
    return "\n".join(lines).rstrip() + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python scripts/api_reference.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("--check", action="store_true", help="compare with the committed pages; write nothing")
    args = ap.parse_args(argv)
    stale = []
    for name, (title, folder) in PAGES.items():
        text = page(title, folder)
        path = OUT / name
        if args.check:
            if not path.is_file() or path.read_text() != text:
                stale.append(name)
        else:
            path.write_text(text)
    if stale:
        print(f"stale: {', '.join(stale)}; run: python scripts/api_reference.py", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
