"""TCAS II: sensitivity levels, TA/RA threat detection and RA selection.

Threat detection follows NASA DAIDALUS ``TCAS3D`` (TCAS II v7.1 thresholds,
thesis Table 2): with the ownship sensitivity level SL chosen by altitude,

* horizontal: range <= DMOD, or closing with modified tau
  (DMOD^2 - r^2)/(s.v) <= TAU;
* vertical: |dz| <= ZTHR, or closing with time to co-altitude -dz/vz <= TCOA
  (TCOA = TAU);
* RA only, the horizontal miss-distance filter: the projected horizontal miss
  distance is <= HMD and the HMD disc is not yet left.

A TA (level 1) uses the TA thresholds, an RA (level 2) the RA thresholds.

RA selection is this project's implementation of the TCAS II v7.1 logic as
described in FAA, "Introduction to TCAS II Version 7.1" (2011), pp. 24-33
(no open RA code exists):

* sense: project a climb and a descent at the RA rate (1500 fpm, reached
  with 0.25 g after a 5 s pilot delay) to the horizontal CPA (tau) against the
  intruder's straight-line altitude; prefer the non-crossing sense when it
  reaches ALIM, otherwise the sense with the larger separation; descend is
  inhibited below 1100 ft;
* strength: the weakest RA of the sense whose projected separation meets
  ALIM, from "do not descend/climb more than 2000/1000/500/0 fpm" (preventive
  when the current rate already complies) to the 1500 fpm climb/descend;
* strengthening (increase 2500 fpm) and one sense reversal, both with a
  2.5 s delay and 0.35 g, when the projected separation of the active RA
  falls below ALIM (the intruder does not follow or manoeuvres against it);
* the RA ends when the RA volume is no longer violated.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from models import units as u


@dataclass(frozen=True)
class SensitivityLevel:
    """One row of the TCAS II threshold table (SI)."""

    sl: int
    alt_max: float  # the level holds for altitude <= alt_max (m); inf for the last
    tau_ta: float
    dmod_ta: float
    zthr_ta: float
    tau_ra: float  # 0 = no RA at this level
    dmod_ra: float
    zthr_ra: float
    alim: float
    hmd_ra: float


@dataclass(frozen=True)
class TCASTable:
    levels: tuple[SensitivityLevel, ...]
    hmd_filter: bool  # the RA horizontal miss-distance filter (DAIDALUS TCAS3D)

    def level_of(self, alt):
        """Index into ``levels`` for each altitude (first level with alt <= alt_max)."""
        bounds = np.array([lv.alt_max for lv in self.levels])
        return np.minimum(np.searchsorted(bounds, np.asarray(alt, dtype=float), side="left"), len(bounds) - 1)

    def column(self, name, idx):
        return np.array([getattr(lv, name) for lv in self.levels])[idx]


def _tau_mod(dmod, sx, sy, vx, vy):
    sdotv = sx * vx + sy * vy
    with np.errstate(divide="ignore", invalid="ignore"):
        tm = (dmod * dmod - (sx * sx + sy * sy)) / sdotv
    return np.where(np.abs(sdotv) < 1e-12, 0.0, tm)


def horizontal_ra(dmod, tau, sx, sy, vx, vy):
    """Range within DMOD, or converging with modified tau <= TAU (DAIDALUS TCAS2D).

    Parameters
    ----------
    dmod : float or numpy.ndarray
        The distance modification DMOD (m).
    tau : float or numpy.ndarray
        The time threshold TAU (s).
    sx, sy, vx, vy : numpy.ndarray
        Horizontal relative position (m) and velocity (m/s), own - intruder.

    Returns
    -------
    numpy.ndarray
        bool: the horizontal condition of a TA or RA holds.
    """
    r = np.hypot(sx, sy)
    converging = sx * vx + sy * vy < 0
    return (r <= dmod) | (converging & (_tau_mod(dmod, sx, sy, vx, vy) <= tau))


def vertical_ra(zthr, tcoa, sz, vz):
    """|dz| <= ZTHR or closing with time to co-altitude in [0, TCOA].

    Parameters
    ----------
    zthr : float or numpy.ndarray
        The altitude threshold ZTHR (m).
    tcoa : float or numpy.ndarray
        The time threshold to co-altitude (s).
    sz, vz : numpy.ndarray
        Relative altitude (m) and vertical speed (m/s), own - intruder.

    Returns
    -------
    numpy.ndarray
        bool: the vertical condition holds.
    """
    moving = np.abs(vz) > 1e-12
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(moving, -sz / np.where(moving, vz, 1.0), np.inf)
    return (np.abs(sz) <= zthr) | (moving & (t >= 0) & (t <= tcoa))


def hmd_filter(hmd, sx, sy, vx, vy):
    """Projected horizontal miss distance <= HMD and the HMD disc not yet exited.

    Parameters
    ----------
    hmd : float or numpy.ndarray
        The horizontal miss distance filter's radius (m).
    sx, sy, vx, vy : numpy.ndarray
        Horizontal relative position (m) and velocity (m/s), own - intruder.

    Returns
    -------
    numpy.ndarray
        bool: the straight-line relative track passes within ``hmd`` and has not left that disc yet
        (without relative motion: inside the disc now).
    """
    vv = vx * vx + vy * vy
    static = vv < 1e-12
    delta = hmd * hmd * vv - (sx * vy - sy * vx) ** 2
    with np.errstate(divide="ignore", invalid="ignore"):
        exit_t = (-(sx * vx + sy * vy) + np.sqrt(np.maximum(delta, 0.0))) / np.where(static, 1.0, vv)
    return np.where(static, sx * sx + sy * sy <= hmd * hmd, (delta >= 0) & (exit_t >= 0))


@dataclass(frozen=True)
class ThreatResult:
    level: np.ndarray  # 0 none, 1 TA, 2 RA
    ta: np.ndarray
    ra: np.ndarray
    sl: np.ndarray  # sensitivity level number


def threats(own_alt, s, v, table: TCASTable) -> ThreatResult:
    """TA/RA detection now for relative states s = own - intruder, v likewise (arrays).

    Parameters
    ----------
    own_alt : numpy.ndarray
        The ownship's altitude (m), which picks the sensitivity level of ``table``.
    s, v : tuple of numpy.ndarray
        Relative position (m) and velocity (m/s), own - intruder.
    table : TCASTable
        The sensitivity levels and their TA and RA thresholds (SI).

    Returns
    -------
    ThreatResult
        The threat level (0 none, 1 TA, 2 RA), the TA and RA flags and the sensitivity level.
    """
    sx, sy, sz = s
    vx, vy, vz = v
    idx = table.level_of(own_alt)
    col = lambda n: table.column(n, idx)  # noqa: E731
    ta = horizontal_ra(col("dmod_ta"), col("tau_ta"), sx, sy, vx, vy) & vertical_ra(
        col("zthr_ta"), col("tau_ta"), sz, vz
    )
    ra_ok = col("tau_ra") > 0
    ra = (
        ra_ok
        & horizontal_ra(col("dmod_ra"), col("tau_ra"), sx, sy, vx, vy)
        & vertical_ra(col("zthr_ra"), col("tau_ra"), sz, vz)
    )
    if table.hmd_filter:
        ra &= hmd_filter(col("hmd_ra"), sx, sy, vx, vy)
    level = np.where(ra, 2, np.where(ta, 1, 0)).astype(np.int8)
    return ThreatResult(level=level, ta=ta, ra=ra, sl=col("sl"))


# --------------------------------------------------------------------------
# RA selection


@dataclass(frozen=True)
class RALogic:
    """Pilot-response model and RA rates (SI; built by ``config.resolvers.models.ra_logic_of``)."""

    ra_rate: float  # m/s, initial climb / descend RA
    increase_rate: float  # m/s, strengthened RA
    limits: tuple  # m/s, preventive vertical-speed limits, weakest first (negative: descent limits)
    delay_initial: float  # s, pilot response to the first RA
    delay_change: float  # s, to a strengthening or reversal
    accel_initial: float  # m/s^2
    accel_change: float  # m/s^2
    descend_inhibit_alt: float  # m, no descend RA below
    max_reversals: int


@dataclass(frozen=True)
class Advisory:
    """An RA as issued: sense +1 climb / -1 descend; the ownship must keep
    ``sense * vs >= sense * vs_limit``; ``target_vs`` is the rate the pilot flies."""

    sense: int
    vs_limit: float  # m/s, signed
    target_vs: float  # m/s
    kind: str  # e.g. Climb, Descend, Do Not Descend 500, Increase Climb, Reversal Descend
    corrective: bool
    crossing: bool
    issued_at: float
    delay: float
    accel: float
    separation: float  # projected vertical separation at CPA, m

    def label(self) -> str:
        return self.kind


def time_to_cpa(s, v) -> float:
    """Horizontal time to closest approach (0 when diverging).

    Parameters
    ----------
    s, v : sequence of float
        Relative position (m) and velocity (m/s), own - intruder; x and y are read.

    Returns
    -------
    float
        -(s . v) / |v|^2 (s), at least 0; 0 without relative motion.
    """
    vv = v[0] ** 2 + v[1] ** 2
    if vv < 1e-12:
        return 0.0
    return max(0.0, -(s[0] * v[0] + s[1] * v[1]) / vv)


def _own_alt_at(z0, vz0, target, delay, accel, t):
    """Own altitude at t: vz0 for ``delay`` s, then accelerate at ``accel`` towards ``target`` and hold."""
    t = max(t, 0.0)
    if t <= delay:
        return z0 + vz0 * t
    z = z0 + vz0 * delay
    dv = target - vz0
    if abs(dv) < 1e-12:
        return z + vz0 * (t - delay)
    ta = abs(dv) / accel
    a = np.sign(dv) * accel
    tt = t - delay
    if tt <= ta:
        return z + vz0 * tt + 0.5 * a * tt * tt
    return z + vz0 * ta + 0.5 * a * ta * ta + target * (tt - ta)


def projected_separation(own_z, own_vz, intr_z, intr_vz, target_vs, tcpa, delay, accel) -> float:
    """Signed own-minus-intruder altitude at the horizontal CPA.

    Parameters
    ----------
    own_z, own_vz : float
        The ownship's altitude (m) and vertical speed (m/s) now.
    intr_z, intr_vz : float
        The intruder's, flown straight.
    target_vs : float
        The vertical speed the ownship's RA asks for (m/s).
    tcpa : float
        Time to the horizontal CPA (s).
    delay, accel : float
        The pilot's delay (s) and the acceleration (m/s^2) towards ``target_vs``.

    Returns
    -------
    float
        The ownship's altitude at ``tcpa`` (after the delay and the acceleration) less the intruder's (m).
    """
    return _own_alt_at(own_z, own_vz, target_vs, delay, accel, tcpa) - (intr_z + intr_vz * tcpa)


def _candidates(sense: int, own_vz: float, logic: RALogic, strengthen: bool):
    """(limit, target, kind, corrective) from weakest to strongest for one sense.

    Initial RAs: the preventive vertical-speed limits (corrective "Reduce
    Descent/Climb" when the current rate breaks them, to 0 fpm: level off),
    then the RA rate; a strengthening RA is the increased rate.  Names as the
    thesis' Table 3 (FAA TCAS II v7.1).
    """
    word = "Climb" if sense > 0 else "Descend"
    other = "Descend" if sense > 0 else "Climb"
    if strengthen:
        return [(sense * logic.increase_rate, sense * logic.increase_rate, f"Increase {word}", True)]
    out = []
    for lim in logic.limits:
        limit = sense * lim
        fpm = f"{abs(lim) / u.FPM:.0f} fpm"
        if sense * own_vz >= sense * limit:
            out.append((limit, own_vz, f"Do Not {other} > {fpm}" if lim else f"Do Not {other}", False))
        else:
            reduce = f"Reduce {'Descent' if sense > 0 else 'Climb'}"
            out.append((limit, limit, f"{reduce} to {fpm}" if lim else reduce, True))
    rate = sense * logic.ra_rate
    if sense * own_vz >= logic.ra_rate:
        out.append((rate, own_vz, f"Maintain {word}", False))
    else:
        out.append((rate, rate, word, True))
    return out


def ra_types(logic: RALogic):
    """Every RA the logic can issue (thesis Table 3): kind, sense, limit, corrective, delay, acceleration.

    Parameters
    ----------
    logic : RALogic
        The RA selection logic (its vertical-speed limits, delays and accelerations, SI).

    Returns
    -------
    list of dict
        One row per RA: ``ra``, ``sense`` (up / down), ``vs_limit_fpm``, ``corrective``,
        ``pilot_delay_s`` and ``accel_g``.
    """
    rows = []
    for sense in (1, -1):
        for strengthen, delay, acc in (
            (False, logic.delay_initial, logic.accel_initial),
            (True, logic.delay_change, logic.accel_change),
        ):
            for own_vz in (-sense * 3000 * u.FPM, sense * 3000 * u.FPM) if not strengthen else (0.0,):
                for limit, target, kind, corr in _candidates(sense, own_vz, logic, strengthen):
                    rows.append(
                        {
                            "ra": kind,
                            "sense": "up" if sense > 0 else "down",
                            "vs_limit_fpm": limit / u.FPM,
                            "corrective": corr,
                            "pilot_delay_s": delay,
                            "accel_g": acc / u.G0,
                        }
                    )
        rows.append(
            {
                "ra": f"Reversal {'Climb' if sense > 0 else 'Descend'}",
                "sense": "up" if sense > 0 else "down",
                "vs_limit_fpm": sense * logic.ra_rate / u.FPM,
                "corrective": True,
                "pilot_delay_s": logic.delay_change,
                "accel_g": logic.accel_change / u.G0,
            }
        )
    seen, out = set(), []
    for r in rows:
        if r["ra"] not in seen:
            seen.add(r["ra"])
            out.append(r)
    return out


def select_ra(
    own, intr, now: float, logic: RALogic, alim: float, current: Advisory | None = None, reversals: int = 0
) -> Advisory | None:
    """The RA to fly now given the active one (None = new RA).

    ``own``/``intr`` are (x, y, z, vx, vy, vz) SI.  A new RA picks sense and
    the weakest sufficient strength; an active one is kept while its projected
    separation meets ALIM, else strengthened, else reversed (up to
    ``logic.max_reversals``).

    Parameters
    ----------
    own, intr : array_like
        (x, y, z, vx, vy, vz) of the ownship and the intruder (m, m/s).
    now : float
        The time (s).
    logic : RALogic
        The RA selection logic.
    alim : float
        The altitude limit ALIM of the sensitivity level (m).
    current : Advisory, optional
        The active RA; None: a new one is selected.
    reversals : int
        Reversals already flown.

    Returns
    -------
    Advisory or None
        The RA to fly: its sense, vertical-speed limit, the target vertical speed the pilot flies,
        its kind, whether it is corrective or crossing, and when it was issued; None when none is.
    """
    own = np.asarray(own, dtype=float)
    intr = np.asarray(intr, dtype=float)
    s = own[:3] - intr[:3]
    v = own[3:] - intr[3:]
    tcpa = time_to_cpa(s, v)
    z, vz, zi, vzi = own[2], own[5], intr[2], intr[5]

    def sep(target, delay, accel):
        return projected_separation(z, vz, zi, vzi, target, tcpa, delay, accel)

    def evaluate(sense, delay, accel, strengthen, reversal=False):
        best = None
        cands = _candidates(sense, vz, logic, strengthen)
        if reversal:  # a reversal is always the corrective RA rate of the new sense
            rate = sense * logic.ra_rate
            cands = [(rate, rate, f"Reversal {'Climb' if sense > 0 else 'Descend'}", True)]
        for limit, target, kind, corr in cands:
            d = sense * sep(target, delay, accel)
            adv = Advisory(sense, limit, target, kind, corr, _crosses(sense, z, zi, vzi, tcpa), now, delay, accel, d)
            if d >= alim:
                return adv, True
            best = adv if best is None or d > best.separation else best
        return best, False

    if current is None:
        allowed = [1, -1] if z > logic.descend_inhibit_alt else [1]
        results = {sn: evaluate(sn, logic.delay_initial, logic.accel_initial, False) for sn in allowed}
        non_crossing = 1 if z >= zi else -1
        if non_crossing in results and results[non_crossing][1]:
            return results[non_crossing][0]
        ok = [sn for sn in allowed if results[sn][1]]
        if ok:
            return results[ok[0]][0]
        return max((results[sn][0] for sn in allowed), key=lambda a: a.separation)
    # active RA: still sufficient?
    follow_delay = max(0.0, current.delay - (now - current.issued_at))
    d_now = current.sense * sep(current.target_vs, follow_delay, current.accel)
    if d_now >= alim:
        return replace(current, separation=d_now)
    stronger, ok = evaluate(current.sense, logic.delay_change, logic.accel_change, True)
    if ok or reversals >= logic.max_reversals:
        return stronger if stronger.separation > d_now else replace(current, separation=d_now)
    rev, rev_ok = evaluate(-current.sense, logic.delay_change, logic.accel_change, False, reversal=True)
    if rev_ok and (z > logic.descend_inhibit_alt or rev.sense > 0):
        return rev
    return stronger if stronger.separation > d_now else replace(current, separation=d_now)


def _crosses(sense, z, zi, vzi, tcpa) -> bool:
    """A climb from below (descend from above) the intruder's CPA altitude crosses it."""
    zi_cpa = zi + vzi * tcpa
    return bool((sense > 0 and z < zi_cpa) or (sense < 0 and z > zi_cpa))


@dataclass
class RATracker:
    """Per-encounter RA state over time: issue, keep, strengthen, reverse, clear."""

    logic: RALogic
    table: TCASTable
    active: Advisory | None = None
    reversals: int = 0
    history: list = field(default_factory=list)

    def update(self, t: float, own, intr) -> Advisory | None:
        own = np.asarray(own, dtype=float)
        intr = np.asarray(intr, dtype=float)
        s = tuple(np.array([own[k] - intr[k]]) for k in range(3))
        v = tuple(np.array([own[k + 3] - intr[k + 3]]) for k in range(3))
        res = threats(np.array([own[2]]), s, v, self.table)
        if not bool(res.ra[0]):
            self.active = None
            self.history.append((t, None))
            return None
        alim = float(self.table.column("alim", self.table.level_of(own[2])))
        new = select_ra(own, intr, t, self.logic, alim, self.active, self.reversals)
        if self.active is not None and new.sense != self.active.sense:
            self.reversals += 1
        self.active = new
        self.history.append((t, new))
        return new


def advisories(own: np.ndarray, intr: np.ndarray, time: np.ndarray, table: TCASTable, logic: RALogic):
    """The threat levels of independent (ownship, intruder) rows and the RA each would get as a new one.

    Parameters
    ----------
    own, intr : numpy.ndarray, shape (n, 6)
        Ownship and intruder states per row: x, y, z (m), vx, vy, vz (m/s).
    time : numpy.ndarray, shape (n,)
        Each row's time (s).
    table, logic : TCASTable, RALogic
        The sensitivity-level table and the RA selection logic.

    Returns
    -------
    ThreatResult, list of Advisory or None
        :func:`threats` of the rows, and per row the RA :func:`select_ra` issues at the row's
        ALIM (None where the row is no RA threat).
    """
    s = tuple(own[:, k] - intr[:, k] for k in range(3))
    v = tuple(own[:, k + 3] - intr[:, k + 3] for k in range(3))
    res = threats(own[:, 2], s, v, table)
    out = []
    for i in range(len(own)):
        if res.ra[i]:
            alim = float(table.column("alim", table.level_of(own[i, 2])))
            out.append(select_ra(own[i], intr[i], float(time[i]), logic, alim))
        else:
            out.append(None)
    return res, out
