"""Unmitigated and mitigated flights of weighted encounters (models.air.safety.flights)."""

import numpy as np
import pytest

from models import units as u
from models.air.resolution.resolvers import BandsResolver
from models.air.safety import flights as ef
from models.air.safety import outcomes
from models.air.safety import pairing as ep
from models.air.safety import pilot as pilot_models
from models.air.safety.tracks import TrackLimits
from tests.models.test_encounter_pairing import _params, _straight


def _setup(n=16, seed=0):
    """Straight level encounters inside the NMAC box at TCA (|HMD| < 500 ft, |VMD| < 100 ft)."""
    from config.air import models as air_models
    from config.resolvers import models as resolver_models
    from tests.helpers import compose_config

    cfg = compose_config()
    alerter = air_models.alerter_of(cfg.detector)
    resolver = BandsResolver(name="bands", bands=resolver_models.bands_params_of(cfg.bands), start_wcs=1)
    rng = np.random.default_rng(seed)
    own, intr = _straight(n, 75.0, 0.0, rng, steps=161), _straight(n, 75.0, 0.0, rng, steps=161)
    intr.h[:] = own.h + rng.uniform(-90, 90, n) * u.FT  # the VMD from the two altitudes
    prm = _params(tca=120)
    close = ep.PairingParams(
        **{
            **prm.__dict__,
            "hmd_density": np.array([0, 0, 1.0, 1.0, 0, 0]),
            "vmd_proportions": np.ones(6),
        }
    )
    enc, idx, _ = ep.pair(own, intr, close, rng)
    assert len(idx) == n
    return enc, resolver, alerter


LIMITS = TrackLimits(
    max_bank=np.radians(30),
    max_accel=1.0,
    max_climb=2500 * u.FPM,
    max_descent=2500 * u.FPM,
    v_min=40 * u.KT,
    v_max=300 * u.KT,
)


def test_the_unmitigated_flights_are_the_tracks_and_end_in_nmac():
    enc, _, alerter = _setup()
    own, intr = ef.unmitigated(enc)
    np.testing.assert_allclose(own[:, :, 0], enc.own.x)
    assert np.all(np.abs(enc.vmd) < 100 * u.FT) and np.all(np.abs(enc.hmd) < 500 * u.FT)
    out = outcomes.outcome(own, intr, enc.own.t, alerter, 2, 500 * u.FT, 100 * u.FT)
    assert out.nmac.all() and out.lowc.all()  # every miss distance is inside the NMAC box
    assert np.all(out.t_alert < out.t_lowc)  # the corrective alert comes first


def test_the_pilot_flying_the_track_resolution_prevents_most_nmacs():
    enc, resolver, alerter = _setup()
    pilot = pilot_models.PilotModel(delay=5.0, level=2, clear_s=10.0, dimension="hdir", margin=0.0, vs_margin=0.0)
    own0, intr = ef.unmitigated(enc)
    own, _ = ef.mitigated(enc, resolver, pilot, LIMITS, alerter)
    k_alert = np.argmax(
        outcomes.outcome(own0, intr, enc.own.t, alerter, 2, 1.0, 1.0).t_alert[None] == enc.own.t[:, None], axis=0
    )
    for e, k in enumerate(k_alert):  # nothing changes before the pilot responds
        np.testing.assert_allclose(own[: k + 5, e], own0[: k + 5, e])
    base = outcomes.outcome(own0, intr, enc.own.t, alerter, 2, 500 * u.FT, 100 * u.FT)
    mit = outcomes.outcome(own, intr, enc.own.t, alerter, 2, 500 * u.FT, 100 * u.FT)
    assert mit.nmac.sum() <= base.nmac.sum() // 4, (mit.nmac.sum(), base.nmac.sum())
    assert np.median(mit.min_h) > 4 * np.median(base.min_h)


