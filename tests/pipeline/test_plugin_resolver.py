"""A resolver of the user's own, selected by config alone: one module on PYTHONPATH and one YAML in
a ``--config-dir``, no edit to the project (docs/howto/resolver.md)."""

import json

import pandas as pd
import pytest

from tests.conftest import ROOT
from tests.helpers import run_cli

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

EXAMPLE = ROOT / "docs" / "howto" / "examples" / "resolver"  # the how-to's files, included in its page
PLUGIN = (EXAMPLE / "plugins" / "my_resolvers.py").read_text()
SOLVER = (EXAMPLE / "myconf" / "solver" / "turn_right.yaml").read_text()


def _setup(tmp_path, monkeypatch, target="my_resolvers.TurnRight"):
    plugins, conf = tmp_path / "plugins", tmp_path / "myconf" / "solver"
    plugins.mkdir()
    conf.mkdir(parents=True)
    (plugins / "my_resolvers.py").write_text(PLUGIN)
    (conf / "turn_right.yaml").write_text(SOLVER.replace("my_resolvers.TurnRight", target, 1))
    monkeypatch.setenv("PYTHONPATH", str(plugins))
    return plugins / "my_resolvers.py", tmp_path / "myconf"


def _resolve_cache(run_dir):
    return {s["stage"]: s["cache"] for s in json.loads((run_dir / "run_log.json").read_text())["stages"]}["resolve"]


def test_a_user_resolver_from_a_config_dir_is_flown_and_keyed_by_its_source(tmp_path, monkeypatch):
    module, conf = _setup(tmp_path, monkeypatch)
    args = ("--config-dir", str(conf), "solver=turn_right", "plot.enabled=false")
    proc, run = run_cli(tmp_path, *args)
    assert proc.returncode == 0, proc.stderr[-2000:]
    (costs,) = run.glob("tables/*_costs.csv")
    table = pd.read_csv(costs)
    assert len(table) == 1 and "right" in " ".join(map(str, table.iloc[0].tolist())).lower(), table
    assert "turn_right" in (run / ".hydra" / "config.yaml").read_text()
    assert _resolve_cache(run) == "computed"
    import shutil

    shutil.rmtree(run)
    proc, run = run_cli(tmp_path, *args)
    assert proc.returncode == 0 and _resolve_cache(run) == "hit"
    shutil.rmtree(run)
    module.write_text(module.read_text().replace("math.radians(self.degrees)", "math.radians(self.degrees + 5)"))
    proc, run = run_cli(tmp_path, *args)
    assert proc.returncode == 0 and _resolve_cache(run) == "computed"  # the plug-in's source is in the key


def test_a_user_resolver_that_cannot_be_built_is_one_line(tmp_path, monkeypatch):
    _, conf = _setup(tmp_path, monkeypatch, target="my_resolvers.NoSuchResolver")
    proc, run = run_cli(tmp_path, "--config-dir", str(conf), "solver=turn_right", "plot.enabled=false")
    err = [ln for ln in proc.stderr.splitlines() if ln.startswith("error: ")]
    assert proc.returncode == 2 and len(err) == 1 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
    assert "solver.resolver._target_" in err[0] and not run.exists()


def test_a_user_resolver_returning_a_bad_proposal_is_one_line(tmp_path, monkeypatch):
    """A negative step (it used to wrap to the end of the encounter, chosen with cost -1.8) or a NaN
    start value (it used to be chosen with 0 alerts): one line naming the resolver and the value."""
    module, conf = _setup(tmp_path, monkeypatch)
    text = module.read_text()
    for bad, words in (
        (text.replace("Proposal(step=k,", "Proposal(step=-5,"), "step -5"),
        (text.replace("track + math.radians(self.degrees)", "float('nan')"), "finite value"),
        (text.replace("track + math.radians(self.degrees)", "'north'"), "finite value"),  # a string value
        (text.replace("return Proposal(", "return None and Proposal("), "returned NoneType"),
        (text.replace("manoeuvres=(Manoeuvre(", "manoeuvres=None if k else (Manoeuvre("), "manoeuvres NoneType"),
        # a plug-in that raises: one line with the exception and where, not the driver's traceback
        (text.replace("k = enc.k_alert", "k = enc.k_alert / 0"), "propose() raised ZeroDivisionError"),
        (text.replace("        return None", "        return {}[n]"), "controller() raised KeyError"),
    ):
        module.write_text(bad)
        proc, run = run_cli(tmp_path, "--config-dir", str(conf), "solver=turn_right", "plot.enabled=false")
        err = [ln for ln in proc.stderr.splitlines() if ln.startswith("error: ")]
        assert proc.returncode == 2 and len(err) == 1 and "Traceback" not in proc.stderr, proc.stderr[-2000:]
        assert "solver.resolver (turn_right)" in err[0] and words in err[0], err
        assert not (run / "manifest.json").exists()
