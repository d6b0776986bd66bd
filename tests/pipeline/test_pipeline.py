"""End to end: Case 1 through simulate -> detect -> plot, cache behaviour, tables."""

import json

import numpy as np
import pandas as pd
import pytest

from config import experiment
from pipeline import run as pipeline_run
from pipeline.cache import store as cache
from tests.helpers import air_run, compose_config, run_pipeline

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

experiment.register()


def cfg_for(*overrides):
    return compose_config(*overrides)


@pytest.fixture(scope="module")
def case1_run(tmp_path_factory):
    return run_pipeline(tmp_path_factory, "case1")


def test_run_dir_is_complete(case1_run):
    run_dir, manifest = case1_run
    for rel in (
        "results/trajectories.csv",
        "results/pair_alerts.csv",
        "results/wcs.csv",
        "results/summary.json",
        "tables/thesis_table01_wcs_thresholds.csv",
        "tables/thesis_table01_wcs_thresholds.md",
        "tables/thesis_table04_case1_waypoints.csv",
        "tables/thesis_table04_case1_waypoints.md",
        "figures/case1_head_on_trajectories.png",
        "figures/case1_head_on_wcs.png",
        "config_resolved.yaml",
    ):
        assert rel in manifest["files"], rel
        assert (run_dir / rel).stat().st_size > 0
    assert [s["stage"] for s in manifest["stages"]] == ["simulate", "detect", "bands", "plot"]
    assert not list(run_dir.rglob("*.tmp"))


def test_case1_head_on_encounter_physics(case1_run):
    run_dir, _ = case1_run
    summ = json.loads((run_dir / "results" / "summary.json").read_text())
    enc = summ["encounters"][0]
    # same route flown in reverse at the same altitude: a near-collision at the route's middle
    assert enc["cpa_hsep_nmi"] < 0.2 and enc["cpa_vsep_ft"] < 1.0
    assert enc["max_wcs"] == 4
    # the corrective alert leads the CPA by its 55 s alerting time plus the ~35 s tau_mod volume
    lead = enc["cpa_time_s"] - enc["first_alert_time_s"]
    assert 75 <= lead <= 110
    wcs = pd.read_csv(run_dir / "results" / "wcs.csv")
    w = wcs["wcs_OWN"].to_numpy()
    # scores only rise on the approach: 2 (corrective) -> 3 (warning) -> 4 (LoWC)
    first, peak = np.flatnonzero(w > 0)[0], np.argmax(w)
    assert np.all(np.diff(w[first : peak + 1]) >= 0) and w[first] == 2


def test_pair_alerts_use_daidalus_columns(case1_run):
    run_dir, _ = case1_run
    df = pd.read_csv(run_dir / "results" / "pair_alerts.csv")
    for col in (
        "time_s",
        "ownship",
        "traffic",
        "wcs",
        "alert_level",
        "wcv_violation",
        "L1_time_in_s",
        "L3_time_out_s",
        "tcpa_s",
        "dcpa_nmi",
        "taumod_s",
        "hmd_lookahead_nmi",
    ):
        assert col in df.columns
    assert (df.wcs == np.where(df.wcv_violation == 1, 4, df.alert_level)).all()


def test_same_config_gives_same_bytes(case1_run, tmp_path, monkeypatch):
    run_dir, manifest = case1_run
    monkeypatch.setenv("PIPELINE_CACHE_DIR", str(tmp_path / "fresh"))
    again = json.loads(pipeline_run.run(cfg_for(), tmp_path / "again").read_text())
    assert again["files"] == manifest["files"]


def test_warm_rerun_comes_from_cache(tmp_path, monkeypatch, caplog):
    monkeypatch.setenv("PIPELINE_CACHE_DIR", str(tmp_path / "c"))
    cfg = cfg_for("plot.enabled=false")
    with caplog.at_level("INFO", logger="pipeline"):
        pipeline_run.run(cfg, tmp_path / "a")
        caplog.clear()
        pipeline_run.run(cfg, tmp_path / "b")
    hits = [r.message for r in caplog.records if "cache hit" in r.message]
    assert any("[simulate]" in m for m in hits) and any("[detect]" in m for m in hits)
    assert (tmp_path / "c").is_dir()


def test_cache_dir_from_env_wins(monkeypatch, tmp_path):
    monkeypatch.setenv("PIPELINE_CACHE_DIR", str(tmp_path / "env"))
    assert cache.cache_dir("/somewhere/else") == (tmp_path / "env").resolve()
    monkeypatch.delenv("PIPELINE_CACHE_DIR")
    assert cache.cache_dir(str(tmp_path / "cfg")) == (tmp_path / "cfg").resolve()
    assert cache.cache_dir(None).is_absolute()


