"""The thesis interpretation study: which reading of the unpublished choices reproduces Tables 5-13.

    python run.py -m experiment=thesis_interpretation      # the multirun, then the report
    python -m pipeline.studies.thesis SWEEP_DIR              # the report again over a finished sweep

The multirun flies the five cases under every combination of the choices that change the flights
(``cost.conflict_wcs``: what "still in conflict" means for the value steps and the return search;
``solver.manoeuvre.start`` / ``pilot_delay_s``: when the manoeuvre starts; ``edge_margin_steps``:
band edge or beyond it; ``recover.hold``: the return-time search around the CPA or hold until
clear, never before the CPA); each job's ``results/cost_variants.csv`` gives its costs under every F_wcs
window (``cost.wcs_from`` x ``cost.wcs_until``) for the same flights.  Each combination is scored
against the published costs:

* ``log_error``: mean over the cells both have of |log10(ours / thesis)|, ours the cheaper direction
  of each resolution type (the thesis prints one cost per type);
* ``missing_cells``: cells the thesis prints that ours lacks (no such resolution);
* the findings: track chosen in all five cases; Case 4's altitude resolution leaves preventive alerts
  (``case4_alt_preventive``: its F_wcs holds preventive steps and it is the highest-cost altitude row
  of the five cases, as 61.6 against 8.6); Case 1 has a
  ground-speed resolution that clears and re-enters (``case1_gs_reenters``); Case 1's chosen
  resolution conflicts when its return starts 5 s / 10 s before the CPA (``case1_return_minus5`` /
  ``minus10``: True / False, empty when the search did not fly that offset).

Writes ``<sweep>/thesis_interpretation.csv|md`` (one row per combination, best first) and
``thesis_interpretation.png``.
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd
from hydra.experimental.callback import Callback

from pipeline.aggregate import run_dirs, sweep_main
from reports import io
from reports.paper_judges import TYPE_OF

FLIGHT_KEYS = (
    "cost.conflict_wcs",
    "solver.manoeuvre.start",
    "solver.manoeuvre.pilot_delay_s",
    "solver.manoeuvre.edge_margin_steps",
    "recover.hold",
)
CHOICES = (*FLIGHT_KEYS, "wcs_from", "wcs_until")
TYPES = ("Altitude", "Track", "Vertical Speed", "Ground Speed")


def collect(sweep: Path) -> pd.DataFrame:
    """Every job's cost variants with its case and flight choices (from the job's own config)."""
    from omegaconf import OmegaConf  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it

    frames = []
    for run in run_dirs(Path(sweep)):
        f = run / "results" / "cost_variants.csv"
        if not ((run / "manifest.json").is_file() and f.is_file()):
            continue
        cfg = OmegaConf.load(run / ".hydra" / "config.yaml")
        choice = {k: str(OmegaConf.select(cfg, k)) for k in FLIGHT_KEYS}
        case = cfg.scenario.tables.label
        search = next((run / "tables").glob("thesis_recovery_search_*.csv"), None)
        frame = pd.read_csv(f).assign(case=case, **choice)
        if search is not None:
            s = pd.read_csv(search)
            for off in (-5.0, -10.0):
                hit = s[s.return_offset_s == off].set_index("resolution").conflict
                frame[f"conflict_at_{-int(off)}"] = frame.resolution.map(hit)
        frames.append(frame)
    if not frames:
        raise SystemExit(f"error: {sweep}: no job with results/cost_variants.csv")
    return pd.concat(frames, ignore_index=True)


def score(group: pd.DataFrame) -> dict:
    """The fit of one combination (all five cases) to the published tables, and its findings."""
    g = group.assign(type=group.resolution.str.split("_").str[0].map(TYPE_OF))
    cells = g.groupby(["case", "type"]).agg(ours=("cost", "min"), thesis=("cost_thesis", "first")).reset_index()
    errs = np.abs(np.log10(cells.ours / cells.thesis))
    chosen = g[g.chosen]
    n_cases = g.case.nunique()
    alt = g[g.type == "Altitude"].groupby("case").cost.min()
    c4 = g[(g.case == "case4") & (g.type == "Altitude")]
    c1 = g[g.case == "case1"]
    c1_chosen = c1[c1.chosen]
    gs1 = c1[c1.type == "Ground Speed"]

    def at(col):
        v = c1_chosen[col].iloc[0] if len(c1_chosen) and col in c1_chosen else np.nan
        return None if pd.isna(v) else bool(v)

    return {
        "cases": n_cases,
        "log_error": float(errs.mean()),
        "cells": len(cells),
        "missing_cells": n_cases * len(TYPES) - len(cells),
        "track_chosen_all": bool(len(chosen) == n_cases and chosen.resolution.str.startswith("track").all()),
        "case4_alt_preventive": bool(len(c4) and (c4.n_preventive > 0).any() and alt.idxmax() == "case4"),
        "case1_gs_reenters": bool(len(gs1) and ((gs1.n_lowc > 0) | gs1.conflict).any()),
        "case1_return_minus5": at("conflict_at_5"),
        "case1_return_minus10": at("conflict_at_10"),
        "case1_chosen": c1_chosen.resolution.iloc[0] if len(c1_chosen) else "",
    }


def report(sweep: Path) -> pd.DataFrame:
    data = collect(sweep)
    rows = [{**dict(zip(CHOICES, key)), **score(g)} for key, g in data.groupby(list(CHOICES), sort=True)]
    frame = pd.DataFrame(rows)
    findings = [
        "track_chosen_all",
        "case4_alt_preventive",
        "case1_gs_reenters",
        "case1_return_minus5",
        "case1_return_minus10",
    ]
    frame["findings_held"] = frame[findings].apply(lambda r: int(sum(bool(v) for v in r)), axis=1)
    frame = frame.sort_values(["log_error", "findings_held"], ascending=[True, False], ignore_index=True)
    io.write_csv(sweep / "thesis_interpretation.csv", frame)
    io.write_text(sweep / "thesis_interpretation.md", frame.to_markdown(index=False, floatfmt=".3g") + "\n")
    figure(frame, sweep / "thesis_interpretation.png")
    return frame


DEFAULT = {
    "cost.conflict_wcs": 4,
    "solver.manoeuvre.start": "first_alert",
    "solver.manoeuvre.pilot_delay_s": 0.0,
    "solver.manoeuvre.edge_margin_steps": 3.0,
    "recover.hold": "until_return",
    "wcs_from": "manoeuvre",
    "wcs_until": "end",
}  # the shipped


def _label(r) -> str:
    """'C4 alert+0s m3 ret manoe-end': conflict WCS, start + delay, margin steps, hold, F_wcs window."""
    start = "corr" if r["solver.manoeuvre.start"] == "first_corrective" else "alert"
    shipped = all(str(r[k]) == str(v) or _num(r[k]) == _num(v) for k, v in DEFAULT.items())
    return (
        f"C{r['cost.conflict_wcs']} {start}+{float(r['solver.manoeuvre.pilot_delay_s']):g}s "
        f"m{float(r['solver.manoeuvre.edge_margin_steps']):g} {'clr' if 'clear' in r['recover.hold'] else 'ret'} "
        f"{r.wcs_from[:5]}-{r.wcs_until}"
        f"{' [shipped]' if shipped else ''}"
    )


def _num(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return v


def figure(frame: pd.DataFrame, path: Path, dpi: int = 120) -> Path:
    import matplotlib  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    fig, ax = plt.subplots(figsize=(9, 0.28 * len(frame) + 1.6))
    y = np.arange(len(frame))[::-1]
    colours = plt.get_cmap("viridis")(frame.findings_held / 5.0)
    ax.barh(y, frame.log_error, color=colours)
    for yy, r in zip(y, frame.itertuples()):
        ax.text(r.log_error, yy, f" {r.findings_held}/5, missing {r.missing_cells}", va="center", fontsize=7)
    ax.set_yticks(y, [_label(r) for _, r in frame.iterrows()], fontsize=7)
    ax.set_xlabel("Mean |log10(ours / thesis)| over the cost cells of Tables 5-13 [-]")
    ax.set_title("Thesis interpretation study: fit of each combination (colour: findings held of 5)")
    ax.grid(alpha=0.3, axis="x")
    return io.save_figure(path, fig, dpi)


class InterpretationReport(Callback):
    def on_multirun_end(self, config, **kwargs) -> None:
        sweep = Path(config.hydra.sweep.dir)
        if sweep.is_dir():
            best = report(sweep).iloc[0]
            print(
                f"interpretation: {sweep / 'thesis_interpretation.md'} (best: {_label(best)}, "
                f"log error {best.log_error:.3f}, {best.findings_held}/5 findings)"
            )


def main(argv=None) -> int:
    return sweep_main(
        argv,
        "pipeline.studies.thesis",
        __doc__,
        "the multirun dir of python run.py -m experiment=thesis_interpretation",
        lambda sweep, a: report(sweep).head(10).to_markdown(index=False, floatfmt=".3g"),
    )


if __name__ == "__main__":
    sys.exit(main())
