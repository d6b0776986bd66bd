"""The judges of the documents' tables and figures (``reports.paper_catalogue``): each reads our
file(s) of an entry and returns ``(status, ours vs published)``; the statuses are the catalogue's.

Published numbers reach a judge through our tables (the ``cost_thesis``, ``risk_paper``,
``rmse_paper_m`` and ``paper`` columns the configs carry), so a judge compares columns of one file
and holds no numbers of its own.
"""

from __future__ import annotations

import numpy as np
import pandas as pd


def from_config(source: str):
    """A table of inputs: it prints the config the run used, which carries the document's values."""

    def judge(paths):
        return "reproduced", f"input values, printed from {source}"

    return judge


TYPE_OF = {"track": "Track", "gs": "Ground Speed", "vs": "Vertical Speed", "alt": "Altitude", "tcas": "TCAS RA"}


def _costs_by_type(frame: pd.DataFrame) -> pd.DataFrame:
    """Per resolution type: our least cost over its two directions and the thesis' cost."""
    f = frame.assign(type=frame.resolution.str.split("_").str[0].map(TYPE_OF))
    return f.groupby("type", sort=False).agg(ours=("cost", "min"), thesis=("cost_thesis", "first"))


def thesis_costs(paths):
    """Tables 5, 7, 9, 11, 13: ours beside the thesis' cost per type; mean |log10(ours / thesis)|."""
    frame = pd.read_csv(paths[0])
    by = _costs_by_type(frame)
    chosen = frame[frame.chosen].resolution.iloc[0]
    cells = ", ".join(f"{t} {r.ours:.4g} vs {r.thesis:.4g}" for t, r in by.iterrows())
    missing = [t for t in ("Altitude", "Track", "Vertical Speed", "Ground Speed") if t not in by.index]
    score = float(np.mean(np.abs(np.log10(by.ours / by.thesis))))
    same_choice = chosen.startswith("track")
    status = "reproduced" if score < np.log10(1.05) and same_choice and not missing else "differs"
    text = (
        f"{cells}{'; no ' + ', '.join(missing) + ' resolution in ours' if missing else ''}; "
        f"mean |log10(ours/thesis)| {score:.2f}; chosen {chosen} (thesis: Track{', holds' if same_choice else ''})"
    )
    return status, text


def thesis_table01(paths):
    f = pd.read_csv(paths[0]).set_index("alert")
    hmd = f.hmd_ft.iloc[0]
    return (
        "reproduced",
        f"printed from conf/detector/do365.yaml; HMD* = DTHR 0.66 nmi = {hmd:g} ft (Table 1 rounds "
        "it to 4000 ft); Warning early time 35 s as Table 1 (DAIDALUS' 55 s is the alerter's, "
        "named apart)",
    )


# --8<-- [start:howto_judge]
def groundrisk_table04(paths):
    f = pd.read_csv(paths[0]).set_index("path")
    ours = f.risk_per_operation.direct / f.risk_per_operation.risk_minimised
    paper = f.risk_paper.direct / f.risk_paper.risk_minimised
    return "differs", (
        f"direct {f.risk_per_operation.direct:.3g} vs {f.risk_paper.direct:.3g}, risk-minimised "
        f"{f.risk_per_operation.risk_minimised:.3g} vs {f.risk_paper.risk_minimised:.3g}: reduction "
        f"{ours:.2f}x vs {paper:.1f}x (synthetic building cover and roads; see docs/results/ground.md)"
    )


# --8<-- [end:howto_judge]


def groundrisk_table05(paths):
    f = pd.read_csv(paths[0]).set_index("path")
    ours = f.flight_time_s.risk_minimised / f.flight_time_s.direct - 1
    paper = f.flight_time_paper_s.risk_minimised / f.flight_time_paper_s.direct - 1
    return "differs", (
        f"direct {f.flight_time_s.direct:.1f} s vs {f.flight_time_paper_s.direct:.1f} s, risk-minimised "
        f"{f.flight_time_s.risk_minimised:.1f} s vs {f.flight_time_paper_s.risk_minimised:.1f} s: "
        f"+{100 * ours:.0f} % vs +{100 * paper:.0f} % time"
    )


def ship_table04(paths):
    f = pd.read_csv(paths[0]).set_index("axis")
    inside = all(f.rmse_min_m[a] <= f.rmse_paper_m[a] <= f.rmse_max_m[a] for a in f.index)
    cells = ", ".join(
        f"{a}: {f.rmse_mean_m[a]:.2f} +/- {f.rmse_sd_m[a]:.2f} m (range {f.rmse_min_m[a]:.2f}-"
        f"{f.rmse_max_m[a]:.2f}, {f.runs[a]} seeds) vs {f.rmse_paper_m[a]:.2f} m"
        for a in f.index
    )
    return ("reproduced" if inside else "differs"), (
        f"{cells}; the paper's single run {'lies inside' if inside else 'lies outside'} our seed range"
    )


def ship_table05(paths):
    f = pd.read_csv(paths[0])
    diff = f[f.paper != "as ours"]
    if diff.empty:
        return "reproduced", "every value as the paper's"
    return "differs", "; ".join(
        f"{r.parameter}: ours {r.value}, paper {r.paper}" for r in diff.itertuples()
    ) + " (both named in conf/solver/nmpc_colregs.yaml)"


def drawn(finding: str = ""):
    def judge(paths):
        return "drawn", finding

    return judge


def case_return_offsets(paths):
    """Figs. 37-38: does the chosen resolution's return before the CPA bring alerts back?"""
    search = pd.read_csv(paths[1])
    costs = pd.read_csv(paths[2])
    chosen = costs[costs.chosen].resolution.iloc[0]
    s = search[search.resolution == chosen].set_index("return_offset_s")
    parts = [
        f"CPA{o:+.0f} s {'conflict' if s.conflict[o] else 'clear'} (max WCS {s.max_wcs[o]})"
        for o in (-5.0, -10.0)
        if o in s.index
    ]
    return "drawn", (f"{chosen}: {', '.join(parts)}; thesis: alerts again at both CPA-5 s and CPA-10 s")


def case4_altitude(paths):
    costs = pd.read_csv(paths[1])
    alt = costs[costs.resolution.str.startswith("alt")]
    left = ", ".join(f"{r.resolution}: {r.n_preventive} preventive steps" for r in alt.itertuples())
    holds = (alt.n_preventive > 0).all()
    return (
        "drawn",
        f"{left}; thesis: preventive alerts remain after the altitude manoeuvre ({'holds' if holds else 'does not hold'})",
    )
