"""The last-resort layer over the ship NMPC: when it takes over, what it chooses, when it lets go."""

import dataclasses

import numpy as np
import pytest

from config.sea import models as sea_models
from models.sea import emergency, usv
from tests.helpers import compose_config


@pytest.fixture(scope="module")
def setup():
    cfg = compose_config("scenario=ship_head_on")
    p = sea_models.usv_of(cfg.vehicle)
    e = sea_models.emergency_of(cfg.vehicle, cfg.solver)
    ts = cfg.solver.ts_s
    n = cfg.solver.horizon
    tau = np.array([usv.steady_surge_force(3.0, p), 0.0])
    return p, e, ts, n, tau


def _straight_plan(state, ts, n):
    """The plan of a ship holding course and speed: N steps of constant velocity."""
    t = ts * np.arange(n + 1)
    plan = np.tile(np.asarray(state, float)[:, None], (1, n + 1))
    plan[0] += state[3] * np.cos(state[2]) * t
    plan[1] += state[3] * np.sin(state[2]) * t
    return plan


def test_the_plan_is_checked_beyond_its_horizon_at_its_last_velocity(setup):
    p, e, ts, n, tau = setup
    own = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 0.0])  # north at 3 m/s
    # a buoy 20 m east of the track, 24 m ahead: the plan (6 s, 18 m) ends before the closest point
    buoy = np.array([[24.0, 20.0, 0.0, 0.0]])
    d = emergency.planned_separation(_straight_plan(own, ts, n), ts, buoy, e)
    assert d == pytest.approx(20.0, abs=0.01)


def test_a_far_target_leaves_the_nmpc_in_control(setup):
    p, e, ts, n, tau = setup
    own = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 0.0])
    far = np.array([[300.0, 0.0, -3.0, 0.0]])  # head-on, 50 s away
    dec = emergency.decide(own, None, _straight_plan(own, ts, n), ts, tau, far, p, e)
    assert not dec.active and np.array_equal(dec.tau, tau)


def test_a_close_head_on_target_gets_an_escape_to_starboard(setup):
    p, e, ts, n, tau = setup
    own = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 0.0])
    near = np.array([[40.0, 0.0, -3.0, 0.0]])  # head-on, 15 m circle in about 4 s
    dec = emergency.decide(own, None, _straight_plan(own, ts, n), ts, tau, near, p, e)
    assert dec.active and dec.d_planned < e.trigger_m
    assert dec.d_chosen >= dec.d_planned + e.gain_m
    assert dec.tau[1] > 0  # a clockwise (starboard) yaw moment: the symmetric tie goes to starboard
    # the escape as flown by the model keeps more separation than holding course
    x, y, t, dpsi, frac = emergency.escapes(own, own[2], p, e)
    k = int(np.flatnonzero((dpsi > 0) & np.isclose(frac, frac.max()))[0])
    assert emergency._closest(x[k], y[k], t, near) > dec.d_planned


def test_once_in_control_the_layer_holds_until_the_release_separation(setup):
    p, e, ts, n, tau = setup
    own = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 0.0])
    # a buoy whose planned pass lies between the trigger and the release separation
    gap = 0.5 * (e.trigger_m + e.release_m)
    buoy = np.array([[20.0, gap, 0.0, 0.0]])
    plan = _straight_plan(own, ts, n)
    assert not emergency.decide(own, None, plan, ts, tau, buoy, p, e).active  # the NMPC keeps control
    held = emergency.decide(own, 0.0, plan, ts, tau, buoy, p, e)  # the layer already in control
    assert held.active and held.d_chosen >= held.d_planned + e.gain_m
    assert held.tau[1] < 0  # away from the buoy on the starboard side: a port turn is allowed here
    clear = np.array([[20.0, e.release_m + 1.0, 0.0, 0.0]])
    assert not emergency.decide(own, 0.0, plan, ts, tau, clear, p, e).active


def test_disabled_or_without_targets_it_passes_the_nmpc_input_through(setup):
    p, e, ts, n, tau = setup
    own = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 0.0])
    near = np.array([[40.0, 0.0, -3.0, 0.0]])
    off = dataclasses.replace(e, enabled=False)
    assert not emergency.decide(own, None, _straight_plan(own, ts, n), ts, tau, near, p, off).active
    assert not emergency.decide(own, None, _straight_plan(own, ts, n), ts, tau, np.zeros((0, 4)), p, e).active


def test_full_ahead_is_offered_only_against_a_faster_target_from_astern(setup):
    p, e, ts, n, tau = setup
    own = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 0.0])
    assert 1.0 in e.overtaken_surge_fractions and 1.0 not in e.surge_fractions
    # a faster target 20 m astern on the own track, closing at 2 m/s: overtaking from abaft the beam
    astern = np.array([[-20.0, 0.0, 5.0, 0.0]])
    assert emergency.overtaken_by(own, astern[0])
    assert not emergency.overtaken_by(own, np.array([-20.0, 0.0, 2.0, 0.0]))  # slower: not overtaking
    assert not emergency.overtaken_by(own, np.array([20.0, 5.0, -5.0, 0.0]))  # ahead: not abaft the beam
    dec = emergency.decide(own, None, _straight_plan(own, ts, n), ts, tau, astern, p, e)
    assert dec.active and dec.tau[0] == pytest.approx(e.tau_u_max)  # speeding away wins
    off = dataclasses.replace(e, overtaken_surge_fractions=())
    held = emergency.decide(own, None, _straight_plan(own, ts, n), ts, tau, astern, p, off)
    assert held.tau[0] < e.tau_u_max and held.d_chosen < dec.d_chosen
    # the same closure from ahead (a head-on target) never gets full ahead
    near = np.array([[40.0, 0.0, -3.0, 0.0]])
    ahead = emergency.decide(own, None, _straight_plan(own, ts, n), ts, tau, near, p, e)
    assert ahead.active and ahead.tau[0] <= max(e.surge_fractions) * e.tau_u_max


def test_an_uncertain_track_is_taken_closer_by_k_sigma_of_its_worst_axis(setup):
    p, e, ts, n, tau = setup
    own = np.array([0.0, 0.0, 0.0, 3.0, 0.0, 0.0])
    # position covariance with principal standard deviations 2 m and 0.5 m, rotated 30 deg
    c, s = np.cos(np.radians(30)), np.sin(np.radians(30))
    R = np.array([[c, -s], [s, c]])
    P = np.eye(4) * 0.01
    P[:2, :2] = R @ np.diag([4.0, 0.25]) @ R.T
    assert emergency.track_margins(P[None], 2.0) == pytest.approx([4.0])
    assert emergency.track_margins(P[None], 0.0) == pytest.approx([0.0])
    # a buoy passed 1.5 m outside the trigger separation: exact, the NMPC keeps control; with its
    # track 2 m (1 sigma) uncertain and k = 2, the pass counts 4 m closer and the layer acts
    plan = _straight_plan(own, ts, n)
    buoy = np.array([[20.0, e.trigger_m + 1.5, 0.0, 0.0]])
    e = dataclasses.replace(e, track_sigma_k=2.0)
    assert not emergency.decide(own, None, plan, ts, tau, buoy, p, e).active
    dec = emergency.decide(own, None, plan, ts, tau, buoy, p, e, P[None])
    assert dec.active and dec.d_planned == pytest.approx(e.trigger_m + 1.5 - 4.0, abs=0.01)
    exact = dataclasses.replace(e, track_sigma_k=0.0)
    assert not emergency.decide(own, None, plan, ts, tau, buoy, p, exact, P[None]).active
