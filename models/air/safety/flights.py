"""Each encounter flown twice: unmitigated, and with the ownship's DAA and a pilot model.

Unmitigated: both aircraft fly their tracks.  Mitigated: the ownship evaluates DO-365 DWC
alerting against the intruder every second (``models.air.wellclear.dwc``); ``delay`` seconds after
the first alert at ``level`` or above, the pilot starts to fly the resolution the resolver
proposes (``models.air.resolution.resolvers``: for the DAIDALUS bands, the preferred-direction track or
vertical-speed resolution) and holds it, asking again while alerted whenever the held track would alert itself; once
the alert has been below ``level`` for ``clear_s`` the ownship turns back to its track's heading and
flies its track's speed and vertical rate again.  The intruder does not respond.  Flights use
the point-mass dynamics of ``models.air.flight.pointmass`` inside the track limits.

With an :class:`models.air.safety.pilot.OperatorModel` (DEGAS's pilot) the ownship responds
after the model's delays, re-evaluates at its intervals, turns or changes its vertical speed as
the model chooses from the bands, and returns to its track only once the alert has been below the
trigger for ``clear_s`` and the return itself would not alert (:func:`mitigated_operator`).

The pilots' parameters are :mod:`models.air.safety.pilot`; what each flight ends in (NMAC, loss of
well clear, first alert) is :mod:`models.air.safety.outcomes`.
"""

from __future__ import annotations

import numpy as np

from models.air.bands import solver as bands
from models.air.flight import pointmass
from models.air.safety import alert_filter as af
from models.air.safety import pilot as om
from models.air.safety.outcomes import all_steps, daa_alerts
from models.air.safety.pairing import Encounters
from models.air.safety.pilot import PilotModel
from models.air.safety.tracks import TrackLimits, Tracks
from models.air.tcas import intruder_response as ir
from models.air.wellclear import dwc as wellclear

MANOEUVRES = ("none", "turn_left", "turn_right", "climb", "descend", "speed")  # first_manoeuvre's values


def manoeuvre_code(track: float, vs: float, new_track: float, new_vs: float, vertical: bool) -> int:
    """The index in :data:`MANOEUVRES` of a command away from (track rad, vs m/s): a turn to the
    right is clockwise (the track from north grows), a climb a larger vertical speed.

    Parameters
    ----------
    track, vs : float
        The ownship's track (rad) and vertical speed (m/s) before the command.
    new_track, new_vs : float
        The command's track (rad) and vertical speed (m/s).
    vertical : bool
        The command is a vertical-speed change (else a turn).

    Returns
    -------
    int
        1 turn_left, 2 turn_right, 3 climb, 4 descend.
    """
    if vertical:
        return 3 if new_vs > vs else 4
    return 2 if pointmass.wrap_pi(new_track - track) > 0 else 1


def _states(tr: Tracks, k) -> np.ndarray:
    gs = np.sqrt(np.maximum(tr.tas[k] ** 2 - tr.vs[k] ** 2, 0.0))
    return np.stack([tr.x[k], tr.y[k], tr.h[k], gs * np.sin(tr.trk[k]), gs * np.cos(tr.trk[k]), tr.vs[k]], axis=-1)


def unmitigated(enc: Encounters) -> tuple[np.ndarray, np.ndarray]:
    """Both aircraft on their tracks: states (T, n, 6) of the ownship and the intruder.

    Parameters
    ----------
    enc : Encounters
        Paired encounters (:func:`models.air.safety.pairing.pair`).

    Returns
    -------
    tuple of numpy.ndarray
        float (T, n, 6) each: x, y, z (m), vx, vy, vz (m/s) of the ownship, then of the intruder.
    """
    k = np.arange(len(enc.own.t))
    return _states(enc.own, k), _states(enc.intruder, k)


def _bands(solver, own_row, intr_row, alerter, view, k, j, dims):
    """The ownship's bands against the intruder as the DAA sees it (its track and the track's sigmas)."""
    if view is not None:
        intr_row, alerter = view.seen(intr_row, k, j), view.alerter_for(alerter, k, j)
    return solver.compute(own_row, intr_row[None, :], [alerter], dims=dims)


def _rows(s: pointmass.State, idx) -> np.ndarray:
    vx, vy, vz = s.velocity()
    return np.stack([s.x[idx], s.y[idx], s.h[idx], vx[idx], vy[idx], vz[idx]], axis=-1)


