"""R6's manoeuvre choice (HeuristicOperatorModelR6_ExternalFunctions.m): the minimum deviation to the
lowest alert level on each side, the choice between the sides by their levels, and between a turn and a
vertical change by theirs (models.air.safety.pilot)."""

import dataclasses

import numpy as np
import pytest

from models import units as u
from models.air.bands.solver import DimensionBands
from models.air.safety import pilot as pm

DEG = np.radians(1.0)


def _op(**over):
    from config.safety.models import operator_of
    from tests.helpers import compose_config

    op = operator_of(compose_config("scenario=safety_uncor").solver)
    return dataclasses.replace(op, **over)


def _hdir(*intervals):
    """Track bands from (low deg, up deg, region) over the circle."""
    iv = [(lo * DEG, up * DEG, r) for lo, up, r in intervals]
    return DimensionBands("hdir", iv, 0.0, "MID", True, float("nan"), float("nan"))


def _vs(*intervals):
    iv = [(lo * u.FPM, up * u.FPM, r) for lo, up, r in intervals]
    return DimensionBands("vs", iv, 0.0, "MID", True, float("nan"), float("nan"))


class Always:
    """A random stream whose every draw is ``x``."""

    def __init__(self, x):
        self.x = x

    def random(self):
        return self.x

    def gamma(self, k, theta):
        return 0.0


def test_the_minimum_deviation_reaches_the_lowest_level_of_each_side():
    # heading 0: MID from -20 to +30 deg, FAR beyond on the left to -50, NONE past +30 and past -50
    b = _hdir((0, 30, "MID"), (30, 180, "NONE"), (180, 310, "NONE"), (310, 340, "FAR"), (340, 360, "MID"))
    devs, levels = pm.minimum_deviations(b, 0.0, np.pi, DEG, True)
    assert np.degrees(devs) == pytest.approx([-50, 30])
    assert levels.tolist() == [0, 0]
    # the left side offers FAR at best: its minimum FAR turn, band value 2 (R6: 0 none, 1 recovery, 2.. conflicts)
    b = _hdir((0, 30, "MID"), (30, 180, "NONE"), (180, 340, "FAR"), (340, 360, "MID"))
    devs, levels = pm.minimum_deviations(b, 0.0, pm.R6_TURN_SPAN, DEG, True)
    assert np.degrees(devs[0]) == pytest.approx(-20) and levels.tolist() == [2, 0]
    # within 180 deg the left side reaches NONE at -180; R6 looks 135 deg each way
    devs, levels = pm.minimum_deviations(b, 0.0, np.pi, DEG, True)
    assert np.degrees(devs[0]) == pytest.approx(-180) and levels.tolist() == [0, 0]


def test_choose_minimum_follows_r6():
    rng = Always(0.0)  # every probability test passes: the minimum preferred, the first option when tied
    assert pm.choose_minimum([-50, 30], [0, 0], 0.8, 0.6, 40, rng) == (1, True)  # the smaller, both clear
    assert pm.choose_minimum([-50, 30], [0, 0], 0.8, 0.6, 40, Always(0.9)) == (0, False)  # not preferred: the larger
    assert pm.choose_minimum([-80, 30], [0, 0], 0.8, 0.6, 40, Always(0.9)) == (
        1,
        True,
    )  # 50 > 40 deg apart: the minimum
    assert pm.choose_minimum([-50, 30], [0, 2], 0.8, 0.6, 40, rng) == (0, True)  # the lower level wins over the size
    assert pm.choose_minimum([-50, 30], [1, 1], 0.8, 0.6, 40, rng) == (1, True)  # equal levels: by size
    assert pm.choose_minimum([-30, 30], [0, 0], 0.8, 0.6, 40, rng) == (0, True)  # tied: the first (left) with 0.6
    assert pm.choose_minimum([-30, 30], [0, 0], 0.8, 0.6, 40, Always(0.7)) == (1, True)


def test_a_turn_is_taken_over_a_climb_only_at_no_worse_a_level():
    """chooseBetweenHorzAndVert: preferred, a turn at a level no worse than the vertical option's;
    not preferred, a turn only at a strictly better level."""
    op = _op(turn_gamma=(0.0, 0.0, 0.0), turn_gamma_alt=(0.0, 0.0, 0.0))
    hdir_far = _hdir((0, 30, "MID"), (30, 180, "FAR"), (180, 330, "FAR"), (330, 360, "MID"))  # turns reach FAR only
    vs_none = _vs((-6000, -500, "NONE"), (-500, 500, "MID"), (500, 6000, "NONE"))
    bands = {"hdir": hdir_far, "vs": vs_none}
    kind, _ = pm.choose(op, 0.0, 0.0, 1.0, bands, Always(0.0))  # a turn preferred, but it is worse: climb/descend
    assert kind == "vs"
    hdir_none = _hdir((0, 30, "MID"), (30, 330, "NONE"), (330, 360, "MID"))
    kind, target = pm.choose(op, 0.0, 0.0, 0.0, {"hdir": hdir_none, "vs": vs_none}, Always(0.99))
    assert kind == "vs"  # a turn not preferred, at the same level: the vertical change
    kind, target = pm.choose(op, 0.0, 0.0, 1.0, {"hdir": hdir_none, "vs": vs_none}, Always(0.0))
    assert kind == "hdir" and np.degrees(target) == pytest.approx(330)  # the left edge first when tied (0.6)


