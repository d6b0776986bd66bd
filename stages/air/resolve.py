"""resolve: the candidate resolutions at the first alert, each flown in fast time and
stepped further while it still conflicts (thesis ch. 3.3 / 5, docs/models.md A6).

With ``solver/daidalus_bands`` the candidates are the band resolutions of the
first step at which the ownship's WCS > 0 and a band resolution exists: track
right/left, vertical speed up/down, ground speed down/up and altitude up/down
(each where it exists).  Each is flown from that step with its return at the
nominal CPA; a candidate whose flight still reaches ``conflict_wcs``
after the alert is pushed by ``solver.step`` (1 deg, 100 fpm, 5 kt, 100 ft)
and re-flown, up to ``solver.step.max_steps`` times (all steps are flown in
one vectorised batch).  With ``solver/tcas2`` the candidate is the RA
(vertical speed) the TCAS logic issues at its first RA, flown closed-loop.

The candidates come from the solver's resolver (``models.air.resolution.resolvers.Resolver``:
``propose`` an encounter, ``controller`` for closed-loop manoeuvres); this stage
flies and steps whatever it proposes and never asks which resolver it is.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from config.errors import InputError, plugin_call
from models import units as u
from models.air.flight import fts, pointmass
from models.air.resolution import flight as resolution
from models.air.resolution import resolvers
from stages.air import simulate

RANK_KEY = {name: name for name in resolvers.BAND_RESOLUTIONS} | {"tcas_ra": "tcas_ra"}  # conf/cost rank keys
THESIS_TYPE = {
    "track": "track",
    "gs": "ground_speed",
    "vs": "vertical_speed",
    "alt": "altitude",
    "ra": "vertical_speed",
}
DOC_UNIT = {"track": 1 / u.DEG, "gs": 1 / u.KT, "vs": 1 / u.FPM, "alt": 1 / u.FT}


@dataclass(frozen=True)
class Attempt:
    value: float  # documents' units (deg, kt, fpm, ft)
    conflict: bool
    counts: tuple  # steps with WCS 1, 2, 3, 4 after the alert


@dataclass(frozen=True)
class Candidate:
    name: str
    kind: str
    value_si: float
    value: float  # documents' units
    attempts: tuple
    conflict: bool


@dataclass(frozen=True)
class Context:
    """What the recovery search needs to fly more return times."""

    k_alert: int
    t_alert: float
    t_cpa: float
    t_end: float
    intruders: np.ndarray  # (T', m, 6) nominal intruder states from the alert step
    wp: np.ndarray
    pre_counts: tuple = (0, 0, 0, 0)  # nominal ownship steps at WCS 1..4 from the first alert to the manoeuvre


@dataclass(frozen=True)
class Resolve:
    ctx: Context = None
    candidates: tuple = field(default_factory=tuple)
    reason: str = ""


def checked_proposal(resolver, proposal, steps: int):
    """The resolver's proposal, or one line naming the resolver and what is wrong with it: a
    :class:`models.air.resolution.resolvers.Proposal` whose step indexes the encounter (0 .. steps - 2) and
    whose manoeuvres have a known kind, a direction of +1 or -1 and a finite start value."""

    who = f"solver.resolver ({getattr(resolver, 'name', type(resolver).__name__)})"
    if not isinstance(proposal, resolvers.Proposal):
        raise InputError(
            f"{who}: propose() returned {type(proposal).__name__}; expected a models.air.resolution.resolvers.Proposal"
        )
    if not isinstance(proposal.manoeuvres, (tuple, list)):
        raise InputError(
            f"{who}: propose() returned manoeuvres {type(proposal.manoeuvres).__name__}; expected a tuple of Manoeuvre"
        )
    if not proposal.manoeuvres:
        return proposal
    step = proposal.step
    if not (isinstance(step, (int, np.integer)) and not isinstance(step, bool) and 0 <= step <= steps - 2):
        raise InputError(f"{who}: propose() returned step {step!r}; expected a step index in [0, {steps - 2}]")
    for m in proposal.manoeuvres:
        if not isinstance(m, resolvers.Manoeuvre) or m.kind not in resolution.KINDS:
            raise InputError(
                f"{who}: propose() returned manoeuvre {m!r}; expected a Manoeuvre of kind {resolution.KINDS}"
            )
        try:
            value = float(m.value)
        except (TypeError, ValueError):
            value = math.nan
        if m.direction not in (1, -1) or not math.isfinite(value):
            raise InputError(
                f"{who}: manoeuvre {m.name!r} has direction {m.direction!r} and value {m.value!r}; "
                "expected a direction of +1 or -1 and a finite value"
            )
    return proposal


def _counts(w):
    return tuple(int((w == s).sum()) for s in (1, 2, 3, 4))


def context(sim, wcs) -> Context:
    own = sim.ownship
    hits = np.flatnonzero(wcs[:, own] > 0)
    if not hits.size:
        return None
    k = int(hits[0])
    traj = sim.traj
    others = [j for j in range(len(traj.ids)) if j != own]
    worst = min(others, key=lambda j: traj.closest_approach(own, j)[1])
    k_cpa, _ = traj.closest_approach(own, worst)
    states = traj.stacked()
    return Context(
        k_alert=k,
        t_alert=float(traj.t[k]),
        t_cpa=float(traj.t[k_cpa]),
        t_end=float(traj.t[-1]),
        intruders=np.array(states[k:, others], order="C"),
        wp=np.ascontiguousarray(traj.wp[:, own]),
    )


def fly(sim, plan, perf, ctx: Context, kind, value, t_return, rejoin_ahead, alerter, k_start=None, resolver=None):
    """Flights and their WCS (T', K) for candidate arrays, from the alert step.

    ``resolver`` (a ``models.air.resolution.resolvers.Resolver``) steers its closed-loop candidates (a TCAS II RA)."""
    plane_routes = simulate.routes_of(plan, simulate.plane_of(plan))
    lim = pointmass.Limits(
        max_bank=perf.max_bank, max_accel=perf.max_accel, max_climb=perf.max_climb, max_descent=perf.max_descent
    )
    cand = resolution.Candidates(
        kind=np.asarray(kind), value=np.asarray(value, float), t_return=np.asarray(t_return, float)
    )
    k0 = ctx.k_alert if k_start is None else k_start
    dt = float(sim.traj.t[1] - sim.traj.t[0])
    control = None
    if resolver is not None:
        own = plugin_call("solver.resolver", resolver, "controller", ctx.intruders, ctx.t_alert, dt, len(cand.kind))
        control = (lambda *a: plugin_call("solver.resolver", own, "__call__", *a)) if own is not None else None
    flight = resolution.fly(
        sim.traj,
        plane_routes,
        sim.ownship,
        ctx.wp,
        k0,
        cand,
        lim,
        fts.envelope(perf),
        rejoin_ahead,
        ctx.t_end,
        vs_control=control,
    )
    return flight, resolution.wcs_of(flight, ctx.intruders[: len(flight.t)], alerter)


def run(sim, wcs, plan, perf, det, solver, conflict_wcs: int, recovery) -> Resolve:
    """Candidates of the solver (``models.air.resolution.flight.ResolverParams``) at the first alert, each
    stepped while its flight still reaches ``conflict_wcs``; ``det`` a ``DetectorParams``."""
    ctx = context(sim, wcs)
    if ctx is None:
        return Resolve(reason="no alert: the nominal flight keeps well clear")
    al = det.alerter
    states = sim.traj.stacked()
    enc = resolvers.Encounter(
        t=sim.traj.t,
        states=states,
        air_states=sim.traj.air_relative(states),
        ownship=sim.ownship,
        wcs=wcs,
        k_alert=ctx.k_alert,
        t_cpa=ctx.t_cpa,
        alerter=al,
    )
    proposal = checked_proposal(
        solver.resolver, plugin_call("solver.resolver", solver.resolver, "propose", enc), len(sim.traj.t)
    )
    if not proposal.manoeuvres:
        return Resolve(ctx=ctx, reason=proposal.reason)
    ctx = _from_manoeuvre(ctx, sim, wcs, proposal.step, solver.pilot_delay)
    out = []
    for m in proposal.manoeuvres:
        if m.closed_loop:  # flown as issued: the resolver strengthens, reverses or clears it
            out.append(_closed_loop(m, sim, plan, perf, ctx, solver, conflict_wcs, recovery, al))
        else:
            out.append(_stepped(m, sim, plan, perf, ctx, solver, conflict_wcs, recovery, al))
    return Resolve(ctx=ctx, candidates=tuple(out))


def _from_manoeuvre(ctx: Context, sim, wcs, k_res: int, pilot_delay: float) -> Context:
    """The context from the manoeuvre's start: the step the resolution is taken from, or the pilot
    delay after it (never past the second-last step); the alert's WCS counts up to it."""
    dt = float(sim.traj.t[1] - sim.traj.t[0])
    k_man = min(k_res + int(round(pilot_delay / dt)), len(sim.traj.t) - 2)
    return Context(
        k_alert=k_man,
        t_alert=float(sim.traj.t[k_man]),
        t_cpa=ctx.t_cpa,
        t_end=ctx.t_end,
        intruders=np.array(ctx.intruders[k_man - ctx.k_alert :], order="C"),
        wp=ctx.wp,
        pre_counts=_counts(wcs[ctx.k_alert : k_man, sim.ownship]),
    )


def _closed_loop(m, sim, plan, perf, ctx, solver, conflict_wcs, recovery, al) -> Candidate:
    """A manoeuvre flown as issued, the resolver in the loop: one attempt."""
    v0 = m.value
    _, w = fly(sim, plan, perf, ctx, [m.kind], [v0], [ctx.t_cpa], recovery.rejoin_ahead, al, resolver=solver.resolver)
    after = w[1:, 0]
    conf = bool((after >= conflict_wcs).any())
    attempt = Attempt(value=v0 / u.FPM, conflict=conf, counts=_counts(after))
    return Candidate(name=m.name, kind=m.kind, value_si=v0, value=v0 / u.FPM, conflict=conf, attempts=(attempt,))


def _stepped(m, sim, plan, perf, ctx, solver, conflict_wcs, recovery, al) -> Candidate:
    """A manoeuvre stepped from its value in its direction (``solver.steps``, after the edge margin;
    a track wraps, the other kinds stop at the end of their range) until a flight no longer reaches
    ``conflict_wcs`` or ``solver.max_steps`` are flown: the first such value, else the last."""
    kind, d = m.kind, m.direction
    j = np.arange(solver.max_steps + 1)
    vals = m.value + d * (j + solver.edge_margin_steps) * dict(solver.steps)[kind]
    if kind == "track":
        vals = np.mod(vals, 2 * math.pi)
    else:
        lo, hi = dict(solver.ranges)[kind]
        vals = np.unique(np.clip(vals, lo, hi))
        vals = vals if d > 0 else vals[::-1]
        j = np.arange(len(vals))
    _, w = fly(sim, plan, perf, ctx, [kind] * len(j), vals, [ctx.t_cpa] * len(j), recovery.rejoin_ahead, al)
    after = w[1:]
    conflict = (after >= conflict_wcs).any(axis=0)
    free = np.flatnonzero(~conflict)
    last = int(free[0]) if free.size else len(vals) - 1  # the range may end before max_steps
    attempts = tuple(
        Attempt(value=float(vals[i] * DOC_UNIT[kind]), conflict=bool(conflict[i]), counts=_counts(after[:, i]))
        for i in range(last + 1)
    )
    return Candidate(
        name=m.name,
        kind=kind,
        value_si=float(vals[last]),
        value=float(vals[last] * DOC_UNIT[kind]),
        attempts=attempts,
        conflict=bool(conflict[last]),
    )
