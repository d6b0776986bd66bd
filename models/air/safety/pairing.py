"""Uncorrelated encounters: two independent tracks placed to meet, with importance-sampling weights,
as MIT LL's em-pairing-uncor-importancesampling places them (``generateDAAEncounterSet.m``,
``initializeUncorrelatedEncounter.m``).

Nominal encounter (what the weights restore): two independent tracks, each at its own sampled
altitude; the vertical miss distance is the intruder's altitude less the ownship's at the time of
closest approach ``tca`` (so the nominal VMD distribution is the one the two altitude
distributions give), kept inside [-H, H]; the signed horizontal miss distance is uniform on
[-R, R]; the intruder's heading relative to the ownship has the flux density

    p(psi) = |v_rel(psi)| / (2 pi n),  n = (1 / 2 pi) int_0^{2 pi} |v_rel(psi)| dpsi,

|v_rel(psi)|^2 = (v2 cos psi - v1)^2 + (v2 sin psi)^2 + (hdot2 - hdot1)^2 (horizontal speeds v1,
v2 and vertical rates at tca), and pairs meet at a rate proportional to n.  In closed form
``int_0^{2 pi} sqrt(a - b cos psi) dpsi = 4 sqrt(a + b) E(2 b / (a + b))`` with a = v1^2 + v2^2 +
dh^2, b = 2 v1 v2 and E the complete elliptic integral of the second kind (parameter m).  A
placement that starts closer than ``h_min`` vertically *and* ``r_min`` horizontally is not an
encounter of the set (drawn again, as the tool does).

Proposal (``proposal="importance"``): a pair is kept with the VMD bin's acceptance ``a_v`` (the
tool's ``desired_proportions_VMD`` over their maximum: small VMDs kept more often), the heading is
drawn from p(psi) itself, the HMD from a piecewise-uniform density ``q_h`` (close encounters
frequent); the weight

    w = n * (1 / 2R) / q_h(hmd) / a_v(vmd)

restores the nominal, and a probability is the self-normalised sum_i w_i 1[event_i] / sum_i w_i.
``proposal="nominal"`` draws the nominal itself: every VMD inside [-H, H] kept, the HMD uniform,
a pair kept with probability n / n_cap (``flux_cap``, the largest n the track limits allow), unit
weights -- the reference that the importance-sampled estimates must agree with.

The tracks are rotated about their tca positions (ownship heading 0 at tca, the intruder at psi)
and the intruder placed at the HMD, perpendicular to the horizontal relative velocity; altitudes
are never moved.

``reject_placement_miss`` applies the tool's check of the placed pair (``generateDAAEncounterSet.m``
after ``computeEncProperties.m`` / ``getCPAMetrics.m``): the actual HMD is the smallest horizontal
distance over the whole tracks and the actual VMD the vertical distance at that time; a pair whose
actual HMD differs from |hmd| by ``PLACEMENT_MISS_H`` (500 ft) or more, or whose actual VMD differs
from |vmd| by ``PLACEMENT_MISS_V`` (20 ft) or more, is not kept.  It is a rejection conditioned on
the tracks' own manoeuvres and the weights do not undo it, so the kept set is no longer the nominal
encounter model's; off by default (docs/notes.md: its measured effect).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import ellipe

from models.air.safety.tracks import Tracks

PROPOSALS = ("importance", "nominal")


@dataclass(frozen=True)
class PairingParams:
    """Where the encounters meet and how they are proposed, SI."""

    tca: int  # s from the start of the tracks (their time step is 1 s)
    max_hmd: float  # m, R of the nominal uniform HMD on [-R, R]
    hmd_edges: np.ndarray  # m, increasing, from -R to R
    hmd_density: np.ndarray  # relative proposal density per HMD bin
    max_vmd: float  # m, H: a pair whose |VMD| exceeds it is not an encounter of the set
    vmd_edges: np.ndarray  # m, increasing, from -H to H
    vmd_proportions: np.ndarray  # relative acceptance per VMD bin (importance proposal)
    h_min: float  # m: a pair starting closer than h_min vertically and r_min horizontally is rejected
    r_min: float  # m
    proposal: str  # "importance" or "nominal"
    flux_cap: float  # m/s, an upper bound of n (nominal proposal's acceptance n / flux_cap)
    reject_placement_miss: bool = False  # the tool's actual-against-designed HMD / VMD check


PLACEMENT_MISS_H = 500 * 0.3048  # m, generateDAAEncounterSet.m: |actual HMD - |hmd|| < 500 ft
PLACEMENT_MISS_V = 20 * 0.3048  # m, and |actual VMD - |vmd|| < 20 ft


@dataclass
class Rejections:
    """Candidate pairs and why those not kept were rejected (counts)."""

    candidates: int = 0
    vmd: int = 0  # |VMD| beyond H, or not kept by the VMD acceptance
    flux: int = 0  # nominal proposal: not kept by n / n_cap
    start_separation: int = 0
    below_ground: int = 0  # a track below 0 ft AGL (the tool rejects these)
    placement_miss: int = 0  # reject_placement_miss: the placed pair's actual HMD / VMD miss the drawn ones

    def add(self, other: "Rejections") -> None:
        for k in ("candidates", "vmd", "flux", "start_separation", "below_ground", "placement_miss"):
            setattr(self, k, getattr(self, k) + getattr(other, k))


@dataclass(frozen=True)
class Encounters:
    """Paired encounters (n of them), each with its weight against the nominal encounter model."""

    own: Tracks  # rotated and shifted, (T, n)
    intruder: Tracks
    hmd: np.ndarray  # (n,) m, signed
    vmd: np.ndarray  # (n,) m, intruder minus ownship at tca
    psi: np.ndarray  # (n,) rad, intruder heading at tca (ownship: 0)
    rel_speed: np.ndarray  # (n,) m/s, |v_rel| at tca (3-D)
    weight: np.ndarray  # (n,)


def vrel_norm(v1, v2, dh) -> np.ndarray:
    """n = (1 / 2 pi) int |v_rel(psi)| dpsi (m/s), closed form with the elliptic integral E(m).

    Parameters
    ----------
    v1, v2 : numpy.ndarray
        The two aircraft's horizontal speeds (m/s).
    dh : numpy.ndarray
        Their vertical speeds' difference (m/s).

    Returns
    -------
    numpy.ndarray
        The mean relative speed over a uniform relative heading (m/s): 4 sqrt(a + b) E(m) / 2 pi with
        a = v1^2 + v2^2 + dh^2, b = 2 v1 v2 and the parameter m = 2b / (a + b) (scipy's ``ellipe``
        takes m, not the modulus k).
    """
    a = v1 * v1 + v2 * v2 + dh * dh
    b = 2.0 * v1 * v2
    return 4.0 * np.sqrt(a + b) * ellipe(np.divide(2 * b, a + b, out=np.zeros_like(a), where=a + b > 0)) / (2 * np.pi)


def _piecewise(rng, edges, density, n):
    """Draws from the piecewise-uniform density over ``edges`` and the density (normalised) at them."""
    mass = np.diff(edges) * density
    p = mass / mass.sum()
    k = rng.choice(len(p), size=n, p=p)
    x = edges[k] + rng.random(n) * (edges[k + 1] - edges[k])
    return x, density[k] / mass.sum()


def _heading(rng, v1, v2, dh):
    """Intruder headings (rad) drawn with density proportional to |v_rel(psi)|."""
    n = len(v1)
    psi = np.zeros(n)
    todo = np.arange(n)
    top = np.sqrt((v1 + v2) ** 2 + dh**2)
    while todo.size:
        cand = rng.uniform(-np.pi, np.pi, todo.size)
        rel = np.sqrt((v2[todo] * np.cos(cand) - v1[todo]) ** 2 + (v2[todo] * np.sin(cand)) ** 2 + dh[todo] ** 2)
        keep = rng.random(todo.size) * top[todo] <= rel
        psi[todo[keep]] = cand[keep]
        todo = todo[~keep]
    return psi


def _place(tr: Tracks, k: int, turn: np.ndarray, at_x, at_y) -> Tracks:
    """Rotate each track (columns) by ``turn`` (rad, clockwise) about its position at step k and move
    that position to (at_x, at_y); altitudes unchanged."""
    x, y = tr.x - tr.x[k], tr.y - tr.y[k]
    c, s = np.cos(turn), np.sin(turn)
    return Tracks(
        t=tr.t,
        ids=tr.ids,
        x=x * c + y * s + at_x,
        y=-x * s + y * c + at_y,
        h=tr.h,
        trk=np.mod(tr.trk + turn, 2 * np.pi),
        tas=tr.tas,
        vs=tr.vs,
    )


def vmd_acceptance(prm: PairingParams, vmd: np.ndarray) -> np.ndarray:
    """Probability that a candidate with this VMD is kept: 0 outside [-H, H]; inside, 1 for the
    nominal proposal and the bin's proportion over the largest for the importance proposal.

    Parameters
    ----------
    prm : PairingParams
        The pairing: its VMD bins, proportions and proposal.
    vmd : numpy.ndarray
        The candidates' VMD (m, intruder minus ownship at the TCA).

    Returns
    -------
    numpy.ndarray
        The acceptance probability per candidate.
    """
    inside = (vmd >= prm.vmd_edges[0]) & (vmd <= prm.vmd_edges[-1])
    if prm.proposal == "nominal":
        return inside.astype(float)
    k = np.clip(np.searchsorted(prm.vmd_edges, vmd, side="right") - 1, 0, len(prm.vmd_proportions) - 1)
    return np.where(inside, prm.vmd_proportions[k] / prm.vmd_proportions.max(), 0.0)


def _take(tr: Tracks, idx) -> Tracks:
    return Tracks(t=tr.t, ids=tuple(range(len(idx))), **{f: getattr(tr, f)[:, idx] for f in _FIELDS})


_FIELDS = ("x", "y", "h", "trk", "tas", "vs")


def pair(
    own: Tracks, intr: Tracks, prm: PairingParams, rng: np.random.Generator
) -> tuple[Encounters, np.ndarray, Rejections]:
    """Candidate encounters, one per column of the two track sets (the same shape): the kept ones,
    the indices of their columns, and the rejections (module docstring: the placement, the
    proposal and the weights).

    Parameters
    ----------
    own, intr : Tracks
        Ownship and intruder tracks (T, n) from :func:`models.air.safety.tracks.fly`.
    prm : PairingParams
        Time of closest approach ``tca`` (s), HMD / VMD limits and proposal (SI).
    rng : numpy.random.Generator
        The random stream of the VMD acceptance, the flux test, the heading and the HMD.

    Returns
    -------
    Encounters
        The kept encounters: rotated tracks, HMD, VMD, heading, relative speed at tca and weight.
    numpy.ndarray
        Their column indices in ``own`` / ``intr``.
    Rejections
        How many candidates each test rejected.
    """
    if prm.proposal not in PROPOSALS:
        raise ValueError(f"proposal: got {prm.proposal!r}; expected one of {PROPOSALS}")
    k = prm.tca
    if not 0 < k < len(own.t):
        raise ValueError(f"tca {k} s outside the tracks' {len(own.t)} s")
    n = own.x.shape[1]
    rej = Rejections(candidates=n)
    ground = (own.h.min(axis=0) < 0) | (intr.h.min(axis=0) < 0)
    vmd = intr.h[k] - own.h[k]
    acc_v = vmd_acceptance(prm, vmd)
    keep_v = rng.random(n) < acc_v
    rej.below_ground = int(ground.sum())
    rej.vmd = int((~ground & ~keep_v).sum())
    v1 = np.sqrt(np.maximum(own.tas[k] ** 2 - own.vs[k] ** 2, 0.01))
    v2 = np.sqrt(np.maximum(intr.tas[k] ** 2 - intr.vs[k] ** 2, 0.01))
    dh = intr.vs[k] - own.vs[k]
    norm = vrel_norm(v1, v2, dh)
    keep_f = np.ones(n, dtype=bool)
    if prm.proposal == "nominal":
        if (norm > prm.flux_cap).any():
            raise ValueError("flux_cap below a pair's mean relative speed: the nominal proposal would be biased")
        keep_f = rng.random(n) * prm.flux_cap < norm
    rej.flux = int((~ground & keep_v & ~keep_f).sum())
    psi = _heading(rng, v1, v2, dh)
    if prm.proposal == "nominal":
        hmd, q_h = rng.uniform(-prm.max_hmd, prm.max_hmd, n), np.full(n, 1.0 / (2 * prm.max_hmd))
    else:
        hmd, q_h = _piecewise(rng, prm.hmd_edges, prm.hmd_density, n)
    # relative horizontal velocity (east, north) with the ownship heading north
    vre, vrn = v2 * np.sin(psi), v2 * np.cos(psi) - v1
    speed = np.hypot(vre, vrn)
    px, py = hmd * vrn / speed, -hmd * vre / speed  # perpendicular to v_rel
    o = _place(own, k, -own.trk[k], 0.0, 0.0)
    i = _place(intr, k, psi - intr.trk[k], px, py)
    close = (np.abs(i.h[0] - o.h[0]) < prm.h_min) & (np.hypot(i.x[0] - o.x[0], i.y[0] - o.y[0]) < prm.r_min)
    ok = ~ground & keep_v & keep_f
    rej.start_separation = int((ok & close).sum())
    kept = ok & ~close
    if prm.reject_placement_miss:
        miss = placement_miss(o, i, hmd, vmd)
        rej.placement_miss = int((kept & miss).sum())
        kept &= ~miss
    idx = np.flatnonzero(kept)
    if prm.proposal == "nominal":
        weight = np.ones(idx.size)
    else:
        weight = norm[idx] * (1.0 / (2 * prm.max_hmd)) / q_h[idx] / acc_v[idx]
    enc = Encounters(
        own=_take(o, idx),
        intruder=_take(i, idx),
        hmd=hmd[idx],
        vmd=vmd[idx],
        psi=psi[idx],
        rel_speed=np.sqrt(speed[idx] ** 2 + dh[idx] ** 2),
        weight=weight,
    )
    return enc, idx, rej


def placement_miss(own: Tracks, intr: Tracks, hmd: np.ndarray, vmd: np.ndarray) -> np.ndarray:
    """Per placed pair, whether its actual closest approach misses the drawn one (module docstring):
    the smallest horizontal distance over the tracks against |hmd| (``PLACEMENT_MISS_H``) and the
    vertical distance at that time against |vmd| (``PLACEMENT_MISS_V``).

    Parameters
    ----------
    own, intr : Tracks
        The placed tracks (T, n), 1 s steps.
    hmd, vmd : numpy.ndarray
        (n,) the drawn horizontal and vertical miss distances (m, signed).

    Returns
    -------
    numpy.ndarray
        bool (n,): True where the pair would not be kept.
    """
    horizontal = np.hypot(intr.x - own.x, intr.y - own.y)
    at = np.argmin(horizontal, axis=0)
    cols = np.arange(horizontal.shape[1])
    actual_h = horizontal[at, cols]
    actual_v = np.abs(intr.h - own.h)[at, cols]
    return (np.abs(actual_h - np.abs(hmd)) >= PLACEMENT_MISS_H) | (np.abs(actual_v - np.abs(vmd)) >= PLACEMENT_MISS_V)


def join(parts: list[Encounters]) -> Encounters:
    """Encounters of several candidate chunks as one set (columns in order).

    Parameters
    ----------
    parts : list of Encounters
        The chunks' kept encounters.

    Returns
    -------
    Encounters
        Their concatenation along the encounter axis.
    """
    cat = lambda f: np.concatenate([getattr(p, f) for p in parts])  # noqa: E731
    tracks = {
        side: Tracks(
            t=getattr(parts[0], side).t,
            ids=tuple(range(sum(len(p.hmd) for p in parts))),
            **{f: np.concatenate([getattr(getattr(p, side), f) for p in parts], axis=1) for f in _FIELDS},
        )
        for side in ("own", "intruder")
    }
    return Encounters(
        own=tracks["own"],
        intruder=tracks["intruder"],
        **{f: cat(f) for f in ("hmd", "vmd", "psi", "rel_speed", "weight")},
    )


def subset(enc: Encounters, idx) -> Encounters:
    """The encounters ``idx`` (indices, in that order).

    Parameters
    ----------
    enc : Encounters
        A set of encounters.
    idx : array_like
        int: the encounters to keep.

    Returns
    -------
    Encounters
        Those encounters, tracks and columns alike.
    """
    idx = np.asarray(idx)
    return Encounters(
        own=_take(enc.own, idx),
        intruder=_take(enc.intruder, idx),
        **{f: getattr(enc, f)[idx] for f in ("hmd", "vmd", "psi", "rel_speed", "weight")},
    )