def test_the_edges_only_choice_ignores_the_levels_and_a_non_following_turn_uses_the_alternate_gamma():
    hdir_far = _hdir((0, 30, "MID"), (30, 180, "FAR"), (180, 330, "FAR"), (330, 360, "MID"))
    hdir_far = dataclasses.replace(hdir_far, resolution_low=float("inf"), resolution_up=float("inf"))
    vs_none = dataclasses.replace(
        _vs((-6000, -500, "NONE"), (-500, 500, "MID"), (500, 6000, "NONE")),
        resolution_low=-500 * u.FPM,
        resolution_up=500 * u.FPM,
    )
    old = _op(by_alert_level=False)
    assert pm.choose(old, 0.0, 0.0, 1.0, {"hdir": hdir_far, "vs": vs_none}, Always(0.0))[0] == "vs"  # no level-0 turn
    new = _op(by_alert_level=True, turn_gamma=(0.0, 0.0, 0.0), turn_gamma_alt=(0.0, 0.0, 10 * DEG))
    kind, target = pm.choose(
        new, 0.0, 0.0, 1.0, {"hdir": _hdir((0, 20, "MID"), (20, 320, "NONE"), (320, 360, "MID"))}, Always(0.9)
    )
    assert kind == "hdir" and np.degrees(target) == pytest.approx(320 - 10)  # the larger side (not following): +10 deg


def test_degas_alert_filter_passes_a_held_alert_late_and_drops_a_blip():
    """MofNFilterBlock.slx then HysteresisFilterBlock.slx, worked by hand (N 4, up 2, down 2, hold 4)."""
    from models.air.safety import alert_filter as af

    raw = np.array([[0, 0, 2, 2, 2, 0, 0, 0, 0, 0], [0, 0, 3, 0, 0, 0, 0, 0, 0, 0]]).T
    got = af.filtered(af.AlertFilter(), raw)
    assert got[:, 0].tolist() == [0, 0, 0, 2, 2, 2, 2, 0, 0, 0]  # raised at the 2nd sample, held 4 s, then lowered
    assert got[:, 1].tolist() == [0] * 10  # one sample at 3: never seen
    assert af.filtered(af.AlertFilter(samples=1, up=1, down=1, hold=0), raw).tolist() == raw.tolist()  # a pass-through


def _alt(values_by_ft):
    """Altitude bands (m AGL) from {(low ft, up ft): region}."""
    iv = [(lo * u.FT, up * u.FT, r) for (lo, up), r in values_by_ft.items()]
    return DimensionBands("alt", iv, 0.0, "MID", True, float("nan"), float("nan"))


def test_r6s_altitude_guidance_and_minimum_altitudes_worked_by_hand():
    ft = u.FT
    b = _alt({(0, 1700): "NONE", (1700, 2800): "MID", (2800, 20000): "NONE"})
    alts, values = pm.altitude_guidance(b, 2100 * ft)
    assert np.round(alts / ft).tolist() == [1000, 1500, 2000, 2500, 3000, 3500] and values.tolist() == [
        0,
        0,
        3,
        3,
        0,
        0,
    ]
    targets, flags = pm.minimum_altitudes(alts, values, 2100 * ft)
    assert np.round(targets / ft).tolist() == [1500, 3000] and flags.tolist() == [0, 0]
    # a worse band just below the chosen descent: held at the rounded altitude (R6's overwrite)
    targets, flags = pm.minimum_altitudes(alts, np.array([4.0, 0, 3, 3, 3, 3]), 2100 * ft)
    assert np.round(targets / ft).tolist() == [2000, 2100] and flags.tolist() == [0, 3]


def test_the_altitude_target_is_drawn_beyond_the_minimum_never_reversed_rounded_and_floored():
    ft = u.FT
    a = pm.AltitudeManoeuvre(k=0.0, theta=0.0, offset=500 * ft, bin=100 * ft, floor=500 * ft, rate=500 * u.FPM)
    assert pm.altitude_target(a, 2100 * ft, 0.0, -600 * ft, Always(0.0)) / ft == pytest.approx(1000)
    back = dataclasses.replace(a, offset=-1500 * ft)  # would reverse the descent: the minimum itself
    assert pm.altitude_target(back, 2100 * ft, 0.0, -600 * ft, Always(0.0)) / ft == pytest.approx(1500)
    assert pm.altitude_target(a, 700 * ft, 0.0, -600 * ft, Always(0.0)) / ft == pytest.approx(500)  # the floor
    assert pm.altitude_target(a, 2130 * ft, 0.0, 0.0, Always(0.0)) / ft == pytest.approx(
        2130
    )  # a level hold: not rounded
    assert pm.altitude_target(a, 2130 * ft, 2.0, 420 * ft, Always(0.0)) / ft == pytest.approx(
        3100
    )  # 2130 + 920, rounded


def test_a_value_outside_the_bands_range_is_no_option():
    b = _hdir((0, 30, "MID"), (30, 90, "UNKNOWN"), (90, 330, "NONE"), (330, 360, "MID"))
    devs, levels = pm.minimum_deviations(b, 0.0, pm.R6_TURN_SPAN, DEG, True)
    assert np.degrees(devs).tolist() == pytest.approx([-30, 90]) and levels.tolist() == [0, 0]
    alts, values = pm.altitude_guidance(_alt({(0, 1900): "UNKNOWN", (1900, 20000): "MID"}), 2100 * u.FT)
    assert values.tolist() == [np.inf, np.inf, 3, 3, 3, 3]
