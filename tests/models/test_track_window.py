"""Track maintenance (models.sea.track_window) with the closed loop's radar: the paper's clutter
(lambda = 0.01 m^-2 around the detection), P_D = 0.95, sigma_R = 1.2 m, one scan per second."""

from functools import lru_cache

import numpy as np

from config.sea import models as sea_models
from models.sea import pdaf, radar, track_window
from pipeline.compose import project_config
from stages.sea import detect


@lru_cache(maxsize=None)
def _radar(overrides):
    return sea_models.radar_of(project_config(["scenario=ship_head_on", *overrides]).detector)


def _loop(seed, x0, scans=120, overrides=()):
    """A target holding course and speed, scanned and tracked with the shipped detector config; returns
    (track error per scan, restart times)."""
    det = _radar(tuple(overrides))
    prm = detect.filter_params(det, det.period_s)
    chol = np.linalg.cholesky(prm.R)
    rng = np.random.default_rng(seed)
    truth = np.array([0.0, 0.0, 2.4, -1.1])
    x, P = np.asarray(x0, float), det.p0 * np.eye(4)
    win = track_window.TrackWindow(det.track_window)
    err = []
    for k in range(1, scans + 1):
        truth[:2] += truth[2:] * det.period_s
        pts, _ = radar.scan(
            rng, truth[:2], chol, det.p_detect, det.clutter_density, det.clutter_half_width_m, det.clutter_center
        )
        st = pdaf.step(x, P, pts, prm)
        win.add(k * det.period_s, pts)
        x, P = win.check(st.x, st.P, k * det.period_s)
        err.append(float(np.hypot(*(x[:2] - truth[:2]))))
    return np.array(err), win.restarts


def _recovered_by(err):
    """First scan from which the error stays under 4 m for 5 scans (None: never)."""
    return next((k for k in range(len(err) - 4) if (err[k : k + 5] < 4.0).all()), None)


def test_a_track_started_off_its_target_is_restarted_onto_it():
    """Started 10 m off with a 1 m/s velocity error (a seduced track): with the window every run is back
    on its target once the 12-scan window is full plus a few scans; the PDAF alone stays lost in some."""
    on, off = [], []
    for seed in range(20):
        x0 = [7.0, -7.0, 3.2, -0.5]
        on.append(_recovered_by(_loop(seed, x0, scans=40)[0]))
        off.append(_recovered_by(_loop(seed, x0, scans=40, overrides=["detector.track_window.enabled=false"])[0]))
    assert all(k is not None and k <= 16 for k in on), on
    assert sum(k is None for k in off) >= 3, off  # the failure the window is there for


def test_a_track_on_its_target_is_left_alone_and_lost_less_often():
    """Started on the truth, 20 runs of 120 scans: restarts are rare, and scans with the track over 4 m
    off (seductions the PDAF runs into) are fewer than half of those without the window."""
    restarts, bad_on, bad_off = 0, 0, 0
    for seed in range(100, 120):
        err, r = _loop(seed, [0.0, 0.0, 2.4, -1.1])
        restarts += len(r)
        bad_on += int((err > 4.0).sum())
        bad_off += int(
            (_loop(seed, [0.0, 0.0, 2.4, -1.1], overrides=["detector.track_window.enabled=false"])[0] > 4.0).sum()
        )
    assert restarts <= 10 and bad_off > 0 and bad_on <= bad_off / 2, (restarts, bad_on, bad_off)


def test_disabled_window_keeps_the_pdaf_track():
    p = track_window.WindowParams(
        enabled=False,
        scans=5,
        restart_margin=8.0,
        restart_support=4,
        refine_passes=3,
        inlier_sigma=2.5,
        max_speed_mps=10.0,
        r_sd_m=1.2,
        p_detect=0.95,
        clutter_density=0.01,
    )
    w = track_window.TrackWindow(p)
    for t in range(1, 6):
        w.add(float(t), [[t * 1.0, 0.0]])
    x, P = np.array([50.0, 50.0, 0.0, 0.0]), np.eye(4)
    assert w.check(x, P, 5.0) == (x, P) and not w.restarts
    on = track_window.TrackWindow(p.__class__(**{**p.__dict__, "enabled": True}))
    for t in range(1, 6):
        on.add(float(t), [[t * 1.0, 0.0]])
    x2, P2 = on.check(x, P, 5.0)
    assert np.allclose(x2, [5.0, 0.0, 1.0, 0.0]) and on.restarts == [5.0]
    assert np.all(np.linalg.eigvalsh(P2) > 0)
