"""The MIT LL uncorrelated encounter model: reader, exact marginals against the oracle, sampler."""

import numpy as np
import pandas as pd
import pytest

from config.errors import UserError
from encounter_models import UNCOR_1200 as MODEL
from formats.encounter_model import read_model
from models.air.safety import encounter_model as em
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


def _first_second_changes(frame: pd.DataFrame) -> dict:
    """Share of tracks whose rate bin changed from t = 0 to t = 1, per rate, from a tracks file."""
    f = frame.sort_values(["track", "t_s"])
    t0, t1 = f[f.t_s == 0].set_index("track"), f[f.t_s == 1].set_index("track")
    return {r: float((t0[f"{r}_bin"] != t1[f"{r}_bin"]).mean()) for r in ("vdot", "hdot", "psidot")}


def _exact_first_change(model) -> dict:
    """Per rate index, P(its bin changes in the first second), from the file's counts alone: the last
    initial block (psi-dot given all six others) holds the joint counts of all seven variables
    (the counts are nested-consistent, see shared/encounter_models/README.md), and each t + 1
    variable's block its transition counts (parents column-major, first parent fastest)."""
    net, tr = model.initial, model.transition
    last = net.counts[6]
    joint = (last / last.sum()).ravel(order="F")  # psi-dot fastest, then its parents' configuration
    n = joint.size
    idx, x, stride = np.arange(n), np.zeros((n, 7), dtype=np.int64), 1
    for i in (6, 0, 1, 2, 3, 4, 5):  # the order of the flattened block
        x[:, i] = (idx // stride) % net.bins[i]
        stride *= net.bins[i]
    out = {}
    for i_init, i_next in model.dynamic:
        col, stride = np.zeros(n, dtype=np.int64), 1
        for p in tr.parents[i_next]:
            col += x[:, p] * stride
            stride *= tr.bins[p]
        counts = tr.counts[i_next][:, col]  # (bins, n)
        total = counts.sum(axis=0)
        stay = np.divide(counts[x[:, i_init], idx], total, out=np.ones(n), where=total > 0)
        out[i_init] = float((joint * (1 - stay)).sum())
    return out


def test_the_exact_first_change_probability_from_the_file_alone_equals_the_models(model):
    exact = _exact_first_change(model)
    for i, p in em.first_change_probability(model).items():
        assert p == pytest.approx(exact[i], rel=1e-5)  # the counts are nested-consistent to about 1e-6


def _within(got: dict, model, n) -> dict:
    """Per rate: |sampled - exact| in binomial standard errors, exact from the file's counts alone."""
    exact = _exact_first_change(model)
    out = {}
    for r, share in got.items():
        p = exact[model.labels.index(r)]
        out[r] = abs(share - p) / np.sqrt(p * (1 - p) / n)
    return out


def test_the_first_seconds_bin_changes_are_the_files_transition_probabilities(model, tmp_path):
    """``daa-encounters tracks`` over 1 s: the share of tracks whose rate bin changes equals the exact
    probability computed from the file (the initial network's joint and the transition counts);
    a file whose changes were gated by the resample rates (the earlier misreading) fails it."""
    from pipeline.encounters import cli as encounters

    n = 400_000
    out = tmp_path / "tracks.parquet"
    assert (
        encounters.main(["tracks", str(MODEL), "--n", str(n), "--seconds", "1", "--seed", "9", "--out", str(out)]) == 0
    )
    frame = pd.read_parquet(out)
    exact = _exact_first_change(model)
    assert all(0.003 < exact[i] < 0.02 for i in (4, 5, 6))  # about 0.5 to 0.8 % per second
    z = _within(_first_second_changes(frame), model, n)
    assert max(z.values()) < 4.5, z
    # the old reading: a change only where a resample draw (rate r) happened as well
    gated = frame.copy()
    rng = np.random.default_rng(1)
    for r in ("vdot", "hdot", "psidot"):
        rate = model.resample[model.labels.index(r)]
        t1 = gated.t_s == 1
        keep_old = t1 & (rng.random(len(gated)) >= rate)
        gated.loc[keep_old, f"{r}_bin"] = gated[f"{r}_bin"].shift(1)[keep_old].astype(int)
    assert min(_within(_first_second_changes(gated), model, n).values()) > 10


def test_over_time_the_rates_change_as_the_network_defines(model):
    """Bin changes per track over 100 s near what the network gives (the issue's 0.43 / 0.77 / 0.81),
    static variables kept, and the fast path ('first') differs from the definition at later seconds."""
    rng = np.random.default_rng(11)
    start = em.sample_initial(model, 20_000, rng)
    seq = em.sample_rates(model, start, 100, rng)
    assert seq.shape == (101, 20_000, 7)
    assert np.all(seq[:, :, :4] == start[None, :, :4])  # G, A, L, v are static
    per_track = (seq[1:] != seq[:-1]).sum(axis=0).mean(axis=0)[4:]
    np.testing.assert_allclose(per_track, [0.43, 0.78, 0.80], atol=0.05)
    assert 0.6 < (seq[1:] != seq[:-1]).any(axis=(0, 2)).mean() < 0.72
    first = em.sample_rates(model, start, 100, np.random.default_rng(11), conditioning="first")
    assert np.all(first[:, :, :4] == start[None, :, :4])
    with pytest.raises(ValueError, match="conditioning"):
        em.sample_rates(model, start[:5], 3, rng, conditioning="latest")


def test_values_are_resampled_inside_their_bin_at_the_resample_rate(model):
    rng = np.random.default_rng(12)
    start = em.sample_initial(model, 20_000, rng)
    seq = em.sample_rates(model, start, 60, rng)
    vals = em.rate_values(model, seq, rng)
    for i in (4, 5, 6):
        same = (seq[1:, :, i] == seq[:-1, :, i]) & (seq[1:, :, i] != model.zero_bin[i])
        moved = vals[1:, :, i] != vals[:-1, :, i]
        share, n = moved[same].mean(), same.sum()
        p = model.resample[i]
        assert abs(share - p) < 4.5 * np.sqrt(p * (1 - p) / n), (model.labels[i], share, p)
        lo, hi = model.edges[i][seq[:, :, i]], model.edges[i][seq[:, :, i] + 1]
        inside = (vals[:, :, i] >= lo) & (vals[:, :, i] <= hi) | (seq[:, :, i] == model.zero_bin[i])
        assert inside.all()
        assert np.all(vals[:, :, i][seq[:, :, i] == model.zero_bin[i]] == 0.0)
        changed = seq[1:, :, i] != seq[:-1, :, i]
        assert moved[changed & (seq[1:, :, i] != model.zero_bin[i])].all()  # a new bin: a new value


def test_the_command_writes_the_same_bytes_for_the_same_seed(model, tmp_path):
    from pipeline.encounters import cli as encounters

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
    folder = tmp_path / "a_folder"
    folder.mkdir()
    for cmd in (["sample"], ["tracks", "--seconds", "5"]):  # an existing folder as --out: one line, not a traceback
        assert encounters.main([cmd[0], str(MODEL), *cmd[1:], "--n", "5", "--seed", "4", "--out", str(folder)]) == 2
    assert list(folder.iterdir()) == []


def _zero_transition(text: str) -> str:
    """The transition network's counts all zero (an untrained network)."""
    head, rest = text.split("# N_transition\n", 1)
    counts, tail = rest.split("# boundaries", 1)
    zeros = " ".join("0" for _ in counts.split())
    return f"{head}# N_transition\n{zeros}\n# boundaries{tail}"


@pytest.mark.parametrize(
    "edit,words",
    [
        (lambda t: t.replace("# boundaries", "# bounds"), "missing section(s) # boundaries"),
        (lambda t: t.replace("4 4 4 8 5 7 7 \n# N_initial", "4 4 4 8 5 7 6 \n# N_initial"), "N_initial"),
        (lambda t: t.replace("0 30 60 90 120", "0 nan 60 90 120"), "NaN or an infinite value"),
        (lambda t: t.replace("0 30 60 90 120", "0 30 inf 90 120"), "NaN or an infinite value"),
        (lambda t: t.replace("165 250 300", "165 250 10000"), "expected at most 2000 kt"),
        (lambda t: t + "# boundaries\n*\n", "appears twice"),
        (lambda t: t.replace("0 0 0 0.0127706", "0 0 0 nan"), "resample_rates"),
        (lambda t: _zero_transition(t), "no counts"),
    ],
)
def test_a_malformed_model_file_is_one_line(tmp_path, edit, words):
    """Every case ran to a result before (a NaN edge hung the pairing); now one line naming the section."""
    bad = tmp_path / "bad.txt"
    bad.write_text(edit(MODEL.read_text()))
    with pytest.raises(UserError) as err:
        read_model(bad)
    assert words in str(err.value) and "\n" not in str(err.value)


def test_tracks_fly_the_rates_within_the_named_limits(model):
    import math

    from models import units as u
    from models.air.safety import tracks as et

    rng = np.random.default_rng(5)
    layers = np.array([500, 1200, 3000, 5000, 18000]) * u.FT
    sampled = et.sample(model, 400, 120, rng, layers, fixed={0: 0, 1: 3})
    assert np.all(sampled.bins[:, :, 0] == 0) and np.all(sampled.bins[:, :, 1] == 3)  # G = 1, A = 4 held
    lim = et.TrackLimits(
        max_bank=math.radians(30),
        max_accel=1.0,
        max_climb=2000 * u.FPM,
        max_descent=2000 * u.FPM,
        v_min=40 * u.KT,
        v_max=300 * u.KT,
    )
    tr = et.fly(model, sampled.values, lim, rng)
    assert tr.x.shape == (121, 400) and np.isfinite(tr.x).all()
    lay = sampled.bins[0, :, 2]
    assert np.all((tr.h[0] >= layers[lay]) & (tr.h[0] <= layers[lay + 1]))  # inside its layer, 18000 ft on top
    assert np.all((tr.tas >= lim.v_min - 1e-9) & (tr.tas <= lim.v_max + 1e-9))
    assert np.all(np.abs(tr.vs) <= lim.max_climb + 1e-9)
    turn = np.abs((np.diff(tr.trk, axis=0) + np.pi) % (2 * np.pi) - np.pi)
    assert np.all(turn <= u.G0 * math.tan(lim.max_bank) / tr.tas[:-1] + 1e-9)  # bank-limited
    v0 = sampled.values[0]
    assert np.all(v0[:, 3] > np.abs(v0[:, 5]))  # no initial vertical rate above the airspeed
    # a track whose rates all sit in their zero bins flies straight and level at constant speed
    values = sampled.values[:, :1].copy()
    values[:, :, 4:] = 0.0
    straight = et.fly(model, values, lim, rng)
    assert np.ptp(straight.trk) == 0 and np.ptp(straight.h) == 0 and np.ptp(straight.tas) == 0
    step = np.hypot(np.diff(straight.x[:, 0]), np.diff(straight.y[:, 0]))
    np.testing.assert_allclose(step, straight.tas[0, 0])
