"""DAA safety over the uncorrelated encounter model as a Hydra experiment: one job per batch, the
metrics over every batch under the sweep dir (experiment=safety_uncor, pipeline.studies.safety)."""

import os
import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from models.air.safety import metrics as sm
from stages.safety import metrics
from tests.conftest import ROOT
from tests.helpers import compose_config, run_cli

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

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


def test_the_study_gives_ratios_by_encounter_class_and_the_severity_distribution(sweep):
    """safety_by_class.csv: each class splits every encounter once (weighted shares sum to 1) and a
    class's ratios are its encounters' own (recomputed here from the batches' files)."""
    sweep, _ = sweep
    jobs = sorted(p for p in sweep.iterdir() if (p / "manifest.json").is_file())
    both = pd.concat([pd.read_parquet(j / "results" / "encounters.parquet") for j in jobs], ignore_index=True)
    table = pd.read_csv(sweep / "safety_by_class.csv")
    assert set(table["class"]) == {"intruder manoeuvre before TCA", "VMD at TCA (absolute)", "closure rate at TCA"}
    for _, part in table.groupby("class"):
        assert part.weighted_share.sum() == pytest.approx(1.0) and part.encounters.sum() == len(both)
    row = table[(table["class"] == "intruder manoeuvre before TCA") & (table.value == "yes")].iloc[0]
    sel = both[both.intruder_turn_before_tca | both.intruder_vertical_before_tca]
    w = sel.weight
    assert row.lowc_ratio == pytest.approx((w * sel.lowc_mitigated).sum() / (w * sel.lowc_unmitigated).sum())
    sev = pd.read_csv(sweep / "safety_slowc.csv")
    assert set(sev.flight) == {"unmitigated", "mitigated"} and (sev.slowc_mean.dropna().between(0, 100)).all()


def test_one_job_per_batch_and_the_metrics_over_all_of_them(sweep):
    sweep, done = sweep
    jobs = sorted(p for p in sweep.iterdir() if (p / "manifest.json").is_file())
    assert len(jobs) == 2
    frames = [pd.read_parquet(j / "results" / "encounters.parquet") for j in jobs]
    assert [f.batch.unique().tolist() for f in frames] == [[0], [1]]
    assert not frames[0].hmd_ft.equals(frames[1].hmd_ft)  # the batch index seeds its own stream
    table = pd.read_csv(sweep / "safety_metrics.csv")
    assert list(table.columns[:10]) == metrics.COLUMNS
    assert table.metric.tolist() == ["nmac", "nmac_unresolved", "nmac_induced", "lowc", "nmac_given_lowc"]
    assert table.what.iloc[0] == "NMAC (500 ft / 100 ft)"
    both = pd.concat(frames, ignore_index=True)
    w = both.weight
    nu, nm = both.nmac_unmitigated, both.nmac_mitigated
    flights = {
        "nmac": (nu, nm),
        "nmac_unresolved": (nu, nu & nm),
        "nmac_induced": (nu, ~nu & nm),
        "lowc": (both.lowc_unmitigated, both.lowc_mitigated),
    }
    for row in table[table.metric != "nmac_given_lowc"].itertuples():
        u, m = flights[row.metric]
        assert row.unmitigated == pytest.approx((w * u).sum() / w.sum())
        assert row.mitigated == pytest.approx((w * m).sum() / w.sum())
        assert row.unmitigated_ci_low <= row.unmitigated <= row.unmitigated_ci_high
        assert row.encounters == 80 and row.batches == 2
        assert row.ess_all == pytest.approx(w.sum() ** 2 / (w**2).sum())
        if (w * u).sum() > 0:
            assert row.ratio == pytest.approx((w * m).sum() / (w * u).sum())
            if row.events_mitigated:
                assert row.ratio_ci_low <= row.ratio <= row.ratio_ci_high
            else:  # no mitigated event: the zero-event bound over the effective sample size, said so
                wu = w[u]
                assert row.ratio_ci_high == pytest.approx(-np.log(0.025) / (wu.sum() ** 2 / (wu**2).sum()))
                assert row.interval.startswith("no mitigated event")
    r = table.set_index("metric").ratio
    if np.isfinite(r["nmac"]):
        assert r["nmac_unresolved"] + r["nmac_induced"] == pytest.approx(r["nmac"])
    alerting = pd.read_csv(sweep / "safety_alerting.csv")
    assert alerting.outcome.tolist() == ["timely", "early", "late or none", "unnecessary", "no alert, no LoWC"]
    assert alerting.encounters.sum() == 80
    sampling = pd.read_csv(sweep / "safety_sampling.csv")
    assert sampling["count"].iloc[0] >= 80 and "below 0 ft" in sampling.stage.iloc[1]
    for name in ("safety_metrics.md", "safety_metrics.tex", "safety_weight_check.csv", "safety_alerting.csv"):
        assert (sweep / name).stat().st_size > 0
    for name in (
        "safety_ratios.png",
        "safety_miss_distances.png",
        "safety_miss_distances_3d.png",
        "safety_alert_lead_time.png",
    ):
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
    sweep, _ = _multirun(tmp_path, *SMALL, "scenario.n_batches=1", "solver=pilot_bands", "solver.delay_s=0,30")
    table = pd.read_csv(sweep / "safety_metrics.csv")
    assert sorted(table["solver.delay_s"].unique().tolist()) == [0, 30]
    lowc = table[table.metric == "lowc"].set_index("solver.delay_s")
    assert lowc.unmitigated.nunique() == 1  # the same encounters, unmitigated alike
    assert lowc.loc[30, "mitigated"] >= lowc.loc[0, "mitigated"]  # a later manoeuvre cannot lose less well clear
    assert (sweep / "safety_ratios.png").is_file()


