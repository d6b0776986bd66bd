"""score (sea): encounter metrics per own-ship/target pair, and the PDAF validation RMSE (Table 4).

Metrics: minimum distance, collision (distance below the safety radius
r_own + r_target + S_b), COLREGs compliance (for a give-way encounter the
avoidance manoeuvre is a starboard turn: from the trigger to the return, the
heading swings further clockwise than counter-clockwise), path deviation (largest cross-track distance from the global
path), time lost (arrival time minus path length / cruise speed), and the
tracking error at the closest approach (distance of the PDAF track from the
true target at that instant: a loss with a large one is the tracker's, not
the avoidance's - the avoidance only sees tracks).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from config.errors import require_finite
from models.sea import colregs, pdaf, radar
from stages.sea import detect


def _cross_track(points, start, waypoints):
    path = np.vstack([start, waypoints])
    best = np.full(len(points), np.inf)
    for a, b in zip(path[:-1], path[1:]):
        ab = b - a
        t = np.clip(((points - a) @ ab) / max(ab @ ab, 1e-12), 0, 1)
        best = np.minimum(best, np.linalg.norm(points - (a + t[:, None] * ab), axis=1))
    return best


def _phase_turn(run, ev, horizon=30.0):
    """(clockwise, counter-clockwise) heading excursion of one avoidance phase: from the
    trigger to the next return (at most ``horizon`` s), relative to the heading at the trigger."""
    t_end = next((e["t"] for e in run.events if e["kind"] == "return" and e["t"] > ev["t"]), ev["t"] + horizon)
    k0 = int(np.searchsorted(run.t, ev["t"]))
    k1 = max(int(np.searchsorted(run.t, min(t_end, ev["t"] + horizon))), k0 + 2)
    dpsi = np.unwrap(run.own[k0:k1, 2]) - run.own[k0, 2]
    return float(max(dpsi.max(), 0.0)), float(max(-dpsi.min(), 0.0))


def _starboard_turns(run, evs, tol=1e-3):
    """Give-way compliance over every avoidance phase against one target: no phase turns
    more to port than to starboard, and at least one turns to starboard."""
    turns = [_phase_turn(run, ev) for ev in evs]
    return bool(all(cw >= ccw or ccw <= tol for cw, ccw in turns) and any(cw > tol for cw, _ in turns))


METRICS_COLUMNS = [
    "scenario",
    "encounter",
    "min_distance_m",
    "safety_radius_m",
    "collision",
    "colregs_compliant",
    "path_deviation_m",
    "time_lost_s",
    "track_error_at_cpa_m",
]


def metrics(run, scenario_name: str) -> pd.DataFrame:
    rows = []
    path_len = float(np.sum(np.linalg.norm(np.diff(np.vstack([run.start, run.waypoints]), axis=0), axis=1)))
    dev = float(_cross_track(run.own[:, :2], run.start, run.waypoints).max())
    lost = run.arrived_t - path_len / run.speed if np.isfinite(run.arrived_t) else float("nan")
    for j, tid in enumerate(run.target_ids):
        d = np.hypot(run.own[:, 0] - run.targets[:, j, 0], run.own[:, 1] - run.targets[:, j, 1])
        require_finite(f"results.ship_encounter_metrics OS-{tid} separation", d)
        evs = [e for e in run.events if e["kind"] == "avoid" and e["target"] == tid]
        enc = evs[0]["encounter"] if evs else "none (no risk)"
        if evs and enc in colregs.GIVE_WAY_TYPES:
            compliant = _starboard_turns(run, evs)
        else:
            compliant = True  # stand-on, or never at risk: keeping course is compliant
        k = int(np.argmin(d))
        track_err = float(np.hypot(*(run.tracks[k, j, :2] - run.targets[k, j, :2])))
        rows.append(
            {
                "scenario": scenario_name,
                "encounter": f"OS-{tid}: {enc}",
                "min_distance_m": float(d.min()),
                "safety_radius_m": run.clearance,
                "collision": bool(d.min() < run.clearance),
                "colregs_compliant": compliant,
                "path_deviation_m": dev,
                "time_lost_s": float(lost),
                "track_error_at_cpa_m": track_err,
            }
        )
    return pd.DataFrame(rows, columns=METRICS_COLUMNS)


def pdaf_validation_run(det, r: int):
    """One seeded run of the paper's Table 3 validation: (truth (T, 4), estimates (T, 4), scans)."""
    v = det.validation
    params = detect.filter_params(
        det,
        v.ts_s,
        q_factor=v.q_factor,
        r_sd=v.r_sd_m,
        clutter=v.clutter_density,
        p_detect=v.p_detect,
        p_gate=v.p_gate,
        gamma=v.gate_gamma,
    )
    chol_q = np.linalg.cholesky(params.Q + 1e-15 * np.eye(4))
    chol_r = np.linalg.cholesky(params.R)
    rng = np.random.default_rng(v.base_seed + r)
    x = np.array(v.x0, float)
    est, P = x.copy(), v.p0 * np.eye(4)
    truth, ests, scans = [], [], []
    for _ in range(v.steps):
        w = chol_q @ rng.standard_normal(4)
        x = params.F @ x + (w if v.truth_process_noise else 0.0)
        pts, _ = radar.scan(rng, x[:2], chol_r, v.p_detect, v.clutter_density, v.clutter_half_width_m, v.clutter_center)
        st = pdaf.step(est, P, pts, params)
        est, P = st.x, st.P
        truth.append(x.copy())
        ests.append(est.copy())
        scans.append(pts)
    return np.array(truth), np.array(ests), scans


def pdaf_validation_rmse(det) -> pd.DataFrame:
    """RMSE (x, y) of the paper's Table 3 validation run over many seeds."""
    rows = []
    for r in range(det.validation.runs):
        truth, est, _ = pdaf_validation_run(det, r)
        e = est[:, :2] - truth[:, :2]
        rows.append(
            {
                "run": r,
                "seed": det.validation.base_seed + r,
                "rmse_x": float(np.sqrt(np.mean(e[:, 0] ** 2))),
                "rmse_y": float(np.sqrt(np.mean(e[:, 1] ** 2))),
            }
        )
    return pd.DataFrame(rows)
