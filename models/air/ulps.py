"""DAIDALUS' floating-point comparison (``Util.almost_equals``): two doubles are equal when they lie
within a number of units in the last place of each other, counted on the doubles' bit patterns read
as sign-magnitude integers (so the count runs through zero).  :mod:`models.air.wellclear` compares at
PRECISION13 with DAIDALUS' near-zero rule, :mod:`models.air.band_hysteresis` at PRECISION5; the
compiled kernels' twin is :func:`models.air.wcv_kernels.almost_equals`."""

from __future__ import annotations

import math
import struct

PRECISION13 = 16348  # ULPs: about 13 significant digits (DAIDALUS PRECISION13, its default)
PRECISION5 = 1 << 40  # ULPs: about 2.4e-4 relative (DAIDALUS PRECISION5)
ZERO_TOL = 1.0e-13  # two values this close to 0, one of them exactly 0, are equal (PRECISION13's rule)
INT64_MIN = -(2**63)


def ordered_int(x: float) -> int:
    """The bits of double ``x`` as an integer that orders like the doubles (negatives mirrored)."""
    i = struct.unpack("<q", struct.pack("<d", x))[0]
    return INT64_MIN - i if i < 0 else i


def almost_equal(a: float, b: float, ulps: int = PRECISION13, near_zero: bool = True) -> bool:
    """a ~= b within ``ulps`` units in the last place; infinities and NaN only when identical;
    ``near_zero``: also two values within :data:`ZERO_TOL` of 0, one of them exactly 0."""
    if a == b:
        return True
    if near_zero and (a == 0.0 or b == 0.0) and abs(a) < ZERO_TOL and abs(b) < ZERO_TOL:
        return True
    if not (math.isfinite(a) and math.isfinite(b)):
        return False
    return abs(ordered_int(a) - ordered_int(b)) <= ulps
