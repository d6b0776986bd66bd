"""The volumes a band candidate is checked against, for the compiled loops (models.air.bands.kernels):
a DWC level volume, a recovery cylinder, and one none-band evaluation over [B, T]."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models.air.wellclear.dwc import WCVThresholds
from models.air.wellclear.sum import PLAIN, ROW


def row(th: WCVThresholds) -> tuple:
    """A level's volume row (models.air.wellclear.sum.ROW values): its thresholds dthr, zthr, tthr, tcoa and
    the pair's sensor-uncertainty terms (zeros without them: WCV_TAUMOD).

    Parameters
    ----------
    th : WCVThresholds
        The level's volume, with the pair's uncertainty terms if it has them.

    Returns
    -------
    tuple of float
        The ROW values.
    """
    return (th.dthr, th.zthr, th.tthr, th.tcoa) + (tuple(th.uncertainty) or (0.0,) * (ROW - PLAIN))


class WCV:
    """A DWC level volume (WCV_TAUMOD + WCV_TCOA) for the compiled loops; thresholds may be
    per-intruder arrays (one parameter row per intruder)."""

    kind = 0

    def __init__(self, th: WCVThresholds):
        self.th = th
        self.params = np.column_stack(np.broadcast_arrays(*(np.atleast_1d(np.asarray(x, float)) for x in row(th))))

    @classmethod
    def rows(cls, params: np.ndarray) -> "WCV":
        """The volume of parameter rows (N, ROW) per intruder (:func:`row`)."""
        obj = cls.__new__(cls)
        obj.th, obj.params = None, params
        return obj

    @classmethod
    def of(cls, ths) -> "WCV":
        """One row per WCVThresholds of ``ths`` (scalar thresholds, one per intruder)."""
        return cls.rows(np.array([row(t) for t in ths], dtype=float).reshape(-1, ROW))

    def take(self, sel) -> "WCV":
        """The rows of the intruders selected by ``sel`` (index or mask)."""
        return WCV.rows(self.params[sel])


class Cylinder:
    """Cylinder of radius D and half-height H (DAIDALUS CDCylinder / CD3D) for the compiled loops."""

    kind = 1

    def __init__(self, D: float, H: float):
        self.D, self.H = float(D), float(H)
        self.params = np.array([[self.D, self.H]])


@dataclass(frozen=True)
class Check:
    """One none-band evaluation: the conflict volume over [B, T] and, optionally,
    a recovery volume that must not be entered over [0, B] (T per intruder)."""

    det: object
    B: float
    T: np.ndarray
    rec: object = None
    los_step: bool = True  # a loss on the manoeuvre path: over each sample step (bands) or at the sample
