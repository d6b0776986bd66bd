"""DWC alerting against NASA DAIDALUS v2.0.4 (shared/oracle/daidalus), no hysteresis."""

import numpy as np
import pandas as pd
import pytest

from pipeline.replay import cli as replay

TIME_COLS = [f"L{k}_{w}" for k in (1, 2, 3) for w in ("time_in_s", "time_out_s")] + ["time_to_corrective_volume_s"]
FLAG_COLS = ["alert_level", "wcv_violation"] + [f"L{k}_{w}" for k in (1, 2, 3) for w in ("conflict", "violation_now")]
GEOM_COLS = [
    "hsep_nmi",
    "vsep_ft",
    "hclosure_kt",
    "vclosure_fpm",
    "hmd_lookahead_nmi",
    "vmd_lookahead_ft",
    "tcpa_s",
    "dcpa_nmi",
    "tcoa_s",
    "taumod_s",
]
STATE_COLS = [f"{p}_{c}" for p in ("own", "intr") for c in ("sx_nmi", "sy_nmi", "sz_ft", "vx_kt", "vy_kt", "vz_fpm")]
LAST_COLS = [f"last_time_to_maneuver_{d}_s" for d in ("hdir", "hs", "vs", "alt")]


def _replay(tmp_path, src):
    out = tmp_path / src.stem
    assert replay.main(["daa", str(src), "--out", str(out)]) == 0
    return pd.read_csv(out / "alerts.csv")


