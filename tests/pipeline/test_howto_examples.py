"""The how-to pages' files (docs/howto/examples/), run as the pages say."""

import json
import os
import subprocess
import sys

from tests.conftest import ROOT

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
