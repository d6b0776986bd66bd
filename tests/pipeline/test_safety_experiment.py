"""DAA safety over the uncorrelated encounter model as a Hydra experiment: one job per batch, the
metrics over every batch under the sweep dir (experiment=safety_uncor, pipeline.safety_study)."""

import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from models.air import safety_metrics as sm
from tests.conftest import ROOT
from tests.helpers import compose_config, run_cli

SMALL = ("scenario.n_encounters=40", "scenario.duration_s=90", "scenario.pairing.tca_s=60", "scenario.n_bootstrap=200")


def _multirun(tmp_path, *overrides):
    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache")}
    sweep = tmp_path / "sweep"
    done = subprocess.run(
        [sys.executable, str(ROOT / "run.py"), "-m", "experiment=safety_uncor", f"hydra.sweep.dir={sweep}", *overrides],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=env,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr[-3000:]
    return sweep, done


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    return _multirun(tmp_path_factory.mktemp("safety"), *SMALL, "scenario.n_batches=2")


def test_one_job_per_batch_and_the_metrics_over_all_of_them(sweep):
    sweep, done = sweep
    jobs = sorted(p for p in sweep.iterdir() if (p / "manifest.json").is_file())
    assert len(jobs) == 2
    frames = [pd.read_parquet(j / "results" / "encounters.parquet") for j in jobs]
    assert [f.batch.unique().tolist() for f in frames] == [[0], [1]]
    assert not frames[0].hmd_ft.equals(frames[1].hmd_ft)  # the batch index seeds its own stream
    table = pd.read_csv(sweep / "safety_metrics.csv")
    assert list(table.columns[:6]) == ["metric", "unmitigated", "mitigated", "ratio", "ratio_ci_low", "ratio_ci_high"]
    assert table.metric.tolist() == ["nmac", "lowc"]
    both = pd.concat(frames, ignore_index=True)
    for row in table.itertuples():
        w, u, m = both.weight, both[f"{row.metric}_unmitigated"], both[f"{row.metric}_mitigated"]
        assert row.unmitigated == pytest.approx((w * u).sum() / w.sum())
        assert row.mitigated == pytest.approx((w * m).sum() / w.sum())
        assert row.encounters == 80 and row.batches == 2
        if (w * u).sum() > 0:
            assert row.ratio == pytest.approx((w * m).sum() / (w * u).sum())
            if row.events_mitigated:
                assert row.ratio_ci_low <= row.ratio <= row.ratio_ci_high
            else:  # no mitigated event: the zero-event bound, said so
                assert row.ratio_ci_high == pytest.approx(-np.log(0.025) / row.events_unmitigated)
                assert row.interval.startswith("no mitigated event")
    for name in ("safety_metrics.md", "safety_metrics.tex", "safety_weight_check.csv", "safety_alerting.csv"):
        assert (sweep / name).stat().st_size > 0
    for name in ("safety_ratios.png", "safety_miss_distances.png", "safety_alert_lead_time.png"):
        assert (sweep / name).read_bytes()[:4] == b"\x89PNG"
    assert "safety: " in done.stdout


def test_a_batch_alone_is_the_batch_of_the_sweep(sweep, tmp_path):
    sweep, _ = sweep
    done, run = run_cli(tmp_path, "scenario=safety_uncor", *SMALL, "scenario.n_batches=2", "scenario.batch=1")
    assert done.returncode == 0, done.stderr[-2000:]
    alone = pd.read_parquet(run / "results" / "encounters.parquet")
    job = next(p for p in sweep.iterdir() if (p / "results").is_dir() and p.name.startswith("1_"))
    pd.testing.assert_frame_equal(alone, pd.read_parquet(job / "results" / "encounters.parquet"))


def test_the_same_seed_gives_the_same_encounter_bytes(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    a = run_cli(tmp_path / "a", "scenario=safety_uncor", *SMALL, "plot.enabled=false", "cache.enabled=false")
    b = run_cli(tmp_path / "b", "scenario=safety_uncor", *SMALL, "plot.enabled=false", "cache.enabled=false")
    for done, _ in (a, b):
        assert done.returncode == 0, done.stderr[-2000:]
    files = ("results/encounters.parquet", "tables/safety_metrics.csv")
    assert all((a[1] / f).read_bytes() == (b[1] / f).read_bytes() for f in files)


def test_a_delay_sweep_is_one_group_per_delay_on_the_same_encounters(tmp_path):
    sweep, _ = _multirun(tmp_path, *SMALL, "scenario.n_batches=1", "solver.delay_s=0,30")
    table = pd.read_csv(sweep / "safety_metrics.csv")
    assert sorted(table["solver.delay_s"].unique().tolist()) == [0, 30]
    lowc = table[table.metric == "lowc"].set_index("solver.delay_s")
    assert lowc.unmitigated.nunique() == 1  # the same encounters, unmitigated alike
    assert lowc.loc[30, "mitigated"] >= lowc.loc[0, "mitigated"]  # a later manoeuvre cannot lose less well clear
    assert (sweep / "safety_ratios.png").is_file()


def test_the_weights_restore_the_nominal_box_probability():
    """The weighted share of |HMD| < 500 ft, |VMD| < 100 ft at the TCA is the box's nominal probability
    (500 / 6076) (100 / 1000), inside its bootstrap interval, over 6,000 encounters of the shipped config."""
    from config import safety
    from formats.encounter_model import read_model
    from stages.safety import chain, metrics, simulate

    cfg = compose_config("scenario=safety_uncor", "scenario.n_encounters=6000")
    prm = chain.batch_params(cfg.scenario)
    enc = simulate.encounters(read_model(safety.model_path(cfg.scenario)), prm, np.random.default_rng(11))
    frame = pd.DataFrame({"weight": enc.weight, "hmd_ft": enc.hmd / 0.3048, "vmd_ft": enc.vmd / 0.3048})
    check = metrics.weight_check(frame, 6076.0, 1000.0, 2000, 0).iloc[0]
    assert check.nominal == pytest.approx(500 / 6076 * 0.1)
    assert check.ci_low <= check.nominal <= check.ci_high, check.to_dict()
    assert check.encounters_inside > 500  # the proposal puts about a sixth of the encounters in the box
    unweighted = float(((frame.hmd_ft.abs() < 500) & (frame.vmd_ft.abs() < 100)).mean())
    assert unweighted > 10 * check.nominal  # so the weights, not the draw, bring it back


@pytest.mark.parametrize(
    "override,words",
    [
        ("scenario.pairing.hmd.density=[1,1,0,1,1,1]", "scenario.pairing.hmd.density"),
        ("scenario.pairing.vmd.edges_ft=[-900,-450,-100,0,100,450,1000]", "scenario.pairing.vmd.edges_ft"),
        ("scenario.n_encounters=900000", "scenario.n_encounters"),
        ("solver.delay_s=-1", "solver.delay_s"),
        ("scenario.pairing.tca_s=148", "scenario.pairing.tca_s"),
        ("scenario.model_file=nowhere.txt", "scenario.model_file"),
        ("scenario.scope.max_alt_ft=2000", "scenario.scope.max_alt_ft"),
        ("+scenario.n_encouters=5", "n_encouters"),
    ],
)
def test_a_bad_safety_value_is_one_line_naming_it(override, words):
    from config.errors import UserError

    with pytest.raises(UserError) as err:
        compose_config("scenario=safety_uncor", override)
    assert words in str(err.value) and "\n" not in str(err.value).strip()


def test_a_bad_safety_config_on_the_command_line_is_one_line_and_no_run(tmp_path):
    done, run = run_cli(tmp_path, "scenario=safety_uncor", "scenario.batch=3")
    assert done.returncode == 2, done.stderr[-2000:]
    lines = [ln for ln in done.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and "scenario.batch" in lines[0], done.stderr[-2000:]
    assert not (run / "manifest.json").exists()


def test_ratio_estimates_of_the_table_match_the_model_function(sweep):
    """The sweep's table is models.air.safety_metrics over the concatenated batches, bootstrap included."""
    sweep, _ = sweep
    both = pd.concat(
        [pd.read_parquet(p / "results" / "encounters.parquet") for p in sorted(sweep.glob("[0-9]_*"))],
        ignore_index=True,
    )
    table = pd.read_csv(sweep / "safety_metrics.csv").set_index("metric")
    r = sm.ratio_estimate(both.weight, both.lowc_unmitigated, both.lowc_mitigated, 200, 0)
    assert table.loc["lowc", "ratio_ci_low"] == pytest.approx(r.ci_low)
    assert table.loc["lowc", "ratio_ci_high"] == pytest.approx(r.ci_high)


def test_a_named_uas_profile_replaces_the_sampled_ownship(tmp_path):
    done, run = run_cli(
        tmp_path, "scenario=safety_uncor", "scenario/own_profile=uas_small", *SMALL, "plot.enabled=false"
    )
    assert done.returncode == 0, done.stderr[-2000:]
    frame = pd.read_parquet(run / "results" / "encounters.parquet")
    assert np.allclose(frame.own_speed_tca_kt, 60.0) and np.allclose(frame.own_alt_tca_ft, 2000.0)
    assert frame.intruder_speed_tca_kt.std() > 5  # the intruders are still the model's
    assert "uas_small" in (run / ".hydra" / "config.yaml").read_text()
