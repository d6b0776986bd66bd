"""Sensor uncertainty mitigation against NASA DAIDALUS v2.0.4 (shared/oracle/daidalus_sum).

``--detector do365a_sum`` / ``do365b_sum`` on the 40 public pairs with standard deviations and on
H1_SUM.daa (every step, with and without hysteresis): every alert level equal, every band edge and
resolution within one band step with the same regions and preferred direction, every last time to
manoeuvre within the 0.5 s bisection.  The same comparison fails for the detector without SUM.
"""

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from conftest import SHARED

from config.air.models import alerter_of
from formats.daa import read_encounters
from models.air.wellclear import dwc as wellclear
from models.air.wellclear import uncertainty as su
from pipeline.replay import cli as replay
from pipeline.replay import inputs as replay_inputs
from pipeline.studies.sum_agreement import mismatches

SUM_DIR = SHARED / "oracle" / "daidalus_sum"


@pytest.fixture(scope="module")
def sum_dir():
    if not SUM_DIR.is_dir():
        pytest.skip("shared/oracle/daidalus_sum not present beside the checkout")
    return SUM_DIR


def _replay(src, out, detector, *extra):
    assert (
        replay.main(["daa", str(src), "--out", str(out), "--bands", "kinematic", "--detector", detector, *extra]) == 0
    )
    return (pd.read_csv(out / f) for f in ("alerts.csv", "bands.csv", "resolutions.csv"))


@pytest.mark.parametrize("detector,prefix", [("do365a_sum", "pairs_sum"), ("do365b_sum", "pairs_sum365b")])
def test_pairs_with_uncertainty_match_daidalus_sum(sum_dir, tmp_path, detector, prefix):
    alerts, bands, res = _replay(sum_dir / f"{prefix}_input.csv", tmp_path / detector, detector)
    ref = pd.read_csv(sum_dir / f"{prefix}_oracle.csv")
    assert mismatches(alerts, bands, res, ref, ["case_id"]) == ([], [], [], [])
    if detector == "do365b_sum":  # the non-cooperative alerter is exercised
        assert (alerts.alerter_id == "DWC_Non_Coop_SUM").sum() >= 5


@pytest.mark.parametrize("variant", ["nohyst", "conf"])
def test_h1_sum_every_step_matches_daidalus(sum_dir, tmp_path, variant):
    extra = ["--hysteresis"] if variant == "conf" else []
    alerts, bands, res = _replay(sum_dir / "scenarios" / "H1_SUM.daa", tmp_path / variant, "do365a_sum", *extra)
    ref = pd.read_csv(sum_dir / "scenarios" / f"H1_SUM_{variant}.csv")
    assert mismatches(alerts, bands, res, ref, ["time_s", "traffic"]) == ([], [], [], [])
    assert alerts.alert_level.max() >= 2


def test_the_comparison_fails_without_sum(sum_dir, tmp_path):
    """The detector without SUM on the same states: the check above finds what SUM changes."""
    alerts, bands, res = _replay(sum_dir / "pairs_sum_input.csv", tmp_path / "plain", "project")
    bad_alerts, bad_bands, bad_res, bad_last = mismatches(
        alerts, bands, res, pd.read_csv(sum_dir / "pairs_sum_oracle.csv"), ["case_id"]
    )
    assert len(bad_alerts) >= 5 and bad_bands and bad_res and bad_last


def test_zero_uncertainty_detects_as_wcv_taumod(oracle_dir):
    """WCV_TAUMOD_SUM with every sigma zero: the loss intervals of WCV_TAUMOD, bit for bit, on the public pairs."""
    enc = read_encounters(oracle_dir / "pairs_input.csv")
    s, v = enc.own[:, :3] - enc.intr[:, :3], enc.own[:, 3:] - enc.intr[:, 3:]
    alerter = alerter_of(replay_inputs.load_detector("do365a_sum"), 1)
    zero = su.pair_terms(alerter.sum, np.zeros((len(s), 4)), np.zeros((len(s), 4)))
    with_sum = su.alert_levels(s, v, alerter, zero)
    for k, th in enumerate(alerter.levels):
        t_in, t_out, conflict = wellclear.loss_interval(tuple(s.T), tuple(v.T), th, alerter.lookahead)
        assert np.array_equal(with_sum.conflict[k], conflict)
        assert np.array_equal(with_sum.time_in[k][conflict], t_in[conflict])
        assert np.array_equal(with_sum.time_out[k][conflict], t_out[conflict])
    # and some uncertainty changes them
    some = su.pair_terms(alerter.sum, np.full((len(s), 4), 30.0), np.zeros((len(s), 4)))
    assert not np.array_equal(su.alert_levels(s, v, alerter, some).time_in, with_sum.time_in)


