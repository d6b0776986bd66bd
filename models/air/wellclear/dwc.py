"""DO-365 DAA Well Clear (DWC) with DAIDALUS v2 semantics, vectorised over pairs.

Conventions (as DAIDALUS): relative state ``s = s_own - s_intr`` and
``v = v_own - v_intr`` in SI (m, m/s); horizontal parts ``(sx, sy)``,
vertical ``sz``.  All functions take equally shaped arrays, one element per
(pair, time) row, and never loop over rows.

Horizontal volume (WCV_TAUMOD, RTCA DO-365):
    inside  <=>  |s| <= DTHR  or  ( HMD <= DTHR  and  0 <= tau_mod <= TTHR )
    tau_mod = (DTHR^2 - |s|^2) / (s.v)           defined for s.v < 0
    HMD     = |s + t_cpa v|,  t_cpa = -(s.v)/|v|^2  (not clipped)
Vertical volume (WCV_TCOA):
    inside  <=>  |sz| <= ZTHR  or  (closing and -sz/vz <= TCOA)
Loss interval within [B, T]: the vertical entry/exit times (entry height
max(ZTHR, |vz| TCOA), exit height ZTHR), then the horizontal interval from
that vertical entry: entry is the earlier root of
``|s+tv|^2 + TTHR (s+tv).v = DTHR^2`` (tau_mod(t) = TTHR), exit is where
``|s+tv| = DTHR``.  A loss exists when time_in < time_out and the two are not
almost equal (DAIDALUS ``LossData.conflict``).

Alert level: levels are tested from most severe down; level L holds when its
volume is violated now, or a loss of its volume is predicted within
[0, alerting_time(L)].  Without hysteresis the early alerting time plays no
part.  The thesis' Well Clear Score (WCS) is the alert level, raised to 4
(LoWC) when the corrective volume is violated now.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air.wellclear import kernels, ulps


@dataclass(frozen=True)
class WCVThresholds:
    """One alert level's volume and timing (SI: m, s)."""

    dthr: float  # horizontal distance threshold DTHR (= HMD*), m
    zthr: float  # vertical threshold ZTHR, m
    tthr: float  # modified-tau threshold TTHR, s
    tcoa: float  # time-to-co-altitude threshold TCOA, s
    alerting_time: float  # s
    early_alerting_time: float  # s (hysteresis only)
    region: str = "NONE"  # band region of this level (NONE/FAR/MID/NEAR)
    # one pair's sensor-uncertainty terms (models.air.wellclear.sum: s_err, sz_err, v_sigma_sum, vz_err, z_min,
    # z_max, z_dist; SI); empty: none (WCV_TAUMOD)
    uncertainty: tuple = ()


@dataclass(frozen=True)
class Alerter:
    """Ordered alert levels (index 0 = level 1) plus the lookahead time."""

    levels: tuple[WCVThresholds, ...]
    lookahead: float  # s
    corrective_level: int = 2  # 1-based level whose volume defines LoWC
    sum: object = None  # models.air.wellclear.uncertainty.SUMScores: the levels' detector is WCV_TAUMOD_SUM

    @property
    def corrective(self) -> WCVThresholds:
        return self.levels[self.corrective_level - 1]


# --------------------------------------------------------------------------
# numerics


def _safe_div(num, den, fill):
    den_ok = den != 0
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
        return np.where(den_ok, num / np.where(den_ok, den, 1.0), fill)


# --------------------------------------------------------------------------
# horizontal / vertical primitives


def horizontal_tcpa(sx, sy, vx, vy):
    """t_cpa = -(s.v)/|v|^2, 0 when |v| = 0 (not clipped).

    Parameters
    ----------
    sx, sy, vx, vy : numpy.ndarray
        Horizontal relative position (m) and velocity (m/s), own - intruder, one element per row.

    Returns
    -------
    numpy.ndarray
        The horizontal time of closest approach (s); negative when diverging.
    """
    vv = vx * vx + vy * vy
    return _safe_div(-(sx * vx + sy * vy), vv, 0.0)