def _pairs(proposal, n, seed):
    """Encounters of the shipped config (no flights), as the weight check reads them."""
    from config.safety import models as safety_models
    from formats.encounter_model import read_model
    from models.air.safety import pairing as ep
    from stages.safety import chain, simulate

    cfg = compose_config("scenario=safety_uncor", f"scenario.pairing.proposal={proposal}", f"scenario.n_encounters={n}")
    prm = chain.batch_params(cfg)
    b = simulate.encounters(
        read_model(safety_models.intruder_source(cfg.scenario).path), prm, np.random.default_rng(seed)
    )
    e, k = b.enc, prm.pairing.tca
    v1 = np.sqrt(np.maximum(e.own.tas[k] ** 2 - e.own.vs[k] ** 2, 0.01))
    v2 = np.sqrt(np.maximum(e.intruder.tas[k] ** 2 - e.intruder.vs[k] ** 2, 0.01))
    flux = ep.vrel_norm(v1, v2, e.intruder.vs[k] - e.own.vs[k])
    return pd.DataFrame(simulate.draw_columns(b, k)), cfg, prm, flux


def test_the_weight_check_passes_with_the_weights_and_fails_with_a_factor_dropped():
    """Importance-sampled encounters of the shipped config against the nominal proposal's (unit
    weights): the distributions agree; without the VMD acceptance or the flux factor they do not."""
    from models import units as u
    from models.air.safety import pairing as ep

    imp, cfg, prm, flux = _pairs("importance", 6000, 11)
    nom, *_ = _pairs("nominal", 6000, 12)
    assert (nom.weight == 1).all() and imp.weight.std() > 0
    he, ve = cfg.scenario.pairing.hmd.edges_ft, cfg.scenario.pairing.vmd.edges_ft
    good = metrics.weight_check(imp, nom, 200, 0, he, ve)
    assert good.agrees.all(), good.to_string()
    assert len(good) == 7 and good.ess_importance.iloc[0] < 0.6 * len(imp)  # the weights cost samples
    no_vmd = imp.assign(weight=imp.weight * ep.vmd_acceptance(prm.pairing, imp.vmd_ft.to_numpy() * u.FT))
    bad = metrics.weight_check(no_vmd, nom, 200, 0, he, ve).set_index("check")
    assert not bad.loc["mean |VMD| at TCA [ft]", "agrees"]
    no_flux = metrics.weight_check(imp.assign(weight=imp.weight / flux), nom, 200, 0, he, ve).set_index("check")
    assert not no_flux.loc["mean relative speed at TCA [kt]", "agrees"]


