"""Weighted risk ratio and its bootstrap interval (models.air.safety.metrics)."""

import numpy as np
import pytest

from models.air.safety.metrics import ratio_estimate


def test_the_ratio_is_the_weighted_event_ratio_and_the_interval_covers_the_truth():
    rng = np.random.default_rng(0)
    n = 20_000
    w = rng.exponential(1.0, n)
    u = rng.random(n) < 0.2
    m = u & (rng.random(n) < 0.25)  # the DAA removes 3 in 4 of the unmitigated events
    est = ratio_estimate(w, u, m, n_boot=400, seed=1)
    assert est.ratio == pytest.approx((w * m).sum() / (w * u).sum())
    assert est.unmitigated == pytest.approx((w * u).sum() / w.sum())
    assert est.ci_low < 0.25 < est.ci_high and est.ci_high - est.ci_low < 0.05
    assert (est.events_unmitigated, est.events_mitigated) == (int(u.sum()), int(m.sum()))
    again = ratio_estimate(w, u, m, n_boot=400, seed=1)
    assert (again.ci_low, again.ci_high) == (est.ci_low, est.ci_high)  # seeded


def test_no_unmitigated_event_gives_no_ratio_and_bad_weights_are_refused():
    est = ratio_estimate(np.ones(10), np.zeros(10, bool), np.zeros(10, bool), n_boot=50, seed=0)
    assert np.isnan(est.ratio) and np.isnan(est.ci_low)
    with pytest.raises(ValueError):
        ratio_estimate(np.array([1.0, np.nan]), np.ones(2, bool), np.ones(2, bool), n_boot=10, seed=0)


def test_no_mitigated_event_bounds_the_ratio_by_the_zero_event_binomial_bound():
    u = np.arange(40) < 10
    est = ratio_estimate(np.ones(40), u, np.zeros(40, bool), n_boot=100, seed=0)
    assert est.ratio == 0.0 and est.ci_low == 0.0
    assert est.ci_high == pytest.approx(-np.log(0.025) / 10)  # 3.69 / n_u
    # the bound holds what it says: with a failure chance of 3.69 / n_u, no failure in n_u is a 2.5 % event
    assert (1 - est.ci_high) ** 10 == pytest.approx(0.025, abs=0.02)


def test_the_table_says_an_undefined_ratio_is_undefined_not_safe():
    """One encounter without an unmitigated NMAC: the risk ratio is 0 / 0 — NaN, and its row says why."""
    import pandas as pd

    from stages.safety.metrics import safety_metrics

    one = pd.DataFrame(
        {"weight": [1.0], "nmac_unmitigated": [False], "nmac_mitigated": [False]}
        | {"lowc_unmitigated": [True], "lowc_mitigated": [False]}
    )
    labels = dict.fromkeys(["nmac", "nmac_unresolved", "nmac_induced", "lowc", "nmac_given_lowc"], "x")
    t = safety_metrics(one, 50, 1, labels).set_index("metric")
    assert np.isnan(t.loc["nmac", "ratio"]) and t.loc["nmac", "interval"].startswith("undefined")
    assert t.loc["lowc", "ratio"] == 0.0 and "zero-event" in t.loc["lowc", "interval"]
