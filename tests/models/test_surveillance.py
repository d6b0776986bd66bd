"""Surveillance sensors and the tracker (models.air.surveillance.sensors, models.air.surveillance.tracking) and the safety
kind's ``surveillance`` group."""

import math

import numpy as np
import pandas as pd
import pytest

from config.errors import ConfigError
from models.air.surveillance import tracking
from models.air.surveillance.sensors import SIGMA_95, Sensor, covered, measure
from pipeline.compose import project_config

T, N = 121, 4000


def _straight(n=N, t_len=T, gap=20000.0):
    """Head-on pairs: the ownship north at 100 m/s from the origin, intruders from ``gap`` m ahead
    flying south at 100 m/s with some lateral and vertical offsets."""
    t = np.arange(t_len)[:, None]
    rng = np.random.default_rng(3)
    own = np.zeros((t_len, n, 6))
    own[..., 1], own[..., 2], own[..., 4] = 100.0 * t, 1000.0, 100.0
    intr = np.zeros((t_len, n, 6))
    intr[..., 0] = rng.uniform(-500, 500, n)
    intr[..., 1] = gap - 100.0 * t
    intr[..., 2] = 1000.0 + rng.uniform(-200, 200, n)
    intr[..., 4] = -100.0
    return own, intr


def _adsb(**kw):
    p = dict(update=1.0, latency=0.0, range_max=1e9, az_half=math.pi, el_half=math.pi / 2, p_detect=1.0)
    p.update(sigma_pos_h=92.6 / SIGMA_95, sigma_pos_v=7.6, sigma_vel_h=10 / SIGMA_95, sigma_vel_v=7.8)
    p.update(kw)
    return Sensor("adsb", **p)


def _radar(**kw):
    p = dict(update=1.0, latency=0.0, range_max=6.7 * 1852, az_half=math.radians(110), el_half=math.radians(15))
    p.update(p_detect=1.0, sigma_range=15.24, sigma_az=math.radians(1), sigma_el=math.radians(1))
    p.update(kw)
    return Sensor("radar", **p)


def test_radar_sees_only_inside_its_field_of_regard_and_range():
    own, intr = _straight(n=4)
    behind = intr.copy()
    behind[..., 1] = own[..., 1] - 3000.0  # 3 km behind, inside the range
    assert not covered(_radar(), own, behind).any()
    assert covered(_radar(az_half=math.pi), own, behind).all()  # all round: seen
    ahead = covered(_radar(), own, intr)
    gap = np.hypot(intr[..., 0] - own[..., 0], intr[..., 1] - own[..., 1])
    in_front = intr[..., 1] > own[..., 1] + 500.0  # well inside +-110 deg of the track
    in_range = np.hypot(gap, intr[..., 2] - own[..., 2]) <= 6.7 * 1852
    assert (
        np.array_equal(ahead[in_front], in_range[in_front])
        and in_range[in_front].any()
        and not ahead[~in_front & (intr[..., 1] < own[..., 1])].any()
    )
    high = intr.copy()
    high[..., 2] = own[..., 2] + 0.5 * gap  # 26.6 deg up: outside +-15 deg
    assert not covered(_radar(), own, high).any()


def test_report_errors_have_the_stated_spread():
    own, intr = _straight()
    rng = np.random.default_rng(0)
    z, R = measure(_adsb(), own, intr, 1.0, rng)
    e = z - intr
    assert np.std(e[..., 0]) == pytest.approx(92.6 / SIGMA_95, rel=0.02)  # NACp 8: 95 % of 2-D errors within 92.6 m
    inside = np.hypot(e[..., 0], e[..., 1]) <= 92.6
    assert inside.mean() == pytest.approx(0.95, abs=0.005)
    assert np.allclose(R[0, 0], np.diag(np.diag(R[0, 0])))
    z, R = measure(_radar(range_max=1e9), own, intr, 1.0, rng)
    d = intr[..., :3] - own[..., :3]
    r_true = np.linalg.norm(d, axis=-1)
    r_meas = np.linalg.norm(z - own[..., :3], axis=-1)
    assert np.nanstd(r_meas - r_true) == pytest.approx(15.24, rel=0.03)
    # the reported covariance is the conversion's: whitened errors have unit variance
    w = np.linalg.solve(np.linalg.cholesky(R[:60]), (z[:60] - intr[:60, :, :3])[..., None])[..., 0]  # ahead: reported
    assert np.var(w) == pytest.approx(1.0, abs=0.1)  # to first order: R is the Jacobian at the report, not the truth