def _track_state(tr: Tracks, k: int) -> pointmass.State:
    return pointmass.State(*(getattr(tr, f)[k].copy() for f in ("x", "y", "h", "trk", "tas", "vs")))


def mitigated(
    enc: Encounters, resolver, pilot: PilotModel, limits: TrackLimits, alerter: wellclear.Alerter, view=None
) -> tuple[np.ndarray, np.ndarray]:
    """The ownship's states (T, n, 6) flown with the DAA and the pilot model (the intruder's are those
    of :func:`unmitigated`), and each encounter's first manoeuvre (an index in :data:`MANOEUVRES`).
    ``resolver``: a ``models.air.resolution.resolvers.BandsResolver`` (its bands); ``limits``: the
    ownship's performance (its turn-rate limit and vertical acceleration, where it has them);
    ``view``: the DAA's surveillance (None: the true intruder).

    Every encounter is flown on one clock.  From ``delay`` s after the first alert at ``level`` the
    pilot holds the resolution of the bands on the preferred side of its dimension (``margin`` /
    ``vs_margin`` beyond the band edge): a track (``hdir``; speed and vertical rate held) or a
    vertical speed (``vs``; heading and speed held).  It is computed when the alert is on and the
    held command would itself alert at ``level`` (a straight-line probe of the held velocity), so
    a resolution that stays clear is kept rather than re-aimed every second.  After ``clear_s``
    below ``level`` the ownship flies its track's commands again.

    Parameters
    ----------
    enc : Encounters
        Paired encounters.
    resolver : models.air.resolution.resolvers.BandsResolver
        The ownship's DAA bands.
    pilot : PilotModel
        The fixed-delay pilot.
    limits : TrackLimits
        The ownship's performance.
    alerter : models.air.wellclear.dwc.Alerter
        The DWC alerter.
    view : models.air.surveillance.tracking.TrackView, optional
        The DAA's surveillance; None: the true intruder.

    Returns
    -------
    tuple of numpy.ndarray
        The ownship's states (T, n, 6) (m, m/s) and each encounter's first manoeuvre (n,).
    """

    solver = bands.BandsSolver(resolver.bands)
    own, intr = unmitigated(enc)
    T, n = own.shape[:2]
    out = own.copy()
    tr = enc.own
    alert = (
        daa_alerts(own.reshape(T * n, 6), intr.reshape(T * n, 6), alerter, view, *all_steps(T, n)).alert_level.reshape(
            T, n
        )
        >= pilot.level
    )
    k0 = np.where(alert.any(axis=0), np.argmax(alert, axis=0) + int(round(pilot.delay)), T)
    first_man = np.zeros(n, dtype=np.int8)
    if not (k0 < T - 1).any():
        return out, first_man
    lim, bounds = _limits(limits, n)
    first = int(k0.min())
    s = _track_state(tr, first)
    target, target_vs, quiet = tr.trk[first].copy(), tr.vs[first].copy(), np.zeros(n)
    vertical = pilot.dimension == "vs"
    flying, returning = np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
    for k in range(first, T - 1):
        starting = k0 == k
        target[starting], target_vs[starting], flying = tr.trk[k, starting], tr.vs[k, starting], flying | starting
        f = np.flatnonzero(flying)
        st = _rows(s, f)
        alerted = daa_alerts(st, intr[k, f], alerter, view, k, f).alert_level >= pilot.level
        held = _probe(st, target[f], target_vs[f] if vertical else st[:, 5])
        held_alerts = daa_alerts(held, intr[k, f], alerter, view, k, f).alert_level >= pilot.level
        for j in np.flatnonzero(alerted & held_alerts):
            b = _bands(solver, st[j], intr[k, f[j]], alerter, view, k, f[j], (pilot.dimension,))[pilot.dimension]
            pick = b.resolution_up if b.preferred_up else b.resolution_low
            if np.isfinite(pick) and vertical:
                target_vs[f[j]] = float(pick) + (pilot.vs_margin if b.preferred_up else -pilot.vs_margin)
            elif np.isfinite(pick):
                target[f[j]] = float(pick) + (pilot.margin if b.preferred_up else -pilot.margin)
            if np.isfinite(pick) and first_man[f[j]] == 0:
                trk_j = float(np.arctan2(st[j, 3], st[j, 4]))
                first_man[f[j]] = manoeuvre_code(trk_j, float(st[j, 5]), target[f[j]], target_vs[f[j]], vertical)
        quiet[f] = np.where(alerted, 0.0, quiet[f] + 1.0)
        returning[f] = ~alerted & (returning[f] | (quiet[f] >= pilot.clear_s))
        hold = flying & ~returning  # the resolution; the other commands held
        s = pointmass.step(
            s,
            np.where(hold, target, tr.trk[k + 1]),
            np.where(hold, s.tas, tr.tas[k + 1]),
            np.where(hold, target_vs if vertical else s.vs, tr.vs[k + 1]),
            lim,
            bounds,
            1.0,
        )
        out[k + 1, f] = _rows(s, f)
        on_track = ~flying  # not yet manoeuvring: exactly on the track
        nxt = _track_state(tr, k + 1)
        s = pointmass.State(
            *(np.where(on_track, getattr(nxt, a), getattr(s, a)) for a in ("x", "y", "h", "trk", "tas", "vs"))
        )
    return out, first_man


