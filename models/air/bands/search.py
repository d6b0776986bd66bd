"""The band searches of one kinematic dimension, compiled: every region's none set, and the
recovery bands.

**Regular none sets** (DAIDALUS compute_none_bands per conflict region).  A region's
contributing aircraft are its conflict aircraft (loss before the alerting time;
horizon the lookahead) and its *peripheral* ones: candidates of the region (no such
conflict) for which some candidate manoeuvre of the dimension gives a loss within the
alerting time (horizon min(lookahead, alerting time)).  Candidates are tested from the
least severe region on; one whose unchanged axis never comes close is skipped
(``free``), and so is one a less severe region already found clear for the same volume
over a horizon no shorter (nested windows, the same floats).  The none set is the
intersection over the contributing aircraft of their green candidates -- for a
peripheral aircraft its mask of the peripheral test.

**Recovery.**  Recovery bands are searched when a region at least as severe as the corrective one
has an empty none set.  From the cylinder (D, H) = minimum recovery distances down to
the NMAC cylinder, each step shrinking both by (1 - ca_factor), the search wants the
earliest time B after which the corrective volume can be kept while the cylinder is
not entered before B: pivot B is *green* when the none set is not empty, the none set
being the candidates green for

* every intruder whose horizon T_n is not before B: corrective volume over [B, T_n],
  recovery cylinder over [0, B] (the band loops' recovery test), and
* every intruder with T_n < B: the cylinder over [0, T_n],

intersected in that order (DAIDALUS' order of aircraft groups), "not empty" meaning
two adjacent green candidates (models.air.bands.intervals.is_empty).  Bisection from
red 0, green lookahead + 1, first pivot the lookahead, to 0.5 s.  The candidate
tests are the band loops of :mod:`models.air.bands.loops` on the
dimension's side geometry (track, ground speed, vertical speed: left / right
manoeuvre samples) or level-out samples (altitude), with the arguments the band
search in Python (``models.air.bands.reference.ReferenceSearch.region_aircraft``, ``none_mask``) gives them, so
masks and times equal its results bit for bit; what is compiled is the search around
the loops.
"""

from __future__ import annotations

import numba as nb
import numpy as np

from models.air.bands import loops as bl
from models.air.bands.intervals import has_pair


@nb.njit(cache=True)
def _combined(alt, rel, altg, si, vi, test, prior, run):
    """Candidates (both sides, signed step order; or altitude targets) green for the group under
    ``test`` (models.air.bands.loops.GreenTest) and in ``prior``; ``run`` > 0 stops each side at
    that many consecutive green ones."""
    if alt:
        return bl.altitude_targets_all(altg, si, vi, test, prior, run)
    left, right = rel
    maxl = left.t.shape[0] - 1
    green_l = bl.kinematic_side_all(left, si, vi, test, prior[maxl::-1].copy(), run)
    green_r = bl.kinematic_side_all(right, si, vi, test, prior[maxl:].copy(), run)
    out = np.empty(prior.shape[0], dtype=np.bool_)
    for j in range(maxl):
        out[j] = green_l[maxl - j]
    for j in range(green_r.shape[0]):
        out[maxl + j] = green_r[j]
    return out


@nb.njit(cache=True)
def _single(alt, rel, altg, width, si, vi, p, T, lookahead):
    """Green candidates (width,) of one intruder (si, vi (1, 3); volume row p (1, ROW), horizon T (1,))
    over [0, T], and whether any candidate is red (``Dimension.masks``)."""
    test = bl.GreenTest(
        np.int64(0), p, 0.0, T, np.int64(1), np.zeros((1, 2)), np.bool_(False), lookahead, np.bool_(True)
    )
    if alt:
        g, red = bl.altitude_targets(altg, si, vi, test)
        return g[0], red[0]
    left, right = rel
    maxl = left.t.shape[0] - 1
    gl, rl = bl.kinematic_side(left, si, vi, test)
    gr, rr = bl.kinematic_side(right, si, vi, test)
    out = np.empty(width, dtype=np.bool_)
    for j in range(maxl):
        out[j] = gl[0, maxl - j]
    for j in range(gr.shape[1]):
        out[maxl + j] = gr[0, j]
    return out, rl[0] or rr[0]


@nb.njit(cache=True)
def _put(dst, src):
    """dst[:] = src for two volume rows (a loop: no shape-check error path to compile)."""
    for i in range(src.shape[0]):
        dst[i] = src[i]


@nb.njit(cache=True)
def _same(a, b):
    """Two volume rows are equal value by value."""
    for i in range(a.shape[0]):
        if a[i] != b[i]:
            return False
    return True


