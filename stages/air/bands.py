"""bands: DAIDALUS-style guidance bands of the ownship at one step of the run.

The step is the first one at which the ownship's WCS reaches the corrective
level (or the step nearest ``plot.bands_time_s``); every other live aircraft
is an intruder, alerted with the detector's alerter.  Under a wind the bands
are computed in the air frame (velocities less the wind), as DAIDALUS does
once a wind is set: hdir is then the heading and hs the airspeed.  The bands parameters
are the composed ``solver`` when it is ``daidalus_bands``, otherwise
``conf/solver/daidalus_bands.yaml``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

import numpy as np
import pandas as pd

from formats.encounters import Encounters
from models.air.bands import snapshots as band_snapshots
from models.air.bands import solver as bands
from models.air.wellclear import dwc as wellclear
from models.air.wellclear.detector import DetectorParams
from reports import bands_table


@dataclass(frozen=True)
class Snapshot:
    time_s: float
    bands: pd.DataFrame
    resolutions: pd.DataFrame
    air_frame: bool = False  # a wind blows: hdir is the heading, hs the airspeed


def pick_step(t, wcs_own, corrective: int, at_time: Optional[float]) -> Optional[int]:
    if at_time is not None:
        return int(np.argmin(np.abs(t - at_time)))
    hit = np.flatnonzero(wcs_own >= corrective)
    return int(hit[0]) if hit.size else None


def run(sim, wcs, det: DetectorParams, params: bands.BandsParams, at_time: Optional[float]) -> Optional[Snapshot]:
    own_i = sim.ownship
    k = pick_step(sim.traj.t, wcs[:, own_i], det.corrective_level, at_time)
    if k is None:
        return None
    states = sim.traj.air_relative(sim.traj.stacked()[k])  # bands in the air frame: heading / airspeed under wind
    others = [j for j in range(states.shape[0]) if j != own_i and np.isfinite(states[j]).all()]
    if not others or not np.isfinite(states[own_i]).all():
        return None
    n = len(others)
    enc = Encounters(
        case_id=np.full(n, f"t={sim.traj.t[k]:.0f}s"),
        time=np.full(n, float(sim.traj.t[k])),
        ownship=np.full(n, sim.traj.ids[own_i]),
        traffic=np.array([sim.traj.ids[j] for j in others]),
        alerter=np.full(n, det.alerter_index),
        own=np.repeat(states[own_i][None, :], n, axis=0),
        intr=states[others],
    )
    al = det.alerter
    s = tuple(enc.own[:, c] - enc.intr[:, c] for c in range(3))
    v = tuple(enc.own[:, c] - enc.intr[:, c] for c in range(3, 6))
    levels = wellclear.evaluate(s, v, al).alert_level
    solver = bands.BandsSolver(params)
    mode = "instantaneous" if params == params.instantaneous() else "kinematic"
    snapshots = band_snapshots.snapshots_of(enc)
    results, _ = band_snapshots.compute_bands(enc, snapshots, [al] * n, solver)
    b, r = bands_table.bands_frames(snapshots, results, [al] * n, mode, dwc_levels=levels)
    return Snapshot(time_s=float(sim.traj.t[k]), bands=b, resolutions=r, air_frame=any(sim.traj.wind))