def horizontal_dcpa(sx, sy, vx, vy):
    """HMD = |s + t_cpa v| with the unclipped t_cpa.

    Parameters
    ----------
    sx, sy, vx, vy : numpy.ndarray
        Horizontal relative position (m) and velocity (m/s), own - intruder, one element per row.

    Returns
    -------
    numpy.ndarray
        The horizontal miss distance of the straight-line relative track (m).
    """
    t = horizontal_tcpa(sx, sy, vx, vy)
    return np.hypot(sx + t * vx, sy + t * vy)


def tau_mod(sx, sy, vx, vy, dthr):
    """Modified tau (DTHR^2 - |s|^2)/(s.v) for s.v < 0, else -1.

    Parameters
    ----------
    sx, sy, vx, vy : numpy.ndarray
        Horizontal relative position (m) and velocity (m/s), own - intruder, one element per row.
    dthr : float
        The distance modifier DTHR (m).

    Returns
    -------
    numpy.ndarray
        The modified tau (s); -1 when the pair is not converging.
    """
    sdotv = sx * vx + sy * vy
    return np.where(sdotv < 0, _safe_div(dthr * dthr - (sx * sx + sy * sy), sdotv, -1.0), -1.0)


def horizontal_violation(sx, sy, vx, vy, th: WCVThresholds):
    """Horizontal WCV_TAUMOD test at the current time: within DTHR, or converging with the HMD
    within DTHR and the modified tau in [0, TTHR].

    Parameters
    ----------
    sx, sy, vx, vy : numpy.ndarray
        Horizontal relative position (m) and velocity (m/s), own - intruder, one element per row.
    th : WCVThresholds
        The volume.

    Returns
    -------
    numpy.ndarray
        bool: the horizontal condition of a violation holds now.
    """
    inside = np.hypot(sx, sy) <= th.dthr
    tm = tau_mod(sx, sy, vx, vy, th.dthr)
    tau_ok = (horizontal_dcpa(sx, sy, vx, vy) <= th.dthr) & (tm >= 0) & (tm <= th.tthr)
    return inside | tau_ok


def vertical_violation(sz, vz, th: WCVThresholds):
    """Vertical WCV_TCOA test at the current time: within ZTHR, or closing with the time to
    co-altitude within TCOA (a vertical speed that DAIDALUS' almost_equals calls 0 is level).

    Parameters
    ----------
    sz, vz : numpy.ndarray
        Relative altitude (m) and vertical speed (m/s), own - intruder.
    th : WCVThresholds
        The volume.

    Returns
    -------
    numpy.ndarray
        bool: the vertical condition of a violation holds now.
    """
    moving = ~ulps.almost_equals(vz, 0.0)
    tcoa = _safe_div(-sz, vz, np.inf)
    return (np.abs(sz) <= th.zthr) | (moving & (sz * vz <= 0) & (tcoa <= th.tcoa))


def violation(s, v, th: WCVThresholds):
    """3-D well-clear violation now: the horizontal (WCV_TAUMOD) and the vertical (WCV_TCOA) volume.

    Parameters
    ----------
    s : tuple of numpy.ndarray
        Relative position ``(sx, sy, sz)`` = own - intruder, m; equally shaped arrays, one element
        per (pair, time) row.
    v : tuple of numpy.ndarray
        Relative velocity ``(vx, vy, vz)`` = own - intruder, m/s, shaped as ``s``.
    th : WCVThresholds
        The volume (DTHR, ZTHR, TTHR, TCOA).

    Returns
    -------
    numpy.ndarray of bool
        True where the pair is inside the volume now.
    """
    return horizontal_violation(s[0], s[1], v[0], v[1], th) & vertical_violation(s[2], v[2], th)


def _theta_d_exit(sx, sy, vx, vy, d):
    """Exit time from the horizontal disc of radius d (DAIDALUS Theta_D, eps=+1)."""
    vv = vx * vx + vy * vy
    sdotv = sx * vx + sy * vy
    cross = sx * vy - sy * vx
    delta = d * d * vv - cross * cross
    root = np.sqrt(np.maximum(delta, 0.0))
    return np.where(delta >= 0, _safe_div(-sdotv + root, vv, np.nan), np.nan)


