"""Track maintenance for a PDAF in clutter: loss detection and re-initiation from a window of scans.

A PDAF track seduced by clutter keeps updating (the clutter in its gate has, on
average, the likelihood the filter expects of clutter, so beta_0 or an IPDA
existence probability stay put) while the true detection lies outside the gate:
nothing inside the filter says the track is lost.  The targets of an encounter
hold course and speed, so the last K scans (times t_i, detections Z_i) say it:

* the score of a constant-velocity trajectory h(t) = p + v (t - t_K) is the
  log-likelihood ratio of "a target on h" against "clutter only" over the
  window (the per-scan ratio of the PDA model, docs/models.md C):

      L(h) = sum_i log( 1 - P_D + (P_D / lambda) sum_{z in Z_i} N(z; h(t_i), R) );

* hypotheses: every pair of detections, one from each of the two newest scans
  and one from each of the two oldest (one missed detection at either end does
  not hide the target), v = (z_a - z_b) / (t_a - t_b), those faster than
  ``max_speed_mps`` dropped; each is refined once by the least-squares
  constant-velocity fit of its inliers (the nearest detection of a scan within
  ``inlier_sigma`` sigma_R), ``refine_passes`` times, and scored; the track's
  own trajectory is refined the same way as one more hypothesis (a track that
  is right restarts onto its own fit, which moves it little);
* the track (its position and velocity, extrapolated back) is scored the same
  way; when the best hypothesis beats it by ``restart_margin`` (a likelihood
  ratio of e^margin) with at least ``restart_support`` inlier scans, the track
  restarts from that fit: x = (p, v), P = sigma_R^2 (A^T A)^-1 per axis
  (A = [1, t_i - t_K] of the inliers).

Counting scans with a detection near the track does not work: the clutter
surrounds the target (density lambda around the detection) and a seduced track
is near clutter in most scans; the likelihood ratio weighs how near.  The PDAF
itself (models.sea.pdaf) is unchanged.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class WindowParams:
    enabled: bool
    scans: int  # K, the window length
    restart_margin: float  # log-likelihood ratio the best hypothesis must beat the track by
    restart_support: int  # inlier scans the restarting hypothesis needs
    refine_passes: int  # least-squares refits of each hypothesis (inliers recomputed each time)
    inlier_sigma: float  # the refinement's inlier radius, in sigma_R
    max_speed_mps: float  # hypotheses faster than this are not targets
    r_sd_m: float  # sigma_R (R = sigma_R^2 I)
    p_detect: float  # P_D
    clutter_density: float  # lambda, 1/m^2


class TrackWindow:
    """The last K scans of one target, the trajectory score and the restart test on them."""

    def __init__(self, p: WindowParams):
        self.p = p
        self.scans: deque = deque(maxlen=p.scans)
        self.restarts: list = []  # times of the restarts

    def add(self, t: float, points) -> None:
        self.scans.append((float(t), np.asarray(points, float).reshape(-1, 2)))

    def check(self, x, P, t: float):
        """(x, P) of the track after the test at time t (the newest scan's): unchanged, or restarted
        from the best constant-velocity fit of the window."""
        p = self.p
        if not p.enabled or len(self.scans) < p.scans:
            return x, P
        tau, Z, m = self._stack(t)
        own = float(self._score(x[None, :2], x[None, 2:], tau, Z, m)[0])
        hyp = self._hypotheses(tau, Z, m)
        pos, vel = (
            (x[None, :2], x[None, 2:])
            if hyp is None
            else (np.vstack([x[None, :2], hyp[0]]), np.vstack([x[None, 2:], hyp[1]]))
        )
        for k in range(p.refine_passes):
            pos, vel, n_in = self._refine(pos, vel, tau, Z, m)
            if k == 0:  # most pairs refine onto the same few lines: keep one of each
                _, first = np.unique(np.round(np.hstack([pos, vel]), 3), axis=0, return_index=True)
                first = np.sort(first)
                pos, vel, n_in = pos[first], vel[first], n_in[first]
        score = np.where(n_in >= p.restart_support, self._score(pos, vel, tau, Z, m), -np.inf)
        k = int(np.argmax(score))
        if not score[k] - own >= p.restart_margin:
            return x, P
        self.restarts.append(t)
        return self._fit(pos[k], vel[k], tau, Z, m)

    # ------------------------------------------------------------------
    def _stack(self, t):
        """Scan times relative to t (S,), detections padded to (S, M, 2) and their mask (S, M)."""
        S = len(self.scans)
        M = max(1, max(len(z) for _, z in self.scans))
        tau = np.array([ti - t for ti, _ in self.scans])
        Z = np.zeros((S, M, 2))
        m = np.zeros((S, M), dtype=bool)
        for i, (_, z) in enumerate(self.scans):
            Z[i, : len(z)] = z
            m[i, : len(z)] = True
        return tau, Z, m

    def _d2(self, pos, vel, tau, Z):
        """Squared distances (H, S, M) of every detection to each trajectory's position at its scan."""
        dx = Z[None, :, :, 0] - (pos[:, None, None, 0] + vel[:, None, None, 0] * tau[None, :, None])
        dy = Z[None, :, :, 1] - (pos[:, None, None, 1] + vel[:, None, None, 1] * tau[None, :, None])
        return dx * dx + dy * dy

    def _score(self, pos, vel, tau, Z, m):
        """L(h) of each trajectory (H,)."""
        p = self.p
        var = p.r_sd_m**2
        lik = np.where(m[None], np.exp(-0.5 * self._d2(pos, vel, tau, Z) / var) / (2 * np.pi * var), 0.0)
        return np.log(1.0 - p.p_detect + p.p_detect / p.clutter_density * lik.sum(axis=-1)).sum(axis=-1)

    def _hypotheses(self, tau, Z, m):
        """(pos, vel) at t of the end pairs' trajectories (H, 2) each, or None."""
        S = len(tau)
        pos, vel = [], []
        for a in (S - 1, S - 2):
            for b in (0, 1):
                za, zb = Z[a][m[a]], Z[b][m[b]]
                if not len(za) or not len(zb):
                    continue
                v = ((za[:, None, :] - zb[None, :, :]) / (tau[a] - tau[b])).reshape(-1, 2)
                p0 = (za[:, None, :] - (za[:, None, :] - zb[None, :, :]) / (tau[a] - tau[b]) * tau[a]).reshape(-1, 2)
                ok = np.hypot(v[:, 0], v[:, 1]) <= self.p.max_speed_mps
                pos.append(p0[ok])
                vel.append(v[ok])
        if not pos or not sum(len(q) for q in pos):
            return None
        return np.concatenate(pos), np.concatenate(vel)

    def _inliers(self, pos, vel, tau, Z, m):
        """Per trajectory and scan, the nearest detection (H, S, 2) and whether it is an inlier (H, S)."""
        d2 = np.where(m[None], self._d2(pos, vel, tau, Z), np.inf)
        k = np.argmin(d2, axis=-1)
        near = np.take_along_axis(d2, k[..., None], axis=-1)[..., 0]
        z = Z[np.arange(len(tau))[None, :], k]
        return z, near <= (self.p.inlier_sigma * self.p.r_sd_m) ** 2

    def _refine(self, pos, vel, tau, Z, m):
        """Least-squares constant-velocity fits of each hypothesis' inliers: (pos, vel, inlier count);
        a fit with fewer than two inlier times keeps the hypothesis."""
        z, w = self._inliers(pos, vel, tau, Z, m)
        w = w.astype(float)
        s0, s1, s2 = w.sum(1), (w * tau).sum(1), (w * tau**2).sum(1)
        zs, zt = (w[..., None] * z).sum(1), (w[..., None] * tau[None, :, None] * z).sum(1)
        det = s0 * s2 - s1**2
        good = det > 1e-9
        safe = np.where(good, det, 1.0)[:, None]
        p_new = (s2[:, None] * zs - s1[:, None] * zt) / safe
        v_new = (s0[:, None] * zt - s1[:, None] * zs) / safe
        return (np.where(good[:, None], p_new, pos), np.where(good[:, None], v_new, vel), w.sum(1).astype(int))

    def _fit(self, pos, vel, tau, Z, m):
        """x = (p, v) of one trajectory's least-squares fit and P = sigma_R^2 (A^T A)^-1 per axis."""
        z, w = self._inliers(pos[None], vel[None], tau, Z, m)
        A = np.column_stack([np.ones(int(w.sum())), tau[w[0]]])
        coef, *_ = np.linalg.lstsq(A, z[0][w[0]], rcond=None)  # rows p, v; columns x, y
        C = self.p.r_sd_m**2 * np.linalg.inv(A.T @ A)
        P = np.zeros((4, 4))
        for ax in (0, 1):
            P[np.ix_([ax, 2 + ax], [ax, 2 + ax])] = C
        return np.array([coef[0, 0], coef[0, 1], coef[1, 0], coef[1, 1]]), P
