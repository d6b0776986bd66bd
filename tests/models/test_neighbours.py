"""Grid neighbour search == brute force; the thesis' 5 nmi grid misses pairs."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from models import units as u
from models.air.wellclear import neighbours as nb
from tests.helpers import traffic

CA = dict(R=5 * u.NMI, H=1000 * u.FT, T=300.0)
DWC = dict(R=0.66 * u.NMI, H=700 * u.FT, T=180.0, kh=35.0)


def same(a, b):
    return np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])


@pytest.mark.parametrize("crit", [CA, DWC], ids=["ca", "dwc-prefilter"])
@pytest.mark.parametrize("density", [100.0, 20.0])
def test_grid_equals_brute_force_on_random_traffic(crit, density):
    st_ = traffic(1500, density_nmi2=density, seed=7)
    g, b = nb.grid_pairs(st_, **crit), nb.brute_force_pairs(st_, **crit)
    assert len(b[0]) > 50 and same(g, b)


@pytest.mark.parametrize("crit", [CA, DWC], ids=["ca", "dwc-prefilter"])
@pytest.mark.parametrize("levels", ["continuous", "flight levels"])
def test_level_aircraft_paired_by_altitude_bins_give_the_one_pass_pairs(crit, levels, monkeypatch):
    """With enough level aircraft (vz exactly 0) those are paired by altitude bins, not on the one
    grid pass: the same pairs as brute force and as the one pass, whether the altitudes are
    continuous or stacked on flight levels (many aircraft in one bin, bins H apart)."""
    s = traffic(5000, density_nmi2=20.0, seed=11, climbing=0.2)
    if levels == "flight levels":
        level = s[:, 5] == 0.0
        s[level, 2] = np.round(s[level, 2] / (1000 * u.FT)) * (1000 * u.FT)
    assert (s[:, 5] == 0.0).sum() >= nb.LEVEL_SPLIT_FROM
    split = nb.grid_pairs(s, **crit)
    assert same(split, nb.brute_force_pairs(s, **crit)) and len(split[0]) > 100
    monkeypatch.setattr(nb, "LEVEL_SPLIT_FROM", 10**9)
    assert same(split, nb.grid_pairs(s, **crit))


@settings(max_examples=60, deadline=None)
@given(
    n=st.integers(2, 120),
    seed=st.integers(0, 10**6),
    density=st.sampled_from([5.0, 50.0, 400.0]),
    sub=st.integers(1, 3),
    stacked=st.booleans(),
)
def test_grid_equals_brute_force_property(n, seed, density, sub, stacked):
    s = traffic(n, density_nmi2=density, seed=seed, climbing=0.5)
    if stacked:  # duplicates, identical positions and zero velocities
        s[: n // 3] = s[0]
        s[n // 3 : n // 2, 3:] = 0.0
    for crit in (CA, DWC):
        assert same(nb.grid_pairs(s, sub=sub, **crit), nb.brute_force_pairs(s, **crit))


def test_numba_and_numpy_pair_tests_agree():
    s = traffic(400, density_nmi2=10.0, seed=3, climbing=0.5)
    i, j = np.triu_indices(len(s), 1)
    d = s[i] - s[j]
    ref = nb.pair_test_numpy(d[:, :3].T, d[:, 3:].T, **CA)
    got = np.array(
        [nb._pair_test(*d[k, :3], *d[k, 3:], CA["R"], 0.0, CA["H"], 0.0, CA["T"]) for k in range(0, len(d), 37)]
    )
    assert np.array_equal(got, ref[::37])


def test_thesis_grid_is_a_subset_that_misses_lookahead_conflicts():
    s = traffic(3000, seed=11)
    full = set(zip(*nb.brute_force_pairs(s, **CA)))
    thesis = set(zip(*nb.grid_pairs(s, cell=5 * u.NMI, sub=1, **CA)))
    assert thesis <= full
    missed = 1 - len(thesis) / len(full)
    assert 0.5 < missed < 0.9  # docs/models.md A2 measured about 75 %


def test_small_inputs():
    assert len(nb.grid_pairs(np.zeros((1, 6)), **CA)[0]) == 0
    two = np.array([[0, 0, 0, 100, 0, 0], [1000, 0, 0, -100, 0, 0]], float)
    i, j = nb.grid_pairs(two, **CA)
    assert list(i) == [0] and list(j) == [1]


def _all_pairs_alerts(s, alerter):
    """Alert level and LoWC of every pair (i < j) of the states, evaluated without any pre-filter."""
    from models.air.wellclear import dwc

    i, j = np.triu_indices(len(s), 1)
    d = s[i] - s[j]
    res = dwc.alerts(tuple(d[:, k] for k in range(3)), tuple(d[:, k] for k in range(3, 6)), alerter)
    return i, j, res


def test_the_alert_horizon_grid_keeps_every_alerted_pair():
    """The traffic kind's grid over wellclear.alert_horizon (55 s, not the 180 s lookahead) keeps every
    pair that alerts or is in LoWC when all pairs are evaluated; over a horizon of 10 s it would not."""
    from models.air.wellclear import dwc
    from tests.helpers import PHASE_I

    s = traffic(1500, density_nmi2=20.0, seed=3)
    i, j, res = _all_pairs_alerts(s, PHASE_I)
    event = (res.alert_level > 0) | res.wcv_violation
    wanted = set(zip(i[event].tolist(), j[event].tolist()))
    crit = dict(R=0.66 * u.NMI, H=700 * u.FT, kh=35.0)
    assert dwc.alert_horizon(PHASE_I) == 55.0 and len(wanted) > 30
    kept = nb.grid_pairs(s, T=dwc.alert_horizon(PHASE_I), **crit)
    assert wanted <= set(zip(kept[0].tolist(), kept[1].tolist()))
    assert len(kept[0]) < 0.6 * len(nb.grid_pairs(s, T=PHASE_I.lookahead, **crit)[0])  # fewer candidates
    short = nb.grid_pairs(s, T=10.0, **crit)
    assert not wanted <= set(zip(short[0].tolist(), short[1].tolist()))


def test_alerts_are_evaluate_bit_for_bit():
    from models.air.wellclear import dwc
    from tests.helpers import PHASE_I

    s = traffic(800, density_nmi2=5.0, seed=5)
    i, j, res = _all_pairs_alerts(s, PHASE_I)
    d = s[i] - s[j]
    full = dwc.evaluate(tuple(d[:, k] for k in range(3)), tuple(d[:, k] for k in range(3, 6)), PHASE_I)
    assert np.array_equal(res.alert_level, full.alert_level) and (full.alert_level == 3).sum() > 5
    assert np.array_equal(res.wcv_violation, full.wcv_violation) and full.wcv_violation.sum() > 0
    assert np.array_equal(res.wcs, full.wcs)
