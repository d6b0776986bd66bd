"""Replay recorded encounters through the project's detectors.

    python -m pipeline.replay.cli daa INPUT --out DIR [--detector PATH|tcas2] [--bands kinematic|instantaneous]
    python -m pipeline.replay.cli descent INPUT.csv --out OUT.csv [--model casex|ode]
    python -m pipeline.replay.cli pdaf MEASUREMENTS.csv --out ESTIMATES.csv [--meta meta.json]

INPUT is a pairs CSV (the format of ``oracle/daidalus/pairs_input.csv``) or a
DAIDALUS ``.daa`` file (lat/lon states projected per step onto the tangent
plane at the ownship, as DAIDALUS does).  ``DIR/alerts.csv`` gets one row per
(case, intruder) with DAIDALUS' column names, units and sentinels, without
hysteresis (each step evaluated on its own, as DAIDALUS with hysteresis,
persistence and M-of-N off); ``--hysteresis`` filters each pair's levels in
time order with DAIDALUS' M-of-N and persistence logic (models.air.wellclear.alerting) and,
with ``--bands``, each case's bands with its bands M-of-N, bands persistence
and resolution / preferred-direction hysteresis (models.air.bands.hysteresis);
``raw_resolution_*`` are then the resolutions before that filter.
``--bands`` also writes ``DIR/bands.csv`` (one row per band interval) and
``DIR/resolutions.csv`` (one row per case and dimension) from the project's
composed ``bands`` group (``conf/bands/do365a.yaml``; ``--solver FILE`` for a file of
the same keys), kinematic or instantaneous; ``--plot CASE`` draws the bands of one
case.  ``--detector tcas2`` (the composed ``tcas`` group, or a file of its keys)
writes TCAS II alerts instead: level 1 TA, 2 RA.  The default detector is the
composed ``detector`` group (``conf/detector/do365.yaml``).

``descent`` reads the casex reference format (mass_kg, area_m2, cd,
height_m, vx_mps, vy_down_mps; positive vy is downward) and writes the
impact distance, fall time, impact speed and angle of every row, with the
closed form (default) or the coupled ODE.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from omegaconf import OmegaConf

from config.air import models as air_models
from config.air import schema as air
from config.errors import UserError, one_line, stopped, terminate_as_interrupt
from config.resolvers import models as resolver_models
from formats.daa import read_encounters
from models.air.bands import kernels as bands_kernels
from models.air.bands import snapshots as band_snapshots
from models.air.bands import solver as bands
from models.air.wellclear import dwc as wellclear
from models.air.wellclear import uncertainty as su
from models.air.wellclear.alerting import filter_series
from models.fork_pool import fork_map, in_background
from pipeline.replay.inputs import DEFAULT, load_bands, load_detector, load_tcas, start_building
from pipeline.replay.references import replay_descent, replay_pdaf
from reports import alerts_table, bands_table, io
from reports.io import writable_dir

if TYPE_CHECKING:
    import pandas as pd

# pandas and the modules that import it (formats.daa, reports.alerts_table) load inside the functions
# that use them: a daa replay forks its config builder (replay_inputs.start_building) before that import


def pair_alerters(encounters, det: air.DetectorConf) -> list:
    """Row i's alerter: its alerter index's, with the row's error terms when the detector has SUM and the
    input carries standard deviations (a detector without SUM ignores them, as DAIDALUS does)."""

    for idx in np.unique(encounters.alerter):
        if not 1 <= idx <= len(det.alerters):
            raise UserError(f"alerter index {idx} in the input; the detector defines 1..{len(det.alerters)}")
    base = {i: air_models.alerter_of(det, int(i)) for i in np.unique(encounters.alerter)}
    if det.sum is None or encounters.own_std is None:
        return [base[a] for a in encounters.alerter]
    scores = air_models.sum_scores_of(det.sum)
    terms = su.pair_terms(scores, su.aircraft_sigmas(encounters.own_std), su.aircraft_sigmas(encounters.intr_std))
    return [su.for_pair(base[a], t) for a, t in zip(encounters.alerter, terms)]


def alerts(encounters, det: air.DetectorConf) -> pd.DataFrame:
    """One DWC alerts row per (case, intruder), grouped by each row's alerter."""
    import pandas as pd  # lazy: start-up (pandas about 0.8 s to import), only this path needs it

    n = len(encounters)
    frames = []
    per_row = pair_alerters(encounters, det)
    for idx in np.unique(encounters.alerter):
        rows = np.flatnonzero(encounters.alerter == idx)
        alerter = air_models.alerter_of(det, int(idx))
        own, intr = encounters.own[rows], encounters.intr[rows]
        if per_row[rows[0]].levels[0].uncertainty:
            terms = np.array([per_row[r].levels[0].uncertainty for r in rows])
            res = su.evaluate(
                tuple((own - intr)[:, k] for k in range(3)),
                tuple((own - intr)[:, k] for k in range(3, 6)),
                alerter,
                terms,
            )
        else:
            res = wellclear.evaluate_states(own, intr, alerter)
        cols = {
            "row": rows,
            "case_id": encounters.case_id[rows],
            "time_s": encounters.time[rows],
            "ownship": encounters.ownship[rows],
            "traffic": encounters.traffic[rows],
            "alerter_idx": np.full(len(rows), idx),
            "alerter_id": np.full(len(rows), det.alerters[idx - 1].name),
            **alerts_table.dwc_columns(res, own, intr, alerts_table.regions_of(alerter)),
        }
        frames.append(pd.DataFrame(cols))
    out = pd.concat(frames).sort_values("row").drop(columns="row").reset_index(drop=True)
    assert len(out) == n
    return out


