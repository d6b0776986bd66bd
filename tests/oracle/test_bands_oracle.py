"""Guidance bands and resolutions against NASA DAIDALUS v2.0.4 (shared/oracle/daidalus).

Every band interval edge within one step of DAIDALUS and the same regions;
resolutions within one step, the same preferred direction and recovery flags.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from omegaconf import OmegaConf

from pipeline.replay import cli as replay
from pipeline.studies.sum_agreement import mismatches

STEP = {"hdir": 1.0, "hs": 5.0, "vs": 100.0, "alt": 100.0}


def _replay(tmp_path, src, mode):
    out = tmp_path / f"{src.stem}_{mode}"
    assert replay.main(["daa", str(src), "--out", str(out), "--bands", mode]) == 0
    return pd.read_csv(out / "bands.csv"), pd.read_csv(out / "resolutions.csv")


def _angle_diff(a, b, dim):
    d = np.abs(np.asarray(a, float) - np.asarray(b, float))
    return np.minimum(d, 360.0 - d) if dim == "hdir" else d


def _check_bands(ours, ref, case_ids):
    for cid in case_ids:
        for dim in STEP:
            a = ours[(ours.case_id == cid) & (ours.dimension == dim)]
            b = ref[(ref.case_id == cid) & (ref.dimension == dim)]
            assert list(a.region) == list(b.region), f"{cid} {dim}: regions {list(a.region)} vs {list(b.region)}"
            for col in ("low", "up"):
                assert (np.abs(a[col].values - b[col].values) <= STEP[dim] * 1.0001).all(), f"{cid} {dim} {col}"


def _check_resolutions(ours, ref, raw_cols=False):
    assert list(ours.case_id) == list(ref.case_id) and list(ours.dimension) == list(ref.dimension)
    up, low = (
        ("raw_resolution_up_or_right", "raw_resolution_down_or_left")
        if raw_cols
        else ("resolution_up_or_right", "resolution_down_or_left")
    )
    for col in (up, low):
        a, b = ours[col].to_numpy(float), ref[col].to_numpy(float)
        assert np.array_equal(np.isnan(a), np.isnan(b)), col
        assert np.array_equal(np.isposinf(a), np.isposinf(b)) and np.array_equal(np.isneginf(a), np.isneginf(b))
        fin = np.isfinite(b)
        for dim in STEP:
            sel = fin & (ours.dimension.values == dim)
            assert (_angle_diff(a[sel], b[sel], dim) <= STEP[dim] * 1.0001).all(), f"{col} {dim}"
    for col in (
        "preferred_up_or_right",
        "ownship_region",
        "recovery_computed",
        "recovery_saturated",
        "alert_level_all_traffic",
        "in_corrective_conflict",
    ):
        bad = ours.case_id[ours[col].values != ref[col].values].tolist()
        assert not bad, f"{col} differs on {bad[:5]}"


@pytest.mark.parametrize("mode", ["kinematic", "instantaneous"])
def test_public_pairs_bands_match_daidalus(oracle_dir, tmp_path, mode):
    ours_b, ours_r = _replay(tmp_path, oracle_dir / "pairs_input.csv", mode)
    ref_b = pd.read_csv(oracle_dir / f"pairs_bands_{mode}.csv")
    ref_r = pd.read_csv(oracle_dir / f"pairs_resolutions_{mode}.csv")
    _check_bands(ours_b, ref_b, ref_r.case_id.unique())
    _check_resolutions(ours_r, ref_r)
    # recovery time within the 0.5 s bisection, the same number of cylinder reductions
    rec = ref_r.recovery_computed == 1
    assert np.allclose(ours_r.time_to_recovery_s[rec], ref_r.time_to_recovery_s[rec], atol=0.5)
    assert (ours_r.recovery_n_factor.values == ref_r.recovery_n_factor.values).all()


def _scenario(oracle_dir, tmp_path, name, prefix, variant):
    """(our bands, our resolutions, DAIDALUS' bands, DAIDALUS' resolutions) of one scenario file and oracle
    variant (``conf``: replayed with --hysteresis), our case ids numbered by step as the oracle's."""
    out = tmp_path / variant
    extra = ["--hysteresis"] if variant == "conf" else []
    src = oracle_dir / "scenarios" / name
    assert replay.main(["daa", str(src), "--out", str(out), "--bands", "kinematic", *extra]) == 0
    ours_b, ours_r = pd.read_csv(out / "bands.csv"), pd.read_csv(out / "resolutions.csv")
    ref_b = pd.read_csv(oracle_dir / f"{prefix}_bands_{variant}.csv")
    ref_r = pd.read_csv(oracle_dir / f"{prefix}_resolutions_{variant}.csv")
    ref_b = ref_b[ref_b.case_id.str.startswith(name + "#")]
    ref_r = ref_r[ref_r.case_id.str.startswith(name + "#")].reset_index(drop=True)
    ours_b = ours_b.assign(case_id=[f"{name}#{k}" for k in pd.factorize(ours_b.time_s)[0]])
    ours_r = ours_r.assign(case_id=[f"{name}#{k}" for k in pd.factorize(ours_r.time_s)[0]])
    return ours_b, ours_r, ref_b, ref_r


