"""Pairing two tracks into weighted uncorrelated encounters (models.air.safety.pairing)."""

import numpy as np
import pytest

from models import units as u
from models.air.safety import pairing as ep
from models.air.safety.tracks import Tracks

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


def _params(tca=60, proposal="importance", h_min=0.0, r_min=0.0):
    R, H = 3 * u.NMI, 1000 * FT
    edges = np.array([-R, -1500 * FT, -500 * FT, 0, 500 * FT, 1500 * FT, R])
    return ep.PairingParams(
        tca=tca,
        max_hmd=R,
        hmd_edges=edges,
        hmd_density=np.array([1 / 1.5, 1 / 1.25, 1, 1, 1 / 1.25, 1 / 1.5]) / np.diff(edges),
        max_vmd=H,
        vmd_edges=np.array([-H, -500 * FT, -100 * FT, 0, 100 * FT, 500 * FT, H]),
        vmd_proportions=np.array([0.5, 2 / 3, 1, 1, 2 / 3, 0.5]),
        h_min=h_min,
        r_min=r_min,
        proposal=proposal,
        flux_cap=float(ep.vrel_norm(np.array([100.0]), np.array([100.0]), np.array([20.0]))[0]),
    )


def test_the_relative_speed_norm_is_the_closed_form_of_its_integral():
    rng = np.random.default_rng(0)
    v1, v2, dh = rng.uniform(20, 150, 50), rng.uniform(20, 150, 50), rng.uniform(-10, 10, 50)
    psi = np.linspace(0, 2 * np.pi, 20001)
    rel = np.sqrt((v2[:, None] * np.cos(psi) - v1[:, None]) ** 2 + (v2[:, None] * np.sin(psi)) ** 2 + dh[:, None] ** 2)
    numeric = np.trapezoid(rel, psi, axis=1) / (2 * np.pi)
    np.testing.assert_allclose(ep.vrel_norm(v1, v2, dh), numeric, rtol=1e-6)


def test_the_tracks_meet_at_the_sampled_miss_distances_at_their_own_altitudes():
    rng = np.random.default_rng(1)
    own, intr = _straight(300, 60.0, 2.0, rng), _straight(300, 45.0, -3.0, rng)
    prm = _params()
    enc, idx, rej = ep.pair(own, intr, prm, rng)
    k = prm.tca
    assert rej.candidates == 300 and len(idx) == len(enc.hmd) == 300 - rej.vmd - rej.below_ground
    assert np.allclose(enc.own.x[k], 0) and np.allclose(enc.own.y[k], 0) and np.allclose(enc.own.trk[k], 0)
    dx, dy = enc.intruder.x[k] - enc.own.x[k], enc.intruder.y[k] - enc.own.y[k]
    np.testing.assert_allclose(np.hypot(dx, dy), np.abs(enc.hmd), atol=1e-6)
    # altitudes are the tracks' own: the VMD is what the two altitudes give
    np.testing.assert_array_equal(enc.own.h, own.h[:, idx])
    np.testing.assert_array_equal(enc.intruder.h, intr.h[:, idx])
    np.testing.assert_allclose(enc.intruder.h[k] - enc.own.h[k], enc.vmd, atol=1e-9)
    assert np.all(np.abs(enc.vmd) <= prm.max_vmd)
    rng_h = np.hypot(enc.intruder.x - enc.own.x, enc.intruder.y - enc.own.y)
    assert np.all(rng_h[k] <= rng_h.min(axis=0) + 1e-6)  # closest approach at tca
    np.testing.assert_allclose(np.mod(enc.intruder.trk[k], 2 * np.pi), np.mod(enc.psi, 2 * np.pi), atol=1e-9)


def _share(enc, event):
    w = enc.weight
    est = (w * event).sum() / w.sum()
    return est, np.sqrt(((w * (event - est)) ** 2).sum()) / w.sum()


def test_importance_weights_and_the_nominal_proposal_agree_and_a_dropped_weight_factor_does_not():
    """Straight tracks, altitudes uniform in a band: the importance-sampled encounters, weighted, give
    the shares of |HMD| < 500 ft, of |VMD| < 100 ft and of both that the nominal proposal's unweighted
    encounters give; weights without the VMD acceptance or the HMD density miss them."""
    rng = np.random.default_rng(2)
    n = 60_000
    runs = {}
    for proposal in ("importance", "nominal"):
        own, intr = _straight(n, 60.0, 0.0, rng, steps=61), _straight(n, 45.0, 0.0, rng, steps=61)
        runs[proposal] = ep.pair(own, intr, _params(tca=30, proposal=proposal), rng)
    (imp, _, _), (nom, _, rej) = runs["importance"], runs["nominal"]
    assert np.all(nom.weight == 1.0) and rej.flux > 0
    events = {
        "hmd": lambda e: np.abs(e.hmd) < 500 * FT,
        "vmd": lambda e: np.abs(e.vmd) < 100 * FT,
        "box": lambda e: (np.abs(e.hmd) < 500 * FT) & (np.abs(e.vmd) < 100 * FT),
    }
    assert events["hmd"](imp).mean() > 5 * events["hmd"](nom).mean()  # close pairs oversampled
    z = {}
    for name, ev in events.items():
        (a, sa), (b, sb) = _share(imp, ev(imp)), _share(nom, ev(nom))
        z[name] = abs(a - b) / np.hypot(sa, sb)
    assert max(z.values()) < 4, z
    prm = _params(tca=30)
    k = np.clip(np.searchsorted(prm.hmd_edges, imp.hmd, side="right") - 1, 0, len(prm.hmd_density) - 1)
    broken = {
        "vmd": ep.Encounters(**{**imp.__dict__, "weight": imp.weight * ep.vmd_acceptance(prm, imp.vmd)}),
        "hmd": ep.Encounters(**{**imp.__dict__, "weight": imp.weight * prm.hmd_density[k]}),
    }
    for name, bad in broken.items():
        (a, sa), (b, sb) = _share(bad, events[name](bad)), _share(nom, events[name](nom))
        assert abs(a - b) / np.hypot(sa, sb) > 4, (name, a, b)