def horizontal_interval(T, sx, sy, vx, vy, th: WCVThresholds):
    """Horizontal loss interval within [0, T] (T may be an array).

    Returns (time_in, time_out); an empty interval has time_in = T, time_out = 0
    (DAIDALUS' convention), to be tested with :func:`is_conflict`.

    Parameters
    ----------
    T : float or numpy.ndarray
        The end of the interval searched (s).
    sx, sy, vx, vy : numpy.ndarray
        Horizontal relative position (m) and velocity (m/s), own - intruder, one element per row.
    th : WCVThresholds
        The volume.

    Returns
    -------
    tuple of numpy.ndarray
        (time_in, time_out) (s) of the horizontal loss within [0, T].
    """
    T = np.broadcast_to(np.asarray(T, dtype=float), np.shape(sx))
    sqs = sx * sx + sy * sy
    sdotv = sx * vx + sy * vy
    sq_d = th.dthr * th.dthr
    a = vx * vx + vy * vy
    b = 2.0 * sdotv + th.tthr * a
    c = sqs + th.tthr * sdotv - sq_d
    t_exit = _theta_d_exit(sx, sy, vx, vy, th.dthr)

    time_in = T.copy()
    time_out = np.zeros_like(T)

    static_inside = ulps.almost_equals(a, 0.0) & (sqs <= sq_d)
    inside_now = ~static_inside & (sqs <= sq_d)
    discr = b * b - 4.0 * a * c
    approaching = ~static_inside & ~inside_now & (sdotv < 0) & (discr >= 0)
    t_entry = _safe_div(-b - np.sqrt(np.maximum(discr, 0.0)), 2.0 * a, np.inf)
    cross = sx * vy - sy * vx
    hmd_ok = (sq_d * a - cross * cross) >= 0
    entering = approaching & hmd_ok & (t_entry <= T)

    time_in = np.where(static_inside | inside_now, 0.0, time_in)
    time_out = np.where(static_inside, T, time_out)
    time_out = np.where(inside_now, np.minimum(T, t_exit), time_out)
    time_in = np.where(entering, np.maximum(0.0, t_entry), time_in)
    time_out = np.where(entering, np.minimum(T, t_exit), time_out)
    return time_in, time_out


def vertical_interval(B, T, sz, vz, th: WCVThresholds):
    """Vertical loss interval within [B, T]; empty is (T, B).

    Parameters
    ----------
    B, T : float or numpy.ndarray
        The interval searched (s).
    sz, vz : numpy.ndarray
        Relative altitude (m) and vertical speed (m/s), own - intruder.
    th : WCVThresholds
        The volume.

    Returns
    -------
    tuple of numpy.ndarray
        (time_in, time_out, conflict): the vertical loss interval (s) and whether it is non-empty.
    """
    shape = np.shape(sz)
    B = np.broadcast_to(np.asarray(B, dtype=float), shape)
    T = np.broadcast_to(np.asarray(T, dtype=float), shape)
    level = ulps.almost_equals(vz, 0.0)
    level_inside = level & (np.abs(sz) <= th.zthr)
    act_h = np.maximum(th.zthr, np.abs(vz) * th.tcoa)
    sign = np.where(vz >= 0, 1.0, -1.0)
    vz_safe = np.where(level, 1.0, vz)
    t_entry = (-sign * act_h - sz) / vz_safe
    t_exit = (sign * th.zthr - sz) / vz_safe
    moving_hit = ~level & ~((T < t_entry) | (t_exit < B))

    time_in = np.where(level_inside, B, T)
    time_out = np.where(level_inside, T, B)
    time_in = np.where(moving_hit, np.maximum(B, t_entry), time_in)
    time_out = np.where(moving_hit, np.minimum(T, t_exit), time_out)
    return time_in, time_out


def loss_interval(s, v, th: WCVThresholds, T, B=0.0):
    """3-D loss-of-well-clear interval within [B, T] (DAIDALUS WCV_interval), straight-line flight:
    :func:`loss_interval_numpy`'s results bit for bit, one compiled loop over the rows
    (:func:`models.air.wellclear.kernels.loss_intervals`) instead of some forty array passes.

    Parameters
    ----------
    s, v, th, T, B
        As :func:`loss_interval_numpy`.

    Returns
    -------
    time_in, time_out, conflict : numpy.ndarray
        As :func:`loss_interval_numpy`, bit for bit.
    """
    shape = np.broadcast_shapes(*(np.shape(x) for x in (*s, *v)), np.shape(T), np.shape(B))
    rows = [np.ascontiguousarray(np.broadcast_to(np.asarray(x, dtype=float), shape)).ravel() for x in (*s, *v, B, T)]
    t_in, t_out, conflict = kernels.loss_intervals(
        *rows[:6], float(th.dthr), float(th.zthr), float(th.tthr), float(th.tcoa), rows[6], rows[7]
    )
    return t_in.reshape(shape), t_out.reshape(shape), conflict.reshape(shape)


