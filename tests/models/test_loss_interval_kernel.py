"""The compiled loss interval (models.air.wellclear.kernels.loss_intervals behind dwc.loss_interval)
against the numpy reference (dwc.loss_interval_numpy), bit for bit, on random and edge-case states."""

import numpy as np
import pytest

from models.air.wellclear import dwc

TH = dwc.WCVThresholds(dthr=1219.2, zthr=137.16, tthr=35.0, tcoa=0.0, alerting_time=55.0, early_alerting_time=75.0)
TH_TCOA = dwc.WCVThresholds(dthr=670.56, zthr=137.16, tthr=0.0, tcoa=20.0, alerting_time=25.0, early_alerting_time=55.0)


def _states(n, seed):
    rng = np.random.default_rng(seed)
    s = [rng.normal(0, 4000, n), rng.normal(0, 4000, n), rng.normal(0, 300, n)]
    v = [rng.normal(0, 150, n), rng.normal(0, 150, n), rng.normal(0, 10, n)]
    k = n // 10
    s[2][:k] = 0.0  # co-altitude
    v[2][k : 2 * k] = 0.0  # level
    v[2][2 * k : 3 * k] = 1e-17  # almost level
    v[0][3 * k : 4 * k], v[1][3 * k : 4 * k] = 0.0, 0.0  # no horizontal motion
    s[0][4 * k : 5 * k], s[1][4 * k : 5 * k] = 0.0, 0.0  # on top of each other
    s[0][5 * k], v[0][5 * k + 1], s[2][5 * k + 2], v[2][5 * k + 3] = np.nan, np.inf, -np.inf, np.nan
    s[0][5 * k + 4], v[0][5 * k + 4] = 1219.2, 0.0  # on the DTHR edge
    s[2][5 * k + 5], v[2][5 * k + 5] = 137.16, -1.0  # on the ZTHR edge, closing
    return tuple(s), tuple(v)


def _same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and np.array_equal(a.view(np.uint8), b.view(np.uint8))


@pytest.mark.parametrize("th", [TH, TH_TCOA], ids=["taumod", "tcoa"])
@pytest.mark.parametrize("T,B", [(75.0, 0.0), (55.0, 0.0), ("array", 0.0), (75.0, 10.0)])
def test_the_compiled_loss_interval_is_the_numpy_one_bit_for_bit(th, T, B):
    s, v = _states(20_000, 3)
    if T == "array":
        T = np.random.default_rng(1).uniform(0, 120, 20_000)
    with np.errstate(all="ignore"):
        ref = dwc.loss_interval_numpy(s, v, th, T, B)
    got = dwc.loss_interval(s, v, th, T, B)
    for r, g, name in zip(ref, got, ("time_in", "time_out", "conflict")):
        assert _same(r, g), name
    assert 100 < ref[2].sum() < 19_900  # both kinds of rows are there


def test_the_check_sees_a_one_ulp_difference():
    a = np.array([1.0, 2.0])
    assert not _same(a, np.nextafter(a, 3.0)) and _same(a, a.copy())