def test_the_vertical_pilot_changes_the_vertical_rate_alone_and_prevents_most_nmacs():
    enc, resolver, alerter = _setup()
    pilot = pilot_models.PilotModel(delay=5.0, level=2, clear_s=10.0, dimension="vs", margin=0.0, vs_margin=300 * u.FPM)
    own0, intr = ef.unmitigated(enc)
    own, _ = ef.mitigated(enc, resolver, pilot, LIMITS, alerter)
    heading0 = np.arctan2(own0[:, :, 3], own0[:, :, 4])
    heading = np.arctan2(own[:, :, 3], own[:, :, 4])
    np.testing.assert_allclose(np.cos(heading - heading0), 1.0, atol=1e-9)  # straight tracks: heading kept
    assert np.abs(own[:, :, 5]).max() > 100 * u.FPM  # ... the vertical rate is what changed
    assert np.abs(own[:, :, 5]).max() <= LIMITS.max_climb + 1e-9
    base = outcomes.outcome(own0, intr, enc.own.t, alerter, 2, 500 * u.FT, 100 * u.FT)
    mit = outcomes.outcome(own, intr, enc.own.t, alerter, 2, 500 * u.FT, 100 * u.FT)
    assert mit.nmac.sum() <= base.nmac.sum() // 4, (mit.nmac.sum(), base.nmac.sum())


def _operator(deterministic: bool, coordination_below: int = 3):
    from config.safety import models as safety_models
    from tests.helpers import compose_config

    name = "pilot_degas_deterministic" if deterministic else "pilot_degas"
    cfg = compose_config(
        "scenario=safety_uncor", f"solver={name}", f"solver.coordination_below_level={coordination_below}"
    )
    return safety_models.pilot_of(cfg.solver)


def test_the_deterministic_operator_manoeuvres_8_s_after_a_warning_and_19_s_after_a_coordinated_alert():
    """DEGAS R6's own unit-test timing: 5 + 3 s without ATC coordination, 5 + 11 + 3 s with it; the
    state changes one step after the command.  The unit test drives the pilot model alone; inside
    DEGAS the alert reaches it through the M-of-N filter, which raises it one sample later."""
    import dataclasses

    from models.air.wellclear import dwc as wellclear

    enc, resolver, alerter = _setup()
    own0, intr = ef.unmitigated(enc)
    T, n = own0.shape[:2]
    lv = wellclear.evaluate(*outcomes.relative(own0.reshape(T * n, 6), intr.reshape(T * n, 6)), alerter).alert_level
    lv = lv.reshape(T, n)
    k_alert = np.argmax(lv >= 2, axis=0)
    for coord, delay, filtered in ((3, 19, False), (1, 8, False), (1, 9, True)):  # coordinated / never / filtered
        op = _operator(True, coord)
        assert op.alert_filter is not None
        op = op if filtered else dataclasses.replace(op, alert_filter=None)
        own, _, _, _ = ef.mitigated_operator(enc, resolver, op, LIMITS, alerter, np.random.default_rng(0))
        for e, k in enumerate(k_alert):
            np.testing.assert_allclose(own[: k + delay + 1, e], own0[: k + delay + 1, e])
            assert not np.allclose(own[k + delay + 1, e], own0[k + delay + 1, e]), (coord, e)


def test_the_stochastic_operator_prevents_most_nmacs_and_returns_only_when_the_return_is_clear():
    enc, resolver, alerter = _setup(n=24, seed=3)
    own0, intr = ef.unmitigated(enc)
    own, _, _, _ = ef.fly_mitigated(enc, resolver, _operator(False), LIMITS, alerter, np.random.default_rng(1))
    base = outcomes.outcome(own0, intr, enc.own.t, alerter, 2, 500 * u.FT, 100 * u.FT)
    mit = outcomes.outcome(own, intr, enc.own.t, alerter, 2, 500 * u.FT, 100 * u.FT)
    assert base.nmac.all() and mit.nmac.sum() <= base.nmac.sum() // 4, (mit.nmac.sum(), base.nmac.sum())
    again, _, _, _ = ef.fly_mitigated(enc, resolver, _operator(False), LIMITS, alerter, np.random.default_rng(1))
    np.testing.assert_array_equal(own, again)  # the same stream, the same flights


def _intruder_tcas():
    from config.safety import models as safety_models
    from tests.helpers import compose_config

    cfg = compose_config("scenario=safety_uncor", "scenario/intruder_equipage=tcas2")
    return safety_models.intruder_tcas_of(cfg.scenario)