def loss_interval_numpy(s, v, th: WCVThresholds, T, B=0.0):
    """3-D loss-of-well-clear interval within [B, T] (DAIDALUS WCV_interval), straight-line flight:
    the vectorised reference of :func:`loss_interval`.

    Parameters
    ----------
    s, v : tuple of numpy.ndarray
        Relative position (m) and velocity (m/s), own - intruder, as in :func:`violation`.
    th : WCVThresholds
        The volume.
    T : float or numpy.ndarray
        End of the search window, s from now (the lookahead or an alerting time).
    B : float or numpy.ndarray, optional
        Start of the window, s from now (default 0).

    Returns
    -------
    time_in, time_out : numpy.ndarray
        Entry and exit times of the loss, s from now (``T`` / ``B`` where there is none).
    conflict : numpy.ndarray of bool
        DAIDALUS' ``LossData`` test: ``time_in < time_out`` and the two not almost equal.
    """
    sx, sy, sz = s
    vx, vy, vz = v
    shape = np.shape(sx)
    T = np.broadcast_to(np.asarray(T, dtype=float), shape)
    B = np.broadcast_to(np.asarray(B, dtype=float), shape)
    v_in, v_out = vertical_interval(B, T, sz, vz, th)
    v_empty = v_in > v_out
    lo = np.where(v_empty, 0.0, v_in)
    stx = sx + lo * vx
    sty = sy + lo * vy

    # vertical interval reduced to a point: test the horizontal volume there
    point = ~v_empty & ulps.almost_equals(v_in, v_out)
    point_hit = point & horizontal_violation(stx, sty, vx, vy, th)

    h_in, h_out = horizontal_interval(np.where(v_empty, 0.0, v_out - v_in), stx, sty, vx, vy, th)
    time_in = np.where(v_empty, T, h_in + lo)
    time_out = np.where(v_empty, B, h_out + lo)
    time_in = np.where(point, np.where(point_hit, v_in, T), time_in)
    time_out = np.where(point, np.where(point_hit, v_out, B), time_out)
    conflict = (time_in < time_out) & ~ulps.almost_equals(time_in, time_out)
    return time_in, time_out, conflict


# --------------------------------------------------------------------------
# per-pair alerting


@dataclass(frozen=True)
class LevelResult:
    conflict: np.ndarray  # loss predicted within [0, lookahead]
    time_in: np.ndarray  # s, inf when no conflict
    time_out: np.ndarray  # s, -inf when no conflict
    violation_now: np.ndarray
    alerting: np.ndarray  # level condition met (violation now or loss before alerting time)


def evaluate_level(s, v, th: WCVThresholds, lookahead: float) -> LevelResult:
    """One level's detector output over the lookahead and its alert condition.

    Parameters
    ----------
    s, v : tuple of numpy.ndarray
        Relative position (m) and velocity (m/s), own - intruder, per row.
    th : WCVThresholds
        The level's volume and alerting time.
    lookahead : float
        The detector's lookahead (s).

    Returns
    -------
    LevelResult
        The predicted loss within the lookahead (its interval: inf / -inf without one), the
        violation now, and the alert condition: a violation now or a loss before the alerting time.
    """
    t_in, t_out, conflict = loss_interval(s, v, th, lookahead)
    viol, alerting = _alert_condition(s, v, th, lookahead)
    return LevelResult(
        conflict=conflict,
        time_in=np.where(conflict, t_in, np.inf),
        time_out=np.where(conflict, t_out, -np.inf),
        violation_now=viol,
        alerting=alerting,
    )


def _alert_condition(s, v, th: WCVThresholds, lookahead: float):
    """(violated now, alerting): a level alerts when its volume is violated now or entered within
    min(lookahead, its alerting time)."""
    viol = violation(s, v, th)
    _, _, alert_conflict = loss_interval(s, v, th, min(lookahead, th.alerting_time))
    return viol, viol | alert_conflict


