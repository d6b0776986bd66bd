"""SC-228's sensor models (DO-365 Appendix Q as DEGAS's SC228_AdsbModel, SC228_RadarModel and
SC228_ActiveSurveillanceModel fly them): ADS-B errors that are nearly a bias over an encounter, NACp 7 /
NACv 2 sigmas, 25 ft altitude steps with ICAO altimetry biases, its report probabilities; radar biases
uniform per encounter; active surveillance's bearing sectors, range offset and coloured range error."""

import numpy as np
import pandas as pd
import pytest

from pipeline.encounters.cli import main


@pytest.fixture(scope="module")
def errors(tmp_path_factory):
    out = {}
    for name in ("adsb_sc228", "adsb"):
        f = tmp_path_factory.mktemp(name) / "err.parquet"
        assert main(["sensor", name, "--n", "1500", "--seconds", "600", "--seed", "3", "--out", str(f)]) == 0
        out[name] = pd.read_parquet(f)
    return out


def _lag_correlation(frame, column, lag):
    w = frame.pivot(index="t_s", columns="track", values=column).to_numpy()
    a, b = w[:-lag].ravel(), w[lag:].ravel()
    ok = np.isfinite(a) & np.isfinite(b)
    return np.corrcoef(a[ok], b[ok])[0, 1], int(w.shape[1])


def test_the_horizontal_error_is_gauss_markov_with_a_300_s_time_constant(errors):
    rho, n = _lag_correlation(errors["adsb_sc228"], "err_e_m", 60)
    half = 4 * (1 - np.exp(-2 * 60 / 300)) / np.sqrt(n)  # four standard errors of a correlation over n tracks
    assert abs(rho - np.exp(-60 / 300)) < half, (rho, np.exp(-60 / 300), half)
    white, _ = _lag_correlation(errors["adsb"], "err_e_m", 60)  # the check can fail: white errors
    assert abs(white) < 0.05 and abs(white - np.exp(-60 / 300)) > half


def test_the_sigmas_are_nacp_7_and_nacv_2_and_the_altitude_steps_25_ft(errors):
    f = errors["adsb_sc228"]
    for col, sigma in (("err_e_m", 185.2 / 2.4477), ("err_n_m", 185.2 / 2.4477), ("err_ve_mps", 3.0 / 2.4477)):
        assert f[col].std() == pytest.approx(sigma, rel=0.06), col
    assert errors["adsb"]["err_e_m"].std() == pytest.approx(92.6 / 2.4477, rel=0.06)  # NACp 8: half of it


def test_the_altitude_error_is_an_altimetry_bias_per_encounter_then_25_ft_steps(errors):
    """Both aircraft at 1,000 m (3,281 ft: ICAO layer 2, lambda_1 38 ft, lambda_2 60 ft, p_1 0.32): the
    ownship's bias has lambda_1, the intruder's the mixture, so the reported altitude is off by a
    constant per encounter whose variance is 2 (38^2 + 0.32 38^2 + 0.68 60^2) ft^2 plus the rounding's."""
    u = errors["adsb_sc228"].groupby("track").err_u_m
    assert u.std().max() < 1e-9  # constant within an encounter: a bias, not noise
    var_ft2 = 2 * (38**2 + 0.32 * 38**2 + 0.68 * 60**2) + 25**2 / 12
    assert u.mean().std() == pytest.approx(np.sqrt(var_ft2) * 0.3048, rel=0.06)
    steps = (errors["adsb_sc228"].err_u_m.dropna() / 0.3048).to_numpy()
    assert np.abs(steps).max() > 100  # not the +-12.5 ft of rounding alone


def test_altimetry_biases_are_drawn_from_the_icao_table():
    """The bias of a good altimeter is Laplace(lambda_1); without one, lambda_1 with p_1 else lambda_2;
    the layer of the first altitude with upper edges exclusive (2300 ft is layer 2)."""
    from models.air.surveillance import altimetry

    t = altimetry.icao_annex10()
    rng = np.random.default_rng(7)
    for alt_ft, l1, l2, p1 in ((1000.0, 35, 60, 0.391), (2300.0, 38, 60, 0.320), (30000.0, 72, 101, 0.610)):
        alt = np.full(200_000, alt_ft * 0.3048)
        good = np.abs(altimetry.draw_bias(t, alt, True, rng)).mean() / 0.3048
        mixed = np.abs(altimetry.draw_bias(t, alt, False, rng)).mean() / 0.3048
        assert good == pytest.approx(l1, rel=0.02), alt_ft
        assert mixed == pytest.approx(p1 * l1 + (1 - p1) * l2, rel=0.02), alt_ft


