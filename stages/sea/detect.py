"""detect (sea, per radar scan): radar detections -> PDAF track of each target -> CPA risk."""

from __future__ import annotations

import numpy as np

from models.sea import colregs, pdaf, radar


def filter_params(det, ts: float, q_factor=None, r_sd=None, clutter=None, p_detect=None, p_gate=None, gamma=None):
    F, Q = pdaf.cv_model(ts, [det.accel_sd_mps2] * 2, det.q_factor if q_factor is None else q_factor)
    r = det.r_sd_m if r_sd is None else r_sd
    return pdaf.PDAFParams(
        F=F,
        Q=Q,
        H=np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0]]),
        R=np.diag([r * r, r * r]),
        p_detect=det.p_detect if p_detect is None else p_detect,
        p_gate=det.p_gate if p_gate is None else p_gate,
        gate=det.gate_gamma if gamma is None else gamma,
        clutter_density=det.clutter_density if clutter is None else clutter,
    )


def scan_and_track(rng, tracks, truths, det, params, windows=None, t=None):
    """One radar scan of every target and the PDAF update of its track; returns new tracks and scans.
    With ``windows`` (one models.sea.track_window.TrackWindow per target) and the scan time ``t``, each
    scan joins its target's window and a track the window finds lost restarts from it."""
    chol = np.linalg.cholesky(params.R)
    out, scans = [], []
    for j, ((x, P), truth) in enumerate(zip(tracks, truths)):
        pts, _ = radar.scan(
            rng, truth[:2], chol, det.p_detect, det.clutter_density, det.clutter_half_width_m, det.clutter_center
        )
        st = pdaf.step(x, P, pts, params)
        x, P = st.x, st.P
        if windows is not None:
            windows[j].add(t, pts)
            x, P = windows[j].check(x, P, t)
        out.append((x, P))
        scans.append(pts)
    return out, scans


def risks(own_pos, own_vel, tracks, avoid, own_psi=None):
    """Per target: (at_risk, t_cpa, d_cpa, range) from the track estimates.  With the own heading, a
    target the own ship stands on for (crossing stand-on, being overtaken) is also a risk once the
    clearance circle is ``stand_on_act_s`` away in time (Rule 17(a)(ii), models.sea.colregs)."""
    res = []
    speed = float(np.hypot(own_vel[0], own_vel[1]))
    for x, _ in tracks:
        t, d, r = colregs.cpa(own_pos, own_vel, x[:2], x[2:])
        risk = r <= avoid.d_th_m or (d <= avoid.d_cpa_m and 0.0 <= t <= avoid.t_cpa_s)
        if not risk and own_psi is not None and d <= avoid.d_cpa_m and t >= 0.0:
            kind = colregs.classify(
                own_pos, own_psi, speed, x[:2], float(np.arctan2(x[3], x[2])), float(np.hypot(x[2], x[3]))
            )
            if kind in (colregs.STAND_ON, colregs.OVERTAKEN):
                risk = colregs.time_to_range(own_pos, own_vel, x[:2], x[2:], avoid.clearance) <= avoid.stand_on_act_s
        res.append((risk, t, d, r))
    return res
