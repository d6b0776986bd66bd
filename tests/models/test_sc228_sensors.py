"""SC-228's ADS-B model (DO-365 Appendix Q as DEGAS's SC228_AdsbModel flies it): errors that are nearly
a bias over an encounter, NACp 7 / NACv 2 sigmas, 25 ft altitude steps, and its report probabilities."""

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
    u = f.err_u_m.dropna()
    assert u.abs().max() <= 25 * 0.3048 / 2 + 1e-9 and u.abs().max() > 1.0  # rounding to 25 ft, not exact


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

    with pytest.raises(UserError) as err:
        compose_config("scenario=safety_uncor", "detector=do365b", "surveillance=radar", "surveillance.error_tau_s=300")
    assert "surveillance.error_tau_s" in str(err.value)


def test_a_radar_bias_stays_within_an_encounter_and_differs_between_them(tmp_path):
    """radar_sc228 (SC228_RadarModel): the intruder 5 NM abeam, so the range error lies east; per
    encounter the mean error is its bias (sigma 15.24 m), the spread about it the random error
    (21.34 m); the radar without biases has encounter means near 0."""
    means = {}
    for name in ("radar_sc228", "radar"):
        f = tmp_path / f"{name}.parquet"
        assert main(["sensor", name, "--n", "400", "--seconds", "120", "--seed", "5", "--out", str(f)]) == 0
        frame = pd.read_parquet(f)
        by = frame.groupby("track").err_e_m
        means[name] = by.mean()
        if name == "radar_sc228":
            assert by.std().median() == pytest.approx(21.34, rel=0.1)
            assert means[name].std() == pytest.approx(15.24, rel=0.15)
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
