"""The thesis' tables from the composed config (Tables 1-3, the waypoints, the TCAS II RA logic) and
from an air run's resolutions (the cost tables 5, 7, 9, 11, 13 and the value and return-time searches)."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from config import experiment
from config.air import schema as air
from config.resolvers.models import ra_logic_of
from models import units as u
from models.air.tcas.logic import ra_types
from reports import io
from reports.tables import write_named, write_table


def thesis_table01(det: air.DetectorConf) -> pd.DataFrame:
    """Table 1: DWC alert thresholds and Well Clear Scores (+ the LoWC row)."""
    al = det.alerters[det.alerter_index - 1]
    rows = [
        {
            "alert": lv.name,
            "score": lv.score,
            "level": lv.severity,
            "tau_mod_s": lv.tthr_s,
            "hmd_ft": round(lv.dthr_nmi * u.NMI / u.FT, 1),
            "h_ft": lv.zthr_ft,
            "min_avg_alert_time_s": lv.alerting_time_s,
            "late_s": lv.table1_late_s,
            "early_s": lv.table1_early_s,
        }
        for lv in al.levels
    ]
    corr = al.levels[det.corrective_level - 1]
    rows.append(
        {
            "alert": "LoWC",
            "score": det.lowc_score,
            "level": "Warning",
            "tau_mod_s": corr.tthr_s,
            "hmd_ft": round(corr.dthr_nmi * u.NMI / u.FT, 1),
            "h_ft": corr.zthr_ft,
            "min_avg_alert_time_s": "–",
            "late_s": "–",
            "early_s": "–",
        }
    )
    return pd.DataFrame(rows)


def thesis_waypoints(sc: air.ScenarioConf) -> pd.DataFrame:
    """Tables 4, 6, 8, 10, 12: the scenario's waypoints."""
    return pd.DataFrame(
        [
            {
                "aircraft": ac.id,
                "role": ac.role.value,
                "waypoint": k + 1,
                "latitude_deg": wp.lat_deg,
                "longitude_deg": wp.lon_deg,
                "altitude_ft": wp.alt_ft,
                "track_deg": wp.track_deg,
                "tas_kt": wp.tas_kt,
            }
            for ac in sc.aircraft
            for k, wp in enumerate(ac.waypoints)
        ]
    )


def thesis_table02(t) -> pd.DataFrame:
    """Table 2: TCAS II sensitivity levels (TA and RA thresholds, ALIM, the RA HMD filter)."""
    rows, lower = [], None
    for lv in t.levels:
        rows.append(
            {
                "sl": lv.sl,
                "own_alt_ft": (
                    f"<= {lv.alt_max_ft:g}"
                    if lower is None
                    else f"{lower:g}-{lv.alt_max_ft:g}"
                    if lv.alt_max_ft != float("inf")
                    else f"> {lower:g}"
                ),
                "tau_ta_s": lv.tau_ta_s,
                "tau_ra_s": lv.tau_ra_s or None,
                "dmod_ta_nmi": lv.dmod_ta_nmi,
                "dmod_ra_nmi": lv.dmod_ra_nmi or None,
                "zthr_ta_ft": lv.zthr_ta_ft,
                "zthr_ra_ft": lv.zthr_ra_ft or None,
                "alim_ft": lv.alim_ft or None,
                "hmd_ra_ft": lv.hmd_ra_ft or None,
            }
        )
        lower = lv.alt_max_ft
    return pd.DataFrame(rows)


def thesis_table03(t) -> pd.DataFrame:
    """Table 3 in the thesis' layout: RA type, upward and downward RA with the required vertical rate
    (fpm), and the RA of this project's logic that issues it (``tcas_ra_logic`` lists them all)."""
    r = t.ra
    rate, climb_max, maintain_max = r.rate_fpm, r.table3_climb_max_fpm, r.table3_maintain_max_fpm
    rows = [
        (
            "Positive (Corrective)",
            "Climb",
            f"{rate:g} to {climb_max:g}",
            "Descend",
            f"{-rate:g} to {-climb_max:g}",
            "Climb / Descend",
        ),
        (
            "Positive (Corrective)",
            "Crossing Climb",
            f"{rate:g} to {climb_max:g}",
            "Crossing Descend",
            f"{-rate:g} to {-climb_max:g}",
            "Climb / Descend in the crossing sense",
        ),
        (
            "Positive (Corrective)",
            "Crossing Maintain Climb",
            f"{rate:g} to {maintain_max:g}",
            "Crossing Maintain Descend",
            f"{-rate:g} to {-maintain_max:g}",
            "Maintain Climb / Descend in the crossing sense",
        ),
        (
            "Positive (Corrective)",
            "Maintain Climb",
            f"{rate:g} to {maintain_max:g}",
            "Maintain Descend",
            f"{-rate:g} to {-maintain_max:g}",
            "Maintain Climb / Descend",
        ),
    ]
    for lim in sorted(r.limits_fpm):
        star = "*" if lim else ""
        ours = "Reduce Descent / Reduce Climb" + (f" to {lim:g} fpm" if lim else "")
        rows.append(
            (
                f"{star}Negative (Corrective)",
                "Reduce Descent",
                f">{-lim:g}" if lim else "0",
                "Reduce Climb",
                f"<{lim:g}" if lim else "0",
                ours,
            )
        )
    for lim in sorted(r.limits_fpm):
        sfx = f" > {lim:g} fpm" if lim else ""
        rows.append(
            (
                "Negative (Preventive)",
                f"Do Not Descend{sfx}",
                f">{-lim:g}" if lim else ">0",
                f"Do Not Climb{sfx}",
                f"<{lim:g}" if lim else "<0",
                f"Do Not Descend / Do Not Climb{sfx}",
            )
        )
    return pd.DataFrame(
        rows, columns=["ra_type", "upward_ra", "upward_rate_fpm", "downward_ra", "downward_rate_fpm", "our_logic"]
    )


