"""The Daejeon ground-risk experiment end to end, its tables, and its input errors."""

import json

import numpy as np
import pandas as pd
import pytest

from config import experiment
from tests.helpers import compose_config, run_cli_here, run_pipeline

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

experiment.register()


def cfg_for(*overrides):
    return compose_config("experiment=groundrisk_daejeon", *overrides)


@pytest.fixture(scope="module")
def ground_run(tmp_path_factory):
    return run_pipeline(
        tmp_path_factory, "ground", "experiment=groundrisk_daejeon", "scenario.monte_carlo.samples=40000", "plot.dpi=60"
    )


def test_ground_run_dir_is_complete(ground_run):
    run_dir, manifest = ground_run
    assert [s["stage"] for s in manifest["stages"]] == [
        "simulate",
        "detect:exposure",
        "detect:risk",
        "resolve",
        "score",
        "plot",
    ]
    assert all(len(s["key"]) == 64 for s in manifest["stages"])
    for stem in (
        "groundrisk_table01_operation_categories",
        "groundrisk_table02_failure_rates",
        "groundrisk_table03_parameters",
        "groundrisk_table04_path_risk",
        "groundrisk_table05_flight_time",
    ):
        assert f"tables/{stem}.csv" in manifest["files"] and f"tables/{stem}.md" in manifest["files"]
    figs = [f for f in manifest["files"] if f.startswith("figures/")]
    assert len(figs) == 9
    assert "results/risk_map.tif" in manifest["files"]


def test_census_population_is_kept(ground_run):
    run_dir, _ = ground_run
    s = json.loads((run_dir / "results" / "summary.json").read_text())
    assert s["census_population"] == 1488435
    assert s["residents"] == pytest.approx(1488435, rel=1e-4)
    assert 5 < s["exposed_max_per_cell"] < 200


def test_tables_4_and_5(ground_run):
    run_dir, _ = ground_run
    t4 = pd.read_csv(run_dir / "tables" / "groundrisk_table04_path_risk.csv")
    t5 = pd.read_csv(run_dir / "tables" / "groundrisk_table05_flight_time.csv")
    assert list(t4.columns) == ["path", "risk_per_operation", "risk_paper"]
    assert list(t5.columns) == ["path", "flight_time_s", "flight_time_paper_s"]
    assert list(t4.path) == ["direct", "risk_minimised"]
    assert t4.risk_paper.tolist() == [3.8376e-08, 1.9066e-09]
    direct, best = t4.risk_per_operation
    assert best < direct  # the optimiser never does worse than the straight line
    assert 1e-9 < direct < 1e-6  # same order as the paper's 3.8e-8
    d_time, b_time = t5.flight_time_s
    assert d_time == pytest.approx(4868.7 / 18.0, rel=2e-3)  # 4.87 km at 18 m/s
    assert b_time > d_time


def test_tables_2_and_3_from_config(ground_run):
    run_dir, _ = ground_run
    t2 = pd.read_csv(run_dir / "tables" / "groundrisk_table02_failure_rates.csv")
    assert t2.failure_rate_per_flight_hour.tolist() == [1e-2, 1e-3, 1e-4, 1e-5]
    assert t2.weight_category.tolist() == ["Micro", "Mini", "Limited", "Bantam"]
    t3 = pd.read_csv(run_dir / "tables" / "groundrisk_table03_parameters.csv")
    assert dict(zip(t3.parameter, t3.value))["Drag coefficient"] == "N(0.9, 0.2)"


def test_weight_class_follows_mass():
    from config.ground.models import weight_class_of

    assert weight_class_of(cfg_for().vehicle).name == "Limited"
    assert weight_class_of(cfg_for("vehicle.mass_kg=1.5").vehicle).name == "Mini"


BAD = [
    (["vehicle.weight_class=Heavy"], ["vehicle.weight_class", "Heavy", "Limited"]),
    (["vehicle.mass_kg=-2"], ["vehicle.mass_kg", "positive"]),
    (["vehicle.height_mean_m=-50"], ["vehicle.height_mean_m", "positive"]),
    (["scenario.start.lat_deg=37.9", "scenario.monte_carlo.samples=1000"], ["scenario.start", "outside the map"]),
    (["scenario.monte_carlo.model=rk99"], ["scenario.monte_carlo.model", "casex"]),
]


@pytest.mark.parametrize("overrides,words", BAD, ids=[b[0][0] for b in BAD])
def test_bad_ground_input_gives_one_line(tmp_path, overrides, words):
    proc, out = run_cli_here(tmp_path, "experiment=groundrisk_daejeon", "plot.enabled=false", *overrides)
    assert proc.returncode != 0
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert not out.exists()


def test_geotiff_with_wrong_crs_is_refused(tmp_path):
    from formats import geodata
    from models.ground.raster import Grid

    tif = tmp_path / "cover_wgs84.tif"
    geodata.write_geotiff(tif, Grid(127.2, 36.5, 0.001, 50, 50, "EPSG:4326"), np.full((50, 50), 0.3))
    proc, out = run_cli_here(
        tmp_path,
        "experiment=groundrisk_daejeon",
        "plot.enabled=false",
        "scenario.building.source=geotiff",
        f"scenario.building.path={tif}",
    )
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert proc.returncode != 0 and len(lines) == 1, proc.stderr
    assert "scenario.building.path" in lines[0] and "EPSG:4326" in lines[0] and "EPSG:5179" in lines[0]
    assert not out.exists()


def test_geotiff_in_the_right_crs_is_used(tmp_path, monkeypatch):
    from config import budget
    from config.ground import models as ground_models
    from formats import geodata
    from stages.ground import detect

    monkeypatch.setenv("PIPELINE_CACHE_DIR", str(tmp_path / "c"))
    cfg = cfg_for()
    base = detect.exposure(ground_models.exposure_of(cfg.scenario, budget.ground_max_cells(cfg)))
    tif = tmp_path / "cover.tif"
    geodata.write_geotiff(tif, base.grid, np.full(base.grid.shape, 0.25))
    cfg2 = cfg_for("scenario.building.source=geotiff", f"scenario.building.path={tif}")
    exp = detect.exposure(ground_models.exposure_of(cfg2.scenario, budget.ground_max_cells(cfg2)))
    inside = exp.zone > 0
    assert np.allclose(exp.cover[inside], 0.25)
    # uniform cover: residents spread evenly within each zone, 75 % unsheltered
    z = exp.zone == exp.zone[inside][0]
    assert np.allclose(exp.residents[z], exp.residents[z].mean(), rtol=1e-5)


@pytest.mark.parametrize(
    "stem",
    [
        "groundrisk_table01_operation_categories",
        "groundrisk_table02_failure_rates",
        "groundrisk_table03_parameters",
        "groundrisk_table04_path_risk",
        "groundrisk_table05_flight_time",
    ],
)
def test_ground_table_regression(ground_run, stem, dataframe_regression):
    """Pinned tables (40,000 descents): a changed vehicle, weight, risk or route value shows here."""
    run_dir, _ = ground_run
    frame = pd.read_csv(run_dir / "tables" / f"{stem}.csv")
    dataframe_regression.check(frame, default_tolerance=dict(rtol=1e-9))
