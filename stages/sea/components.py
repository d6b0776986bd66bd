"""The components of the sea closed loop, each with its state in a dataclass of its own.

sensor + tracker (``RadarTracker``: a radar scan of every target, its PDAF track, the track window)
-> planner (``ColregsPlanner``: path following, COLREGs avoidance with the starboard tangent
waypoint, the return to the path; any class with the :class:`models.sea.planner.Planner` methods, chosen by
``solver.planner._target_``) -> controller (the NMPC, ``models.sea.nmpc``) -> last-resort layer
(``LastResort``: ``models.sea.emergency`` over the NMPC's plan).  ``stages.sea.simulate`` runs them
on one clock and records what they did.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.sea import colregs, emergency
from models.sea.planner import AVOID, PATH, PlannerState
from stages.sea import detect, recover, resolve

# encounters whose avoidance may not turn to port: head-on (Rule 14), crossing give-way (Rules 15, 16)
# and stand-on action (Rule 17(c)); an overtaking ship may pass on either side (Rule 13)
STARBOARD_ONLY = (colregs.HEAD_ON, colregs.GIVE_WAY, colregs.STAND_ON)


class ColregsPlanner:
    """COLREGs planning: a risk on a target (``detect.risks``) starts its avoidance towards the
    starboard tangent waypoint (``resolve``), a closer target at risk takes it over, ``recover``
    decides the return to the global path (handing over to a target that blocks the return course)."""

    def __init__(self, avoid, waypoints: np.ndarray, target_ids: tuple, speed: float):
        self.avoid, self.wps, self.ids, self.speed = avoid, waypoints, target_ids, speed

    def _take_over(self, j, t, own, tracks, st: PlannerState, events, reason=None):
        kind, wp = resolve.avoidance_waypoint(own[:2], own[2], own[3], tracks[j][0], self.avoid)
        events.append(
            {
                "t": t,
                "kind": "avoid",
                "target": self.ids[j],
                "encounter": kind,
                "waypoint": wp.tolist(),
                "psi": float(own[2]),
                **({"reason": reason} if reason else {}),
            }
        )
        st.mode, st.avoid_target, st.avoid_kind, st.avoid_wp = AVOID, j, kind, wp

    def _avoiding(self, t, own, tracks, rk, st: PlannerState, events):
        n = len(tracks)
        # a closer target coming into risk takes over the avoidance
        others = [j for j in range(n) if j != st.avoid_target and rk[j][0] and rk[j][3] < rk[st.avoid_target][3]]
        if others:
            self._take_over(min(others, key=lambda q: rk[q][3]), t, own, tracks, st, events)
        a = st.avoid_target
        why = recover.should_return(own[:2], st.avoid_wp, rk[a][0], rk[a][1], rk[a][3], self.avoid)
        j = recover.course_blocker(own[:2], self.speed, self.wps[st.wp_idx], tracks, a, self.avoid) if why else None
        if j is not None:
            self._take_over(j, t, own, tracks, st, events, "return course")
        elif why:
            events.append(
                {
                    "t": t,
                    "kind": "return",
                    "target": self.ids[a],
                    "reason": why,
                    "waypoint": self.wps[st.wp_idx].tolist(),
                    "psi": float(own[2]),
                }
            )
            st.mode, st.avoid_wp, st.avoid_target = PATH, None, -1

    def step(self, t, own, tracks, risks, st: PlannerState, events):
        if st.mode == PATH:
            at = [j for j in range(len(tracks)) if risks[j][0]]
            if at:
                self._take_over(min(at, key=lambda q: risks[q][3]), t, own, tracks, st, events)
        else:
            self._avoiding(t, own, tracks, risks, st, events)
        if st.mode == AVOID:
            return st.avoid_wp
        if np.linalg.norm(own[:2] - self.wps[st.wp_idx]) <= self.avoid.goal_reached_m:
            if st.wp_idx == len(self.wps) - 1:
                return None
            st.wp_idx += 1
        return self.wps[st.wp_idx]

    def layer_acted(self, t, own, tracks, nearest, st: PlannerState, events):
        # the layer acting on the path is a risk event: the NMPC gets that target's tangent waypoint
        # (else a plan passing between D_cpa and the layer's trigger hands control back and forth);
        # not for a target the own ship overtakes (Rule 13: either side; the layer's hold is enough)
        if (
            st.mode == PATH
            and self.avoid.layer_starts_avoidance
            and resolve.encounter_of(own[:2], own[2], own[3], tracks[nearest][0]) != colregs.OVERTAKING
        ):
            self._take_over(nearest, t, own, tracks, st, events, "last-resort layer")

    def starboard_only(self, st: PlannerState) -> bool:
        return st.mode == AVOID and self.avoid.starboard_only_avoidance and st.avoid_kind in STARBOARD_ONLY


@dataclass
class TrackerState:
    tracks: list  # per target (x (4,), P (4, 4)): the PDAF estimate
    windows: list | None  # per target models.sea.track_window.TrackWindow, or None


class RadarTracker:
    """Every radar period: a scan of every target (``models.sea.radar``) and its PDAF update, with the
    track window restarting a lost track (``stages.sea.detect``)."""

    def __init__(self, det, params, rng: np.random.Generator, target_ids: tuple):
        self.det, self.params, self.rng, self.ids = det, params, rng, target_ids

    def scan(self, t: float, truths: np.ndarray, st: TrackerState, events: list) -> list:
        st.tracks, scans = detect.scan_and_track(self.rng, st.tracks, truths, self.det, self.params, st.windows, t)
        for j, w in enumerate(st.windows or ()):
            if w.restarts and w.restarts[-1] == t:
                events.append(
                    {
                        "t": t,
                        "kind": "track restart",
                        "target": self.ids[j],
                        "error_m": float(np.hypot(*(st.tracks[j][0][:2] - truths[j, :2]))),
                    }
                )
        return scans


@dataclass
class LayerState:
    anchor: float | None = None  # the heading when the last-resort layer took over


class LastResort:
    """``models.sea.emergency`` over the NMPC's plan each control step; returns its decision and
    whether it has just taken over."""

    def __init__(self, p, emerg, ts: float):
        self.p, self.emerg, self.ts = p, emerg, ts

    def check(self, own, res, obstacles, covariances, st: LayerState, t: float, events: list):
        dec = emergency.decide(own, st.anchor, res.plan, self.ts, res.tau, obstacles, self.p, self.emerg, covariances)
        started = dec.active and st.anchor is None
        if started:
            st.anchor = float(own[2])
            events.append(
                {"t": t, "kind": "emergency", "predicted_m": dec.d_planned, "escape_m": dec.d_chosen, "psi": st.anchor}
            )
        elif not dec.active:
            st.anchor = None
        return dec, started
