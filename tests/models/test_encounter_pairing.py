"""Pairing two tracks into weighted uncorrelated encounters (models.air.encounter_pairing)."""

import numpy as np
import pytest

from models import units as u
from models.air import encounter_pairing as ep
from models.air.encounter_tracks import Tracks

FT = u.FT


def _straight(n, speed, vs, rng, steps=121):
    """Straight tracks at constant speed and vertical rate, random headings and altitudes."""
    t = np.arange(steps, dtype=float)
    trk = rng.uniform(0, 2 * np.pi, n)
    gs = np.sqrt(speed**2 - vs**2)
    x = rng.uniform(-5e3, 5e3, n) + t[:, None] * gs * np.sin(trk)
    y = rng.uniform(-5e3, 5e3, n) + t[:, None] * gs * np.cos(trk)
    h = rng.uniform(500, 3000, n) + t[:, None] * vs
    full = lambda v: np.broadcast_to(v, (steps, n)).copy()  # noqa: E731
    return Tracks(
        t=t, ids=tuple(range(n)), x=x, y=y, h=h, trk=full(trk), tas=full(np.full(n, speed)), vs=full(np.full(n, vs))
    )


def _params(tca=60):
    R, H = 3 * u.NMI, 1000 * FT
    return ep.PairingParams(
        tca=tca,
        max_hmd=R,
        max_vmd=H,
        hmd_edges=np.array([-R, -1500 * FT, -500 * FT, 0, 500 * FT, 1500 * FT, R]),
        hmd_density=np.array([1 / 1.5, 1 / 1.25, 1, 1, 1 / 1.25, 1 / 1.5]) * [1, 4, 16, 16, 4, 1],
        vmd_edges=np.array([-H, -500 * FT, -100 * FT, 0, 100 * FT, 500 * FT, H]),
        vmd_density=np.array([1, 3, 12, 12, 3, 1.0]),
        h_min=0.0,
        r_min=0.0,
        max_tries=5,
    )


def test_the_relative_speed_norm_is_the_closed_form_of_its_integral():
    rng = np.random.default_rng(0)
    v1, v2, dh = rng.uniform(20, 150, 50), rng.uniform(20, 150, 50), rng.uniform(-10, 10, 50)
    psi = np.linspace(0, 2 * np.pi, 20001)
    rel = np.sqrt((v2[:, None] * np.cos(psi) - v1[:, None]) ** 2 + (v2[:, None] * np.sin(psi)) ** 2 + dh[:, None] ** 2)
    numeric = np.trapezoid(rel, psi, axis=1) / (2 * np.pi)
    np.testing.assert_allclose(ep.vrel_norm(v1, v2, dh), numeric, rtol=1e-6)


def test_the_tracks_meet_at_the_sampled_miss_distances():
    rng = np.random.default_rng(1)
    own, intr = _straight(300, 60.0, 2.0, rng), _straight(300, 45.0, -3.0, rng)
    prm = _params()
    enc = ep.pair(own, intr, prm, rng)
    k = prm.tca
    assert np.allclose(enc.own.x[k], 0) and np.allclose(enc.own.y[k], 0) and np.allclose(enc.own.trk[k], 0)
    dx, dy = enc.intruder.x[k] - enc.own.x[k], enc.intruder.y[k] - enc.own.y[k]
    np.testing.assert_allclose(np.hypot(dx, dy), np.abs(enc.hmd), atol=1e-6)
    np.testing.assert_allclose(enc.intruder.h[k] - enc.own.h[k], enc.vmd, atol=1e-6)
    # closest approach at tca: the horizontal range is smallest there
    rng_h = np.hypot(enc.intruder.x - enc.own.x, enc.intruder.y - enc.own.y)
    assert np.all(rng_h[k] <= rng_h.min(axis=0) + 1e-6)
    np.testing.assert_allclose(np.mod(enc.intruder.trk[k], 2 * np.pi), np.mod(enc.psi, 2 * np.pi), atol=1e-9)


def test_the_weights_restore_the_nominal_miss_distance_box():
    """Consistency check of issue 28: the weighted fraction of encounters with |HMD| < 500 ft and
    |VMD| < 100 ft equals the nominal (uniform) probability of that box."""
    rng = np.random.default_rng(2)
    n = 60_000
    own, intr = _straight(n, 60.0, 0.0, rng, steps=61), _straight(n, 50.0, 0.0, rng, steps=61)
    prm = _params(tca=30)
    enc = ep.pair(own, intr, prm, rng)
    box = (np.abs(enc.hmd) < 500 * FT) & (np.abs(enc.vmd) < 100 * FT)
    w = enc.weight
    estimate = (w * box).sum() / w.sum()
    nominal = (500 * FT / prm.max_hmd) * (100 * FT / prm.max_vmd)
    sampled = box.mean()
    assert sampled > 5 * nominal  # the proposal oversamples close encounters
    # standard error of the self-normalised estimate
    se = np.sqrt(((w * (box - estimate)) ** 2).sum()) / w.sum()
    assert abs(estimate - nominal) <= 4 * se, (estimate, nominal, se)


def test_headings_follow_the_relative_speed_flux():
    rng = np.random.default_rng(3)
    v = np.full(200_000, 50.0)
    psi = ep._heading(rng, v, v, np.zeros_like(v))
    # density proportional to |2 v sin(psi / 2)|: E[cos psi] = -1/3, head-on more likely than overtaking
    assert np.mean(np.cos(psi)) == pytest.approx(-1 / 3, abs=0.01)


def test_pairs_too_close_at_the_start_are_drawn_again():
    rng = np.random.default_rng(4)
    own, intr = _straight(500, 60.0, 0.0, rng), _straight(500, 45.0, 0.0, rng)
    prm = _params(tca=5)  # five seconds before tca: many pairs start close
    strict = ep.PairingParams(**{**prm.__dict__, "h_min": 300 * FT, "r_min": 1 * u.NMI, "max_tries": 20})
    enc = ep.pair(own, intr, strict, rng)
    o, i = enc.own, enc.intruder
    apart = (np.abs(i.h[0] - o.h[0]) >= strict.h_min) | (np.hypot(i.x[0] - o.x[0], i.y[0] - o.y[0]) >= strict.r_min)
    assert np.array_equal(apart, enc.valid) and enc.valid.mean() > 0.5