def replay_daa(
    input_path,
    out_dir,
    detector_path=DEFAULT,
    hysteresis=False,
    bands_mode=None,
    solver_path=DEFAULT,
    plot_case=None,
    jobs=0,
) -> Path:
    if str(detector_path) == "tcas2" or _is_tcas(detector_path):
        return replay_tcas(input_path, out_dir, detector_path)
    start_building()

    bands_kernels.load_type_registry()  # numba's start-up, while the config composes
    det = load_detector(detector_path)
    if bands_mode:
        load_bands(solver_path)  # a bad --solver is reported before anything is written
    enc = read_encounters(input_path)
    if plot_case is not None and plot_case not in set(enc.case_id):
        raise UserError(f"--plot: no case {plot_case!r} in the input")
    frame = alerts(enc, det)
    early = None
    hysteresis = hysteresis or det.alerting_hysteresis
    if hysteresis:
        frame["alert_level"], early = filter_series(
            frame.alert_level,
            frame.time_s,
            frame.ownship + "|" + frame.traffic,
            det.hysteresis_s,
            det.persistence_s,
            det.alerting_m,
            det.alerting_n,
            with_early=True,
        )
        regions = {i: alerts_table.regions_of(air_models.alerter_of(det, i)) for i in np.unique(frame.alerter_idx)}
        frame["alert_region"] = [regions[a][lv] for a, lv in zip(frame.alerter_idx, frame.alert_level)]
    ltm, warm_ltm = _last_times(enc, det)
    if bands_mode:  # one worker pass: each snapshot's bands and its rows' last times to manoeuvre
        computed, rows = _bands(enc, det, bands_mode, solver_path, early if hysteresis else None, jobs, ltm, warm_ltm)
    else:
        rows = fork_map(ltm, len(enc), jobs, warm=warm_ltm)
    _insert_last_times(frame, rows)
    alerts_text = in_background(lambda: alerts_table.to_csv_text(frame))  # while the bands tables build
    tables = _bands_tables(enc, frame, computed, bands_mode) if bands_mode else None
    out = io.write_text(Path(out_dir) / "alerts.csv", alerts_text())
    if bands_mode:
        _write_bands(enc, tables, out_dir, bands_mode, plot_case)
    return out