def alert_levels(levels: list[LevelResult]) -> np.ndarray:
    """Most severe level whose alert condition holds (0 = none).

    Parameters
    ----------
    levels : list of LevelResult
        The alerter's levels, least severe first.

    Returns
    -------
    numpy.ndarray
        int8 per row: the 1-based index of the most severe alerting level, 0 without one.
    """
    level = np.zeros(levels[0].alerting.shape, dtype=np.int8)
    for k, res in enumerate(levels, start=1):  # increasing severity: later wins
        level = np.where(res.alerting, np.int8(k), level)
    return level


def well_clear_score(alert_level, lowc):
    """Thesis' WCS: the alert level, 4 when the corrective volume is violated now.

    Parameters
    ----------
    alert_level : numpy.ndarray
        The alert level per row (0-3).
    lowc : numpy.ndarray
        bool: the corrective volume violated now.

    Returns
    -------
    numpy.ndarray
        int8 per row: the Well Clear Score, 0-4.
    """
    return np.where(lowc, np.int8(4), np.asarray(alert_level, dtype=np.int8))


@dataclass(frozen=True)
class PairMetrics:
    """Geometry reported beside the alerts (DAIDALUS' output columns, SI)."""

    hsep: np.ndarray
    vsep: np.ndarray
    hclosure: np.ndarray  # |v_h|
    vclosure: np.ndarray  # |v_z|
    tcpa: np.ndarray  # max(0, t_cpa)
    dcpa: np.ndarray  # range at t_cpa (current range when diverging)
    hmd_lookahead: np.ndarray  # range at min(t_cpa, lookahead), current when diverging
    vmd_lookahead: np.ndarray
    tcoa: np.ndarray  # NaN when not closing vertically
    taumod: np.ndarray  # NaN when not converging or inside DTHR


def pair_metrics(s, v, lookahead: float, dthr: float) -> PairMetrics:
    """The geometry DAIDALUS reports beside its alerts.

    Parameters
    ----------
    s, v : tuple of numpy.ndarray
        Relative position (m) and velocity (m/s), own - intruder, per row.
    lookahead : float
        The lookahead the miss distances are taken within (s).
    dthr : float
        The DTHR of the modified tau (m).

    Returns
    -------
    PairMetrics
        Separations, closure rates, t_cpa (>= 0), the range at t_cpa and at min(t_cpa, lookahead),
        the vertical miss within the lookahead, the time to co-altitude and the modified tau (NaN
        where undefined).
    """
    sx, sy, sz = s
    vx, vy, vz = v
    hsep = np.hypot(sx, sy)
    t = horizontal_tcpa(sx, sy, vx, vy)
    converging = t > 0
    tc = np.maximum(t, 0.0)
    dcpa = np.where(converging, np.hypot(sx + t * vx, sy + t * vy), hsep)
    tl = np.minimum(tc, lookahead)
    hmd_la = np.where(converging, np.hypot(sx + tl * vx, sy + tl * vy), hsep)
    closing_v = (sz * vz < 0) & ~ulps.almost_equals(vz, 0.0)
    tcoa = np.where(closing_v, _safe_div(-sz, vz, np.nan), np.nan)
    tcoa = np.where(tcoa >= 0, tcoa, np.nan)
    tv = np.where(closing_v, np.minimum(np.nan_to_num(tcoa, nan=0.0), lookahead), 0.0)
    vmd_la = np.abs(sz + tv * vz)
    sdotv = sx * vx + sy * vy
    tm = np.where((sdotv < 0) & (hsep > dthr), _safe_div(dthr * dthr - hsep * hsep, sdotv, np.nan), np.nan)
    return PairMetrics(
        hsep=hsep,
        vsep=np.abs(sz),
        hclosure=np.hypot(vx, vy),
        vclosure=np.abs(vz),
        tcpa=tc,
        dcpa=dcpa,
        hmd_lookahead=hmd_la,
        vmd_lookahead=vmd_la,
        tcoa=tcoa,
        taumod=tm,
    )


@dataclass(frozen=True)
class DWCResult:
    levels: list[LevelResult]
    alert_level: np.ndarray
    wcv_violation: np.ndarray  # corrective volume violated now (LoWC)
    time_to_corrective: np.ndarray
    wcs: np.ndarray
    metrics: PairMetrics


