"""Agreement of a daa replay with DAIDALUS's SUM outputs (``shared/oracle/daidalus_sum`` record format).

``python -m pipeline.studies.sum_agreement --markdown FILE`` replays the oracle's inputs with ``do365a_sum`` /
``do365b_sum`` and writes one row per check (compared, agreeing); the tests use :func:`mismatches`.
An alert level must be equal; a band set agrees when its regions are the same and every edge is within
one band step; a resolution pair within one step with the same preferred direction; a last time to
manoeuvre within the 0.5 s bisection.
"""

from __future__ import annotations

import argparse
import math
import tempfile
from pathlib import Path

import pandas as pd

from pipeline.replay import cli as replay

STEP = {"hdir": 1.0, "hs": 5.0, "vs": 100.0, "alt": 100.0}  # the oracle configurations' band steps


def _close(x, y, dim, steps=1.0):
    if math.isnan(y) or math.isinf(y):
        return (math.isnan(x) and math.isnan(y)) or x == y
    d = abs(x - y)
    return math.isfinite(x) and (min(d, 360.0 - d) if dim == "hdir" else d) <= STEP[dim] * steps * 1.0001


def mismatches(alerts, bands, res, ref, keys, steps=1.0):
    """(alert rows, band (case, dimension) groups, resolution rows, last times) that differ from ref: band
    edges and resolutions within ``steps`` band steps (1: the oracle's tolerance; 0.01: the same grid value)."""
    key = keys[0] if len(keys) == 1 else "time_s"
    ra = ref[ref.record == "alert"]
    m = alerts.merge(ra[[*keys, "alert_level"]], on=keys, suffixes=("", "_ref"), validate="one_to_one")
    assert len(m) == len(ra)
    bad_alerts = m[m.alert_level != m.alert_level_ref][keys[0]].tolist()
    bad_bands = []
    for (k, dim), b in ref[ref.record == "band"].groupby([key, "dimension"]):
        a = bands[(bands[key] == k) & (bands.dimension == dim)]
        same = len(a) == len(b) and list(a.region) == list(b.region)
        same = same and all(_close(x, y, dim, steps) for c in ("low", "up") for x, y in zip(a[c], b[c]))
        if not same:
            bad_bands.append((k, dim))
    bad_res, bad_last = [], []
    for r in ref[ref.record == "res"].itertuples():
        a = res[(res[key] == getattr(r, key)) & (res.dimension == r.dimension)].iloc[0]
        ok = all(
            _close(float(a[c]), float(getattr(r, c)), r.dimension, steps)
            for c in ("resolution_up_or_right", "resolution_down_or_left")
        )
        if not ok or int(a.preferred_up_or_right) != int(r.preferred_up_or_right):
            bad_res.append((getattr(r, key), r.dimension))
        if hasattr(r, "last_time_to_maneuver_s"):
            ours = float(alerts[alerts[key] == getattr(r, key)][f"last_time_to_maneuver_{r.dimension}_s"].iloc[0])
            want = float(r.last_time_to_maneuver_s)
            if not (ours == want if not math.isfinite(want) else abs(ours - want) <= 0.5001):
                bad_last.append((getattr(r, key), r.dimension, ours, want))
    return bad_alerts, bad_bands, bad_res, bad_last


CASES = (  # (label, input, detector, oracle, extra replay flags, join keys)
    ("40 pairs, DO-365A SUM", "pairs_sum_input.csv", "do365a_sum", "pairs_sum_oracle.csv", (), ["case_id"]),
    (
        "40 pairs, DO-365B SUM (alerters 1-3)",
        "pairs_sum365b_input.csv",
        "do365b_sum",
        "pairs_sum365b_oracle.csv",
        (),
        ["case_id"],
    ),
    (
        "H1_SUM.daa, every step, no hysteresis",
        "scenarios/H1_SUM.daa",
        "do365a_sum",
        "scenarios/H1_SUM_nohyst.csv",
        (),
        ["time_s", "traffic"],
    ),
    (
        "H1_SUM.daa, every step, `--hysteresis`",
        "scenarios/H1_SUM.daa",
        "do365a_sum",
        "scenarios/H1_SUM_conf.csv",
        ("--hysteresis",),
        ["time_s", "traffic"],
    ),
)


def table(oracle_dir: Path) -> str:
    """The markdown table of every case of :data:`CASES`."""

    lines = [
        "| input | detector | alert levels equal | band sets within one step | resolutions within one step | last times within 0.5 s |",
        "|---|---|---|---|---|---|",
    ]
    with tempfile.TemporaryDirectory() as tmp:
        for k, (label, src, det, ref, extra, keys) in enumerate(CASES):
            out = Path(tmp) / str(k)
            args = ["daa", str(oracle_dir / src), "--out", str(out), "--bands", "kinematic", "--detector", det, *extra]
            if replay.main(args) != 0:
                raise SystemExit(f"replay of {src} failed")
            frames = [pd.read_csv(out / f) for f in ("alerts.csv", "bands.csv", "resolutions.csv")]
            oracle = pd.read_csv(oracle_dir / ref)
            bad = mismatches(*frames, oracle, keys)
            n = [(oracle.record == r).sum() for r in ("alert", "band", "res")]
            n_band = (
                oracle[oracle.record == "band"].groupby([keys[0] if len(keys) == 1 else "time_s", "dimension"]).ngroups
            )
            n_last = n[2] if "last_time_to_maneuver_s" in oracle else 0
            cells = [(n[0], bad[0]), (n_band, bad[1]), (n[2], bad[2]), (n_last, bad[3])]
            lines.append(
                f"| {label} | `{det}` | " + " | ".join(f"{c - len(b)} of {c}" if c else "—" for c, b in cells) + " |"
            )
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--oracle", default=str(Path(__file__).resolve().parents[3] / "shared" / "oracle" / "daidalus_sum"))
    p.add_argument("--markdown", required=True, help="the table's output file")
    args = p.parse_args(argv)
    text = table(Path(args.oracle))
    Path(args.markdown).write_text(text)
    print(text, end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
