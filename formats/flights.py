"""Flight-plan tables for traffic runs (``scenario.flights=PATH``).

A CSV with one row per waypoint, in route order, flights one after another::

    id,type,t_start_s,lat_deg,lon_deg,alt_ft,tas_kt
    KAL123,b738,0,37.46,126.44,5000,250
    KAL123,b738,0,36.90,127.20,33000,450
    ...

``type`` is an OpenAP aircraft type; ``t_start_s`` (the take-off time at the
first waypoint) must be the same on every row of a flight.  Every flight
needs at least two waypoints at different positions.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from config.errors import UserError

COLUMNS = ("id", "type", "t_start_s", "lat_deg", "lon_deg", "alt_ft", "tas_kt")


@dataclass(frozen=True)
class FlightTable:
    ids: tuple
    types: tuple
    t_start: np.ndarray  # (n,) s
    lat: np.ndarray  # (n, w) deg, NaN-padded
    lon: np.ndarray
    alt_ft: np.ndarray
    tas_kt: np.ndarray
    count: np.ndarray  # (n,)


def read_flights(path) -> FlightTable:
    path = Path(path)
    if not path.is_file():
        raise UserError(f"scenario.flights: no such file {path}")
    try:
        df = pd.read_csv(path, dtype={"id": str, "type": str})
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise UserError(f"scenario.flights: {path}: cannot read CSV ({' '.join(str(exc).split())[:120]})") from None
    missing = [c for c in COLUMNS if c not in df.columns]
    if missing:
        raise UserError(
            f"scenario.flights: {path}: missing column(s) {', '.join(missing)}; expected {', '.join(COLUMNS)}"
        )
    if df.empty:
        raise UserError(f"scenario.flights: {path}: no flight rows; expected one row per waypoint under the header")
    ids = df["id"].fillna("").astype(str).str.strip()
    if (ids == "").any():
        raise UserError(
            f"scenario.flights: {path}: line {int(np.flatnonzero(ids == '')[0]) + 2} column id: empty; "
            "expected a flight id"
        )
    df["id"] = ids
    num = df[list(COLUMNS[2:])].apply(pd.to_numeric, errors="coerce")
    bad = ~np.isfinite(num.to_numpy(float))
    if bad.any():
        r, c = np.argwhere(bad)[0]
        raise UserError(f"scenario.flights: {path}: line {r + 2} column {COLUMNS[2 + c]}: expected a finite number")
    checks = (
        ("lat_deg", lambda v: np.abs(v) <= 90, "a latitude in [-90, 90] deg"),
        ("lon_deg", lambda v: np.abs(v) <= 180, "a longitude in [-180, 180] deg"),
        ("alt_ft", lambda v: (v >= -2000) & (v <= 60000), "an altitude in [-2000, 60000] ft"),
        ("tas_kt", lambda v: v > 0, "a positive true airspeed"),
        ("t_start_s", lambda v: v >= 0, "a start time >= 0 s"),
    )
    for col, ok, what in checks:
        wrong = ~ok(num[col].to_numpy(float))
        if wrong.any():
            raise UserError(
                f"scenario.flights: {path}: line {int(np.flatnonzero(wrong)[0]) + 2} column {col}: "
                f"got {num[col].iloc[int(np.flatnonzero(wrong)[0])]}; expected {what}"
            )
    order = list(dict.fromkeys(df["id"]))
    groups = {k: g for k, g in df.assign(**num).groupby("id", sort=False)}
    w = max(len(g) for g in groups.values())
    n = len(order)
    arr = {k: np.full((n, w), np.nan) for k in ("lat_deg", "lon_deg", "alt_ft", "tas_kt")}
    t0, types, count = np.zeros(n), [], np.zeros(n, dtype=np.int64)
    for f, fid in enumerate(order):
        g = groups[fid]
        if len(g) < 2:
            raise UserError(f"scenario.flights: {path}: flight {fid}: a route of at least two waypoints")
        if g.t_start_s.nunique() != 1 or g["type"].nunique() != 1:
            raise UserError(f"scenario.flights: {path}: flight {fid}: one t_start_s and one type on all its rows")
        if (np.hypot(np.diff(g.lat_deg), np.diff(g.lon_deg)) == 0).any():
            raise UserError(f"scenario.flights: {path}: flight {fid}: consecutive waypoints at different positions")
        k = len(g)
        for c in arr:
            arr[c][f, :k] = g[c].to_numpy(float)
        t0[f], count[f] = float(g.t_start_s.iloc[0]), k
        types.append(str(g["type"].iloc[0]).lower())
    return FlightTable(
        ids=tuple(order),
        types=tuple(types),
        t_start=t0,
        lat=arr["lat_deg"],
        lon=arr["lon_deg"],
        alt_ft=arr["alt_ft"],
        tas_kt=arr["tas_kt"],
        count=count,
    )
