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

from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

from reports.paper_judges import (
    case4_altitude,
    case_return_offsets,
    drawn,
    from_config,
    groundrisk_table04,
    groundrisk_table05,
    ship_table04,
    ship_table05,
    thesis_costs,
    thesis_table01,
)


@dataclass(frozen=True)
class Entry:
    doc: str  # thesis | groundrisk | ship
    what: str  # table | figure
    number: int
    title: str
    job: str | None = None  # the experiment=paper job whose run writes the files; None: no data
    files: tuple = ()  # file names in that run's tables/ (stems: .csv/.md/.tex) or figures/ (.png)
    judge: Callable | None = None  # (paths: list[Path]) -> (status, ours vs published)
    note: str = ""  # the fixed text of an entry without a judge
    extra: dict = field(default_factory=dict)


DOC_TITLES = {
    "thesis": "UAV DAA fast-time simulation (thesis)",
    "groundrisk": "UAV ground risk model (2020 paper)",
    "ship": "Ship COLREGs NMPC with PDAF (paper)",
}

# ---------------------------------------------------------------------------------------------- entries

CASE1_GROUND_SPEED = (
    "the thesis' ground-speed resolution (cost 8.57e5: it clears, then re-enters the "
    "conflict) has no counterpart: DAIDALUS gives no ground-speed resolution in this head-on geometry (both "
    "speed directions stay NEAR / MID from 10 to 700 kt at the alert), so none is flown; the clear-then-"
    "re-enter pattern shows in Cases 2-5's gs_up (LoWC after the return)"
)

CONCEPT = "concept drawing or flow chart: no data to regenerate it from"

THESIS_CASES = {  # case -> (job, scenario name, table label, waypoint table, cost table, figure numbers)
    1: ("thesis_case1", "case1_head_on", "case1", 4, 5),
    2: ("thesis_case2", "case2_acute", "case2", 6, 7),
    3: ("thesis_case3", "case3_obtuse", "case3", 8, 9),
    4: ("thesis_case4", "case4_climb", "case4", 10, 11),
    5: ("thesis_case5", "case5_descent", "case5", 12, 13),
}
RES_FILES = {
    "Altitude": ("alt_up", "alt_down"),
    "Track": ("track_right", "track_left"),
    "Ground Speed": ("gs_up", "gs_down"),
    "Vertical Speed": ("vs_up", "vs_down"),
}


def _thesis_tables() -> list[Entry]:
    out = [
        Entry(
            "thesis",
            "table",
            1,
            "DWC alert thresholds and Well Clear Scores",
            "thesis_case1",
            ("thesis_table01_wcs_thresholds",),
            thesis_table01,
        ),
        Entry(
            "thesis",
            "table",
            2,
            "TCAS II sensitivity levels",
            "thesis_case1",
            ("thesis_table02_tcas_sensitivity_levels",),
            from_config("conf/tcas/v71.yaml"),
        ),
        Entry(
            "thesis",
            "table",
            3,
            "TCAS II RA types and vertical rates",
            "thesis_case1",
            ("thesis_table03_tcas_ra_types",),
            from_config("conf/tcas/v71.yaml"),
        ),
    ]
    for case, (job, _name, label, wp, cost) in THESIS_CASES.items():
        out.append(
            Entry(
                "thesis",
                "table",
                wp,
                f"Case {case} waypoints",
                job,
                (f"thesis_table{wp:02d}_{label}_waypoints",),
                from_config(f"conf/scenario/{_name}.yaml"),
            )
        )
        out.append(
            Entry(
                "thesis",
                "table",
                cost,
                f"Case {case} cost of each resolution",
                job,
                (f"thesis_table{cost:02d}_{label}_costs",),
                thesis_costs,
            )
        )
    return out


