"""Bands hysteresis (models.air.bands.hysteresis): M-of-N per edge, resets, preferred-direction persistence."""

import math

from models.air.bands.hysteresis import DimensionHysteresis, HysteresisParams, index_of, wrap_value

PRM = HysteresisParams(hysteresis=5.0, persistence=4.0, bands_persistence=True, m=2, n=4, delta={"hs": 10.0})
WITH = [(0.0, 40.0, "NONE"), (40.0, 60.0, "MID"), (60.0, 100.0, "NONE")]
WITHOUT = [(0.0, 100.0, "NONE")]


def _regions(ranges):
    return [r for _, _, r in ranges]


def test_a_vanished_band_is_kept_while_m_of_the_last_n_updates_saw_it():
    h = DimensionHysteresis(PRM, 0.0, PRM.delta["hs"])
    for t in range(3):
        assert _regions(h.update(float(t), WITH, 10.0, False, 0, "MID")[0]) == ["NONE", "MID", "NONE"]
    seen = [_regions(h.update(float(t), WITHOUT, 10.0, False, 0, "MID")[0]) for t in range(3, 6)]
    assert seen == [["NONE", "MID", "NONE"], ["NONE", "MID", "NONE"], ["NONE"]]  # 3 and 2 of 4, then 1 of 4


def test_a_gap_longer_than_the_hysteresis_time_resets_the_memory():
    h = DimensionHysteresis(PRM, 0.0, PRM.delta["hs"])
    for t in range(3):
        h.update(float(t), WITH, 10.0, False, 0, "MID")
    assert _regions(h.update(2.0 + 5.5, WITHOUT, 10.0, False, 0, "MID")[0]) == ["NONE"]


def test_the_preferred_direction_holds_for_the_persistence_time():
    """Ownship at 50 inside a MID band [40, 60]: up is nearer at first; when the band shifts so that down
    is nearer by more than delta, the direction changes only once 4 s passed since it was set."""
    h = DimensionHysteresis(PRM, 0.0, PRM.delta["hs"])
    out = h.update(0.0, [(0.0, 30.0, "NONE"), (30.0, 55.0, "MID"), (55.0, 100.0, "NONE")], 50.0, False, 0, "MID")
    assert out[1:3] == (55.0, 30.0) and out[5] is True
    shifted = [(0.0, 47.0, "NONE"), (47.0, 80.0, "MID"), (80.0, 100.0, "NONE")]  # down 3 away, up 30 away
    prefs = [h.update(float(t), shifted, 50.0, False, 0, "MID")[5] for t in range(1, 6)]
    assert prefs == [True, True, True, False, False]


def test_a_track_on_the_wrap_is_on_the_edge_between_the_last_and_the_first_band():
    ranges = [(0.0, 0.2, "MID"), (0.2, 2 * math.pi, "NONE")]
    for val in (0.0, 7e-14, 2 * math.pi - 7e-14):
        assert wrap_value(val, 2 * math.pi) == 0.0
        assert index_of(ranges, val, 2 * math.pi) == 1  # the NONE band, not the MID one
    assert index_of(ranges, 0.1, 2 * math.pi) == 0
