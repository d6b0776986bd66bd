"""Tables written as CSV, Markdown and LaTeX (booktabs), under a document's name or their own.

File names: ``<doc>_table<NN>_<slug>.csv|md|tex`` with doc in {thesis, groundrisk, ship} (the three
documents number their tables independently; each document's tables are built in
:mod:`reports.thesis_tables`, :mod:`reports.groundrisk_tables`, :mod:`reports.ship_tables`), or
``<stem>.*`` for a table that is not a document's.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from reports import io

DOCS = ("thesis", "groundrisk", "ship")


def table_stem(doc: str, number: int, slug: str) -> str:
    if doc not in DOCS:
        raise ValueError(f"doc must be one of {DOCS}")
    return f"{doc}_table{number:02d}_{slug}"


def write_table(frame: pd.DataFrame, folder: Path, doc: str, number: int, slug: str, title: str = "") -> list[Path]:
    return write_named(frame, folder, table_stem(doc, number, slug), title)


_LATEX_SPECIAL = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
}


def latex_escape(text: str) -> str:
    return "".join(_LATEX_SPECIAL.get(ch, ch) for ch in str(text))


def to_latex(frame: pd.DataFrame, title: str = "") -> str:
    """A booktabs table (pandas' ``Styler.to_latex``): numbers to 6 significant digits, text escaped,
    a missing value as the documents' dash; numeric columns right-aligned."""

    def cell(v):
        if isinstance(v, (bool, np.bool_)):
            return "yes" if v else "no"
        if isinstance(v, float):
            return "–" if v != v else f"{v:.6g}"
        return latex_escape(v)

    align = "".join(
        "r" if pd.api.types.is_numeric_dtype(frame[c]) and not pd.api.types.is_bool_dtype(frame[c]) else "l"
        for c in frame.columns
    )
    styler = frame.style.hide(axis="index").format(cell).format_index(escape="latex", axis=1)
    return styler.to_latex(hrules=True, column_format=align, caption=latex_escape(title) if title else None)


def write_named(frame: pd.DataFrame, folder: Path, stem: str, title: str = "") -> list[Path]:
    """A table under its own name (a user scenario's, or one that is not a document's): CSV, Markdown
    and LaTeX (booktabs)."""
    md = (f"**{title}**\n\n" if title else "") + frame.to_markdown(index=False) + "\n"
    folder = Path(folder)
    return [
        io.write_csv(folder / f"{stem}.csv", frame),
        io.write_text(folder / f"{stem}.md", md),
        io.write_text(folder / f"{stem}.tex", to_latex(frame, title)),
    ]
