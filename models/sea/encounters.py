"""Seeded Imazu-style encounters: the development set of the ship avoidance.

The own ship starts ``approach`` metres south of the encounter area heading
north (x north, y east) at ``own_speed`` for a goal ``approach + beyond``
ahead, as the Imazu cases set it up.  Each target is on a collision course
with the own ship's path: it passes the point P_k = (c_k, 0) of the path at
the very time t_k = (c_k + approach) / own_speed the own ship gets there
(c_k uniform in +-``spread``: a common or a per-target CPA), plus a lateral
miss offset uniform in +-``miss`` (well inside the safety radius).  Its
aspect is drawn from a COLREGs sector, in the own ship's frame
(target heading minus own heading, clockwise):

* head-on: 180 +- 10 deg, speed ratio U(r_min, r_max);
* crossing give-way (target from starboard): 225-315 deg;
* crossing stand-on (target from port): 45-135 deg;
* overtaking (own ship overtakes a slower target ahead): +-10 deg, ratio U(r_min, 0.8);
* being overtaken (a faster target from behind): +-10 deg, ratio U(1.2, r_max);

and the target starts at P_k - v_k t_k.  Targets hold course and speed
(non-cooperative).  A draw that starts two ships closer than
``min_start_separation`` is redrawn.  Every sector is equally likely; the
sector drawn for each target is returned with the ships.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SECTORS = ("head_on", "crossing_give_way", "crossing_stand_on", "overtaking", "overtaken")


@dataclass(frozen=True)
class GeneratorParams:
    own_speed: float  # m/s
    approach: float  # m, own start to the encounter area
    beyond: float  # m, encounter area to the goal
    speed_ratio: tuple  # (min, max) target / own speed
    spread: float  # m, CPA points along the path in [-spread, spread]
    miss: float  # m, lateral miss offset at the CPA
    min_start_separation: float  # m


def random_encounter(seed: int, n_targets: int, prm: GeneratorParams, max_tries: int = 1000):
    """(own ship dict, target dicts, sectors) in the scenario format (x north / y east m, heading deg).

    Parameters
    ----------
    seed : int
        The encounter's seed (with ``n_targets``, the random stream).
    n_targets : int
        How many target ships.
    prm : GeneratorParams
        The generator: approach distance, speeds, CPA spread and miss, minimum start separation (SI).
    max_tries : int
        Draws of the whole set of targets before the encounter is an error (every pair of ships
        must start ``prm.min_start_separation`` apart).

    Returns
    -------
    tuple
        The own ship's dict (``x_m``, ``y_m``, ``heading_deg``, ``speed_mps``, ``waypoints``), the
        targets' dicts (``id`` and the same state keys) and each target's sector (head-on, crossing
        give-way or stand-on, overtaking, overtaken).
    """
    rng = np.random.default_rng([int(seed), int(n_targets), 0x5EA])
    own_start = np.array([-prm.approach, 0.0])
    own = {
        "x_m": float(own_start[0]),
        "y_m": 0.0,
        "heading_deg": 0.0,
        "speed_mps": prm.own_speed,
        "waypoints": [{"x_m": float(prm.beyond), "y_m": 0.0}],
    }
    for _ in range(max_tries):
        targets, sectors, starts = [], [], [own_start]
        for k in range(n_targets):
            sector = SECTORS[int(rng.integers(len(SECTORS)))]
            lo, hi = prm.speed_ratio
            if sector == "head_on":
                rel, ratio = rng.uniform(170, 190), rng.uniform(lo, hi)
            elif sector == "crossing_give_way":
                rel, ratio = rng.uniform(225, 315), rng.uniform(lo, hi)
            elif sector == "crossing_stand_on":
                rel, ratio = rng.uniform(45, 135), rng.uniform(lo, hi)
            elif sector == "overtaking":
                rel, ratio = rng.uniform(-10, 10), rng.uniform(lo, min(0.8, hi))
            else:
                rel, ratio = rng.uniform(-10, 10), rng.uniform(max(1.2, lo), hi)
            c = rng.uniform(-prm.spread, prm.spread)
            t_k = (c + prm.approach) / prm.own_speed
            hdg = np.radians(rel % 360.0)
            v = ratio * prm.own_speed * np.array([np.cos(hdg), np.sin(hdg)])
            p = np.array([c, rng.uniform(-prm.miss, prm.miss)])
            start = p - v * t_k
            starts.append(start)
            targets.append(
                {
                    "id": f"TS{k + 1}",
                    "x_m": float(start[0]),
                    "y_m": float(start[1]),
                    "heading_deg": float(rel % 360.0),
                    "speed_mps": float(ratio * prm.own_speed),
                }
            )
            sectors.append(sector)
        pts = np.array(starts)
        gaps = np.linalg.norm(pts[:, None] - pts[None], axis=-1)[np.triu_indices(len(pts), 1)]
        if (gaps >= prm.min_start_separation).all():
            return own, targets, tuple(sectors)
    raise ValueError(
        f"no encounter with {n_targets} targets keeps {prm.min_start_separation} m at the start in {max_tries} draws"
    )
