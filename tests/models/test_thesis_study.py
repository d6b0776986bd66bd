"""The interpretation study's score of one combination against the published costs."""

import math

import pandas as pd
import pytest

from pipeline.studies import thesis as thesis_study


def _rows(case, costs, chosen, thesis, **extra):
    out = []
    for name, cost in costs.items():
        kind = name.split("_")[0]
        out.append(
            {
                "case": case,
                "resolution": name,
                "cost": cost,
                "cost_thesis": thesis[kind],
                "chosen": name == chosen,
                "n_preventive": extra.get("prev", {}).get(name, 0),
                "n_lowc": extra.get("lowc", {}).get(name, 0),
                "conflict": False,
                "conflict_at_5": extra.get("c5"),
                "conflict_at_10": extra.get("c10"),
            }
        )
    return out


THESIS = {"alt": 8.0, "track": 8.0, "vs": 8.0, "gs": 8.0}


def test_score_is_the_mean_log_error_over_the_cells_both_have_and_the_findings():
    rows = _rows(
        "case1",
        {"track_right": 8.0, "track_left": 80.0, "alt_up": 80.0, "vs_up": 0.8},
        "track_right",
        THESIS,
        c5=True,
        c10=True,
    )
    rows += _rows(
        "case4",
        {"track_right": 4.0, "alt_up": 800.0, "gs_down": 8.0, "vs_down": 8.0},
        "track_right",
        THESIS,
        prev={"alt_up": 12},
    )
    s = thesis_study.score(pd.DataFrame(rows))
    # case1: track 8 (0), alt 80 (1), vs 0.8 (1); case4: track 4 (log10 2), alt 800 (2), gs 0, vs 0
    assert s["log_error"] == pytest.approx((0 + 1 + 1 + math.log10(2) + 2 + 0 + 0) / 7)
    assert s["cells"] == 7 and s["missing_cells"] == 1  # case 1 has no ground-speed row
    assert s["track_chosen_all"] and s["case4_alt_preventive"] and not s["case1_gs_reenters"]
    assert s["case1_return_minus5"] is True and s["case1_return_minus10"] is True


def test_a_non_track_choice_or_a_cheap_case4_altitude_fails_its_finding():
    rows = _rows("case1", {"track_right": 8.0, "vs_up": 1.0}, "vs_up", THESIS)
    rows += _rows("case4", {"track_right": 4.0, "alt_up": 0.5}, "track_right", THESIS, prev={"alt_up": 3})
    rows += _rows("case2", {"track_right": 4.0, "alt_up": 9.0}, "track_right", THESIS)
    s = thesis_study.score(pd.DataFrame(rows))
    assert not s["track_chosen_all"] and not s["case4_alt_preventive"]
    assert s["case1_return_minus5"] is None  # the search did not fly that offset
