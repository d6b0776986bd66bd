"""What one entry of the paper index is: a table or figure of one of the three documents, the
``experiment=paper`` job whose run writes our file(s), and the judge that compares them with the
document (:mod:`reports.paper_catalogue` lists them; :mod:`reports.paper_judges` judges)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable


@dataclass(frozen=True)
class Entry:
    doc: str  # thesis | groundrisk | ship
    what: str  # table | figure
    number: int
    title: str
    job: str | None = None  # the experiment=paper job whose run writes the files; None: no data
    files: tuple = ()  # file names in that run's tables/ (stems: .csv/.md/.tex) or figures/ (.png)
    judge: Callable | None = None  # (paths: list[Path]) -> (status, ours vs published)
    note: str = ""  # the fixed text of an entry without a judge
    extra: dict = field(default_factory=dict)


DOC_TITLES = {
    "thesis": "UAV DAA fast-time simulation (thesis)",
    "groundrisk": "UAV ground risk model (2020 paper)",
    "ship": "Ship COLREGs NMPC with PDAF (paper)",
}

CONCEPT = "concept drawing or flow chart: no data to regenerate it from"


def locate(entry: Entry, job_dirs: dict) -> list[Path]:
    """Our files of an entry in its job's run dir (tables: the CSV of a stem), in the entry's order."""
    run = job_dirs.get(entry.job)
    if run is None:
        return []
    found = []
    for name in entry.files:
        sub = "figures" if name.endswith(".png") else "tables"
        p = run / sub / (name if "." in name else f"{name}.csv")
        if p.is_file():
            found.append(p)
    return found