def evaluate(s, v, alerter: Alerter) -> DWCResult:
    """DO-365 DAA Well Clear of every row: each level's loss interval, the alert level and the WCS.

    Parameters
    ----------
    s, v : tuple of array_like
        Relative position (m) and velocity (m/s), own - intruder, per (pair, time) row, as in
        :func:`violation`.
    alerter : Alerter
        The alert levels (index 0 = level 1), the lookahead and the corrective level.

    Returns
    -------
    DWCResult
        ``alert_level`` (0 = none, the most severe level whose alert condition holds),
        ``wcv_violation`` (the corrective volume violated now: a loss of well clear), ``wcs`` (the
        thesis' Well Clear Score: the alert level, 4 at LoWC), ``time_to_corrective`` (s, 0 at LoWC,
        inf without a predicted loss), each level's :class:`LevelResult` and the pair metrics.
    """
    s = tuple(np.asarray(c, dtype=float) for c in s)
    v = tuple(np.asarray(c, dtype=float) for c in v)
    levels = [evaluate_level(s, v, th, alerter.lookahead) for th in alerter.levels]
    level = alert_levels(levels)
    corr = levels[alerter.corrective_level - 1]
    lowc = corr.violation_now
    ttc = np.where(lowc, 0.0, corr.time_in)
    return DWCResult(
        levels=levels,
        alert_level=level,
        wcv_violation=lowc,
        time_to_corrective=ttc,
        wcs=well_clear_score(level, lowc),
        metrics=pair_metrics(s, v, alerter.lookahead, alerter.corrective.dthr),
    )


@dataclass(frozen=True)
class AlertResult:
    alert_level: np.ndarray
    wcv_violation: np.ndarray  # corrective volume violated now (LoWC)
    wcs: np.ndarray


def alert_horizon(alerter: Alerter) -> float:
    """The longest time ahead an alert looks: a pair whose every level's volume stays unentered for
    this long raises no alert (each level alerts on a loss within min(lookahead, its alerting time)).

    Parameters
    ----------
    alerter : Alerter
        The alert levels and the lookahead.

    Returns
    -------
    float
        max over the levels of min(lookahead, alerting time) (s).
    """
    return max(min(alerter.lookahead, th.alerting_time) for th in alerter.levels)


def alerts(s, v, alerter: Alerter) -> AlertResult:
    """The alert level, the LoWC and the WCS of :func:`evaluate`, bit for bit, without what only its other
    fields need (each level's loss over the whole lookahead, the pair metrics): a level alerts when its
    volume is violated now or entered within min(lookahead, its alerting time).

    Parameters
    ----------
    s, v : tuple of array_like
        Relative position (m) and velocity (m/s), own - intruder, as in :func:`evaluate`.
    alerter : Alerter
        As in :func:`evaluate`.

    Returns
    -------
    AlertResult
        ``alert_level``, ``wcv_violation`` and ``wcs`` as :func:`evaluate` gives them.
    """
    s = tuple(np.asarray(c, dtype=float) for c in s)
    v = tuple(np.asarray(c, dtype=float) for c in v)
    level = np.zeros(np.broadcast_shapes(*(c.shape for c in (*s, *v))), dtype=np.int8)
    lowc = None
    for k, th in enumerate(alerter.levels, start=1):  # increasing severity: later wins
        viol, alerting = _alert_condition(s, v, th, alerter.lookahead)
        level[alerting] = k
        if k == alerter.corrective_level:
            lowc = viol
    return AlertResult(alert_level=level, wcv_violation=lowc, wcs=well_clear_score(level, lowc))


def evaluate_states(own: np.ndarray, intr: np.ndarray, alerter: Alerter) -> DWCResult:
    """:func:`evaluate` of rows of absolute states.

    Parameters
    ----------
    own, intr : numpy.ndarray, shape (n, 6)
        Ownship and intruder states per row: position x, y, z (m) and velocity vx, vy, vz (m/s).
    alerter : Alerter
        As in :func:`evaluate`.

    Returns
    -------
    DWCResult
        :func:`evaluate` of the relative states ``own - intr``.
    """
    s = tuple(own[:, k] - intr[:, k] for k in range(3))
    v = tuple(own[:, k] - intr[:, k] for k in range(3, 6))
    return evaluate(s, v, alerter)
