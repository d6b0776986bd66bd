"""Tables regenerated from the configs and results, as CSV + Markdown.

File names: ``<doc>_table<NN>_<slug>.csv|md`` with doc in
{thesis, groundrisk, ship}; the three documents number their tables
independently.
"""
from __future__ import annotations

from pathlib import Path

import pandas as pd

from models import units as u
from pipeline import io, schema

DOCS = ("thesis", "groundrisk", "ship")


def table_stem(doc: str, number: int, slug: str) -> str:
    if doc not in DOCS:
        raise ValueError(f"doc must be one of {DOCS}")
    return f"{doc}_table{number:02d}_{slug}"


def write_table(frame: pd.DataFrame, folder: Path, doc: str, number: int, slug: str, title: str = "") -> list[Path]:
    stem = table_stem(doc, number, slug)
    md = (f"**{title}**\n\n" if title else "") + frame.to_markdown(index=False) + "\n"
    return [io.write_csv(Path(folder) / f"{stem}.csv", frame), io.write_text(Path(folder) / f"{stem}.md", md)]


def thesis_table01(det: schema.DetectorConf) -> pd.DataFrame:
    """Table 1: DWC alert thresholds and Well Clear Scores (+ the LoWC row)."""
    al = det.alerters[det.alerter_index - 1]
    rows = [{
        "alert": lv.name, "score": lv.score, "level": lv.severity, "tau_mod_s": lv.tthr_s,
        "hmd_ft": round(lv.dthr_nmi * u.NMI / u.FT, 1), "h_ft": lv.zthr_ft,
        "min_avg_alert_time_s": lv.alerting_time_s, "late_s": lv.table1_late_s, "early_s": lv.table1_early_s,
    } for lv in al.levels]
    corr = al.levels[det.corrective_level - 1]
    rows.append({"alert": "LoWC", "score": det.lowc_score, "level": "Warning", "tau_mod_s": corr.tthr_s,
                 "hmd_ft": round(corr.dthr_nmi * u.NMI / u.FT, 1), "h_ft": corr.zthr_ft,
                 "min_avg_alert_time_s": None, "late_s": None, "early_s": None})
    return pd.DataFrame(rows)


def thesis_waypoints(sc: schema.ScenarioConf) -> pd.DataFrame:
    """Tables 4, 6, 8, 10, 12: the scenario's waypoints."""
    return pd.DataFrame([
        {"aircraft": ac.id, "role": ac.role.value, "waypoint": k + 1, "latitude_deg": wp.lat_deg,
         "longitude_deg": wp.lon_deg, "altitude_ft": wp.alt_ft, "track_deg": wp.track_deg, "tas_kt": wp.tas_kt}
        for ac in sc.aircraft for k, wp in enumerate(ac.waypoints)
    ])


def config_tables(cfg: schema.Config, folder: Path) -> list[Path]:
    """Every table that comes straight from the composed config."""
    out = []
    if cfg.detector.kind == schema.DetectorKind.dwc:
        out += write_table(thesis_table01(cfg.detector), folder, "thesis", 1, "wcs_thresholds",
                           "Table 1: DO-365 DWC alert thresholds and Well Clear Scores")
    sc = cfg.scenario
    if sc.table_number is not None:
        slug = f"{sc.name.split('_')[0]}_waypoints"
        out += write_table(thesis_waypoints(sc), folder, "thesis", sc.table_number, slug,
                           f"Table {sc.table_number}: {sc.title} waypoints")
    return out


# published values of the ground-risk paper (Tables 4 and 5), shown beside ours
GROUNDRISK_PAPER = {
    "direct": {"risk": 3.8376e-08, "time_s": 254.4},
    "risk_minimised": {"risk": 1.9066e-09, "time_s": 309.4},
}


def groundrisk_table02(vehicle) -> pd.DataFrame:
    """Table 2: failure rate per flight hour by weight class."""
    return pd.DataFrame([{"weight_category": c.name, "max_mass_kg": c.max_mass_kg,
                          "failure_rate_per_flight_hour": c.failure_rate_per_h} for c in vehicle.weight_classes])


def groundrisk_table03(vehicle) -> pd.DataFrame:
    """Table 3: vehicle and mission parameters."""
    v = vehicle
    rows = [
        ("Weight", f"{v.mass_kg:g} kg"),
        ("Frontal area", f"{v.frontal_area_m2:g} m^2"),
        ("Drag coefficient", f"N({v.cd_mean:g}, {v.cd_sd:g})"),
        ("Horizontal speed", f"N({v.speed_mean_mps:g}, {v.speed_sd_mps:g}) m/s"),
        ("Vertical speed", f"N({v.vs_mean_mps:g}, {v.vs_sd_mps:g}) m/s"),
        ("Height", f"N({v.height_mean_m:g}, {v.height_sd_m:g}) m"),
        ("Flight direction", "U(0, 2pi) rad"),
        ("Wind direction", "U(0, 2pi) rad"),
        ("Wind speed", f"Rayleigh({v.wind_rayleigh_sigma_mps:.11g}) m/s"),
    ]
    return pd.DataFrame(rows, columns=["parameter", "value"])


def groundrisk_tables(vehicle, scores, folder: Path) -> list[Path]:
    out = write_table(groundrisk_table02(vehicle), folder, "groundrisk", 2, "failure_rates",
                      "Table 2: nominal failure rates by weight class")
    out += write_table(groundrisk_table03(vehicle), folder, "groundrisk", 3, "parameters",
                       "Table 3: vehicle and mission parameters")
    t4 = pd.DataFrame([{"path": n, "risk_per_operation": s.total, "risk_paper": GROUNDRISK_PAPER[n]["risk"]}
                       for n, s in scores.items()])
    t5 = pd.DataFrame([{"path": n, "flight_time_s": round(s.time, 3), "flight_time_paper_s": GROUNDRISK_PAPER[n]["time_s"]}
                       for n, s in scores.items()])
    out += write_table(t4, folder, "groundrisk", 4, "path_risk", "Table 4: ground risk per operation (fatalities)")
    out += write_table(t5, folder, "groundrisk", 5, "flight_time", "Table 5: flight time")
    return out
