"""The table both encounter readers give (:mod:`formats.daa`, :mod:`formats.pairs_csv`): one row per
(case, intruder) with the ownship and intruder state in a local East-North-Up frame, SI units; and
what the readers share to build it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from config.errors import InputError


@dataclass(frozen=True)
class Encounters:
    """Ownship/intruder states per (case, intruder) row, SI, local ENU frame."""

    case_id: np.ndarray  # str
    time: np.ndarray
    ownship: np.ndarray  # str
    traffic: np.ndarray  # str
    alerter: np.ndarray  # int, 1-based
    own: np.ndarray  # (n, 6): x, y, z, vx, vy, vz
    intr: np.ndarray  # (n, 6)
    lone: tuple = ()  # steps with the ownship only: (case_id, time, ownship id, state (6,)); DAIDALUS bands them
    air_frame: bool = False  # velocities are air-relative (a wind from heading/airspeed columns)
    own_std: np.ndarray = None  # (n, 8) standard deviations, SI, SUMData order (None: not given)
    intr_std: np.ndarray = None

    def __len__(self):
        return len(self.case_id)


def velocity_from_track(trk_deg, gs, vs):
    t = np.radians(trk_deg)
    return gs * np.sin(t), gs * np.cos(t), vs


def alerter_column(path, vals, first_line: int) -> np.ndarray:
    """Alerter indices: whole numbers >= 1 (1-based), never truncated."""
    ok = np.isfinite(vals) & (vals >= 1) & (vals == np.round(vals))
    if not ok.all():
        r = int(np.flatnonzero(~ok)[0])
        raise InputError(f"{path}: line {r + first_line} alerter: got {vals[r]}; expected a whole alerter index >= 1")
    return vals.astype(int)
