"""Barometric altimetry error as ICAO Annex 10 (Vol. IV, 4.4.2.4) models it for ACAS safety studies.

An aircraft's reported altitude carries a bias e drawn once per encounter from a Laplace density,
p(e) = exp(-|e| / lambda) / (2 lambda), whose scale lambda depends on the altitude layer: an aircraft
with a good (Mode S / ACAS-class) altimeter has lambda_1, any other has lambda_1 with probability
p_1 and lambda_2 otherwise.  The table is :data:`ICAO_ANNEX10` (ft); DEGAS flies it twice, as the
sensors' altitude error (``TSAA_Model_External_Functions.degradeAlt``: the layer of the first
altitude of the track, upper edges exclusive) and as the probability of an NMAC given the miss
distances (``CommonMetrics.compute_pNMAC``: the layer of the mean altitude at the closest approach,
upper edges inclusive).

The difference D = e_1 - e_2 of two independent biases has the survival function, for x >= 0,

    S(x) = (l1^2 exp(-x / l1) - l2^2 exp(-x / l2)) / (2 (l1^2 - l2^2))      (l1 != l2)
    S(x) = exp(-x / l) (2 + x / l) / 4                                       (l1 = l2 = l)

(the convolution of the two densities), and S(-x) = 1 - S(x).  All lengths here are in metres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from models import units as u

# ICAO Annex 10 Vol. IV 4.4.2.4 (the values DEGAS's Transponder.m, CommonMetrics.m and
# TSAA_Model_External_Functions.m carry): per altitude layer, its upper edge (ft; the last is open),
# lambda_1 and lambda_2 (ft) and the probability p_1 that an aircraft without a good altimeter has
# lambda_1.
ICAO_ANNEX10 = {
    "top_ft": (2300.0, 5000.0, 10000.0, 20000.0, 41000.0, np.inf),
    "lambda1_ft": (35.0, 38.0, 43.0, 58.0, 72.0, 94.0),
    "lambda2_ft": (60.0, 60.0, 69.0, 87.0, 101.0, 101.0),
    "p_lambda1": (0.391, 0.320, 0.345, 0.610, 0.610, 0.610),
}

TRANSPONDERS = ("mode_s", "mode_c", "none")  # mode_s: a good altimeter (lambda_1); the others: the mixture


@dataclass(frozen=True)
class AltimetryTable:
    """An altimetry error table in SI: the layers' upper edges (m), lambda_1, lambda_2 (m) and p_1."""

    top: np.ndarray
    lambda1: np.ndarray
    lambda2: np.ndarray
    p1: np.ndarray


def icao_annex10() -> AltimetryTable:
    """:data:`ICAO_ANNEX10` in metres.

    Returns
    -------
    AltimetryTable
        The layers' upper edges (m) and the Laplace scales lambda_1, lambda_2 (m) with the mixture weight p_1.
    """
    t = ICAO_ANNEX10
    return AltimetryTable(
        top=np.asarray(t["top_ft"]) * u.FT,
        lambda1=np.asarray(t["lambda1_ft"]) * u.FT,
        lambda2=np.asarray(t["lambda2_ft"]) * u.FT,
        p1=np.asarray(t["p_lambda1"]),
    )


def layer(table: AltimetryTable, alt: np.ndarray, inclusive: bool) -> np.ndarray:
    """0-based layer of each altitude (m): upper edges inclusive (``compute_pNMAC``) or exclusive
    (``degradeAlt``).

    Parameters
    ----------
    table : AltimetryTable
        The error table.
    alt : numpy.ndarray
        Altitudes (m).
    inclusive : bool
        Upper edges inclusive.

    Returns
    -------
    numpy.ndarray
        int, like ``alt``.
    """
    return np.searchsorted(table.top, np.asarray(alt, dtype=float), side="left" if inclusive else "right")


