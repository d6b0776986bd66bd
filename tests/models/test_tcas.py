"""TCAS II RA selection on constructed encounters (models.air.tcas.logic; FAA TCAS II v7.1 logic)."""

import numpy as np
import pytest

from config.resolvers import models as resolver_models
from models import units as u
from models.air.tcas import logic as tcas
from pipeline.compose import project_config


@pytest.fixture(scope="module")
def tcas_conf():
    conf = project_config().tcas
    return resolver_models.tcas_table_of(conf), resolver_models.ra_logic_of(conf)


def state(x_nmi, y_nmi, alt_ft, trk_deg, gs_kt, vs_fpm):
    t = np.radians(trk_deg)
    return np.array(
        [
            x_nmi * u.NMI,
            y_nmi * u.NMI,
            alt_ft * u.FT,
            gs_kt * u.KT * np.sin(t),
            gs_kt * u.KT * np.cos(t),
            vs_fpm * u.FPM,
        ]
    )


def first_ra(table, logic, own, intr):
    tr = tcas.RATracker(logic, table)
    return tr.update(0.0, own, intr)


def fly(table, logic, own, intr, seconds, intruder_vs=None, from_t=np.inf, dt=0.5):
    """Ownship follows the RA (pilot delay, then the RA acceleration); returns the RA history."""
    own, intr = own.copy(), intr.copy()
    tr = tcas.RATracker(logic, table)
    ras, seps = [], []
    for k in range(int(seconds / dt)):
        t = k * dt
        if t >= from_t and intruder_vs is not None:
            intr[5] = intruder_vs * u.FPM
        ra = tr.update(t, own, intr)
        if ra is not None and t - ra.issued_at >= ra.delay - 1e-9:
            dv = ra.target_vs - own[5]
            own[5] += np.clip(dv, -ra.accel * dt, ra.accel * dt)
        own[:3] += own[3:] * dt
        intr[:3] += intr[3:] * dt
        ras.append(ra)
        seps.append(abs(own[2] - intr[2]))
    return ras, np.array(seps), tr


def test_sensitivity_levels_follow_table2(tcas_conf):
    table, _ = tcas_conf
    alts = np.array([500, 1000, 1001, 2350, 4000, 9999, 10000, 15000, 30000, 45000]) * u.FT
    assert list(table.column("sl", table.level_of(alts))) == [2, 2, 3, 3, 4, 5, 5, 6, 7, 8]
    assert table.column("alim", table.level_of(np.array([15000 * u.FT])))[0] == pytest.approx(400 * u.FT)


def test_co_altitude_head_on_gets_a_corrective_ra_that_reaches_alim(tcas_conf):
    table, logic = tcas_conf
    own, intr = state(0, 0, 15000, 0, 300, 0), state(0, 4.6, 15000, 180, 300, 0)  # tau about 28 s
    ra = first_ra(table, logic, own, intr)
    assert ra is not None and ra.corrective and ra.kind in ("Climb", "Descend")
    assert abs(ra.target_vs) == pytest.approx(1500 * u.FPM)
    ras, seps, _ = fly(table, logic, own, intr, 40)
    t_cpa = 4.6 * u.NMI / (600 * u.KT)
    assert seps[int(t_cpa / 0.5)] >= 400 * u.FT * 0.95  # ALIM at SL6, met at CPA


def test_intruder_above_and_climbing_gives_a_non_crossing_descent_sense(tcas_conf):
    table, logic = tcas_conf
    own, intr = state(0, 0, 15000, 0, 300, 0), state(0, 4.6, 15300, 180, 300, 1000)
    ra = first_ra(table, logic, own, intr)
    assert ra is not None and ra.sense == -1 and not ra.crossing


def test_ownship_already_climbing_fast_keeps_its_rate(tcas_conf):
    table, logic = tcas_conf
    own, intr = state(0, 0, 15000, 0, 300, 3000), state(0, 4.6, 14700, 180, 300, 0)
    ra = first_ra(table, logic, own, intr)
    assert ra is not None and ra.sense == 1
    assert not ra.corrective  # preventive: the current 3000 fpm climb already complies
    assert ra.target_vs == pytest.approx(own[5])


def test_intruder_manoeuvring_against_the_ra_causes_a_reversal(tcas_conf):
    table, logic = tcas_conf
    own, intr = state(0, 0, 15000, 0, 300, 0), state(0, 4.6, 15000, 180, 300, 0)
    ras, seps, tr = fly(table, logic, own, intr, 30)
    first = next(r for r in ras if r is not None)
    # the intruder starts climbing (descending) hard in the ownship's RA sense 8 s in
    ras, seps, tr = fly(table, logic, own, intr, 30, intruder_vs=first.sense * 3000, from_t=8.0)
    senses = [r.sense for r in ras if r is not None]
    assert senses[0] == first.sense and senses[-1] == -first.sense
    assert tr.reversals == 1
    assert any(r is not None and r.kind.startswith("Reversal") for r in ras)


def test_no_descend_ra_near_the_ground(tcas_conf):
    table, logic = tcas_conf
    own, intr = state(0, 0, 1050, 0, 140, 0), state(0, 0.9, 1150, 180, 140, -500)
    s = tuple(np.array([own[k] - intr[k]]) for k in range(3))
    v = tuple(np.array([own[k + 3] - intr[k + 3]]) for k in range(3))
    if tcas.threats(np.array([own[2]]), s, v, table).ra[0]:
        assert first_ra(table, logic, own, intr).sense == 1


def test_ra_types_table_lists_both_senses(tcas_conf):
    _, logic = tcas_conf
    kinds = [r["ra"] for r in tcas.ra_types(logic)]
    for k in (
        "Climb",
        "Descend",
        "Do Not Climb",
        "Do Not Descend",
        "Increase Climb",
        "Reversal Descend",
        "Reduce Descent",
        "Reduce Climb to 500 fpm",
    ):
        assert k in kinds
