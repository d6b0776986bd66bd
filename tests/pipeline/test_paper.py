"""experiment=paper: one multirun regenerates every table and figure of the three documents, indexed.

The catalogue is checked without a run (the first test); the run itself, and what its index holds, are
the ``slow`` tests (the whole paper, about 4 min on 2 cores)."""

import os
import shutil
import subprocess
import sys

import pandas as pd
import pytest

from pipeline.studies import paper
from reports import paper_catalogue
from tests.conftest import ROOT


def test_the_catalogue_names_every_table_and_figure_once_and_a_job_that_exists():
    """Without a run: each document's tables are numbered 1..n and the thesis' figures 1..79, no entry
    twice; an entry names a job of experiment=paper (conf/paper_job/, in the sweep) and its files, or
    says why it has none."""
    import yaml

    cat = paper_catalogue.catalogue()
    keys = [(e.doc, e.what, e.number) for e in cat]
    assert len(keys) == len(set(keys))
    for doc, n in (("thesis", 13), ("groundrisk", 5), ("ship", 5)):
        assert sorted(e.number for e in cat if e.doc == doc and e.what == "table") == list(range(1, n + 1))
    assert sorted(e.number for e in cat if e.doc == "thesis" and e.what == "figure") == list(range(1, 80))
    swept = yaml.safe_load((ROOT / "conf" / "experiment" / "paper.yaml").read_text())["hydra"]["sweeper"]["params"]
    jobs = set(swept["+paper_job"].split(","))
    assert jobs == {p.stem for p in (ROOT / "conf" / "paper_job").glob("*.yaml")}
    for e in cat:
        if e.job is None:
            assert e.note, e
        else:
            assert e.job in jobs and (e.files or e.note), e


@pytest.fixture(scope="module")
def paper_run(tmp_path_factory):
    cwd = tmp_path_factory.mktemp("paper")
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(cwd / "cache")}
    proc = subprocess.run(
        [sys.executable, str(ROOT / "run.py"), "-m", "experiment=paper", f"hydra.sweep.dir={cwd / 'sweep'}"],
        capture_output=True,
        text=True,
        cwd=cwd,
        env=env,
        timeout=900,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "paper index: outputs/paper/index.md" in proc.stdout
    return cwd


@pytest.mark.slow
def test_every_document_table_and_figure_has_a_row(paper_run):
    index = pd.read_csv(paper_run / "outputs" / "paper" / "index.csv")
    cat = paper_catalogue.catalogue()
    assert len(index) == len(cat)
    assert list(zip(index.document, index.kind, index.number)) == [(e.doc, e.what, e.number) for e in cat]
    assert not (index.status == "missing").any(), index[index.status == "missing"]
    tables = index[index.kind == "table"]
    for doc, n in (("thesis", 13), ("groundrisk", 5), ("ship", 5)):
        assert sorted(tables[tables.document == doc].number) == list(range(1, n + 1))
    assert set(tables.status) <= {"reproduced", "differs"}
    figures = index[index.kind == "figure"]
    assert sorted(figures[figures.document == "thesis"].number) == list(range(1, 80))
    assert (figures.status == "drawn").sum() >= 60


@pytest.mark.slow
def test_every_linked_file_exists_and_tables_come_in_three_formats(paper_run):
    out = paper_run / "outputs" / "paper"
    index = pd.read_csv(out / "index.csv").fillna({"files": ""})
    md = (out / "index.md").read_text()
    for r in index.itertuples():
        files = r.files.split()
        if r.status in ("reproduced", "differs", "drawn"):
            assert files, (r.document, r.kind, r.number)
        for f in files:
            assert (out / f).is_file() and (out / f).stat().st_size > 0, f
            assert f"]({f})" in md
        if r.kind == "table":
            assert sorted(f.rsplit(".", 1)[1] for f in files) == ["csv", "md", "tex"]
            tex = (out / files[2]).read_text()
            assert "\\toprule" in tex and "\\bottomrule" in tex and "\\begin{tabular}" in tex


@pytest.mark.slow
def test_cost_tables_are_compared_cell_by_cell(paper_run):
    out = paper_run / "outputs" / "paper"
    index = pd.read_csv(out / "index.csv")
    row = index[(index.document == "thesis") & (index.kind == "table") & (index.number == 11)].iloc[0]
    costs = pd.read_csv(out / "thesis_case4" / "tables" / "thesis_table11_case4_costs.csv")
    track = costs[costs.resolution.str.startswith("track")]
    assert row.status == "differs"
    assert f"Track {track.cost.min():.4g} vs {track.cost_thesis.iloc[0]:.4g}" in row.ours_vs_published
    assert "chosen track_right" in row.ours_vs_published
    fig = index[(index.document == "thesis") & (index.kind == "figure") & (index.number == 61)].iloc[0]
    assert "preventive alerts remain" in fig.ours_vs_published and "(holds)" in fig.ours_vs_published
    ground = index[(index.document == "groundrisk") & (index.kind == "table") & (index.number == 4)].iloc[0]
    t4 = pd.read_csv(out / "groundrisk_daejeon" / "tables" / "groundrisk_table04_path_risk.csv").set_index("path")
    assert f"{t4.risk_paper.direct / t4.risk_paper.risk_minimised:.1f}x" in ground.ours_vs_published


@pytest.mark.slow
def test_a_failed_job_marks_its_rows_missing_and_a_failed_build_keeps_the_old_index(paper_run, tmp_path, monkeypatch):
    sweep = tmp_path / "sweep"
    shutil.copytree(paper_run / "sweep", sweep)
    ship = next(p for p in sweep.iterdir() if p.name.endswith("_ship_crossing"))
    (ship / "manifest.json").unlink()
    (ship / "error.txt").write_text("error: solver diverged\n")
    out = tmp_path / "paper"
    paper.build(sweep, out)
    index = pd.read_csv(out / "index.csv")
    missing = index[index.status == "missing"]
    assert list(missing.number) == [13] and (missing.document == "ship").all()
    assert "job ship_crossing failed: error: solver diverged" in missing.ours_vs_published.iloc[0]
    before = (out / "index.md").read_bytes()

    def broken(*args):
        raise RuntimeError("disk full")

    monkeypatch.setattr(paper, "index_rows", broken)
    with pytest.raises(RuntimeError):
        paper.build(sweep, out)
    assert (out / "index.md").read_bytes() == before
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".paper")]


