"""recover: the return-time search of each resolution (docs/models.md A6).

The return first starts at the nominal CPA.  If that flight is conflict-free
the start moves earlier in ``recover.step_s`` steps while it stays
conflict-free; if it conflicts it moves later until it is conflict-free (each
up to ``recovery.max_steps`` steps; never before the manoeuvre starts).  With
``recover.hold: until_clear`` (``RecoveryParams.early`` False) the start never moves
before the CPA: the resolution is held until the first conflict-free return at
or after it.  Every
offset the search visits is kept with its conflict flag and highest WCS.
All offsets a search may visit are flown in one vectorised batch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from stages.air import resolve as res


@dataclass(frozen=True)
class Recovered:
    name: str
    kind: str
    value: float  # documents' units
    value_si: float
    return_offset_s: float  # chosen return start relative to the CPA
    t_return: float
    conflict: bool
    tried: tuple  # (offset s, conflict, max WCS after the alert)
    t: np.ndarray  # flight times
    states: np.ndarray  # (T', 6) the chosen flight
    wcs: np.ndarray  # (T',) its WCS
    attempts: tuple  # the resolve stage's value steps


def search(conflict_of, offsets_early, offsets_late):
    """Visited (index list) and chosen index of the return-time search.

    ``conflict_of[i]`` for the offsets 0, -1, -2, ... (early) and +1, +2, ... (late) steps.
    """
    visited = [0]
    if not conflict_of[0]:
        chosen = 0
        for i in offsets_early:
            visited.append(i)
            if conflict_of[i]:
                break
            chosen = i
        return visited, chosen
    for i in offsets_late:
        visited.append(i)
        if not conflict_of[i]:
            return visited, i
    return visited, 0


def run(sim, resolved: res.Resolve, plan, perf, det, conflict_wcs: int, recovery, solver) -> tuple:
    if not resolved.candidates:
        return ()
    ctx = resolved.ctx
    al = det.alerter
    dt = float(sim.traj.t[1] - sim.traj.t[0])
    st = recovery.step
    n_early = int(max(0, min(recovery.max_steps, np.floor((ctx.t_cpa - ctx.t_alert - dt) / st))))
    n_early = n_early if recovery.early else 0
    offs = np.concatenate([[0.0], -st * np.arange(1, n_early + 1), st * np.arange(1, recovery.max_steps + 1)])
    early = list(range(1, n_early + 1))
    late = list(range(n_early + 1, len(offs)))
    out = []
    for c in resolved.candidates:
        flight, w = res.fly(
            sim,
            plan,
            perf,
            ctx,
            [c.kind] * len(offs),
            [c.value_si] * len(offs),
            ctx.t_cpa + offs,
            recovery.rejoin_ahead,
            al,
            resolver=solver.resolver,
        )
        after = w[1:]
        conflict = (after >= conflict_wcs).any(axis=0)
        visited, k = search(conflict, early, late)
        out.append(
            Recovered(
                name=c.name,
                kind=c.kind,
                value=c.value,
                value_si=c.value_si,
                return_offset_s=float(offs[k]),
                t_return=float(ctx.t_cpa + offs[k]),
                conflict=bool(conflict[k]),
                tried=tuple((float(offs[i]), bool(conflict[i]), int(after[:, i].max(initial=0))) for i in visited),
                t=flight.t,
                states=np.ascontiguousarray(flight.states[:, k, :]),
                wcs=np.ascontiguousarray(w[:, k]),
                attempts=c.attempts,
            )
        )
    return tuple(out)


def offset_flights(sim, resolved: res.Resolve, rec: Recovered, plan, perf, det, recovery, offsets, solver):
    """Times and WCS (T', len(offsets)) of one resolution with its return at the CPA + the given offsets."""
    ctx = resolved.ctx
    flight, w = res.fly(
        sim,
        plan,
        perf,
        ctx,
        [rec.kind] * len(offsets),
        [rec.value_si] * len(offsets),
        ctx.t_cpa + np.asarray(offsets, float),
        recovery.rejoin_ahead,
        det.alerter,
        resolver=solver.resolver,
    )
    return flight.t, w