def test_an_intruder_with_tcas_flies_its_ras_with_the_standard_response_and_prevents_nmacs():
    """The ownship's DAA held off (a response after the encounter): only the intruder's TCAS II acts.
    Its heading is kept; its vertical speed leaves the track's no earlier than 5 s after
    its first RA and changes by at most 0.35 g a second; most NMACs are gone."""
    import dataclasses

    enc, resolver, alerter = _setup(n=20, seed=5)
    own0, intr0 = ef.unmitigated(enc)
    asleep = dataclasses.replace(_operator(True), initial_delay=(1000.0, 0.0))
    equip = _intruder_tcas()
    own, intr, first_ra, _ = ef.fly_mitigated(enc, resolver, asleep, LIMITS, alerter, np.random.default_rng(0), equip)
    np.testing.assert_allclose(own, own0)  # the ownship never manoeuvred
    turn = np.arctan2(intr[:, :, 3], intr[:, :, 4]) - np.arctan2(intr0[:, :, 3], intr0[:, :, 4])
    np.testing.assert_allclose(np.cos(turn), 1.0, atol=1e-9)  # the heading kept: TCAS is vertical only
    assert np.isfinite(first_ra).all()
    dvs = np.abs(np.diff(intr[:, :, 5], axis=0))
    assert dvs.max() <= equip.logic.accel_change + 1e-9 and dvs.max() > 0
    for e, t_ra in enumerate(first_ra):
        k = int(t_ra + equip.logic.delay_initial)
        np.testing.assert_allclose(intr[: k + 1, e, 5], intr0[: k + 1, e, 5])
    base = outcomes.outcome(own0, intr0, enc.own.t, alerter, 2, 500 * u.FT, 100 * u.FT)
    mit = outcomes.outcome(own, intr, enc.own.t, alerter, 2, 500 * u.FT, 100 * u.FT)
    assert base.nmac.all() and mit.nmac.sum() <= base.nmac.sum() // 2, (mit.nmac.sum(), base.nmac.sum())
    with np.testing.assert_raises(ValueError):  # the fixed-delay pilot does not fly against a responding intruder
        pilot = pilot_models.PilotModel(delay=5.0, level=2, clear_s=10.0, dimension="hdir", margin=0.0, vs_margin=0.0)
        ef.fly_mitigated(enc, resolver, pilot, LIMITS, alerter, np.random.default_rng(0), equip)


OWN = TrackLimits(**{**LIMITS.__dict__, "max_turn_rate": np.radians(3.0), "max_vs_accel": 0.25 * u.G0})


def test_the_ownship_flies_its_manoeuvres_within_its_own_performance():
    """With a turn-rate limit (3 deg/s) and a vertical acceleration (0.25 g) every mitigated flight
    stays within them; the same flights with the bank alone (30 deg at 146 kt: 4 deg/s) turn faster,
    so the check can fail."""
    enc, resolver, alerter = _setup()
    for pilot in (_operator(False), _operator(True)):
        own, _, _, first = ef.fly_mitigated(
            enc, resolver, pilot, LIMITS, alerter, np.random.default_rng(3), None, None, OWN
        )
        ext = outcomes.flown_extremes(own, enc.own.t)
        assert (ext[("max_turn_rate", "deg_s")] <= 3.0 + 1e-6).all()
        assert (ext[("max_vertical_accel", "g")] <= 0.25 + 1e-6).all()
        assert (first > 0).all() and set(np.asarray(ef.MANOEUVRES)[first]) <= set(ef.MANOEUVRES[1:5])
        bank_only, _, _, _ = ef.fly_mitigated(enc, resolver, pilot, LIMITS, alerter, np.random.default_rng(3))
        assert outcomes.flown_extremes(bank_only, enc.own.t)[("max_turn_rate", "deg_s")].max() > 3.5


def test_flown_extremes_read_the_turn_and_the_vertical_acceleration_of_the_states():
    t = np.arange(4.0)
    trk = np.radians([350.0, 355.0, 1.0, 1.0])  # 5 deg/s, then 6 deg/s across north, then none
    vz = np.array([0.0, 1.0, 3.0, 3.0])  # 2 m/s^2 at most
    st = np.zeros((4, 1, 6))
    st[:, 0, 3], st[:, 0, 4], st[:, 0, 5] = 50 * np.sin(trk), 50 * np.cos(trk), vz
    ext = outcomes.flown_extremes(st, t)
    assert np.isclose(ext[("max_turn_rate", "deg_s")][0], 6.0)
    assert np.isclose(ext[("max_vertical_accel", "g")][0], 2.0 / u.G0)


