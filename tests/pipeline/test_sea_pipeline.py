"""Ship collision avoidance end to end (crossing, give-way), the Imazu loader, and input errors."""

import json

import numpy as np
import pandas as pd
import pytest

from config import experiment
from config.errors import InputError
from formats import imazu
from tests.conftest import SHARED
from tests.helpers import compose_config, run_cli_here, run_pipeline

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

experiment.register()
IMAZU = SHARED / "oracle" / "maritime" / "imazu" / "imazu_cases_1_11.csv"


def cfg_for(*overrides):
    return compose_config(*overrides)


@pytest.fixture(scope="module")
def crossing(tmp_path_factory):
    return run_pipeline(
        tmp_path_factory,
        "sea",
        "scenario=ship_crossing",
        "detector=pdaf_radar",
        "detector.validation.runs=20",
        "plot.dpi=60",
    )


def test_crossing_gives_way_to_starboard_without_collision(crossing):
    run_dir, manifest = crossing
    m = pd.read_csv(run_dir / "results" / "ship_encounter_metrics.csv")
    assert list(m.columns) == [
        "scenario",
        "encounter",
        "min_distance_m",
        "safety_radius_m",
        "collision",
        "colregs_compliant",
        "path_deviation_m",
        "time_lost_s",
        "track_error_at_cpa_m",
    ]
    row = m.iloc[0]
    assert 0 <= row.track_error_at_cpa_m < 5  # the PDAF holds this target
    assert "crossing_give_way" in row.encounter
    assert not row.collision and row.min_distance_m >= row.safety_radius_m
    assert row.colregs_compliant
    ev = json.loads((run_dir / "results" / "events.json").read_text())
    kinds = [e["kind"] for e in ev["events"]]
    assert kinds[0] == "avoid" and "return" in kinds  # event-triggered avoidance and return
    assert np.isfinite(ev["arrived_t"])  # back on the global path, goal reached
    assert "nmpc_solve_ms" not in ev  # wall-clock times stay out of the byte-identical results ...
    timings = json.loads((run_dir / "run_log.json").read_text())["timings"]
    assert timings["nmpc_solve_ms"]["median"] > 0  # ... in the run log (speed: bench/nmpc.py)


def test_ship_tables(crossing):
    run_dir, manifest = crossing
    for n, slug in (
        (1, "usv_parameters"),
        (2, "cnz"),
        (3, "pdaf_parameters"),
        (4, "pdaf_rmse"),
        (5, "simulation_parameters"),
    ):
        assert f"tables/ship_table{n:02d}_{slug}.csv" in manifest["files"]
    t4 = pd.read_csv(run_dir / "tables" / "ship_table04_pdaf_rmse.csv")
    assert t4.rmse_paper_m.tolist() == [5.78, 5.34] and (t4.runs == 20).all()
    assert t4.rmse_mean_m.between(2.0, 8.0).all()  # the paper's single run lies inside the spread
    t1 = pd.read_csv(run_dir / "tables" / "ship_table01_usv_parameters.csv")
    assert dict(zip(t1.parameter, t1.value))["m3"] == 636.0e5


def test_imazu_loader_scales_the_geometry():
    if not IMAZU.is_file():
        pytest.skip("shared/oracle not present")
    own, targets = imazu.load_case(IMAZU, 2, 25.0, 0.25)
    assert own["x_m"] == -150.0 and own["waypoints"] == [{"x_m": 150.0, "y_m": -0.0}]
    assert len(targets) == 1 and targets[0]["y_m"] == 150.0 and targets[0]["speed_mps"] == 3.0
    with pytest.raises(InputError, match="scenario.case"):
        imazu.load_case(IMAZU, 99, 25.0, 0.25)


def test_imazu_scenario_config_composes():
    cfg = cfg_for("scenario=imazu", "scenario.case=5")
    assert cfg.scenario.case == 5 and cfg.vehicle.name == "usv_abdelaal" and cfg.solver.name == "nmpc_colregs"


@pytest.mark.parametrize(
    "overrides,words",
    [
        (["scenario=imazu", "scenario.case=42"], ["scenario.case", "42"]),
        (["scenario=imazu", "scenario.file=/nonexistent/imazu.csv"], ["scenario.file", "no such file"]),
        (["scenario=ship_head_on", "scenario.targets=[]"], ["scenario.targets", "at least one target"]),
        (
            ["scenario=ship_head_on", "solver.emergency.surge_fractions=[0.3,2.0]"],
            ["solver.emergency.surge_fractions", "fractions in [0, 1]"],
        ),
        (
            ["scenario=ship_head_on", "solver.emergency.release_margin_m=0.5"],
            ["solver.emergency.release_margin_m", "trigger_margin_m"],
        ),
    ],
)
def test_bad_sea_input_gives_one_line(tmp_path, overrides, words):
    proc, out = run_cli_here(tmp_path, "plot.enabled=false", *overrides)
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip() and "Ipopt" not in ln and not ln.startswith("*")]
    assert proc.returncode != 0
    err = [ln for ln in lines if ln.startswith("error: ")]
    assert len(err) == 1, proc.stderr
    for w in words:
        assert w in err[0]
    assert not out.exists()


def test_aggregate_collects_runs_and_reports_failures(tmp_path):
    from pipeline import aggregate

    ok = tmp_path / "0_a" / "results"
    ok.mkdir(parents=True)
    (tmp_path / "0_a" / "manifest.json").write_text("{}")
    pd.DataFrame([{"scenario": "a", "min_distance_m": 20.0}]).to_csv(ok / "ship_encounter_metrics.csv", index=False)
    bad = tmp_path / "1_b"
    bad.mkdir()
    (bad / "run.log").write_text("[pipeline][ERROR] - error: scenario.case: got 42\n")
    out = aggregate.aggregate(tmp_path, "results/ship_encounter_metrics.csv")
    df = pd.read_csv(out)
    assert df.run.tolist() == ["0_a", "1_b"]
    assert df.min_distance_m.iloc[0] == 20.0 and "scenario.case" in df.error.iloc[1]


@pytest.mark.parametrize(
    "stem",
    [
        "ship_table01_usv_parameters",
        "ship_table02_cnz",
        "ship_table03_pdaf_parameters",
        "ship_table05_simulation_parameters",
    ],
)
def test_ship_table_regression(crossing, stem, dataframe_regression):
    """Pinned config tables: a changed hull, PDAF or NMPC value (e.g. T_cpa) shows here."""
    run_dir, _ = crossing
    dataframe_regression.check(pd.read_csv(run_dir / "tables" / f"{stem}.csv").astype(str))
