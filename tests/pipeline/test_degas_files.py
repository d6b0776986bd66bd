"""DEGAS's per-encounter results files both ways: `daa-encounters degas-metrics` on DEGAS's public sample
gives DEGAS's ratios; every safety batch writes the three files DEGAS's RUN_metrics_code.m reads."""

import numpy as np
import pandas as pd
import pytest
import scipy.io

from tests.conftest import SHARED

SAMPLE = SHARED / "degas_sample"
FILES = [SAMPLE / n for n in ("results_nom.mat", "results_mit.mat", "weights.mat")]


def degas_ratio(metric, nominal, w):
    """computeMetric.m's point estimates: ratio and induced part."""
    ratio = (np.sum(metric * w) / np.sum(w)) / (np.sum(nominal * w) / np.sum(w))
    induced = np.sum(np.maximum(metric - nominal, 0) * w) / np.sum(nominal * w)
    return ratio, induced


def _row(m, name):
    return np.asarray(m["data"])[[str(np.asarray(f).ravel()[0]) for f in np.asarray(m["fields"]).ravel()].index(name)]


@pytest.fixture
def sample():
    if not SAMPLE.is_dir():
        pytest.skip("shared/degas_sample not present beside the checkout")
    return [scipy.io.loadmat(str(p)) for p in FILES]


def test_degas_metrics_gives_degas_ratios_on_its_sample(sample, tmp_path):
    from pipeline.encounters.cli import main

    assert main(["degas-metrics", *map(str, FILES), "--out", str(tmp_path), "--n-boot", "200"]) == 0
    table = pd.read_csv(tmp_path / "safety_metrics.csv").set_index("metric")
    nom, mit, w = sample[0], sample[1], np.asarray(sample[2]["weights"]).ravel()
    for ours, field in (("nmac", "nmac"), ("lowc", "wcv")):
        ratio, induced = degas_ratio(_row(mit, field), _row(nom, field), w)
        assert table.loc[ours, "ratio"] == pytest.approx(ratio, abs=1e-9)
        if ours == "nmac":
            assert table.loc["nmac_induced", "ratio"] == pytest.approx(induced, abs=1e-9)
    # the sample's published numbers (its README's formula, three decimals)
    assert round(table.loc["nmac", "ratio"], 3) == 0.127 and round(table.loc["nmac_induced", "ratio"], 3) == 0.023
    assert round(table.loc["lowc", "ratio"], 3) == 0.415
    assert table.loc["nmac", "encounters"] == 10_000 and (tmp_path / "safety_alerting.csv").is_file()


def _save(path, m):
    scipy.io.savemat(str(path), {k: v for k, v in m.items() if not k.startswith("__")})
    return path


def _drop_field(m):
    names = np.asarray(m["fields"]).ravel()
    keep = [i for i, f in enumerate(names) if str(np.asarray(f).ravel()[0]) != "wcv"]
    return {"fields": np.asarray(m["fields"])[keep], "data": np.asarray(m["data"])[keep]}


def _short(m):
    return {"fields": m["fields"], "data": np.asarray(m["data"])[:, :-1]}


def _ids(m):
    d = np.asarray(m["data"]).copy()
    d[0, [3, 4]] = d[0, [4, 3]]
    return {"fields": m["fields"], "data": d}


CASES = {
    "a field missing": (1, _drop_field, "results_mit.mat: field(s) wcv missing"),
    "other lengths": (1, _short, "results_mit.mat: 9999 encounters; expected 10000"),
    "NaN weight": (
        2,
        lambda m: {"weights": np.where(np.arange(10000) == 7, np.nan, np.asarray(m["weights"]).ravel())},
        "weights.mat: field weights",
    ),
    "negative weight": (2, lambda m: {"weights": -np.asarray(m["weights"])}, "weights.mat: field weights"),
    "encIds differ": (1, _ids, "results_mit.mat: field encId differs from"),
    "not a MATLAB file": (0, None, "results_nom.mat: cannot read it as a MATLAB file"),
}


