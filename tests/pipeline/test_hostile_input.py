"""Hostile input: values and files that used to end in a wrong verdict, a hang, an out-of-memory or a
traceback, each now refused with one line naming the field (or run correctly).

Config cases stop at validation (in-process, fast); reader cases feed a small file to the reader;
the two run-level cases go through ``run.py`` for the exit status and the missing run dir.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from config.errors import UserError
from formats import daa, flights, imazu
from tests.conftest import SHARED
from tests.helpers import compose_config, run_cli

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

CONFIG_REFUSED = [
    # a wind at or above the TAS: the aircraft never reached their waypoints, the run reported WCS 0
    (["scenario=case5_descent", "scenario.wind.speed_kt=300"], ["scenario.wind.speed_kt", "240 kt"]),
    (
        ["scenario.wind.speed_kt=250", "scenario.aircraft.1.waypoints.0.tas_kt=250"],
        ["scenario.wind.speed_kt", "slower than every true airspeed", "aircraft[1].waypoints[0]"],
    ),
    (["scenario.aircraft.0.waypoints.0.tas_kt=1e300"], ["scenario.aircraft[0].waypoints[0].tas_kt", "airspeed"]),
    (["scenario.aircraft.0.waypoints.0.tas_kt=3000"], ["scenario.aircraft[0].waypoints[0].tas_kt", "airspeed"]),
    # sizes that were accepted and then ran out of memory or for days
    (["scenario.max_duration_s=1e9"], ["scenario.max_duration_s", "limits.memory_gib"]),
    (["scenario.duration_s=1e12"], ["scenario.duration_s", "limits.memory_gib"]),
    (["scenario=traffic", "scenario.duration_s=1e12"], ["scenario.duration_s", "limits.memory_gib"]),
    (["scenario=ship_head_on", "detector.clutter_density=1e3"], ["detector.clutter_density", "limits.memory_gib"]),
    (
        ["scenario=ship_head_on", "detector.validation.clutter_density=1e4"],
        ["detector.validation.clutter_density", "limits.memory_gib"],
    ),
    (
        ["experiment=groundrisk_daejeon", "scenario.monte_carlo.samples=1000000000000"],
        ["scenario.monte_carlo.samples", "limits.memory_gib"],
    ),
    (["experiment=groundrisk_daejeon", "scenario.cell_m=0.5"], ["scenario.cell_m", "1 to 5000 m"]),
    (["experiment=groundrisk_daejeon", "scenario.cell_m=1e6"], ["scenario.cell_m", "1 to 5000 m"]),
    (["limits.memory_gib=0"], ["limits.memory_gib"]),
    (["limits.memory_gib=nan"], ["limits.memory_gib", "finite"]),
    # values whose range was not checked, giving a wrong verdict
    (["scenario=traffic", "scenario.detect_every_s=1e9"], ["scenario.detect_every_s", "a tenth of duration_s"]),
    (
        ["scenario=traffic", "scenario.gs_min_kt=1000", "scenario.gs_max_kt=1200"],
        ["scenario.gs_min_kt", "a320 envelope"],
    ),
    (["experiment=groundrisk_daejeon", "scenario.building_shelter=5"], ["scenario.building_shelter", "[0, 1]"]),
    (["scenario=ship_head_on", "scenario.own.heading_deg=1e20"], ["scenario.own.heading_deg", "[0, 360] deg"]),
    (["scenario=ship_head_on", "scenario.targets.0.heading_deg=-90"], ["scenario.targets[0].heading_deg"]),
    (["scenario=ship_head_on", "scenario.own.speed_mps=1e6"], ["scenario.own.speed_mps", "ship speed"]),
    (["scenario=ship_head_on", "scenario.targets.0.x_m=1e300"], ["scenario.targets[0].x_m", "ship position"]),
    (["scenario=ship_random", "scenario.random.own_speed_mps=1e6"], ["scenario.random.own_speed_mps"]),
    # a sea own-ship waypoint equal to its start: was a TypeError in the chain
    (["scenario=ship_head_on", "scenario.own.waypoints.0.x_m=-150"], ["scenario.own.waypoints[0]", "away from"]),
    # safety fields that were accepted and changed nothing (every field acts or is refused)
    (
        ["scenario=safety_uncor", "surveillance=adsb", "surveillance.update_s=1.4"],
        ["surveillance.update_s", "whole number"],
    ),
    (
        ["scenario=safety_uncor", "surveillance=adsb", "surveillance.update_s=0.5"],
        ["surveillance.update_s", "whole number"],
    ),
    (
        ["scenario=safety_uncor", "detector=do365b", "surveillance=radar", "surveillance.latency_s=10"],
        ["surveillance.latency_s", "no such error"],
    ),
    (
        ["scenario=safety_uncor", "surveillance=active", "surveillance.latency_s=10"],
        ["surveillance.latency_s", "no such error"],
    ),
    (
        ["scenario=safety_uncor", "surveillance=adsb", "surveillance.range_sd_ft=-5"],
        ["surveillance.range_sd_ft", "no such error"],
    ),
    (
        ["scenario=safety_uncor", "surveillance=adsb", "surveillance.azimuth_sd_deg=1e9"],
        ["surveillance.azimuth_sd_deg"],
    ),
    (
        ["scenario=safety_uncor", "surveillance=adsb", "surveillance.elevation_sd_deg=-3"],
        ["surveillance.elevation_sd_deg"],
    ),
    (
        ["scenario=safety_uncor", "detector=do365b", "surveillance=radar", "surveillance.altitude_sd_ft=-100"],
        ["surveillance.altitude_sd_ft", "no such error"],
    ),
    (
        ["scenario=safety_uncor", "detector=do365b", "surveillance=radar", "surveillance.nacp=99"],
        ["surveillance.nacp", "no such error"],
    ),
    (["scenario=safety_uncor", "surveillance.nacp=7"], ["surveillance.nacp", "perfect surveillance has no sensor"]),
    (
        ["scenario=safety_uncor", "surveillance=adsb", "surveillance.tracker.coast_s=5.5"],
        ["surveillance.tracker.coast_s", "whole number"],
    ),
    (["scenario=safety_uncor", "detector.persistence_s=2"], ["detector.persistence_s", "null in the safety kind"]),
    (["scenario=safety_uncor", "detector.alerter_index=3"], ["detector.alerter_index", "null in the safety kind"]),
    (
        ["scenario=safety_uncor", "solver.bands.bands_persistence=true"],
        ["solver.bands.bands_persistence", "false in the safety kind"],
    ),
    (
        ["scenario=safety_uncor", "scenario/intruder_equipage=tcas2", "scenario.intruder_equipage.tcas.lookahead_s=30"],
        ["scenario.intruder_equipage.tcas.lookahead_s", "never reads it"],
    ),
    # a key below a group left null: was an AssertionError from OmegaConf
    (
        ["scenario=safety_uncor", "+scenario.own_profile.speed_kt=60"],
        ["scenario.own_profile.speed_kt", "parent is null"],
    ),
]


@pytest.mark.parametrize("overrides,words", CONFIG_REFUSED, ids=[" ".join(c[0])[-50:] for c in CONFIG_REFUSED])
def test_config_values_are_refused_with_one_line(overrides, words):
    with pytest.raises(UserError) as err:
        compose_config(*overrides)
    msg = str(err.value)
    assert "\n" not in msg
    for w in words:
        assert w in msg, (w, msg)


def test_the_shipped_defaults_pass_the_new_checks():
    for overrides in (
        [],
        ["scenario=case5_descent"],
        ["scenario=traffic"],
        ["scenario=ship_random"],
        ["scenario=imazu"],
        ["experiment=groundrisk_daejeon"],
        ["scenario=ship_overtaking"],
    ):
        compose_config(*overrides)


# --------------------------------------------------------------------------
# readers


PAIRS_HEAD = (
    "encounter_id,own_x_nmi,own_y_nmi,own_alt_ft,own_trk_deg,own_gs_kt,own_vs_fpm,"
    "intr_x_nmi,intr_y_nmi,intr_alt_ft,intr_trk_deg,intr_gs_kt,intr_vs_fpm\n"
)


@pytest.mark.parametrize(
    "row,words",
    [
        # the intruder 100 ft directly above, climbing at 1e20 fpm: detection said level 3, bands said NONE
        ("P0,0,0,10000,0,250,0,0,0,10100,0,250,1e20", ["row 2", "intr_vs_fpm", "vertical speed"]),
        ("P0,0,0,10000,0,250,-1e6,0,1,10100,0,250,0", ["own_vs_fpm"]),
        ("P0,0,0,1e9,0,250,0,0,1,10100,0,250,0", ["own_alt_ft", "altitude"]),
        ("P0,0,0,10000,0,3000,0,0,1,10100,0,250,0", ["own_gs_kt", "ground speed"]),
    ],
)
def test_pairs_csv_with_implausible_states_is_refused(tmp_path, row, words):
    path = tmp_path / "pairs.csv"
    path.write_text(PAIRS_HEAD + row + "\n")
    with pytest.raises(UserError) as err:
        daa.read_encounters(path)
    for w in words:
        assert w in str(err.value), (w, str(err.value))


def test_an_empty_pairs_csv_is_one_line(tmp_path):
    path = tmp_path / "empty.csv"
    path.write_text("")
    with pytest.raises(UserError, match="cannot read pairs CSV"):
        daa.read_encounters(path)


DAA_HEAD = "NAME, sx, sy, sz, vx, vy, vz, time\n[none], [nmi], [nmi], [ft], [knot], [knot], [fpm], [s]\n"


def _daa(tmp_path, body):
    path = tmp_path / "enc.daa"
    path.write_text(DAA_HEAD + body)
    return path


def test_daa_with_an_implausible_ownship_velocity_is_refused(tmp_path):
    path = _daa(tmp_path, "Own, 0, 0, 10000, 0, 1e300, 0, 0\nIntr, 0, 5, 10000, 0, -250, 0, 0\n")
    with pytest.raises(UserError) as err:
        daa.read_encounters(path)
    assert "data line 3" in str(err.value) and "ground speed" in str(err.value)


def test_daa_with_a_repeated_time_block_is_refused(tmp_path):
    block = "Own, 0, 0, 10000, 0, 250, 0, 1\nIntr, 0, 5, 10000, 0, -250, 0, 1\n"
    ok = _daa(tmp_path, block.replace(", 1\n", ", 0\n") + block)
    assert len(daa.read_encounters(ok)) == 2
    path = _daa(tmp_path, block + block)  # the ownship line of the copy used to become a co-located intruder
    with pytest.raises(UserError) as err:
        daa.read_encounters(path)
    assert "'Own' appears twice" in str(err.value) and "data line 5" in str(err.value)


def test_daa_whose_time_goes_back_is_refused(tmp_path):
    body = (
        "Own, 0, 0, 10000, 0, 250, 0, 2\nIntr, 0, 5, 10000, 0, -250, 0, 2\n"
        "Own, 0, 0, 10000, 0, 250, 0, 1\nIntr, 0, 5, 10000, 0, -250, 0, 1\n"
    )
    with pytest.raises(UserError, match="never decrease"):
        daa.read_encounters(_daa(tmp_path, body))


FLIGHTS_HEAD = "id,type,t_start_s,lat_deg,lon_deg,alt_ft,tas_kt\n"


@pytest.mark.parametrize(
    "body,words",
    [
        ("", ["no flight rows"]),
        (",a320,0,37.0,127.0,30000,450\n,a320,0,37.5,127.5,30000,450\n", ["line 2 column id", "empty"]),
    ],
)
def test_flights_csv_without_rows_or_ids_is_refused(tmp_path, body, words):
    path = tmp_path / "flights.csv"
    path.write_text(FLIGHTS_HEAD + body)
    with pytest.raises(UserError) as err:
        flights.read_flights(path)
    for w in words:
        assert w in str(err.value)


@pytest.mark.parametrize(
    "t_start,tas,words",
    [
        (0, 3000, ["A1 waypoint 1 tas_kt", "the a320 can fly"]),
        (0, 1e300, ["tas_kt", "the a320 can fly"]),
        (1e300, 450, ["A1 t_start_s", "within the run"]),
    ],
)
def test_flights_out_of_the_envelope_or_the_clock_are_refused(tmp_path, t_start, tas, words):
    from stages.traffic.flights import planned

    path = tmp_path / "flights.csv"
    path.write_text(
        FLIGHTS_HEAD + f"A1,a320,{t_start},37.0,127.0,30000,{tas}\nA1,a320,{t_start},37.5,127.5,30000,450\n"
        "B2,a320,0,37.5,127.0,30000,450\nB2,a320,0,37.0,127.5,30000,450\n"
    )
    with pytest.raises(UserError) as err:
        planned(path, math.radians(25), 0.5, 600.0)
    for w in words:
        assert w in str(err.value), (w, str(err.value))


def test_imazu_ship_far_away_is_refused(tmp_path):
    src = SHARED / "oracle" / "maritime" / "imazu" / "imazu_cases_1_11.csv"
    if not src.is_file():
        pytest.skip("shared/oracle not present beside the checkout")
    lines = src.read_text().splitlines()
    head = lines[0].split(",")
    row = next(k for k, ln in enumerate(lines) if ln.startswith("1,TS1,"))
    cells = lines[row].split(",")
    cells[head.index("x_north_nm")] = "1e300"
    lines[row] = ",".join(cells)
    bad = tmp_path / "imazu.csv"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(UserError, match="TS1 x_north_nm.*within 100 NM"):
        imazu.load_case(bad, 1, 25.0, 0.25)


# --------------------------------------------------------------------------
# whole runs


def test_an_open_ended_run_that_hits_its_time_limit_is_an_error_not_a_verdict(tmp_path):
    proc, out = run_cli(tmp_path, "scenario.max_duration_s=120", "plot.enabled=false")
    err = [ln for ln in proc.stderr.splitlines() if ln.startswith("error: ")]
    assert proc.returncode == 2 and len(err) == 1, proc.stderr[-1500:]
    assert "scenario.max_duration_s" in err[0] and "short of the last waypoint" in err[0]
    assert not out.exists()


def test_the_ground_grid_is_checked_against_the_budget_before_it_is_allocated(tmp_path, monkeypatch):
    from config import budget
    from config.ground import models as ground_models
    from stages.ground import detect

    monkeypatch.setenv("PIPELINE_CACHE_DIR", str(tmp_path / "c"))
    cfg = compose_config("experiment=groundrisk_daejeon", "scenario.cell_m=2", "limits.memory_gib=0.05")
    assert budget.ground_max_cells(cfg) == int(0.05 * 1024**3 / budget.GROUND_BYTES_PER_CELL)
    with pytest.raises(UserError, match=r"scenario.cell_m: got 2; .* grid, over the \d+ cells"):
        detect.exposure(ground_models.exposure_of(cfg.scenario, budget.ground_max_cells(cfg)))


def test_plausibility_limits_hold_every_oracle_state(oracle_dir):
    """The limits are far from real traffic: every DAIDALUS oracle encounter passes them."""
    for path in [*sorted((oracle_dir / "scenarios").glob("*.daa")), oracle_dir / "pairs_input.csv"]:
        enc = daa.read_encounters(path)
        assert len(enc) > 0 and np.isfinite(enc.own).all()


# --------------------------------------------------------------------------
# outputs


@pytest.mark.parametrize("kind", ["fifo", "char-device", "symlink", "folder"])
def test_an_output_that_is_not_a_regular_file_is_left_untouched(tmp_path, kind, capsys):
    """``--out`` onto a FIFO, a character device, a link or a folder: one line, exit 2, the node as it was
    (the atomic rename used to replace it by a Parquet file; as root, /dev/null itself)."""
    import os
    import stat

    from pipeline.encounters.cli import main

    if kind == "fifo":
        out = tmp_path / "pipe"
        os.mkfifo(out)
    elif kind == "char-device":
        out = Path("/dev/null")
    elif kind == "symlink":
        (tmp_path / "target.parquet").write_bytes(b"keep")
        out = tmp_path / "link.parquet"
        out.symlink_to(tmp_path / "target.parquet")
    else:
        out = tmp_path / "dir.parquet"
        out.mkdir()
    before = os.lstat(out)
    assert main(["sample", "uncor_1200code_v2p1", "--n", "3", "--seed", "1", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(out) in err[0], err
    after = os.lstat(out)
    assert stat.S_IFMT(after.st_mode) == stat.S_IFMT(before.st_mode) and after.st_ino == before.st_ino
    if kind == "symlink":
        assert (tmp_path / "target.parquet").read_bytes() == b"keep"


# --------------------------------------------------------------------------
# encounter-model files


def _model_text() -> str:
    import gzip

    from encounter_models import path_of

    src = Path(path_of("uncor_1200code_v2p1"))
    return gzip.decompress(src.read_bytes()).decode() if src.name.endswith(".gz") else src.read_text()


def _edited(text: str, section: str, edit) -> str:
    lines = text.splitlines()
    i = lines.index(f"# {section}")
    j = next((k for k in range(i + 1, len(lines)) if lines[k].startswith("# ")), len(lines))
    return "\n".join(lines[: i + 1] + edit(lines[i + 1 : j]) + lines[j:]) + "\n"


@pytest.mark.parametrize(
    "case,words",
    [
        ("repeated", ["labels_initial", "more than once"]),
        ("renamed", ["lacks L", "expected the variables"]),
        ("headers", ["empty", "expected its values"]),
        ("overflow", ["N_initial", "expected counts below"]),
    ],
)
def test_a_damaged_model_file_is_one_line_for_tracks(tmp_path, capsys, case, words):
    """Labels that repeat (tracks used to drop a column and fill G_bin with A's bins), a renamed label,
    a file of headers only, counts whose sums overflow: one line naming the file, exit 2, no output."""
    from pipeline.encounters.cli import main

    text = _model_text()
    if case == "repeated":
        text = _edited(text, "labels_initial", lambda b: [b[0].replace('"A"', '"G"', 1)])
    elif case == "renamed":
        text = _edited(text, "labels_initial", lambda b: [b[0].replace('"L"', '"Q"', 1)])
        text = _edited(text, "labels_transition", lambda b: [b[0].replace('"L"', '"Q"', 1)])
    elif case == "headers":
        text = "\n".join(ln for ln in text.splitlines() if ln.startswith("# ")) + "\n"
    else:
        text = _edited(text, "N_initial", lambda b: ["1e308 " + b[0].split(" ", 1)[1], *b[1:]])
    f = tmp_path / "model.txt"
    f.write_text(text)
    out = tmp_path / "tracks.parquet"
    assert main(["tracks", str(f), "--n", "3", "--seconds", "5", "--seed", "1", "--out", str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and str(f) in err[0], err
    for w in words:
        assert w in err[0], (w, err[0])
    assert not out.exists()


def test_a_yaml_alias_bomb_in_a_user_config_dir_is_refused_at_once(tmp_path):
    """Nine levels of ten aliases (10^9 nodes once expanded) in a user's ``--config-dir``: it took 3
    minutes of CPU, ignored the first Ctrl-C and printed an internal error at the second; now one line,
    exit 2, before Hydra reads it."""
    import subprocess
    import sys
    import time

    from tests.conftest import ROOT

    (tmp_path / "conf" / "scenario").mkdir(parents=True)
    lines = ['a0: &a0 ["x","x","x","x","x","x","x","x","x","x"]']
    lines += [f"a{i}: &a{i} [" + ",".join([f"*a{i - 1}"] * 10) + "]" for i in range(1, 9)]
    (tmp_path / "conf" / "scenario" / "bomb.yaml").write_text("\n".join(lines) + "\nname: bomb\n")
    t0 = time.perf_counter()
    cmd = [sys.executable, str(ROOT / "run.py"), "--config-dir", str(tmp_path / "conf"), "scenario=bomb"]
    proc = subprocess.run(cmd, capture_output=True, text=True, cwd=tmp_path, timeout=120)
    errors = [ln for ln in proc.stderr.splitlines() if ln.startswith("error:")]
    assert proc.returncode == 2 and len(errors) == 1 and "alias bomb" in errors[0], proc.stderr[-1500:]
    assert time.perf_counter() - t0 < 60
