"""A sea planner of the user's own, chosen by config alone (``solver.planner._target_``): the closed
loop's components (stages.sea.components) take it in place of the COLREGs planner."""

import json
import os
import subprocess
import sys
import textwrap

import pytest

from tests.conftest import ROOT

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

PLANNER = (ROOT / "docs" / "howto" / "examples" / "planner" / "my_planners.py").read_text()  # the how-to's file


def _run(tmp_path, name, *overrides):
    env = {**os.environ, "PYTHONPATH": str(tmp_path), "PIPELINE_CACHE_DIR": str(tmp_path / "cache")}
    out = tmp_path / name
    done = subprocess.run(
        [sys.executable, str(ROOT / "run.py"), "scenario=ship_head_on", "scenario.duration_s=32", "plot.enabled=false"]
        + [f"hydra.run.dir={out}", *overrides],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=env,
        timeout=600,
    )
    return done, out


def test_a_planner_of_ones_own_replaces_the_colregs_planner(tmp_path):
    (tmp_path / "hold_path.py").write_text(PLANNER)
    done, own = _run(tmp_path, "own", "solver.planner._target_=hold_path.HoldPath")
    assert done.returncode == 0, done.stderr[-2000:]
    base, default = _run(tmp_path, "default")
    assert base.returncode == 0, base.stderr[-2000:]
    kinds = lambda run: {e["kind"] for e in json.loads((run / "results" / "events.json").read_text())["events"]}  # noqa: E731
    assert "avoid" in kinds(default) and "avoid" not in kinds(own)
    snapshot = (own / ".hydra" / "config.yaml").read_text()
    assert "hold_path.HoldPath" in snapshot  # what the run did is in its snapshot


def test_a_planner_that_cannot_be_built_is_one_line(tmp_path):
    (tmp_path / "hold_path.py").write_text("class NotAPlanner:\n    pass\n")
    for target, words in (("nowhere.Planner", "cannot build it"), ("hold_path.NotAPlanner", "lacks step")):
        done, out = _run(tmp_path, "bad", f"solver.planner._target_={target}")
        assert done.returncode == 2, done.stderr[-2000:]
        lines = [ln for ln in done.stderr.splitlines() if ln.startswith("error:")]
        assert len(lines) == 1 and "solver.planner._target_" in lines[0] and words in lines[0], done.stderr[-2000:]
        assert not (out / "manifest.json").exists()


def test_a_target_below_the_plugin_is_refused_before_anything_is_built(tmp_path):
    """``+solver.planner.hook._target_=builtins.open`` used to truncate a file while the config was
    validated: now one line naming the key, and the file is untouched."""
    from config.errors import UserError
    from tests.helpers import compose_config

    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    with pytest.raises(UserError) as err:
        compose_config(
            "scenario=ship_head_on",
            "+solver.planner.hook._target_=builtins.open",
            f"+solver.planner.hook.file={victim}",
            "+solver.planner.hook.mode=w",
        )
    assert "solver.planner.hook._target_" in str(err.value) and "\n" not in str(err.value).strip()
    assert victim.read_text() == "precious"


def test_a_planner_goal_that_is_not_finite_or_far_away_is_one_line(tmp_path):
    """A goal of (1e300, -1e300) m used to end in "collision False, COLREGs True"; a NaN goal hung."""
    for name, goal in (("far", "np.array([1e300, -1e300])"), ("nan", "np.array([np.nan, 0.0])")):
        source = textwrap.dedent(PLANNER)
        assert source.count("return self.wps[st.wp_idx]") == 1
        (tmp_path / f"goal_{name}.py").write_text(source.replace("return self.wps[st.wp_idx]", f"return {goal}"))
        done, out = _run(tmp_path, name, f"solver.planner._target_=goal_{name}.HoldPath")
        assert done.returncode == 2, done.stderr[-2000:]
        lines = [ln for ln in done.stderr.splitlines() if ln.startswith("error:")]
        assert len(lines) == 1 and "solver.planner (HoldPath)" in lines[0] and "finite (x, y) goal" in lines[0]
        assert not (out / "manifest.json").exists()


def test_a_planner_that_raises_is_one_line_with_where(tmp_path):
    """A planner raising in ``__init__`` or ``step``: one line naming the planner, the exception and its
    file:line (it was the driver's traceback); the project's own planner keeps its tracebacks."""
    source = textwrap.dedent(PLANNER)
    for name, old, new, words in (
        ("init", "self.wps, self.reach", "self.wps, self.reach = [][0]\n        _", "building it raised IndexError"),
        ("step", "if np.linalg.norm(", "if undefined_name or np.linalg.norm(", "step() raised NameError"),
    ):
        assert source.count(old) == 1
        (tmp_path / f"raise_{name}.py").write_text(source.replace(old, new))
        done, out = _run(tmp_path, name, f"solver.planner._target_=raise_{name}.HoldPath")
        lines = [ln for ln in done.stderr.splitlines() if ln.startswith("error:")]
        assert done.returncode == 2 and "Traceback" not in done.stderr, done.stderr[-2000:]
        assert len(lines) == 1 and "solver.planner (HoldPath)" in lines[0] and words in lines[0], lines
        assert f"raise_{name}.py:" in lines[0]
        assert not (out / "manifest.json").exists()


def test_the_projects_own_planner_keeps_its_traceback():
    from config.errors import plugin_call
    from models.sea.colregs import AvoidanceParams

    with pytest.raises(TypeError):  # a bug of ours stays a bug with its traceback, not a plug-in's one line
        plugin_call("solver.planner", AvoidanceParams, "__call__", *range(99))
