"""Reader of DAIDALUS ``.daa`` encounter files, and :func:`read_encounters` for either format (a
pairs CSV: :mod:`formats.pairs_csv`).  Both give a :class:`formats.encounters.Encounters` table.

* ``.daa``: a header of column names, a units line, then one line per
  aircraft per time; the first aircraft at each time is the ownship.  Lat/lon
  files are projected per time step onto the tangent plane at the ownship
  (:class:`models.geo.TangentPlane`); Euclidean files (sx, sy, sz) are used as
  they are.  Velocities come as trk/gs/vs or vx/vy/vz.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from config.checks import PLAUSIBLE, implausible, plausible_range
from config.errors import InputError
from formats.encounters import Encounters, alerter_column
from formats.pairs_csv import read_pairs_csv
from models import units as u
from models.air.wellclear import uncertainty as sensor_uncertainty
from models.geo import TangentPlane, track_and_speed

# DAIDALUS' unit names and spellings (its Units table) for what a .daa column can hold, to SI
_UNIT = {
    "deg": 1.0,
    "degree": 1.0,
    "rad": 1.0,
    "radian": 1.0,  # angles handled separately
    "ft": u.FT,
    "foot": u.FT,
    "m": 1.0,
    "meter": 1.0,
    "metre": 1.0,
    "nmi": u.NMI,
    "nm": u.NMI,
    "km": 1000.0,
    "mi": 1609.344,
    "mile": 1609.344,
    "knot": u.KT,
    "knots": u.KT,
    "kn": u.KT,
    "kts": u.KT,
    "kt": u.KT,
    "m/s": 1.0,
    "fpm": u.FPM,
    "ft/min": u.FPM,
    "ft/s": u.FT,
    "fps": u.FT,
    "nmi/s": u.NMI,
    "km/h": 1 / 3.6,
    "kph": 1 / 3.6,
    "mph": 1609.344 / 3600,
    "m/min": 1 / 60,
    "s": 1.0,
    "sec": 1.0,
    "second": 1.0,
    "ms": 1e-3,
    "min": 60.0,
    "h": 3600.0,
    "hr": 3600.0,
    "hour": 3600.0,
    "none": 1.0,
    "unitless": 1.0,
    "unspecified": 1.0,
    "": 1.0,
}

# what each column measures, and the units that measure it
_ANGLE = ("deg", "degree", "rad", "radian", "unspecified")
_LENGTH = ("ft", "foot", "m", "meter", "metre", "nmi", "nm", "km", "mi", "mile", "unspecified")
_SPEED = (
    "knot",
    "knots",
    "kn",
    "kts",
    "kt",
    "m/s",
    "fpm",
    "ft/min",
    "ft/s",
    "fps",
    "km/h",
    "kph",
    "mph",
    "m/min",
    "nmi/s",
    "unspecified",
)
_TIME = ("s", "sec", "second", "ms", "min", "h", "hr", "hour", "unspecified")
_COUNT = ("none", "unitless", "unspecified", "")
_KIND = {
    "lat": _ANGLE,
    "lon": _ANGLE,
    "trk": _ANGLE,
    "alt": _LENGTH,
    "sx": _LENGTH,
    "sy": _LENGTH,
    "sz": _LENGTH,
    "gs": _SPEED,
    "vs": _SPEED,
    "vx": _SPEED,
    "vy": _SPEED,
    "vz": _SPEED,
    "time": _TIME,
    "alerter": _COUNT,
    "heading": _ANGLE,
    "airspeed": _SPEED,
    **{c: _LENGTH for c in ("s_ew_std", "s_ns_std", "s_en_std", "sz_std")},
    **{c: _SPEED for c in ("v_ew_std", "v_ns_std", "v_en_std", "vz_std")},
}

PLAUSIBLE_UNIT = {q: v[2] for q, v in PLAUSIBLE.items()}  # SI factor of the unit a message shows

SIGMA_DAA_COLUMNS = ("s_ew_std", "s_ns_std", "s_en_std", "sz_std", "v_ew_std", "v_ns_std", "v_en_std", "vz_std")


def air_relative(trk, gs, heading, airspeed, starts, ends):
    """Track and speed of every row relative to the air, as DAIDALUS' ``setOwnshipAirVelocity``:
    at each time the wind is the ownship's ground velocity minus its air velocity (heading,
    airspeed), and every aircraft flies its ground velocity minus that wind (the intruders'
    own heading/airspeed columns are not used).  Returns (track rad, speed m/s, wind (n, 2) m/s)."""
    ve, vn = gs * np.sin(trk), gs * np.cos(trk)
    wind = np.zeros((len(trk), 2))
    for a, b in zip(starts, ends):
        wind[a:b] = (ve[a] - airspeed[a] * np.sin(heading[a]), vn[a] - airspeed[a] * np.cos(heading[a]))
    trk_air, gs_air = track_and_speed(ve - wind[:, 0], vn - wind[:, 1])
    return trk_air, gs_air, wind


def _split(line: str) -> list[str]:
    return [t for t in re.split(r"[,\s]+", line.strip()) if t]


def read_daa(path: Path) -> Encounters:
    try:
        text = Path(path).read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: cannot read .daa file ({exc})") from None
    lines = [ln for ln in text.splitlines() if ln.strip() and not ln.lstrip().startswith("#")]
    if len(lines) < 3:
        raise InputError(f"{path}: a .daa file needs a header line, a units line and data lines")
    names = [n.lower() for n in _split(lines[0])]
    units = [t.strip("[]").lower() for t in _split(lines[1])]
    if len(units) != len(names):
        raise InputError(f"{path}: units line has {len(units)} entries for {len(names)} columns")
    col = {n: i for i, n in enumerate(names)}
    latlon = "lat" in col and "lon" in col
    pos_cols = ("lat", "lon", "alt") if latlon else ("sx", "sy", "sz")
    vel_cols = ("trk", "gs", "vs") if "trk" in col else ("vx", "vy", "vz")
    for c in ("name", *pos_cols, *vel_cols, "time"):
        if c not in col:
            raise InputError(f"{path}: missing column '{c}' (have {', '.join(names)})")
    rows = [_split(ln) for ln in lines[2:]]
    bad = [i for i, r in enumerate(rows) if len(r) < len(names)]
    if bad:
        raise InputError(f"{path}: data line {bad[0] + 3} has fewer fields than the header")

    def num(name):
        j = col[name]
        unit = units[j]
        if unit not in _UNIT:
            raise InputError(f"{path}: column '{name}' has unknown unit [{unit}]")
        if name in _KIND and unit not in _KIND[name]:
            raise InputError(
                f"{path}: column '{name}' has unit [{unit}]; expected one of "
                f"{', '.join('[' + k + ']' for k in _KIND[name] if k)} for what it measures"
            )
        try:
            vals = np.array([float(r[j]) for r in rows])
        except ValueError:
            raise InputError(f"{path}: column '{name}' holds a non-number") from None
        bad = ~np.isfinite(vals)
        if bad.any():
            k = int(np.flatnonzero(bad)[0])
            raise InputError(f"{path}: data line {k + 3} column '{name}': got {rows[k][j]}; expected a finite number")
        if unit in ("rad", "radian") and name in ("lat", "lon", "trk", "heading"):
            vals = np.degrees(vals)
        else:
            vals = vals * _UNIT[unit]
        limit = {"lat": 90.0, "lon": 180.0}.get(name)
        if limit is not None and (np.abs(vals) > limit).any():
            k = int(np.flatnonzero(np.abs(vals) > limit)[0])
            raise InputError(
                f"{path}: data line {k + 3} column '{name}': got {rows[k][j]}; expected a "
                f"{'latitude' if name == 'lat' else 'longitude'} in [-{limit:g}, {limit:g}] deg"
            )
        return vals

    ident = np.array([r[col["name"]] for r in rows])
    t = num("time")
    p = [num(c) for c in pos_cols]
    if vel_cols[0] == "trk":
        trk = np.radians(num("trk"))
        gs, vs = num("gs"), num("vs")
    else:
        vx, vy, vs = (num(c) for c in vel_cols)
        trk, gs = track_and_speed(vx, vy)
    alerter = alerter_column(path, num("alerter"), 3) if "alerter" in col else np.ones(len(rows), int)
    for what, vals, quantity in (
        ("gs" if vel_cols[0] == "trk" else "vx/vy", gs, "aircraft ground speed"),
        (vel_cols[2], vs, "aircraft vertical speed"),
        (pos_cols[2], p[2], "aircraft altitude"),
    ):
        k = implausible(vals, quantity)
        if k is not None:
            got = rows[k][col[what]] if what in col else f"{vals[k] / PLAUSIBLE_UNIT[quantity]:.6g} kt"
            raise InputError(
                f"{path}: data line {k + 3} column '{what}': got {got}; expected {plausible_range(quantity)}"
            )

    # time blocks: consecutive rows with the same time; the first is the ownship
    back = np.flatnonzero(t[1:] < t[:-1])
    if back.size:
        k = int(back[0]) + 1
        raise InputError(
            f"{path}: data line {k + 3} column 'time': got {rows[k][col['time']]} after "
            f"{rows[k - 1][col['time']]}; expected times that never decrease"
        )
    starts = np.flatnonzero(np.r_[True, t[1:] != t[:-1]])
    ends = np.r_[starts[1:], len(rows)]
    for a, b in zip(starts, ends):
        names_at = list(ident[a:b])
        if len(set(names_at)) < len(names_at):
            dup = next(n for n in names_at if names_at.count(n) > 1)
            k = a + [i for i, n in enumerate(names_at) if n == dup][1]
            raise InputError(
                f"{path}: data line {k + 3}: aircraft '{dup}' appears twice at time {rows[k][col['time']]} "
                "(a repeated time block?); expected each aircraft once per time"
            )
    wind = np.zeros((len(rows), 2))
    if "heading" in col and "airspeed" in col:
        trk, gs, wind = air_relative(trk, gs, np.radians(num("heading")), num("airspeed"), starts, ends)
    std = _daa_sigmas(path, col, num, rows)
    recs = {k: [] for k in ("case", "time", "own_id", "intr_id", "alerter", "own", "intr", "own_std", "intr_std")}
    stem = Path(path).name
    lone = []
    for step, (a, b) in enumerate(zip(starts, ends)):
        if latlon:
            plane = TangentPlane(p[0][a], p[1][a])
            x, y = plane.forward(p[0][a:b], p[1][a:b])
            vx_, vy_ = plane.velocity(p[0][a:b], p[1][a:b], trk[a:b], gs[a:b])
        else:
            x, y = p[0][a:b], p[1][a:b]
            vx_, vy_ = gs[a:b] * np.sin(trk[a:b]), gs[a:b] * np.cos(trk[a:b])
        z = p[2][a:b]
        st = np.column_stack([x, y, z, vx_, vy_, vs[a:b]])
        if b - a < 2:
            lone.append((f"{stem}#{step}", float(t[a]), str(ident[a]), st[0]))
        for k in range(1, b - a):
            recs["case"].append(f"{stem}#{step}")
            recs["time"].append(t[a])
            recs["own_id"].append(ident[a])
            recs["intr_id"].append(ident[a + k])
            recs["alerter"].append(alerter[a + k])
            recs["own"].append(st[0])
            recs["intr"].append(st[k])
            if std is not None:
                recs["own_std"].append(std[a])
                recs["intr_std"].append(std[a + k])
    if not recs["case"]:
        raise InputError(f"{path}: no time step holds an ownship and at least one intruder")
    return Encounters(
        case_id=np.array(recs["case"]),
        time=np.array(recs["time"]),
        ownship=np.array(recs["own_id"]),
        traffic=np.array(recs["intr_id"]),
        alerter=np.array(recs["alerter"], dtype=int),
        own=np.array(recs["own"]),
        intr=np.array(recs["intr"]),
        lone=tuple(lone),
        air_frame=bool(np.any(wind != 0.0)),
        own_std=None if std is None else np.array(recs["own_std"]),
        intr_std=None if std is None else np.array(recs["intr_std"]),
    )


def _daa_sigmas(path, col, num, rows):
    """The (rows, 8) standard deviations of a .daa file's uncertainty columns (SI), or None without them."""
    have = [c for c in SIGMA_DAA_COLUMNS if c in col]
    if not have:
        return None
    if len(have) < len(SIGMA_DAA_COLUMNS):
        missing = [c for c in SIGMA_DAA_COLUMNS if c not in col]
        raise InputError(f"{path}: missing column(s) {', '.join(missing)}; expected all 8 uncertainty columns or none")
    std = np.column_stack([num(c) for c in SIGMA_DAA_COLUMNS])
    bad = sensor_uncertainty.invalid_sigma(std)
    if bad is not None:
        r, c, expected = bad
        name = SIGMA_DAA_COLUMNS[c]
        raise InputError(f"{path}: data line {r + 3} column '{name}': got {rows[r][col[name]]}; expected {expected}")
    return std


def read_encounters(path) -> Encounters:
    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    if path.suffix.lower() == ".csv":
        return read_pairs_csv(path)
    return read_daa(path)
