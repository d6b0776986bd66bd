"""PDAF against Stone Soup 1.9.1 (shared/oracle/maritime/pdaf_stonesoup) and on constructed scans."""

import numpy as np
import pandas as pd
import pytest

from models.sea import pdaf
from pipeline.replay import cli as replay
from tests.conftest import SHARED

ORACLE = SHARED / "oracle" / "maritime" / "pdaf_stonesoup"


def test_estimates_match_stone_soup(tmp_path):
    if not ORACLE.is_dir():
        pytest.skip("shared/oracle not present")
    out = tmp_path / "est.csv"
    assert replay.main(["pdaf", str(ORACLE / "measurements.csv"), "--out", str(out)]) == 0
    ours = pd.read_csv(out).sort_values(["run", "step"]).reset_index(drop=True)
    ref = pd.read_csv(ORACLE / "estimates.csv").sort_values(["run", "step"]).reset_index(drop=True)
    assert len(ours) == len(ref) == 5 * 50
    for c in ("x", "y", "vx", "vy", "P_xx", "P_yy", "P_vxvx", "P_vyvy", "P_xy", "beta0"):
        assert np.abs(ours[c] - ref[c]).max() <= 1e-9, c
    assert (ours.n_validated == ref.n_validated).all()


def _params(clutter=0.05):
    F, Q = pdaf.cv_model(1.0, [0.1, 0.1], factor=10.0)
    H = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0]])
    return pdaf.PDAFParams(F, Q, H, np.diag([100.0, 100.0]), 0.95, 0.99, 9.21, clutter)


def test_single_measurement_without_clutter_weight_is_nearly_kalman():
    p = _params(clutter=1e-12)  # clutter weight vanishes: beta_1 -> 1
    x0, P0 = np.array([0.0, 0, 1, 0]), np.eye(4)
    st = pdaf.step(x0, P0, np.array([[1.5, 0.2]]), p)
    xp, Pp = p.F @ x0, p.F @ P0 @ p.F.T + p.Q
    S = p.H @ Pp @ p.H.T + p.R
    K = Pp @ p.H.T @ np.linalg.inv(S)
    assert np.allclose(st.x, xp + K @ (np.array([1.5, 0.2]) - p.H @ xp))
    assert np.allclose(st.P, Pp - K @ S @ K.T, atol=1e-9) and st.beta0 < 1e-9


def test_no_validated_measurement_keeps_the_prediction():
    p = _params()
    st = pdaf.step(np.zeros(4), np.eye(4), np.array([[500.0, 500.0]]), p)
    assert st.n_validated == 0 and st.beta0 == 1.0
    assert np.allclose(st.P, p.F @ np.eye(4) @ p.F.T + p.Q)


def test_weights_sum_to_one_and_covariance_stays_positive():
    rng = np.random.default_rng(1)
    p = _params()
    x, P = np.array([0.0, 0, 1, 1]), np.eye(4) * 4
    for _ in range(30):
        Z = rng.normal(0, 8, (rng.integers(0, 20), 2)) + (p.H @ (p.F @ x))
        st = pdaf.step(x, P, Z, p)
        assert 0.0 < st.beta0 <= 1.0
        assert np.all(np.linalg.eigvalsh(st.P) > 0)
        x, P = st.x, st.P


def test_gate_volume_uses_the_unit_ball():
    S = np.diag([4.0, 9.0])
    assert pdaf.gate_volume(S, 9.21) == pytest.approx(np.pi * 9.21 * 6.0)
    assert pdaf.UNIT_BALL == {1: 2.0, 2: np.pi, 3: 4 * np.pi / 3}
