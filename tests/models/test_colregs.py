"""COLREGs classification against the Imazu table's sector labels, tangent waypoint geometry, CPA risk."""
import numpy as np
import pandas as pd
import pytest

from models.sea import colregs
from tests.conftest import SHARED

IMAZU = SHARED / "oracle" / "maritime" / "imazu" / "imazu_cases_1_11.csv"
LABEL = {"head-on": colregs.HEAD_ON, "crossing, OS give-way": colregs.GIVE_WAY,
         "crossing, OS stand-on": colregs.STAND_ON, "OS overtaking": colregs.OVERTAKING}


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
        got = colregs.classify([o.x_north_nm, o.y_east_nm], np.radians(o.heading_deg), o.speed_kn,
                               [r.x_north_nm, r.y_east_nm], np.radians(r.heading_deg), r.speed_kn)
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
