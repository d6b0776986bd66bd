"""Neighbour search for pairwise conflict detection (the thesis' DAC grid).

Pair criterion (straight-line projection of both aircraft, relative state
``s = s_i - s_j``, ``v = v_i - v_j``): the pair is kept when some time
t in [0, T] has

    |s_h + v_h t| <= R + k_h |v_h|   and   |s_z + v_z t| <= H + k_v |v_z| .

With k_h = k_v = 0 this is the continuous-time cylinder criterion (CPA
inside R and H within T; the one BlueSky's state-based detector uses).  With
k_h = TTHR, R = DTHR, H = ZTHR it is a necessary condition for a DO-365 DWC
loss within T, since tau_mod <= TTHR implies |s| <= DTHR + TTHR |v_h|; the
exact DWC test then runs on the survivors only.

Grid (thesis chapter 2.1): square cells of side ``cell``; each aircraft is
binned by (floor(x/cell), floor(y/cell)) and compared only with aircraft in
its own and the 8 adjacent cells.  The result equals brute force exactly when
``cell`` covers the detection reach ``R + (T + k_h) * max|v_h|_rel`` (see
:func:`reach`).  The thesis' literal setting - 5 nmi cells, adjacent cells
only - is the same search with a smaller cell, and misses pairs whose
separation exceeds the cell.

The numba kernel is the fast path; :func:`brute_force_pairs` is the plain
numpy reference it is tested against.
"""

from __future__ import annotations

import time

import numba
import numpy as np
from numba import njit, prange

from models.air.wellclear.conflict_alert import cylinder_interval
from models.fork_pool import available_cpus


@njit(cache=True)
def _pair_test(sx, sy, sz, vx, vy, vz, R, kh, H, kv, T):
    """True when the straight-line pair enters the (R, H) cylinder within [0, T]."""
    vh2 = vx * vx + vy * vy
    rh = R + kh * np.sqrt(vh2)
    hz = H + kv * abs(vz)
    # vertical window
    if vz == 0.0:
        if abs(sz) > hz:
            return False
        tv1 = -np.inf
        tv2 = np.inf
    else:
        ta = (-hz - sz) / vz
        tb = (hz - sz) / vz
        tv1 = min(ta, tb)
        tv2 = max(ta, tb)
    # horizontal window: vh2 t^2 + 2 (s.v) t + |s|^2 - rh^2 <= 0
    c = sx * sx + sy * sy - rh * rh
    if vh2 == 0.0:
        if c > 0.0:
            return False
        th1 = -np.inf
        th2 = np.inf
    else:
        b = sx * vx + sy * vy
        disc = b * b - vh2 * c
        if disc < 0.0:
            return False
        root = np.sqrt(disc)
        th1 = (-b - root) / vh2
        th2 = (-b + root) / vh2
    t_in = max(0.0, max(th1, tv1))
    t_out = min(T, min(th2, tv2))
    return t_in <= t_out


@njit(cache=True)
def _bin(x, y, cell, sub):
    """Counting sort of aircraft into cells; returns order, keys, cell starts, stride."""
    n = x.shape[0]
    ix = np.floor((x - x.min()) / cell).astype(np.int64) + sub
    iy = np.floor((y - y.min()) / cell).astype(np.int64) + sub
    stride = iy.max() + sub + 1
    nkeys = (ix.max() + sub + 1) * stride
    key = ix * stride + iy
    start = np.zeros(nkeys + 1, np.int64)
    for a in range(n):
        start[key[a] + 1] += 1
    for k in range(nkeys):
        start[k + 1] += start[k]
    fill = start[:-1].copy()
    order = np.empty(n, np.int64)
    for a in range(n):
        order[fill[key[a]]] = a
        fill[key[a]] += 1
    return order, key[order], start, stride


