"""The altitude band dimension: an absolute altitude grid, a level-out at the vertical rate to each
target (DAIDALUS' altitude bands), tested per target by the compiled loops on the level-out samples
of :func:`models.air.bands.maneuvers.alt_samples`."""

from __future__ import annotations

import math

import numpy as np

from models.air.bands import loops as bl
from models.air.bands import maneuvers
from models.air.bands.dimensions import NO_REL, Dimension, green_test, has_run
from models.air.bands.intervals import true_runs, union_of
from models.air.bands.volumes import Check


class AltBands(Dimension):
    """Absolute altitude grid min + j*step; a level-out at the vertical rate per target."""

    name, index_of_recovery = "alt", 3

    def own_value(self, own):
        return float(own[2])

    def value_range(self, own):
        return self.prm.alt_min, self.prm.alt_max

    def step(self):
        return self.prm.alt_step

    def instantaneous(self):
        return self.prm.vertical_rate == 0.0 or self.prm.vertical_accel == 0.0

    def n_targets(self):
        return int(math.floor((self.prm.alt_max - self.prm.alt_min) / self.prm.alt_step + 1e-9)) + 1

    def targets(self):
        return self.prm.alt_min + np.arange(self.n_targets() + 1) * self.prm.alt_step

    def masks(self, own, si, vi, chk: Check):
        return self._targets(own, si, vi, chk, False)

    def width(self, own) -> int:
        return self.n_targets() + 1

    def green_all(self, own, si, vi, chk: Check, prior=None, run=0):
        return self._targets(own, si, vi, chk, True, prior, run)

    def has_run(self, own, si, vi, chk: Check, prior=None, run=2) -> bool:
        return has_run(self._targets(own, si, vi, chk, True, prior, run), run)

    def any_green(self, own, si, vi, chk: Check) -> bool:
        return self.has_run(own, si, vi, chk, run=1)

    def _targets(self, own, si, vi, chk: Check, combined, prior=None, run=0):
        tgt = self.targets()
        if combined and prior is None:
            prior = np.ones(tgt.shape[0], dtype=np.bool_)
        own = np.asarray(own, dtype=float)
        la = self.prm.lookahead
        if self.instantaneous():
            level_pos, level_vel = _level(own, tgt)
            args = (level_pos, level_vel, si, vi, green_test(chk, la))
            return bl.instant_side_all(*args, prior, run) if combined else bl.instant_side(*args)
        lv, test = self._level_out(own, tgt), green_test(chk, la)
        return (
            bl.altitude_targets_all(lv, si, vi, test, prior, run) if combined else bl.altitude_targets(lv, si, vi, test)
        )

    def search_geometry(self, own):
        """(is altitude, side samples, level-out samples) for models.air.bands.search: the level-out
        samples here."""
        own = np.asarray(own, dtype=float)
        return True, NO_REL, self._level_out(own, self.targets())

    def _level_out(self, own, tgt) -> bl.LevelOut:
        """The level-out samples of every target (``maneuvers.alt_samples``, once per ownship state) and the level states."""
        times, ts, used, pos, vel, p1, v1, rep = self._memo(own, "alt", lambda: self._alt_geometry(own, tgt))
        t1c, t2c, t3c, _, _, ok = times
        return bl.LevelOut(ts, used, pos, vel, p1, v1, t1c, t2c, t3c, ok, rep, *_level(own, tgt))

    def _alt_geometry(self, own, tgt):
        p = self.prm
        return maneuvers.alt_samples(own, tgt, p.vertical_rate, p.vertical_accel, p.lookahead)

    def none_intervals(self, own, mask):
        st, lo, hi = self.prm.alt_step, self.prm.alt_min, self.prm.alt_max
        out = []
        for a, b in true_runs(mask):
            out.extend(self._clip(lo + a * st, lo + b * st, lo, hi))
        return union_of(out)


def _level(own, tgt):
    """Positions and velocities (J, 3) of the ownship level at each target altitude, now."""
    level_pos = np.stack([np.full_like(tgt, own[0]), np.full_like(tgt, own[1]), tgt], axis=-1)
    level_vel = np.stack([np.full_like(tgt, own[3]), np.full_like(tgt, own[4]), np.zeros_like(tgt)], axis=-1)
    return level_pos, level_vel
