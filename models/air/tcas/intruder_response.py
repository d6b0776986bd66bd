"""An intruder that responds: TCAS II on board the intruder and its pilot flying the RAs.

Each second the intruder's TCAS (``models.air.tcas.logic``: TA/RA detection by sensitivity level, RA
selection, strengthening and reversal, one :class:`models.air.tcas.logic.RATracker` per encounter)
looks at the ownship.  Its pilot follows the RA with the standard response of the RA logic: after
``delay`` s from the RA (5 s for the first, 2.5 s for a strengthening or reversal) the vertical
speed moves towards the RA's rate at ``accel`` (0.25 g, 0.35 g; during a change's delay the
response so far is held),

    vs(t + dt) = vs(t) + clip(vs_RA - vs(t), -accel dt, accel dt),

and the intruder keeps its track's heading and speed.  Until the delay has passed it flies its
track; once the RA is over, its track's heading and speed from where it is and back to the track's
vertical rate at the first RA's acceleration (``models.air.safety.flights.mitigated_operator``).  The altitudes are the encounter
model's (ft AGL) and stand in for the pressure altitude that selects the sensitivity level.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air.tcas import logic as tcas


@dataclass(frozen=True)
class IntruderTCAS:
    """The intruder's TCAS II: thresholds and RA logic (SI, ``config.resolvers.schema``)."""

    table: tcas.TCASTable
    logic: tcas.RALogic


class RAResponse:
    """The RAs of ``n`` equipped intruders over one clock and their pilots' vertical-speed commands."""

    def __init__(self, equip: IntruderTCAS, n: int):
        self.equip = equip
        self.trackers: dict = {}
        self.active = np.zeros(n, dtype=bool)
        self.responding = np.zeros(n, dtype=bool)  # flying an RA (held through a change's delay)
        self.first_ra = np.full(n, np.nan)  # s, the first RA of each encounter
        self.kinds: dict = {}  # encounter -> the RA kinds issued, in order

    def command(self, t: float, intr: np.ndarray, own: np.ndarray, vs: np.ndarray, dt: float):
        """``(flying, vs_cmd)``: which intruders fly an RA now and their vertical-speed commands, from
        the intruders' and the ownships' state rows (n, 6) and the intruders' vertical speeds."""
        s = tuple(intr[:, k] - own[:, k] for k in range(3))
        v = tuple(intr[:, k] - own[:, k] for k in range(3, 6))
        ra = tcas.threats(intr[:, 2], s, v, self.equip.table).ra
        flying, cmd = np.zeros(len(vs), dtype=bool), vs.copy()
        for j in np.flatnonzero(ra | self.active):
            tr = self.trackers.setdefault(j, tcas.RATracker(self.equip.logic, self.equip.table))
            adv = tr.update(t, intr[j], own[j])
            self.active[j] = adv is not None
            if adv is None:
                self.responding[j] = False
                continue
            if np.isnan(self.first_ra[j]):
                self.first_ra[j] = t
            kinds = self.kinds.setdefault(j, [])
            if not kinds or kinds[-1] != adv.kind:
                kinds.append(adv.kind)
            if t >= adv.issued_at + adv.delay:
                self.responding[j] = True
                step = adv.accel * dt
                cmd[j] = vs[j] + np.clip(adv.target_vs - vs[j], -step, step)
            flying[j] = self.responding[j]  # a strengthening or reversal: the last response held until its delay
        return flying, cmd
