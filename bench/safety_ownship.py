"""The ownship before and after it flew as its bands assume, and R6's turn preference read from its
Simulink model: risk ratio and LoWC ratio of one study in each of three settings.

Rows, each ``python run.py -m experiment=safety_uncor`` with ``--batches`` x ``--n`` encounters (joblib,
2 workers), every table computed by this tree's ``stages.safety.metrics`` from the encounter files:

* commit ``--old`` (a git worktree of it, run as it was): the ownship flown with the intruders' track
  limits (30 deg bank, vertical speed changed in one step, 2 kt/s), ``prob_turn`` read by the current
  vertical rate and the alert level;
* this tree with the ownship set apart to fly as before (``scenario.ownship``: 30 deg/s, 4 g, 1.03 m/s^2,
  so the bank and the climb limits bind as they did): R6's turn preference alone changed;
* this tree's defaults (``scenario/ownship=manned``: the bands' 3 deg/s, 0.25 g, 2 m/s^2);
* and each further change alone on top of the defaults (:data:`CHANGES`): MIT's fast-path
  conditioning, the pairing tool's placement check, a MALE ownship (its own model and limits), a
  LEPR ownship, and the MALE against the ADS-B-trained FWSE intruders.

The first two fly the same encounters (the same draws and, the dynamics being the same, the same
tracks; checked encounter by encounter): their difference is paired, with a bootstrap interval over
the encounters.  The third flies the ownship's track with other dynamics, so its encounters are other
ones: its difference is unpaired (both intervals given), and so are the further changes' against the
defaults.  The share of first manoeuvres that are turns
is given beside R6's preference for that ownship.

    python bench/safety_ownship.py [--n 10000] [--batches 2] [--old 7b93fec] [--markdown FILE]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.checkout import checkout  # noqa: E402
from bench.safety_defaults import _row, _sweep  # noqa: E402

AS_BEFORE = [
    "scenario.ownship.turn_rate_deg_s=30",
    "scenario.ownship.vertical_accel_g=4",  # 39 m/s^2: more than any step between the climb limits
    "scenario.ownship.horizontal_accel_mps2=1.0289",  # 2 kt/s, the track limits'
]


CHANGES = [  # (label, overrides, R6's preference for that ownship)
    ("conditioning=first (MIT's fast path since v1.4.0)", ["scenario.conditioning=first"], "0.40"),
    (
        "pairing.reject_placement_miss=true (the tool's 500 ft / 20 ft check)",
        ["scenario.pairing.reject_placement_miss=true"],
        "0.40",
    ),
    ("scenario/ownship=male: a MALE UAS, its own model and limits", ["scenario/ownship=male"], "0.40"),
    ("scenario/ownship=lepr: a LEPR UAS (500 ft/min)", ["scenario/ownship=lepr"], "0.65"),
    (
        "scenario/ownship=male against uncor_1200only_fwse_v1p2 intruders",
        ["scenario/ownship=male", "scenario.intruder_model=uncor_1200only_fwse_v1p2"],
        "0.40",
    ),
]


def _ratio(frame, flight: str, event: str) -> float:
    w = frame.weight.to_numpy()
    return float((w * frame[f"{event}_{flight}"]).sum() / (w * frame[f"{event}_unmitigated"]).sum())


def paired_difference(a, b, event: str, n_boot: int, seed: int = 0) -> tuple[float, float, float]:
    """(ratio of b - ratio of a, 95 % bootstrap interval) over the same encounters, resampled together."""
    wa = a.weight.to_numpy()
    ua, ma, mb = (
        np.asarray(x, float) for x in (a[f"{event}_unmitigated"], a[f"{event}_mitigated"], b[f"{event}_mitigated"])
    )
    rng = np.random.default_rng(seed)
    diffs = np.empty(n_boot)
    for k in range(n_boot):
        i = rng.integers(0, len(a), len(a))
        den = (wa[i] * ua[i]).sum()
        diffs[k] = ((wa[i] * mb[i]).sum() - (wa[i] * ma[i]).sum()) / den if den > 0 else np.nan
    est = ((wa * mb).sum() - (wa * ma).sum()) / (wa * ua).sum()
    lo, hi = np.nanpercentile(diffs, [2.5, 97.5])
    return float(est), float(lo), float(hi)


def same_encounters(a, b) -> bool:
    """The two sets hold the same encounters: the same draws and the same unmitigated flights."""
    cols = ["encounter", "weight", "hmd_ft", "vmd_ft", "min_h_unmitigated_ft", "v_at_min_h_unmitigated_ft"]
    return len(a) == len(b) and all(np.allclose(a[c], b[c], rtol=0, atol=1e-9) for c in cols)


def _turn_share(frame) -> str:
    if "first_manoeuvre" not in frame:
        return "not recorded"
    acted = frame[frame.first_manoeuvre != "none"]
    return f"{acted.first_manoeuvre.str.startswith('turn').mean():.2f} of {len(acted)}"


def main(argv=None) -> int:
    import pandas as pd

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--n", type=int, default=10_000)
    ap.add_argument("--batches", type=int, default=2)
    ap.add_argument("--old", default="7b93fec")
    ap.add_argument("--n-boot", type=int, default=2000)
    ap.add_argument("--markdown")
    a = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as t:
        tmp = Path(t)
        with checkout(ROOT, a.old, tmp / "old") as old:
            before = _sweep(old, [], a.n, a.batches, tmp)
        as_before = _sweep(ROOT, AS_BEFORE, a.n, a.batches, tmp)
        new = _sweep(ROOT, [], a.n, a.batches, tmp)
        further = [(label, _sweep(ROOT, over, a.n, a.batches, tmp), r6) for label, over, r6 in CHANGES]
    rows = []
    for label, frame, r6 in (
        (f"commit {a.old}: the track limits' dynamics, prob_turn by vertical rate and alert level", before, "-"),
        ("the same dynamics, R6's prob_turn by the ownship's maximum rates", as_before, "0.40"),
        ("scenario/ownship=manned (default): the bands' 3 deg/s, 0.25 g, 2 m/s^2", new, "0.40"),
        *further,
    ):
        row = _row(label, frame, a.n_boot)
        row["first manoeuvres that are turns"] = _turn_share(frame)
        row["R6's preference"] = r6
        rows.append(row)
    table = pd.DataFrame(rows).to_markdown(index=False)
    paired = same_encounters(before, as_before)
    lines = [
        f"Written by `python bench/safety_ownship.py --n {a.n} --batches {a.batches} --old {a.old}`; "
        "ratios with 95 % bootstrap intervals.",
        "",
        table,
        "",
        "| change | encounters | risk ratio difference | LoWC ratio difference |",
        "|---|---|---|---|",
    ]
    if paired:
        d = {e: paired_difference(before, as_before, e, a.n_boot) for e in ("nmac", "lowc")}
        cell = lambda e: f"{d[e][0]:+.3f} [{d[e][1]:+.3f}, {d[e][2]:+.3f}]"  # noqa: E731
        lines.append(f"| R6's prob_turn alone (row 2 - row 1) | the same, paired | {cell('nmac')} | {cell('lowc')} |")
    else:
        lines.append("| R6's prob_turn alone (row 2 - row 1) | not the same encounters: not paired | - | - |")
    unp = {e: _ratio(new, "mitigated", e) - _ratio(as_before, "mitigated", e) for e in ("nmac", "lowc")}
    lines.append(
        f"| the ownship's dynamics (row 3 - row 2) | other tracks: unpaired | {unp['nmac']:+.3f} | {unp['lowc']:+.3f} |"
    )
    for label, frame, _ in further:
        d = {e: _ratio(frame, "mitigated", e) - _ratio(new, "mitigated", e) for e in ("nmac", "lowc")}
        lines.append(f"| {label} (against row 3) | other encounters: unpaired | {d['nmac']:+.3f} | {d['lowc']:+.3f} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.markdown:
        Path(a.markdown).write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
