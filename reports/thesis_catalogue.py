"""The thesis' tables and figures in the paper index: the configuration tables, each case's
waypoint and cost tables and figures, and the concept drawings."""

from __future__ import annotations

from reports.paper_entries import CONCEPT, Entry
from reports.paper_judges import (
    case4_altitude,
    case_return_offsets,
    drawn,
    from_config,
    thesis_costs,
    thesis_table01,
)

CASE1_GROUND_SPEED = (
    "the thesis' ground-speed resolution (cost 8.57e5: it clears, then re-enters the "
    "conflict) has no counterpart: DAIDALUS gives no ground-speed resolution in this head-on geometry (both "
    "speed directions stay NEAR / MID from 10 to 700 kt at the alert), so none is flown; the clear-then-"
    "re-enter pattern shows in Cases 2-5's gs_up (LoWC after the return)"
)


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


def thesis() -> list[Entry]:
    """The thesis' entries, tables first."""
    return sorted(_thesis_tables() + _thesis_figures(), key=lambda e: (e.what != "table", e.number))
