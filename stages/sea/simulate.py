"""simulate (sea): closed loop of radar, PDAF, COLREGs, event trigger and NMPC.

Every control step (Ts): the own ship follows its reference - the global
waypoint, or the tangent waypoint while avoiding - with the NMPC
(models.sea.nmpc) under moving-obstacle constraints on every tracked target;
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

from config.errors import DeferredInterrupts, InputError, plugin_call
from formats import imazu
from models.sea import colregs, emergency, nmpc, radar, track_window, usv
from models.sea import planner as sea_planner
from models.sea.encounters import GeneratorParams, random_encounter
from stages.sea import components, detect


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

    @classmethod
    def begun(cls, name, ids, start, waypoints, speed, clearance) -> Run:
        """A run before its first step: what the loop records is filled in by ``Recorder.into``."""
        none = dict.fromkeys(("t", "own", "tau", "targets", "tracks", "mode", "emergency", "solve_ms", "solve_ok"))
        return cls(
            name=name, target_ids=ids, start=start, waypoints=waypoints, speed=speed, clearance=clearance, **none
        )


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


GOAL_RANGE_M = 200_000.0  # a goal this far from the own ship is not a waypoint of a harbour encounter


def checked_goal(plan, goal, own) -> np.ndarray:
    """The planner's goal as a finite 2-vector within ``GOAL_RANGE_M`` of the own ship, or one line
    naming the planner and the value."""

    who = f"solver.planner ({type(plan).__name__})"
    try:
        g = np.asarray(goal, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise InputError(f"{who}: step() returned {goal!r}; expected an (x, y) goal in m or None") from None
    if g.shape != (2,) or not np.isfinite(g).all() or np.hypot(*(g - own[:2])) > GOAL_RANGE_M:
        raise InputError(
            f"{who}: step() returned {goal!r}; expected a finite (x, y) goal within {GOAL_RANGE_M:g} m of the own ship"
        )
    return g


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
    planner,
) -> Run:
    """The closed loop of ``stages.sea.components`` on one clock: every radar period the tracker,
    every control step the planner's goal, the NMPC's solve towards it and the last-resort check.
    ``planner``: the planner class (or ``functools.partial`` of it) that ``config.sea.checks.planner_of`` builds."""
    n = len(enc.targets)
    ts, N = settings.ts, settings.horizon
    ctrl = nmpc.NMPC(p, settings)
    s, tgt, wps, ids = initial_states(enc)
    speed = enc.own["speed_mps"]
    tracker, sensed = _tracker(det, np.random.default_rng([seed, enc.seed]), ids, tgt)
    plan, planned = (
        plugin_call("solver.planner", planner, "__call__", avoid, wps, ids, speed),
        sea_planner.PlannerState(),
    )
    layer, held = components.LastResort(p, emerg, ts), components.LayerState()
    every = max(int(round(det.period_s / ts)), 1)
    u_ref = np.array([usv.steady_surge_force(speed, p), 0.0])
    out = Run.begun(enc.name, ids, s[:2].copy(), wps, speed, avoid.clearance)
    rec = Recorder()
    from tqdm import tqdm  # progress over simulated steps, on stderr, silent off a terminal

    steps = int(round(enc.duration_s / ts))
    with DeferredInterrupts() as stop:  # CasADi's solver would swallow Ctrl-C: raised between steps
        for k in tqdm(
            range(steps + 1), desc=f"sea {enc.name}", unit="step", disable=None, mininterval=1.0, leave=False
        ):
            stop.check()
            t = k * ts
            if k % every == 0 and k > 0:
                scans = tracker.scan(t, tgt, sensed, out.events)
                if n:
                    out.radar_scans.append((t, scans[0]))
            tracks = sensed.tracks
            vel = np.array([s[3] * np.cos(s[2]) - s[4] * np.sin(s[2]), s[3] * np.sin(s[2]) + s[4] * np.cos(s[2])])
            risks = detect.risks(s[:2], vel, tracks, avoid, own_psi=s[2])
            goal = plugin_call("solver.planner", plan, "step", t, s, tracks, risks, planned, out.events)
            if goal is None:
                out.arrived_t = t
                break
            goal = checked_goal(plan, goal, s)
            obstacles = np.array([tr[0] for tr in tracks]).reshape(n, 4)
            t0 = time.perf_counter()
            res = ctrl.solve(
                s,
                reference(s, goal, speed, N, ts),
                u_ref,
                obstacles,
                starboard_only=plugin_call("solver.planner", plan, "starboard_only", planned),
            )
            covariances = np.array([tr[1] for tr in tracks]).reshape(n, 4, 4)
            dec, started = layer.check(s, res, obstacles, covariances, held, t, out.events)
            ms = (time.perf_counter() - t0) * 1e3  # the control step: NMPC solve + last-resort check
            if started:
                plugin_call("solver.planner", plan, "layer_acted", t, s, tracks, dec.nearest, planned, out.events)
            rec.add(t, s, dec, res.ok, ms, tgt, obstacles, planned.mode)
            s = usv.rk4(s, dec.tau, p, ts)
            tgt[:, :2] += tgt[:, 2:] * ts
    return rec.into(out)


def _tracker(det: radar.RadarParams, rng, ids, tgt):
    """The radar tracker of the loop and its state: one track per target, started at the true state
    with covariance ``p0``, each with its track window when the radar has one."""
    n = len(ids)
    tracker = components.RadarTracker(det, detect.filter_params(det, det.period_s), rng, ids)
    sensed = components.TrackerState(
        tracks=[(tgt[j].copy(), det.p0 * np.eye(4)) for j in range(n)],
        windows=[track_window.TrackWindow(det.track_window) for _ in range(n)] if det.track_window else None,
    )
    return tracker, sensed


def initial_states(enc: Encounter):
    """The encounter's start: the ownship state (x, y, psi, u, v, r; m, rad, m/s, rad/s), the targets'
    (x, y, vx, vy) (n, 4) in m and m/s from their speed and heading, the ownship's waypoints (m) and
    the target ids."""
    own, targets = enc.own, enc.targets
    s = np.array([own["x_m"], own["y_m"], np.radians(own["heading_deg"]), own["speed_mps"], 0.0, 0.0])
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
    ).reshape(len(targets), 4)
    wps = np.array([[w["x_m"], w["y_m"]] for w in own["waypoints"]], float)
    return s, tgt, wps, tuple(t["id"] for t in targets)


@dataclass
class Recorder:
    """What every control step did, turned into the arrays of :class:`Run` at the end."""

    t: list = field(default_factory=list)
    own: list = field(default_factory=list)
    tau: list = field(default_factory=list)
    targets: list = field(default_factory=list)
    tracks: list = field(default_factory=list)
    mode: list = field(default_factory=list)
    solve_ms: list = field(default_factory=list)
    solve_ok: list = field(default_factory=list)
    emergency: list = field(default_factory=list)

    def add(self, t, own, dec, ok, ms, truths, estimates, mode):
        self.t.append(t)
        self.own.append(own.copy())
        self.tau.append(dec.tau)
        self.targets.append(truths.copy())
        self.tracks.append(estimates)
        self.mode.append(mode)
        self.solve_ms.append(ms)
        self.solve_ok.append(ok)
        self.emergency.append(dec.active)

    def into(self, out: Run) -> Run:
        for name in ("t", "own", "tau", "targets", "tracks", "mode", "solve_ms", "solve_ok"):
            setattr(out, name, np.array(getattr(self, name)))
        out.emergency = np.array(self.emergency, dtype=bool)
        return out
