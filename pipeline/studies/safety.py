"""The safety study over every batch of a sweep: ``safety_metrics.csv`` and its figures.

    python -m pipeline.studies.safety SWEEP_DIR

Reads each finished job's ``results/encounters.parquet`` (``experiment=safety_uncor``: one job per
batch), groups the jobs by their overrides other than ``scenario.batch`` (a sweep over
``solver.delay_s`` is one group per delay) and writes into the sweep dir:

* ``safety_metrics.csv|md|tex``: per group and metric (``nmac``, ``nmac_unresolved``,
  ``nmac_induced``, ``lowc``, ``nmac_given_lowc``) the weighted probabilities unmitigated and
  mitigated and their ratio, each with its 95 % percentile-bootstrap interval over all the group's
  encounters, and the effective sample sizes (``stages.safety.metrics``);
* ``safety_weight_check.csv|md|tex``: when the sweep holds both ``scenario.pairing.proposal``
  values, each importance-sampled group against the nominal group of the same other values
  (probabilities and distributions; ``agrees`` per row); otherwise one row saying so;
* ``safety_sampling.csv|md|tex``: candidate pairs and rejections, summed over each group's jobs;
* ``safety_alerting.csv|md|tex``: the alerting outcomes;
* ``safety_ratios.png`` (ratios against the swept value), ``safety_miss_distances.png`` and
  ``safety_alert_lead_time.png`` (the first group's encounters).

Every file the study reads is checked against its job's ``manifest.json`` (SHA-256): an edited or
truncated file is one line naming the job and the file, and nothing is written.  What the manifest
vouches for is read with care too (a file hashed again after a hand or a bug wrote it): unreadable
YAML or parquet, a missing column, a NaN or negative weight, outcomes that are not true / false,
an empty sampling table — each is one line naming the file.  A job that failed
or did not finish, or a batch missing from a group, is one line too, unless the partial result is
asked for (``--allow-partial``; the table's ``batches_in`` column then lists the batches in it); a
batch appearing twice is an error.
"""

from __future__ import annotations

import hashlib
import json
import logging
import sys
from pathlib import Path

import pandas as pd
from hydra.experimental.callback import Callback

from config.safety import models as safety_models
from pipeline import aggregate
from pipeline.aggregate import job_overrides, run_dirs, sweep_main
from reports import tables
from stages.safety import metrics, plot

log = logging.getLogger("pipeline")

BATCH = "scenario.batch"
FRAME = "results/encounters.parquet"
SAMPLING = "tables/safety_sampling.csv"
PROPOSAL = "scenario.pairing.proposal"
# the columns the study reads (of about 30): memory of 10^6 encounters stays near 130 MB
COLUMNS = (
    ["encounter", "batch", "weight", "hmd_ft", "vmd_ft", "alert_outcome", "alert_lead_s"]
    + ["intruder_heading_deg", "rel_speed_tca_kt", "intruder_layer"]
    + [f"{c}_{tag}" for c in ("nmac", "lowc") for tag in ("unmitigated", "mitigated")]
    + ["min_h_unmitigated_ft", "min_h_mitigated_ft", "v_at_min_h_unmitigated_ft", "v_at_min_h_mitigated_ft"]
    + ["slowc_unmitigated", "slowc_mitigated"]
    + ["intruder_turn_before_tca", "intruder_vertical_before_tca"]
)


def _refuse(f: Path, why: str, expected: str):
    raise SystemExit(f"error: {f}: {' '.join(str(why).split())[:200]}; expected {expected}")


def _config(job: Path) -> dict:
    """The job's resolved config (``config_resolved.yaml``): every value it ran with."""
    import yaml  # lazy: start-up (yaml about 0.05 s to import), only this path needs it

    f = job / "config_resolved.yaml"
    try:
        cfg = yaml.safe_load(f.read_text())
        int(cfg["scenario"]["n_batches"])
    except (OSError, yaml.YAMLError, KeyError, TypeError, ValueError) as exc:
        _refuse(f, f"cannot read it ({type(exc).__name__}: {exc})", "the resolved config of a safety job")
    return cfg


