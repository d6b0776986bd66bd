"""Imazu encounters from a CSV in the format of shared/oracle/maritime/imazu.

Columns used: case, ship (OS, TS1..), x_north_nm, y_east_nm, heading_deg,
speed_kn.  The own ship's goal is the origin mirrored through its start
((6, 0) NM for the OS at (-6, 0) NM).  Positions are scaled by
``scale_m_per_nm`` and speeds by ``speed_mps_per_kn``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from config.errors import InputError

COLUMNS = ("case", "ship", "x_north_nm", "y_east_nm", "heading_deg", "speed_kn")
ROOT = Path(__file__).resolve().parent.parent


def resolve_path(path) -> Path:
    p = Path(path)
    if not p.is_absolute() and not p.exists() and (ROOT / p).exists():
        p = ROOT / p
    return p


def load_case(path, case: int, scale_m_per_nm: float, speed_mps_per_kn: float):
    """(own dict, [target dicts]) of one Imazu case, in metres and m/s."""
    p = resolve_path(path)
    if not p.is_file():
        raise InputError(f"scenario.file: no such file {p}")
    try:
        df = pd.read_csv(p)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"scenario.file: cannot read {p} ({exc})") from None
    missing = [c for c in COLUMNS if c not in df.columns]
    if missing:
        raise InputError(f"scenario.file: {p} lacks column(s) {', '.join(missing)}; expected the Imazu CSV format")
    rows = df[df["case"] == case]
    if rows.empty:
        raise InputError(f"scenario.case: got {case}; {p.name} holds cases {sorted(df['case'].unique().tolist())}")
    num = rows[list(COLUMNS[2:])].apply(pd.to_numeric, errors="coerce")
    if not np.isfinite(num.to_numpy(float)).all():
        raise InputError(f"scenario.file: case {case} has a non-numeric or non-finite position, heading or speed")
    if (num.speed_kn < 0).any() or (num.speed_kn > 60).any():
        raise InputError(f"scenario.file: case {case} has a speed outside [0, 60] kn ({num.speed_kn.tolist()})")
    for col, lo, hi, what in (
        ("x_north_nm", -100, 100, "a position within 100 NM of the encounter point"),
        ("y_east_nm", -100, 100, "a position within 100 NM of the encounter point"),
        ("heading_deg", 0, 360, "a heading in [0, 360] deg"),
    ):
        out = ~num[col].between(lo, hi)
        if out.any():
            i = out.to_numpy().nonzero()[0][0]
            raise InputError(
                f"scenario.file: case {case} ship {rows.ship.iloc[i]} {col}: got {num[col].iloc[i]}; expected {what}"
            )
    own = rows[rows.ship == "OS"]
    if len(own) != 1:
        raise InputError(f"scenario.file: case {case} needs exactly one OS row")
    o = num.loc[own.index[0]]
    if float(o.x_north_nm) == 0.0 and float(o.y_east_nm) == 0.0:
        raise InputError(
            f"scenario.file: case {case} puts the own ship at the origin; expected it away from the "
            "encounter point (its goal is the start mirrored through the origin)"
        )

    def ship(r, ident):
        return {
            "id": ident,
            "x_m": float(r.x_north_nm) * scale_m_per_nm,
            "y_m": float(r.y_east_nm) * scale_m_per_nm,
            "heading_deg": float(r.heading_deg),
            "speed_mps": float(r.speed_kn) * speed_mps_per_kn,
        }

    own_ship = ship(o, "OS")
    own_ship["waypoints"] = [{"x_m": -own_ship["x_m"], "y_m": -own_ship["y_m"]}]
    targets = [ship(num.loc[i], str(rows.loc[i, "ship"])) for i in rows.index if rows.loc[i, "ship"] != "OS"]
    return own_ship, targets
