"""The thesis cost and its selection rule (models.air.resolution.thesis_cost), by hand-worked examples."""

import pytest

from models.air.resolution import thesis_cost


def test_the_cost_adds_the_weighted_rank_holding_and_wcs_terms():
    # rank 1, held 60 s, 10 corrective steps and 2 LoWC steps, thesis weights 0.1 / 0.5 / 1, 180 s:
    # 0.1 * 1 + 0.5 * 60 / 180 + 1 * (10 * 2 + 2 * 4 * 60) = 0.1 + 1/6 + 500
    t = thesis_cost.cost(1.0, 60.0, (0, 10, 0, 2), 0.1, 0.5, 1.0, 180.0)
    assert t.rank == pytest.approx(0.1) and t.holding == pytest.approx(1 / 6) and t.wcs == pytest.approx(500.0)
    assert t.total == pytest.approx(500.1 + 1 / 6)
    assert thesis_cost.wcs_sum((3, 0, 1, 0), 99.0) == 6  # no LoWC: the hold time does not enter


def test_a_conflict_free_candidate_beats_a_conflicting_one_and_then_the_lower_cost_wins():
    rows = [
        {"conflict": True, "cost": 1.0},
        {"conflict": False, "cost": 9.0},
        {"conflict": False, "cost": 5.0},
        {"conflict": True, "cost": 0.1},
    ]
    assert thesis_cost.select(rows) == 2
    assert thesis_cost.select(rows[:1] + rows[3:]) == 0  # all conflicting: the first stays chosen
    assert thesis_cost.select([]) is None