def _last_times(enc, det):
    """Row i -> DAIDALUS' last_time_to_maneuver of each dimension (kinematic bands), and the warm-up
    of its kernels."""

    solver = bands.BandsSolver(resolver_models.bands_params_of(load_bands(), kinematic=True))
    als = pair_alerters(enc, det)
    return (
        lambda i: solver.last_time_to_maneuver(enc.own[i], enc.intr[i], als[i]),
        lambda: solver.warm_up(als[0]) if als else None,
    )


def _insert_last_times(frame, rows):
    """last_time_to_maneuver_{hdir,hs,vs,alt}_s columns after taumod_s."""

    at = list(frame.columns).index("taumod_s") + 1
    for k, dim in enumerate(bands.DIMENSIONS):
        frame.insert(at + k, f"last_time_to_maneuver_{dim}_s", [r[dim] for r in rows])
    return frame


def _is_tcas(path) -> bool:
    """A YAML file of TCAS II table keys (sensitivity ``levels`` and ``ra`` logic)."""
    p = Path(path)
    if str(path) == DEFAULT or p.suffix not in (".yaml", ".yml") or not p.is_file():
        return False
    try:
        data = OmegaConf.load(p)
    except Exception:  # noqa: BLE001 - not YAML: load_detector reports it
        return False
    return OmegaConf.is_dict(data) and "levels" in data and "ra" in data


def _bands(enc, det, mode, solver_path, early, jobs, per_row, warm):
    """Bands of every snapshot (with ``early``, the alert levels raised before each row's step from the
    alert hysteresis, the bands get DAIDALUS' hysteresis and persistence too) and ``per_row`` of every row,
    in one pass; returns ((snapshots, results, solver, alerters, hysteresis) for :func:`_bands_tables`,
    per-row values)."""

    conf = load_bands(solver_path)
    solver = bands.BandsSolver(resolver_models.bands_params_of(conf, kinematic=(mode == "kinematic")))
    als = pair_alerters(enc, det)
    hyst = resolver_models.band_hysteresis_of(conf, det) if early is not None else None
    snapshots = band_snapshots.snapshots_of(enc)
    results, rows = band_snapshots.compute_bands(enc, snapshots, als, solver, early, jobs, per_row, warm)
    return (snapshots, results, solver, als, hyst), rows


def _bands_tables(enc, frame, computed, mode):
    """(bands, resolutions) frames after the bands hysteresis (in time order) and their CSV texts
    (the resolutions' in a forked process while the parent formats the bands')."""

    snapshots, results, solver, als, hyst = computed
    if hyst is not None:
        band_snapshots.filter_in_time(snapshots, results, solver, hyst)
    b, r = bands_table.bands_frames(snapshots, results, als, mode, dwc_levels=frame.alert_level.to_numpy())
    r_text = in_background(lambda: bands_table.to_csv_text(r))
    return b, r, bands_table.to_csv_text(b), r_text()


def _write_bands(enc, tables, out_dir, mode, plot_case):
    """bands.csv, resolutions.csv and the ``--plot`` figure."""
    b, r, b_text, r_text = tables
    io.write_text(Path(out_dir) / "bands.csv", b_text)
    io.write_text(Path(out_dir) / "resolutions.csv", r_text)
    if plot_case is not None:
        sel = b[b.case_id == plot_case]
        if sel.empty:
            raise UserError(f"--plot: no case {plot_case!r} in the input")
        from stages.air.plot import bands_figure  # start-up: matplotlib (0.3 s) for --plot only

        bands_figure(
            sel,
            r[r.case_id == plot_case],
            f"Bands, {plot_case} ({mode})",
            Path(out_dir) / f"bands_{_safe(plot_case)}.png",
            120,
            air_frame=enc.air_frame,
        )


def _safe(name: str) -> str:
    return "".join(c if c.isalnum() or c in "-_." else "_" for c in name)


