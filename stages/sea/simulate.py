"""simulate (sea): closed loop of radar, PDAF, COLREGs, event trigger and NMPC.

Every control step (Ts): the own ship follows its reference - the global
waypoint, or the tangent waypoint while avoiding - with the NMPC
(models.nmpc) under moving-obstacle constraints on every tracked target;
target ships move at constant velocity.  The last-resort layer
(models.sea.emergency) checks the NMPC's plan over a longer horizon every
control step and replaces its input by an escape when the plan runs short of
the clearance.  Every radar period the detect stage
scans and tracks each target; a risk on a target starts avoidance (resolve:
COLREGs encounter, starboard tangent waypoint); recover decides the return
to the global path.  Everything is recorded for score and plot.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from formats import imazu
from models.sea import colregs, emergency, nmpc, radar, track_window, usv
from stages.sea import detect, recover, resolve


@dataclass
class Run:
    name: str
    t: np.ndarray
    own: np.ndarray  # (T, 6) x, y, psi, u, v, r
    tau: np.ndarray  # (T, 2)
    targets: np.ndarray  # (T, n, 4) true x, y, vx, vy
    tracks: np.ndarray  # (T, n, 4) PDAF estimates
    target_ids: tuple
    mode: np.ndarray  # (T,) 0 path, 1 avoid
    emergency: np.ndarray  # (T,) bool: the last-resort layer's escape was applied
    solve_ms: np.ndarray  # wall-clock ms of each control step's computation (NMPC + last-resort layer)
    solve_ok: np.ndarray
    start: np.ndarray
    waypoints: np.ndarray  # (W, 2) global path after the start
    events: list = field(default_factory=list)  # dicts: t, kind, target, encounter, waypoint
    arrived_t: float = float("nan")
    radar_scans: list = field(default_factory=list)  # (t, target index, (m, 2) points), first target only
    speed: float = 2.0
    clearance: float = 15.0


# encounters whose avoidance may not turn to port: head-on (Rule 14), crossing give-way (Rules 15, 16)
# and stand-on action (Rule 17(c)); an overtaking ship may pass on either side (Rule 13)
STARBOARD_ONLY = (colregs.HEAD_ON, colregs.GIVE_WAY, colregs.STAND_ON)


@dataclass(frozen=True)
class Encounter:
    """The ships of a sea scenario in SI: own ship (start, heading, speed, global path) and targets."""

    name: str
    duration_s: float
    seed: int
    own: dict  # x_m, y_m, heading_deg, speed_mps, waypoints [{x_m, y_m}]
    targets: tuple  # ({id, x_m, y_m, heading_deg, speed_mps}, ...)


def encounter_of(sc) -> Encounter:
    """The scenario's ships, from its own/targets, its Imazu file (read here, once) or drawn by the
    seeded generator (``scenario.random``)."""
    if sc.random is not None:
        from models.sea.encounters import GeneratorParams, random_encounter

        r = sc.random
        own, targets, _ = random_encounter(
            sc.seed,
            r.n_targets,
            GeneratorParams(
                own_speed=r.own_speed_mps,
                approach=r.approach_m,
                beyond=r.beyond_m,
                speed_ratio=(r.speed_ratio_min, r.speed_ratio_max),
                spread=r.spread_m,
                miss=r.miss_m,
                min_start_separation=r.min_start_separation_m,
            ),
        )
    elif sc.file is not None:
        own, targets = imazu.load_case(sc.file, int(sc.case), sc.scale_m_per_nm, sc.speed_mps_per_kn)
    else:
        own = {
            "x_m": sc.own.x_m,
            "y_m": sc.own.y_m,
            "heading_deg": sc.own.heading_deg,
            "speed_mps": sc.own.speed_mps,
            "waypoints": [{"x_m": w.x_m, "y_m": w.y_m} for w in sc.own.waypoints],
        }
        targets = [
            {"id": t.id, "x_m": t.x_m, "y_m": t.y_m, "heading_deg": t.heading_deg, "speed_mps": t.speed_mps}
            for t in sc.targets
        ]
    return Encounter(name=sc.name, duration_s=float(sc.duration_s), seed=int(sc.seed), own=own, targets=tuple(targets))


def reference(state, target_pt, speed, N, ts):
    """Line-of-sight reference: advance at ``speed`` toward ``target_pt``, stopping there."""
    d = target_pt - state[:2]
    dist = float(np.linalg.norm(d))
    e = d / dist if dist > 1e-9 else np.array([np.cos(state[2]), np.sin(state[2])])
    bearing = float(np.arctan2(e[1], e[0]))
    psi_ref = state[2] + (bearing - state[2] + np.pi) % (2 * np.pi) - np.pi
    s = np.minimum(speed * ts * np.arange(1, N + 1), dist)
    refs = np.zeros((6, N))
    refs[0] = state[0] + s * e[0]
    refs[1] = state[1] + s * e[1]
    refs[2] = psi_ref
    refs[3] = np.where(s < dist, speed, 0.0)
    return refs


def run(
    enc: Encounter,
    p: usv.USVParams,
    settings: nmpc.NMPCSettings,
    avoid: colregs.AvoidanceParams,
    det: radar.RadarParams,
    seed: int,
    emerg: emergency.EmergencyParams,
) -> Run:
    own, targets = enc.own, enc.targets
    n = len(targets)
    ts, N = settings.ts, settings.horizon
    clearance = avoid.clearance
    ctrl = nmpc.NMPC(p, settings)
    psi0 = np.radians(own["heading_deg"])
    speed = own["speed_mps"]
    s = np.array([own["x_m"], own["y_m"], psi0, speed, 0.0, 0.0])
    tgt = np.array(
        [
            [
                t["x_m"],
                t["y_m"],
                t["speed_mps"] * np.cos(np.radians(t["heading_deg"])),
                t["speed_mps"] * np.sin(np.radians(t["heading_deg"])),
            ]
            for t in targets
        ],
        float,
    ).reshape(n, 4)
    wps = np.array([[w["x_m"], w["y_m"]] for w in own["waypoints"]], float)
    rng = np.random.default_rng([seed, enc.seed])
    params = detect.filter_params(det, det.period_s)
    tracks = [(tgt[j].copy(), det.p0 * np.eye(4)) for j in range(n)]
    windows = [track_window.TrackWindow(det.track_window) for _ in range(n)] if det.track_window else None
    every = max(int(round(det.period_s / ts)), 1)
    u_ref = np.array([usv.steady_surge_force(speed, p), 0.0])

    steps = int(round(enc.duration_s / ts))
    rec = {"t": [], "own": [], "tau": [], "tg": [], "tr": [], "mode": [], "ms": [], "ok": [], "em": []}
    out = Run(
        name=enc.name,
        t=None,
        own=None,
        tau=None,
        targets=None,
        tracks=None,
        target_ids=tuple(t["id"] for t in targets),
        mode=None,
        emergency=None,
        solve_ms=None,
        solve_ok=None,
        start=s[:2].copy(),
        waypoints=wps,
        speed=speed,
        clearance=clearance,
    )
    mode, wp_idx, avoid_wp, avoid_target, avoid_kind = 0, 0, None, -1, None
    anchor = None  # the heading when the last-resort layer took over
    from tqdm import tqdm  # progress over simulated steps, on stderr, silent off a terminal

    def take_over(j, t, reason=None):
        """Avoid target j from now on: its encounter type and tangent waypoint, logged as an event."""
        kind, wp = resolve.avoidance_waypoint(s[:2], s[2], s[3], tracks[j][0], avoid)
        out.events.append(
            {
                "t": t,
                "kind": "avoid",
                "target": out.target_ids[j],
                "encounter": kind,
                "waypoint": wp.tolist(),
                "psi": float(s[2]),
                **({"reason": reason} if reason else {}),
            }
        )
        return j, kind, wp

    for k in tqdm(range(steps + 1), desc=f"sea {enc.name}", unit="step", disable=None, mininterval=1.0, leave=False):
        t = k * ts
        if k % every == 0 and k > 0:
            tracks, scans = detect.scan_and_track(rng, tracks, tgt, det, params, windows, t)
            for j, w in enumerate(windows or ()):
                if w.restarts and w.restarts[-1] == t:
                    out.events.append(
                        {
                            "t": t,
                            "kind": "track restart",
                            "target": out.target_ids[j],
                            "error_m": float(np.hypot(*(tracks[j][0][:2] - tgt[j, :2]))),
                        }
                    )
            if n:
                out.radar_scans.append((t, scans[0]))
        vel = np.array([s[3] * np.cos(s[2]) - s[4] * np.sin(s[2]), s[3] * np.sin(s[2]) + s[4] * np.cos(s[2])])
        rk = detect.risks(s[:2], vel, tracks, avoid, own_psi=s[2])
        if mode == 0:
            at = [j for j in range(n) if rk[j][0]]
            if at:
                mode = 1
                avoid_target, avoid_kind, avoid_wp = take_over(min(at, key=lambda q: rk[q][3]), t)
        else:
            # a closer target coming into risk takes over the avoidance
            others = [j for j in range(n) if j != avoid_target and rk[j][0] and rk[j][3] < rk[avoid_target][3]]
            if others:
                avoid_target, avoid_kind, avoid_wp = take_over(min(others, key=lambda q: rk[q][3]), t)
            why = recover.should_return(
                s[:2], avoid_wp, rk[avoid_target][0], rk[avoid_target][1], rk[avoid_target][3], avoid
            )
            j = recover.course_blocker(s[:2], speed, wps[wp_idx], tracks, avoid_target, avoid) if why else None
            if j is not None:
                avoid_target, avoid_kind, avoid_wp = take_over(j, t, "return course")
            elif why:
                out.events.append(
                    {
                        "t": t,
                        "kind": "return",
                        "target": out.target_ids[avoid_target],
                        "reason": why,
                        "waypoint": wps[wp_idx].tolist(),
                        "psi": float(s[2]),
                    }
                )
                mode, avoid_wp, avoid_target = 0, None, -1
        goal = avoid_wp if mode == 1 else wps[wp_idx]
        if mode == 0 and np.linalg.norm(s[:2] - wps[wp_idx]) <= avoid.goal_reached_m:
            if wp_idx == len(wps) - 1:
                out.arrived_t = t
                break
            wp_idx += 1
            goal = wps[wp_idx]
        refs = reference(s, goal, speed, N, ts)
        obstacles = np.array([tr[0] for tr in tracks]).reshape(n, 4)
        t0 = time.perf_counter()
        starboard = mode == 1 and avoid.starboard_only_avoidance and avoid_kind in STARBOARD_ONLY
        res = ctrl.solve(s, refs, u_ref, obstacles, starboard_only=starboard)
        dec = emergency.decide(
            s, anchor, res.plan, ts, res.tau, obstacles, p, emerg, np.array([tr[1] for tr in tracks]).reshape(n, 4, 4)
        )
        rec["ms"].append((time.perf_counter() - t0) * 1e3)  # the control step: NMPC solve + last-resort check
        if dec.active and anchor is None:
            anchor = float(s[2])
            out.events.append(
                {"t": t, "kind": "emergency", "predicted_m": dec.d_planned, "escape_m": dec.d_chosen, "psi": anchor}
            )
            if (
                mode == 0
                and avoid.layer_starts_avoidance
                and resolve.encounter_of(s[:2], s[2], s[3], tracks[dec.nearest][0]) != colregs.OVERTAKING
            ):
                # the layer acting on the path is a risk event: the NMPC gets that target's tangent waypoint
                # (else a plan passing between D_cpa and the layer's trigger hands control back and forth);
                # not for a target the own ship overtakes (Rule 13: either side; the layer's hold is enough)
                mode = 1
                avoid_target, avoid_kind, avoid_wp = take_over(dec.nearest, t, "last-resort layer")
        elif not dec.active:
            anchor = None
        rec["em"].append(dec.active)
        rec["ok"].append(res.ok)
        rec["t"].append(t)
        rec["own"].append(s.copy())
        rec["tau"].append(dec.tau)
        rec["tg"].append(tgt.copy())
        rec["tr"].append(np.array([tr[0] for tr in tracks]).reshape(n, 4))
        rec["mode"].append(mode)
        s = usv.rk4(s, dec.tau, p, ts)
        tgt[:, :2] += tgt[:, 2:] * ts
    out.t = np.array(rec["t"])
    out.own = np.array(rec["own"])
    out.tau = np.array(rec["tau"])
    out.targets = np.array(rec["tg"])
    out.tracks = np.array(rec["tr"])
    out.mode = np.array(rec["mode"])
    out.emergency = np.array(rec["em"], dtype=bool)
    out.solve_ms = np.array(rec["ms"])
    out.solve_ok = np.array(rec["ok"])
    return out
