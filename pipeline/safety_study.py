"""The safety study over every batch of a sweep: ``safety_metrics.csv`` and its figures.

    python -m pipeline.safety_study SWEEP_DIR

Reads each finished job's ``results/encounters.parquet`` (``experiment=safety_uncor``: one job per
batch), groups the jobs by their overrides other than ``scenario.batch`` (a sweep over
``solver.delay_s`` is one group per delay) and writes into the sweep dir:

* ``safety_metrics.csv|md|tex``: per group and event (``nmac``, ``lowc``) the weighted probability
  unmitigated and mitigated, the ratio and its 95 % percentile-bootstrap interval over all the
  group's encounters (``stages.safety.metrics``);
* ``safety_weight_check.csv|md|tex``: the weighted share of the 500 ft / 100 ft box at the TCA
  against its nominal probability;
* ``safety_alerting.csv|md|tex``: the alerting outcomes;
* ``safety_ratios.png`` (ratios against the swept value), ``safety_miss_distances.png`` and
  ``safety_alert_lead_time.png`` (the first group's encounters).

A group whose batches are not all finished is reported with the batches it has and named in a
warning; a batch appearing twice is an error.
"""

from __future__ import annotations

import logging
import sys
from pathlib import Path

import pandas as pd
from hydra.experimental.callback import Callback

from pipeline.aggregate import job_overrides, run_dirs
from reports import tables
from stages.safety import metrics

log = logging.getLogger("pipeline")

BATCH = "scenario.batch"
FRAME = "results/encounters.parquet"
# the columns the study reads (of about 30): memory of 10^6 encounters stays near 130 MB
COLUMNS = (
    ["encounter", "batch", "weight", "hmd_ft", "vmd_ft", "alert_outcome", "alert_lead_s"]
    + [f"{c}_{tag}" for c in ("nmac", "lowc") for tag in ("unmitigated", "mitigated")]
    + ["min_h_unmitigated_ft", "min_h_mitigated_ft"]
)


def _config(job: Path) -> dict:
    """The job's resolved config (``config_resolved.yaml``): every value it ran with."""
    import yaml

    return yaml.safe_load((job / "config_resolved.yaml").read_text())


def collect(sweep: Path) -> dict:
    """``{group label: (frame of its encounters, scenario config of its first job, its swept values)}``;
    the groups are the jobs' values of the overrides that vary across the sweep, ``scenario.batch``
    aside."""
    jobs = []
    for job in run_dirs(sweep):
        if (job / "manifest.json").is_file() and (job / FRAME).is_file():
            jobs.append((job, {k: v for k, v in job_overrides(job).items() if k != BATCH}))
    keys = sorted({k for _, over in jobs for k in over})
    swept = [k for k in keys if len({over.get(k) for _, over in jobs}) > 1]
    groups: dict = {}
    for job, over in jobs:
        value = tuple(over.get(k) for k in swept)
        groups.setdefault(value, []).append(job)
    out = {}
    for value, members in sorted(groups.items(), key=lambda kv: [_order(v) for v in kv[0]]):
        label = ", ".join(f"{k}={v}" for k, v in zip(swept, value)) or "all batches"
        frame = pd.concat([pd.read_parquet(j / FRAME, columns=COLUMNS) for j in members], ignore_index=True)
        if frame.encounter.duplicated().any():
            raise SystemExit(f"error: {sweep}: group '{label}' has a batch twice; expected one job per batch")
        cfg = _config(members[0])
        missing = sorted(set(range(int(cfg["scenario"]["n_batches"]))) - set(frame.batch.unique().tolist()))
        if missing:
            log.warning("group '%s': batches %s not finished; reported without them", label, missing)
        out[label] = (frame, cfg, dict(zip(swept, value)))
    return out


def _order(v):
    try:
        return (0, float(v), "")
    except (TypeError, ValueError):
        return (1, 0.0, str(v))


def report(sweep: Path) -> list[Path]:
    sweep = Path(sweep)
    groups = collect(sweep)
    if not groups:
        raise SystemExit(f"error: {sweep}: no finished safety job ({FRAME}) found")
    swept = sorted({k for _, _, values in groups.values() for k in values})
    rows, checks, alerts = [], [], []
    for label, (frame, cfg, values) in groups.items():
        sc = cfg["scenario"]
        seed, n_boot = int(sc["seed"]), int(sc["n_bootstrap"])
        extra = {"group": label, **values, "batches": frame.batch.nunique()}
        rows.append(metrics.safety_metrics(frame, n_boot, seed).assign(**extra))
        box = metrics.weight_check(frame, sc["pairing"]["hmd"]["max_ft"], sc["pairing"]["vmd"]["max_ft"], n_boot, seed)
        checks.append(box.assign(**extra))
        alerts.append(metrics.alerting(frame).assign(**extra))
    first = next(iter(groups.values()))
    title = first[1]["scenario"]["title"] or first[1]["scenario"]["name"]
    dpi = int(first[1]["plot"]["dpi"])
    lead = metrics.COLUMNS
    table = pd.concat(rows, ignore_index=True)
    table = table[lead + [c for c in table.columns if c not in lead]]
    files = tables.write_named(table, sweep, "safety_metrics", f"{title}: risk ratio and LoWC ratio")
    files += tables.write_named(pd.concat(checks, ignore_index=True), sweep, "safety_weight_check", title)
    files += tables.write_named(pd.concat(alerts, ignore_index=True), sweep, "safety_alerting", title)
    from stages.safety import plot

    files += plot.draw_ratios(table, swept[0] if len(swept) == 1 else "group", "safety", title, sweep, dpi)
    files += plot.draw(first[0], "safety", f"{title} ({next(iter(groups))})", sweep, dpi)
    return files


class SafetyReport(Callback):
    """Hydra callback of ``experiment=safety_uncor``: the study's tables and figures at the end of the sweep."""

    def on_multirun_end(self, config, **kwargs) -> None:
        sweep = Path(config.hydra.sweep.dir)
        if not sweep.is_dir():
            return
        try:
            files = report(sweep)
        except SystemExit as exc:
            sys.stderr.write(f"{exc}\n")
            return
        print(f"safety: {sweep / 'safety_metrics.csv'} ({len(files)} files)")


def main(argv=None) -> int:
    from pipeline.aggregate import sweep_main

    return sweep_main(
        argv,
        "pipeline.safety_study",
        __doc__,
        "a Hydra multirun dir of experiment=safety_uncor",
        lambda sweep, a: f"safety: {report(sweep)[0]}",
    )


if __name__ == "__main__":
    sys.exit(main())
