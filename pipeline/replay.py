"""Replay recorded encounters through the project's detectors.

    python -m pipeline.replay daa INPUT --out DIR [--detector PATH]

INPUT is a pairs CSV (the format of ``oracle/daidalus/pairs_input.csv``) or a
DAIDALUS ``.daa`` file (lat/lon states projected per step onto the tangent
plane at the ownship, as DAIDALUS does).  ``DIR/alerts.csv`` gets one row per
(case, intruder) with DAIDALUS' column names, units and sentinels, without
hysteresis (each step evaluated on its own, as DAIDALUS with hysteresis,
persistence and M-of-N off).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from omegaconf import OmegaConf
from omegaconf.errors import OmegaConfBaseException

from pipeline import alerts_table, io, schema
from pipeline.daa_input import read_encounters
from pipeline.errors import ConfigError, UserError, one_line

DEFAULT_DETECTOR = Path(__file__).resolve().parent.parent / "conf" / "detector" / "do365.yaml"


def load_detector(path=DEFAULT_DETECTOR) -> schema.DetectorConf:
    path = Path(path)
    if not path.is_file():
        raise UserError(f"--detector: no such file {path}")
    try:
        data = OmegaConf.load(path)
        data.pop("defaults", None)  # the Hydra schema reference of group files
        merged = OmegaConf.merge(OmegaConf.structured(schema.DetectorConf), data)
        det = OmegaConf.to_object(merged)
    except OmegaConfBaseException as exc:
        raise ConfigError(f"{path}: {getattr(exc, 'full_key', '')}: {one_line(getattr(exc, 'msg', str(exc)))}") from None
    schema.validate_detector(det, prefix=f"{path.name}")
    if det.kind != schema.DetectorKind.dwc:
        raise ConfigError(f"{path.name}: kind: got {det.kind.value!r}; expected 'dwc' for the daa replay")
    return det


def alerts(encounters, det: schema.DetectorConf) -> pd.DataFrame:
    """One DWC alerts row per (case, intruder), grouped by each row's alerter."""
    n = len(encounters)
    frames = []
    for idx in np.unique(encounters.alerter):
        if not 1 <= idx <= len(det.alerters):
            raise UserError(f"alerter index {idx} in the input; the detector defines 1..{len(det.alerters)}")
        rows = np.flatnonzero(encounters.alerter == idx)
        alerter = schema.alerter_of(det, int(idx))
        own, intr = encounters.own[rows], encounters.intr[rows]
        res = alerts_table.evaluate_states(own, intr, alerter)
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


def replay_daa(input_path, out_dir, detector_path=DEFAULT_DETECTOR) -> Path:
    det = load_detector(detector_path)
    enc = read_encounters(input_path)
    frame = alerts(enc, det)
    return io.write_text(Path(out_dir) / "alerts.csv", alerts_table.to_csv_text(frame))


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m pipeline.replay", description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="tool", required=True)
    d = sub.add_parser("daa", help="DWC alerts for a pairs CSV or a .daa file")
    d.add_argument("input", help="pairs CSV or .daa file")
    d.add_argument("--out", required=True, help="output folder (alerts.csv is written there)")
    d.add_argument("--detector", default=str(DEFAULT_DETECTOR), help="detector YAML (default: conf/detector/do365.yaml)")
    return p


def main(argv=None) -> int:
    args = build_parser().parse_args(argv)
    try:
        if args.tool == "daa":
            path = replay_daa(args.input, args.out, args.detector)
            print(f"alerts: {path}")
    except UserError as exc:
        sys.stderr.write(f"error: {one_line(str(exc))}\n")
        return exc.exit_code
    return 0


if __name__ == "__main__":
    sys.exit(main())