@nb.njit(cache=True)
def regular(
    alt,
    rel,
    altg,
    width,
    si,
    vi,
    vertical,
    lookahead,
    active,
    conf_off,
    conf_idx,
    conf_p,
    cand_off,
    cand_idx,
    cand_p,
    cand_at,
    cand_free,
):
    """The none set of every active region and its contributing aircraft (module docstring).

    Regions 0, 1, 2 = NEAR, MID, FAR; region r's conflict aircraft are ``conf_idx[conf_off[r]:conf_off[r + 1]]``
    (volume rows ``conf_p``), its candidates ``cand_idx[cand_off[r]:cand_off[r + 1]]`` (rows ``cand_p``,
    horizons ``cand_at``, ``cand_free[:, 0]`` never close vertically, ``[:, 1]`` horizontally; ``vertical``:
    this dimension leaves the vertical motion unchanged).  Returns (none (3, width), count (3,), and per
    region and aircraft slot: intruder (3, N), horizon (3, N), volume row (3, N, ROW)); slots in the order found.

    Parameters
    ----------
    alt : bool
        The altitude dimension (``altg`` holds its level-outs), else the sides ``rel``.
    rel, altg : tuple
        The manoeuvre sides (Side each) and the altitude level-outs (LevelOut).
    width : int
        Candidates of the dimension.
    si, vi : numpy.ndarray
        (N, 3) the intruders' positions (m) and velocities (m/s).
    vertical : bool
        The dimension leaves the vertical motion unchanged.
    lookahead : float
        The band lookahead (s).
    active : numpy.ndarray
        (3,) bool: the regions to compute.
    conf_off, conf_idx, conf_p : numpy.ndarray
        Each region's conflict aircraft and their volume rows.
    cand_off, cand_idx, cand_p, cand_at, cand_free : numpy.ndarray
        Each region's candidate aircraft, rows, horizons (s) and never-close flags.

    Returns
    -------
    tuple
        (none (3, width) bool, count (3,), intruder (3, N), horizon (3, N), volume row (3, N, ROW)).
    """
    # typed values, not literals: numba compiles a callee once per literal it is passed
    zero, one = np.int64(0), np.int64(1)
    no, yes = np.bool_(False), np.bool_(True)
    no_rec = np.zeros((1, 2))
    N = si.shape[0]
    axis = 0 if vertical else 1
    clear = np.zeros(N, dtype=np.bool_)
    clear_p, clear_at = np.zeros((N, cand_p.shape[1])), np.zeros(N)
    ac_n = np.full((3, N), -1, dtype=np.int64)
    ac_T, ac_p = np.zeros((3, N)), np.zeros((3, N, cand_p.shape[1]))
    known = np.zeros((3, N), dtype=np.bool_)
    known_mask = np.ones((3, N, width), dtype=np.bool_)
    count = np.zeros(3, dtype=np.int64)
    for r in (2, 1, 0):
        if not active[r]:
            continue
        for j in range(conf_off[r], conf_off[r + 1]):
            c = count[r]
            ac_n[r, c], ac_T[r, c] = conf_idx[j], lookahead
            _put(ac_p[r, c], conf_p[j])
            count[r] += 1
        for j in range(cand_off[r], cand_off[r + 1]):
            n = cand_idx[j]
            if cand_free[j, axis]:
                continue
            if clear[n] and cand_at[j] <= clear_at[n] and _same(clear_p[n], cand_p[j]):
                continue
            g, red = _single(
                alt, rel, altg, width, si[n : n + 1], vi[n : n + 1], cand_p[j : j + 1], cand_at[j : j + 1], lookahead
            )
            if red:
                c = count[r]
                ac_n[r, c], ac_T[r, c], known[r, c] = n, cand_at[j], True
                _put(ac_p[r, c], cand_p[j])
                for k in range(width):
                    known_mask[r, c, k] = g[k]
                count[r] += 1
            else:
                clear[n], clear_at[n] = True, cand_at[j]
                _put(clear_p[n], cand_p[j])
    none = np.ones((3, width), dtype=np.bool_)
    for r in range(3):
        if not active[r]:
            continue
        mask = np.ones(width, dtype=np.bool_)
        group = np.zeros(count[r], dtype=np.int64)
        m = 0
        for c in range(count[r]):
            if known[r, c]:
                for k in range(width):
                    mask[k] = mask[k] and known_mask[r, c, k]
            else:
                group[m] = c
                m += 1
        if m:
            sel = group[:m]
            rows = ac_n[r][sel]
            test = bl.GreenTest(zero, ac_p[r][sel], 0.0, ac_T[r][sel], one, no_rec, no, lookahead, yes)
            mask = _combined(alt, rel, altg, si[rows], vi[rows], test, mask, zero)
        for k in range(width):
            none[r, k] = mask[k]
    return none, count, ac_n, ac_T, ac_p


@nb.njit(cache=True)
def _split_at(B, T):
    """Indices of the horizons before B (``late``) and of the others (``todo``), each in order."""
    n_late = 0
    for i in range(T.shape[0]):
        if B > T[i]:
            n_late += 1
    late, todo = np.empty(n_late, dtype=np.int64), np.empty(T.shape[0] - n_late, dtype=np.int64)
    a = b = 0
    for i in range(T.shape[0]):
        if B > T[i]:
            late[a] = i
            a += 1
        else:
            todo[b] = i
            b += 1
    return late, todo


