"""Tables regenerated from the configs and results, as CSV + Markdown.

File names: ``<doc>_table<NN>_<slug>.csv|md`` with doc in
{thesis, groundrisk, ship}; the three documents number their tables
independently.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from config import air, experiment
from models import units as u
from reports import io

DOCS = ("thesis", "groundrisk", "ship")


def table_stem(doc: str, number: int, slug: str) -> str:
    if doc not in DOCS:
        raise ValueError(f"doc must be one of {DOCS}")
    return f"{doc}_table{number:02d}_{slug}"


def write_table(frame: pd.DataFrame, folder: Path, doc: str, number: int, slug: str, title: str = "") -> list[Path]:
    return write_named(frame, folder, table_stem(doc, number, slug), title)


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
    from config.resolvers import ra_logic_of
    from models.air.tcas import ra_types

    frame = pd.DataFrame(ra_types(ra_logic_of(t)))
    frame["vs_limit_fpm"] = frame.vs_limit_fpm.round(0) + 0.0
    frame["type"] = frame.corrective.map({True: "corrective", False: "preventive"})
    return frame[["ra", "sense", "vs_limit_fpm", "type", "pilot_delay_s", "accel_g"]]


_LATEX_SPECIAL = {
    "\\": r"\textbackslash{}",
    "&": r"\&",
    "%": r"\%",
    "$": r"\$",
    "#": r"\#",
    "_": r"\_",
    "{": r"\{",
    "}": r"\}",
    "~": r"\textasciitilde{}",
    "^": r"\textasciicircum{}",
}


def latex_escape(text: str) -> str:
    return "".join(_LATEX_SPECIAL.get(ch, ch) for ch in str(text))


def to_latex(frame: pd.DataFrame, title: str = "") -> str:
    """A booktabs table (pandas' ``Styler.to_latex``): numbers to 6 significant digits, text escaped,
    a missing value as the documents' dash; numeric columns right-aligned."""

    def cell(v):
        if isinstance(v, (bool, np.bool_)):
            return "yes" if v else "no"
        if isinstance(v, float):
            return "–" if v != v else f"{v:.6g}"
        return latex_escape(v)

    align = "".join(
        "r" if pd.api.types.is_numeric_dtype(frame[c]) and not pd.api.types.is_bool_dtype(frame[c]) else "l"
        for c in frame.columns
    )
    styler = frame.style.hide(axis="index").format(cell).format_index(escape="latex", axis=1)
    return styler.to_latex(hrules=True, column_format=align, caption=latex_escape(title) if title else None)


def write_named(frame: pd.DataFrame, folder: Path, stem: str, title: str = "") -> list[Path]:
    """A table under its own name (a user scenario's, or one that is not a document's): CSV, Markdown
    and LaTeX (booktabs)."""
    md = (f"**{title}**\n\n" if title else "") + frame.to_markdown(index=False) + "\n"
    folder = Path(folder)
    return [
        io.write_csv(folder / f"{stem}.csv", frame),
        io.write_text(folder / f"{stem}.md", md),
        io.write_text(folder / f"{stem}.tex", to_latex(frame, title)),
    ]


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
        "The RAs this project's TCAS II logic issues (models/air/tcas.py)",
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


# Table 5 values of the ship paper where ours differ (named in conf/solver/nmpc_colregs.yaml)
SHIP_PAPER_TABLE5 = {"T_cpa [s]": "10"}

# published values of the ground-risk paper (Tables 4 and 5), shown beside ours
GROUNDRISK_PAPER = {
    "direct": {"risk": 3.8376e-08, "time_s": 254.4},
    "risk_minimised": {"risk": 1.9066e-09, "time_s": 309.4},
}


# ground-risk paper Table 1: the EASA operation categories the paper places its risk model in (text, not a
# result of the model): category, risk level, what it requires
GROUNDRISK_TABLE1 = [
    (
        "Open",
        "low",
        "no involvement of the aviation authority; limitations (visual line of sight, maximum altitude, "
        "distance from airports and sensitive zones)",
    ),
    (
        "Specific",
        "increased",
        "safety risk assessment (JARUS SORA); airworthiness of the drone and competence of the "
        "staff based on that assessment",
    ),
    (
        "Certified",
        "high",
        "comparable to manned aviation: type certificate, certificate of airworthiness, noise "
        "certificate, approved organisations, licences",
    ),
]


def groundrisk_table01() -> pd.DataFrame:
    """Table 1: the open / specific / certified operation categories (the paper's context table)."""
    return pd.DataFrame(GROUNDRISK_TABLE1, columns=["operation_category", "risk", "summary"])


def groundrisk_table02(vehicle) -> pd.DataFrame:
    """Table 2: failure rate per flight hour by weight class."""
    return pd.DataFrame(
        [
            {
                "weight_category": c.name,
                "max_mass_kg": c.max_mass_kg,
                "failure_rate_per_flight_hour": c.failure_rate_per_h,
            }
            for c in vehicle.weight_classes
        ]
    )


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
    out = write_table(
        groundrisk_table01(),
        folder,
        "groundrisk",
        1,
        "operation_categories",
        "Table 1: open, specific and certified category operations",
    )
    out += write_table(
        groundrisk_table02(vehicle),
        folder,
        "groundrisk",
        2,
        "failure_rates",
        "Table 2: nominal failure rates by weight class",
    )
    out += write_table(
        groundrisk_table03(vehicle), folder, "groundrisk", 3, "parameters", "Table 3: vehicle and mission parameters"
    )
    # --8<-- [start:howto_frame]
    t4 = pd.DataFrame(
        [
            {"path": n, "risk_per_operation": s.total, "risk_paper": GROUNDRISK_PAPER[n]["risk"]}
            for n, s in scores.items()
        ]
    )
    # --8<-- [end:howto_frame]
    t5 = pd.DataFrame(
        [
            {"path": n, "flight_time_s": round(s.time, 3), "flight_time_paper_s": GROUNDRISK_PAPER[n]["time_s"]}
            for n, s in scores.items()
        ]
    )
    # --8<-- [start:howto_write]
    out += write_table(t4, folder, "groundrisk", 4, "path_risk", "Table 4: ground risk per operation (fatalities)")
    # --8<-- [end:howto_write]
    out += write_table(t5, folder, "groundrisk", 5, "flight_time", "Table 5: flight time")
    return out


SHIP_PAPER_RMSE = {"x": 5.78, "y": 5.34}  # paper Table 4 (one run)


def ship_tables(cfg, rmse: pd.DataFrame, folder: Path) -> list[Path]:
    from models.sea.pdaf import UNIT_BALL

    v, s, d = cfg.vehicle, cfg.solver, cfg.detector
    val = d.validation
    t1 = pd.DataFrame(
        [
            ("m1", v.m1_kg, "kg"),
            ("m2", v.m2_kg, "kg"),
            ("m3", v.m3_kgm2, "kg m^2"),
            ("d1", v.d1_kgps, "kg/s"),
            ("d2", v.d2_kgps, "kg/s"),
            ("d3", v.d3_kgm2ps, "kg m^2/s"),
        ],
        columns=["parameter", "value", "unit"],
    )
    t2 = pd.DataFrame([{"n_z": k, "c_nz": c} for k, c in UNIT_BALL.items()])
    t3 = pd.DataFrame(
        [
            ("P_D", val.p_detect),
            ("P_G", val.p_gate),
            ("lambda [1/m^2]", val.clutter_density),
            ("gamma", val.gate_gamma),
            ("x0", str(list(val.x0))),
            ("P0", f"{val.p0:g} I"),
            ("Q", f"{val.q_factor:g} G diag({val.accel_sd_mps2:g}^2, {val.accel_sd_mps2:g}^2) G^T"),
            ("R", f"diag({val.r_sd_m:g}^2, {val.r_sd_m:g}^2)"),
            ("Ts [s]", val.ts_s),
            ("duration [s]", val.steps * val.ts_s),
            (
                "clutter",
                f"Poisson count, uniform {2 * val.clutter_half_width_m:g} m square around the {val.clutter_center}",
            ),
        ],
        columns=["parameter", "value"],
    )
    t4 = pd.DataFrame(
        [
            {
                "axis": ax,
                "rmse_mean_m": rmse[f"rmse_{ax}"].mean(),
                "rmse_sd_m": rmse[f"rmse_{ax}"].std(ddof=1),
                "rmse_min_m": rmse[f"rmse_{ax}"].min(),
                "rmse_max_m": rmse[f"rmse_{ax}"].max(),
                "runs": len(rmse),
                "rmse_paper_m": SHIP_PAPER_RMSE[ax],
            }
            for ax in ("x", "y")
        ]
    )
    t5 = pd.DataFrame(
        [
            ("D_cpa [m]", s.d_cpa_m),
            ("T_cpa [s]", s.t_cpa_s),
            ("D_th [m]", s.d_th_m),
            ("N", s.horizon),
            ("lambda [1/m^2]", d.clutter_density),
            ("gamma", d.gate_gamma),
            ("P_D", d.p_detect),
            ("P_G", d.p_gate),
            ("Q", f"{d.q_factor:g} G diag({d.accel_sd_mps2:g}^2, {d.accel_sd_mps2:g}^2) G^T"),
            ("R", f"diag({d.r_sd_m:g}^2, {d.r_sd_m:g}^2)"),
            ("Q_MPC (u, v, r, x, y, psi)", f"diag[{s.q_u:g}, {s.q_v:g}, {s.q_r:g}, {s.q_x:g}, {s.q_y:g}, {s.q_psi:g}]"),
            ("R_MPC", f"diag[{s.r_tau_u:g}, {s.r_tau_r:g}]"),
            ("Ts [s]", s.ts_s),
        ],
        columns=["parameter", "value"],
    )
    t5["paper"] = t5.parameter.map(SHIP_PAPER_TABLE5).fillna("as ours")
    out = write_table(t1, folder, "ship", 1, "usv_parameters", "Table 1: USV model parameters")
    out += write_table(t2, folder, "ship", 2, "cnz", "Table 2: unit-ball constant c_nz of the validation volume")
    out += write_table(t3, folder, "ship", 3, "pdaf_parameters", "Table 3: PDAF validation parameters")
    out += write_table(
        t4, folder, "ship", 4, "pdaf_rmse", "Table 4: PDAF RMSE over seeds, beside the paper's single run"
    )
    out += write_table(t5, folder, "ship", 5, "simulation_parameters", "Table 5: simulation parameters")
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