@pytest.mark.parametrize(
    "override,words",
    [
        ("scenario.pairing.hmd.proportions=[1,1,0,1,1,1]", "scenario.pairing.hmd.proportions"),
        ("scenario.pairing.vmd.edges_ft=[-900,-450,-100,0,100,450,1500]", "scenario.pairing.vmd.edges_ft"),
        ("scenario.pairing.proposal=uniform", "scenario.pairing.proposal"),
        ("scenario.pairing.min_start_horizontal_nmi=1000", "scenario.pairing.min_start_horizontal_nmi"),
        ("scenario.nmac_horizontal_ft=1e300", "scenario.nmac_horizontal_ft"),
        ("scenario.track_limits.max_climb_fpm=1e300", "scenario.track_limits.max_climb_fpm"),
        ("scenario.altitude_layers_ft=[500,1200,3000,18000]", "scenario.altitude_layers_ft"),
        ("scenario.geographic_domain=0", "scenario.geographic_domain"),
        ("scenario.conditioning=latest", "scenario.conditioning"),
        ("solver.prob_turn=[[1.0,1.0],[1.0,1.0]]", "solver.prob_turn"),
        ("solver.coordination_delay_k=-1", "solver.coordination_delay_k"),
        ("solver.dimensions=[hdir,vs,alt]", "solver.dimensions"),
        ("solver.dimensions=[hdir,vs] solver.vs_margin_fpm=300", "solver.altitude"),
        ("solver.vs_margin_fpm=300", "solver.vs_margin_fpm"),  # no vs dimension: it cannot act
        ("solver.by_alert_level=false", "solver.dimensions"),
        ("solver=pilot_bands solver.delay_s=-1", "solver.delay_s"),
        ("scenario/intruder_equipage=tcas2 solver=pilot_bands", "scenario.intruder_equipage"),
        ("scenario/intruder_equipage=tcas2 scenario.intruder_equipage.tcas.lookahead_s=-1", "lookahead_s"),
        ("scenario.n_encounters=900000", "scenario.n_encounters"),
        ("scenario.pairing.tca_s=178", "scenario.pairing.tca_s"),
        ("scenario.intruder_model=nowhere.txt", "scenario.intruder_model"),
        ("+scenario.n_encouters=5", "n_encouters"),
        ("vehicle=b788", "vehicle"),  # the safety kind has no vehicle: refused, not ignored
        ("detector.alerting_hysteresis=true", "detector.alerting_hysteresis"),  # not flown here: refused
        ("solver.bands.turn_rate_deg_s=1e-300", "solver.bands.turn_rate_deg_s"),
        ("solver.bands.step_vs_fpm=1e-9", "solver.bands.step_vs_fpm"),  # a 43 TiB band grid
        ("solver.bands.step_hdir_deg=1e-9", "solver.bands.step_hdir_deg"),
        ("solver.bands.max_vs_fpm=1e300", "solver.bands.max_vs_fpm"),
        ("surveillance=radar surveillance.field_of_regard_az_deg=400", "surveillance"),
        ("scenario.ownship.turn_rate_deg_s=0", "scenario.ownship.turn_rate_deg_s"),  # cannot fly its bands
        ("scenario.ownship.vertical_accel_g=-0.1", "scenario.ownship.vertical_accel_g"),
        ("scenario.ownship.max_climb_fpm=1e300", "scenario.ownship.max_climb_fpm"),
        # the ownship's own model and dynamics
        ("scenario.ownship.model=nowhere.txt", "scenario.ownship.model"),
        ("scenario.ownship.altitude_layers_ft=[500,1200,3000,5000,18000]", "scenario.ownship.altitude_layers_ft"),
        (
            "scenario/ownship=male scenario.ownship.altitude_layers_ft=[500,1200,3000]",
            "scenario.ownship.altitude_layers_ft",
        ),
        ("scenario/ownship=male scenario/own_profile=uas_small", "scenario.ownship.model"),
        (
            "scenario/ownship=male scenario.ownship.max_bank_deg=25",
            "scenario.ownship.max_speed_kt",
        ),  # 2.5 deg/s at 250 kt
        ("scenario/own_profile=uas_medium scenario.ownship.max_bank_deg=5", "scenario.own_profile.speed_kt"),
        ("scenario.ownship.min_speed_kt=200 scenario.ownship.max_speed_kt=150", "scenario.ownship.max_speed_kt"),
        ("scenario.ownship.max_bank_deg=0", "scenario.ownship.max_bank_deg"),
        # the intruders' model
        ("scenario.intruder_model=uncor_1200code_v1 scenario.altitude_layers_ft=[1,2]", "scenario.altitude_layers_ft"),
        ("scenario.intruder_model=male_uncor scenario.altitude_layers_ft=[50,500]", "scenario.altitude_layers_ft"),
    ],
)
def test_a_bad_safety_value_is_one_line_naming_it(override, words):
    from config.errors import UserError

    with pytest.raises(UserError) as err:
        compose_config("scenario=safety_uncor", *override.split())
    assert words in str(err.value) and "\n" not in str(err.value).strip()


