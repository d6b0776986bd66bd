"""The compiled band detectors agree with the numpy DWC model (models.wellclear)."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from models.air.bands import kernels as bk
from models.air.wellclear import dwc as wellclear
from tests.helpers import PHASE_I


def _random_states(seed, n=4000):
    rng = np.random.default_rng(seed)
    s = rng.uniform(-9000, 9000, (3, n)) * np.array([[1], [1], [0.05]])
    v = rng.uniform(-250, 250, (3, n)) * np.array([[1], [1], [0.1]])
    v[:, : n // 10] = 0.0  # static pairs
    s[2, n // 10 : n // 5] = 0.0  # co-altitude
    return tuple(s), tuple(v)


@settings(max_examples=10, deadline=None)
@given(st.integers(0, 10_000), st.sampled_from([0, 1, 2]), st.floats(0, 60), st.floats(1, 180))
def test_wcv_kernels_match_numpy_model(seed, level, B, span):
    th = PHASE_I.levels[level]
    s, v = _random_states(seed)
    T = B + span
    _, _, conf = wellclear.loss_interval(s, v, th, T, B)
    assert np.array_equal(bk.wcv_conflict(*s, *v, th.dthr, th.zthr, th.tthr, th.tcoa, B, T), conf)
    assert np.array_equal(bk.wcv_violation(*s, *v, th.dthr, th.zthr, th.tthr, th.tcoa), wellclear.violation(s, v, th))


def test_cylinder_kernel_against_dense_sampling():
    s, v = _random_states(7, 2000)
    D, H, B, T = 1500.0, 150.0, 5.0, 90.0
    t = np.linspace(B, T, 8001)[:, None]
    inside = ((s[0] + t * v[0]) ** 2 + (s[1] + t * v[1]) ** 2 < D * D) & (np.abs(s[2] + t * v[2]) < H)
    sampled = inside.any(axis=0)
    exact = bk.cyl_conflict(*s, *v, D, H, B, T)
    assert (exact | ~sampled).all()  # every sampled loss is found
    assert (exact & ~sampled).sum() <= 5  # and only grazing ones are found beyond the samples


def test_interval_kernels_match_numpy_model():
    """The axis intervals behind the never-close pre-filter and the pair conflict of the band search."""
    th = PHASE_I.levels[1]
    s, v = _random_states(11)
    h_in, h_out = wellclear.horizontal_interval(180.0, s[0], s[1], v[0], v[1], th)
    v_in, v_out = wellclear.vertical_interval(0.0, 180.0, s[2], v[2], th)
    t_in, _, conf = wellclear.loss_interval(s, v, th, 180.0)
    for i in range(0, len(s[0]), 7):
        assert bk._h_interval(180.0, s[0][i], s[1][i], v[0][i], v[1][i], th.dthr, th.tthr) == (h_in[i], h_out[i])
        assert bk._v_interval(0.0, 180.0, s[2][i], v[2][i], th.zthr, th.tcoa) == (v_in[i], v_out[i])
        t, c = bk.loss_start(
            *(x[i] for x in s), *(x[i] for x in v), np.array([th.dthr, th.zthr, th.tthr, th.tcoa]), 180.0
        )
        assert c == conf[i] and (not c or t == t_in[i])


def test_green_for_every_intruder_is_the_and_of_the_masks():
    """The early-exit loops (a candidate tested until its first red intruder; the search for one green
    candidate) equal the full masks combined, in every dimension, kinematic and instantaneous, with and without a recovery volume."""
    import importlib.util
    from pathlib import Path

    from config.resolvers import models as resolver_models
    from models.air.bands import solver as bands
    from models.air.bands.intervals import is_empty
    from pipeline.replay.inputs import load_bands

    spec = importlib.util.spec_from_file_location(
        "bench_bands", Path(__file__).resolve().parents[2] / "bench" / "bands.py"
    )
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    rng = np.random.default_rng(3)
    th = PHASE_I.levels[1]
    for kinematic in (True, False):
        solver = bands.BandsSolver(resolver_models.bands_params_of(load_bands(), kinematic=kinematic))
        for n in (1, 2, 4, 4, 8, 12):
            own, intr = bench.encounter(rng, n)
            T = np.full(len(intr), 180.0)
            for chk in (
                bands.Check(bands.WCV.of([th] * len(intr)), 0.0, T),
                bands.Check(bands.WCV.of([th] * len(intr)), 40.0, T, bands.Cylinder(1200.0, 137.0)),
            ):
                for dim in solver.dims.values():
                    dim.clear()
                    full, _ = dim.masks(own, intr[:, :3], intr[:, 3:], chk)
                    assert np.array_equal(dim.green_all(own, intr[:, :3], intr[:, 3:], chk), full.all(axis=0))
                    assert dim.any_green(own, intr[:, :3], intr[:, 3:], chk) == full.all(axis=0).any()
                    prior = np.random.default_rng(n).random(full.shape[1]) < 0.8
                    both = prior & full.all(axis=0)
                    assert np.array_equal(dim.green_all(own, intr[:, :3], intr[:, 3:], chk, prior=prior), both)
                    assert dim.has_run(own, intr[:, :3], intr[:, 3:], chk, prior=prior) == (not is_empty(both))


def test_altitude_targets_sharing_a_manoeuvre_get_the_same_result_as_tested_one_by_one():
    """Level-outs still climbing (or descending) at the lookahead share their representative's result
    (``rep``); testing every target on its own gives the same masks, green-for-all and runs."""
    import importlib.util
    from pathlib import Path

    from config.resolvers import models as resolver_models
    from models.air.bands import loops as bl
    from models.air.bands import solver as bands
    from models.air.bands.dimensions import green_test
    from pipeline.replay.inputs import load_bands

    spec = importlib.util.spec_from_file_location(
        "bench_bands", Path(__file__).resolve().parents[2] / "bench" / "bands.py"
    )
    bench = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(bench)
    solver = bands.BandsSolver(resolver_models.bands_params_of(load_bands(), kinematic=True))
    dim, la = solver.dims["alt"], solver.prm.lookahead
    rng = np.random.default_rng(5)
    th = PHASE_I.levels[1]
    shared = 0
    for n in (1, 1, 2, 3, 6, 10):
        own, intr = bench.encounter(rng, n)
        own[5] = rng.uniform(-15.0, 15.0)  # level, climbing or descending
        tgt = dim.targets()
        times, ts, used, pos, vel, p1, v1, rep = dim._alt_geometry(own, tgt)
        shared += int((rep < np.arange(len(rep))).sum())
        t1, t2, t3, _, _, ok = times
        lpos = np.stack([np.full_like(tgt, own[0]), np.full_like(tgt, own[1]), tgt], axis=-1)
        lvel = np.stack([np.full_like(tgt, own[3]), np.full_like(tgt, own[4]), np.zeros_like(tgt)], axis=-1)
        T = np.full(n, la)
        for chk in (
            bands.Check(bands.WCV.of([th] * n), 0.0, T),
            bands.Check(bands.WCV.of([th] * n), 40.0, T, bands.Cylinder(1200.0, 137.0)),
        ):
            for r in (rep, np.arange(len(rep))):
                lv = bl.LevelOut(ts, used, pos, vel, p1, v1, t1, t2, t3, ok, r, lpos, lvel)
                args = (lv, intr[:, :3], intr[:, 3:], green_test(chk, la))
                res = (bl.altitude_targets(*args), bl.altitude_targets_all(*args, np.ones(len(tgt), np.bool_), 0))
                if r is rep:
                    first = res
                else:
                    assert np.array_equal(first[0][0], res[0][0]) and np.array_equal(first[0][1], res[0][1])
                    assert np.array_equal(first[1], res[1])
    assert shared > 1000  # most of the 500-odd targets of each encounter share one of two manoeuvres