def test_adsb_latency_shifts_the_reports_back_along_the_track():
    own, intr = _straight(n=500)
    z, _ = measure(
        _adsb(latency=0.6, sigma_pos_h=0.0, sigma_pos_v=0.0, sigma_vel_h=0.0, sigma_vel_v=0.0),
        own,
        intr,
        1.0,
        np.random.default_rng(1),
    )
    assert np.allclose(z[..., 1] - intr[..., 1], 60.0)  # 0.6 s at 100 m/s southbound: 60 m north


def test_tracker_is_consistent_and_declares_after_its_reports():
    """NEES of the filtered position/velocity on straight flights averages the state size (6) when the
    filter's model is the truth's (no manoeuvre noise) -- the covariance the SUM detector is fed is the
    filter's real error -- and fails when the noise is misstated."""
    own, intr = _straight()
    tr = tracking.Tracker(accel_sd_h=1e-4, accel_sd_v=1e-4, confirm=3, coast=5.0)
    v = tracking.view(_adsb(), tr, own, intr, 1.0, np.random.default_rng(2))
    assert np.all(v.t_declared == 2.0) and not v.declared[:2].any() and v.declared[2:].all()
    z, R = measure(_adsb(), own, intr, 1.0, np.random.default_rng(2))
    est, P, _ = tracking.track(tr, z, R, 1.0)
    e = (est - intr)[20:]
    nees = np.einsum("...i,...ij,...j->...", e, np.linalg.inv(P[20:]), e)
    assert nees.mean() == pytest.approx(6.0, rel=0.1)
    _, P_wrong, _ = tracking.track(tr, z, R / 9.0, 1.0)  # the filter told the sensor is 3x better than it is
    nees_wrong = np.einsum("...i,...ij,...j->...", e, np.linalg.inv(P_wrong[20:]), e)
    assert nees_wrong.mean() > 20.0


def test_radar_track_declared_when_the_intruder_enters_range():
    own, intr = _straight(n=200, gap=30000.0)
    tr = tracking.Tracker(accel_sd_h=1.0, accel_sd_v=0.5, confirm=3, coast=5.0)
    v = tracking.view(_radar(), tr, own, intr, 1.0, np.random.default_rng(4))
    # closing at 200 m/s from 30 km: inside 6.7 NM (12408 m) after about 88 s, declared 2 s later
    assert np.all((v.t_declared >= 88.0) & (v.t_declared <= 91.0))
    assert np.all(np.isfinite(v.sigmas[v.declared]))


def test_no_track_means_no_alert():
    from stages.safety import chain

    own, intr = _straight(n=50, gap=3000.0)  # close: every pair alerts on the truth
    alerter = chain.alerter(project_config(["scenario=safety_uncor"]))
    tr = tracking.Tracker(1.0, 0.5, 3, 5.0)
    v = tracking.view(_adsb(p_detect=1e-9), tr, own, intr, 1.0, np.random.default_rng(5))  # nothing arrives
    k = np.zeros(50, dtype=int)
    res = v.evaluate(own[0], intr[0], alerter, k, np.arange(50))
    assert (res.alert_level == 0).all()
    seen = tracking.view(_adsb(), tr, own, intr, 1.0, np.random.default_rng(5))
    assert (seen.evaluate(own[10], intr[10], alerter, np.full(50, 10), np.arange(50)).alert_level > 0).all()