def test_a_bad_safety_config_on_the_command_line_is_one_line_and_no_run(tmp_path):
    done, run = run_cli(tmp_path, "scenario=safety_uncor", "scenario.batch=3")
    assert done.returncode == 2, done.stderr[-2000:]
    lines = [ln for ln in done.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1 and "scenario.batch" in lines[0], done.stderr[-2000:]
    assert not (run / "manifest.json").exists()


def test_ratio_estimates_of_the_table_match_the_model_function(sweep):
    """The sweep's table is models.air.safety.metrics over the concatenated batches, bootstrap included."""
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


def test_the_study_refuses_an_edited_or_missing_job_and_reports_a_partial_one_only_when_asked(sweep, tmp_path, capsys):
    """An encounter file edited after its job (the manifest's SHA-256 differs) or a job without a
    manifest is one line and no table; ``--allow-partial`` reports the batches there are, named."""
    import shutil

    from pipeline.studies import safety as safety_study

    src, _ = sweep
    edited = tmp_path / "edited"
    shutil.copytree(src, edited)
    for f in edited.glob("safety_*"):
        f.unlink()
    job = next(p for p in edited.iterdir() if p.name.startswith("0_"))
    frame = pd.read_parquet(job / "results" / "encounters.parquet")
    frame.assign(lowc_mitigated=False).to_parquet(job / "results" / "encounters.parquet")
    assert safety_study.main([str(edited)]) == 2
    err = capsys.readouterr().err
    assert "encounters.parquet" in err and "SHA-256" in err and len(err.strip().splitlines()) == 1
    assert not (edited / "safety_metrics.csv").exists()

    partial = tmp_path / "partial"
    shutil.copytree(src, partial)
    for f in partial.glob("safety_*"):
        f.unlink()
    job = next(p for p in partial.iterdir() if p.name.startswith("1_"))
    (job / "manifest.json").unlink()
    assert safety_study.main([str(partial)]) == 2
    assert "failed or unfinished" in capsys.readouterr().err
    assert not (partial / "safety_metrics.csv").exists()
    assert safety_study.main([str(partial), "--allow-partial"]) == 0
    table = pd.read_csv(partial / "safety_metrics.csv")
    assert (table.batches_in.astype(str) == "0").all() and (table.encounters == 40).all()


def _rehash(job, rel):
    """A file the job's manifest vouches for, rewritten and hashed again (a bug's or a hand's)."""
    import hashlib
    import json

    m = json.loads((job / "manifest.json").read_text())
    m["inputs" if rel in m.get("inputs", {}) else "files"][rel] = hashlib.sha256((job / rel).read_bytes()).hexdigest()
    (job / "manifest.json").write_text(json.dumps(m))


def _frame_edit(edit):
    def apply(job):
        f = job / "results" / "encounters.parquet"
        edit(pd.read_parquet(f)).to_parquet(f)
        _rehash(job, "results/encounters.parquet")

    return apply


def _write(rel, data, rehash=True):
    def apply(job):
        (job / rel).write_bytes(data)
        if rehash:
            _rehash(job, rel)

    return apply


def _nan_weight(f):
    f.loc[0, "weight"] = float("nan")
    return f


def _huge_weight(f):
    f.loc[0, "weight"] = 1e300
    return f


def _nmac_without_lowc(f):
    f.loc[0, "nmac_unmitigated"] = True
    f.loc[0, "lowc_unmitigated"] = False
    return f


def _another_seed(job):
    import yaml

    cfg = yaml.safe_load((job / "config_resolved.yaml").read_text())
    cfg["scenario"]["seed"] = 7
    (job / "config_resolved.yaml").write_text(yaml.safe_dump(cfg))
    _rehash(job, "config_resolved.yaml")


STUDY_INPUTS = {
    "one weight of 1e300": (_frame_edit(_huge_weight), "has a weight of 1e+300"),
    "all weights zero": (_frame_edit(lambda f: f.assign(weight=0.0)), "row 0 has weight 0.0"),
    "a job run with another config": (_another_seed, "run with scenario.seed=7 against 0"),
    "no weight column": (_frame_edit(lambda f: f.drop(columns=["weight"])), "lacks the columns ['weight']"),
    "NaN weight": (_frame_edit(_nan_weight), "has weight nan"),
    "outcomes as integers": (
        _frame_edit(lambda f: f.assign(nmac_mitigated=f.nmac_mitigated.astype(int) * 3)),
        "nmac_mitigated holds int64",
    ),
    "zero-byte parquet": (_write("results/encounters.parquet", b""), "cannot read it"),
    "truncated parquet": (_write("results/encounters.parquet", b"PAR1" + b"\0" * 64), "cannot read it"),
    "empty sampling table": (_write("tables/safety_sampling.csv", b""), "cannot read it"),
    "garbage config": (_write("config_resolved.yaml", b"{{{: [\n"), "config_resolved.yaml: cannot read it"),
    "garbage overrides": (_write(".hydra/overrides.yaml", b"{{{: [\n"), "overrides.yaml: cannot read"),
    # the overrides group and label the jobs: edited, two importance batches made a passing weight check
    "edited overrides": (
        _write(".hydra/overrides.yaml", b"- scenario.pairing.proposal=nominal\n", rehash=False),
        "overrides.yaml: differs from the SHA-256",
    ),
    "an NMAC without LoWC": (_frame_edit(_nmac_without_lowc), "has an NMAC without a loss of well clear"),
}


@pytest.mark.parametrize("case", list(STUDY_INPUTS))
def test_the_study_reads_what_a_manifest_vouches_for_with_care(sweep, tmp_path, capsys, case):
    """Files a manifest vouches for but that a bug or a hand wrote badly (and hashed again): one line
    naming the file, status 2, no table — they used to be tracebacks (or a NaN-weighted ratio)."""
    import shutil

    from pipeline.studies import safety as safety_study

    edit, words = STUDY_INPUTS[case]
    copy = tmp_path / "copy"
    shutil.copytree(sweep[0], copy)
    for f in copy.glob("safety_*"):
        f.unlink()
    edit(next(p for p in copy.iterdir() if p.name.startswith("0_")))
    assert safety_study.main([str(copy)]) == 2
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert len(err) == 1 and err[0].startswith("error: ") and words in err[0], err
    assert not (copy / "safety_metrics.csv").exists()


@pytest.mark.parametrize(
    "overrides,words",
    [
        (
            ["scenario.intruder_model=uncor_1200code_v1"],
            "scenario.geographic_domain: got 1; expected null: uncor_1200code_v1 has no variable G",
        ),
        (["scenario.intruder_model=uncor_1200only_fwse_v1p2", "scenario.geographic_domain=6"], "1 to 5 of"),
        (
            ["scenario.intruder_model={male}", "scenario.altitude_layers_ft=[500,1200,3000,5000,18000]"],
            "scenario.airspace_class: got 4; expected null: A of",
        ),  # a user's file: held, but A depends on L
        (
            ["scenario.intruder_model={male}", "scenario.altitude_layers_ft=[0,1,2]"],
            "scenario.altitude_layers_ft: got 3 edges; expected 5",
        ),
        (
            ["scenario.geographic_domain=7"],
            "scenario.geographic_domain: got 7; expected null or a 1-based category 1 to 4",
        ),
        (["scenario.intruder_model={broken}", "scenario.altitude_layers_ft=[0,1]"], "scenario.intruder_model: "),
    ],
)
def test_what_only_the_model_file_tells_is_one_line_before_anything_is_written(tmp_path, overrides, words):
    from config.errors import UserError
    from encounter_models import path_of
    from pipeline import run as pipeline_run

    male = tmp_path / "my_model.txt"
    male.write_text(path_of("male_uncor").read_text())
    broken = tmp_path / "broken.txt"
    broken.write_text("# labels_initial\n")
    cfg = compose_config(
        "scenario=safety_uncor", "scenario.n_encounters=20", *(o.format(male=male, broken=broken) for o in overrides)
    )
    with pytest.raises(UserError) as err:
        pipeline_run.run(cfg, tmp_path / "run")
    assert words in str(err.value) and "\n" not in str(err.value), err.value
    assert not (tmp_path / "run" / "results").exists()


def test_a_batch_flies_the_ownship_within_its_performance_and_names_it(tmp_path_factory):
    """Every encounter's mitigated ownship turns at most at its 3 deg/s and changes vertical speed at
    most at 0.25 g (the bands'); set apart (2 deg/s), the limit moves and the row says so; the first
    manoeuvres are of the documented kinds, turns among them near R6's preference (0.4) when the
    choice does not weigh the options' alert levels (solver.by_alert_level=false)."""
    from tests.helpers import run_pipeline

    shares = {}
    edges = (
        "solver.by_alert_level=false",
        "solver.dimensions=[hdir,vs]",
        "solver.altitude=null",
        "solver.vs_margin_fpm=300",
    )
    for rate in (None, 2.0):
        extra = edges if rate is None else (f"scenario.ownship.turn_rate_deg_s={rate}",)
        run, _ = run_pipeline(
            tmp_path_factory, "own", "scenario=safety_uncor", "scenario.n_encounters=300", "plot.enabled=false", *extra
        )
        frame = pd.read_parquet(run / "results" / "encounters.parquet")
        limit = 3.0 if rate is None else rate
        assert (frame.own_max_turn_rate_mitigated_deg_s <= limit + 1e-6).all()
        assert frame.own_max_turn_rate_mitigated_deg_s.max() > limit - 0.01  # the limit is reached, not idle
        assert (frame.own_max_vertical_accel_mitigated_g <= 0.25 + 1e-6).all()
        assert set(frame.first_manoeuvre) <= {"none", "turn_left", "turn_right", "climb", "descend", "speed"}
        acted = frame[frame.first_manoeuvre != "none"]
        shares[rate] = acted.first_manoeuvre.str.startswith("turn").mean()
        table = pd.read_csv(run / "tables" / "safety_metrics.csv")
        named = "manned" if rate is None else "manned (flown apart from its bands: turn_rate_deg_s=2)"
        assert (table.ownship == named).all()
        labels = table[["intruder_model", "conditioning", "pilot", "surveillance"]].drop_duplicates()
        assert labels.values.tolist() == [["uncor_1200code_v2p1", "current", "pilot_degas", "perfect"]]
    assert 0.25 <= shares[None] <= 0.6, shares


@pytest.mark.slow
def test_a_uas_ownship_flies_its_own_model_and_r6_reads_its_limits(tmp_path_factory):
    """The issue's command: a MALE ownship against the ADS-B-trained FWSE intruders.  The ownship's
    track is drawn from its own model (its speeds, its layers), every mitigated manoeuvre stays within
    its limits, the rows name both models, and R6's probTurn reads the ownship's maximum rates: a
    LEPR (500 ft/min at most, row <= 1000 ft/min) prefers a turn with 0.65, a MALE (4500 ft/min) with 0.4:
    the shares of first manoeuvres that are turns when the choice does not weigh alert levels."""
    from tests.helpers import run_pipeline

    shares = {}
    edges = (
        "solver.by_alert_level=false",
        "solver.dimensions=[hdir,vs]",
        "solver.altitude=null",
        "solver.vs_margin_fpm=300",
    )
    for own, lo, hi in (("male", 50.0, 250.0), ("lepr", 40.0, 100.0)):
        run, _ = run_pipeline(
            tmp_path_factory,
            own,
            "scenario=safety_uncor",
            f"scenario/ownship={own}",
            "scenario.intruder_model=uncor_1200only_fwse_v1p2",
            "scenario.n_encounters=400",
            "plot.enabled=false",
            *edges,
        )
        frame = pd.read_parquet(run / "results" / "encounters.parquet")
        assert frame.own_speed_tca_kt.between(lo - 1e-6, hi + 1e-6).all()
        assert frame.intruder_alt_tca_ft.max() > 0 and frame.intruder_layer.isin([1, 2, 3, 4]).all()
        assert (frame.own_max_turn_rate_mitigated_deg_s <= 3.0 + 1e-6).all()
        assert (frame.own_max_vertical_accel_mitigated_g <= 0.25 + 1e-6).all()
        acted = frame[frame.first_manoeuvre != "none"]
        shares[own] = acted.first_manoeuvre.str.startswith("turn").mean()
        table = pd.read_csv(run / "tables" / "safety_metrics.csv")
        assert (table.ownship == f"{own} [{own}_uncor]").all()
        assert (table.intruder_model == "uncor_1200only_fwse_v1p2").all()
    assert 0.25 <= shares["male"] <= 0.55 and 0.5 <= shares["lepr"] <= 0.8, shares