@pytest.mark.parametrize("name,prefix", [("H1.daa", "scenarios"), ("C1_0_120.daa", "scenarios"), ("H1_W.daa", "wind")])
def test_scenario_bands_every_step_match_daidalus_nohyst(oracle_dir, tmp_path, name, prefix):
    """Every step of the public scenarios; H1_W.daa with wind: heading / airspeed bands (air frame)."""
    ours_b, ours_r, ref_b, ref_r = _scenario(oracle_dir, tmp_path, name, prefix, "nohyst")
    _check_bands(ours_b, ref_b, ref_r.case_id.unique())
    _check_resolutions(ours_r, ref_r, raw_cols=True)
    # the ownship's own values as DAIDALUS prints them: a northbound track is 0, never 360
    assert np.allclose(ours_r.ownship_value, ref_r.ownship_value, rtol=0, atol=1e-5)
    assert (ours_r.ownship_value[ours_r.dimension == "hdir"] < 360.0).all()


@pytest.mark.parametrize("name,prefix", [("H1.daa", "scenarios"), ("C1_0_120.daa", "scenarios"), ("H1_W.daa", "wind")])
def test_scenario_bands_with_hysteresis_match_daidalus_conf(oracle_dir, tmp_path, name, prefix):
    """``--hysteresis``: bands M-of-N, bands persistence and resolution / preferred-direction hysteresis on
    every step, the persistent resolution_* and the raw_resolution_* as DAIDALUS with its configuration."""
    ours_b, ours_r, ref_b, ref_r = _scenario(oracle_dir, tmp_path, name, prefix, "conf")
    _check_bands(ours_b, ref_b, ref_r.case_id.unique())
    _check_resolutions(ours_r, ref_r)
    _check_resolutions(ours_r, ref_r, raw_cols=True)
    # the filter matters on these files: without it some steps' bands differ from DAIDALUS' conf output
    nohyst = pd.read_csv(oracle_dir / f"{prefix}_bands_nohyst.csv")
    nohyst = nohyst[nohyst.case_id.str.startswith(name + "#")]
    sizes = lambda f: f.groupby(["case_id", "dimension"]).size()  # noqa: E731
    assert (sizes(nohyst).reindex(sizes(ref_b).index) != sizes(ref_b)).any()


def test_tcas_levels_match_daidalus(oracle_dir, tmp_path):
    out = tmp_path / "tcas"
    assert replay.main(["daa", str(oracle_dir / "pairs_input.csv"), "--out", str(out), "--detector", "tcas2"]) == 0
    ours = pd.read_csv(out / "alerts.csv")
    ref = pd.read_csv(oracle_dir / "tcas3d_pairs_alerts.csv")
    assert list(ours.case_id) == list(ref.case_id)
    assert (ours.alert_level.values == ref.alert_level.values).all()
    assert (ours.L1_violation_now.values == ref.L1_violation_now.values).all()
    assert (ours.L2_violation_now.values == ref.L2_violation_now.values).all()
    # every RA row names the advisory the logic would issue
    assert (ours.ra.fillna("").astype(str).str.len()[ours.alert_level == 2] > 0).all()