@pytest.mark.parametrize("case", list(CASES))
def test_files_not_in_degas_format_are_one_line_exit_2_and_no_table(sample, tmp_path, capsys, case):
    from pipeline.encounters.cli import main

    which, edit, words = CASES[case]
    paths = []
    for i, (p, m) in enumerate(zip(FILES, sample)):
        out = tmp_path / p.name
        if i == which and edit is None:
            out.write_bytes(b"MATLAB? no")
        else:
            _save(out, edit(m) if i == which else m)
        paths.append(str(out))
    assert main(["degas-metrics", *paths, "--out", str(tmp_path / "tables")]) == 2
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert len(err) == 1 and words in err[0], err
    assert not (tmp_path / "tables").exists()


def test_every_batch_writes_degas_files_that_give_its_ratios(tmp_path_factory):
    """DEGAS's script reads nmac, wcv, hmd_ft, vmd_ft and the weights: read back with scipy, DEGAS's
    formula gives the batch's own ratios; the same batch writes the same bytes."""
    from tests.helpers import run_pipeline

    runs = [
        run_pipeline(
            tmp_path_factory, f"degas{i}", "scenario=safety_uncor", "scenario.n_encounters=200", "plot.enabled=false"
        )[0]
        for i in (0, 1)
    ]
    folder = runs[0] / "results" / "degas"
    nom, mit = (scipy.io.loadmat(str(folder / f)) for f in ("results_nom.mat", "results_mit.mat"))
    w = np.asarray(scipy.io.loadmat(str(folder / "weights.mat"))["weights"]).ravel()
    table = pd.read_csv(runs[0] / "tables" / "safety_metrics.csv").set_index("metric")
    for ours, field in (("nmac", "nmac"), ("lowc", "wcv")):
        ratio, _ = degas_ratio(_row(mit, field), _row(nom, field), w)
        assert table.loc[ours, "ratio"] == pytest.approx(ratio, abs=1e-12, nan_ok=True)
    frame = pd.read_parquet(runs[0] / "results" / "encounters.parquet")
    np.testing.assert_array_equal(_row(nom, "encId"), frame.encounter + 1)
    np.testing.assert_allclose(_row(mit, "hmd_ft"), frame.min_h_mitigated_ft)
    assert np.isnan(_row(nom, "tFirstManeuver")).all() and np.isfinite(_row(mit, "tFirstManeuver")).any()
    # SLoWC: positive exactly in the encounters with a LoWC of the same flight, and its table
    for tag in ("unmitigated", "mitigated"):
        assert ((frame[f"slowc_{tag}"] > 0) == frame[f"lowc_{tag}"]).all()
        assert frame[f"slowc_{tag}"].between(0, 100).all()
    sev = pd.read_csv(runs[0] / "tables" / "safety_slowc.csv").set_index("flight")
    assert sev.loc["mitigated", "slowc_mean"] < sev.loc["unmitigated", "slowc_mean"]
    for f in ("results_nom.mat", "results_mit.mat", "weights.mat"):
        assert (folder / f).read_bytes() == (runs[1] / "results" / "degas" / f).read_bytes()


def test_degas_example_experiment_sets_up_what_its_yaml_says():
    """Perfect surveillance, the non-cooperative 2,200 ft / 450 ft volume, turns only, the filters, R6."""
    from config.air import models as air_models
    from stages.safety import chain
    from tests.helpers import compose_config

    cfg = compose_config("experiment=safety_degas_example")
    assert cfg.surveillance.name == "perfect" and cfg.solver.name == "pilot_degas"
    assert list(cfg.solver.dimensions) == ["hdir"] and cfg.solver.altitude is None
    assert cfg.solver.alert_filter is not None and cfg.solver.by_alert_level
    corrective = chain.alerter(cfg).levels[cfg.solver.level - 1]
    assert corrective.dthr == pytest.approx(2200 * 0.3048) and corrective.zthr == pytest.approx(450 * 0.3048)
    assert air_models.alerter_of(cfg.detector, 1).levels[1].dthr != corrective.dthr  # not the cooperative volume
