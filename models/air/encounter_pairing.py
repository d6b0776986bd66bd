"""Uncorrelated encounters: two independent tracks placed to meet, with importance-sampling weights.

Nominal encounter (what the weights restore): the intruder's relative position is uniform in the
encounter cylinder, so at the time of closest approach ``tca`` the signed horizontal miss
distance is uniform on [-R, R] and the vertical one (intruder minus ownship altitude) on
[-H, H]; the intruder's heading relative to the ownship has the flux density

    p(psi) = |v_rel(psi)| / (2 pi n),  n = (1 / 2 pi) int_0^{2 pi} |v_rel(psi)| dpsi,

|v_rel(psi)|^2 = (v2 cos psi - v1)^2 + (v2 sin psi)^2 + (hdot2 - hdot1)^2 (horizontal speeds v1,
v2 and vertical rates at tca), and pairs meet at a rate proportional to n.  In closed form
``int_0^{2 pi} sqrt(a - b cos psi) dpsi = 4 sqrt(a + b) E(2 b / (a + b))`` with a = v1^2 + v2^2 +
dh^2, b = 2 v1 v2 and E the complete elliptic integral of the second kind (parameter m).

Proposal: the heading is drawn from p(psi) itself (rejection against its head-on maximum), the
miss distances from piecewise-uniform proposals (``edges`` and relative densities, so close
encounters are frequent).  Each encounter's weight is

    w = n * (1 / 2R) / q_h(hmd) * (1 / 2H) / q_v(vmd),

and a probability over the nominal encounters is the self-normalised sum_i w_i 1[event_i] /
sum_i w_i.  The tracks are rotated about their tca positions (ownship heading 0 at tca, the
intruder at psi), the intruder placed at the miss distances, perpendicular to the horizontal
relative velocity, and its altitude shifted by the vertical one.  A pair closer at the start
than ``h_min`` and ``r_min`` together is drawn again (``max_tries``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.special import ellipe

from models.air.encounter_tracks import Tracks


@dataclass(frozen=True)
class PairingParams:
    """Where the encounters meet and how the miss distances are proposed, SI."""

    tca: int  # s from the start of the tracks (their time step is 1 s)
    max_hmd: float  # m, R of the nominal uniform HMD on [-R, R]
    max_vmd: float  # m, H of the nominal uniform VMD on [-H, H]
    hmd_edges: np.ndarray  # m, increasing, from -R to R
    hmd_density: np.ndarray  # relative proposal density per HMD bin
    vmd_edges: np.ndarray  # m, increasing, from -H to H
    vmd_density: np.ndarray
    h_min: float  # m, initial vertical separation below which (with r_min) a pair is redrawn
    r_min: float  # m, initial horizontal separation
    max_tries: int


@dataclass(frozen=True)
class Encounters:
    own: Tracks  # rotated and shifted, (T, n)
    intruder: Tracks
    hmd: np.ndarray  # (n,) m, signed
    vmd: np.ndarray  # (n,) m, intruder minus ownship at tca
    psi: np.ndarray  # (n,) rad, intruder heading at tca (ownship: 0)
    weight: np.ndarray  # (n,)
    valid: np.ndarray  # (n,) bool: initial separation met within max_tries


def vrel_norm(v1, v2, dh) -> np.ndarray:
    """n = (1 / 2 pi) int |v_rel(psi)| dpsi (m/s), closed form with the elliptic integral E(m)."""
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


def _place(tr: Tracks, k: int, turn: np.ndarray, at_x, at_y, dh) -> Tracks:
    """Rotate each track (columns) by ``turn`` (rad, clockwise) about its position at step k, move
    that position to (at_x, at_y) and shift its altitude by dh."""
    x, y = tr.x - tr.x[k], tr.y - tr.y[k]
    c, s = np.cos(turn), np.sin(turn)
    return Tracks(
        t=tr.t,
        ids=tr.ids,
        x=x * c + y * s + at_x,
        y=-x * s + y * c + at_y,
        h=tr.h + dh,
        trk=np.mod(tr.trk + turn, 2 * np.pi),
        tas=tr.tas,
        vs=tr.vs,
    )


def pair(own: Tracks, intr: Tracks, prm: PairingParams, rng: np.random.Generator) -> Encounters:
    """One encounter per column of the two track sets (the same shape)."""
    k = prm.tca
    if not 0 < k < len(own.t):
        raise ValueError(f"tca {k} s outside the tracks' {len(own.t)} s")
    n = own.x.shape[1]
    v1 = np.sqrt(np.maximum(own.tas[k] ** 2 - own.vs[k] ** 2, 0.01))
    v2 = np.sqrt(np.maximum(intr.tas[k] ** 2 - intr.vs[k] ** 2, 0.01))
    dh = intr.vs[k] - own.vs[k]
    norm = vrel_norm(v1, v2, dh)
    psi, hmd, vmd = np.zeros(n), np.zeros(n), np.zeros(n)
    q_h, q_v = np.ones(n), np.ones(n)
    valid = np.zeros(n, dtype=bool)
    todo = np.arange(n)
    for _ in range(prm.max_tries):
        if not todo.size:
            break
        psi[todo] = _heading(rng, v1[todo], v2[todo], dh[todo])
        hmd[todo], q_h[todo] = _piecewise(rng, prm.hmd_edges, prm.hmd_density, todo.size)
        vmd[todo], q_v[todo] = _piecewise(rng, prm.vmd_edges, prm.vmd_density, todo.size)
        # relative horizontal velocity (east, north) with the ownship heading north
        vre, vrn = v2 * np.sin(psi), v2 * np.cos(psi) - v1
        speed = np.hypot(vre, vrn)
        px, py = hmd * vrn / speed, -hmd * vre / speed  # perpendicular to v_rel
        o = _place(own, k, -own.trk[k], 0.0, 0.0, 0.0)
        i = _place(intr, k, psi - intr.trk[k], px, py, (own.h[k] + vmd) - intr.h[k])
        apart = (np.abs(i.h[0] - o.h[0]) >= prm.h_min) | (np.hypot(i.x[0] - o.x[0], i.y[0] - o.y[0]) >= prm.r_min)
        valid[todo] = apart[todo]
        todo = todo[~apart[todo]]
    weight = norm * (1.0 / (2 * prm.max_hmd)) / q_h * (1.0 / (2 * prm.max_vmd)) / q_v
    return Encounters(own=o, intruder=i, hmd=hmd, vmd=vmd, psi=psi, weight=weight, valid=valid)
