"""The compiled band detectors agree with the numpy DWC model (models.wellclear)."""
import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from models.air import bands_kernels as bk
from models.air import wellclear
from tests.helpers import PHASE_I


def _random_states(seed, n=4000):
    rng = np.random.default_rng(seed)
    s = rng.uniform(-9000, 9000, (3, n)) * np.array([[1], [1], [0.05]])
    v = rng.uniform(-250, 250, (3, n)) * np.array([[1], [1], [0.1]])
    v[:, : n // 10] = 0.0  # static pairs
    s[2, n // 10: n // 5] = 0.0  # co-altitude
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
