"""DAIDALUS' floating-point comparison (``Util.almost_equals``): two doubles are equal when they lie
within a number of units in the last place of each other, counted on the doubles' bit patterns read
as sign-magnitude integers (so the count runs through zero).  :mod:`models.air.wellclear.dwc` compares at
PRECISION13 with DAIDALUS' near-zero rule, :mod:`models.air.bands.hysteresis` at PRECISION5; the
compiled kernels' twin is :func:`models.air.wellclear.kernels.almost_equals`."""

from __future__ import annotations

import math
import struct

import numpy as np

PRECISION13 = 16348  # ULPs: about 13 significant digits (DAIDALUS PRECISION13, its default)
PRECISION5 = 1 << 40  # ULPs: about 2.4e-4 relative (DAIDALUS PRECISION5)
ZERO_TOL = 1.0e-13  # two values this close to 0, one of them exactly 0, are equal (PRECISION13's rule)
INT64_MIN = -(2**63)


def ordered_int(x: float) -> int:
    """The bits of double ``x`` as an integer that orders like the doubles (negatives mirrored).

    Parameters
    ----------
    x : float
        A double.

    Returns
    -------
    int
        Its IEEE 754 bits as a signed 64-bit integer, negatives mirrored so that the integers order
        as the doubles and their difference counts the doubles between them.
    """
    i = struct.unpack("<q", struct.pack("<d", x))[0]
    return INT64_MIN - i if i < 0 else i


def almost_equal(a: float, b: float, ulps: int = PRECISION13, near_zero: bool = True) -> bool:
    """a ~= b within ``ulps`` units in the last place; infinities and NaN only when identical;
    ``near_zero``: also two values within :data:`ZERO_TOL` of 0, one of them exactly 0.

    Parameters
    ----------
    a, b : float
        The two doubles.
    ulps : int
        The tolerance in units in the last place (:data:`PRECISION13` or :data:`PRECISION5`).
    near_zero : bool
        Whether DAIDALUS' near-zero rule applies.

    Returns
    -------
    bool
        DAIDALUS' ``Util.almost_equals``.
    """
    if a == b:
        return True
    if near_zero and (a == 0.0 or b == 0.0) and abs(a) < ZERO_TOL and abs(b) < ZERO_TOL:
        return True
    if not (math.isfinite(a) and math.isfinite(b)):
        return False
    return abs(ordered_int(a) - ordered_int(b)) <= ulps


def almost_equals(a, b):
    """Element-wise a ~= b within PRECISION13 (16348 units in the last place), as :func:`almost_equal`.

    Two exact zeros-or-tiny values (|x| < 1e-13, one of them exactly 0) are
    equal; infinities and NaN never compare almost-equal unless identical.

    Parameters
    ----------
    a, b : array_like
        Doubles, broadcast against each other.

    Returns
    -------
    numpy.ndarray
        bool, of the broadcast shape.
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if a.size == 1 and b.size == 1:  # one pair: the same test on Python floats, without array overhead
        shape = np.broadcast_shapes(a.shape, b.shape)
        return np.full(shape, almost_equal(float(a.flat[0]), float(b.flat[0])))
    a, b = np.broadcast_arrays(a, b)
    same = a == b
    zero_case = ((a == 0.0) | (b == 0.0)) & (np.abs(a) < ZERO_TOL) & (np.abs(b) < ZERO_TOL)
    finite = np.isfinite(a) & np.isfinite(b)
    with np.errstate(over="ignore"):
        ai = np.ascontiguousarray(a).view(np.int64).copy()
        bi = np.ascontiguousarray(b).view(np.int64).copy()
        ai = np.where(ai < 0, np.int64(INT64_MIN) - ai, ai)
        bi = np.where(bi < 0, np.int64(INT64_MIN) - bi, bi)
        diff = np.abs(ai - bi)
    ulp_close = finite & (diff >= 0) & (diff <= PRECISION13)
    return same | zero_case | ulp_close