@pytest.mark.parametrize(
    "overrides,field",
    [
        (["surveillance=radar"], "surveillance.alerter_index"),  # radar-only needs the non-cooperative alerter
        (
            ["surveillance=radar", "detector=do365b", "surveillance.field_of_regard_az_deg=400"],
            "surveillance.field_of_regard_az_deg",
        ),
        (
            ["surveillance=radar", "detector=do365b", "surveillance.field_of_regard_el_deg=-1"],
            "surveillance.field_of_regard_el_deg",
        ),
        (["surveillance=adsb", "surveillance.nacp=3"], "surveillance.nacp"),
        (["surveillance=adsb", "surveillance.p_detect=0"], "surveillance.p_detect"),
        (["surveillance=active", "surveillance.azimuth_sd_deg=-2"], "surveillance.azimuth_sd_deg"),
        (["surveillance=adsb", "surveillance.tracker.confirm_reports=0"], "surveillance.tracker.confirm_reports"),
    ],
)
def test_bad_surveillance_values_name_the_field(overrides, field):
    with pytest.raises(ConfigError, match=field.replace(".", r"\.")):
        project_config(["scenario=safety_uncor", *overrides])


def test_surveillance_is_refused_where_it_is_not_flown():
    for kind in ("scenario=traffic", "scenario=ship_head_on"):
        with pytest.raises(ConfigError, match="surveillance"):
            project_config([kind, "surveillance=adsb"])
    with pytest.raises(ConfigError, match="surveillance"):
        project_config(["detector=ca", "surveillance=adsb"])  # the conflict alert takes no sensor


def test_the_air_kind_alerts_through_the_sensor():
    """Case 1 (head-on): with ADS-B the pair rows and the true LoWC are those of the true states and the
    first corrective alert within a few seconds of theirs; a radar, declaring at 6.7 NM, alerts later."""
    from config.air import models as air_models
    from config.surveillance import models as surveillance_models
    from stages.air import detect, simulate

    def rows(overrides):
        cfg = project_config(overrides)
        sim = simulate.run(air_models.plan_of(cfg.scenario), air_models.performance_of(cfg.vehicle))
        dp = air_models.detector_of(cfg.detector)
        sv = cfg.surveillance
        sensing = None if sv is None else (surveillance_models.sensor_of(sv), surveillance_models.tracker_of(sv))
        if sv is not None and sv.alerter_index is not None:
            import dataclasses

            dp = dataclasses.replace(dp, alerter=air_models.alerter_of(cfg.detector, sv.alerter_index))
        return detect.run(sim, dp, sensing, 0).pairs

    truth, adsb = rows([]), rows(["surveillance=adsb"])
    assert truth[["step", "ownship", "traffic"]].equals(adsb[["step", "ownship", "traffic"]])
    assert (truth.wcv_violation == adsb.wcv_violation).all() and truth.wcv_violation.any()
    first = lambda d: d[d.alert_level >= 2].time_s.min()  # noqa: E731
    assert abs(first(adsb) - first(truth)) <= 5.0 and (adsb.track_err_h_nmi.dropna() > 0).all()
    radar = rows(["surveillance=radar", "detector=do365b"])
    assert first(radar) > first(truth) + 20.0


def _batch(overrides, n=60):
    from config.resolvers import models as resolver_models
    from config.safety import models as safety_models
    from models.air.resolution.resolvers import BandsResolver
    from stages.safety import chain, simulate

    cfg = project_config(["scenario=safety_uncor", f"scenario.n_encounters={n}", *overrides])
    resolver = BandsResolver(name=cfg.solver.name, bands=resolver_models.bands_params_of(cfg.solver.bands), start_wcs=1)
    prm = chain.batch_params(cfg)
    return simulate.run(
        safety_models.intruder_source(cfg.scenario).path,
        prm,
        resolver,
        safety_models.pilot_of(cfg.solver),
        chain.alerter(cfg),
    )[0]


def test_a_nearly_perfect_sensor_alerts_as_perfect_surveillance():
    """ADS-B at its best categories (NACp 11, NACv 4), no latency, every report: most encounters alert
    within 1 s of the true states' alert (the track needs its 3 reports, 2 s, first; NACv 4 still leaves
    about 45 fpm of vertical-rate error, which moves marginal alerts), the batch's draws are unchanged,
    and a poor sensor moves the alerts."""
    perfect = _batch([])
    tiny = ["surveillance=adsb", "surveillance.nacp=11", "surveillance.nacv=4", "surveillance.latency_s=0"]
    tiny += [
        "surveillance.p_detect=1",
        "surveillance.altitude_sd_ft=0.1",
        "surveillance.tracker.accel_sd_h_mps2=5",
        "surveillance.tracker.accel_sd_v_mps2=5",
    ]
    near = _batch(tiny)
    assert np.array_equal(perfect.hmd_ft, near.hmd_ft)
    both = perfect.t_alert_unmitigated_s.notna() & (perfect.t_alert_unmitigated_s > 3)
    same = np.isclose(perfect.t_alert_unmitigated_s[both], near.t_alert_unmitigated_s[both], atol=1.0)
    assert same.mean() >= 0.8 and both.sum() >= 10
    assert (perfect.t_declared_s == 0).all() and (near.t_declared_s == 2).all()
    poor = _batch(["surveillance=active", "surveillance.azimuth_sd_deg=20"])  # and a poor one does not
    assert not np.allclose(
        perfect.t_alert_unmitigated_s[both], poor.t_alert_unmitigated_s[both], atol=1.0, equal_nan=True
    )


