"""``experiment=paper``: every table and figure of the three documents from one multirun, and its index.

    python run.py -m experiment=paper                       # the sweep, then outputs/paper/
    python -m pipeline.studies.paper SWEEP_DIR [--out outputs/paper]  # the index step again over a finished sweep

Each job of the sweep is one ``conf/paper_job/<job>.yaml`` (a scenario with its solver).  At the end
the callback copies every job's ``tables/`` and ``figures/`` to ``OUT/<job>/`` and writes
``OUT/index.md`` and ``OUT/index.csv``: one row per table and figure of each document (the
catalogue in ``reports/paper_catalogue.py``, the thesis' part in ``reports/thesis_catalogue.py``) with our file, its status and ours beside the
published numbers.  The folder is built next to OUT and swapped in whole, so an interrupted
build leaves the previous index intact.
"""

from __future__ import annotations

import os
import shutil
import sys
from pathlib import Path

import pandas as pd
from hydra.experimental.callback import Callback

from pipeline.aggregate import error_of, job_overrides, run_dirs, sweep_main
from reports import io, paper_catalogue, paper_entries
from reports.tables import DOCS

STATUS_ORDER = ("reproduced", "differs", "drawn", "not reproducible", "missing")


def job_dirs(sweep: Path) -> tuple[dict, dict]:
    """``({job: run dir}, {job: error})`` of a paper sweep, by each run's ``paper_job`` override."""
    done, failed = {}, {}
    for run in run_dirs(Path(sweep)):
        job = job_overrides(run).get("paper_job")
        if job is None:
            continue
        if (run / "manifest.json").is_file():
            done[job] = run
        else:
            failed[job] = error_of(run)
    return done, failed


def judge(entry: paper_entries.Entry, found: list[Path], failed: dict) -> tuple[str, str]:
    if entry.job is None:
        return "not reproducible", entry.note
    if entry.job in failed:
        return "missing", f"job {entry.job} failed: {failed[entry.job]}"
    if not found:
        return ("not reproducible", entry.note) if entry.note else ("missing", "no file of ours")
    data = [n for n in entry.files if not n.endswith(".png")]
    if len([p for p in found if p.suffix != ".png"]) < len(data):
        return "missing", "a table the comparison reads is missing"
    return entry.judge(found) if entry.judge is not None else ("drawn", entry.note)


def index_rows(done: dict, failed: dict) -> list[dict]:
    rows = []
    for e in paper_catalogue.catalogue():
        found = paper_entries.locate(e, done)
        status, text = judge(e, found, failed)
        files = [f"{e.job}/{p.parent.name}/{p.name}" for p in found if not (e.what == "figure" and p.suffix != ".png")]
        if e.what == "table":
            files = [f"{f[:-4]}{ext}" for f in files[:1] for ext in (".csv", ".md", ".tex")]
        rows.append(
            {
                "document": e.doc,
                "kind": e.what,
                "number": e.number,
                "title": e.title,
                "status": status,
                "ours_vs_published": text,
                "files": " ".join(files),
            }
        )
    return rows


def markdown(rows: list[dict], sweep: Path) -> str:
    frame = pd.DataFrame(rows)
    lines = [
        "# The documents' tables and figures, regenerated",
        "",
        f"From the sweep `{sweep}` (`python run.py -m experiment=paper`); one row per table and figure of "
        "each document. Status: **reproduced** (our values equal the document's; a table of inputs is printed "
        "from the config), **differs** (computed, not equal: both sides given), **drawn** (a figure of ours "
        "from the run's data), **not reproducible** (a concept drawing or flow chart, or no counterpart: "
        "why), **missing** (a job failed).",
        "",
    ]
    counts = frame.groupby(["kind", "status"]).size()
    lines += ["| | " + " | ".join(STATUS_ORDER) + " |", "|---|" + "---|" * len(STATUS_ORDER)]
    for kind in ("table", "figure"):
        lines.append(f"| {kind}s | " + " | ".join(str(int(counts.get((kind, s), 0))) for s in STATUS_ORDER) + " |")
    for doc in DOCS:
        sub = frame[frame.document == doc]
        lines += [
            "",
            f"## {paper_entries.DOC_TITLES[doc]}",
            "",
            "| | no. | title | status | ours vs published | our files |",
            "|---|---|---|---|---|---|",
        ]
        for r in sub.itertuples():
            links = ", ".join(f"[{Path(f).name}]({f})" for f in r.files.split()) if r.files else "–"
            text = r.ours_vs_published.replace("|", "\\|") if r.ours_vs_published else "–"
            lines.append(f"| {r.kind} | {r.number} | {r.title} | {r.status} | {text} | {links} |")
    return "\n".join(lines) + "\n"


def _link_or_copy(src, dst):
    try:
        os.link(src, dst)
    except OSError:
        shutil.copy2(src, dst)


def build(sweep: Path, out: Path) -> Path:
    """Copy the jobs' tables and figures to ``out`` and write its index (swapped in whole)."""
    sweep, out = Path(sweep), Path(out)
    done, failed = job_dirs(sweep)
    if not done and not failed:
        raise SystemExit(f"error: {sweep}: no experiment=paper jobs (runs with a paper_job override) found")
    io.writable_dir(out.parent, "paper index folder")
    tmp = out.parent / f".{out.name}.tmp-{os.getpid()}"
    shutil.rmtree(tmp, ignore_errors=True)
    try:
        for job, run in done.items():
            for sub in ("tables", "figures"):
                if (run / sub).is_dir():  # hard links where the file system allows (the run files never change)
                    shutil.copytree(run / sub, tmp / job / sub, copy_function=_link_or_copy)
        rows = index_rows({job: tmp / job for job in done}, failed)  # judged on the copies the index links
        io.write_csv(tmp / "index.csv", pd.DataFrame(rows))
        io.write_text(tmp / "index.md", markdown(rows, sweep))
        old = out.parent / f".{out.name}.old-{os.getpid()}"
        if out.exists():
            out.rename(old)
        tmp.rename(out)
        shutil.rmtree(old, ignore_errors=True)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return out / "index.md"


class PaperIndex(Callback):
    """Hydra callback of ``experiment=paper``: build ``out`` (the index) when the sweep ends."""

    def __init__(self, out: str = "outputs/paper"):
        self.out = out

    def on_multirun_end(self, config, **kwargs) -> None:
        sweep = Path(config.hydra.sweep.dir)
        if sweep.is_dir():
            print(f"paper index: {build(sweep, Path(self.out))}")


def main(argv=None) -> int:
    return sweep_main(
        argv,
        "pipeline.studies.paper",
        __doc__,
        "the multirun dir of python run.py -m experiment=paper",
        lambda sweep, a: f"paper index: {build(sweep, Path(a.out))}",
        out="outputs/paper",
    )


if __name__ == "__main__":
    sys.exit(main())
