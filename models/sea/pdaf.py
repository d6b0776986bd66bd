"""Probabilistic Data Association Filter (Bar-Shalom), single target in clutter.

State x = [x, y, vx, vy] (m, m/s), constant-velocity model x_k = F x_{k-1} + w,
w ~ N(0, Q); position measurements z = H x + v, v ~ N(0, R).

Per scan (docs/models.md C, paper ch. 5):

* predict:  x^- = F x,  P^- = F P F^T + Q;  z^ = H x^-,  S = H P^- H^T + R,
  K = P^- H^T S^-1;
* gate:     nu_i = z_i - z^ kept when nu_i^T S^-1 nu_i <= gamma
  (gamma = chi^2_{n_z}(P_G), 9.21 for P_G = 0.99, n_z = 2);
* weights:  L_i = N(nu_i; 0, S) P_D / lambda,
            beta_i = L_i / (1 - P_D P_G + sum_j L_j),
            beta_0 = (1 - P_D P_G) / (1 - P_D P_G + sum_j L_j);
* update:   nu = sum_i beta_i nu_i,  x = x^- + K nu,
            P = beta_0 P^- + (1 - beta_0) P^c + P~,
            P^c = P^- - K S K^T,  P~ = K (sum_i beta_i nu_i nu_i^T - nu nu^T) K^T.

The clutter's validation-region volume V = c_nz gamma^(n_z/2) |S|^(1/2)
(c_1 = 2, c_2 = pi, c_3 = 4 pi / 3) is :func:`gate_volume`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

UNIT_BALL = {1: 2.0, 2: np.pi, 3: 4.0 * np.pi / 3.0}  # c_nz, paper Table 2


@dataclass(frozen=True)
class PDAFParams:
    F: np.ndarray
    Q: np.ndarray
    H: np.ndarray
    R: np.ndarray
    p_detect: float
    p_gate: float
    gate: float  # gamma, squared Mahalanobis threshold
    clutter_density: float  # lambda, per m^2


@dataclass(frozen=True)
class Step:
    x: np.ndarray
    P: np.ndarray
    n_validated: int
    beta0: float


def cv_model(ts: float, accel_sd, factor: float = 1.0):
    """F and Q = factor * G diag(sd^2) G^T of the constant-velocity model [x, y, vx, vy].

    Parameters
    ----------
    ts : float
        The scan period (s).
    accel_sd : array_like
        The white acceleration's standard deviation per axis (m/s^2).
    factor : float
        A scale of Q.

    Returns
    -------
    tuple of numpy.ndarray
        F (4, 4) and Q (4, 4).
    """
    F = np.array([[1, 0, ts, 0], [0, 1, 0, ts], [0, 0, 1, 0], [0, 0, 0, 1]], float)
    G = np.array([[ts**2 / 2, 0], [0, ts**2 / 2], [ts, 0], [0, ts]], float)
    return F, factor * G @ np.diag(np.square(accel_sd)) @ G.T


def gate_volume(S, gamma, nz=2):
    """The volume of the validation gate {nu : nu' S^-1 nu <= gamma}: c_nz gamma^(nz/2) sqrt(det S).

    Parameters
    ----------
    S : numpy.ndarray
        The innovation covariance (nz, nz) (m^2).
    gamma : float
        The gate's squared Mahalanobis threshold.
    nz : int
        The measurement's dimension (c_nz the unit ball's volume).

    Returns
    -------
    float
        The gate's area (m^2 for nz = 2).
    """
    return UNIT_BALL[nz] * gamma ** (nz / 2.0) * np.sqrt(np.linalg.det(S))


def step(x, P, Z, p: PDAFParams) -> Step:
    """One predict + PDA update with the scan's measurements Z (m, 2).

    Parameters
    ----------
    x, P : numpy.ndarray
        The estimate (4,) (m, m/s) and its covariance (4, 4).
    Z : array_like
        float (m, 2): the scan's detections (m).
    p : PDAFParams
        The filter: model, measurement noise, detection and gate probabilities, gate, clutter density.

    Returns
    -------
    Step
        The updated estimate and covariance, the validated detections and beta0 (the probability
        that none is the target's); without a validated detection, the prediction.
    """
    xp = p.F @ x
    Pp = p.F @ P @ p.F.T + p.Q
    S = p.H @ Pp @ p.H.T + p.R
    Si = np.linalg.inv(S)
    K = Pp @ p.H.T @ Si
    Z = np.asarray(Z, float).reshape(-1, 2)
    nu = Z - p.H @ xp
    d2 = np.einsum("ij,jk,ik->i", nu, Si, nu)
    nu = nu[d2 <= p.gate]
    d2 = d2[d2 <= p.gate]
    if len(nu) == 0:
        return Step(xp, Pp, 0, 1.0)
    nz = nu.shape[1]
    norm = 1.0 / np.sqrt((2 * np.pi) ** nz * np.linalg.det(S))
    L = norm * np.exp(-0.5 * d2) * p.p_detect / p.clutter_density
    miss = 1.0 - p.p_detect * p.p_gate
    denom = miss + L.sum()
    beta = L / denom
    beta0 = miss / denom
    nu_c = beta @ nu
    x_new = xp + K @ nu_c
    spread = (nu * beta[:, None]).T @ nu - np.outer(nu_c, nu_c)
    P_new = beta0 * Pp + (1 - beta0) * (Pp - K @ S @ K.T) + K @ spread @ K.T
    return Step(x_new, P_new, int(len(nu)), float(beta0))


def run(x0, P0, scans, p: PDAFParams) -> list[Step]:
    """Filter a sequence of scans (list of (m, 2) arrays).

    Parameters
    ----------
    x0, P0 : array_like
        The initial estimate (4,) and covariance (4, 4).
    scans : list of numpy.ndarray
        One (m, 2) array of detections per scan (m).
    p : PDAFParams
        The filter.

    Returns
    -------
    list of Step
        One :func:`step` per scan.
    """
    x, P = np.asarray(x0, float), np.asarray(P0, float)
    out = []
    for Z in scans:
        st = step(x, P, Z, p)
        out.append(st)
        x, P = st.x, st.P
    return out
