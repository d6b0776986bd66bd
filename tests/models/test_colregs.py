"""COLREGs classification against the Imazu table's sector labels, tangent waypoint geometry, CPA risk."""

import numpy as np
import pandas as pd
import pytest

from models.sea import colregs
from tests.conftest import SHARED

IMAZU = SHARED / "oracle" / "maritime" / "imazu" / "imazu_cases_1_11.csv"
LABEL = {
    "head-on": colregs.HEAD_ON,
    "crossing, OS give-way": colregs.GIVE_WAY,
    "crossing, OS stand-on": colregs.STAND_ON,
    "OS overtaking": colregs.OVERTAKING,
}


def test_imazu_encounters_are_classified_as_labelled():
    if not IMAZU.is_file():
        pytest.skip("shared/oracle not present")
    df = pd.read_csv(IMAZU)
    own = df[df.ship == "OS"].set_index("case")
    checked = 0
    for _, r in df[df.ship != "OS"].iterrows():
        o = own.loc[r.case]
        label = next((v for k, v in LABEL.items() if str(r.expected_encounter).startswith(k)), None)
        if label is None or "22.5" in str(r.note):
            continue  # on the sector boundary
        got = colregs.classify(
            [o.x_north_nm, o.y_east_nm],
            np.radians(o.heading_deg),
            o.speed_kn,
            [r.x_north_nm, r.y_east_nm],
            np.radians(r.heading_deg),
            r.speed_kn,
        )
        assert got == label, (r.case, r.ship, got, label)
        checked += 1
    assert checked >= 10


def test_starboard_tangent_point_geometry():
    wp = colregs.starboard_tangent([0.0, 0.0], [100.0, 0.0], 20.0)
    assert wp[1] > 0  # to starboard (east) of a north-bound line of sight
    # the tangent point lies on the circle and the sight line touches it
    assert np.linalg.norm(wp - [100.0, 0.0]) == pytest.approx(20.0)
    assert np.dot(wp - [100.0, 0.0], wp) == pytest.approx(0.0, abs=1e-9)


def test_cpa_risk():
    t, d, r = colregs.cpa([0, 0], [0, 2], [0, 40], [0, -2])
    assert t == pytest.approx(10.0) and d == pytest.approx(0.0) and r == pytest.approx(40.0)
    assert colregs.at_risk([0, 0], [0, 2], [0, 40], [0, -2], 15, 10, 15)
    assert not colregs.at_risk([0, 0], [0, 2], [0, 41], [0, -2], 15, 10, 15)  # t_cpa 10.25 s
    assert not colregs.at_risk([0, 0], [0, 2], [30, 0], [0, 2], 15, 10, 15)  # parallel, 30 m apart


def test_a_return_course_into_another_target_hands_the_avoidance_over():
    import dataclasses

    from config.sea import models as sea_models
    from stages.sea import recover
    from tests.helpers import compose_config

    cfg = compose_config("scenario=ship_head_on")
    avoid = sea_models.avoidance_of(cfg.vehicle, cfg.solver)
    own, goal = np.array([0.0, 40.0]), np.array([40.0, 0.0])  # 40 m east of the path, heading back to it
    passed = (np.array([-40.0, 40.0, -3.0, 0.0]), np.eye(4))  # the target just avoided, behind and opening
    # a target crossing from the west that the return course (toward the goal) meets in 17 s, the
    # present course (north) passes 38 m off
    cross_x = np.array([36.1, -30.1, 0.0, 2.0])
    ret = goal - own
    t, d, _ = colregs.cpa(own, 3.0 * ret / np.linalg.norm(ret), cross_x[:2], cross_x[2:])
    assert d <= avoid.d_cpa_m and 0 <= t <= avoid.t_cpa_s
    assert not colregs.at_risk(
        own, [3.0, 0.0], cross_x[:2], cross_x[2:], avoid.d_cpa_m, avoid.t_cpa_s, avoid.d_th_m
    )  # no risk on the present course (north)
    tracks = [passed, (cross_x, np.eye(4))]
    assert recover.course_blocker(own, 3.0, goal, tracks, 0, avoid) == 1
    assert recover.course_blocker(own, 3.0, goal, tracks[:1], 0, avoid) is None  # only the present target
    off = dataclasses.replace(avoid, return_checks_course=False)
    assert recover.course_blocker(own, 3.0, goal, tracks, 0, off) is None
