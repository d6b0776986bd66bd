"""Seeded Imazu-style encounters (models.sea.encounters): reproducible, every target on a collision course."""

import numpy as np

from models.sea import colregs
from models.sea.encounters import SECTORS, GeneratorParams, random_encounter

PRM = GeneratorParams(
    own_speed=3.0,
    approach=150.0,
    beyond=150.0,
    speed_ratio=(0.5, 1.5),
    spread=30.0,
    miss=5.0,
    min_start_separation=40.0,
)


def test_the_same_seed_gives_the_same_encounter_and_another_seed_another():
    a, b, c = (random_encounter(s, 3, PRM) for s in (4, 4, 5))
    assert a == b and a != c


def test_every_target_passes_the_own_path_within_the_miss_offset():
    for seed in range(200):
        own, targets, sectors = random_encounter(seed, 1 + seed % 3, PRM)
        po, vo = np.array([own["x_m"], own["y_m"]]), np.array([own["speed_mps"], 0.0])
        assert set(sectors) <= set(SECTORS)
        for t in targets:
            h = np.radians(t["heading_deg"])
            pt, vt = np.array([t["x_m"], t["y_m"]]), t["speed_mps"] * np.array([np.cos(h), np.sin(h)])
            _, d_cpa, _ = colregs.cpa(po, vo, pt, vt)
            assert d_cpa <= PRM.miss + 1e-9  # on a collision course: inside the 15 m radius at the CPA
            assert 0.5 * 3.0 - 1e-9 <= t["speed_mps"] <= 1.5 * 3.0 + 1e-9


def test_the_sectors_are_the_ones_the_own_ship_sees():
    """At the start, the classification from the own ship's view is the drawn sector."""
    seen = {}
    for seed in range(300):
        own, targets, sectors = random_encounter(seed, 1, PRM)
        t = targets[0]
        kind = colregs.classify(
            np.array([own["x_m"], 0.0]),
            0.0,
            3.0,
            np.array([t["x_m"], t["y_m"]]),
            np.radians(t["heading_deg"]),
            t["speed_mps"],
        )
        seen.setdefault(sectors[0], []).append(kind)
    assert set(seen) == set(SECTORS)  # every sector is drawn
    for sector, kinds in seen.items():
        assert np.mean([k == sector for k in kinds]) >= 0.9, (sector, sorted(set(kinds)))
