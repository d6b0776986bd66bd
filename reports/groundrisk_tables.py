"""The ground-risk paper's tables (1-5): the operation categories, the vehicle, the descent model and
the paths' risk and time beside the published values."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from reports.tables import write_table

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