def _frame(job: Path) -> pd.DataFrame:
    """The job's encounters, the columns the study reads, each of the kind it needs: a file the job's
    manifest vouches for can still be one that a bug or a hand wrote badly (and hashed again)."""
    import numpy as np  # lazy: start-up (numpy about 0.1 s to import), only this path needs it
    import pyarrow as pa  # lazy: start-up (pyarrow about 0.3 s to import), only this path needs it
    import pyarrow.parquet as pq  # lazy: start-up (pyarrow about 0.3 s to import), only this path needs it

    f = job / FRAME
    try:
        lacking = [c for c in COLUMNS if c not in pq.ParquetFile(f).schema_arrow.names]
        if lacking:
            _refuse(f, f"lacks the columns {lacking}", "every column of a safety job's encounter table")
        frame = pd.read_parquet(f, columns=list(COLUMNS))
    except (OSError, ValueError, pa.ArrowException) as exc:
        _refuse(f, f"cannot read it ({type(exc).__name__}: {exc})", "the encounter table its job wrote")
    w = pd.to_numeric(frame.weight, errors="coerce").to_numpy(float)
    if not (np.isfinite(w).all() and (w > 0).all()):  # the pairing's weights are positive (unit when nominal)
        bad = int(np.flatnonzero(~(np.isfinite(w) & (w > 0)))[0])
        _refuse(f, f"row {bad} has weight {w[bad]}", "finite, positive encounter weights")
    for c in COLUMNS:
        if c.startswith(("nmac_", "lowc_")) and frame[c].dtype != bool:
            _refuse(f, f"column {c} holds {frame[c].dtype} values", "true / false outcomes")
    return frame


def _sampling(job: Path) -> pd.DataFrame:
    f = job / SAMPLING
    try:
        table = pd.read_csv(f)
        counts = pd.to_numeric(table["count"], errors="raise")
        table["stage"].astype(str)
    except (OSError, ValueError, KeyError, pd.errors.ParserError) as exc:
        _refuse(f, f"cannot read it ({type(exc).__name__}: {exc})", "the sampling table its job wrote")
    if table.empty or not (counts >= 0).all():
        _refuse(f, "no rows, or a negative count", "the candidate and rejection counts of its job")
    return table


OVERRIDES = ".hydra/overrides.yaml"  # the job's overrides: they group and label it


def _verified(job: Path) -> None:
    """Every file the study reads from ``job`` has the SHA-256 its manifest recorded."""

    try:
        manifest = json.loads((job / "manifest.json").read_text())
        recorded = {**manifest["files"], **manifest.get("inputs", {})}
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        raise SystemExit(f"error: {job}: manifest.json unreadable; expected the manifest of a finished job") from None
    for name in (FRAME, SAMPLING, "config_resolved.yaml", OVERRIDES):
        f = job / name
        if name not in recorded:
            raise SystemExit(f"error: {job}: {name} is not in its manifest; expected a finished safety job")
        if not f.is_file() or hashlib.sha256(f.read_bytes()).hexdigest() != recorded[name]:
            raise SystemExit(
                f"error: {f}: differs from the SHA-256 its manifest recorded; expected the file the job wrote"
            )


def collect(sweep: Path, allow_partial: bool = False) -> dict:
    """``{group label: (frame of its encounters, config of its first job, its swept values, sampling)}``;
    the groups are the jobs' values of the overrides that vary across the sweep, ``scenario.batch``
    aside."""
    jobs = []
    for job in run_dirs(sweep):
        if not (job / "manifest.json").is_file():
            if not allow_partial:
                raise SystemExit(
                    f"error: {job}: failed or unfinished (no manifest); expected every job finished "
                    "(re-run it, or ask for a partial result with --allow-partial)"
                )
            log.warning("%s: failed or unfinished; left out", job)
            continue
        _verified(job)
        if not (job / ".hydra" / "overrides.yaml").is_file():
            _refuse(job / ".hydra" / "overrides.yaml", "missing", "the overrides Hydra wrote for the job")
        try:
            over = job_overrides(job)
        except Exception as exc:  # OmegaConf / YAML errors of a file no manifest vouches for
            _refuse(job / ".hydra" / "overrides.yaml", f"cannot read it ({type(exc).__name__})", "a list of overrides")
        jobs.append((job, {k: v for k, v in over.items() if k != BATCH}))
    keys = sorted({k for _, over in jobs for k in over})
    swept = [k for k in keys if len({over.get(k) for _, over in jobs}) > 1]
    groups: dict = {}
    for job, over in jobs:
        value = tuple(over.get(k) for k in swept)
        groups.setdefault(value, []).append(job)
    out = {}
    for value, members in sorted(groups.items(), key=lambda kv: [_order(v) for v in kv[0]]):
        label = ", ".join(f"{k}={v}" for k, v in zip(swept, value)) or "all batches"
        frame = pd.concat([_frame(j) for j in members], ignore_index=True)
        if frame.encounter.duplicated().any():
            raise SystemExit(f"error: {sweep}: group '{label}' has a batch twice; expected one job per batch")
        cfg = _config(members[0])
        _same_config(members, cfg, label)
        _plausible_weights(frame, members, label)
        sampling = pd.concat([_sampling(j) for j in members]).groupby("stage", sort=False, as_index=False)
        sampling = sampling["count"].sum()
        cand = float(sampling["count"].iloc[0])
        sampling["share_of_candidates"] = [
            c / cand if "redrawn" not in st else float("nan") for st, c in zip(sampling.stage, sampling["count"])
        ]
        missing = sorted(set(range(int(cfg["scenario"]["n_batches"]))) - set(frame.batch.unique().tolist()))
        if missing and not allow_partial:
            raise SystemExit(
                f"error: {sweep}: group '{label}' lacks batches {missing}; expected all "
                f"{cfg['scenario']['n_batches']} (or ask for a partial result with --allow-partial)"
            )
        if missing:
            log.warning("group '%s': batches %s not finished; reported without them", label, missing)
        out[label] = (frame, cfg, dict(zip(swept, value)), sampling)
    return out