def test_horizontal_sigma_is_the_largest_eigenvalue():
    rng = np.random.default_rng(4)
    for _ in range(50):
        x, y = rng.uniform(0.0, 3.0, 2)
        c = rng.uniform(-1.0, 1.0) * x * y
        want = math.sqrt(np.linalg.eigvalsh([[x * x, c], [c, y * y]]).max())
        got = su.horizontal_sigma(x, y, math.copysign(math.sqrt(abs(c)), c))
        assert got == pytest.approx(want, rel=1e-12)


BAD = [
    ("intr_s_EW_std_nmi", "-0.01", "a standard deviation >= 0"),
    ("own_vz_std_fpm", "nan", "a finite standard deviation"),
    ("intr_s_NS_std_nmi", "12", "at most 10 NM"),
    ("own_v_EW_std_kt", "600", "at most 500 kt"),
    ("intr_s_EN_std_nmi", "0.5", "positive semi-definite"),
]


@pytest.mark.parametrize("column,value,expected", BAD)
def test_bad_standard_deviations_are_one_line_and_nothing_is_written(
    sum_dir, tmp_path, capsys, column, value, expected
):
    df = pd.read_csv(sum_dir / "pairs_sum_input.csv")
    df[column] = df[column].astype(object)
    df.loc[3, column] = value
    src = tmp_path / "bad.csv"
    df.to_csv(src, index=False)
    out = tmp_path / "out"
    assert replay.main(["daa", str(src), "--out", str(out), "--detector", "do365a_sum"]) != 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and column in err[0] and "row 5" in err[0] and expected in err[0], err
    assert not out.exists()


def test_some_standard_deviation_columns_missing_is_an_error(sum_dir, tmp_path, capsys):
    df = pd.read_csv(sum_dir / "pairs_sum_input.csv").drop(columns=["own_vz_std_fpm"])
    src = tmp_path / "partial.csv"
    df.to_csv(src, index=False)
    assert replay.main(["daa", str(src), "--out", str(tmp_path / "o"), "--detector", "do365a_sum"]) != 0
    err = capsys.readouterr().err
    assert "own_vz_std_fpm" in err and not (tmp_path / "o").exists()


def test_unknown_detector_name_lists_the_options(sum_dir, tmp_path, capsys):
    assert (
        replay.main(["daa", str(sum_dir / "pairs_sum_input.csv"), "--out", str(tmp_path / "o"), "--detector", "do365c"])
        != 0
    )
    err = capsys.readouterr().err
    assert "do365a_sum" in err and "do365b_sum" in err


@pytest.mark.parametrize(
    "override,field",
    [
        ("detector.sum.h_pos_z_score=-1", "detector.sum.h_pos_z_score"),
        ("detector.sum.h_vel_z_distance_nmi=-2", "detector.sum.h_vel_z_distance_nmi"),
    ],
)
def test_bad_z_scores_name_the_field(override, field):
    from config.errors import ConfigError
    from pipeline.compose import project_config

    with pytest.raises(ConfigError, match=field.replace(".", r"\.")):
        project_config(["detector=do365a_sum", override])
    assert project_config(["detector=do365a_sum"]).detector.sum.h_pos_z_score == 1.5


DEV = Path(__file__).resolve().parents[1] / "data" / "daidalus_sum_dev"


@pytest.mark.parametrize("name,detector", [("dev_a", "do365a_sum"), ("dev_b", "do365b_sum")])
def test_seeded_development_pairs_match_daidalus(tmp_path, name, detector):
    """DAIDALUS on 787 pairs drawn here (tests/data/daidalus_sum_dev/README.md): every alert level and
    last time to manoeuvre, at least 99.5 % of band sets and resolutions (the known exceptions listed there)."""
    alerts, bands, res = _replay(DEV / f"{name}_input.csv", tmp_path / name, detector)
    ref = pd.read_csv(DEV / f"{name}_oracle.csv")
    bad_alerts, bad_bands, bad_res, bad_last = mismatches(alerts, bands, res, ref, ["case_id"])
    n = (ref.record == "res").sum()
    assert bad_alerts == [] and bad_last == []
    assert len(bad_bands) <= 0.005 * n and len(bad_res) <= 0.005 * n, (bad_bands, bad_res)
    assert set(bad_bands) <= {("D0013", "hdir")} and bad_res == []
    assert (ref[ref.record == "alert"].alert_level > 0).sum() > 100  # the set alerts, often