def test_r6_prefers_a_turn_by_the_ownship_maximum_rates_as_its_simulink_lookups_index_prob_turn():
    """uas_pilot_model_r6.slx: rows by |max vertical rate| (-1, 1e-6, 1000 + 1e-6 ft/min), columns by
    |max turn rate| (-1, 1e-6, 2 + 1e-6 deg/s), flat lookups; R6's default table."""
    op = _operator(False)
    fpm, dps = u.FPM, np.radians(1.0)
    assert pilot_models.turn_preference(op, 3 * dps, 3000 * fpm) == 0.4
    assert pilot_models.turn_preference(op, 3 * dps, 1000 * fpm) == 0.65  # 1000 is not above 1000 + 1e-6
    assert pilot_models.turn_preference(op, 3 * dps, 500 * fpm) == 0.65
    assert pilot_models.turn_preference(op, 2 * dps, 500 * fpm) == 0.5  # 2 deg/s: the middle column
    assert pilot_models.turn_preference(op, 3 * dps, 0.0) == 1.0  # cannot climb: always turn
    assert pilot_models.turn_preference(op, 0.0, 500 * fpm) == 0.0  # cannot turn: never
    assert pilot_models.turn_preference(op, -3 * dps, -3000 * fpm) == 0.4  # magnitudes (R6's Abs)


def test_r6s_altitude_manoeuvre_climbs_or_descends_at_500_fpm_to_a_target_and_levels():
    """solver.dimensions=[alt]: every manoeuvre is an altitude target flown at R6's 500 ft/min (the
    level tracks of _setup have no vertical speed of their own) and held once reached."""
    import dataclasses

    enc, resolver, alerter = _setup(n=12, seed=2)
    op = dataclasses.replace(_operator(False), dimensions=("alt",))
    own, _, _, first = ef.mitigated_operator(enc, resolver, op, LIMITS, alerter, np.random.default_rng(1))
    vz = own[:, :, 5]
    assert np.abs(vz).max() <= 500 * u.FPM + 1e-9
    moved = np.abs(own[-1, :, 2] - own[0, :, 2]) > 100 * u.FT
    assert moved.sum() >= 6 and set(np.asarray(ef.MANOEUVRES)[first[moved]]) <= {"climb", "descend"}
    assert np.abs(vz[-1, moved]).max() < 50 * u.FPM  # level again at the end


def test_slowc_is_degas_formula_on_a_geometry_zero_outside_and_100_at_coincidence():
    """DEGAS's SLoWC unit test formula (DMOD 4000 ft, tau_mod 35 s, h* 450 ft) on states: at the
    closest point of a head-on pass (rdot 0) 100 ft apart and 100 ft above, r = HMD = 100 ft."""
    from types import SimpleNamespace

    ft = u.FT
    th = SimpleNamespace(dthr=4000 * ft, tthr=35.0, zthr=450 * ft)
    own = np.array([[[0.0, 0.0, 1000.0, 0.0, 50.0, 0.0]]])
    intr = np.array([[[100 * ft, 0.0, 1000.0 + 100 * ft, 0.0, -50.0, 0.0]]])
    hp = rp = 100 / 4000
    vp = 100 / 450
    fg1 = np.sqrt(hp**2 + (1 - hp**2) * vp**2)
    want = (1 - np.sqrt(fg1**2 + (1 - fg1**2) * rp**2)) * 100
    assert outcomes.slowc(own, intr, th)[0, 0] == pytest.approx(want)
    assert outcomes.slowc(own, own.copy(), th)[0, 0] == pytest.approx(100.0)
    far = intr.copy()
    far[..., 2] += 500 * ft  # 600 ft apart vertically: outside h*
    assert outcomes.slowc(own, far, th)[0, 0] == 0.0


def test_an_intruder_manoeuvres_before_tca_when_a_turn_or_a_climb_starts_or_stops_before_it():
    """getNominalManeuvers.m: a change of the turning (climbing) state before TCA."""
    from models.air.safety.tracks import Tracks

    T, k = 181, 150
    t = np.arange(T, dtype=float)
    trk = np.zeros((T, 4))
    trk[50:, 1] = np.radians(2.0) * (t[50:] - 49)  # turns from 50 s on: before TCA
    trk[160:, 2] = np.radians(2.0) * (t[160:] - 159)  # turns from 160 s on: after TCA
    h = np.full((T, 4), 1000.0)
    h[100:, 3] = 1000.0 + 2.0 * (t[100:] - 99)  # climbs from 100 s on
    z = np.zeros((T, 4))
    tr = Tracks(t=t, ids=(0, 1, 2, 3), x=z, y=z, h=h, trk=trk, tas=z + 50, vs=z)
    turns, vertical = outcomes.manoeuvres_before(tr, k)
    assert turns.tolist() == [False, True, False, False] and vertical.tolist() == [False, False, False, True]