def test_ownship_only_steps_get_all_none_bands(oracle_dir, tmp_path):
    """A step with the ownship alone: DAIDALUS writes its bands, every dimension one NONE interval over
    the whole range; the other steps are unchanged."""
    src = (oracle_dir / "scenarios" / "H1.daa").read_text().splitlines()
    blocks = {}
    for line in src[2:]:
        if line.strip():
            blocks.setdefault(line.split(",")[-1].strip(), []).append(line)
    lines = src[:2]
    for k, rows in enumerate(blocks.values()):
        lines += rows[:1] if k < 3 else rows  # the first three steps without the intruder
    f = tmp_path / "lone.daa"
    f.write_text("\n".join(lines) + "\n")
    b, r = _replay(tmp_path, f, "kinematic")
    full_b, full_r = _replay(tmp_path / "full", oracle_dir / "scenarios" / "H1.daa", "kinematic")
    lone = b[b.time_s < 3]
    assert len(lone) == 12 and (lone.region == "NONE").all()
    assert (lone.groupby(["time_s", "dimension"]).size() == 1).all()
    assert np.allclose(lone[lone.dimension == "hdir"][["low", "up"]].to_numpy(), [[0.0, 360.0]] * 3)
    assert r[r.time_s < 3].resolution_up_or_right.isna().all()
    later = b[b.time_s >= 3].reset_index(drop=True)
    ref = full_b[full_b.time_s >= 3].reset_index(drop=True)
    assert later.drop(columns="case_id").equals(ref.drop(columns="case_id"))


DEV = Path(__file__).resolve().parents[1] / "data" / "daidalus_dev"
CONFLICT_COLS = [f"L{k}_time_{s}_s" for k in (1, 2, 3) for s in ("in", "out")] + ["time_to_corrective_volume_s"]
RECOVERY_COLS = ["recovery_computed", "recovery_saturated", "time_to_recovery_s", "recovery_n_factor"]


def _dev_replay(tmp_path, *extra):
    out = tmp_path / "dev"
    assert replay.main(["daa", str(DEV / "pairs_input.csv"), "--out", str(out), "--bands", "kinematic", *extra]) == 0
    return (pd.read_csv(out / f) for f in ("alerts.csv", "bands.csv", "resolutions.csv"))


def _same(ours, ref, cols):
    """Columns equal within 1e-5 (the six printed decimals), sentinels in the same places."""
    for c in cols:
        a, b = ours[c].to_numpy(float), ref[c].to_numpy(float)
        assert np.array_equal(np.isnan(a), np.isnan(b)) and np.array_equal(np.isinf(a), np.isinf(b)), c
        fin = np.isfinite(b)
        assert np.array_equal(a[~fin], b[~fin], equal_nan=True) and np.abs(a[fin] - b[fin]).max(initial=0) <= 1e-5, c


def test_development_pairs_match_daidalus_on_the_grid(tmp_path):
    """DAIDALUS Java on 400 pairs drawn here (tests/data/daidalus_dev/README.md), DO_365A_no_SUM: every alert
    level, conflict interval and last time; every band edge and resolution on DAIDALUS' own grid value (a
    hundredth of a step, not the oracle's one step); the recovery information.  30 of the pairs had altitude
    bands one step off when the level-out's acceleration samples were tested over a step instead of at
    their instant."""
    alerts, bands, res = _dev_replay(tmp_path)
    ref = pd.read_csv(DEV / "pairs_oracle.csv")
    assert mismatches(alerts, bands, res, ref, ["case_id"], steps=0.01) == ([], [], [], [])
    _same(alerts, ref[ref.record == "alert"].reset_index(drop=True), CONFLICT_COLS)
    _same(res, ref[ref.record == "res"].reset_index(drop=True), RECOVERY_COLS)
    assert (ref[ref.record == "alert"].alert_level > 0).sum() > 100 and (ref.recovery_computed == 1).sum() > 50


def test_development_comparison_finds_a_changed_climb_rate(tmp_path):
    """The comparison above on a solver whose level-out climbs at 600 fpm instead of 500: altitude bands differ."""
    conf = OmegaConf.load(Path(__file__).resolve().parents[2] / "conf" / "bands" / "do365a.yaml")
    conf.vertical_rate_fpm = 600.0
    OmegaConf.save(conf, tmp_path / "solver.yaml")
    alerts, bands, res = _dev_replay(tmp_path, "--solver", str(tmp_path / "solver.yaml"))
    _, bad_bands, _, _ = mismatches(alerts, bands, res, pd.read_csv(DEV / "pairs_oracle.csv"), ["case_id"], steps=0.01)
    assert len(bad_bands) >= 20 and {dim for _, dim in bad_bands} == {"alt"}
