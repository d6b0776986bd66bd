"""What a flown encounter ends in, per encounter and flight: NMAC, loss of well clear, the first alert.

NMAC: at some step the horizontal separation is below ``nmac_h`` and the vertical below ``nmac_v``
(the safety kind's default cylinder: 500 ft and 100 ft, ``scenario.nmac_horizontal_ft`` /
``nmac_vertical_ft``).  Loss of well clear: the alerter's corrective volume is violated at some step,
always on the true states.  First alert: the first step at the pilot's level or above, as the DAA
sees the intruder (its surveillance track with a ``view``, the true intruder without)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air.wellclear import dwc as wellclear
from models.units import G0


@dataclass(frozen=True)
class Outcome:
    """Per encounter (n,)."""

    nmac: np.ndarray  # bool
    lowc: np.ndarray  # bool
    t_alert: np.ndarray  # s, first step at the pilot's level (NaN: none)
    t_lowc: np.ndarray  # s, first step in loss of well clear (NaN: none)
    min_h: np.ndarray  # m, smallest horizontal separation
    min_v_at_min_h: np.ndarray  # m, vertical separation there
    t_min_h: np.ndarray  # s, when it is smallest (the first such step)
    lowc_s: np.ndarray  # s spent in loss of well clear (steps in it times the step)


def outcome(
    own: np.ndarray,
    intr: np.ndarray,
    t: np.ndarray,
    alerter: wellclear.Alerter,
    level: int,
    nmac_h: float,
    nmac_v: float,
    view=None,
) -> Outcome:
    """Outcomes of flights given as states (T, n, 6); with ``view`` (a ``models.air.surveillance.tracking.TrackView``)
    the alerts are the DAA's on its track of the intruder, the loss of well clear always the true one.

    Parameters
    ----------
    own, intr : numpy.ndarray
        float (T, n, 6): x, y, z (m) and vx, vy, vz (m/s) of each aircraft at each step.
    t : numpy.ndarray
        float (T,): the step times (s).
    alerter : models.air.wellclear.dwc.Alerter
        The DWC alerter whose corrective volume defines the loss of well clear.
    level : int
        The alert level counted in ``t_alert`` (2: corrective).
    nmac_h, nmac_v : float
        The NMAC cylinder: horizontal and vertical separation (m) below both of which a step is an NMAC.
    view : models.air.surveillance.tracking.TrackView, optional
        The DAA's surveillance; None: the true intruder.

    Returns
    -------
    Outcome
        Per encounter: NMAC, LoWC, first alert and LoWC times (s, NaN: none), closest horizontal
        separation, the vertical one there (m) and its time (s), and the time spent in LoWC (s).
    """
    T, n = own.shape[:2]
    s = tuple((own[..., k] - intr[..., k]).ravel() for k in range(3))
    v = tuple((own[..., k] - intr[..., k]).ravel() for k in range(3, 6))
    res = wellclear.alerts(s, v, alerter)
    lowc = res.wcv_violation.reshape(T, n)
    if view is not None:
        res = daa_alerts(own.reshape(T * n, 6), intr.reshape(T * n, 6), alerter, view, *all_steps(T, n))
    alert = res.alert_level.reshape(T, n) >= level
    dh = np.hypot(own[..., 0] - intr[..., 0], own[..., 1] - intr[..., 1])
    dv = np.abs(own[..., 2] - intr[..., 2])
    nmac = ((dh < nmac_h) & (dv < nmac_v)).any(axis=0)
    k_min = np.argmin(dh, axis=0)
    first = lambda m: np.where(m.any(axis=0), t[np.argmax(m, axis=0)], np.nan)  # noqa: E731
    return Outcome(
        nmac=nmac,
        lowc=lowc.any(axis=0),
        t_alert=first(alert),
        t_lowc=first(lowc),
        min_h=dh[k_min, np.arange(n)],
        min_v_at_min_h=dv[k_min, np.arange(n)],
        t_min_h=t[k_min],
        lowc_s=lowc.sum(axis=0) * (float(t[1] - t[0]) if len(t) > 1 else 1.0),
    )


def slowc(own: np.ndarray, intr: np.ndarray, th) -> np.ndarray:
    """The severity of loss of well clear (DEGAS ``metricsLib/SLoWC``, its unit test's formula), per
    step, of states (T, n, 6), against the thresholds ``th`` (DMOD and HMD* = ``th.dthr``, tau_mod =
    ``th.tthr``, h* = ``th.zthr``):

        S = max(DMOD, (sqrt((rdot tau_mod)^2 + 4 DMOD^2) - rdot tau_mod) / 2)
        rp = min(r / S, 1),  hp = min(HMD / DMOD, 1),  vp = min(|dh| / h*, 1)
        SLoWC = 100 (1 - FG(FG(hp, vp), rp)),   FG(a, b) = sqrt(a^2 + (1 - a^2) b^2)

    with r the horizontal range, rdot its rate, HMD the projected horizontal miss distance and dh the
    vertical separation: 0 outside any of the three volumes, 100 at coincidence.

    Parameters
    ----------
    own, intr : numpy.ndarray
        float (T, n, 6): states (m, m/s).
    th : models.air.wellclear.dwc level thresholds
        ``dthr``, ``tthr``, ``zthr`` (m, s, m).

    Returns
    -------
    numpy.ndarray
        float (T, n): SLoWC in [0, 100].
    """
    sx, sy, sz = (own[..., k] - intr[..., k] for k in range(3))
    vx, vy = own[..., 3] - intr[..., 3], own[..., 4] - intr[..., 4]
    r = np.hypot(sx, sy)
    rdot = np.divide(sx * vx + sy * vy, r, out=np.zeros_like(r), where=r > 0)
    big = np.maximum(th.dthr, 0.5 * (np.sqrt((rdot * th.tthr) ** 2 + 4 * th.dthr**2) - rdot * th.tthr))
    rp = np.minimum(r / big, 1.0)
    hp = np.minimum(wellclear.horizontal_dcpa(sx, sy, vx, vy) / th.dthr, 1.0)
    vp = np.minimum(np.abs(sz) / th.zthr, 1.0)
    fg = lambda a, b: np.sqrt(a * a + (1 - a * a) * b * b)  # noqa: E731
    return 100.0 * (1.0 - fg(fg(hp, vp), rp))


def manoeuvres_before(tr, k: int, tol: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """Whether each track starts or stops a turn, and a climb or descent, before step ``k`` (MIT LL's
    ``getNominalManeuvers.m``: a manoeuvre time is a change of the turning -- or climbing -- state
    between seconds, and the aircraft manoeuvres before TCA when one comes before it).

    Parameters
    ----------
    tr : Tracks
        The tracks (T, n): their track angle (rad) and altitude (m).
    k : int
        The TCA step.
    tol : float
        The change per second still counted as none (rad, m).

    Returns
    -------
    tuple of numpy.ndarray
        bool (n,) each: a horizontal and a vertical manoeuvre before the TCA.
    """
    turning = np.abs(np.angle(np.exp(1j * np.diff(tr.trk, axis=0)))) > tol  # (T - 1, n)
    climbing = np.abs(np.diff(tr.h, axis=0)) > tol
    # the state changes between its entries j and j + 1: MATLAB's time j + 1 against the 1-based TCA k + 1
    before = lambda state: (np.diff(state.astype(np.int8), axis=0) != 0)[:k].any(axis=0)  # noqa: E731
    return before(turning), before(climbing)


def first_departure(track: np.ndarray, flown: np.ndarray, t: np.ndarray, tol: float = 1e-6) -> np.ndarray:
    """Per encounter, the first time the flown states leave the track's (NaN: never), the manoeuvre's
    first effect one step after its command.

    Parameters
    ----------
    track, flown : numpy.ndarray
        float (T, n, 6): the unmitigated and the mitigated states.
    t : numpy.ndarray
        float (T,): the step times (s).
    tol : float
        The largest difference (m, m/s) still on the track.

    Returns
    -------
    numpy.ndarray
        float (n,): seconds.
    """
    off = (np.abs(flown - track) > tol).any(axis=2)
    return np.where(off.any(axis=0), t[np.argmax(off, axis=0)], np.nan)


def relative(own: np.ndarray, intr: np.ndarray):
    """Relative position and velocity tuples of state rows (m, 6).

    Parameters
    ----------
    own, intr : numpy.ndarray
        float (m, 6): state rows (m, m/s).

    Returns
    -------
    tuple
        (sx, sy, sz) and (vx, vy, vz), own - intruder.
    """
    return tuple(own[:, k] - intr[:, k] for k in range(3)), tuple(own[:, k] - intr[:, k] for k in range(3, 6))


def all_steps(T: int, n: int):
    """Step and encounter index of every row of (T, n) states flattened to (T * n, 6).

    Parameters
    ----------
    T, n : int
        Steps and encounters.

    Returns
    -------
    tuple of numpy.ndarray
        int (T * n,) each: the step and the encounter of each flattened row.
    """
    return np.repeat(np.arange(T), n), np.tile(np.arange(n), T)


def daa_alerts(own_rows, intr_rows, alerter, view, k, idx) -> wellclear.AlertResult | wellclear.DWCResult:
    """DWC alerting as the DAA sees it: on the true intruder without a ``view``, on its track otherwise
    (rows at steps ``k`` of encounters ``idx``).

    Parameters
    ----------
    own_rows, intr_rows : numpy.ndarray
        float (m, 6): true state rows of the ownship and the intruder.
    alerter : models.air.wellclear.dwc.Alerter
        The DWC alerter.
    view : models.air.surveillance.tracking.TrackView or None
        The DAA's surveillance.
    k, idx : array_like
        The rows' steps and encounters (the view's indices).

    Returns
    -------
    models.air.wellclear.dwc.AlertResult or models.air.wellclear.dwc.DWCResult
        The alerting of every row: ``alert_level``, ``wcv_violation`` and ``wcs`` (the track's
        :class:`DWCResult` with a ``view``).
    """
    if view is None:
        return wellclear.alerts(*relative(own_rows, intr_rows), alerter)  # what the callers read, bit for bit
    return view.evaluate(own_rows, intr_rows, alerter, k, idx)


def flown_extremes(states: np.ndarray, t: np.ndarray) -> dict:
    """The largest turn rate and vertical acceleration of flights given as states, over the flight.

    Parameters
    ----------
    states : numpy.ndarray
        float (T, n, 6): x, y, z (m) and vx, vy, vz (m/s) of each aircraft at each step.
    t : numpy.ndarray
        float (T,): the step times (s).

    Returns
    -------
    dict
        ``{("max_turn_rate", "deg_s"): (n,), ("max_vertical_accel", "g"): (n,)}``: the largest
        |change of the ground track| per second (deg/s) and |change of the vertical speed| per
        second in units of standard gravity, between consecutive steps.
    """
    dt = np.diff(t)[:, None]
    trk = np.arctan2(states[..., 3], states[..., 4])
    dtrk = np.abs(np.pi - np.mod(np.pi - np.diff(trk, axis=0), 2.0 * np.pi))
    dvz = np.abs(np.diff(states[..., 5], axis=0))
    return {
        ("max_turn_rate", "deg_s"): np.degrees(dtrk / dt).max(axis=0),
        ("max_vertical_accel", "g"): (dvz / dt).max(axis=0) / G0,
    }
