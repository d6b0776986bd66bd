"""metrics: the safety table of an encounter set (one batch, or every batch of a sweep).

``safety_metrics``: per event (``nmac``, ``lowc``) the weighted probability unmitigated and
mitigated, their ratio (risk ratio, LoWC ratio) and its 95 % percentile-bootstrap interval
(``models.air.safety_metrics``).  ``weight_check``: the weighted unmitigated fraction of encounters
inside the box |HMD| < a, |VMD| < b at the TCA against the box's nominal probability
(a / max_hmd) (b / max_vmd), with its bootstrap interval; it proves the weights.  ``alerting``: the
alerting outcome of every encounter (its unmitigated flight), counts and weighted shares, and the
alert lead time before the loss of well clear.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from models.air import safety_metrics as sm
from stages.safety.simulate import ALERT_OUTCOMES

EVENTS = {"nmac": "NMAC (500 ft / 100 ft)", "lowc": "loss of DWC (corrective volume)"}
COLUMNS = ["metric", "unmitigated", "mitigated", "ratio", "ratio_ci_low", "ratio_ci_high"]


def safety_metrics(frame: pd.DataFrame, n_boot: int, seed: int) -> pd.DataFrame:
    rows = []
    for name, what in EVENTS.items():
        r = sm.ratio_estimate(frame.weight, frame[f"{name}_unmitigated"], frame[f"{name}_mitigated"], n_boot, seed)
        rows.append(
            {
                "metric": name,
                "unmitigated": r.unmitigated,
                "mitigated": r.mitigated,
                "ratio": r.ratio,
                "ratio_ci_low": r.ci_low,
                "ratio_ci_high": r.ci_high,
                "events_unmitigated": r.events_unmitigated,
                "events_mitigated": r.events_mitigated,
                "encounters": len(frame),
                "what": what,
                "interval": "95 % percentile bootstrap"
                if r.events_mitigated
                else "no mitigated event: upper end 3.69 / events_unmitigated (zero-event binomial bound)",
            }
        )
    return pd.DataFrame(rows)


def weight_check(frame: pd.DataFrame, max_hmd_ft: float, max_vmd_ft: float, n_boot: int, seed: int, box=(500, 100)):
    """The weighted share of the box |HMD| < box[0] ft, |VMD| < box[1] ft against its nominal probability."""
    a, b = box
    inside = (frame.hmd_ft.abs() < a) & (frame.vmd_ft.abs() < b)
    w = frame.weight.to_numpy()
    est = float((w * inside).sum() / w.sum())
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(w), size=(n_boot, len(w)))
    boot = (w[idx] * inside.to_numpy()[idx]).sum(axis=1) / w[idx].sum(axis=1)
    lo, hi = np.quantile(boot, [0.025, 0.975])
    return pd.DataFrame(
        [
            {
                "check": f"P(abs(HMD) < {a:g} ft and abs(VMD) < {b:g} ft at TCA)",
                "weighted_estimate": est,
                "ci_low": float(lo),
                "ci_high": float(hi),
                "nominal": min(a / max_hmd_ft, 1.0) * min(b / max_vmd_ft, 1.0),
                "encounters_inside": int(inside.sum()),
                "encounters": len(frame),
            }
        ]
    )


def alerting(frame: pd.DataFrame) -> pd.DataFrame:
    w = frame.weight
    rows = []
    for name in ALERT_OUTCOMES:
        sel = frame.alert_outcome == name
        lead = frame.alert_lead_s[sel].dropna()
        rows.append(
            {
                "outcome": name,
                "encounters": int(sel.sum()),
                "weighted_share": float(w[sel].sum() / w.sum()),
                "lead_median_s": float(lead.median()) if len(lead) else float("nan"),
                "lead_p5_s": float(np.percentile(lead, 5)) if len(lead) else float("nan"),
            }
        )
    return pd.DataFrame(rows)
