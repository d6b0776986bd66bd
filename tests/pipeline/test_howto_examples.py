"""The how-to pages' files (docs/howto/examples/), run as the pages say."""

import json
import os
import subprocess
import sys

import pytest

from tests.conftest import ROOT

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

EXAMPLES = ROOT / "docs" / "howto" / "examples"


def test_the_scenario_howto_runs_and_its_crossing_alerts(tmp_path):
    run = tmp_path / "run"
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache"), "MPLBACKEND": "Agg"}
    proc = subprocess.run(
        [sys.executable, str(ROOT / "run.py"), "--config-dir", "myconf", "scenario=my_cross", "vehicle=a320"]
        + [f"hydra.run.dir={run}", "plot.enabled=false"],
        cwd=EXAMPLES / "scenario",
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    summary = json.loads((run / "results" / "summary.json").read_text())
    (enc,) = summary["encounters"]
    assert enc["max_wcs"] == 4 and enc["cpa_hsep_nmi"] < 0.66 and enc["first_alert_time_s"] < enc["cpa_time_s"]


def test_every_snippet_include_of_the_docs_is_whole_and_names_a_file():
    """A page's code comes from files (pymdownx.snippets ``--8<-- "path"``).  A formatter once rewrote
    one include as the Python expression ``--8 < --"path"``, and the resolver how-to showed that line
    instead of its code: every line that looks like an include is one, and its file exists."""
    import re

    pattern = re.compile(r'^--8<-- "([^":]+)(?::([A-Za-z0-9_]+))?"$')
    looks = re.compile(r"^-\s*-\s*8\s*<\s*-\s*-")
    found = 0
    for page in (ROOT / "docs").rglob("*.md"):
        for n, line in enumerate(page.read_text().splitlines(), 1):
            if looks.match(line.strip()):
                m = pattern.match(line.strip())
                assert m, f"{page.relative_to(ROOT)}:{n}: {line!r} is not a snippet include"
                assert (ROOT / m.group(1)).is_file(), f"{page.relative_to(ROOT)}:{n}: {m.group(1)} is missing"
                if m.group(2):  # a section of the file: both its markers are there
                    text = (ROOT / m.group(1)).read_text()
                    for mark in ("start", "end"):
                        assert f"--8<-- [{mark}:{m.group(2)}]" in text, (page.name, n, m.group(2), mark)
                found += 1
    assert found >= 4
