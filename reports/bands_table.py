"""Bands, resolutions and TCAS alerts as tables in DAIDALUS' column names and units.

Units: track deg (clockwise from North, [0, 360)), ground speed knot,
vertical speed fpm, altitude ft.  ``resolution_*`` is NaN without a
conflict and +-inf when none exists in that direction, as DAIDALUS reports.
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from models import units as u
from models.air.tcas import logic as tcas
from models.air.wellclear import dwc as wellclear

UNITS = {"hdir": ("deg", 1 / u.DEG), "hs": ("knot", 1 / u.KT), "vs": ("fpm", 1 / u.FPM), "alt": ("ft", 1 / u.FT)}


def _conv(dim, x):
    scale = UNITS[dim][1]
    return x * scale if math.isfinite(x) else x


def _track_deg(x):
    """An ownship track in [0, 360) as DAIDALUS prints it: one that would print as 360.000000 is 0."""
    deg = _conv("hdir", x) % 360.0
    return 0.0 if 360.0 - deg < 5e-7 else deg


def bands_frames(snapshots, results, alerters_of_rows, tag: str, dwc_levels=None):
    """(bands, resolutions) DataFrames for the bands ``results`` of every snapshot
    (:func:`models.air.bands.snapshots.snapshots_of`, computed by
    :func:`models.air.bands.snapshots.compute_bands`, filtered by
    :func:`models.air.bands.snapshots.filter_in_time` when hysteresis applies).

    ``alerters_of_rows`` gives the SI alerter of each row; ``dwc_levels`` (per
    row alert levels) fills alert_level_all_traffic / in_corrective_conflict.
    """
    b_rows, r_rows = [], []
    for (cid, t, own, rows, ownship), res in zip(snapshots, results):
        als = [alerters_of_rows[i] for i in rows]
        lvl = int(max(dwc_levels[rows])) if dwc_levels is not None and len(rows) else 0
        in_corr = int(dwc_levels is not None and any(dwc_levels[i] >= a.corrective_level for i, a in zip(rows, als)))
        for dim, r in res.items():
            unit = UNITS[dim][0]
            for k, (lo, hi, reg) in enumerate(r.intervals):
                b_rows.append(
                    {
                        "tag": tag,
                        "case_id": cid,
                        "time_s": t,
                        "dimension": dim,
                        "units": unit,
                        "index": k,
                        "low": _conv(dim, lo),
                        "up": _conv(dim, hi),
                        "region": reg,
                    }
                )
            up, low = _conv(dim, r.resolution_up), _conv(dim, r.resolution_low)
            raw_up, raw_low = _conv(dim, r.raw_up), _conv(dim, r.raw_low)
            r_rows.append(
                {
                    "tag": tag,
                    "case_id": cid,
                    "time_s": t,
                    "dimension": dim,
                    "units": unit,
                    "ownship_value": _track_deg(r.own_value) if dim == "hdir" else _conv(dim, r.own_value),
                    "ownship_region": r.own_region,
                    "preferred_up_or_right": int(r.preferred_up),
                    "resolution_up_or_right": up,
                    "resolution_down_or_left": low,
                    "raw_resolution_up_or_right": raw_up,
                    "raw_resolution_down_or_left": raw_low,
                    "recovery_computed": int(r.recovery_computed),
                    "recovery_saturated": int(r.recovery_computed and r.recovery_time == -math.inf),
                    "time_to_recovery_s": r.recovery_time,
                    "recovery_n_factor": r.recovery_nfactor,
                    "alert_level_all_traffic": lvl,
                    "in_corrective_conflict": in_corr,
                }
            )
    return pd.DataFrame(b_rows), pd.DataFrame(r_rows)


def tcas_frame(enc, table: tcas.TCASTable, logic: tcas.RALogic, lookahead: float) -> pd.DataFrame:
    """One row per (case, intruder): TA (1) / RA (2) level, sensitivity level, the RA the logic would issue."""
    s = tuple(enc.own[:, k] - enc.intr[:, k] for k in range(3))
    v = tuple(enc.own[:, k + 3] - enc.intr[:, k + 3] for k in range(3))
    res, advisories = tcas.advisories(enc.own, enc.intr, enc.time, table, logic)
    m = wellclear.pair_metrics(s, v, lookahead, 0.0)
    ra_kind = [a.kind if a is not None else "" for a in advisories]
    ra_vs = [a.target_vs / u.FPM if a is not None else np.nan for a in advisories]
    ra_corr = [int(a.corrective) if a is not None else 0 for a in advisories]
    return pd.DataFrame(
        {
            "case_id": enc.case_id,
            "time_s": enc.time,
            "ownship": enc.ownship,
            "traffic": enc.traffic,
            "alerter_idx": 1,
            "alerter_id": "TCASII",
            "alert_level": res.level.astype(int),
            "alert_region": np.where(res.level == 2, "NEAR", "NONE"),
            "L1_violation_now": res.ta.astype(int),
            "L2_violation_now": res.ra.astype(int),
            "sensitivity_level": res.sl.astype(int),
            "hsep_nmi": m.hsep / u.NMI,
            "vsep_ft": m.vsep / u.FT,
            "tcpa_s": m.tcpa,
            "dcpa_nmi": m.dcpa / u.NMI,
            "ra": ra_kind,
            "ra_target_vs_fpm": ra_vs,
            "ra_corrective": ra_corr,
        }
    )


def to_csv_text(frame: pd.DataFrame) -> str:
    return frame.to_csv(index=False, float_format="%.6f", na_rep="nan")
