"""Safety metrics over a weighted encounter set: probabilities, risk ratio, LoWC ratio, with CIs.

With encounter weights ``w_i`` (``models.air.safety.pairing``) an event's nominal probability
is the self-normalised ``P = sum_i w_i e_i / sum_i w_i``.  The same encounters are flown
unmitigated (``u_i``) and mitigated (``m_i``), so a ratio needs no normaliser:

    ratio = sum_i w_i m_i / sum_i w_i u_i      (risk ratio for NMAC, LoWC ratio for loss of well clear).

Every estimate here is such a ratio of weighted sums, ``sum_i w_i a_i / sum_i w_i b_i``; its 95 %
confidence interval is the percentile bootstrap over encounters (pairs resampled together, so
their correlation is kept), ``n_boot`` resamples from a seeded generator.  The resamples are drawn
a few at a time as counts per encounter, so memory stays ``O(n)`` whatever ``n_boot``.

The effective sample size of a weighted set is Kish's ``(sum w)^2 / sum w^2``.  Without a single
mitigated event every resample's ratio is 0, so the upper end is the zero-event binomial bound
``-ln((1 - level) / 2) / n_eff`` (3.69 / n_eff at 95 %) over the effective sample size n_eff of
the encounters with the unmitigated event.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


def kish(weight) -> float:
    """Kish's effective sample size (sum w)^2 / sum w^2 (0 for an empty set).

    Parameters
    ----------
    weight : array_like
        The encounters' importance weights.

    Returns
    -------
    float
        The effective number of encounters.
    """
    w = np.asarray(weight, dtype=float)
    s2 = float((w * w).sum())
    return float(w.sum() ** 2 / s2) if s2 > 0 else 0.0


def weighted_ratios(weight, pairs, n_boot: int, seed: int, level: float = 0.95, chunk: int = 4_000_000):
    """Estimates ``sum w a / sum w b`` for each (a, b) of ``pairs`` and their percentile-bootstrap
    intervals: arrays (estimate, low, high), NaN where a denominator is 0.  Resamples are drawn
    ``chunk // n`` at a time as counts per encounter.

    Parameters
    ----------
    weight : array_like
        float (n,): the encounters' weights.
    pairs : sequence of tuple
        (a, b) pairs of bool or float (n,) arrays: numerator and denominator events.
    n_boot : int
        Bootstrap resamples of the encounters.
    seed : int
        The resamples' seed.
    level : float
        The intervals' level.
    chunk : int
        Resample counts held in memory at a time.

    Returns
    -------
    tuple of numpy.ndarray
        The estimates, the lower and the upper ends, one per pair.
    """
    w = np.asarray(weight, dtype=float)
    n = len(w)
    mat = np.column_stack([w * np.asarray(x, dtype=float) for ab in pairs for x in ab])  # (n, 2k)
    with np.errstate(invalid="ignore", divide="ignore"):
        tot = mat.sum(axis=0)
        est = tot[0::2] / tot[1::2]
        rng = np.random.default_rng(seed)
        boots = np.empty((n_boot, len(pairs)))
        step = max(1, chunk // max(n, 1))
        for start in range(0, n_boot, step):
            b = min(step, n_boot - start)
            idx = rng.integers(0, n, size=(b, n)) + (np.arange(b) * n)[:, None]
            counts = np.bincount(idx.ravel(), minlength=b * n).reshape(b, n).astype(float)
            sums = counts @ mat
            boots[start : start + b] = sums[:, 0::2] / sums[:, 1::2]
    alpha = (1 - level) / 2
    lo, hi = np.full(len(pairs), np.nan), np.full(len(pairs), np.nan)
    for j in range(len(pairs)):
        ok = np.isfinite(boots[:, j])
        if ok.any():
            lo[j], hi[j] = np.quantile(boots[ok, j], [alpha, 1 - alpha])
    return est, lo, hi


@dataclass(frozen=True)
class RatioEstimate:
    unmitigated: float  # weighted probability without the DAA
    unmitigated_ci: tuple
    mitigated: float  # with it
    mitigated_ci: tuple
    ratio: float  # mitigated / unmitigated (NaN when no unmitigated event)
    ci_low: float
    ci_high: float
    events_unmitigated: int  # encounters with the event (unweighted count)
    events_mitigated: int
    ess_unmitigated: float  # Kish effective sample size among the encounters with the event
    ess_mitigated: float
    zero_event_bound: bool  # the upper end is the zero-event bound (no mitigated event)


def ratio_estimates(weight, events: dict, n_boot: int, seed: int, level: float = 0.95, extra=()):
    """:class:`RatioEstimate` per event (``{name: (unmitigated, mitigated)}`` boolean arrays), all from
    one bootstrap (the same resamples), and the estimates of ``extra`` pairs (see
    :func:`weighted_ratios`) from it too: ``({name: RatioEstimate}, (est, low, high))``.

    Parameters
    ----------
    weight : array_like
        float (n,): finite, non-negative weights (else ValueError).
    events : dict
        Name -> (unmitigated, mitigated) bool arrays (n,).
    n_boot, seed : int
        Bootstrap resamples and their seed.
    level : float
        The intervals' level.
    extra : sequence of tuple
        More (a, b) ratio pairs.

    Returns
    -------
    tuple
        ``{name: RatioEstimate}`` and the extra pairs' (estimates, low, high).
    """
    w = np.asarray(weight, dtype=float)
    if w.ndim != 1 or not np.isfinite(w).all() or (w < 0).any():
        raise ValueError("weights and outcomes: equal 1-D shapes, finite non-negative weights")
    one = np.ones(len(w), dtype=bool)
    pairs, flights = [], {}
    for name, (unmitigated, mitigated) in events.items():
        u, m = np.asarray(unmitigated, dtype=bool), np.asarray(mitigated, dtype=bool)
        if not (w.shape == u.shape == m.shape):
            raise ValueError("weights and outcomes: equal 1-D shapes, finite non-negative weights")
        flights[name] = (u, m)
        pairs += [(u, one), (m, one), (m, u)]
    est, lo, hi = weighted_ratios(w, pairs + list(extra), n_boot, seed, level)
    out = {}
    for j, (name, (u, m)) in enumerate(flights.items()):
        e, a, b = est[3 * j : 3 * j + 3], lo[3 * j : 3 * j + 3], hi[3 * j : 3 * j + 3].copy()
        zero = bool(u.any() and not m.any())
        ess_u = kish(w[u])
        if zero:  # every resample is 0: the upper end from the zero-event binomial bound
            b[2] = -np.log((1 - level) / 2) / ess_u
        out[name] = RatioEstimate(
            unmitigated=float(e[0]),
            unmitigated_ci=(float(a[0]), float(b[0])),
            mitigated=float(e[1]),
            mitigated_ci=(float(a[1]), float(b[1])),
            ratio=float(e[2]),
            ci_low=float(a[2]),
            ci_high=float(b[2]),
            events_unmitigated=int(u.sum()),
            events_mitigated=int(m.sum()),
            ess_unmitigated=ess_u,
            ess_mitigated=kish(w[m]),
            zero_event_bound=zero,
        )
    k = 3 * len(flights)
    return out, (est[k:], lo[k:], hi[k:])


def ratio_estimate(weight, unmitigated, mitigated, n_boot: int, seed: int, level: float = 0.95) -> RatioEstimate:
    """Weighted probabilities and their ratio with percentile-bootstrap intervals.

    Parameters
    ----------
    weight : array_like
        float (n,): the encounters' weights.
    unmitigated, mitigated : array_like
        bool (n,): the event in each flight.
    n_boot, seed : int
        Bootstrap resamples and their seed.
    level : float
        The intervals' level.

    Returns
    -------
    RatioEstimate
        Both probabilities, the ratio, their intervals, event counts and effective sample sizes.
    """
    return ratio_estimates(weight, {"event": (unmitigated, mitigated)}, n_boot, seed, level)[0]["event"]