def test_headings_follow_the_relative_speed_flux():
    rng = np.random.default_rng(3)
    v = np.full(200_000, 50.0)
    psi = ep._heading(rng, v, v, np.zeros_like(v))
    # density proportional to |2 v sin(psi / 2)|: E[cos psi] = -1/3, head-on more likely than overtaking
    assert np.mean(np.cos(psi)) == pytest.approx(-1 / 3, abs=0.01)


def test_pairs_too_close_at_the_start_or_below_ground_are_not_kept_and_are_counted():
    rng = np.random.default_rng(4)
    own, intr = _straight(500, 60.0, 0.0, rng), _straight(500, 45.0, 0.0, rng)
    intr.h[:, :20] -= 5000.0  # 20 intruders below ground
    strict = _params(tca=5, h_min=300 * FT, r_min=1 * u.NMI)  # five seconds before tca: many start close
    enc, idx, rej = ep.pair(own, intr, strict, rng)
    o, i = enc.own, enc.intruder
    apart = (np.abs(i.h[0] - o.h[0]) >= strict.h_min) | (np.hypot(i.x[0] - o.x[0], i.y[0] - o.y[0]) >= strict.r_min)
    assert apart.all() and rej.start_separation > 0 and rej.below_ground == 20 and not np.isin(np.arange(20), idx).any()
    assert rej.candidates == len(idx) + rej.start_separation + rej.below_ground + rej.vmd + rej.flux


def _line(x, y, h):
    """Tracks (T, n) through the given positions (columns), 1 s apart."""
    x, y, h = (np.asarray(a, float) for a in (x, y, h))
    z = np.zeros_like(x)
    return Tracks(
        t=np.arange(len(x), dtype=float), ids=tuple(range(x.shape[1])), x=x, y=y, h=h, trk=z, tas=z + 50, vs=z
    )


def test_a_placed_pair_whose_actual_closest_approach_misses_the_drawn_one_is_found():
    """The tool's check (getCPAMetrics + 500 ft / 20 ft): pair 0 meets as drawn; pair 1 swerves after the
    TCA to 200 ft (HMD 1000 ft drawn); pair 2 is 30 ft off the drawn VMD at its closest, pair 3 10 ft."""
    t = np.arange(21.0)[:, None]
    own = _line(np.zeros((21, 4)), np.broadcast_to(50.0 * (t - 10), (21, 4)), np.full((21, 4), 1000.0))
    ix = np.full((21, 4), 1000 * FT)
    iy = np.broadcast_to(-50.0 * (t - 10), (21, 4)).copy()
    ix[11, 1], iy[11, 1] = 200 * FT, 50.0  # the swerve: beside the ownship one second after the TCA
    ih = np.full((21, 4), 1000.0 + 100 * FT)
    ih[10, 2] += 30 * FT
    ih[10, 3] += 10 * FT
    miss = ep.placement_miss(own, _line(ix, iy, ih), np.full(4, 1000 * FT), np.full(4, 100 * FT))
    assert miss.tolist() == [False, True, True, False]


def test_the_placement_check_keeps_straight_pairs_and_drops_and_counts_turning_ones():
    prm, on = _params(), None
    prm_on = ep.PairingParams(**{**prm.__dict__, "reject_placement_miss": True})
    for make in ("straight", "turning"):
        rng = np.random.default_rng(4)
        own, intr = _straight(400, 60.0, 0.0, rng), _straight(400, 45.0, 0.0, rng)
        if make == "turning":  # the intruder circles at 6 deg/s: its closest approach is rarely where it was placed
            t = intr.t[:, None]
            trk = intr.trk[0] + np.radians(6.0) * t
            r = 45.0 / np.radians(6.0)
            intr = Tracks(
                t=intr.t,
                ids=intr.ids,
                x=r * (np.cos(intr.trk[0]) - np.cos(trk)),
                y=r * (np.sin(trk) - np.sin(intr.trk[0])),
                h=intr.h,
                trk=trk,
                tas=intr.tas,
                vs=intr.vs,
            )
        off = ep.pair(own, intr, prm, np.random.default_rng(9))
        on = ep.pair(own, intr, prm_on, np.random.default_rng(9))
        if make == "straight":
            assert on[2].placement_miss == 0 and on[1].tolist() == off[1].tolist()
        else:
            assert on[2].placement_miss > 0
            assert set(on[1]) < set(off[1]) and len(off[1]) - len(on[1]) == on[2].placement_miss
