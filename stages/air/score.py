"""score: the thesis cost of every flown resolution and the chosen one; the formula and the selection
rule are ``models.air.resolution.thesis_cost`` (docs/models.md A7, A6), this stage counts the steps they take.
"""

from __future__ import annotations

from dataclasses import replace

import pandas as pd

from models.air.resolution import thesis_cost
from stages.air import recover as rec_stage
from stages.air import resolve as res

COLUMNS = [
    "resolution",
    "cost",
    "cost_thesis",
    "cost_rank",
    "cost_holding",
    "cost_wcs",
    "n_preventive",
    "n_corrective",
    "n_warning",
    "n_lowc",
    "value",
    "return_offset_s",
    "chosen",
]


def components(r: rec_stage.Recovered, t_start: float, cost, pre_counts=(0, 0, 0, 0)) -> dict:
    """The cost terms of one flown resolution; F_wcs over the steps after the manoeuvre start up to the
    end of the flight (``cost.wcs_until = end``) or the return start (``return``), plus the nominal
    steps from the first alert to the manoeuvre start when ``cost.wcs_from = alert``."""
    hold = r.t_return - t_start
    w = r.wcs[1:]
    if cost.wcs_until == "return":
        w = w[r.t[1:] < r.t_return]
    n = [int((w == s).sum()) for s in (1, 2, 3, 4)]
    if cost.wcs_from == "alert":
        n = [a + b for a, b in zip(n, pre_counts)]
    rank = getattr(cost.rank, res.RANK_KEY[r.name])
    terms = thesis_cost.cost(rank, hold, n, cost.w_rank, cost.w_ht, cost.w_wcs, cost.lookahead_s)
    return {
        "cost_rank": terms.rank,
        "cost_holding": terms.holding,
        "cost_wcs": terms.wcs,
        "cost": terms.total,
        "n_preventive": n[0],
        "n_corrective": n[1],
        "n_warning": n[2],
        "n_lowc": n[3],
    }


select = thesis_cost.select  # the thesis' three rules (models.air.resolution.thesis_cost)


def run(recovered: tuple, resolved: res.Resolve, case_key: str, cost) -> pd.DataFrame:
    if not recovered:
        return pd.DataFrame(columns=COLUMNS)
    published = (cost.published or {}).get(case_key, {})
    rows = []
    for r in recovered:
        row = {
            "resolution": r.name,
            **components(r, resolved.ctx.t_alert, cost, resolved.ctx.pre_counts),
            "cost_thesis": published.get(res.THESIS_TYPE.get(r.kind, ""), float("nan")),
            "value": r.value,
            "return_offset_s": r.return_offset_s,
            "conflict": r.conflict,
        }
        rows.append(row)
    k = select(rows)
    frame = pd.DataFrame(rows)
    frame["chosen"] = [i == k for i in range(len(rows))]
    return frame[COLUMNS + ["conflict"]]


WCS_WINDOWS = (("manoeuvre", "end"), ("manoeuvre", "return"), ("alert", "end"), ("alert", "return"))


def variants(recovered: tuple, resolved: res.Resolve, case_key: str, cost) -> pd.DataFrame:
    """The cost table under every F_wcs window (``cost.wcs_from`` x ``cost.wcs_until``) for the same
    flights: what ``experiment=thesis_interpretation`` scores without flying them again."""

    frames = [
        run(recovered, resolved, case_key, replace(cost, wcs_from=f, wcs_until=t)).assign(wcs_from=f, wcs_until=t)
        for f, t in WCS_WINDOWS
    ]
    return pd.concat(frames, ignore_index=True)
