"""M-of-N and persistence on constructed level series."""

from models.air.wellclear.alerting import AlertingHysteresis, MofN


def test_m_of_n_needs_m_occurrences():
    f = MofN(2, 4)
    f.reset(0)
    # window [.., .., .., v]: level 3 needs two 3s among the last four values
    assert [f.update(v) for v in (3, 0, 3, 3, 0, 0, 0)] == [0, 0, 3, 3, 3, 3, 0]


def test_persistence_holds_a_raised_alert():
    h = AlertingHysteresis(hysteresis=5.0, persistence=4.0, m=1, n=1)
    out = [h.update(v, t) for t, v in enumerate((0, 2, 0, 0, 0, 0, 0))]
    assert out == [0, 2, 2, 2, 2, 0, 0]  # held for 4 s after t = 1


def test_a_gap_longer_than_hysteresis_resets_memory():
    h = AlertingHysteresis(hysteresis=5.0, persistence=4.0, m=2, n=4)
    assert h.update(3, 0.0) == 3  # a reset pre-fills M slots with the current level
    assert h.update(0, 10.0) == 0  # 10 s gap: reset, no memory of the 3
