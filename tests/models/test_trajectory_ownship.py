"""An ownship flown along recorded trajectories (em-pairing's format): the reader's checks, the cut
as sampleTrajectory.m makes it, and a batch that flies it."""

import gzip
import shutil

import numpy as np
import pandas as pd
import pytest

from config.errors import UserError
from encounter_models import trajectory_folder
from formats import trajectory_set
from models.air.safety import trajectory_tracks

EXAMPLE = trajectory_folder("em_pairing_example")


def _copy(tmp_path, edit=None, name="1.csv"):
    """The shipped set copied (uncompressed), trajectory ``name`` edited as a DataFrame."""
    out = tmp_path / "set"
    shutil.copytree(EXAMPLE, out)
    if edit is not None:
        path = out / f"{name}.gz"
        frame = pd.read_csv(path)
        path.unlink()
        edit(frame).to_csv(out / name, index=False)
    return out


def _nan_speed(f):
    f.loc[5, "speed_kts"] = np.nan
    return f


def _time_back(f):
    f.loc[7, "Time"] = 3
    return f


def _fast(f):
    f.loc[9, "speed_kts"] = 900.0
    return f


@pytest.mark.parametrize(
    "edit,words",
    [
        (lambda f: f.drop(columns=["heading_deg"]), "missing column(s) heading_deg"),
        (_nan_speed, "column speed_kts holds NaN"),
        (_time_back, "column Time does not increase by 1 s"),
        (_fast, "column speed_kts has 900 kt; expected airspeeds inside the ownship's limits [30, 300] kt"),
        (lambda f: f.iloc[:1], "1 row(s)"),
    ],
)
def test_a_damaged_trajectory_is_one_line_naming_the_file_and_column(tmp_path, edit, words):
    folder = _copy(tmp_path, edit)
    with pytest.raises(UserError) as err:
        trajectory_set.read_set(folder, (30.0, 300.0))
    assert words in str(err.value) and "1.csv" in str(err.value) and "\n" not in str(err.value)


def test_a_damaged_metadata_file_is_one_line(tmp_path):
    folder = _copy(tmp_path)
    meta = pd.read_csv(folder / "metadata.csv")
    meta.drop(columns=["Track_length"]).to_csv(folder / "metadata.csv", index=False)
    with pytest.raises(UserError, match="missing column\\(s\\) Track_length"):
        trajectory_set.read_metadata(folder)
    (folder / "metadata.csv").unlink()
    with pytest.raises(UserError, match="metadata.csv: no such file"):
        trajectory_set.read_metadata(folder)


def test_the_cut_follows_the_pairing_tool():
    """183-sample trajectories and 181-sample tracks: randi(182 - 181) = 1, so every track is a
    trajectory's first 181 samples, about its first point, as recorded."""
    meta, trajs = trajectory_set.read_set(EXAMPLE)
    tr = trajectory_tracks.segments(meta, trajs, 300, 181, np.random.default_rng(0), False)
    assert tr.x.shape == (181, 300) and np.all(tr.x[0] == 0) and np.all(tr.y[0] == 0)
    firsts = {round(float(t.tas[0]), 9): t for t in trajs}
    for j in range(0, 300, 37):
        t = firsts[round(float(tr.tas[0, j]), 9)]
        np.testing.assert_allclose(tr.h[:, j], t.h[:181])
        np.testing.assert_allclose(
            np.hypot(np.diff(tr.x[:, j]), np.diff(tr.y[:, j])), np.hypot(np.diff(t.x[:181]), np.diff(t.y[:181]))
        )
    # a trajectory no longer than the track is never cut
    with pytest.raises(ValueError, match="no usable trajectory"):
        trajectory_tracks.segments(meta, trajs, 5, 182, np.random.default_rng(0), False)


def test_sampling_by_duration_draws_long_trajectories_more_often():
    meta, trajs = trajectory_set.read_set(EXAMPLE)
    meta = meta.copy()
    meta.loc[0, "Track_length"] = 183 * 50  # one trajectory weighted 50 times the others
    picks = {}
    for by in (False, True):
        tr = trajectory_tracks.segments(meta, trajs, 2000, 181, np.random.default_rng(1), by)
        picks[by] = np.isclose(tr.tas[0], trajs[0].tas[0]).mean()
    assert picks[False] < 0.05 and picks[True] > 0.25, picks


def test_a_batch_flies_the_ownship_along_the_set_and_a_damaged_set_is_refused_before_any_result(tmp_path):
    from pipeline import run as pipeline_run
    from tests.helpers import compose_config

    cfg = compose_config(
        "scenario=safety_uncor", "scenario/ownship=trajectory", "scenario.n_encounters=60", "plot.enabled=false"
    )
    pipeline_run.run(cfg, tmp_path / "ok")
    frame = pd.read_parquet(tmp_path / "ok" / "results" / "encounters.parquet")
    meta, trajs = trajectory_set.read_set(EXAMPLE)
    speeds = np.concatenate([t.tas[:181] for t in trajs]) / (1852 / 3600)
    assert all(np.isclose(speeds, v, atol=1e-6).any() for v in frame.own_speed_tca_kt)  # unmitigated: as recorded
    folder = _copy(tmp_path, _fast, name="7.csv")
    bad = compose_config(
        "scenario=safety_uncor",
        "scenario/ownship=trajectory",
        f"scenario.ownship.trajectories={folder}",
        "scenario.n_encounters=20",
    )
    with pytest.raises(UserError) as err:
        pipeline_run.run(bad, tmp_path / "bad")
    assert "scenario.ownship.trajectories" in str(err.value) and "7.csv" in str(err.value)
    assert not (tmp_path / "bad" / "results").exists()
    # drawing by length on a set whose trajectories all last 183 s cannot act: refused, not ignored
    same = compose_config(
        "scenario=safety_uncor", "scenario/ownship=trajectory", "scenario.ownship.sample_by_duration=true"
    )
    with pytest.raises(UserError, match="scenario.ownship.sample_by_duration: got true"):
        pipeline_run.run(same, tmp_path / "same")


@pytest.mark.parametrize(
    "override,words",
    [
        ("scenario.ownship.sample_by_duration=true", "scenario.ownship.sample_by_duration"),  # no trajectories
        ("scenario/ownship=trajectory scenario.ownship.model=male_uncor", "scenario.ownship.model"),
        ("scenario/ownship=trajectory scenario/own_profile=uas_small", "scenario.ownship.trajectories"),
        ("scenario/ownship=trajectory scenario.ownship.trajectories=/nowhere", "scenario.ownship.trajectories"),
    ],
)
def test_a_trajectory_field_that_cannot_act_is_refused(override, words):
    from tests.helpers import compose_config

    with pytest.raises(UserError) as err:
        compose_config("scenario=safety_uncor", *override.split())
    assert words in str(err.value) and "\n" not in str(err.value)


def test_the_shipped_set_is_the_tools_example():
    meta = pd.read_csv(EXAMPLE / "metadata.csv")
    assert len(meta) == 100 and (EXAMPLE.parent.parent / "LICENSE-em-pairing").is_file()
    first = pd.read_csv(gzip.open(EXAMPLE / "1.csv.gz"))
    assert list(first.columns) == list(trajectory_set.TRAJECTORY_COLUMNS) and len(first) == 183