def test_p_nmac_under_altimetry_error_integrates_the_two_laplace_biases():
    """Against a numerical convolution of the two densities (not the closed form under test): P(|v + e1 -
    e2| <= 100 ft) for equal and unequal scales; 0 outside the HMD; the mixture for a Mode C aircraft."""
    from models.air.surveillance import altimetry

    x = np.linspace(-2000, 2000, 40001)  # ft
    dx = x[1] - x[0]

    def numeric(v, l1, l2):
        f1, f2 = np.exp(-np.abs(x) / l1) / (2 * l1), np.exp(-np.abs(x) / l2) / (2 * l2)
        d = np.convolve(f1, f2[::-1], mode="same") * dx  # density of e1 - e2 on x
        return d[np.abs(v + x) <= 100].sum() * dx

    for v, l1, l2 in ((0.0, 35.0, 35.0), (60.0, 35.0, 60.0), (-150.0, 43.0, 69.0), (400.0, 94.0, 101.0)):
        got = altimetry.p_within(v * 0.3048, 100 * 0.3048, l1 * 0.3048, l2 * 0.3048)
        assert got == pytest.approx(numeric(v, l1, l2), abs=2e-3), (v, l1, l2)
    t = altimetry.icao_annex10()
    h, v, alt = np.array([100.0, 200.0]), np.array([10.0, 10.0]), np.full(2, 500.0)  # m; layer 1
    both_s = altimetry.p_nmac(t, h, v, alt, 152.4, 30.48, True, True)
    assert both_s[1] == 0.0 and both_s[0] == pytest.approx(numeric(10 / 0.3048, 35, 35), abs=2e-3)
    mixed = altimetry.p_nmac(t, h, v, alt, 152.4, 30.48, True, False)[0]
    want = 0.391 * numeric(10 / 0.3048, 35, 35) + 0.609 * numeric(10 / 0.3048, 35, 60)
    assert mixed == pytest.approx(want, abs=2e-3) and mixed < both_s[0]


def test_at_least_one_report_in_3_s_within_10_nm_and_in_7_s_beyond():
    from config.surveillance.models import sensor_of
    from models.air.surveillance.sensors import measure
    from pipeline.compose import project_config

    s = sensor_of(project_config(["scenario=safety_uncor", "surveillance=adsb_sc228"]).surveillance)
    T, n = 400, 400
    for east_nm, window in ((5.0, 3), (15.0, 7)):
        own = np.zeros((T, n, 6))
        intr = own.copy()
        intr[..., 0] = east_nm * 1852
        z, _ = measure(s, own, intr, 1.0, np.random.default_rng(int(east_nm)))
        got = np.isfinite(z[..., 0])
        windows = np.lib.stride_tricks.sliding_window_view(got, window, axis=0).any(axis=-1)
        assert windows.mean() == pytest.approx(0.95, abs=0.01), (east_nm, windows.mean())
    intr[..., 0] = 25 * 1852  # beyond its 20 NM: nothing
    z, _ = measure(s, own, intr, 1.0, np.random.default_rng(0))
    assert np.isnan(z).all()


def test_an_adsb_error_field_on_another_sensor_is_refused():
    from config.errors import UserError
    from tests.helpers import compose_config

    for sensor, field in (
        ("radar", "near_range_nmi=5"),
        ("radar", "altimetry_error=icao_annex10"),
        ("adsb", "range_offset_ft=100"),
        ("adsb", "azimuth_sd_nose_deg=9"),
        ("active", "elevation_bias_max_deg=1"),
    ):
        with pytest.raises(UserError) as err:
            compose_config(
                "scenario=safety_uncor", "detector=do365b", f"surveillance={sensor}", f"surveillance.{field}"
            )
        assert f"surveillance.{field.split('=')[0]}" in str(err.value), (sensor, field)


def test_a_radar_bias_stays_within_an_encounter_and_differs_between_them(tmp_path):
    """radar_sc228 (SC228_RadarModel): the intruder 5 NM abeam, so the range error lies east; per
    encounter the mean error is its bias, uniform on [-15.24, 15.24] m as prepareProperties draws it
    (sd 15.24 / sqrt 3; a normal of sd 15.24 m would put a third of them beyond), the spread about it
    the random error (21.34 m); the radar without biases has encounter means near 0."""
    means = {}
    for name in ("radar_sc228", "radar"):
        f = tmp_path / f"{name}.parquet"
        assert main(["sensor", name, "--n", "400", "--seconds", "120", "--seed", "5", "--out", str(f)]) == 0
        frame = pd.read_parquet(f)
        by = frame.groupby("track").err_e_m
        means[name] = by.mean()
        if name == "radar_sc228":
            assert by.std().median() == pytest.approx(21.34, rel=0.1)
            assert means[name].std() == pytest.approx(15.24 / np.sqrt(3), rel=0.15)
            assert (means[name].abs() > 15.24 + 4 * 21.34 / np.sqrt(121)).mean() < 0.01
    assert means["radar"].std() < 3.0  # 50 ft of white noise over 121 reports: about 1.4 m


