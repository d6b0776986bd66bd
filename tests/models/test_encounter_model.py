"""The MIT LL uncorrelated encounter model: reader, exact marginals against the oracle, sampler."""

import dataclasses

import numpy as np
import pandas as pd
import pytest

from config.errors import UserError
from encounter_models import UNCOR_1200 as MODEL
from formats.encounter_model import read_model
from models.air import encounter_model as em
from tests.conftest import SHARED

SHARED_MODEL = SHARED / "encounter_models" / "uncor_1200code_v2p1.txt"
MARGINALS = SHARED / "encounter_models" / "initial_marginals.csv"


@pytest.fixture(scope="module")
def model():
    return read_model(MODEL)


def test_the_shipped_model_is_the_published_file_with_its_licence():
    import hashlib

    assert hashlib.md5(MODEL.read_bytes()).hexdigest() == "b8eb8e557fcc13797a1006a6ca1e6018"
    assert "BSD" in (MODEL.parent / "LICENSE").read_text() or "Redistribution" in (MODEL.parent / "LICENSE").read_text()
    assert (MODEL.parent / "DISTRIBUTION.md").is_file()
    if SHARED_MODEL.is_file():
        assert SHARED_MODEL.read_bytes() == MODEL.read_bytes()


def test_the_file_reads_into_its_networks(model):
    assert model.labels == ("G", "A", "L", "v", "vdot", "hdot", "psidot")
    assert model.initial.bins == (4, 4, 4, 8, 5, 7, 7)
    assert [c.shape for c in model.initial.counts] == [
        (4, 1),
        (4, 4),
        (4, 16),
        (8, 64),
        (5, 512),
        (7, 2560),
        (7, 17920),
    ]
    assert [None if c is None else c.shape[0] for c in model.transition.counts] == [None] * 7 + [5, 7, 7]
    assert model.dynamic == ((4, 7), (5, 8), (6, 9))
    assert model.zero_bin[4:] == (2, 3, 3)  # -0.25..0.25 kt/s, -250..250 ft/min, -1.5..1.5 deg/s
    assert model.edges[3][-1] == pytest.approx(300 * 1852 / 3600)  # airspeed edges in m/s


def test_exact_marginals_equal_the_oracle(model):
    if not MARGINALS.is_file():
        pytest.skip("shared/encounter_models not present beside the checkout")
    ref = pd.read_csv(MARGINALS)
    exact = em.marginals(model)
    for i, name in enumerate(model.labels):
        want = ref[ref.variable == name].sort_values("bin").probability.to_numpy()
        np.testing.assert_allclose(exact[i], want, atol=1e-9)


def test_sampled_bins_follow_the_marginals(model):
    n = 200_000
    bins = em.sample_initial(model, n, np.random.default_rng(7))
    exact = em.marginals(model)
    for i in range(len(model.labels)):
        p = exact[i]
        got = np.bincount(bins[:, i], minlength=len(p)) / n
        sigma = np.sqrt(p * (1 - p) / n)
        assert np.all(np.abs(got - p) <= 5 * sigma + 1e-12), (model.labels[i], got, p)


def test_every_variable_given_its_parents_follows_the_files_counts_chi_square_at_1e6(model):
    """For every variable and every parent configuration drawn at least 50 times, the bins drawn
    against the file's normalised counts for that configuration: one chi-square over all of them."""
    from scipy.stats import chi2

    n = 1_000_000
    bins = em.sample_initial(model, n, np.random.default_rng(2024))
    net = model.initial
    stat, dof, tested = 0.0, 0, 0
    for i in range(len(net.bins)):
        cols = net.column(i, bins)
        counts = net.counts[i]  # (bins of i, parent configurations)
        observed = np.zeros_like(counts, dtype=float)
        np.add.at(observed, (bins[:, i], cols), 1.0)
        per_config = observed.sum(axis=0)
        for j in np.flatnonzero(per_config >= 50):
            theta = counts[:, j] / counts[:, j].sum()
            expected = per_config[j] * theta
            support = expected > 0
            assert observed[~support, j].sum() == 0, (model.labels[i], j)  # never a bin the file never saw
            stat += float(((observed[support, j] - expected[support]) ** 2 / expected[support]).sum())
            dof += int(support.sum()) - 1
            tested += 1
    assert tested > 500 and dof > 2000
    assert chi2.sf(stat, dof) > 1e-3, (stat, dof)


