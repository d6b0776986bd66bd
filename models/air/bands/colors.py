"""DAIDALUS' band regions and colour points: the order of the regions (``orderOfRegion``,
``orderOfConflictRegion``), which are resolution and which conflict bands, the PRECISION5 comparison of
band edges, and the colour points [left region, value, right region] the band hysteresis keeps
(``ColorValue``: built from intervals, painted over, read back as intervals or at a value)."""

from __future__ import annotations

from models.air.wellclear import ulps

ORDER = {"NONE": 0, "FAR": 1, "MID": 2, "NEAR": 3, "RECOVERY": 4, "UNKNOWN": -1}  # DAIDALUS orderOfRegion
REGION = {v: k for k, v in ORDER.items()}
CONFLICT_ORDER = {"NONE": 0, "RECOVERY": 0, "FAR": 1, "MID": 2, "NEAR": 3, "UNKNOWN": -1}  # orderOfConflictRegion


def valid(reg):
    """A region DAIDALUS knows (not ``UNKNOWN``).

    Parameters
    ----------
    reg : str
        A region's name (``NONE``, ``FAR``, ``MID``, ``NEAR``, ``RECOVERY``, ``UNKNOWN``).

    Returns
    -------
    bool
    """
    return reg != "UNKNOWN"


def resolution_band(reg):
    """A band the ownship may fly: ``NONE`` or ``RECOVERY``.

    Parameters
    ----------
    reg : str
        A region's name (``NONE``, ``FAR``, ``MID``, ``NEAR``, ``RECOVERY``, ``UNKNOWN``).

    Returns
    -------
    bool
    """
    return reg in ("NONE", "RECOVERY")


def conflict_band(reg):
    """A known region that is not a resolution band.

    Parameters
    ----------
    reg : str
        A region's name (``NONE``, ``FAR``, ``MID``, ``NEAR``, ``RECOVERY``, ``UNKNOWN``).

    Returns
    -------
    bool
    """
    return valid(reg) and not resolution_band(reg)


def eq(a, b):
    """DAIDALUS almost_equals at PRECISION5: within 2**40 units in the last place (about 2.4e-4 relative).

    Parameters
    ----------
    a, b : float
        Two band edges or values.

    Returns
    -------
    bool
    """
    return ulps.almost_equal(a, b, ulps.PRECISION5, near_zero=False)


def less(a, b):
    """a < b and the two not :func:`eq`.

    Parameters
    ----------
    a, b : float
        Two band edges or values.

    Returns
    -------
    bool
    """
    return a < b and not eq(a, b)


def modulo(x, mod):
    """``x`` modulo ``mod`` for a circular dimension (mod > 0), else ``x``.

    Parameters
    ----------
    x : float
        A value (SI).
    mod : float
        The dimension's period (2 pi for track), 0 when it is not circular.

    Returns
    -------
    float
    """
    return x % mod if mod > 0 else x


def color_points(intervals, mod):
    """[(low, up, region)] tiling the domain -> colour points [left, value, right].

    Parameters
    ----------
    intervals : list of tuple
        (low, up, region) tiling the dimension's domain.
    mod : float
        Its period (0: not circular; a circular domain joins its ends).

    Returns
    -------
    list of list
        [left region, value, right region] at each edge (DAIDALUS ColorValue).
    """
    first, last = intervals[0][2], intervals[-1][2]
    circular = mod > 0 and eq(intervals[0][0], 0.0) and eq(intervals[-1][1], mod)
    pts = [[last if circular else "UNKNOWN", intervals[0][0], first]]
    for k, (lo, hi, reg) in enumerate(intervals):
        right = intervals[k + 1][2] if k + 1 < len(intervals) else (first if circular else "UNKNOWN")
        pts.append([reg, hi, right])
    return pts


def ranges_of(points, recovery):
    """DAIDALUS makeRangesFromColorValues: merged [(low, up, region)]; NONE is RECOVERY in recovery.

    Parameters
    ----------
    points : list of list
        Colour points [left, value, right].
    recovery : bool
        The bands are recovery bands (their resolution bands are ``RECOVERY``).

    Returns
    -------
    list of tuple
        (low, up, region) with adjacent equal regions merged.
    """

    def res(reg):
        return ("RECOVERY" if recovery else "NONE") if resolution_band(reg) else reg

    out, nxt = [], 0
    for i in range(1, len(points)):
        left, right = res(points[i][0]), res(points[i][2])
        if left != right or i == len(points) - 1:
            out.append((points[nxt][1], points[i][1], left))
            nxt = i
    return out


def region_at(points, val):
    """DAIDALUS ColorValue.region_of: the colour at a value; on a point the resolution side first.

    Parameters
    ----------
    points : list of list
        Colour points [left, value, right].
    val : float
        A value of the dimension (SI).

    Returns
    -------
    str
        The region at ``val`` (``UNKNOWN`` beyond the last point).
    """
    i = 0
    while i < len(points) and less(points[i][1], val):
        i += 1
    if i == len(points):
        return "UNKNOWN"
    left, v, right = points[i]
    if not eq(v, val):
        return left
    if resolution_band(right) or not valid(left):
        return right
    if resolution_band(left) or not valid(right) or CONFLICT_ORDER[left] < CONFLICT_ORDER[right]:
        return left
    return right


def _insert(points, lb, ub, color):
    """Paint (lb, ub) with ``color`` over weaker colours (DAIDALUS ColorValue.insert)."""
    if not points or not less(lb, ub) or not less(points[0][1], ub) or not less(lb, points[-1][1]):
        return
    lb, ub = max(lb, points[0][1]), min(ub, points[-1][1])
    i = 0
    while i + 1 < len(points) and not less(lb, points[i + 1][1]):
        i += 1
    weaker = lambda c: c != "UNKNOWN" and ORDER[c] < ORDER[color]  # noqa: E731
    if i < len(points) - 1 and not eq(points[i][1], lb) and weaker(points[i][2]):
        ext = points[i][2]
        points.insert(i + 1, [ext, lb, ext])
        i += 1
    while i < len(points) - 1 and not less(ub, points[i + 1][1]):
        if weaker(points[i][2]):
            points[i][2] = color
            points[i + 1][0] = color
        i += 1
    if i < len(points) - 1 and not eq(points[i][1], ub) and weaker(points[i][2]):
        ext = points[i][2]
        points[i][2] = color
        points.insert(i + 1, [color, ub, ext])
    if points[0][0] != "UNKNOWN":
        points[0][0] = points[-1][0]
    if points[-1][2] != "UNKNOWN":
        points[-1][2] = points[0][2]


def insert_with_mod(points, lb, ub, mod, color):
    """Paint (lb, ub) with ``color`` over weaker colours; on a circular dimension an interval with
    lb >= ub wraps through 0.

    Parameters
    ----------
    points : list of list
        Colour points, changed in place.
    lb, ub : float
        The interval (SI).
    mod : float
        The period (0: not circular).
    color : str
        The region painted.

    Returns
    -------
    None
    """
    if lb < ub:
        _insert(points, lb, ub, color)
    elif mod > 0:
        _insert(points, 0.0, ub, color)
        _insert(points, lb, mod, color)