@nb.njit(cache=True)
def _none(alt, rel, altg, width, si, vi, kind, p, T, B, rec, has_rec, lookahead, run):
    """The none set (ReferenceSearch.none_mask): the candidates green for the intruders whose horizon is
    not before B (volume ``kind`` / ``p`` over [B, T_n]; with ``has_rec``, cylinder ``rec`` over [0, B]),
    then, with ``has_rec``, for those with T_n < B (``rec`` over [0, T_n]).  ``run`` > 0: the last group
    stops at that many consecutive green candidates (only whether such a run exists is then known)."""
    # typed values, not literals: numba compiles a callee once per literal it is passed
    one = np.int64(1)
    no, yes = np.bool_(False), np.bool_(True)
    late, todo = _split_at(B, T)
    mask = np.ones(width, dtype=np.bool_)
    last_todo = late.shape[0] == 0 or not has_rec
    if todo.shape[0]:
        test = bl.GreenTest(kind, p[todo] if kind == 0 else p, B, T[todo], one, rec, has_rec, lookahead, yes)
        mask = _combined(alt, rel, altg, si[todo], vi[todo], test, mask, run if last_todo else 0)
    if late.shape[0] and has_rec:
        test = bl.GreenTest(one, rec, 0.0, T[late], one, np.zeros((1, 2)), no, lookahead, yes)
        mask = _combined(alt, rel, altg, si[late], vi[late], test, mask, run)
    return mask


@nb.njit(cache=True)
def recovery(alt, rel, altg, width, si, vi, p, T, nmac, min_recovery, ca_factor, ca_bands, stability, lookahead):
    """Recovery of one dimension (ReferenceSearch.recovery): (none mask, recovery time, n factor, D, H).

    The contributing intruders: si, vi (N, 3), corrective-volume rows p (N, ROW), horizons T (N,).
    Nothing when even the NMAC cylinder ``nmac`` (1, 2) cannot be kept out of; else from the
    cylinder ``min_recovery`` (D, H) down, shrunk by (1 - ca_factor) per step to the NMAC one (with
    ``ca_bands``; without, only the first): a cylinder some candidates keep out of gets the
    bisection, and the recovery time t_r = min(lookahead, green + stability) (red when no pivot was
    green) gives the none mask; the first with a none interval is the answer.  ``alt`` selects the
    altitude geometry ``altg``, else the sides ``rel``.

    Parameters
    ----------
    alt : bool
        The altitude dimension (``altg``), else the sides ``rel``.
    rel, altg : tuple
        The manoeuvre sides and the altitude level-outs.
    width : int
        Candidates of the dimension.
    si, vi : numpy.ndarray
        (N, 3) the contributing intruders' positions (m) and velocities (m/s).
    p, T : numpy.ndarray
        (N, ROW) corrective-volume rows and (N,) horizons (s).
    nmac, min_recovery : numpy.ndarray
        (1, 2) each: the NMAC cylinder and the first recovery cylinder (D, H in m).
    ca_factor : float
        The shrink fraction per step.
    ca_bands : bool
        Shrink down to the NMAC cylinder (else only the first cylinder).
    stability : float
        The recovery stability time (s).
    lookahead : float
        The band lookahead (s).

    Returns
    -------
    tuple
        (none mask (width,), recovery time (s), n factor, D (m), H (m)).
    """
    # typed values, not literals: numba compiles a callee once per literal it is passed
    zero = np.int64(0)
    one = np.int64(1)
    two = np.int64(2)
    no = np.bool_(False)
    yes = np.bool_(True)
    no_rec = np.zeros((1, 2))
    red = np.zeros(width, dtype=np.bool_)
    if not has_pair(_none(alt, rel, altg, width, si, vi, one, nmac, T, 0.0, no_rec, no, lookahead, two)):
        return red, -np.inf, 0, -np.inf, -np.inf
    D, H = min_recovery[0, 0], min_recovery[0, 1]
    nfactor = 0
    factor = 1.0 - ca_factor
    while D > nmac[0, 0] or H > nmac[0, 1]:
        cyl = np.empty((1, 2))
        cyl[0, 0], cyl[0, 1] = D, H
        solid = not has_pair(_none(alt, rel, altg, width, si, vi, one, cyl, T, 0.0, no_rec, no, lookahead, two))
        if solid and not ca_bands:
            break
        if not solid:
            red_t, green_t = 0.0, lookahead + 1.0
            pivot = green_t - 1.0
            while green_t - red_t > 0.5:
                if has_pair(_none(alt, rel, altg, width, si, vi, zero, p, T, pivot, cyl, yes, lookahead, two)):
                    green_t = pivot
                else:
                    red_t = pivot
                pivot = 0.5 * (red_t + green_t)
            rt = min(lookahead, green_t + stability) if green_t <= lookahead else red_t
            mask = _none(alt, rel, altg, width, si, vi, zero, p, T, rt, cyl, yes, lookahead, zero)
            if has_pair(mask):
                return mask, rt, nfactor, D, H
            if not ca_bands:
                break
        nfactor += 1
        D = max(nmac[0, 0], D * factor)
        H = max(nmac[0, 1], H * factor)
    return red, -np.inf, nfactor, -np.inf, -np.inf