def _case_figures(case: int, first: int) -> list[Entry]:
    """Per case: the nominal trajectories, then per resolution type its trajectory and its WCS, then the
    chosen trajectory (Case 1: every resolution on one map, the four trajectories, the WCS per manoeuvre
    and the two earlier returns)."""
    job, name, label, _wp, cost = THESIS_CASES[case]
    costs = f"thesis_table{cost:02d}_{label}_costs"
    nominal = (f"{name}_trajectories.png", f"{name}_vertical_profile.png", f"{name}_wcs.png")
    climb = {
        4: "the intruder's climb 18,000 -> 30,000 ft in the vertical profile",
        5: "the intruder's descent 30,000 -> 18,000 ft in the vertical profile",
    }.get(case, "")
    out = [Entry("thesis", "figure", first, f"Case {case} nominal trajectories", job, nominal, drawn(climb))]
    n = first + 1
    if case == 1:
        out.append(
            Entry("thesis", "figure", n, "Case 1: the four resolutions", job, (f"{name}_resolutions_map.png",), drawn())
        )
        n += 1
        for kind in ("Altitude", "Track", "Ground Speed", "Vertical Speed"):
            files = tuple(f"{name}_resolution_{r}.png" for r in RES_FILES[kind])
            note = CASE1_GROUND_SPEED if kind == "Ground Speed" else ""
            out.append(Entry("thesis", "figure", n, f"Case 1 {kind} resolution", job, files, drawn(), note=note))
            n += 1
        out.append(
            Entry("thesis", "figure", n, "Case 1 WCS of each manoeuvre", job, (f"{name}_resolutions_wcs.png",), drawn())
        )
        for k, off in ((1, 5), (2, 10)):
            out.append(
                Entry(
                    "thesis",
                    "figure",
                    n + k,
                    f"Case 1 WCS with the return {off} s before the CPA",
                    job,
                    (f"{name}_return_offsets_wcs.png", f"thesis_recovery_search_{label}.csv", f"{costs}.csv"),
                    case_return_offsets,
                )
            )
        return out
    for kind in ("Altitude", "Track", "Ground Speed", "Vertical Speed"):
        files = tuple(f"{name}_resolution_{r}.png" for r in RES_FILES[kind])
        judge = drawn()
        if case == 4 and kind == "Altitude":
            files, judge = (*files, f"{costs}.csv"), case4_altitude
        out.append(Entry("thesis", "figure", n, f"Case {case} {kind} resolution", job, files, judge))
        out.append(
            Entry(
                "thesis",
                "figure",
                n + 1,
                f"Case {case} {kind} resolution WCS",
                job,
                tuple(f"{name}_resolution_{r}.png" for r in RES_FILES[kind]),
                drawn("WCS panel"),
            )
        )
        n += 2
    chosen = (f"{name}_resolutions_map.png",)
    out.append(Entry("thesis", "figure", n, f"Case {case} trajectory of the chosen resolution", job, chosen, drawn()))
    if case == 3:  # the thesis draws Case 3's chosen manoeuvre twice
        out.append(
            Entry(
                "thesis",
                "figure",
                n + 1,
                "Case 3 trajectory of the chosen resolution (second view)",
                job,
                chosen,
                drawn(),
            )
        )
    return out


THESIS_CONCEPT_FIGURES = {
    1: "UAV autonomy levels",
    2: "research flow",
    3: "DAC: computation before",
    4: "DAC: computation after",
    5: "protected zone",
    7: "distance-based conflict detection",
    8: "HiTL controller screen with a CA alert",
    9: "Well Clear definition",
    10: "TCAS TA display",
    11: "TCAS logic flow chart",
    12: "TCAS protection volume",
    18: "DAIDALUS structure",
    19: "constant-velocity projection",
    21: "DAIDALUS band conflict regions",
    23: "aircraft motion model",
    24: "lateral and longitudinal motion",
    25: "the modified motion model",
    26: "the rebuilt trajectory generator",
    27: "DAIDALUS conflict region and manoeuvres",
    28: "the least-cost manoeuvre",
    29: "the whole algorithm",
}


def _thesis_figures() -> list[Entry]:
    out = [Entry("thesis", "figure", k, t, note=CONCEPT) for k, t in THESIS_CONCEPT_FIGURES.items()]
    out.append(
        Entry(
            "thesis",
            "figure",
            6,
            "DAC: trajectories over time on the grid",
            "thesis_case1",
            ("case1_head_on_dac_grid.png",),
            drawn(
                "Case 1 on the thesis' 5 nmi grid at the first alert, when the intruder enters the "
                "ownship's 3 x 3 cells, and at the CPA (the default detector uses the exact reach grid)"
            ),
        )
    )
    tcas = ("case1_head_on_resolution_tcas_ra.png",)
    for k, t in (
        (13, "Positive RA"),
        (14, "Negative RA"),
        (15, "altitude crossing"),
        (16, "strengthening RA"),
        (17, "reversed RA"),
    ):
        finding = (
            "the RA that Case 1 issues, flown closed-loop (vertical profile)"
            if k == 13
            else "a concept drawing; the logic is tested in tests/models/test_tcas.py; ours draws only the RA an "
            "encounter issues (Fig. 13's panel)"
        )
        out.append(
            Entry(
                "thesis",
                "figure",
                k,
                t,
                "thesis_case1_tcas2",
                tcas if k == 13 else (),
                drawn(finding) if k == 13 else None,
                note="" if k == 13 else finding,
            )
        )
    out.append(
        Entry(
            "thesis",
            "figure",
            20,
            "DAIDALUS bands example",
            "thesis_case1",
            ("case1_head_on_bands.png",),
            drawn("Case 1 ownship bands at the first corrective alert"),
        )
    )
    out.append(
        Entry(
            "thesis",
            "figure",
            22,
            "DAIDALUS resolution example",
            "thesis_case1",
            ("case1_head_on_bands.png",),
            drawn("resolutions as dashed / dotted lines on the bands"),
        )
    )
    firsts = {1: 30, 2: 39, 3: 49, 4: 60, 5: 70}
    for case, first in firsts.items():
        out += _case_figures(case, first)
    return out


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
    thesis = sorted(_thesis_tables() + _thesis_figures(), key=lambda e: (e.what != "table", e.number))
    return thesis + _ground() + _ship()


def locate(entry: Entry, job_dirs: dict) -> list[Path]:
    """Our files of an entry in its job's run dir (tables: the CSV of a stem), in the entry's order."""
    run = job_dirs.get(entry.job)
    if run is None:
        return []
    found = []
    for name in entry.files:
        sub = "figures" if name.endswith(".png") else "tables"
        p = run / sub / (name if "." in name else f"{name}.csv")
        if p.is_file():
            found.append(p)
    return found