MAX_WEIGHT = 1e9  # the pairing's importance weights stay far below (its proposal ratios are O(10), flux O(100) m/s)


def _flat(d: dict, prefix: str = "") -> dict:
    out = {}
    for k, v in d.items():
        key = f"{prefix}{k}"
        out |= _flat(v, key + ".") if isinstance(v, dict) else {key: v}
    return out


def _same_config(members: list, first: dict, label: str) -> None:
    """Every job of a group ran with the first one's config, its batch aside: a group pools batches of
    one study, never jobs run with other values."""
    ref = {k: v for k, v in _flat(first).items() if k != BATCH}
    for job in members[1:]:
        other = {k: v for k, v in _flat(_config(job)).items() if k != BATCH}
        if other != ref:
            key = next(k for k in sorted(set(ref) | set(other)) if ref.get(k) != other.get(k))
            _refuse(
                job / "config_resolved.yaml",
                f"group '{label}' pools it with {members[0].name}, run with {key}={ref.get(key)!r} against {other.get(key)!r}",
                "one config per group, the batch aside (re-run the sweep, or study the jobs apart)",
            )


def _plausible_weights(frame: pd.DataFrame, members: list, label: str) -> None:
    """The group's weights can give probabilities: a positive finite sum, none implausibly large."""
    import numpy as np  # lazy: start-up (numpy about 0.1 s to import), only this path needs it

    w = frame.weight.to_numpy(float)
    total = float(np.sum(w))
    if not (np.isfinite(total) and total > 0) or w.max() > MAX_WEIGHT:
        why = "weights summing to 0" if total == 0 else f"a weight of {w.max():g} (weights sum to {total:g})"
        _refuse(members[0] / FRAME, f"group '{label}' has {why}", f"positive encounter weights below {MAX_WEIGHT:g}")


def _order(v):
    try:
        return (0, float(v), "")
    except (TypeError, ValueError):
        return (1, 0.0, str(v))


def _weight_checks(groups: dict) -> pd.DataFrame:
    """Each importance-sampled group against the nominal group with the same other swept values."""
    by_values = {tuple(sorted(v.items())): (label, f, c) for label, (f, c, v, _) in groups.items()}
    rows = []
    for key, (label, frame, cfg) in by_values.items():
        values = dict(key)
        if values.get(PROPOSAL) != "importance":
            continue
        ref = by_values.get(tuple(sorted({**values, PROPOSAL: "nominal"}.items())))
        if ref is None:
            continue
        sc = cfg["scenario"]
        pr = sc["pairing"]
        check = metrics.weight_check(
            frame, ref[1], int(sc["n_bootstrap"]), int(sc["seed"]), pr["hmd"]["edges_ft"], pr["vmd"]["edges_ft"]
        )
        rows.append(check.assign(group=label, reference=ref[0]))
    if rows:
        return pd.concat(rows, ignore_index=True)
    return pd.DataFrame(
        [
            {
                "check": "no nominal reference in this sweep",
                "agrees": None,
                "how": f"sweep {PROPOSAL}=importance,nominal (the nominal run unweighted) to compare the two",
            }
        ]
    )


def _nmac_inside_lowc(sweep: Path, label: str, frame, cfg: dict) -> None:
    """An NMAC cylinder inside the loss-of-well-clear volume makes every NMAC a LoWC: a group whose
    encounters say otherwise was not written by this pipeline's definitions, and is refused."""
    det, sv, sc = cfg["detector"], cfg.get("surveillance") or {}, cfg["scenario"]
    index = sv.get("alerter_index") or det["alerter_index"]
    lv = det["alerters"][int(index) - 1]["levels"][int(det["corrective_level"]) - 1]
    if float(sc["nmac_horizontal_ft"]) > float(lv["dthr_nmi"]) * 6076.12 or float(sc["nmac_vertical_ft"]) > float(
        lv["zthr_ft"]
    ):
        return  # a box beyond the volume (the config warned): an NMAC may lie outside it
    for tag in ("unmitigated", "mitigated"):
        bad = frame.encounter[frame[f"nmac_{tag}"].astype(bool) & ~frame[f"lowc_{tag}"].astype(bool)]
        if len(bad):
            raise SystemExit(
                f"error: {sweep}: group '{label}': encounter {int(bad.iloc[0])} ({len(bad)} in all) has an NMAC "
                f"without a loss of well clear in its {tag} flight; expected none (the NMAC cylinder lies inside "
                "the corrective volume)"
            )


