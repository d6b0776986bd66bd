"""The thesis cost of a flown resolution and the rule that chooses one (docs/models.md A7, A6).

    cost = W_rank F_rank + W_ht F_ht + W_wcs F_wcs

with F_rank the manoeuvre's rank (its cost-group value), F_ht = (T_end - T_start) / T_lookahead
(T_start the manoeuvre start, T_end the start of the return: the holding time over the lookahead)
and F_wcs = sum over the counted steps of WCS x w, w = 1 except at LoWC (WCS 4) where w = T_end -
T_start.  Which steps are counted (up to the end of the flight or the return, from the manoeuvre
or from the first alert) is the caller's (``stages.air.score``).

Selection: the first candidate is the best so far; a conflict-free candidate beats a conflicting
one; of two conflict-free candidates the lower cost wins.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class CostTerms:
    """The three weighted terms of one resolution's cost and their sum (dimensionless)."""

    rank: float
    holding: float
    wcs: float
    total: float


def wcs_sum(counts, hold_s: float) -> float:
    """F_wcs from the counted steps at WCS 1, 2, 3 and 4 (``counts``); a LoWC step weighs ``hold_s``.

    Parameters
    ----------
    counts : sequence of int
        Steps of the flight at WCS 1, 2, 3 and 4.
    hold_s : float
        The weight of a LoWC step beyond its score (s).

    Returns
    -------
    float
        n1 + 2 n2 + 3 n3 + 4 n4 hold_s.
    """
    n1, n2, n3, n4 = counts
    return n1 * 1 + n2 * 2 + n3 * 3 + n4 * 4 * hold_s


def cost(rank: float, hold_s: float, counts, w_rank: float, w_ht: float, w_wcs: float, lookahead_s: float) -> CostTerms:
    """The cost of one resolution.

    Parameters
    ----------
    rank : float
        F_rank, the manoeuvre's rank value.
    hold_s : float
        T_end - T_start, s.
    counts : sequence of 4 int
        Counted steps at WCS 1, 2, 3, 4.
    w_rank, w_ht, w_wcs : float
        The weights (thesis: 0.1, 0.5, 1).
    lookahead_s : float
        T_lookahead, s (thesis: 180).

    Returns
    -------
    CostTerms
    """
    c_rank = w_rank * rank
    c_hold = w_ht * hold_s / lookahead_s
    c_wcs = w_wcs * wcs_sum(counts, hold_s)
    return CostTerms(rank=c_rank, holding=c_hold, wcs=c_wcs, total=c_rank + c_hold + c_wcs)


def select(rows) -> int:
    """Index of the chosen row of ``rows`` (mappings with ``conflict`` and ``cost``), by the thesis' rules.

    Parameters
    ----------
    rows : sequence of mapping
        The resolutions, each with ``conflict`` (bool: still in conflict) and ``cost``.

    Returns
    -------
    int
        A conflict-free row of least cost; without any, the first row.
    """
    best = None
    for i, r in enumerate(rows):
        if best is None:
            best = i
        elif rows[best]["conflict"] and not r["conflict"]:
            best = i
        elif not rows[best]["conflict"] and not r["conflict"] and r["cost"] < rows[best]["cost"]:
            best = i
    return best
