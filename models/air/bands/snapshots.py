"""The bands of an encounter table's snapshots: each (case, time) step is one ownship against its
intruders, computed independently on a pool of forked workers, then filtered in time order by the
bands hysteresis (one state per ownship, as one DAIDALUS object walks a file)."""

from __future__ import annotations

import numpy as np

from models.air.bands import hysteresis as band_hysteresis
from models.air.bands import solver as bands
from models.fork_pool import fork_map


def case_groups(enc):
    """Row indices of each (case, time) snapshot in input order: one ownship, its intruders.

    Parameters
    ----------
    enc : formats.encounters.Encounters
        The table of (ownship, intruder) rows.

    Returns
    -------
    list of tuple
        ((case id, time), row indices) per snapshot, in the order the rows first name it.
    """
    keys = list(zip(enc.case_id, enc.time))
    order = []
    seen = {}
    for i, k in enumerate(keys):
        if k not in seen:
            seen[k] = []
            order.append(k)
        seen[k].append(i)
    return [(k, np.array(seen[k])) for k in order]


def snapshots_of(enc):
    """Every (case, time) snapshot of an Encounters table in time order: (case id, time, ownship state,
    row indices, ownship name); ownship-only steps (DAIDALUS writes their all-NONE bands too) have no rows.

    Parameters
    ----------
    enc : formats.encounters.Encounters
        The table of (ownship, intruder) rows and its ownship-only steps.

    Returns
    -------
    list of tuple
        (case id, time s, ownship state (6,), row indices, ownship name) per snapshot.
    """
    snapshots = [(cid, t, enc.own[rows[0]], rows, enc.ownship[rows[0]]) for (cid, t), rows in case_groups(enc)]
    if enc.lone:
        snapshots = sorted(
            snapshots + [(cid, t, own, np.array([], int), name) for cid, t, name, own in enc.lone], key=lambda s: s[1]
        )
    return snapshots


def compute_bands(
    enc, snapshots, alerters_of_rows, solver: bands.BandsSolver, early_levels=None, jobs=1, per_row=None, warm=None
):
    """The bands of every snapshot (``snapshots_of``), and, with ``per_row`` (row index -> value), that
    value of every row in the same task as its snapshot: one pass of ``jobs`` workers
    (models.fork_pool; 0 = every CPU).  Returns (bands results, per-row values in row order or None);
    ``warm`` also runs before the workers fork (the kernels ``per_row`` needs).

    Parameters
    ----------
    enc : formats.encounters.Encounters
        The rows (their intruder states).
    snapshots : list
        :func:`snapshots_of` the table.
    alerters_of_rows : sequence
        The SI alerter of each row.
    solver : BandsSolver
        The band search.
    early_levels : array_like, optional
        Per row, the alert level raised before the row's step (the bands' conflict aircraft).
    jobs : int
        Worker processes (0: every CPU).
    per_row : callable, optional
        Row index -> a value computed beside the bands (e.g. its last time to manoeuvre).
    warm : callable, optional
        Run before the workers fork.

    Returns
    -------
    tuple
        The bands result of every snapshot, and the per-row values in row order (None without
        ``per_row``).
    """
    early_all = None if early_levels is None else np.asarray(early_levels)

    def one(k):
        _, _, own, rows, _ = snapshots[k]
        early = None if early_all is None else early_all[rows]
        res = solver.compute(own, enc.intr[rows], [alerters_of_rows[i] for i in rows], early_levels=early)
        return res, None if per_row is None else [per_row(i) for i in rows]

    def warm_all():
        if len(alerters_of_rows):
            solver.warm_up(alerters_of_rows[0])
        if warm is not None:
            warm()

    out = fork_map(one, len(snapshots), jobs, warm=warm_all)
    if per_row is None:
        return [res for res, _ in out], None
    values = [None] * len(enc)
    for (_, _, _, rows, _), (_, vals) in zip(snapshots, out):
        for i, v in zip(rows, vals):
            values[i] = v
    return [res for res, _ in out], values


def filter_in_time(snapshots, results, solver: bands.BandsSolver, hysteresis) -> None:
    """Apply the bands hysteresis (``models.air.bands.hysteresis.HysteresisParams``) to ``results`` in
    place, in time order, one state per ownship and dimension (it resets when time does not advance, so
    independent pairs stay independent).

    Parameters
    ----------
    snapshots : list
        :func:`snapshots_of` the table, in time order.
    results : list
        The snapshots' bands, changed in place.
    solver : BandsSolver
        The search whose dimensions the hysteresis follows.
    hysteresis : HysteresisParams
        The M-of-N, persistence and hysteresis times of each dimension.

    Returns
    -------
    None
        ``results`` is filtered in place.
    """
    states = {}
    for (_, t, _, _, ownship), res in zip(snapshots, results):
        if ownship not in states:  # one state per ownship, as one DAIDALUS object walks a file
            states[ownship] = {
                d: band_hysteresis.DimensionHysteresis(hysteresis, solver.dims[d].mod, hysteresis.delta[d])
                for d in bands.DIMENSIONS
            }
        solver.with_hysteresis(res, states[ownship], float(t))
