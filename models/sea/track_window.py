"""Track maintenance for a PDAF in clutter: loss detection and re-initiation from a window of scans.

A PDAF track seduced by clutter keeps updating (the clutter in its gate has, on
average, exactly the likelihood the filter expects of clutter, so beta_0 and an
IPDA existence probability stay put) while the true detection lies outside the
gate: nothing inside the filter says the track is lost.  The targets of an
encounter hold course and speed, so the last K scans say it instead:

* support of a constant-velocity hypothesis (p, v) at time t: the number of
  the window's scans (times t_i, detections Z_i) with a detection within the
  inlier radius r = g * sigma_R of p + v (t_i - t);
* the track (x, y, vx, vy) is *suspect* when its own support is below M;
* then every pair of detections, one from each of the two newest scans and
  one from each of the two oldest (so one missed detection at either end does
  not hide the target), defines a hypothesis v = (z_a - z_b) / (t_a - t_b),
  p = z_a + v (t - t_a); those faster than ``max_speed_mps`` are dropped;
* the best-supported hypothesis restarts the track when its support is at
  least M_new and above the track's: the least-squares constant-velocity fit of
  its inliers (per axis z_i = p + v (t_i - t) + e_i, e_i ~ N(0, sigma_R^2))
  gives x = (p, v) and P = sigma_R^2 (A^T A)^-1 per axis.

With clutter density lambda and inlier area pi r^2, a scan supports a random
hypothesis with probability 1 - exp(-lambda pi r^2) (0.25 for the paper's
lambda = 0.01 m^-2, r = 3 m) and the true one with P_D (1 - exp(-g^2 / 2))
(0.91): M_new of K separates them (tests/models/test_track_window.py measures
both rates).  The PDAF itself (models.sea.pdaf) is unchanged.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class WindowParams:
    enabled: bool
    scans: int  # K, the window length
    min_support: int  # M: a track supported by fewer scans is suspect
    restart_support: int  # M_new: a hypothesis needs this many supporting scans to restart the track
    inlier_sigma: float  # g: the inlier radius in measurement standard deviations
    r_sd_m: float  # sigma_R
    max_speed_mps: float  # hypotheses faster than this are not targets


class TrackWindow:
    """The last K scans of one target and the support test on them."""

    def __init__(self, p: WindowParams):
        self.p = p
        self.scans: deque = deque(maxlen=p.scans)
        self.restarts: list = []  # times of the restarts

    def add(self, t: float, points) -> None:
        self.scans.append((float(t), np.asarray(points, float).reshape(-1, 2)))

    def support(self, pos, vel, t: float) -> int:
        """Scans of the window with a detection within the inlier radius of pos + vel (t_i - t)."""
        r2 = (self.p.inlier_sigma * self.p.r_sd_m) ** 2
        n = 0
        for ti, z in self.scans:
            if len(z):
                c = np.asarray(pos) + np.asarray(vel) * (ti - t)
                n += bool((np.sum((z - c) ** 2, axis=1) <= r2).any())
        return n

    def check(self, x, P, t: float):
        """(x, P) of the track after the test at time t (the newest scan's): unchanged, or restarted
        from the best-supported constant-velocity hypothesis of the window."""
        p = self.p
        if not p.enabled or len(self.scans) < p.scans:
            return x, P
        own = self.support(x[:2], x[2:], t)
        if own >= p.min_support:
            return x, P
        best = self._best(t)
        if best is None:
            return x, P
        support, pos, vel = best
        if support < p.restart_support or support <= own:
            return x, P
        fit = self._fit(pos, vel, t)
        if fit is None:
            return x, P
        self.restarts.append(t)
        return fit

    def _best(self, t: float):
        """(support, p, v) of the best hypothesis from the window's end pairs, or None."""
        scans = list(self.scans)
        newest, oldest = scans[-2:], scans[:2]
        best = None
        for ta, za in newest:
            for tb, zb in oldest:
                if not len(za) or not len(zb) or ta == tb:
                    continue
                v = (za[:, None, :] - zb[None, :, :]) / (ta - tb)  # (a, b, 2)
                pos = za[:, None, :] + v * (t - ta)
                ok = np.hypot(v[..., 0], v[..., 1]) <= self.p.max_speed_mps
                for i, j in zip(*np.nonzero(ok)):
                    s = self.support(pos[i, j], v[i, j], t)
                    if best is None or s > best[0]:
                        best = (s, pos[i, j], v[i, j])
        return best

    def _fit(self, pos, vel, t: float):
        """Least-squares (p, v) at time t of the hypothesis' inliers (the nearest detection of each
        supporting scan) and its covariance; None with fewer than two distinct times."""
        r2 = (self.p.inlier_sigma * self.p.r_sd_m) ** 2
        ts, zs = [], []
        for ti, z in self.scans:
            if len(z):
                c = pos + vel * (ti - t)
                d2 = np.sum((z - c) ** 2, axis=1)
                k = int(np.argmin(d2))
                if d2[k] <= r2:
                    ts.append(ti - t)
                    zs.append(z[k])
        if len(set(ts)) < 2:
            return None
        A = np.column_stack([np.ones(len(ts)), ts])
        Z = np.array(zs)
        coef, *_ = np.linalg.lstsq(A, Z, rcond=None)  # rows: p, v; columns: x, y
        C = self.p.r_sd_m ** 2 * np.linalg.inv(A.T @ A)  # per axis
        x = np.array([coef[0, 0], coef[0, 1], coef[1, 0], coef[1, 1]])
        P = np.zeros((4, 4))
        for ax in (0, 1):
            idx = [ax, 2 + ax]
            P[np.ix_(idx, idx)] = C
        return x, P
