"""Safety metrics over a weighted encounter set: probabilities, risk ratio, LoWC ratio, with CIs.

With encounter weights ``w_i`` (``models.air.encounter_pairing``) an event's nominal probability
is the self-normalised ``P = sum_i w_i e_i / sum_i w_i``.  The same encounters are flown
unmitigated (``u_i``) and mitigated (``m_i``), so a ratio needs no normaliser:

    ratio = sum_i w_i m_i / sum_i w_i u_i      (risk ratio for NMAC, LoWC ratio for loss of well clear).

The 95 % confidence intervals are percentile bootstrap intervals over encounters (the pairs
``(u_i, m_i)`` resampled together, so their correlation is kept); ``n_boot`` resamples from a
seeded generator, so the same inputs give the same interval.  Without a single mitigated event
every resample's ratio is 0, so the upper end is the zero-event binomial bound over the n_u
encounters with the unmitigated event instead, ``-ln((1 - level) / 2) / n_u`` (3.69 / n_u at 95 %,
the "rule of three" for a two-sided level): the ratio of a DAA whose failures among those
encounters are as likely as that is still consistent with no failure seen.  It reads the ratio as
the chance that the DAA fails on an encounter that has the event unmitigated, the weights of the
failures as those of the events.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RatioEstimate:
    unmitigated: float  # weighted probability without the DAA
    mitigated: float  # with it
    ratio: float  # mitigated / unmitigated (NaN when no unmitigated event)
    ci_low: float
    ci_high: float
    events_unmitigated: int  # encounters with the event (unweighted count)
    events_mitigated: int


def ratio_estimate(weight, unmitigated, mitigated, n_boot: int, seed: int, level: float = 0.95) -> RatioEstimate:
    """Weighted probabilities and their ratio with a percentile-bootstrap interval."""
    w = np.asarray(weight, dtype=float)
    u = np.asarray(unmitigated, dtype=bool)
    m = np.asarray(mitigated, dtype=bool)
    if not (w.shape == u.shape == m.shape) or w.ndim != 1 or not np.isfinite(w).all() or (w < 0).any():
        raise ValueError("weights and outcomes: equal 1-D shapes, finite non-negative weights")
    total, wu, wm = w.sum(), (w * u).sum(), (w * m).sum()
    ratio = wm / wu if wu > 0 else float("nan")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(w), size=(n_boot, len(w)))
    bu, bm = (w[idx] * u[idx]).sum(axis=1), (w[idx] * m[idx]).sum(axis=1)
    ok = bu > 0
    boot = bm[ok] / bu[ok]
    alpha = (1 - level) / 2
    lo, hi = np.quantile(boot, [alpha, 1 - alpha]) if boot.size else (float("nan"), float("nan"))
    if boot.size and not m.any():  # every resample is 0: the upper end from the zero-event binomial bound
        hi = -np.log(alpha) / int(u.sum())
    return RatioEstimate(
        unmitigated=float(wu / total),
        mitigated=float(wm / total),
        ratio=float(ratio),
        ci_low=float(lo),
        ci_high=float(hi),
        events_unmitigated=int(u.sum()),
        events_mitigated=int(m.sum()),
    )