def draw_bias(table: AltimetryTable, alt0: np.ndarray, good: bool, rng: np.random.Generator) -> np.ndarray:
    """One bias (m) per aircraft at initial altitudes ``alt0`` (m): lambda_1 for a good altimeter,
    else lambda_1 with probability p_1 and lambda_2 otherwise (``degradeAlt``: a uniform draw for the
    scale, then -lambda sgn(v) ln(1 - 2|v|), v uniform on [-1/2, 1/2)).

    Parameters
    ----------
    table : AltimetryTable
        The error table.
    alt0 : numpy.ndarray
        Initial altitudes (m), one per aircraft.
    good : bool
        A good altimeter (lambda_1 always).
    rng : numpy.random.Generator
        The draws' generator.

    Returns
    -------
    numpy.ndarray
        Biases (m), like ``alt0``.
    """
    k = layer(table, alt0, inclusive=False)
    pick = rng.random(k.shape)
    lam = table.lambda1[k] if good else np.where(pick <= table.p1[k], table.lambda1[k], table.lambda2[k])
    v = rng.random(k.shape) - 0.5
    return -lam * np.sign(v) * np.log1p(-2.0 * np.abs(v))


def difference_sf(x: np.ndarray, l1: np.ndarray, l2: np.ndarray) -> np.ndarray:
    """P(e_1 - e_2 > x) for independent Laplace biases of scales ``l1``, ``l2`` (m).

    Parameters
    ----------
    x : numpy.ndarray
        Thresholds (m).
    l1, l2 : numpy.ndarray
        The two Laplace scales (m), broadcast with ``x``.

    Returns
    -------
    numpy.ndarray
        The survival function of e_1 - e_2 at ``x``.
    """
    x, l1, l2 = np.broadcast_arrays(*(np.asarray(a, dtype=float) for a in (x, l1, l2)))
    a = np.abs(x)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        same = np.exp(-a / l1) * (2.0 + a / l1) / 4.0
        differ = (l1**2 * np.exp(-a / l1) - l2**2 * np.exp(-a / l2)) / (2.0 * (l1**2 - l2**2))
    sf = np.where(np.isclose(l1, l2, rtol=1e-9, atol=0.0), same, differ)
    return np.where(x >= 0, sf, 1.0 - sf)


def p_within(v: np.ndarray, half: float, l1, l2) -> np.ndarray:
    """P(|v + e_1 - e_2| <= half): the chance that the true vertical separation is inside +-``half``
    given the reported one ``v`` (m).

    Parameters
    ----------
    v : numpy.ndarray
        Reported vertical separations (m).
    half : float
        The half-height of the band (m).
    l1, l2 : array_like
        The two Laplace scales (m).

    Returns
    -------
    numpy.ndarray
        Probabilities, like ``v``.
    """
    v = np.asarray(v, dtype=float)
    return difference_sf(-half - v, l1, l2) - difference_sf(half - v, l1, l2)


def p_nmac(
    table: AltimetryTable, h_miss, v_miss, alt, nmac_h: float, nmac_v: float, own_good: bool, intruder_good: bool
) -> np.ndarray:
    """P(NMAC) of each encounter under altimetry error (``compute_pNMAC``): 0 unless the horizontal
    miss distance is below ``nmac_h``; else P(|v + e_own - e_intruder| <= ``nmac_v``), each bias's
    scale lambda_1 for a good altimeter and the p_1 mixture otherwise, in the layer of ``alt`` (m).

    Parameters
    ----------
    table : AltimetryTable
        The error table.
    h_miss, v_miss : array_like
        Each encounter's horizontal and vertical miss distances (m).
    alt : array_like
        The altitude whose layer gives the scales (m).
    nmac_h, nmac_v : float
        The NMAC cylinder's radius and half-height (m).
    own_good, intruder_good : bool
        Each aircraft's altimeter is good (lambda_1 only).

    Returns
    -------
    numpy.ndarray
        P(NMAC) of each encounter.
    """
    k = layer(table, alt, inclusive=True)
    l1, l2, p1 = table.lambda1[k], table.lambda2[k], table.p1[k]
    own = [(1.0, l1)] if own_good else [(p1, l1), (1.0 - p1, l2)]
    intr = [(1.0, l1)] if intruder_good else [(p1, l1), (1.0 - p1, l2)]
    p = sum(wa * wb * p_within(v_miss, nmac_v, la, lb) for wa, la in own for wb, lb in intr)
    return np.where(np.asarray(h_miss) < nmac_h, p, 0.0)