def _grid_pairs_py(x, y, z, vx, vy, vz, R, kh, H, kv, T, cell, sub, cap_chunk, skip):
    """Pairs from cells within ``sub`` cells of each other on both axes; a pair of aircraft both
    marked in ``skip`` is not tested (the caller finds those pairs another way).

    With some aircraft marked, the search is bipartite: only the unmarked ones walk their
    neighbourhood, each testing every marked neighbour and the unmarked ones after it in the sorted
    order (so each pair once); a marked aircraft's own walk would find nothing new.  Without marks,
    every aircraft tests the ones after it.  Work is split into chunks of sorted positions run in
    parallel; each chunk writes into its own slice of the output.  Returns (i, j, overflowed).
    """
    n = x.shape[0]
    order, skey, start, stride = _bin(x, y, cell, sub)
    xs, ys, zs = x[order], y[order], z[order]
    us, ws, vzs = vx[order], vy[order], vz[order]
    sk = skip[order]
    bipartite = sk.any()
    nchunk = 256
    size = (n + nchunk - 1) // nchunk
    buf_i = np.empty(nchunk * cap_chunk, np.int64)
    buf_j = np.empty(nchunk * cap_chunk, np.int64)
    counts = np.zeros(nchunk, np.int64)
    for c in prange(nchunk):
        m = 0
        base = c * cap_chunk
        for pa in range(c * size, min(n, (c + 1) * size)):
            if sk[pa]:
                continue
            ka = skey[pa]
            for dx in range(-sub, sub + 1):
                lo = start[ka + dx * stride - sub]
                hi = start[ka + dx * stride + sub + 1]
                if not bipartite and lo <= pa:
                    lo = pa + 1
                for pb in range(lo, hi):
                    if bipartite and not sk[pb] and pb <= pa:
                        continue
                    if _pair_test(
                        xs[pa] - xs[pb],
                        ys[pa] - ys[pb],
                        zs[pa] - zs[pb],
                        us[pa] - us[pb],
                        ws[pa] - ws[pb],
                        vzs[pa] - vzs[pb],
                        R,
                        kh,
                        H,
                        kv,
                        T,
                    ):
                        if m < cap_chunk:
                            a = order[pa]
                            b = order[pb]
                            buf_i[base + m] = min(a, b)
                            buf_j[base + m] = max(a, b)
                        m += 1
        counts[c] = m
    overflow = counts.max() > cap_chunk
    total = counts.sum() if not overflow else 0
    out_i = np.empty(total, np.int64)
    out_j = np.empty(total, np.int64)
    if not overflow:
        k = 0
        for c in range(nchunk):
            out_i[k : k + counts[c]] = buf_i[c * cap_chunk : c * cap_chunk + counts[c]]
            out_j[k : k + counts[c]] = buf_j[c * cap_chunk : c * cap_chunk + counts[c]]
            k += counts[c]
    return out_i, out_j, overflow


_grid_pairs_parallel = njit(cache=True, parallel=True)(_grid_pairs_py)
_grid_pairs_serial = njit(cache=True)(_grid_pairs_py)
PARALLEL_FROM = 4000  # below this many aircraft the thread start-up costs more than it saves


class KernelChoice:
    """The serial or the threaded grid kernel, whichever has lately been faster per aircraft.

    Both return the same pairs (sorted afterwards), so the choice changes speed only.  On a CPU of
    its own the threaded kernel wins; next to other CPU-bound work its threads wait for each other
    (a chunk's thread descheduled holds up the call, and GNU OpenMP's waiting threads spin), and
    it ran 2.7x slower than the serial one beside three competing processes.  Each kernel's cost
    is an exponential average of seconds per aircraft; every ``explore_every``-th call re-times
    the other kernel, so a machine that becomes busy (or idle) is noticed within a few dozen steps.
    """

    def __init__(self, explore_every: int = 32, smoothing: float = 0.3):
        self.explore_every, self.smoothing = explore_every, smoothing
        self.cost = {"serial": None, "parallel": None}
        self.calls = 0

    def pick(self, n: int) -> str:
        if n < PARALLEL_FROM or available_cpus() < 2:
            return "serial"
        self.calls += 1
        for name, cost in self.cost.items():
            if cost is None:
                return name
        best = min(self.cost, key=self.cost.get)
        if self.calls % self.explore_every == 0:
            return "parallel" if best == "serial" else "serial"
        return best

    def record(self, name: str, seconds: float, n: int) -> None:
        per = seconds / max(n, 1)
        old = self.cost[name]
        self.cost[name] = per if old is None else (1 - self.smoothing) * old + self.smoothing * per