def test_the_sc228_radar_sees_nothing_closer_than_4000_ft():
    from config.surveillance.models import sensor_of
    from models.air.surveillance.sensors import measure
    from pipeline.compose import project_config

    s = sensor_of(project_config(["scenario=safety_uncor", "detector=do365b", "surveillance=radar_sc228"]).surveillance)
    own = np.zeros((30, 50, 6))
    own[..., 4] = 50.0
    intr = own.copy()
    for east_ft, seen in ((3000.0, False), (5000.0, True)):
        intr[..., 0] = east_ft * 0.3048
        z, _ = measure(s, own, intr, 1.0, np.random.default_rng(0))
        assert np.isfinite(z).any() == seen


def _active(own_v=(0.0, 50.0), where=(0.0, 9260.0, 0.0), T=200, n=300, seed=0):
    """Raw active_sc228 reports of an intruder at ``where`` (m, ENU from the ownship), the ownship flying
    ``own_v`` (m/s), with the truth and the bearing and range errors."""
    from config.surveillance.models import sensor_of
    from models.air.surveillance.sensors import measure
    from pipeline.compose import project_config

    s = sensor_of(project_config(["scenario=safety_uncor", "surveillance=active_sc228"]).surveillance)
    own = np.zeros((T, n, 6))
    own[..., 2] = 1000.0
    own[..., 3], own[..., 4] = own_v
    intr = own.copy()
    intr[..., :3] += np.asarray(where)
    z, R = measure(s, own, intr, 1.0, np.random.default_rng(seed))
    d = z - own[..., :3]
    truth = np.asarray(where)
    b_err = np.degrees(
        (np.arctan2(d[..., 0], d[..., 1]) - np.arctan2(truth[0], truth[1]) + np.pi) % (2 * np.pi) - np.pi
    )
    return z, R, b_err, np.linalg.norm(d, axis=-1) - np.linalg.norm(truth)


def test_active_surveillance_bearing_error_is_9_deg_on_the_nose_and_15_elsewhere_clipped_at_3_sigma():
    """DEGAS's lookup is on the relative bearing: [-10, 10) deg 9 deg (at most 27), 15 deg elsewhere (at
    most 45); a 3-sigma clip leaves 0.9866 of the sigma."""
    clip = 0.98658
    _, R, ahead, _ = _active(where=(0.0, 9260.0, 0.0))
    _, _, abeam, _ = _active(where=(9260.0, 0.0, 0.0))
    assert np.nanstd(ahead) == pytest.approx(9 * clip, rel=0.03) and np.nanmax(np.abs(ahead)) <= 27 + 1e-6
    assert np.nanstd(abeam) == pytest.approx(15 * clip, rel=0.03) and np.nanmax(np.abs(abeam)) <= 45 + 1e-6
    assert np.nanmax(np.abs(abeam)) > 40  # the clip is at 3 sigma, not below
    _, _, turned, _ = _active(own_v=(50.0, 0.0), where=(0.0, 9260.0, 0.0))  # the same intruder, abeam now
    assert np.nanstd(turned) == pytest.approx(15 * clip, rel=0.03)


def test_active_surveillance_range_reads_125_ft_long_with_a_1_s_coloured_error():
    """Mode S: a fixed 125 ft offset (rng_bias_ft) and a Gauss-Markov error of sigma 15.24 m, tau 1 s;
    the reported variance counts both (sigma^2 + 38.1^2 m^2 in range)."""
    _, R, _, r_err = _active(where=(0.0, 3000.0, 0.0), T=400)
    assert np.nanmean(r_err) == pytest.approx(38.1, abs=1.0)
    assert np.nanstd(r_err) == pytest.approx(15.24, rel=0.04)
    e = r_err - np.nanmean(r_err)
    ok1 = np.isfinite(e[1:]) & np.isfinite(e[:-1])
    lag1 = np.corrcoef(e[1:][ok1], e[:-1][ok1])[0, 1]
    assert lag1 == pytest.approx(np.exp(-1.0), abs=0.03)  # white noise would give 0
    ok = np.isfinite(R[..., 1, 1])
    # along north the range's variance, plus the bearing's where the reported bearing is off the nose
    assert np.sqrt(R[..., 1, 1][ok]).min() == pytest.approx(np.hypot(15.24, 38.1), rel=1e-3)


def test_active_surveillance_sees_15_6_nm_and_15_deg_above_to_20_below_with_p_095():
    got = lambda where: np.isfinite(_active(where=where, T=100, n=100)[0][..., 0])  # noqa: E731
    assert got((0.0, 15.0 * 1852, 0.0)).mean() == pytest.approx(0.95, abs=0.01)
    assert not got((0.0, 16.0 * 1852, 0.0)).any()
    h = 5000.0
    for deg, seen in ((14.0, True), (16.0, False), (-19.0, True), (-21.0, False)):
        assert got((0.0, h, h * np.tan(np.radians(deg)))).any() == seen, deg
