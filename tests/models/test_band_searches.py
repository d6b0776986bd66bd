"""The compiled recovery and last-time searches (models.air.bands.search, models.air.bands.last_time)
give what the pivot-by-pivot Python searches give, bit for bit, on seeded random encounters."""

import math

import numpy as np

from config.resolvers import models as resolver_models
from models import units as u
from models.air.bands import solver as bands
from pipeline.compose import project_config
from tests.helpers import PHASE_I

PRM = resolver_models.bands_params_of(project_config().bands)  # DO-365A kinematic bands, conf/bands/do365a.yaml
FIELDS = (
    "intervals",
    "own_value",
    "own_region",
    "preferred_up",
    "resolution_up",
    "resolution_low",
    "recovery_time",
    "recovery_nfactor",
    "recovery_h",
    "recovery_v",
    "recovery",
)


def _state(rng):
    trk, gs = rng.uniform(0, 2 * math.pi), rng.uniform(100, 500) * u.KT
    return np.array([0.0, 0.0, 0.0, gs * math.sin(trk), gs * math.cos(trk), rng.uniform(-3000, 3000) * u.FPM])


def encounter(rng, n):
    """Ownship at 8,000-12,000 ft; n intruders, every other one placed to be within 0.3 nmi / 300 ft of the
    ownship's path at t_c ~ U(0, 60) s (many in violation or about to be: recovery bands), the rest
    uniform within 6 nmi / 2000 ft."""
    own = _state(rng)
    own[2] = rng.uniform(8000, 12000) * u.FT
    intr = np.zeros((n, 6))
    for k in range(n):
        intr[k] = _state(rng)
        if k % 2 == 0:
            tc = rng.uniform(0, 60)
            off = np.array([*rng.uniform(-0.3, 0.3, 2) * u.NMI, rng.uniform(-300, 300) * u.FT])
            intr[k, :3] = own[:3] + tc * own[3:] + off - tc * intr[k, 3:]
        else:
            r, a = 6 * u.NMI * math.sqrt(rng.uniform()), rng.uniform(0, 2 * math.pi)
            intr[k, :3] = own[:3] + [r * math.sin(a), r * math.cos(a), rng.uniform(-2000, 2000) * u.FT]
    return own, intr


def _same(a, b):
    return a == b or (isinstance(a, float) and math.isnan(a) and math.isnan(b))


def test_compiled_band_search_gives_the_python_bands():
    fast, ref = bands.BandsSolver(PRM), bands.BandsSolver(PRM, compiled=False)
    rng = np.random.default_rng(2024)
    recovered = 0
    for case in range(170):
        own, intr = encounter(rng, 1 + case % 4 if case < 160 else 12)
        a = fast.compute(own, intr, [PHASE_I] * len(intr))
        b = ref.compute(own, intr, [PHASE_I] * len(intr))
        for dim in bands.DIMENSIONS:
            for f in FIELDS:
                assert _same(getattr(a[dim], f), getattr(b[dim], f)), (case, dim, f)
            recovered += a[dim].recovery_computed and a[dim].recovery_time > 0
    assert recovered > 50  # the recovery bisection ran and found a time, not only the shortcuts


def test_compiled_last_time_to_manoeuvre_gives_the_python_search():
    fast, ref = bands.BandsSolver(PRM), bands.BandsSolver(PRM, compiled=False)
    rng = np.random.default_rng(7)
    finite = 0
    for case in range(300):
        own, intr = encounter(rng, 1)
        a = fast.last_time_to_maneuver(own, intr[0], PHASE_I)
        b = ref.last_time_to_maneuver(own, intr[0], PHASE_I)
        assert a == b, case
        finite += sum(math.isfinite(v) for v in a.values())
    assert finite > 200  # most pairs have a conflict the search runs on