KERNELS = {"serial": _grid_pairs_serial, "parallel": _grid_pairs_parallel}
CHOICE = KernelChoice()


def reach(R: float, kh: float, T: float, max_speed: float) -> float:
    """Largest current horizontal range (m) from which a pair can still meet
    the criterion: R + (T + k_h) * 2 * max ground speed.

    Parameters
    ----------
    R : float
        The criterion's radius (m).
    kh : float
        Its growth with the closure speed (s).
    T : float
        Its horizon (s).
    max_speed : float
        The largest ground speed of the traffic (m/s).

    Returns
    -------
    float
        The reach (m): two aircraft farther apart cannot meet the criterion within T.
    """
    return R + (T + kh) * 2.0 * max_speed


def _as_arrays(states):
    st = np.asarray(states, dtype=np.float64)
    if st.ndim != 2 or st.shape[1] != 6:
        raise ValueError("states must be an (n, 6) array of x, y, z, vx, vy, vz")
    return [np.ascontiguousarray(st[:, k]) for k in range(6)]


def _sorted_pairs(i, j):
    order = np.lexsort((j, i))
    return i[order], j[order]


def grid_pairs(states, R, H, T, kh=0.0, kv=0.0, cell=None, sub=2):
    """Pairs (i < j, sorted) meeting the criterion, found on the grid.

    By default the cell is ``reach / sub`` and the search covers ``sub``
    cells each way, so the neighbourhood covers the exact reach of the
    current traffic.  Pass ``cell`` (and ``sub=1``) to run a fixed grid, e.g.
    the thesis' 5 nmi cells with adjacent cells only.

    Parameters
    ----------
    states : array_like
        float (n, 6): x, y, z (m), vx, vy, vz (m/s) of every aircraft.
    R, H, T, kh, kv : float
        The pair criterion (:func:`models.air.wellclear.conflict_alert.cylinder_interval`).
    cell : float, optional
        The grid's cell (m); default ``reach / sub``.
    sub : int
        Cells searched each way.

    Returns
    -------
    tuple of numpy.ndarray
        int64 (i, j) of every pair meeting the criterion, i < j, sorted by i then j.
    """
    x, y, z, vx, vy, vz = _as_arrays(states)
    if len(x) < 2:
        return np.empty(0, np.int64), np.empty(0, np.int64)
    if cell is None:
        vmax = float(np.sqrt((vx * vx + vy * vy).max()))
        cell = max(reach(R, kh, T, vmax), 1.0) / sub
    name = CHOICE.pick(len(x))
    if name == "parallel":
        numba.set_num_threads(min(available_cpus(), numba.config.NUMBA_NUM_THREADS))
    t0 = time.perf_counter()
    crit = (float(R), float(kh), float(H), float(kv), float(T), float(cell), int(sub))
    level = vz == 0.0
    if int(level.sum()) < LEVEL_SPLIT_FROM or not H > 0.0:
        i, j = _kernel_pairs(name, (x, y, z, vx, vy, vz), crit, np.zeros(len(x), dtype=np.bool_))
    else:  # pairs with a climbing or descending aircraft on the grid, the level ones by altitude bins
        i0, j0 = _kernel_pairs(name, (x, y, z, vx, vy, vz), crit, level)
        i1, j1 = _level_pairs(name, (x, y, z, vx, vy, vz), crit, np.flatnonzero(level), float(H))
        i, j = np.concatenate([i0, i1]), np.concatenate([j0, j1])
    CHOICE.record(name, time.perf_counter() - t0, len(x))
    return _sorted_pairs(i, j)


LEVEL_SPLIT_FROM = 2000  # level aircraft from which they are paired by altitude bins (fewer: one grid pass)


