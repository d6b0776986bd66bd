"""Bands on degenerate and random inputs: finite, tiling the range, sensible (hypothesis)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from config.resolvers import models as resolver_models
from models import units as u
from models.air.bands import solver as bands
from pipeline.compose import project_config
from tests.helpers import PHASE_I

PRM = resolver_models.bands_params_of(project_config().bands)  # DO-365A bands, conf/bands/do365a.yaml
KIN = bands.BandsSolver(PRM)
INST = bands.BandsSolver(PRM.instantaneous())
REGIONS = {"NONE", "FAR", "MID", "NEAR", "RECOVERY"}


def state(x, y, alt_ft, trk, gs_kt, vs_fpm):
    t = math.radians(trk)
    return np.array([x, y, alt_ft * u.FT, gs_kt * u.KT * math.sin(t), gs_kt * u.KT * math.cos(t), vs_fpm * u.FPM])


def check(res, prm=PRM):
    domains = {
        "hdir": (0.0, 2 * math.pi),
        "hs": (prm.hs_min, prm.hs_max),
        "vs": (prm.vs_min, prm.vs_max),
        "alt": (prm.alt_min, prm.alt_max),
    }
    for dim, r in res.items():
        iv = r.intervals
        assert iv, dim
        lo, hi = domains[dim]
        assert iv[0][0] == pytest.approx(lo) and iv[-1][1] == pytest.approx(hi), dim
        for (a, b, reg), nxt in zip(iv, iv[1:] + [None]):
            assert math.isfinite(a) and math.isfinite(b) and a < b and reg in REGIONS, (dim, iv)
            if nxt is not None:
                assert nxt[0] == pytest.approx(b) and nxt[2] != reg, (dim, iv)
        for x in (r.resolution_up, r.resolution_low):
            assert math.isnan(x) or math.isinf(x) or lo - 1e-6 <= x <= hi + 1e-6, (dim, x)
        assert r.own_region in REGIONS


CASES = {
    "zero relative velocity, inside": (state(0, 0, 10000, 90, 250, 0), state(300, 0, 10000, 90, 250, 0)),
    "identical positions": (state(0, 0, 10000, 0, 250, 0), state(0, 0, 10000, 180, 250, 0)),
    "identical states": (state(0, 0, 10000, 45, 250, 500), state(0, 0, 10000, 45, 250, 500)),
    "vertical-only closure": (state(0, 0, 10000, 0, 250, 2000), state(0, 0, 11500, 0, 250, -2000)),
    "at the lowest speed": (state(0, 0, 10000, 0, 10, 0), state(0, 2000, 10000, 180, 300, 0)),
    "at the highest speed and climb": (state(0, 0, 10000, 0, 700, 6000), state(0, 9000, 12000, 180, 300, 0)),
    "at the lowest altitude": (state(0, 0, 100, 0, 150, -6000), state(0, 3000, 100, 180, 150, 0)),
    "hovering ownship": (state(0, 0, 10000, 0, 0, 0), state(0, 3000, 10000, 180, 200, 0)),
}


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("solver", [KIN, INST], ids=["kinematic", "instantaneous"])
def test_degenerate_inputs_give_finite_tiling_bands(name, solver):
    own, intr = CASES[name]
    res = solver.compute(own, intr[None, :], [PHASE_I])
    if name == "hovering ownship":  # below the ground-speed range: that dimension is UNKNOWN, others fine
        assert res["hs"].intervals[0][2] == "UNKNOWN"
        res = {k: v for k, v in res.items() if k != "hs"}
    check(res)


def test_identical_positions_are_a_recovery_or_saturated_case():
    own, intr = CASES["identical positions"]
    for r in KIN.compute(own, intr[None, :], [PHASE_I]).values():
        assert r.recovery_computed


def test_no_intruder_threat_gives_all_none():
    own, intr = state(0, 0, 10000, 0, 250, 0), state(0, -80 * 1852.0, 30000, 0, 250, 0)
    for r in KIN.compute(own, intr[None, :], [PHASE_I]).values():
        assert [reg for _, _, reg in r.intervals] == ["NONE"]
        assert math.isnan(r.resolution_up) and math.isnan(r.resolution_low)


@settings(max_examples=25, deadline=None)
@given(
    st.floats(-8000, 8000),
    st.floats(-8000, 8000),
    st.floats(-900, 900),
    st.floats(0, 360),
    st.floats(20, 600),
    st.floats(-4000, 4000),
    st.floats(0, 360),
    st.floats(20, 600),
    st.floats(-4000, 4000),
    st.integers(1, 3),
)
def test_random_encounters_give_sensible_bands(x, y, dz, trk_o, gs_o, vs_o, trk_i, gs_i, vs_i, n):
    own = state(0, 0, 10000, trk_o, gs_o, vs_o)
    intr = np.array([state(x * (k + 1) / n, y, 10000 + dz, trk_i + 20 * k, gs_i, vs_i) for k in range(n)])
    res = INST.compute(own, intr, [PHASE_I] * n)
    check(res)
    # a value inside a none band is not in conflict: resolutions are NaN exactly then
    for r in res.values():
        assert math.isnan(r.resolution_up) == (r.own_region in ("NONE", "RECOVERY"))
