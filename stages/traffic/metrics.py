"""metrics: the traffic run's table -- safety (LoWC, NMAC), alerting, WCS, load."""

from __future__ import annotations

import numpy as np
import pandas as pd

from models import units as u


def table(run, prm, level_names, base=None) -> pd.DataFrame:
    """One row per metric: name, value, unit, what it counts; with ``base`` (the same traffic without
    resolutions) its value beside, and the resolution's own counts."""
    out = _rows(run, prm, level_names)
    if base is None:
        return out
    r = run.result.resolution
    off = _rows(base, prm, level_names)
    out.insert(2, "without_resolution", off.value.values)
    extra = pd.DataFrame(
        [
            (
                "resolutions issued",
                r["issued"],
                np.nan,
                "",
                "band resolutions taken (a new one on each corrective alert)",
            ),
            ("resolution episodes", r["episodes"], np.nan, "", "from leaving the route to rejoining it"),
            ("no resolution (saturated bands)", r["saturated"], np.nan, "", "corrective alerts left on their course"),
            ("extra distance flown", r["extra_nmi"], np.nan, "nmi", "distance flown minus progress along the route"),
        ],
        columns=["metric", "value", "without_resolution", "unit", "note"],
    )
    return pd.concat([out, extra], ignore_index=True)


def _rows(run, prm, level_names) -> pd.DataFrame:
    r = run.result
    fh = max(r.flight_hours, 1e-12)
    if prm.plans is None:
        rows = [
            ("aircraft (simultaneous)", prm.n_aircraft, "", "constant: a flight leaving the square is replaced"),
            ("flights", r.flights, "", "including the replacements"),
        ]
    else:
        rows = [
            ("aircraft airborne at once (most)", r.airborne_max, "", "flights take off and land as planned"),
            ("flights", r.flights, "", f"started, of {len(prm.plans.ids)} in the flights file"),
        ]
    rows += [
        ("flight hours", r.flight_hours, "h", "simulated aircraft time"),
        ("simulated time", prm.duration, "s", ""),
        ("detection steps", len(r.t), "", f"DWC over every candidate pair every {prm.detect_every:g} s"),
        (
            "candidate pairs per step (mean)",
            float(r.candidates.mean()) if len(r.candidates) else 0.0,
            "",
            "grid pairs whose reach allows a loss within the longest alerting time (with resolution: the lookahead)",
        ),
    ]
    for level, n in r.onsets.items():
        name = level_names[level - 1]
        rows.append(
            (
                f"{name} alerts per flight hour",
                2 * n / fh,
                "1/h",
                f"{n} pair onsets at level >= {name}; each alerts both aircraft",
            )
        )
    rows += [
        ("LoWC pair episodes", len(r.lowc_durations), "", "corrective volume violated (WCS 4)"),
        ("LoWC mean duration", float(r.lowc_durations.mean()) if len(r.lowc_durations) else 0.0, "s", ""),
        ("LoWC per flight hour", 2 * len(r.lowc_durations) / fh, "1/h", "each involves both aircraft"),
        (
            "NMAC pair episodes",
            len(r.nmac_durations),
            "",
            f"< {prm.nmac[0] / u.FT:g} ft horizontally and < {prm.nmac[1] / u.FT:g} ft vertically",
        ),
        ("NMAC mean duration", float(r.nmac_durations.mean()) if len(r.nmac_durations) else 0.0, "s", ""),
        (
            "min separation of alerted pairs (median)",
            float(np.median(r.min_separation)) if len(r.min_separation) else float("nan"),
            "nmi",
            "smallest horizontal separation per alert episode",
        ),
    ]
    share = r.wcs_share.mean(axis=0) if len(r.wcs_share) else np.zeros(5)
    for k in range(5):
        rows.append((f"aircraft time at WCS {k}", 100.0 * share[k], "%", "the thesis' well-clear score per aircraft"))
    rows.append(("alerted pair rows recorded", run.pair_rows, "", "results/alerted_pairs.parquet"))
    return pd.DataFrame(rows, columns=["metric", "value", "unit", "note"])


def alerts_over_time(run, level_names) -> pd.DataFrame:
    r = run.result
    cols = {"time_s": r.t}
    for k, name in enumerate(level_names):
        cols[f"pairs_{name.lower()}_or_above"] = r.alerts_by_level[:, k]
    cols["pairs_lowc"] = r.alerts_by_level[:, len(level_names)]
    cols["pairs_nmac"] = r.nmac_pairs
    cols["candidate_pairs"] = r.candidates
    return pd.DataFrame(cols)
