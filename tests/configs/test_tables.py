"""Config-derived tables: regression with tolerances, and the thesis' own values."""

import pandas as pd
import pytest

from config import experiment
from reports import tables, thesis_tables
from tests.helpers import compose_config

experiment.register()
CASES = {"case1_head_on": 4, "case2_acute": 6, "case3_obtuse": 8, "case4_climb": 10, "case5_descent": 12}


def cfg_for(*overrides):
    return compose_config(*overrides)


def test_table01_matches_thesis_table1(dataframe_regression):
    t = thesis_tables.thesis_table01(cfg_for().detector)
    assert list(t.alert) == ["Preventive", "Corrective", "Warning", "LoWC"]
    assert list(t.score) == [1, 2, 3, 4]
    assert list(t.level) == ["Caution", "Caution", "Warning", "Warning"]
    assert list(t.h_ft) == [700, 450, 450, 450]
    assert list(t.tau_mod_s) == [35, 35, 35, 35]
    assert list(t.min_avg_alert_time_s[:3]) == [55, 55, 25]
    assert list(t.late_s[:3]) == [20, 20, 15] and list(t.early_s[:3]) == [75, 75, 35]
    # HMD* is DAIDALUS' 0.66 nmi (4010 ft); the thesis rounds it to 4000 ft
    assert t.hmd_ft.between(4000, 4011).all()
    assert list(t.iloc[3][["min_avg_alert_time_s", "late_s", "early_s"]]) == ["–"] * 3  # as the thesis prints LoWC
    dataframe_regression.check(t.astype(str))


@pytest.mark.parametrize("name,number", CASES.items())
def test_waypoint_tables(name, number, tmp_path, dataframe_regression):
    cfg = cfg_for(f"scenario={name}")
    paths = thesis_tables.config_tables(cfg, tmp_path)
    stem = f"thesis_table{number:02d}_{name.split('_')[0]}_waypoints"
    assert {p.name for p in paths} >= {f"{stem}.csv", f"{stem}.md"}
    t = pd.read_csv(tmp_path / f"{stem}.csv")
    assert list(t.columns) == [
        "aircraft",
        "role",
        "waypoint",
        "latitude_deg",
        "longitude_deg",
        "altitude_ft",
        "track_deg",
        "tas_kt",
    ]
    dataframe_regression.check(t, default_tolerance=dict(atol=1e-9))


def test_table_names_follow_the_convention():
    assert tables.table_stem("groundrisk", 4, "path_risk") == "groundrisk_table04_path_risk"
    with pytest.raises(ValueError):
        tables.table_stem("paper", 1, "x")


def test_table02_holds_spec_table2(dataframe_regression):
    t = thesis_tables.thesis_table02(cfg_for("solver=tcas2").solver)
    by_sl = t.set_index("sl")
    # docs/models.md A4 Table 2, transcribed independently of the YAML: SL -> tau TA/RA, DMOD TA/RA, ZTHR TA/RA, ALIM
    spec = {
        3: (25, 15, 0.33, 0.20, 850, 600, 300),
        4: (30, 20, 0.48, 0.35, 850, 600, 300),
        5: (40, 25, 0.75, 0.55, 850, 600, 350),
        6: (45, 30, 1.00, 0.80, 850, 600, 400),
        7: (48, 35, 1.30, 1.10, 850, 700, 600),
        8: (48, 35, 1.30, 1.10, 1200, 800, 700),
    }
    for sl, row in spec.items():
        r = by_sl.loc[sl]
        assert (r.tau_ta_s, r.tau_ra_s, r.dmod_ta_nmi, r.dmod_ra_nmi, r.zthr_ta_ft, r.zthr_ra_ft, r.alim_ft) == row
    assert by_sl.loc[2, "tau_ta_s"] == 20 and pd.isna(by_sl.loc[2, "tau_ra_s"])  # no RA below 1000 ft
    dataframe_regression.check(t.astype({"own_alt_ft": str}), default_tolerance=dict(atol=1e-9))


def test_table03_lists_the_ra_types(dataframe_regression):
    """Thesis Table 3 in its own layout (transcribed from the thesis, independently of the config)."""
    t = thesis_tables.thesis_table03(cfg_for("solver=tcas2").solver)
    assert len(t) == 12
    assert t.upward_ra.tolist()[:5] == [
        "Climb",
        "Crossing Climb",
        "Crossing Maintain Climb",
        "Maintain Climb",
        "Reduce Descent",
    ]
    assert t.upward_rate_fpm.tolist()[:4] == ["1500 to 2000", "1500 to 2000", "1500 to 4400", "1500 to 4400"]
    assert t.downward_rate_fpm.tolist()[4:8] == ["0", "<500", "<1000", "<2000"]
    assert t.upward_rate_fpm.tolist()[8:] == [">0", ">-500", ">-1000", ">-2000"]
    assert t.ra_type.tolist().count("*Negative (Corrective)") == 3
    dataframe_regression.check(t)


def test_ra_logic_lists_what_the_logic_issues(dataframe_regression):
    t = thesis_tables.tcas_ra_logic(cfg_for("solver=tcas2").solver)
    assert {
        "Climb",
        "Descend",
        "Do Not Climb",
        "Do Not Descend",
        "Reduce Descent",
        "Reduce Climb",
        "Increase Climb",
        "Reversal Climb",
    } <= set(t.ra)
    assert set(t[t.type == "preventive"].ra) >= {"Do Not Climb", "Do Not Descend", "Maintain Climb"}
    limits = sorted(t[t.ra.str.startswith("Do Not Descend")].vs_limit_fpm)
    assert limits == [-2000, -1000, -500, 0]  # thesis Table 3: limits 0/500/1000/2000 fpm
    dataframe_regression.check(t, default_tolerance=dict(atol=1e-9))