def tcas_ra_logic(t) -> pd.DataFrame:
    """Every RA this project's TCAS II logic issues: sense, vertical-speed limit, pilot delay, acceleration."""

    frame = pd.DataFrame(ra_types(ra_logic_of(t)))
    frame["vs_limit_fpm"] = frame.vs_limit_fpm.round(0) + 0.0
    frame["type"] = frame.corrective.map({True: "corrective", False: "preventive"})
    return frame[["ra", "sense", "vs_limit_fpm", "type", "pilot_delay_s", "accel_g"]]


def config_tables(cfg: experiment.Config, folder: Path) -> list[Path]:
    """Every table that comes straight from the composed config."""
    out = []
    tcas_conf = experiment.tcas_of(cfg)
    out += write_table(
        thesis_table02(tcas_conf),
        folder,
        "thesis",
        2,
        "tcas_sensitivity_levels",
        "Table 2: TCAS II sensitivity levels and thresholds",
    )
    out += write_table(
        thesis_table03(tcas_conf), folder, "thesis", 3, "tcas_ra_types", "Table 3: TCAS II resolution advisories"
    )
    out += write_named(
        tcas_ra_logic(tcas_conf),
        folder,
        "tcas_ra_logic",
        "The RAs this project's TCAS II logic issues (models/air/tcas/logic.py)",
    )
    if cfg.detector.kind == air.DetectorKind.dwc:
        out += write_table(
            thesis_table01(cfg.detector),
            folder,
            "thesis",
            1,
            "wcs_thresholds",
            "Table 1: DO-365 DWC alert thresholds and Well Clear Scores",
        )
    sc = cfg.scenario
    if sc.tables is not None:
        tb = sc.tables
        out += write_table(
            thesis_waypoints(sc),
            folder,
            tb.doc,
            tb.waypoints,
            f"{tb.label}_waypoints",
            f"Table {tb.waypoints}: {sc.title} waypoints",
        )
    else:
        out += write_named(thesis_waypoints(sc), folder, f"{sc.name}_waypoints", f"{sc.title or sc.name}: waypoints")
    return out


def resolution_tables(costs: pd.DataFrame, recovered, sc, solver, folder: Path) -> list[Path]:
    """Tables 5, 7, 9, 11, 13 (cost per resolution), every value step tried (flown with the return
    at the CPA) and the return-time search of each resolution.

    Only a scenario that names its document tables (``scenario.tables``) with the bands solver
    writes the document's cost table; any other run names its files by scenario and solver.
    """
    out = []
    cols = [c for c in costs.columns if c != "conflict"]
    tb = sc.tables
    if tb is not None and solver.kind == "daidalus_bands":
        out += write_table(
            costs[cols],
            folder,
            tb.doc,
            tb.costs,
            f"{tb.label}_costs",
            f"Table {tb.costs}: {sc.title}, cost of each resolution (ours beside the thesis')",
        )
        search, attempts = f"{tb.doc}_recovery_search_{tb.label}", f"{tb.doc}_resolution_attempts_{tb.label}"
    else:
        stem = f"{sc.name}_{solver.name}"
        out += write_named(
            costs[cols], folder, f"{stem}_costs", f"{sc.title or sc.name} ({solver.name}): cost of each resolution"
        )
        search, attempts = f"{stem}_recovery_search", f"{stem}_resolution_attempts"
    rows = [
        {"resolution": r.name, "return_offset_s": off, "conflict": conf, "max_wcs": mw}
        for r in recovered
        for off, conf, mw in r.tried
    ]
    frame = pd.DataFrame(rows, columns=["resolution", "return_offset_s", "conflict", "max_wcs"])
    out.append(io.write_csv(Path(folder) / f"{search}.csv", frame))
    rows = [
        {
            "resolution": r.name,
            "attempt": k,
            "value": a.value,
            "conflict": a.conflict,
            "n_preventive": a.counts[0],
            "n_corrective": a.counts[1],
            "n_warning": a.counts[2],
            "n_lowc": a.counts[3],
        }
        for r in recovered
        for k, a in enumerate(r.attempts)
    ]
    out.append(io.write_csv(Path(folder) / f"{attempts}.csv", pd.DataFrame(rows)))
    return out