def test_radar_batch_reports_declaration_and_track_errors():
    f = _batch(["surveillance=radar", "detector=do365b_sum"])
    alerted = f.t_alert_unmitigated_s.notna()
    assert (f.t_declared_s > 0).any() and alerted.any()
    assert np.isfinite(f.track_err_h_ft[alerted]).all() and (f.track_err_h_ft[alerted] > 0).all()
    assert f.track_err_h_ft[~alerted].isna().all()


def test_an_unequipped_ownship_changes_nothing_unless_the_intruder_has_tcas():
    """solver=unequipped: the ownship never manoeuvres (its alerts still recorded), so without TCAS the
    mitigated flight is the unmitigated one; with a TCAS II intruder its RAs alone resolve encounters."""
    alone = _batch(["solver=unequipped"], n=80)
    for c in ("nmac", "lowc", "min_h"):
        a, b = (
            alone[f"{c}_unmitigated" if c != "min_h" else "min_h_unmitigated_ft"],
            alone[f"{c}_mitigated" if c != "min_h" else "min_h_mitigated_ft"],
        )
        assert np.array_equal(a.to_numpy(), b.to_numpy()), c
    assert alone.t_alert_unmitigated_s.notna().any()
    tcas = _batch(["solver=unequipped", "scenario/intruder_equipage=tcas2"], n=80)
    assert tcas.t_intruder_ra_s.notna().any()
    assert (tcas.min_h_mitigated_ft != tcas.min_h_unmitigated_ft).any() or (
        tcas.v_at_min_h_mitigated_ft != tcas.v_at_min_h_unmitigated_ft
    ).any()


def test_p_nmac_under_altimetry_error_is_a_chance_per_encounter_and_a_study_row():
    """scenario/altimetry=icao_annex10: each flight's P(NMAC) under altimetry error, 0 where the HMD is
    outside the cylinder, near 1 for a small vertical miss, small for a large one; the study's row is
    the weighted mean and its ratio; without the group there is no such column (the field acts)."""
    from stages.safety.metrics import event_labels, safety_metrics

    plain = _batch([], n=150)
    frame = _batch(["scenario/altimetry=icao_annex10"], n=150)
    assert "p_nmac_altimetry_unmitigated" not in plain
    pd.testing.assert_frame_equal(
        plain, frame.drop(columns=["p_nmac_altimetry_unmitigated", "p_nmac_altimetry_mitigated"])
    )
    for tag in ("unmitigated", "mitigated"):
        p, h, v = frame[f"p_nmac_altimetry_{tag}"], frame[f"min_h_{tag}_ft"], frame[f"v_at_min_h_{tag}_ft"].abs()
        assert ((p >= 0) & (p <= 1)).all()
        assert (p[h >= 500] == 0).all() and (h < 500).any()
        assert (p[(h < 500) & (v < 20)] > 0.6).all() and (p[(h < 500) & (v > 400)] < 0.01).all()
    rows = safety_metrics(frame, 200, 0, event_labels(500, 100)).set_index("metric")
    w = frame.weight
    want = (w * frame.p_nmac_altimetry_mitigated).sum() / (w * frame.p_nmac_altimetry_unmitigated).sum()
    assert rows.loc["nmac_altimetry", "ratio"] == pytest.approx(want)
    assert rows.loc["nmac_altimetry", "ratio_ci_low"] <= want <= rows.loc["nmac_altimetry", "ratio_ci_high"]