def test_values_lie_in_their_bins_and_the_zero_bin_gives_zero(model):
    rng = np.random.default_rng(3)
    bins = em.sample_initial(model, 20_000, rng)
    vals = em.values_of(model, bins, rng)
    for i, edges in enumerate(model.edges):
        if edges is None:
            assert np.array_equal(vals[:, i], bins[:, i] + 1)
            continue
        zero = bins[:, i] == model.zero_bin[i]
        assert np.all(vals[zero, i] == 0.0)
        lo, hi = edges[bins[~zero, i]], edges[bins[~zero, i] + 1]
        assert np.all((vals[~zero, i] >= lo) & (vals[~zero, i] <= hi))


def test_rates_change_only_as_often_as_the_resample_rates_allow(model):
    rng = np.random.default_rng(11)
    start = em.sample_initial(model, 2000, rng)
    seq = em.sample_rates(model, start, 200, rng)
    assert seq.shape == (201, 2000, 7)
    assert np.all(seq[:, :, :4] == start[None, :, :4])  # G, A, L, v are static
    changed = (seq[1:] != seq[:-1]).mean(axis=(0, 1))
    for i in (4, 5, 6):
        assert 0 < changed[i] <= model.resample[i] * 1.15, (model.labels[i], changed[i], model.resample[i])
    frozen = dataclasses.replace(model, resample=np.zeros(7))
    assert np.all(em.sample_rates(frozen, start[:50], 50, rng) == start[None, :50])


def test_the_command_writes_the_same_bytes_for_the_same_seed(model, tmp_path):
    from pipeline import encounters

    a, b = tmp_path / "a.parquet", tmp_path / "b.parquet"
    for out in (a, b):
        assert encounters.main(["sample", str(MODEL), "--n", "500", "--seed", "4", "--out", str(out)]) == 0
    assert a.read_bytes() == b.read_bytes()
    frame = pd.read_parquet(a)
    assert list(frame.columns) == ["G", "A", "L", "v", "vdot", "hdot", "psidot"] + [
        f"{c}_bin" for c in ("G", "A", "L", "v", "vdot", "hdot", "psidot")
    ]
    assert frame.L.between(500, 12500).all() and frame.v.between(0, 300).all()
    assert frame.L_bin.between(1, 4).all() and (frame.G == frame.G_bin).all()
    assert encounters.main(["sample", str(MODEL), "--n", "0", "--seed", "4", "--out", str(a)]) == 2


@pytest.mark.parametrize(
    "edit,words",
    [
        (lambda t: t.replace("# boundaries", "# bounds"), "missing section(s) # boundaries"),
        (lambda t: t.replace("4 4 4 8 5 7 7 \n# N_initial", "4 4 4 8 5 7 6 \n# N_initial"), "N_initial"),
    ],
)
def test_a_malformed_model_file_is_one_line(tmp_path, edit, words):
    bad = tmp_path / "bad.txt"
    bad.write_text(edit(MODEL.read_text()))
    with pytest.raises(UserError) as err:
        read_model(bad)
    assert words in str(err.value) and "\n" not in str(err.value)


def test_tracks_fly_the_rates_within_the_named_limits(model):
    import math

    from models import units as u
    from models.air import encounter_tracks as et

    rng = np.random.default_rng(5)
    start = em.sample_initial(model, 400, rng)
    seq = em.sample_rates(model, start, 120, rng)
    lim = et.TrackLimits(
        max_bank=math.radians(30),
        max_accel=1.0,
        max_climb=2000 * u.FPM,
        max_descent=2000 * u.FPM,
        v_min=40 * u.KT,
        v_max=300 * u.KT,
    )
    tr = et.fly(model, seq, lim, rng)
    assert tr.x.shape == (121, 400) and np.isfinite(tr.x).all()
    assert np.all((tr.tas >= lim.v_min - 1e-9) & (tr.tas <= lim.v_max + 1e-9))
    assert np.all(np.abs(tr.vs) <= lim.max_climb + 1e-9)
    turn = np.abs((np.diff(tr.trk, axis=0) + np.pi) % (2 * np.pi) - np.pi)
    assert np.all(turn <= u.G0 * math.tan(lim.max_bank) / tr.tas[:-1] + 1e-9)  # bank-limited
    # a track whose rates all sit in their zero bins flies straight and level at constant speed
    level = start[:1].copy()
    level[0, 4:] = [model.zero_bin[4], model.zero_bin[5], model.zero_bin[6]]
    frozen = dataclasses.replace(model, resample=np.zeros(7))
    straight = et.fly(frozen, em.sample_rates(frozen, level, 60, rng), lim, rng)
    assert np.ptp(straight.trk) == 0 and np.ptp(straight.h) == 0 and np.ptp(straight.tas) == 0
    step = np.hypot(np.diff(straight.x[:, 0]), np.diff(straight.y[:, 0]))
    np.testing.assert_allclose(step, straight.tas[0, 0])
