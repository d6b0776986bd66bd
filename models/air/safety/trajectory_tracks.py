"""Ownship tracks cut from a set of recorded trajectories, as MIT LL's pairing tool cuts them
(``sampleTrajectory.m``, with ``applyOwnshipFilterSampling = 0``).

A trajectory is usable when its metadata has a positive minimum altitude MSL and AGL and a positive
minimum speed.  For each track one trajectory is drawn among the usable ones, uniformly or in
proportion to its ``Track_length`` (``sampleByDurationOwnship``); one whose duration (last time less
first) does not exceed the track's ``steps`` is drawn again (the tool rejects it and draws anew;
MATLAB's ``randi`` needs at least one start).  The segment starts at a sample drawn uniformly among
the first ``duration - steps`` (the tool's ``randi(sampleTime - duration)``, so the last samples
of a trajectory are never a start) and runs ``steps`` samples, its position taken about its own first
point.
"""

from __future__ import annotations

import numpy as np

from models.air.safety.tracks import Tracks


def usable(meta) -> np.ndarray:
    """The trajectories the tool may draw: positive minimum altitudes (MSL, AGL) and speed.

    Parameters
    ----------
    meta : pandas.DataFrame
        The set's metadata (``formats.trajectory_set.read_metadata``).

    Returns
    -------
    numpy.ndarray
        bool per row.
    """
    return (meta.Min_Alt_msl.to_numpy() > 0) & (meta.Min_Alt_agl.to_numpy() > 0) & (meta.Min_Speed.to_numpy() > 0)


def segments(meta, trajectories: list, n: int, steps: int, rng: np.random.Generator, by_duration: bool) -> Tracks:
    """``n`` ownship tracks of ``steps`` samples (1 s apart) cut from the trajectories.

    Parameters
    ----------
    meta : pandas.DataFrame
        The set's metadata, one row per trajectory in ``trajectories``' order.
    trajectories : list of models.air.flight.pointmass.State
        The trajectories (SI, 1 s apart; ``formats.trajectory_set.read_set``).
    n, steps : int
        Tracks to cut and samples per track.
    rng : numpy.random.Generator
        The draws of trajectories and starts.
    by_duration : bool
        Trajectories drawn in proportion to their ``Track_length`` (else uniformly).

    Returns
    -------
    Tracks
        States (steps, n): x, y about each segment's first point, h, track, airspeed, vertical speed.
    """
    ok = usable(meta)
    length = np.array([len(t.x) for t in trajectories])
    long_enough = (length - 1) - steps >= 1
    if not (ok & long_enough).any():
        raise ValueError(f"no usable trajectory longer than {steps} s")
    weight = np.where(ok, meta.Track_length.to_numpy(float) if by_duration else 1.0, 0.0)
    weight = weight / weight.sum()
    pick = np.empty(0, dtype=np.int64)
    while len(pick) < n:  # too short: drawn again
        k = rng.choice(len(trajectories), size=n - len(pick), p=weight)
        pick = np.concatenate([pick, k[long_enough[k]]])
    start = rng.integers(0, length[pick] - 1 - steps)
    idx = start[None, :] + np.arange(steps)[:, None]  # (steps, n)

    def cut(field):
        return np.stack([getattr(trajectories[k], field)[idx[:, j]] for j, k in enumerate(pick)], axis=1)

    x, y = cut("x"), cut("y")
    return Tracks(
        t=np.arange(steps, dtype=float),
        ids=tuple(range(n)),
        x=x - x[0],
        y=y - y[0],
        h=cut("h"),
        trk=cut("trk"),
        tas=cut("tas"),
        vs=cut("vs"),
    )
