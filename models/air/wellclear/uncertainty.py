"""Sensor uncertainty mitigation (SUM) of DAIDALUS v2.0.4: the z-scores, each aircraft's standard
deviations, the pair's error terms, and alert levels with them (the detector: :mod:`models.air.wellclear.sum`).

Each aircraft carries the standard deviations of its state (``SUMData``): horizontal position
(s_EW, s_NS and s_EN, the signed square root of the EW-NS covariance), vertical position, horizontal
velocity (v_EW, v_NS, v_EN) and vertical speed.  A horizontal 2x2 covariance is reduced to the
square root of its largest eigenvalue (:func:`horizontal_sigma`).  A pair's error terms are the sums
of the two aircraft's sigmas, times the z-scores of :class:`SUMScores` (the velocity one after the
range-dependent z-score, applied inside the detector).

Alert levels with uncertainty follow DAIDALUS ``DaidalusCore.check_alerting_thresholds``: from the
most severe level down, a level holds when the loss interval over [0, lookahead] of its detector
starts at 0 or before the level's alerting time (``ConflictData.conflictBefore``).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from models.air.wellclear import dwc as wellclear
from models.air.wellclear import sum as wcv_sum
from models.air.wellclear.dwc import Alerter, DWCResult, LevelResult
from models.air.wellclear.sum import PLAIN, ROW
from models.air.wellclear.ulps import almost_equals


@dataclass(frozen=True)
class SUMScores:
    """The z-scores of WCV_TAUMOD_SUM (DAIDALUS parameters ``h_pos_z_score`` ... ``v_vel_z_score``)."""

    h_pos: float
    h_vel_min: float
    h_vel_max: float
    h_vel_distance: float  # m: below this range the velocity z-score rises towards h_vel_max
    v_pos: float
    v_vel: float


def horizontal_sigma(x_std, y_std, xy_std):
    """sqrt of the largest eigenvalue of [[x^2, c], [c, y^2]], c = sign(xy) xy^2 (SUMData.horizontal_uncertainty).

    lambda_max = m + sqrt(max(m^2 - det, 0)), m = (x^2 + y^2)/2, det = x^2 y^2 - c^2; the square
    roots taken of max(., 0) (DAIDALUS sqrt_safe).

    Parameters
    ----------
    x_std, y_std : numpy.ndarray
        Standard deviations along east and north (m or m/s).
    xy_std : numpy.ndarray
        The signed square root of their covariance.

    Returns
    -------
    numpy.ndarray
        The horizontal sigma (the units of the inputs).
    """
    vx, vy = np.square(x_std), np.square(y_std)
    cov = np.where(np.asarray(xy_std) >= 0, 1.0, -1.0) * np.square(xy_std)
    m = 0.5 * (vx + vy)
    lam = m + np.sqrt(np.maximum(m * m - (vx * vy - cov * cov), 0.0))
    return np.sqrt(np.maximum(lam, 0.0))


def aircraft_sigmas(std: np.ndarray) -> np.ndarray:
    """(N, 8) standard deviations in SUMData's order (SI) -> (N, 4): horizontal position, vertical
    position, horizontal velocity, vertical speed sigma.

    Parameters
    ----------
    std : numpy.ndarray
        float (N, 8): s_E, s_N, s_EN, s_U, v_E, v_N, v_EN, v_U (m, m/s; the EN terms signed roots).

    Returns
    -------
    numpy.ndarray
        float (N, 4): :func:`horizontal_sigma` of the position, |s_U|, that of the velocity, |v_U|.
    """
    std = np.asarray(std, dtype=float).reshape(-1, 8)
    return np.column_stack(
        [
            horizontal_sigma(std[:, 0], std[:, 1], std[:, 2]),
            np.abs(std[:, 3]),
            horizontal_sigma(std[:, 4], std[:, 5], std[:, 6]),
            np.abs(std[:, 7]),
        ]
    )


def pair_terms(scores: SUMScores, own: np.ndarray, intr: np.ndarray) -> np.ndarray:
    """(N, 7) error terms of volume rows (models.air.wellclear.sum) from the two aircraft's (N, 4) sigmas.

    Parameters
    ----------
    scores : SUMScores
        The z-scores.
    own, intr : numpy.ndarray
        float (N, 4) or (4,): each aircraft's :func:`aircraft_sigmas`.

    Returns
    -------
    numpy.ndarray
        float (N, 7): s_err, sz_err, the velocity sigma sum, vz_err, then the velocity z-score's
        minimum, maximum and distance (the volume row's columns after its four thresholds).
    """
    own, intr = np.broadcast_arrays(np.asarray(own, float).reshape(-1, 4), np.asarray(intr, float).reshape(-1, 4))
    tot = own + intr
    n = tot.shape[0]
    return np.column_stack(
        [
            scores.h_pos * tot[:, 0],
            scores.v_pos * tot[:, 1],
            tot[:, 2],
            scores.v_vel * tot[:, 3],
            np.full(n, scores.h_vel_min),
            np.full(n, scores.h_vel_max),
            np.full(n, scores.h_vel_distance),
        ]
    )


def for_pair(alerter: Alerter, terms) -> Alerter:
    """The alerter of one pair: every level carries the pair's error terms (7,).

    Parameters
    ----------
    alerter : Alerter
        The alerter without uncertainty.
    terms : sequence of float
        The pair's :func:`pair_terms` row.

    Returns
    -------
    Alerter
        A copy whose every level has ``uncertainty`` = ``terms``.
    """
    t = tuple(float(x) for x in terms)
    return replace(alerter, levels=tuple(replace(lv, uncertainty=t) for lv in alerter.levels))


def _rows(alerter: Alerter, k: int, terms: np.ndarray) -> np.ndarray:
    lv = alerter.levels[k]
    rows = np.empty((terms.shape[0], ROW))
    rows[:, :PLAIN] = (lv.dthr, lv.zthr, lv.tthr, lv.tcoa)
    rows[:, PLAIN:] = terms
    return rows


@dataclass(frozen=True)
class SUMAlerts:
    """Per row: the alert level and, per level (L, N), the loss interval over [0, lookahead]."""

    alert_level: np.ndarray
    time_in: np.ndarray
    time_out: np.ndarray
    conflict: np.ndarray
    holds: np.ndarray  # (L, N) each level's condition (a loss entered at 0 or before its alerting time)


def alert_levels(s: np.ndarray, v: np.ndarray, alerter: Alerter, terms: np.ndarray) -> SUMAlerts:
    """Alert levels of relative states s, v (N, 3) with per-row error terms (N, 7).

    Parameters
    ----------
    s, v : numpy.ndarray
        float (N, 3): relative positions (m) and velocities (m/s), own - intruder.
    alerter : Alerter
        The alerter (its levels' volumes, alerting times and lookahead).
    terms : numpy.ndarray
        float (N, 7): each pair's :func:`pair_terms`.

    Returns
    -------
    SUMAlerts
        Per row the alert level; per level and row the loss interval over the lookahead, the
        conflict flag and the level's alert condition.
    """
    s = np.ascontiguousarray(s, dtype=float).reshape(-1, 3)
    v = np.ascontiguousarray(v, dtype=float).reshape(-1, 3)
    terms = np.asarray(terms, dtype=float).reshape(-1, ROW - PLAIN)
    n, L = s.shape[0], len(alerter.levels)
    t_in, t_out = np.empty((L, n)), np.empty((L, n))
    for k in range(L):
        iv = wcv_sum.intervals(_rows(alerter, k, terms), s, v, np.full(n, alerter.lookahead))
        t_in[k], t_out[k] = iv[:, 0], iv[:, 1]
    conflict = (t_in < t_out) & ~almost_equals(t_in, t_out)
    holds = np.zeros((L, n), dtype=bool)
    level = np.zeros(n, dtype=np.int8)
    for k in range(L - 1, -1, -1):  # most severe first: the first that holds
        at = alerter.levels[k].alerting_time
        holds[k] = conflict[k] & ((t_in[k] == 0.0) | ((t_in[k] < at) & ~almost_equals(t_in[k], at)))
        level = np.where((level == 0) & holds[k], np.int8(k + 1), level)
    return SUMAlerts(level, t_in, t_out, conflict, holds)


def evaluate(s, v, alerter: Alerter, terms) -> DWCResult:
    """:func:`models.air.wellclear.dwc.evaluate` with uncertainty: the levels, alert level, LoWC (the corrective
    volume entered at 0) and WCS from WCV_TAUMOD_SUM; the geometry columns from the nominal states.

    Parameters
    ----------
    s, v : tuple of array_like
        Relative position (m) and velocity (m/s), own - intruder, per row.
    alerter : Alerter
        The alerter.
    terms : numpy.ndarray
        float (N, 7): each row's :func:`pair_terms`.

    Returns
    -------
    models.air.wellclear.dwc.DWCResult
        As :func:`models.air.wellclear.dwc.evaluate` returns it.
    """
    s3 = np.column_stack([np.asarray(c, dtype=float) for c in s])
    v3 = np.column_stack([np.asarray(c, dtype=float) for c in v])
    a = alert_levels(s3, v3, alerter, terms)
    levels = [
        LevelResult(
            conflict=a.conflict[k],
            time_in=np.where(a.conflict[k], a.time_in[k], np.inf),
            time_out=np.where(a.conflict[k], a.time_out[k], -np.inf),
            violation_now=a.conflict[k] & (a.time_in[k] == 0.0),
            alerting=a.holds[k],
        )
        for k in range(len(alerter.levels))
    ]
    corr = levels[alerter.corrective_level - 1]
    return DWCResult(
        levels=levels,
        alert_level=a.alert_level,
        wcv_violation=corr.violation_now,
        time_to_corrective=np.where(corr.violation_now, 0.0, corr.time_in),
        wcs=wellclear.well_clear_score(a.alert_level, corr.violation_now),
        metrics=wellclear.pair_metrics(
            tuple(np.asarray(c, dtype=float) for c in s),
            tuple(np.asarray(c, dtype=float) for c in v),
            alerter.lookahead,
            alerter.corrective.dthr,
        ),
    )


SIGMA_LIMITS = {"position": 10.0 * 1852.0, "velocity": 500.0 * 1852.0 / 3600.0}  # m, m/s: above is implausible
_KIND = ("position",) * 4 + ("velocity",) * 4


def invalid_sigma(std: np.ndarray):
    """The first bad entry of (N, 8) standard deviations (SI, SUMData order) as (row, column, expected),
    or None: NaN or infinite, negative (the signed covariance roots s_EN, v_EN aside), a position sigma
    above 10 NM or a velocity sigma above 500 kt, or a horizontal covariance that is not positive
    semi-definite (cov^2 > var_x var_y, cov = sign(s_EN) s_EN^2).

    Parameters
    ----------
    std : numpy.ndarray
        float (N, 8): standard deviations in SUMData's order (m, m/s).

    Returns
    -------
    tuple or None
        (row, column, what was expected) of the first bad entry; None when every entry is valid.
    """
    std = np.asarray(std, dtype=float).reshape(-1, 8)
    for r, row in enumerate(std):
        for c, x in enumerate(row):
            signed = c in (2, 6)
            if not np.isfinite(x):
                return r, c, "a finite standard deviation"
            if x < 0 and not signed:
                return r, c, "a standard deviation >= 0"
            limit = SIGMA_LIMITS[_KIND[c]]
            if abs(x) > limit:
                unit = "10 NM" if _KIND[c] == "position" else "500 kt"
                return r, c, f"at most {unit} (a plausible {_KIND[c]} sigma)"
        for c in (2, 6):
            if row[c] ** 4 > row[c - 2] ** 2 * row[c - 1] ** 2 * (1 + 1e-12):
                return r, c, "a covariance root with s_EN^2 <= s_EW s_NS (a positive semi-definite covariance)"
    return None
