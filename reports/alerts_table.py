"""DWC results as a table in DAIDALUS' column names and units.

Used by the replay tool (``alerts.csv``) and by the detect stage's results,
so a DAIDALUS user reads both the same way.  Units: nmi, ft, kt, fpm, s.
Sentinels as DAIDALUS writes them: time_in = inf / time_out = -inf with no
conflict, an empty cell where a value is undefined (tcoa, taumod).
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from models import units as u
from models.air.wellclear import dwc as wellclear

LEVEL_COLUMNS = ("conflict", "time_in_s", "time_out_s", "violation_now")


def dwc_columns(res: wellclear.DWCResult, own: np.ndarray, intr: np.ndarray, regions) -> dict:
    """Columns for rows with ownship/intruder states (n, 6) SI and their DWC result."""
    cols: dict = {
        "alert_level": res.alert_level.astype(int),
        "alert_region": np.asarray(regions, dtype=object)[res.alert_level.astype(int)],
    }
    for k, lv in enumerate(res.levels, start=1):
        cols[f"L{k}_conflict"] = lv.conflict.astype(int)
        cols[f"L{k}_time_in_s"] = lv.time_in
        cols[f"L{k}_time_out_s"] = lv.time_out
        cols[f"L{k}_violation_now"] = lv.violation_now.astype(int)
    m = res.metrics
    cols.update(
        {
            "wcv_violation": res.wcv_violation.astype(int),
            "time_to_corrective_volume_s": res.time_to_corrective,
            "hsep_nmi": m.hsep / u.NMI,
            "vsep_ft": m.vsep / u.FT,
            "hclosure_kt": m.hclosure / u.KT,
            "vclosure_fpm": m.vclosure / u.FPM,
            "hmd_lookahead_nmi": m.hmd_lookahead / u.NMI,
            "vmd_lookahead_ft": m.vmd_lookahead / u.FT,
            "tcpa_s": m.tcpa,
            "dcpa_nmi": m.dcpa / u.NMI,
            "tcoa_s": m.tcoa,
            "taumod_s": m.taumod,
        }
    )
    for prefix, st in (("own", own), ("intr", intr)):
        cols[f"{prefix}_sx_nmi"] = st[:, 0] / u.NMI
        cols[f"{prefix}_sy_nmi"] = st[:, 1] / u.NMI
        cols[f"{prefix}_sz_ft"] = st[:, 2] / u.FT
        cols[f"{prefix}_vx_kt"] = st[:, 3] / u.KT
        cols[f"{prefix}_vy_kt"] = st[:, 4] / u.KT
        cols[f"{prefix}_vz_fpm"] = st[:, 5] / u.FPM
    return cols


def regions_of(alerter: wellclear.Alerter) -> list[str]:
    return ["NONE"] + [lv.region for lv in alerter.levels]


def to_csv_text(frame: pd.DataFrame) -> str:
    """6 decimals, inf/-inf literal, empty cells for undefined values."""
    return frame.to_csv(index=False, float_format="%.6f", na_rep="")