def _limits(limits: TrackLimits, n: int):
    return limits.per_aircraft(n), (np.full(n, limits.v_min), np.full(n, limits.v_max))


def _probe(st: np.ndarray, trk: np.ndarray, vz: np.ndarray) -> np.ndarray:
    """State rows with the horizontal velocity turned to ``trk`` (speed kept) and the vertical one ``vz``."""
    gs = np.hypot(st[:, 3], st[:, 4])
    return np.column_stack([st[:, :3], gs * np.sin(trk), gs * np.cos(trk), vz])


def _advance(s: pointmass.State, tr: Tracks, k: int, off: np.ndarray, cmds: tuple, lim, bounds) -> pointmass.State:
    """One 1 s step towards ``cmds`` (track, airspeed, vertical speed) with the point-mass dynamics for
    the aircraft ``off`` their track; the others are put exactly on their track at step k + 1."""
    s = pointmass.step(s, *cmds, lim, bounds, 1.0)
    nxt = _track_state(tr, k + 1)
    return pointmass.State(
        *(np.where(off, getattr(s, a), getattr(nxt, a)) for a in ("x", "y", "h", "trk", "tas", "vs"))
    )


ON_TRACK, PENDING, MANOEUVRE, RETURNING = 0, 1, 2, 3


def _to_altitude(target, h, rate):
    """The vertical speed (m/s) that closes on an altitude target within one second at ``rate`` at most."""
    return np.clip(np.asarray(target, float) - h, -rate, rate)