@pytest.mark.parametrize("method", ["reach", "brute"])
def test_neighbour_methods_agree_on_case1(method, tmp_path, monkeypatch):
    monkeypatch.setenv("PIPELINE_CACHE_DIR", str(tmp_path))
    from config.air import models as air_models
    from stages.air import detect

    sim, got = air_run(cfg_for(f"detector.neighbours.method={method}"))
    ref = detect.run(sim, air_models.detector_of(cfg_for("detector.neighbours.method=brute").detector))
    assert np.array_equal(got.wcs, ref.wcs)


def test_ca_detector_runs_both_modes(tmp_path, monkeypatch):
    from config.air import models as air_models
    from stages.air import detect

    sim, cont = air_run(cfg_for("detector=ca"))
    samp = detect.run(sim, air_models.detector_of(cfg_for("detector=ca", "detector.ca.mode=sampled").detector))
    assert cont.wcs.max() == 1
    # every sampled alarm is also a continuous one; the continuous form alarms no later
    assert np.all(samp.wcs <= cont.wcs)

    def first(d):
        return np.flatnonzero(d.wcs[:, 0])[0]

    assert first(cont) <= first(samp)


def test_alerting_hysteresis_option_delays_onset_by_m_of_n():
    from config.air import models as air_models
    from stages.air import detect

    sim, raw = air_run(cfg_for())
    hyst = detect.run(sim, air_models.detector_of(cfg_for("detector.alerting_hysteresis=true").detector))
    first = lambda d: int(np.flatnonzero(d.wcs[:, 0] > 0)[0])  # noqa: E731
    assert first(hyst) == first(raw) + 1  # 2 of 4: the second alerting step raises it
    assert hyst.wcs.max() == 4  # LoWC is a current violation, not filtered


def test_wind_flies_the_air_mass_and_bands_read_heading_and_airspeed(tmp_path_factory):
    """scenario.wind: ground tracks keep the route while the headings crab, and the ownship's bands
    are DAIDALUS' air-frame bands -- hdir at the heading, hs at the airspeed, not track / ground speed."""
    run, _ = run_pipeline(tmp_path_factory, "wind", "scenario.wind.speed_kt=40", "scenario.wind.from_deg=270")
    tr = pd.read_csv(run / "results" / "trajectories.csv")
    res = pd.read_csv(run / "results" / "resolutions.csv")
    t = res.time_s.iloc[0]
    own = tr[(tr.aircraft == "OWN") & (tr.time_s == t)].iloc[0]
    hdir = res[res.dimension == "hdir"].ownship_value.iloc[0]
    hs = res[res.dimension == "hs"].ownship_value.iloc[0]
    assert hdir == pytest.approx(own.heading_deg, abs=1e-5) and abs(own.heading_deg - own.trk_deg) > 2.0
    assert hs == pytest.approx(np.sqrt(own.tas_kt**2 - (own.vs_fpm / 101.2686) ** 2), abs=1e-4)
    assert abs(own.gs_kt - own.tas_kt) > 10.0  # the wind changes the ground speed


def test_traffic_run_writes_metrics_pairs_and_figures(tmp_path_factory):
    """scenario=traffic: the metrics table, the per-step alert counts, every alerted pair in Parquet
    (as many rows as the alert counts say) and the three figures; the manifest hashes them."""
    import pyarrow.parquet as pq

    run, manifest = run_pipeline(
        tmp_path_factory,
        "traffic",
        "scenario=traffic",
        "scenario.n_aircraft=200",
        "scenario.duration_s=120",
        "scenario.density_nmi2=20",
    )
    over = pd.read_csv(run / "results" / "traffic_alerts_over_time.csv")
    assert len(over) == 121 and over.pairs_preventive_or_above.sum() > 0
    pairs = pq.read_table(run / "results" / "alerted_pairs.parquet").to_pandas()
    assert len(pairs) == over.pairs_preventive_or_above.sum()
    assert (
        pairs.groupby("time_s").size().reindex(over.time_s, fill_value=0).values
        == over.pairs_preventive_or_above.values
    ).all()
    assert (pairs.alert_level >= 1).all() and (pairs.lowc == (pairs.alert_level >= 0) & pairs.lowc).all()
    metrics = pd.read_csv(run / "tables" / "traffic_metrics.csv").set_index("metric")
    assert metrics.loc["flight hours", "value"] == pytest.approx(200 * 120 / 3600)
    assert metrics.loc["LoWC pair episodes", "value"] >= 1
    for fig in ("traffic_density.png", "traffic_alerts.png", "traffic_separation.png"):
        assert (run / "figures" / fig).stat().st_size > 10_000 and f"figures/{fig}" in manifest["files"]
