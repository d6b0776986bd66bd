"""The intruder track the DAA sees: a constant-velocity Kalman filter per encounter over the sensor's
reports (:mod:`models.air.surveillance.sensors`), all encounters at once (simdkalman's vectorised predict and
update), and the DAA's view of the intruder built from it.

Filter: state (x, y, z, vx, vy, vz), x_k+1 = F x_k + w with F = [[I, dt I], [0, I]] and white-noise
acceleration (sigma_h horizontally, sigma_v vertically): Q = q^2 [[dt^4/4, dt^3/2], [dt^3/2, dt^2]]
per axis.  A diffuse prior (sigma 10^6 m, 10^4 m/s) makes the first reports set the track; an
encounter without a report at a step is only predicted.  The track is *declared* once ``confirm``
reports have arrived and stays so while the last one is at most ``coast`` s old.

The DAA's view (:class:`TrackView`): the intruder at its track estimate, with the track's
covariance as the intruder's standard deviations (``SUMData`` order: s_EW = sqrt(P_xx),
s_NS = sqrt(P_yy), s_EN = sign(P_xy) sqrt|P_xy|, sz, and likewise for the velocity); no alert while
no track is declared.  The ownship's navigation is exact (zero sigmas).  The track errors are those
of the encounter's unmitigated geometry: before the ownship's first manoeuvre the two flights are
the same; afterwards the sensor's geometry is taken as unchanged (an approximation, said in the docs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from simdkalman import primitives as kf

from models.air.surveillance.sensors import Sensor, measure
from models.air.wellclear import dwc as wellclear
from models.air.wellclear import uncertainty as su

_PRIOR_SD = (1e6, 1e6, 1e6, 1e4, 1e4, 1e4)


@dataclass(frozen=True)
class Tracker:
    accel_sd_h: float  # m/s^2, white-noise acceleration horizontally
    accel_sd_v: float  # m/s^2, vertically
    confirm: int  # reports before the track is declared
    coast: float  # s a declared track survives without reports


def _model(tr: Tracker, dt: float):
    F = np.eye(6)
    F[:3, 3:] = dt * np.eye(3)
    q = np.array([tr.accel_sd_h, tr.accel_sd_h, tr.accel_sd_v]) ** 2
    Q = np.zeros((6, 6))
    for a in range(3):
        Q[a, a], Q[a, a + 3] = q[a] * dt**4 / 4, q[a] * dt**3 / 2
        Q[a + 3, a], Q[a + 3, a + 3] = q[a] * dt**3 / 2, q[a] * dt**2
    return F, Q


def track(tr: Tracker, z: np.ndarray, R: np.ndarray, dt: float):
    """A constant-velocity Kalman filter per encounter over the sensor's reports.

    Parameters
    ----------
    tr : Tracker
        The tracker: process noise, reports to confirm a track, coast time (s).
    z : numpy.ndarray
        float (T, n, m): reports (m, m/s; NaN: none); m = 6 (position and velocity) or 3.
    R : numpy.ndarray
        float (T, n, m, m): their error covariances.
    dt : float
        Step (s).

    Returns
    -------
    tuple of numpy.ndarray
        The filtered estimates (T, n, 6), their covariances (T, n, 6, 6) and the declared mask (T, n):
        confirmed by ``tr.confirm`` reports and not coasting longer than ``tr.coast``.
    """
    T, n, m = z.shape
    F, Q = _model(tr, dt)
    H = np.eye(6)[:m][None]
    mean = np.zeros((n, 6, 1))
    cov = np.broadcast_to(np.diag(np.square(_PRIOR_SD)), (n, 6, 6)).copy()
    est, P = np.empty((T, n, 6)), np.empty((T, n, 6, 6))
    got = ~np.isnan(z).any(axis=-1)
    count = np.cumsum(got, axis=0)
    last = np.where(got, np.arange(T)[:, None] * dt, -np.inf)
    last = np.maximum.accumulate(last, axis=0)
    for k in range(T):
        if k:
            mean, cov = kf.predict(mean, cov, F[None], Q[None])
        if got[k].any():
            mean, cov = kf.update_with_nan_check(mean, cov, H, R[k], z[k][..., None])
        est[k], P[k] = mean[..., 0], cov
    declared = (count >= tr.confirm) & (np.arange(T)[:, None] * dt - last <= tr.coast)
    return est, P, declared


def sigmas_of(P: np.ndarray) -> np.ndarray:
    """The standard deviations DAIDALUS' SUM reads from a track's covariances.

    Parameters
    ----------
    P : numpy.ndarray
        float (..., 6, 6): covariances of (x, y, z, vx, vy, vz) (m, m/s).

    Returns
    -------
    numpy.ndarray
        float (..., 8), in SUMData's order: the standard deviations of x and y and the signed square
        root of their covariance, the standard deviation of z, then the same for vx, vy and vz
        (m, m/s).
    """

    def root(c):
        return np.sign(c) * np.sqrt(np.abs(c))

    d = np.sqrt(np.maximum(np.diagonal(P, axis1=-2, axis2=-1), 0.0))
    return np.stack(
        [d[..., 0], d[..., 1], root(P[..., 0, 1]), d[..., 2], d[..., 3], d[..., 4], root(P[..., 3, 4]), d[..., 5]],
        axis=-1,
    )


@dataclass(frozen=True)
class TrackView:
    """What the DAA knows of the intruder per step and encounter."""

    err: np.ndarray  # (T, n, 6) track estimate minus the true state
    declared: np.ndarray  # (T, n) bool
    sigmas: np.ndarray  # (T, n, 8) the track's standard deviations (SUMData order)
    t_declared: np.ndarray  # (n,) s, first declaration (NaN: never)

    def seen(self, intr_rows: np.ndarray, k, idx) -> np.ndarray:
        """The intruder rows as the DAA sees them at steps ``k`` of encounters ``idx``."""
        return intr_rows + self.err[k, idx]

    def alerter_for(self, alerter: wellclear.Alerter, k: int, j: int) -> wellclear.Alerter:
        """The alerter of encounter j at step k: with the track's uncertainty when it has SUM."""
        if alerter.sum is None:
            return alerter
        terms = su.pair_terms(alerter.sum, np.zeros(4), su.aircraft_sigmas(self.sigmas[k, j]))
        return su.for_pair(alerter, terms[0])

    def evaluate(self, own_rows, intr_rows, alerter: wellclear.Alerter, k, idx) -> wellclear.DWCResult:
        """DWC alerting on the seen intruder (SUM with the track's sigmas when the alerter has it);
        alert level 0 where no track is declared."""
        seen = self.seen(intr_rows, k, idx)
        s = tuple(own_rows[:, c] - seen[:, c] for c in range(3))
        v = tuple(own_rows[:, c] - seen[:, c] for c in range(3, 6))
        if alerter.sum is None:
            res = wellclear.evaluate(s, v, alerter)
        else:
            terms = su.pair_terms(alerter.sum, np.zeros((len(seen), 4)), su.aircraft_sigmas(self.sigmas[k, idx]))
            res = su.evaluate(s, v, alerter, terms)
        blind = ~self.declared[k, idx]
        return wellclear.DWCResult(
            levels=res.levels,
            alert_level=np.where(blind, np.int8(0), res.alert_level),
            wcv_violation=res.wcv_violation & ~blind,
            time_to_corrective=res.time_to_corrective,
            wcs=np.where(blind, np.int8(0), res.wcs),
            metrics=res.metrics,
        )


def view(sensor: Sensor, tracker: Tracker, own: np.ndarray, intr: np.ndarray, dt: float, rng) -> TrackView:
    """The DAA's view of intruders ``intr`` (T, n, 6) seen from ``own`` (T, n, 6) through ``sensor``.

    Parameters
    ----------
    sensor : Sensor
        What measures the intruder (:func:`models.air.surveillance.sensors.measure`).
    tracker : Tracker
        The filter over its reports (:func:`track`).
    own, intr : numpy.ndarray
        float (T, n, 6): the true states (m, m/s).
    dt : float
        Step (s).
    rng : numpy.random.Generator
        The sensor's random stream.

    Returns
    -------
    TrackView
        The track's errors against the truth, its declared mask, its SUM sigmas and the first
        declared time per encounter (s, NaN: never).
    """
    z, R = measure(sensor, own, intr, dt, rng)
    est, P, declared = track(tracker, z, R, dt)
    t = np.arange(intr.shape[0]) * dt
    first = np.where(declared.any(axis=0), t[np.argmax(declared, axis=0)], np.nan)
    return TrackView(err=est - intr, declared=declared, sigmas=sigmas_of(P), t_declared=first)
