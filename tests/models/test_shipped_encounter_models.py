"""Every shipped encounter model (encounter_models.MODELS): the published bytes with their licences,
read as MIT's code reads them, and sampled as its counts say (chi-square of the initial marginals
against an enumeration of the network's joint, which shares no code with the sampler)."""

import gzip
import hashlib
import itertools

import numpy as np
import pytest
from scipy import stats

from encounter_models import HERE, MODELS, path_of
from formats.encounter_model import read_model
from models.air.safety import encounter_model as em


def enumerated_marginals(model: em.EncounterModel) -> list[np.ndarray]:
    """P(x_i = k) for every initial variable, summing the product of the network's conditionals over
    every configuration of all variables (any graph; the counts read column-major, first parent fastest)."""
    net = model.initial
    grid = np.array(list(itertools.product(*[range(b) for b in net.bins])))
    p = np.ones(len(grid))
    for i, counts in enumerate(net.counts):
        col = np.zeros(len(grid), dtype=int)
        stride = 1
        for par in net.parents[i]:
            col += grid[:, par] * stride
            stride *= net.bins[par]
        table = counts / np.where(counts.sum(axis=0) > 0, counts.sum(axis=0), 1)
        p *= table[grid[:, i], col]
    return [np.bincount(grid[:, i], weights=p, minlength=b) for i, b in enumerate(net.bins)]


def chi_square_p(counts: np.ndarray, probs: np.ndarray) -> float:
    """p-value of observed bin counts against probabilities, bins with an expectation under 5 pooled."""
    n = counts.sum()
    exp = probs * n
    keep = exp >= 5
    obs = np.append(counts[keep], counts[~keep].sum())
    exp = np.append(exp[keep], exp[~keep].sum())
    if exp[-1] == 0:
        obs, exp = obs[:-1], exp[:-1]
    if len(obs) < 2:
        return 1.0
    return float(stats.chisquare(obs, exp * obs.sum() / exp.sum()).pvalue)


@pytest.mark.parametrize("name", list(MODELS))
def test_each_shipped_file_is_its_source_with_its_licence(name):
    m = MODELS[name]
    raw = (HERE / m.file).read_bytes()
    if m.file.endswith(".gz"):
        raw = gzip.decompress(raw)
    if m.md5:
        assert hashlib.md5(raw).hexdigest() == m.md5
    licence = "LICENSE" if m.role == "intruder" else "LICENSE-em-pairing"
    assert "Massachusetts Institute of Technology" in (HERE / licence).read_text()
    assert m.source.split("@")[0].startswith("Airspace-Encounter-Models/")


@pytest.mark.parametrize("name", list(MODELS))
def test_the_sampled_initial_marginals_follow_the_counts_chi_square(name):
    model = read_model(path_of(name))
    n = 40_000
    bins = em.sample_initial(model, n, np.random.default_rng(11))
    exact = enumerated_marginals(model)
    for i, label in enumerate(model.labels):
        got = np.bincount(bins[:, i], minlength=model.initial.bins[i])
        assert not got[exact[i] == 0].any(), (name, label)  # never a bin without counts
        assert chi_square_p(got, exact[i]) > 1e-4, (name, label, got, exact[i] * n)


def test_the_chi_square_check_fails_on_another_models_counts():
    """The check can fail: MALE's draws held to HALE's counts (HALE's fastest bins differ above
    5000 ft) are refused, and so are the draws of a model whose blocks are read row-major."""
    male, hale = read_model(path_of("male_uncor")), read_model(path_of("hale_uncor"))
    bins = em.sample_initial(male, 40_000, np.random.default_rng(11))
    iv = male.labels.index("v")
    got = np.bincount(bins[:, iv], minlength=male.initial.bins[iv])
    assert chi_square_p(got, enumerated_marginals(hale)[iv]) < 1e-6
    assert chi_square_p(got, enumerated_marginals(male)[iv]) > 1e-4


def test_the_uas_models_carry_mits_statistics():
    """Values read off em-pairing-uncor-importancesampling's MATLAB files (not from the converter)."""
    male, lepr, hale = (read_model(path_of(n)) for n in ("male_uncor", "lepr_uncor", "hale_uncor"))
    iv, il, ih = (male.labels.index(v) for v in ("v", "L", "hdot"))
    assert male.initial.parents[iv] == (il,)  # L -> v, L -> A, L -> h-dot, L -> psi-dot
    np.testing.assert_array_equal(male.initial.counts[iv][:, 3], [25, 50, 25, 0])  # 5000+ ft: 50-100 ... 200-250 kt
    np.testing.assert_array_equal(hale.initial.counts[iv][:, 3], [10, 60, 15, 15])
    np.testing.assert_array_equal(lepr.initial.counts[ih][:, 0], [20, 55, 25])  # 500-1200 ft: -500..-400, 0, 400..500
    assert lepr.edges[iv] / (1852 / 3600) == pytest.approx([40, 100])
    assert male.edges[ih][[0, -1]] / (0.3048 / 60) == pytest.approx([-2500, 4500])
    assert male.resample[ih] == pytest.approx(1 / 19) and male.resample[ih + 1] == pytest.approx(1 / 9)
    # dv's single bin [-1, 1] kt/s is MIT's zero bin: a value of 0, as dediscretize gives it
    vals = em.values_of(male, em.sample_initial(male, 500, np.random.default_rng(1)), np.random.default_rng(2))
    assert np.all(vals[:, male.labels.index("vdot")] == 0)
    tr = male.transition.counts[male.transition.bins.index(9, 7)]  # h-dot(t+1) given h-dot(t)
    assert tr[:, 0][:2].tolist() == [98, 2]


def test_a_zero_bins_section_that_names_no_bin_is_one_line(tmp_path):
    from config.errors import UserError

    bad = tmp_path / "bad.txt"
    bad.write_text(
        path_of("lepr_uncor")
        .read_text()
        .replace("# zero_bins\n*\n*\n*\n*\n1\n2\n4", "# zero_bins\n*\n*\n*\n*\n1\n9\n4")
    )
    with pytest.raises(UserError) as err:
        read_model(bad)
    assert "zero_bins" in str(err.value) and "\n" not in str(err.value)
