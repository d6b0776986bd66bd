"""Detector parameters in SI: which pairwise criterion the detect stage evaluates, how the
neighbour search prefilters pairs, and the per-pair alerting logic over time.

Built once from the detector config (``config.air.models.detector_of``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Optional

from models.air.wellclear.dwc import Alerter


@dataclass(frozen=True)
class CACriterion:
    """The thesis' conflict alert: CPA inside the cylinder (distance, height) within the horizon."""

    distance: float  # m
    height: float  # m
    horizon: float  # s
    sample: float  # s, sample spacing of the sampled form
    sampled: bool  # True: the thesis' sampled form; False: the exact CPA criterion


@dataclass(frozen=True)
class AlertFilter:
    """DAIDALUS' M-of-N, persistence and hysteresis applied to each pair's level series."""

    hysteresis: float  # s
    persistence: float  # s
    m: int
    n: int


@dataclass(frozen=True)
class DetectorParams:
    name: str
    kind: str  # "dwc" (DO-365 Well Clear) | "ca" (conflict alert)
    alerter: Optional[Alerter]  # the DWC alerter (kind dwc)
    alerter_index: int  # its 1-based index in the configuration (reported in the bands rows)
    corrective_level: int  # the level whose volume, violated now, is LoWC
    lowc_score: int  # WCS of a loss of well clear
    ca: Optional[CACriterion]  # kind ca
    alert_filter: Optional[AlertFilter]  # None: each step's level as it is
    neighbours: str  # "reach" (exact grid) | "thesis" (fixed cells, adjacent only) | "brute"
    thesis_cell: float  # m, cell side of the thesis grid