def mitigated_operator(
    enc: Encounters,
    resolver,
    op: om.OperatorModel,
    limits: TrackLimits,
    alerter: wellclear.Alerter,
    rng: np.random.Generator,
    intruder_tcas: ir.IntruderTCAS | None = None,
    view=None,
    own_limits: TrackLimits | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The ownship's and the intruder's states (T, n, 6), each intruder's first RA time (s, NaN
    without one) and each encounter's first manoeuvre (an index in :data:`MANOEUVRES`) flown with the
    DAA and DEGAS's operator model, every encounter on one clock.  ``limits``: the intruder's dynamics;
    ``own_limits`` (default ``limits``): the ownship's, which also set R6's turn preference
    (:func:`models.air.safety.pilot.turn_preference`).  Each encounter is on its track, waiting to respond (an
    alert at the trigger level started the response delay), manoeuvring (the chosen track or
    vertical speed held, asked again at each re-evaluation while the held command would itself
    alert), or returning (its track's commands, flown from where it is).  An alert while on the
    track or returning starts a new response.  With ``intruder_tcas`` the intruder flies its TCAS
    II RAs against the ownship as it is (``models.air.tcas.intruder_response``); otherwise its track.  With
    ``view`` the DAA alerts and bands on its track of the intruder (``models.air.surveillance.tracking``).

    Parameters
    ----------
    enc : Encounters
        Paired encounters.
    resolver : models.air.resolution.resolvers.BandsResolver
        The ownship's DAA bands.
    op : models.air.safety.pilot.OperatorModel
        DEGAS's operator model.
    limits : TrackLimits
        The intruder's dynamics.
    alerter : models.air.wellclear.dwc.Alerter
        The DWC alerter.
    rng : numpy.random.Generator
        The operator model's delays, intervals and choices.
    intruder_tcas : models.air.tcas.intruder_response.IntruderTCAS, optional
        The intruder's TCAS II; None: the intruder on its track.
    view : models.air.surveillance.tracking.TrackView, optional
        The DAA's surveillance; None: the true intruder.
    own_limits : TrackLimits, optional
        The ownship's performance; None: ``limits``.

    Returns
    -------
    tuple of numpy.ndarray
        Ownship and intruder states (T, n, 6) (m, m/s), each intruder's first RA time (n,) (s) and
        each encounter's first manoeuvre (n,).
    """

    solver = bands.BandsSolver(resolver.bands)
    own, intr = unmitigated(enc)
    T, n = own.shape[:2]
    out = own.copy()
    tr = enc.own
    own_limits = limits if own_limits is None else own_limits
    lim, bounds = _limits(limits, n)
    own_lim, own_bounds = _limits(own_limits, n)
    p_turn = om.turn_preference(op, own_limits.turn_rate_limit(), own_limits.max_climb)
    first_man = np.zeros(n, dtype=np.int8)
    s = _track_state(tr, 0)
    phase = np.zeros(n, dtype=np.int8)
    k_act, k_next, quiet = np.zeros(n), np.zeros(n), np.zeros(n)
    target, target_vs, vertical = tr.trk[0].copy(), tr.vs[0].copy(), np.zeros(n, dtype=bool)
    target_alt = np.full(n, np.nan)  # R6's altitude target (m AGL): flown at its rate, then held
    alt_rate = np.inf if op.altitude is None else min(op.altitude.rate, own_limits.max_climb, own_limits.max_descent)
    deviated = np.zeros(n, dtype=bool)  # left the track once: flown by the dynamics from then on
    dims = tuple(op.dimensions)
    intr_out = intr.copy()
    ti = enc.intruder
    si, intr_off = _track_state(ti, 0), np.zeros(n, dtype=bool)  # the intruder: on its track until an RA
    response = None if intruder_tcas is None else ir.RAResponse(intruder_tcas, n)

    def decide(j, k, st_j, level_j):
        b = _bands(solver, st_j, it[j], alerter, view, k, j, dims)
        trk_j = float(np.arctan2(st_j[3], st_j[4]) % (2 * np.pi))
        pick = om.choose(op, trk_j, float(st_j[5]), p_turn, b, rng, float(st_j[2]))
        if pick is None:
            return False
        vertical[j] = pick[0] in ("vs", "alt")
        target_alt[j] = pick[1] if pick[0] == "alt" else np.nan
        new_vs = _to_altitude(pick[1], float(st_j[2]), alt_rate) if pick[0] == "alt" else pick[1]
        if first_man[j] == 0:
            first_man[j] = manoeuvre_code(trk_j, float(st_j[5]), pick[1], new_vs, vertical[j])
        if vertical[j]:
            target_vs[j], target[j] = new_vs, float(np.arctan2(st_j[3], st_j[4]) % (2 * np.pi))
        else:
            target[j], target_vs[j] = pick[1], float(st_j[5])
        return True

    seen = None if op.alert_filter is None else af.FilterState(op.alert_filter, n)
    for k in range(T - 1):
        st = _rows(s, np.arange(n))
        it = intr_out[k]
        res = daa_alerts(st, it, alerter, view, k, slice(None))
        level, violation = res.alert_level, res.wcv_violation
        if seen is not None:  # DEGAS's M-of-N and hysteresis filters between the alerter and the pilot
            level = seen.step(level)
        alerted = (level >= op.level) & op.responds  # an ownship without DAA never starts a response
        start = alerted & ((phase == ON_TRACK) | (phase == RETURNING))
        if start.any():
            k_act[start] = k + np.round(om.response_delay(op, level[start], rng))
            phase[start] = PENDING
        due = np.flatnonzero((phase == PENDING) & (k_act <= k))
        for j in due:
            if alerted[j] and decide(j, k, st[j], int(level[j])):
                phase[j], quiet[j] = MANOEUVRE, 0.0
                k_next[j] = k + om.update_interval(op, level[j : j + 1], violation[j : j + 1], rng)[0]
            elif not alerted[j]:
                phase[j] = RETURNING if deviated[j] else ON_TRACK
        man = phase == MANOEUVRE
        if man.any():
            m = np.flatnonzero(man)
            held = _probe(st[m], target[m], np.where(vertical[m], target_vs[m], st[m, 5]))
            held_alerts = daa_alerts(held, it[m], alerter, view, k, m).alert_level >= op.level
            for i in np.flatnonzero(alerted[m] & held_alerts & (k_next[m] <= k)):
                j = m[i]
                decide(j, k, st[j], int(level[j]))
                k_next[j] = k + om.update_interval(op, level[j : j + 1], violation[j : j + 1], rng)[0]
            quiet[m] = np.where(alerted[m], 0.0, quiet[m] + 1.0)
            back = _probe(st[m], tr.trk[k + 1, m], tr.vs[k + 1, m])
            back_alerts = daa_alerts(back, it[m], alerter, view, k, m).alert_level >= op.level
            ret = m[(quiet[m] >= op.clear_s) & ~back_alerts & ~alerted[m]]
            phase[ret] = RETURNING
        hold = phase == MANOEUVRE
        to_alt = hold & np.isfinite(target_alt)
        if to_alt.any():  # towards the altitude target at R6's vertical rate, level once there
            target_vs[to_alt] = _to_altitude(target_alt[to_alt], s.h[to_alt], alt_rate)
        deviated |= hold
        cmds = (
            np.where(hold, target, tr.trk[k + 1]),
            np.where(hold, s.tas, tr.tas[k + 1]),
            np.where(hold & vertical, target_vs, np.where(hold, s.vs, tr.vs[k + 1])),
        )
        s = _advance(s, tr, k, deviated, cmds, own_lim, own_bounds)
        out[k + 1] = _rows(s, np.arange(n))
        if response is not None:
            flying, vs_cmd = response.command(float(tr.t[k]), it, st, si.vs, 1.0)
            intr_off |= flying
            # off the track after an RA: back to the track's vertical rate at the first RA's acceleration
            acc = intruder_tcas.logic.accel_initial
            back_vs = si.vs + np.clip(ti.vs[k + 1] - si.vs, -acc, acc)
            cmds = (
                np.where(flying, si.trk, ti.trk[k + 1]),
                np.where(flying, si.tas, ti.tas[k + 1]),
                np.where(flying, vs_cmd, np.where(intr_off, back_vs, ti.vs[k + 1])),
            )
            si = _advance(si, ti, k, intr_off, cmds, lim, bounds)
            intr_out[k + 1] = _rows(si, np.arange(n))
    first_ra = np.full(n, np.nan) if response is None else response.first_ra
    return out, intr_out, first_ra, first_man


def fly_mitigated(
    enc: Encounters,
    resolver,
    pilot,
    limits: TrackLimits,
    alerter: wellclear.Alerter,
    rng,
    intruder_tcas=None,
    view=None,
    own_limits: TrackLimits | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The mitigated flights (ownship, intruder states (T, n, 6), the intruders' first RA times, the
    ownship's first manoeuvres) for
    either pilot: :class:`PilotModel` (the fixed-delay pilot; intruders on their tracks) or
    :class:`models.air.safety.pilot.OperatorModel` (DEGAS's; intruders with ``intruder_tcas``
    respond).

    Parameters
    ----------
    enc : Encounters
        Paired encounters.
    resolver : models.air.resolution.resolvers.BandsResolver
        The ownship's DAA bands.
    pilot : PilotModel or models.air.safety.pilot.OperatorModel
        Who flies the ownship's resolution.
    limits : TrackLimits
        The intruder's dynamics (SI).
    alerter : models.air.wellclear.dwc.Alerter
        The DWC alerter.
    rng : numpy.random.Generator
        The operator model's random delays and update intervals.
    intruder_tcas : optional
        The intruders' TCAS II (operator model only); None: unequipped intruders.
    view : models.air.surveillance.tracking.TrackView, optional
        The DAA's surveillance; None: the true intruder.
    own_limits : TrackLimits, optional
        The ownship's performance, every manoeuvre flown within it (turn-rate limit, vertical
        acceleration); None: ``limits``.

    Returns
    -------
    tuple of numpy.ndarray
        Ownship and intruder states (T, n, 6) (m, m/s), each intruder's first RA time (n,) (s, NaN:
        none) and each encounter's first manoeuvre (n,) (an index in :data:`MANOEUVRES`).
    """
    own_limits = limits if own_limits is None else own_limits
    if isinstance(pilot, om.OperatorModel):
        return mitigated_operator(enc, resolver, pilot, limits, alerter, rng, intruder_tcas, view, own_limits)
    if intruder_tcas is not None:
        raise ValueError("an intruder with TCAS II is flown with the operator model (solver=pilot_degas)")
    _, intr = unmitigated(enc)
    own, first = mitigated(enc, resolver, pilot, own_limits, alerter, view)
    return own, intr, np.full(intr.shape[1], np.nan), first
