"""The ownship before and after it flew as its bands assume, and the pilot before and after it decided as
R6 does: risk ratio and LoWC ratio of one study per setting, each change alone.

Rows, each ``python run.py -m experiment=safety_uncor`` with ``--batches`` x ``--n`` encounters (joblib,
2 workers), every table computed by this tree's ``stages.safety.metrics`` from the encounter files:

1. commit ``--old`` (a git worktree of it, run as it was): the ownship flown with the intruders' track
   limits (30 deg bank, vertical speed changed in one step, 2 kt/s), ``prob_turn`` read by the current
   vertical rate and the alert level;
2. this tree with the ownship set apart to fly as before (:data:`AS_BEFORE`) and the earlier pilot
   (:data:`EARLIER_PILOT`): R6's turn preference alone changed;
3. the ownship's own dynamics (``scenario/ownship=manned``) with the earlier pilot;
4. to 8. each part of R6's decision alone on top of row 3 (:data:`R6_PARTS`);
9. this tree's defaults (all of R6);
10. and further changes on top of the defaults (:data:`CHANGES`): MIT's fast-path conditioning, the
    pairing tool's placement check, UAS ownships.

Rows 1 and 2 fly the same encounters, and so do rows 3 to 9 (the pilot alone changes): those
differences are paired, with a bootstrap interval over the encounters.  Row 3 against row 2 and the
further changes fly other tracks or other encounters: unpaired.  The share of first manoeuvres that
are turns is given beside R6's preference for that ownship.

    python bench/safety_ownship.py [--n 5000] [--batches 2] [--old 7b93fec] [--markdown FILE]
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
from bench.safety_defaults import _row, _sweep, emit  # noqa: E402

AS_BEFORE = [
    "scenario.ownship.turn_rate_deg_s=30",
    "scenario.ownship.vertical_accel_g=4",  # 39 m/s^2: more than any step between the climb limits
    "scenario.ownship.horizontal_accel_mps2=1.0289",  # 2 kt/s, the track limits'
]


EARLIER_PILOT = [  # the operator before R6's decision (bit-identical to commit d73efd5's, checked)
    "solver.by_alert_level=false",
    "solver.dimensions=[hdir,vs]",
    "solver.vs_margin_fpm=300",
    "solver.altitude=null",
    "solver.alert_filter=null",
    "solver.heading_bin_deg=0",
    "solver.turn_theta_alt_deg=9.67",
]
R6_PARTS = [  # (label, the overrides of EARLIER_PILOT it drops or replaces)
    ("+ choice by the options' alert levels", ["solver.by_alert_level=true"]),
    (
        "+ R6's altitude targets (with the choice by levels)",
        # vs_margin_fpm acts with the vs dimension only (refused otherwise): null with the altitude targets
        [
            "solver.by_alert_level=true",
            "solver.dimensions=[hdir,alt]",
            "solver.vs_margin_fpm=null",
            "solver.altitude.k=9.73",
        ],
    ),
    ("+ DEGAS's M-of-N and hysteresis alert filter", ["solver.alert_filter.samples=4"]),
    ("+ 5 deg heading bins", ["solver.heading_bin_deg=5"]),
    ("+ the alternate gamma for a turn not following the minimum", ["solver.turn_theta_alt_deg=8.25"]),
]


def with_part(part: list[str]) -> list[str]:
    """EARLIER_PILOT with one part of R6 in: its overrides replace those of the same field, and a group
    it names (solver.altitude, solver.alert_filter) is composed from the defaults instead of nulled."""
    groups = {o.split("=")[0].rsplit(".", 1)[0] for o in part if o.split("=")[0].count(".") > 1}
    fields = {o.split("=")[0] for o in part}
    keep = [o for o in EARLIER_PILOT if o.split("=")[0] not in fields | groups]
    return keep + [o for o in part if o.split("=")[0].rsplit(".", 1)[0] not in groups]


CHANGES = [  # (label, overrides, R6's preference for that ownship)
    ("conditioning=first (MIT's fast path since v1.4.0)", ["scenario.conditioning=first"], "0.40"),
    (
        "pairing.reject_placement_miss=true (the tool's 500 ft / 20 ft check)",
        ["scenario.pairing.reject_placement_miss=true"],
        "0.40",
    ),
    ("scenario/ownship=male: a MALE UAS, its own model and limits", ["scenario/ownship=male"], "0.40"),
    ("scenario/ownship=hale: a HALE UAS, its own model and limits", ["scenario/ownship=hale"], "0.40"),
    ("scenario/ownship=lepr: a LEPR UAS (500 ft/min)", ["scenario/ownship=lepr"], "0.65"),
    ("scenario/ownship=trajectory: em-pairing's 100 example trajectories", ["scenario/ownship=trajectory"], "0.40"),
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
        as_before = _sweep(ROOT, AS_BEFORE + EARLIER_PILOT, a.n, a.batches, tmp)
        earlier = _sweep(ROOT, EARLIER_PILOT, a.n, a.batches, tmp)
        parts = [(label, _sweep(ROOT, with_part(p), a.n, a.batches, tmp), "0.40") for label, p in R6_PARTS]
        new = _sweep(ROOT, [], a.n, a.batches, tmp)
        further = [(label, _sweep(ROOT, over, a.n, a.batches, tmp), r6) for label, over, r6 in CHANGES]
    rows = []
    for label, frame, r6 in (
        (f"commit {a.old}: the track limits' dynamics, prob_turn by vertical rate and alert level", before, "-"),
        ("the same dynamics, R6's prob_turn by the ownship's maximum rates (earlier pilot)", as_before, "0.40"),
        ("scenario/ownship=manned: the bands' 3 deg/s, 0.25 g, 2 m/s^2 (earlier pilot)", earlier, "0.40"),
        *parts,
        ("defaults: scenario/ownship=manned and R6's decision in full", new, "0.40"),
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
    unp = {e: _ratio(earlier, "mitigated", e) - _ratio(as_before, "mitigated", e) for e in ("nmac", "lowc")}
    lines.append(
        f"| the ownship's dynamics (row 3 - row 2) | other tracks: unpaired | {unp['nmac']:+.3f} | {unp['lowc']:+.3f} |"
    )
    for label, frame in [(label, frame) for label, frame, _ in parts] + [("R6's decision in full (row 9)", new)]:
        if same_encounters(earlier, frame):
            d = {e: paired_difference(earlier, frame, e, a.n_boot) for e in ("nmac", "lowc")}
            cell = lambda e: f"{d[e][0]:+.3f} [{d[e][1]:+.3f}, {d[e][2]:+.3f}]"  # noqa: E731
            lines.append(f"| {label} (against row 3) | the same, paired | {cell('nmac')} | {cell('lowc')} |")
        else:
            lines.append(f"| {label} (against row 3) | not the same encounters: not paired | - | - |")
    for label, frame, _ in further:
        d = {e: _ratio(frame, "mitigated", e) - _ratio(new, "mitigated", e) for e in ("nmac", "lowc")}
        lines.append(f"| {label} (against row 9) | other encounters: unpaired | {d['nmac']:+.3f} | {d['lowc']:+.3f} |")
    text = "\n".join(lines) + "\n"
    return emit(text, a.markdown)


if __name__ == "__main__":
    sys.exit(main())