@pytest.mark.slow
def test_the_shipped_thesis_reading_holds_its_findings(paper_run):
    # the default reading (solver.manoeuvre.edge_margin_steps: 3, the best fit of the interpretation
    # study): track chosen in all five cases, Case 4's altitude resolution the costliest altitude row
    out = paper_run / "outputs" / "paper"
    altitude = {}
    for n, table in ((1, 5), (2, 7), (3, 9), (4, 11), (5, 13)):
        costs = pd.read_csv(out / f"thesis_case{n}" / "tables" / f"thesis_table{table:02d}_case{n}_costs.csv")
        assert costs[costs.chosen].resolution.iloc[0].startswith("track"), n
        alt = costs[costs.resolution.str.startswith("alt")]
        altitude[n] = alt.cost.min()
        if n == 4:
            assert (alt.n_preventive > 0).all()
    assert max(altitude, key=altitude.get) == 4, altitude


@pytest.mark.slow
def test_the_results_pages_figures_are_drawn_by_the_experiment(paper_run):
    """Every figure the results pages show (scripts/docs_figures.py) is drawn by this multirun, and the
    committed copy has its size in pixels; every figure a results page includes is committed."""
    import re

    from matplotlib.image import imread

    from scripts import docs_figures

    for name in docs_figures.FIGURES:
        drawn = docs_figures.source(paper_run / "sweep", name)
        assert drawn.is_file(), f"experiment=paper no longer draws {name}"
        assert imread(drawn).shape == imread(docs_figures.OUT / name).shape, (
            f"run: python scripts/docs_figures.py ({name})"
        )
    for page in (ROOT / "docs" / "results").glob("*.md"):
        for ref in re.findall(r"\]\((figures/[^)]+\.png)\)", page.read_text()):
            assert (ROOT / "docs" / "results" / ref).is_file(), (page.name, ref)