def _same_sentinels(a, b):
    """inf/-inf/NaN in the same places."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    assert np.array_equal(np.isposinf(a), np.isposinf(b))
    assert np.array_equal(np.isneginf(a), np.isneginf(b))
    assert np.array_equal(np.isnan(a), np.isnan(b))
    fin = np.isfinite(a)
    return a[fin], b[fin]


def _check(ours: pd.DataFrame, ref: pd.DataFrame, time_tol=0.01, geom_tol=1e-5, last_tol=0.5):
    assert list(ours.case_id) == list(ref.case_id)
    for c in LAST_COLS:  # +inf no conflict, -inf too late; otherwise within the 0.5 s bisection
        a, b = _same_sentinels(ours[c], ref[c])
        assert np.abs(a - b).max(initial=0) <= last_tol, c
    for c in FLAG_COLS:
        mism = ours.case_id[ours[c].values != ref[c].values].tolist()
        assert not mism, f"{c} differs on {mism[:5]}"
    for c in TIME_COLS:
        a, b = _same_sentinels(ours[c], ref[c])
        assert np.abs(a - b).max(initial=0) <= time_tol, c
    for c in GEOM_COLS + STATE_COLS:
        a, b = _same_sentinels(ours[c], ref[c])
        assert np.abs(a - b).max(initial=0) <= geom_tol * max(1.0, np.abs(b).max(initial=1)), c
    assert (ours.alert_region.values == ref.alert_region.values).all()


def test_public_pairs_match_daidalus(oracle_dir, tmp_path):
    ours = _replay(tmp_path, oracle_dir / "pairs_input.csv")
    ref = pd.read_csv(oracle_dir / "pairs_alerts.csv")
    assert len(ours) == 40
    _check(ours, ref)
    # the public subset exercises every level and current violations
    assert set(ours.alert_level) == {0, 1, 2, 3}
    assert ours.wcv_violation.sum() == 3
    for c in LAST_COLS:  # on the pairs the bisection lands on DAIDALUS' own values
        a, b = _same_sentinels(ours[c], ref[c])
        assert np.abs(a - b).max(initial=0) <= 1e-5, c
        assert np.isfinite(b).sum() >= 2


@pytest.mark.parametrize("name", ["H1.daa", "C1_0_120.daa"])
def test_scenarios_every_step_match_daidalus_nohyst(oracle_dir, tmp_path, name):
    ours = _replay(tmp_path, oracle_dir / "scenarios" / name)
    ref = pd.read_csv(oracle_dir / "scenarios_alerts_nohyst.csv")
    ref = ref[ref.case_id.str.startswith(name + "#")].reset_index(drop=True)
    assert len(ours) == len(ref) > 100
    _check(ours, ref)
    assert ours.alert_level.max() == 3


def test_replay_writes_oracle_sentinels(oracle_dir, tmp_path):
    replay.main(["daa", str(oracle_dir / "pairs_input.csv"), "--out", str(tmp_path)])
    text = (tmp_path / "alerts.csv").read_text().splitlines()
    header = text[0].split(",")
    for col in (
        "case_id",
        "alert_level",
        "wcv_violation",
        "time_to_corrective_volume_s",
        "L1_conflict",
        "L3_time_out_s",
        "tcpa_s",
        "dcpa_nmi",
        "taumod_s",
    ):
        assert col in header
    row0 = dict(zip(header, text[1].split(",")))  # P0000: no conflict, diverging vertically
    assert row0["L1_time_in_s"] == "inf" and row0["L1_time_out_s"] == "-inf" and row0["tcoa_s"] == ""


@pytest.mark.parametrize("name", ["H1.daa", "C1_0_120.daa"])
def test_scenarios_with_hysteresis_match_daidalus_conf(oracle_dir, tmp_path, name):
    """M-of-N (2 of 4), persistence 4 s and hysteresis 5 s, as DAIDALUS runs its configuration."""
    out = tmp_path / "conf"
    assert replay.main(["daa", str(oracle_dir / "scenarios" / name), "--out", str(out), "--hysteresis"]) == 0
    ours = pd.read_csv(out / "alerts.csv")
    ref = pd.read_csv(oracle_dir / "scenarios_alerts_conf.csv")
    ref = ref[ref.case_id.str.startswith(name + "#")].reset_index(drop=True)
    raw = pd.read_csv(oracle_dir / "scenarios_alerts_nohyst.csv")
    raw = raw[raw.case_id.str.startswith(name + "#")].reset_index(drop=True)
    assert (ref.alert_level.values != raw.alert_level.values).sum() >= 4  # the filter matters here
    assert list(ours.alert_level) == list(ref.alert_level)
    assert list(ours.alert_region) == list(ref.alert_region)


def test_wind_file_is_replayed_in_the_air_frame(oracle_dir, tmp_path):
    """H1_W.daa (15 kt wind from heading/airspeed columns): DAIDALUS' setOwnshipAirVelocity semantics --
    every velocity air-relative -- so alerting, states and last times agree as without wind."""
    src = oracle_dir / "scenarios" / "H1_W.daa"
    if not src.is_file():
        pytest.skip("no wind scenario in the oracle")
    ours = _replay(tmp_path, src)
    ref = pd.read_csv(oracle_dir / "wind_alerts_nohyst.csv")
    assert len(ours) == len(ref) == 230
    _check(ours, ref)


def test_daidalus_unit_spellings_read_the_same(oracle_dir, tmp_path):
    """[ms] time and [kn] speeds (as nasa/daidalus' MultiAircraft.daa writes them) give the same alerts."""
    src = (oracle_dir / "scenarios" / "H1.daa").read_text().splitlines()
    header = src[0].split()
    k_time = [n.lower() for n in header].index("time")
    units = src[1].split()
    units[k_time] = "[ms]"
    units = [("[kn]" if x == "[knot]" else x) for x in units]
    rows = []
    for line in src[2:]:
        cells = [c.strip() for c in line.replace(",", " ").split()]
        if len(cells) == len(header):
            cells[k_time] = repr(float(cells[k_time]) * 1000.0)
            rows.append(", ".join(cells))
    f = tmp_path / "H1_ms.daa"
    f.write_text("\n".join([src[0], " ".join(units), *rows]) + "\n")
    a = _replay(tmp_path / "a", f)
    b = _replay(tmp_path / "b", oracle_dir / "scenarios" / "H1.daa")
    assert list(a.alert_level) == list(b.alert_level) and np.allclose(a.hsep_nmi, b.hsep_nmi)


def test_uncertainty_columns_are_ignored_as_without_sum(oracle_dir, tmp_path):
    """Position / velocity standard deviations (DAIDALUS' s_EW_std ... vz_std columns) are read past, as
    DAIDALUS' no-SUM configuration ignores them: alerts and bands equal the file without them."""
    src = (oracle_dir / "scenarios" / "C1_0_120.daa").read_text().splitlines()
    extra = ["s_EW_std", "s_NS_std", "s_EN_std", "sz_std", "v_EW_std", "v_NS_std", "v_EN_std", "vz_std"]
    units = ["[nmi]", "[nmi]", "[nmi]", "[ft]", "[knot]", "[knot]", "[knot]", "[fpm]"]
    lines = [src[0] + ", " + ", ".join(extra), src[1] + ", " + ", ".join(units)]
    for k, line in enumerate(src[2:]):
        lines.append(
            line
            + (
                ", " + ", ".join(f"{0.01 * (1 + (k + j) % 5) * (0.1 if j in (2, 6) else 1):.4f}" for j in range(8))
                if line.strip() and not line.lstrip().startswith("#")
                else ""
            )
        )
    f = tmp_path / "C1_std.daa"
    f.write_text("\n".join(lines) + "\n")
    outs = []
    for name, path in (("std", f), ("plain", oracle_dir / "scenarios" / "C1_0_120.daa")):
        assert replay.main(["daa", str(path), "--out", str(tmp_path / name), "--bands", "kinematic"]) == 0
        outs.append(
            [
                (tmp_path / name / x).read_text().replace("C1_std", "C1_0_120")
                for x in ("alerts.csv", "bands.csv", "resolutions.csv")
            ]
        )
    assert outs[0] == outs[1]