def replay_tcas(input_path, out_dir, solver_path=DEFAULT) -> Path:

    conf = load_tcas(solver_path)
    enc = read_encounters(input_path)
    frame = bands_table.tcas_frame(
        enc, resolver_models.tcas_table_of(conf), resolver_models.ra_logic_of(conf), conf.lookahead_s
    )
    return io.write_text(Path(out_dir) / "alerts.csv", alerts_table.to_csv_text(frame))


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m pipeline.replay.cli", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="tool", required=True)
    d = sub.add_parser("daa", help="DWC alerts for a pairs CSV or a .daa file")
    d.add_argument("input", help="pairs CSV or .daa file")
    d.add_argument("--out", required=True, help="output folder (alerts.csv is written there)")
    d.add_argument(
        "--detector",
        default=DEFAULT,
        help="detector YAML (default: the composed detector group, conf/detector/do365.yaml), "
        "or tcas2 (or a file of the tcas group's keys) for TCAS II TA/RA alerts",
    )
    d.add_argument(
        "--bands", choices=["kinematic", "instantaneous"], default=None, help="also write bands.csv and resolutions.csv"
    )
    d.add_argument(
        "--solver",
        default=DEFAULT,
        help="band parameters YAML (default: the composed bands group, conf/bands/do365a.yaml)",
    )
    d.add_argument("--plot", default=None, metavar="CASE", help="draw the bands of one case id (with --bands)")
    d.add_argument(
        "--hysteresis",
        action="store_true",
        help="apply M-of-N and persistence over each pair's steps, and the bands hysteresis with --bands "
        "(DAIDALUS as configured)",
    )
    d.add_argument(
        "--jobs",
        type=int,
        default=0,
        help="worker processes for the bands and last times to manoeuvre (default 0: every CPU)",
    )
    b = sub.add_parser("descent", help="ballistic descent of every row of a casex-format CSV")
    b.add_argument("input", help="CSV with mass_kg, area_m2, cd, height_m, vx_mps, vy_down_mps")
    b.add_argument("--out", required=True, help="output CSV (distance_m, time_s, speed_mps, angle_deg)")
    b.add_argument("--model", choices=["casex", "ode"], default="casex")
    f = sub.add_parser("pdaf", help="PDAF estimates for a Stone Soup-format measurements CSV")
    f.add_argument("input", help="measurements CSV (run, step, t_s, idx, zx, zy, is_target)")
    f.add_argument("--out", required=True, help="output estimates CSV")
    f.add_argument("--meta", default=None, help="parameter JSON (default: meta.json beside the input)")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    terminate_as_interrupt()
    made = args.tool == "daa" and not Path(args.out).exists()  # a folder this call makes goes again on an error
    try:
        if args.tool == "daa":
            writable_dir(args.out, "--out")
        else:
            out = Path(args.out)
            if out.is_dir():
                raise UserError(f"--out: {out} is a folder; expected the output CSV file name")
            writable_dir(out.parent if str(out.parent) else ".", "--out")
        if args.tool == "daa":
            if args.plot is not None and not args.bands:
                raise UserError("--plot: needs --bands kinematic|instantaneous")
            if args.jobs < 0:
                raise UserError(f"--jobs: got {args.jobs}; expected 0 (every CPU) or a positive number of workers")
            path = replay_daa(
                args.input, args.out, args.detector, args.hysteresis, args.bands, args.solver, args.plot, args.jobs
            )
            print(f"alerts: {path}")
            if args.bands:
                print(f"bands: {Path(args.out) / 'bands.csv'}, {Path(args.out) / 'resolutions.csv'}")
        elif args.tool == "descent":
            print(f"descent: {replay_descent(args.input, args.out, args.model)}")
        elif args.tool == "pdaf":
            print(f"estimates: {replay_pdaf(args.input, args.out, args.meta)}")
    except UserError as exc:
        sys.stderr.write(f"error: {one_line(str(exc))}\n")
        if made and Path(args.out).is_dir() and not any(Path(args.out).iterdir()):
            Path(args.out).rmdir()
        return exc.exit_code
    except KeyboardInterrupt as exc:  # each output is written whole (a temporary file, then renamed)
        return stopped(exc, "the files written so far are whole, the rest not written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
