"""detect: pairwise detection on the joint state at every step.

For each step the neighbour search (models.air.wellclear.neighbours) proposes the pairs
that can meet the detector's criterion within its horizon; the detector then
evaluates them, vectorised over all (step, pair) rows at once:

* ``dwc``: DO-365 DAA Well Clear with DAIDALUS semantics (models.air.wellclear.dwc):
  levels 1-3, times in/out, LoWC, tau_mod, t_CPA, HMD; WCS 0-4.
* ``ca``: the thesis' conflict alert, continuous or sampled; WCS 0/1.

With a surveillance sensor (``surveillance``: ``models.air.surveillance.sensors.Sensor`` and
``models.air.surveillance.tracking.Tracker``) each pair row's ownship sees its traffic through the sensor: the
pair's whole flight is measured and tracked, and the row's alert level is the DAA's on that track
(SUM with the track's covariance when the alerter has it; none while no track is declared); the loss
of well clear, the geometry columns and every later stage keep the true states.

WCS(t) of an aircraft is the highest score over its pairs at t.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import pandas as pd

from models import units as u
from models.air.flight import fts
from models.air.surveillance import tracking
from models.air.wellclear import alerting, conflict_alert, neighbours
from models.air.wellclear import dwc as wellclear
from models.air.wellclear.detector import DetectorParams
from reports import alerts_table


@dataclass(frozen=True)
class Detection:
    pairs: pd.DataFrame  # one row per evaluated (step, pair), documents' units
    wcs: np.ndarray  # (T, n) int8, highest score per aircraft and step
    n_candidates: int


def _search(states, det: DetectorParams, R, H, T, kh, kv):
    if det.neighbours == "brute":
        return neighbours.brute_force_pairs(states, R, H, T, kh, kv)
    if det.neighbours == "thesis":
        return neighbours.grid_pairs(states, R, H, T, kh, kv, cell=det.thesis_cell, sub=1)
    return neighbours.grid_pairs(states, R, H, T, kh, kv)


def _criterion(det: DetectorParams):
    """(R, H, T, k_h, k_v) of the neighbour prefilter for this detector."""
    if det.kind == "ca":
        c = det.ca
        return c.distance, c.height, c.horizon, 0.0, 0.0
    al = det.alerter
    return (
        max(t.dthr for t in al.levels),
        max(t.zthr for t in al.levels),
        al.lookahead,
        max(t.tthr for t in al.levels),
        max(t.tcoa for t in al.levels),
    )


SMALL_TRAFFIC = 64  # up to this many aircraft, all pairs of all steps are tested in one numpy pass


def _all_steps_brute(full, R, H, T, kh, kv):
    """Every pair at every step in one vectorised pass (small traffic)."""
    i, j = np.triu_indices(full.shape[1], 1)
    d = full[:, i] - full[:, j]  # (T, P, 6)
    alive = np.isfinite(d[..., 0])
    ok = np.zeros(alive.shape, bool)
    dd = d[alive]
    ok[alive] = neighbours.pair_test_numpy(dd[:, :3].T, dd[:, 3:].T, R, H, T, kh, kv)
    step, p = np.nonzero(ok)
    return step, i[p], j[p]


def candidate_rows(traj: fts.Trajectories, det: DetectorParams):
    """(step, i, j) of every pair the neighbour search proposes."""
    R, H, T, kh, kv = _criterion(det)
    full = traj.stacked()
    if len(traj.ids) <= SMALL_TRAFFIC and det.neighbours != "thesis":
        return _all_steps_brute(full, R, H, T, kh, kv)  # the same pairs as the grid, without per-step calls
    steps, ii, jj = [], [], []
    for k in range(len(traj.t)):
        st = full[k]
        alive = np.flatnonzero(np.isfinite(st[:, 0]))
        if len(alive) < 2:
            continue
        i, j = _search(st[alive], det, R, H, T, kh, kv)
        steps.append(np.full(len(i), k))
        ii.append(alive[i])
        jj.append(alive[j])
    if not steps:
        z = np.empty(0, np.int64)
        return z, z, z
    return np.concatenate(steps), np.concatenate(ii), np.concatenate(jj)


def tracked(traj: fts.Trajectories, step, i, j, alerter, surveillance, seed: int):
    """The DWC result of rows (step, i, j) as each row's ownship i sees its traffic j through the sensor,
    and per row the horizontal track error (m; NaN while no track is declared)."""

    full = traj.stacked()
    pairs, p = np.unique(np.column_stack([i, j]), axis=0, return_inverse=True)
    p = p.ravel()
    dt = float(traj.t[1] - traj.t[0]) if len(traj.t) > 1 else 1.0
    rng = np.random.default_rng(np.random.SeedSequence([seed, 2]))
    view = tracking.view(*surveillance, full[:, pairs[:, 0]], full[:, pairs[:, 1]], dt, rng)
    own, intr = full[step, i], full[step, j]
    res = view.evaluate(own, intr, alerter, step, p)
    lowc = wellclear.evaluate_states(own, intr, alerter).wcv_violation  # the true loss of well clear
    err = view.err[step, p]
    declared = view.declared[step, p]
    return res, lowc, np.where(declared, np.hypot(err[:, 0], err[:, 1]), np.nan)


def run(sim, det: DetectorParams, surveillance=None, seed: int = 0) -> Detection:
    traj = sim.traj
    step, i, j = candidate_rows(traj, det)
    full = traj.stacked()
    own, intr = full[step, i], full[step, j]
    ids = np.array(traj.ids)
    base = {"step": step, "time_s": traj.t[step], "ownship": ids[i], "traffic": ids[j]}
    if det.kind == "dwc":
        alerter = det.alerter
        if surveillance is None:
            res = wellclear.evaluate_states(own, intr, alerter)
        else:
            res, lowc, err_h = tracked(traj, step, i, j, alerter, surveillance, seed)
            res = dataclasses.replace(res, wcv_violation=lowc)
        cols = {**base, **alerts_table.dwc_columns(res, own, intr, alerts_table.regions_of(alerter))}
        if surveillance is not None:
            cols["track_err_h_nmi"] = err_h / u.NMI
        level = res.alert_level
        f = det.alert_filter
        if f is not None:
            order = np.lexsort((step, j, i))  # each pair's rows in time order
            filtered = np.empty(len(level), int)
            filtered[order] = alerting.filter_series(
                level[order], traj.t[step][order], list(zip(i[order], j[order])), f.hysteresis, f.persistence, f.m, f.n
            )
            level = filtered
            cols["alert_level"] = level
        wcs = np.where(res.wcv_violation, det.lowc_score, level).astype(np.int8)
        cols = {**base, "wcs": wcs, **{k: v for k, v in cols.items() if k not in base}}
    else:
        c = det.ca
        s = tuple(own[:, k] - intr[:, k] for k in range(3))
        v = tuple(own[:, k] - intr[:, k] for k in range(3, 6))
        R, H = c.distance, c.height
        t_in, t_out, hit = conflict_alert.cylinder_interval(s, v, R, H, c.horizon)
        if c.sampled:
            hit = conflict_alert.sampled_alert(s, v, R, H, c.horizon, c.sample)
        wcs = hit.astype(np.int8)
        cols = {
            **base,
            "wcs": wcs,
            "ca_alert": hit.astype(int),
            "time_in_s": t_in,
            "time_out_s": t_out,
            "hsep_nmi": np.hypot(s[0], s[1]) / u.NMI,
            "vsep_ft": np.abs(s[2]) / u.FT,
        }
    per_ac = np.zeros(traj.x.shape, np.int8)
    np.maximum.at(per_ac, (step, i), wcs)
    np.maximum.at(per_ac, (step, j), wcs)
    return Detection(pairs=pd.DataFrame(cols), wcs=per_ac, n_candidates=len(step))
