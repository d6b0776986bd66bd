"""The three documents' tables and figures, each with the file of ours that reproduces it and a
judge that compares the two (``experiment=paper`` -> ``outputs/paper/index.md``).

The judges are ``reports.paper_judges``.  An entry names the ``experiment=paper`` job (``conf/paper_job/<job>.yaml``) whose run writes the
file.  A judge reads our file(s) and returns ``(status, ours vs published)``; the statuses are

* ``reproduced`` -- our values equal the document's (for a table of inputs: printed from the config);
* ``differs`` -- computed, not equal; the text gives both sides;
* ``drawn`` -- a figure of ours from the run's data (the text names the finding it shows);
* ``not reproducible`` -- a concept drawing, flow chart or photograph: no data to regenerate it from.

Published numbers come from the documents through the scenario / solver configs (``cost_thesis``,
``risk_paper``, ``rmse_paper_m`` and ``paper`` columns of our tables), so a judge compares columns
of one file and holds no numbers of its own.
"""

from __future__ import annotations

from reports.paper_entries import CONCEPT, Entry
from reports.paper_judges import (
    drawn,
    from_config,
    groundrisk_table04,
    groundrisk_table05,
    ship_table04,
    ship_table05,
)
from reports.thesis_catalogue import thesis

GROUND_FIGS = {
    4: ("2D PDF of the ground impact point", "groundrisk_fig04_impact_pdf.png"),
    5: ("probability of fatality against impact energy", "groundrisk_fig05_fatality_curve.png"),
    7: ("population map of Daejeon", "groundrisk_fig07_population.png"),
    8: ("building-cover ratio map", "groundrisk_fig08_building_cover.png"),
    9: ("car traffic map", "groundrisk_fig09_traffic.png"),
    10: ("people exposed to a UAV impact", "groundrisk_fig10_exposure.png"),
    11: ("ground risk map", "groundrisk_fig11_risk_map.png"),
    12: ("the two flight paths", "groundrisk_fig12_paths.png"),
    13: ("risk along each path", "groundrisk_fig13_risk_along_path.png"),
}
GROUND_NOTES = {
    4: "Monte Carlo of the ballistic descent (closed form, casex-checked)",
    8: "synthetic, seeded building cover (no open raster; GeoTIFF option for real data)",
    9: "synthetic, seeded road traffic (no open raster; GeoTIFF option for real data)",
}


def _ground() -> list[Entry]:
    g = "groundrisk_daejeon"
    out = [
        Entry(
            "groundrisk",
            "table",
            1,
            "open / specific / certified operations",
            g,
            ("groundrisk_table01_operation_categories",),
            from_config("the paper's Table 1 text (reports/tables.py)"),
        ),
        Entry(
            "groundrisk",
            "table",
            2,
            "nominal failure rates by weight class",
            g,
            ("groundrisk_table02_failure_rates",),
            from_config("conf/vehicle/talon_3p75kg.yaml"),
        ),
        Entry(
            "groundrisk",
            "table",
            3,
            "vehicle and mission parameters",
            g,
            ("groundrisk_table03_parameters",),
            from_config("conf/vehicle/talon_3p75kg.yaml"),
        ),
        # --8<-- [start:howto_entry]
        Entry(
            "groundrisk",
            "table",
            4,
            "ground risk of each path",
            g,
            ("groundrisk_table04_path_risk",),
            groundrisk_table04,
        ),
        # --8<-- [end:howto_entry]
        Entry(
            "groundrisk",
            "table",
            5,
            "flight time of each path",
            g,
            ("groundrisk_table05_flight_time",),
            groundrisk_table05,
        ),
    ]
    for k, t in (
        (1, "risk assessment procedure"),
        (2, "ground-risk concept"),
        (3, "fall-probability computation"),
        (6, "map databases used"),
    ):
        out.append(Entry("groundrisk", "figure", k, t, note=CONCEPT))
    for k, (t, f) in GROUND_FIGS.items():
        out.append(Entry("groundrisk", "figure", k, t, g, (f,), drawn(GROUND_NOTES.get(k, ""))))
    return sorted(out, key=lambda e: (e.what != "table", e.number))  # tables first, as for the thesis


def _ship() -> list[Entry]:
    h = "ship_head_on"
    out = [
        Entry(
            "ship",
            "table",
            1,
            "3-DOF USV parameters",
            h,
            ("ship_table01_usv_parameters",),
            from_config("conf/vehicle/usv_abdelaal.yaml"),
        ),
        Entry(
            "ship",
            "table",
            2,
            "unit-ball constant c_nz",
            h,
            ("ship_table02_cnz",),
            from_config("models/sea/pdaf.py (a mathematical constant)"),
        ),
        Entry(
            "ship",
            "table",
            3,
            "PDAF validation parameters",
            h,
            ("ship_table03_pdaf_parameters",),
            from_config("conf/detector/pdaf_radar.yaml"),
        ),
        Entry("ship", "table", 4, "PDAF position RMSE", h, ("ship_table04_pdaf_rmse",), ship_table04),
        Entry("ship", "table", 5, "simulation parameters", h, ("ship_table05_simulation_parameters",), ship_table05),
    ]
    for k, t in (
        (1, "classification of encounters"),
        (2, "closest point of approach"),
        (3, "model predictive control"),
        (4, "the event-triggered scheme"),
        (5, "USV coordinates"),
        (6, "NMPC with a moving obstacle"),
        (7, "risk computation"),
        (8, "COLREGs encounter situations"),
        (9, "PDAF flow chart"),
        (10, "gating"),
    ):
        out.append(Entry("ship", "figure", k, t, note=CONCEPT))
    out.append(
        Entry(
            "ship",
            "figure",
            11,
            "results of the PDAF",
            h,
            ("ship_fig11_pdaf.png",),
            drawn("one seeded validation run; the RMSE over seeds is Table 4"),
        )
    )
    for k, (job, t) in (
        (12, ("ship_head_on", "head-on")),
        (13, ("ship_crossing", "crossing")),
        (14, ("ship_overtaking", "overtaking")),
    ):
        out.append(
            Entry(
                "ship",
                "figure",
                k,
                f"{t} encounter",
                job,
                (f"{job}_trajectories.png", f"{job}_distance.png"),
                drawn("our own coordinates (the paper gives none): conf/scenario/" + job + ".yaml"),
            )
        )
    return sorted(out, key=lambda e: (e.what != "table", e.number))  # tables first, as for the thesis


def catalogue() -> list[Entry]:
    """Every table and figure of the three documents, in document order (tables first)."""
    return thesis() + _ground() + _ship()
