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
from models.air.bands import hysteresis as band_hysteresis
from models.air.bands import solver as bands
from models.air.tcas import logic as tcas
from models.air.wellclear import dwc as wellclear
from models.fork_pool import fork_map

UNITS = {"hdir": ("deg", 1 / u.DEG), "hs": ("knot", 1 / u.KT), "vs": ("fpm", 1 / u.FPM), "alt": ("ft", 1 / u.FT)}


def _conv(dim, x):
    scale = UNITS[dim][1]
    return x * scale if math.isfinite(x) else x


def _track_deg(x):
    """An ownship track in [0, 360) as DAIDALUS prints it: one that would print as 360.000000 is 0."""
    deg = _conv("hdir", x) % 360.0
    return 0.0 if 360.0 - deg < 5e-7 else deg


def case_groups(enc):
    """Row indices of each (case, time) snapshot in input order: one ownship, its intruders."""
    keys = list(zip(enc.case_id, enc.time))
    order = []
    seen = {}
    for i, k in enumerate(keys):
        if k not in seen:
            seen[k] = []
            order.append(k)
        seen[k].append(i)
    return [(k, np.array(seen[k])) for k in order]


def snapshots_of(enc):
    """Every (case, time) snapshot of an Encounters table in time order: (case id, time, ownship state,
    row indices, ownship name); ownship-only steps (DAIDALUS writes their all-NONE bands too) have no rows."""
    snapshots = [(cid, t, enc.own[rows[0]], rows, enc.ownship[rows[0]]) for (cid, t), rows in case_groups(enc)]
    if enc.lone:
        snapshots = sorted(
            snapshots + [(cid, t, own, np.array([], int), name) for cid, t, name, own in enc.lone], key=lambda s: s[1]
        )
    return snapshots


def compute_bands(
    enc, snapshots, alerters_of_rows, solver: bands.BandsSolver, early_levels=None, jobs=1, per_row=None, warm=None
):
    """The bands of every snapshot (``snapshots_of``), and, with ``per_row`` (row index -> value), that
    value of every row in the same task as its snapshot: one pass of ``jobs`` workers
    (models.fork_pool; 0 = every CPU).  Returns (bands results, per-row values in row order or None);
    ``warm`` also runs before the workers fork (the kernels ``per_row`` needs)."""
    early_all = None if early_levels is None else np.asarray(early_levels)

    def one(k):
        _, _, own, rows, _ = snapshots[k]
        early = None if early_all is None else early_all[rows]
        res = solver.compute(own, enc.intr[rows], [alerters_of_rows[i] for i in rows], early_levels=early)
        return res, None if per_row is None else [per_row(i) for i in rows]

    def warm_all():
        if len(alerters_of_rows):
            solver.warm_up(alerters_of_rows[0])
        if warm is not None:
            warm()

    out = fork_map(one, len(snapshots), jobs, warm=warm_all)
    if per_row is None:
        return [res for res, _ in out], None
    values = [None] * len(enc)
    for (_, _, _, rows, _), (_, vals) in zip(snapshots, out):
        for i, v in zip(rows, vals):
            values[i] = v
    return [res for res, _ in out], values


def bands_frames(
    enc,
    alerters_of_rows,
    solver: bands.BandsSolver,
    tag: str,
    dwc_levels=None,
    hysteresis=None,
    early_levels=None,
    jobs=1,
    results=None,
):
    """(bands, resolutions) DataFrames for every snapshot of an Encounters table.

    ``alerters_of_rows`` gives the SI alerter of each row; ``dwc_levels`` (per
    row alert levels) fills alert_level_all_traffic / in_corrective_conflict.
    ``hysteresis`` (models.band_hysteresis.HysteresisParams) filters the
    bands in time order, one state per ownship and dimension (it resets
    when time does not advance, so independent pairs stay independent);
    ``early_levels`` (per row) are the alert levels raised before the step.
    The snapshots are independent: ``jobs`` workers compute them
    (:func:`compute_bands`, unless ``results`` already holds them), the hysteresis then runs in order.
    """
    b_rows, r_rows = [], []
    snapshots = snapshots_of(enc)
    if results is None:
        results, _ = compute_bands(enc, snapshots, alerters_of_rows, solver, early_levels, jobs)
    states = {}
    for (cid, t, own, rows, ownship), res in zip(snapshots, results):
        als = [alerters_of_rows[i] for i in rows]
        if hysteresis is not None:
            if ownship not in states:  # one state per ownship, as one DAIDALUS object walks a file
                states[ownship] = {
                    d: band_hysteresis.DimensionHysteresis(hysteresis, solver.dims[d].mod, hysteresis.delta[d])
                    for d in bands.DIMENSIONS
                }
            solver.with_hysteresis(res, states[ownship], float(t))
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
    res = tcas.threats(enc.own[:, 2], s, v, table)
    m = wellclear.pair_metrics(s, v, lookahead, 0.0)
    ra_kind, ra_vs, ra_corr = [], [], []
    for i in range(len(enc)):
        if res.ra[i]:
            alim = float(table.column("alim", table.level_of(enc.own[i, 2])))
            adv = tcas.select_ra(enc.own[i], enc.intr[i], float(enc.time[i]), logic, alim)
            ra_kind.append(adv.kind)
            ra_vs.append(adv.target_vs / u.FPM)
            ra_corr.append(int(adv.corrective))
        else:
            ra_kind.append("")
            ra_vs.append(np.nan)
            ra_corr.append(0)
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