def _alerting(cfg: dict) -> tuple:
    """The pilot level's alerting and early alerting times (s) of a job's resolved config."""
    det, sv = cfg["detector"], cfg.get("surveillance") or {}
    index = sv.get("alerter_index") or det["alerter_index"]  # the sensor names the alerter (radar: 3)
    level = det["alerters"][int(index) - 1]["levels"][int(cfg["solver"]["level"]) - 1]
    return float(level["alerting_time_s"]), float(level["early_alerting_time_s"])


def report(sweep: Path, allow_partial: bool = False) -> list[Path]:
    sweep = Path(sweep)
    groups = collect(sweep, allow_partial)
    if not groups:
        raise SystemExit(f"error: {sweep}: no finished safety job ({FRAME}) found")
    swept = sorted({k for _, _, values, _ in groups.values() for k in values})
    rows, samplings, alerts, severities, classes = [], [], [], [], []
    for label, (frame, cfg, values, sampling) in groups.items():
        sc = cfg["scenario"]
        seed, n_boot = int(sc["seed"]), int(sc["n_bootstrap"])
        extra = {"group": label, **values, "batches": frame.batch.nunique()}
        if allow_partial:
            extra["batches_in"] = " ".join(str(b) for b in sorted(frame.batch.unique()))
        labels = metrics.event_labels(float(sc["nmac_horizontal_ft"]), float(sc["nmac_vertical_ft"]))
        _nmac_inside_lowc(sweep, label, frame, cfg)
        system = safety_models.system_label(
            cfg["solver"]["name"], sc["intruder_equipage"]["name"] == "tcas2", cfg["solver"].get("responds", True)
        )
        row = safety_models.row_labels(sc, cfg["solver"], cfg.get("surveillance"))
        rows.append(metrics.safety_metrics(frame, n_boot, seed, labels).assign(system=system, **{**row, **extra}))
        samplings.append(sampling.assign(**extra))
        alerts.append(metrics.alerting(frame).assign(**extra))
        severities.append(metrics.slowc_table(frame).assign(**extra))
        classes.append(metrics.by_class(frame, n_boot, seed, labels).assign(**extra))
    first = next(iter(groups.values()))
    sc0 = first[1]["scenario"]
    title = sc0["title"] or sc0["name"]
    dpi = int(first[1]["plot"]["dpi"])
    lead = metrics.COLUMNS
    table = pd.concat(rows, ignore_index=True)
    table = table[lead + [c for c in table.columns if c not in lead]]
    files = tables.write_named(table, sweep, "safety_metrics", f"{title}: risk ratio and LoWC ratio")
    files += tables.write_named(_weight_checks(groups), sweep, "safety_weight_check", title)
    files += tables.write_named(pd.concat(samplings, ignore_index=True), sweep, "safety_sampling", title)
    files += tables.write_named(pd.concat(alerts, ignore_index=True), sweep, "safety_alerting", title)
    files += tables.write_named(pd.concat(severities, ignore_index=True), sweep, "safety_slowc", title)
    files += tables.write_named(pd.concat(classes, ignore_index=True), sweep, "safety_by_class", title)

    files += plot.draw_ratios(table, swept[0] if len(swept) == 1 else "group", "safety", title, sweep, dpi)
    files += plot.draw(
        first[0],
        "safety",
        f"{title} ({next(iter(groups))})",
        float(sc0["nmac_horizontal_ft"]),
        _alerting(first[1]),
        float(sc0["nmac_vertical_ft"]),
        sweep,
        dpi,
    )
    return files


class SafetyReport(Callback):
    """Hydra callback of ``experiment=safety_uncor``: the study's tables and figures at the end of the sweep."""

    def on_multirun_end(self, config, **kwargs) -> None:
        sweep = Path(config.hydra.sweep.dir)
        if not sweep.is_dir():
            return
        try:
            files = report(sweep)
        except SystemExit as exc:  # a refused study: its line, and the sweep's status is not 0
            sys.stderr.write(f"{exc}\n")
            aggregate.FAILED_STUDIES.append("safety")
            return
        print(f"safety: {sweep / 'safety_metrics.csv'} ({len(files)} files)")


def main(argv=None) -> int:

    return sweep_main(
        argv,
        "pipeline.studies.safety",
        __doc__,
        "a Hydra multirun dir of experiment=safety_uncor",
        lambda sweep, a: f"safety: {report(sweep, a.allow_partial)[0]}",
        flags=("allow-partial",),
    )


if __name__ == "__main__":
    sys.exit(main())