def _kernel_pairs(name, cols, crit, skip):
    """(i, j) of the grid kernel over the aircraft ``cols``, its output buffer grown until it holds them."""
    cap = max(64, 8 * len(cols[0]) // 256)
    while True:
        i, j, overflow = KERNELS[name](*cols, *crit, cap, skip)
        if not overflow:
            return i, j
        cap *= 4


def _level_pairs(name, cols, crit, idx, H):
    """Pairs of level aircraft (vz exactly 0: the relative vertical speed is 0, so the pair test keeps a
    pair only with |dz| <= H).  They are binned by altitude in bins of H, so such a pair lies in one bin
    or two adjacent ones. The grid runs over each bin with the one above it. A pair with both aircraft
    in the upper bin is left to that bin's own pass, so every pair is found once; the pairs are those of
    the one-pass grid, tested by the same ``_pair_test``."""
    if len(idx) < 2:
        return np.empty(0, np.int64), np.empty(0, np.int64)
    z = cols[2][idx]
    b = np.floor((z - z.min()) / H).astype(np.int64)
    order = np.argsort(b, kind="stable")
    bs = b[order]
    edges = np.flatnonzero(np.diff(bs)) + 1
    starts = np.concatenate([[0], edges])
    ends = np.concatenate([edges, [len(bs)]])
    out_i, out_j = [], []
    for k, (lo, hi) in enumerate(zip(starts, ends)):
        upper = k + 1 < len(starts) and bs[starts[k + 1]] == bs[lo] + 1
        stop = ends[k + 1] if upper else hi
        members = idx[order[lo:stop]]
        if len(members) < 2:
            continue
        sub_cols = tuple(c[members] for c in cols)
        i, j = _kernel_pairs(name, sub_cols, crit, np.zeros(len(members), dtype=np.bool_))
        gi, gj = members[i], members[j]
        if upper:  # both in the upper bin: its own pass finds them
            top = hi - lo
            keep = ~((i >= top) & (j >= top))
            gi, gj = gi[keep], gj[keep]
        out_i.append(np.minimum(gi, gj))
        out_j.append(np.maximum(gi, gj))
    if not out_i:
        return np.empty(0, np.int64), np.empty(0, np.int64)
    return np.concatenate(out_i), np.concatenate(out_j)


def pair_test_numpy(s, v, R, H, T, kh=0.0, kv=0.0):
    """Vectorised numpy form of the pair criterion (reference implementation).

    Parameters
    ----------
    s, v : tuple of array_like
        Relative position (m) and velocity (m/s) of the pairs.
    R, H, T, kh, kv : float
        The criterion (:func:`models.air.wellclear.conflict_alert.cylinder_interval`).

    Returns
    -------
    numpy.ndarray
        bool per pair: the criterion is met.
    """
    return cylinder_interval(s, v, R, H, T, kh, kv)[2]


def brute_force_pairs(states, R, H, T, kh=0.0, kv=0.0, block=512):
    """All-pairs O(N^2) search in numpy blocks: the reference for the grid.

    Parameters
    ----------
    states : array_like
        float (n, 6): every aircraft's state (m, m/s).
    R, H, T, kh, kv : float
        The criterion.
    block : int
        Aircraft per block of the search (memory).

    Returns
    -------
    tuple of numpy.ndarray
        (i, j) of every pair meeting the criterion, i < j, sorted as :func:`grid_pairs` sorts them.
    """
    st = np.asarray(states, dtype=np.float64)
    n = len(st)
    out_i, out_j = [], []
    for a0 in range(0, n, block):
        a = np.arange(a0, min(a0 + block, n))
        bi, bj = np.meshgrid(a, np.arange(n), indexing="ij")
        keep = bj > bi
        bi, bj = bi[keep], bj[keep]
        d = st[bi] - st[bj]
        ok = pair_test_numpy(d[:, :3].T, d[:, 3:].T, R, H, T, kh, kv)
        out_i.append(bi[ok])
        out_j.append(bj[ok])
    if not out_i:
        return np.empty(0, np.int64), np.empty(0, np.int64)
    return _sorted_pairs(np.concatenate(out_i).astype(np.int64), np.concatenate(out_j).astype(np.int64))
