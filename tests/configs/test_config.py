"""Composed configs: snapshots per scenario, and one-line errors for bad input."""

import pytest
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from config import experiment
from pipeline import app
from tests.conftest import ROOT
from tests.helpers import run_cli, run_cli_here

SCENARIOS = ["case1_head_on", "case2_acute", "case3_obtuse", "case4_climb", "case5_descent"]
experiment.register()


def composed(overrides=()):
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return compose("config", overrides=list(overrides))


# every shipped scenario of every kind, and every solver / detector option of the air kind
SNAPSHOTS = {
    **{name: [f"scenario={name}"] for name in SCENARIOS},
    "case1_daidalus_bands": ["solver=daidalus_bands"],
    "case1_tcas2": ["solver=tcas2"],
    "case1_ca": ["detector=ca"],
    "ship_head_on": ["scenario=ship_head_on"],
    "ship_crossing": ["scenario=ship_crossing"],
    "ship_overtaking": ["scenario=ship_overtaking"],
    "imazu": ["scenario=imazu"],
    "groundrisk_daejeon": ["experiment=groundrisk_daejeon"],
    "safety_uncor": ["scenario=safety_uncor"],
    "safety_degas_deterministic": ["scenario=safety_uncor", "solver=pilot_degas_deterministic"],
    "safety_pilot_bands": ["scenario=safety_uncor", "solver=pilot_bands"],
    "safety_tcas_intruder": ["scenario=safety_uncor", "scenario/intruder_equipage=tcas2"],
}


@pytest.mark.parametrize("name", SNAPSHOTS)
def test_composed_config_snapshot(name, data_regression):
    """The whole typed, validated config of each shipped composition: any changed value shows here."""
    built = app.to_schema(composed(SNAPSHOTS[name]))
    data = OmegaConf.to_container(OmegaConf.structured(built), resolve=True, enum_to_str=True)
    data_regression.check(data)


@pytest.mark.parametrize(
    "overrides,check",
    [
        (["scenario=ship_head_on", "solver.horizon=30"], lambda c: c.solver.horizon == 30),
        (["scenario=ship_head_on", "vehicle.tau_r_max_nm=5e6"], lambda c: c.vehicle.tau_r_max_nm == 5e6),
        (
            ["experiment=groundrisk_daejeon", "solver.time_weight_per_s=3e-10"],
            lambda c: c.solver.time_weight_per_s == 3e-10,
        ),
        (["scenario=ship_head_on"], lambda c: c.cost is None and c.bands is None and c.recover is None),
        (["solver=daidalus_bands", "solver.kinematic=false"], lambda c: c.bands is None and not c.solver.kinematic),
    ],
)
def test_kind_groups_are_chosen_while_composing(overrides, check):
    """A scenario kind selects its groups inside Hydra's composition, so the kind's fields take overrides."""
    assert check(app.to_schema(composed(overrides)))


@pytest.mark.parametrize("name", SCENARIOS)
def test_scenarios_hold_the_thesis_waypoints(name):
    """Spot values from docs/models.md A8 (Tables 4-12), transcribed independently of the YAML."""
    spec = {
        "case1_head_on": [
            ("OWN", 0, 36.62521, 128.3375, 33975, 306, 392),
            ("INT", 3, 36.62521, 128.3375, 33975, 126, 392),
        ],
        "case2_acute": [("OWN", 1, 37.25893, 129.0416, 25000, 45, 255), ("INT", 0, 36.12763, 128.1057, 25000, 0, 240)],
        "case3_obtuse": [
            ("OWN", 0, 36.358989, 127.4211, 25000, 45, 270),
            ("INT", 1, 37.20762, 127.292, 25000, 315, 240),
        ],
        "case4_climb": [
            ("INT", 0, 36.54889, 129.1865, 18000, 315, 240),
            ("INT", 2, 37.20762, 127.292, 30000, 315, 240),
        ],
        "case5_descent": [
            ("INT", 0, 36.54889, 129.1865, 30000, 315, 240),
            ("INT", 1, 36.85774, 128.3114, 25000, 315, 240),
        ],
    }[name]
    sc = app.to_schema(composed([f"scenario={name}"])).scenario
    by_id = {a.id: a for a in sc.aircraft}
    for ac, k, lat, lon, alt, trk, tas in spec:
        wp = by_id[ac].waypoints[k]
        assert (wp.lat_deg, wp.lon_deg, wp.alt_ft, wp.track_deg, wp.tas_kt) == (lat, lon, alt, trk, tas)


BAD = [
    (["scenario=case9_nowhere"], ["scenario=case9_nowhere", "case1_head_on"]),
    (["+scenario.foo=1"], ["scenario.foo", "unknown key", "aircraft"]),
    (["scenario.foo=1"], ["scenario.foo"]),
    (["--config-dir", "{user_conf}", "scenario=typo"], ["scenario.aircrafts", "unknown key", "aircraft"]),
    (["scenario.dt_s=fast"], ["scenario.dt_s", "fast"]),
    (["scenario.aircraft.0.waypoints.0.lat_deg=95"], ["scenario.aircraft[0].waypoints[0].lat_deg", "[-90, 90]"]),
    (["scenario.aircraft.1.waypoints.0.tas_kt=-250"], ["scenario.aircraft[1].waypoints[0].tas_kt", "positive"]),
    (
        [
            "scenario=case2_acute",
            "scenario.aircraft.1.waypoints=[{lat_deg:36.1,lon_deg:128.1,alt_ft:25000,track_deg:0,tas_kt:240}]",
        ],
        ["scenario.aircraft[1].waypoints", "at least two waypoints"],
    ),
    (["vehicle.openap_type=x999"], ["vehicle.openap_type", "x999", "b788"]),
    (["detector.neighbours.method=quadtree"], ["detector.neighbours.method", "quadtree", "reach"]),
    (["solver=tcas2", "solver.levels.2.alt_max_ft=500"], ["solver.levels[2].alt_max_ft", "greater than"]),
    (["solver=tcas2", "solver.ra.rate_fpm=fast"], ["solver.ra.rate_fpm", "fast"]),
    (["solver=daidalus_bands", "solver.step_hdir_deg=-1"], ["solver.step_hdir_deg", "positive"]),
    (["solver=daidalus_bands", "+solver.bank_deg=25"], ["solver.bank_deg", "unknown key"]),
    (["solver=daidalus_bands", "solver.corrective_region=RED"], ["solver.corrective_region", "NEAR, MID, FAR"]),
    (["solver=daidalus_bands", "detector=ca"], ["solver", "detector=do365"]),
    (["solver=daidalus_bands", "recover.step_s=0"], ["recover.step_s", "positive"]),
    (["cost.w_rank=-1"], ["cost.w_rank", ">= 0"]),
    (["scenario=traffic", "scenario.n_aircraft=1"], ["scenario.n_aircraft", "[2, 200000]"]),
    (["scenario=traffic", "vehicle.types=[zz99]"], ["vehicle.types[0]", "OpenAP"]),
    (["scenario=traffic", "scenario.detect_every_s=0.5"], ["scenario.detect_every_s", "dt_s"]),
    (["scenario=traffic", "vehicle=b788"], ["vehicle", "'traffic'"]),
    (["scenario=traffic", "detector=ca"], ["detector", "DWC"]),
    (["scenario.wind.speed_kt=-5"], ["scenario.wind.speed_kt", "[0, 300] kt"]),
    (["scenario.wind.from_deg=400"], ["scenario.wind.from_deg", "[0, 360] deg"]),
    (["solver=daidalus_bands", "solver.persistence_preferred_hs_kt=-1"], ["solver.persistence_preferred_hs_kt"]),
    # a field of another kind is an error naming the field and the composed kind
    (["scenario=ship_head_on", "vehicle.max_bank_deg=30"], ["vehicle.max_bank_deg", "unknown key", "'sea'"]),
    (["scenario=ship_head_on", "+vehicle.draft_m=3"], ["vehicle.draft_m", "unknown key", "'sea'"]),
    (["scenario=ship_head_on", "+solver.foo=1"], ["solver.foo", "unknown key"]),
    (["experiment=groundrisk_daejeon", "detector.lookahead_s=-5"], ["detector"]),
    (["scenario=ship_head_on", "cost.w_rank=0.2"], ["cost"]),
    (["scenario=ship_head_on", "vehicle=b788"], ["vehicle", "'sea'"]),
    (["detector=null"], ["detector=null", "~detector"]),  # Hydra's ValueError, not a traceback
    (["scenario=traffic", "surveillance=adsb"], ["surveillance", "'traffic'"]),  # not flown there: refused
    (["surveillance=radar"], ["surveillance.alerter_index", "do365b"]),  # radar-only: the non-cooperative alerter
    # a seed past 32 bits used to run the whole job, then overflow the results' int64 seed column
    (["seed=18446744073709551616"], ["seed", "<= 4294967295"]),
    (["experiment=safety_uncor", "scenario.seed=18446744073709551616"], ["scenario.seed", "<= 4294967295"]),
]


@pytest.mark.parametrize("overrides,words", BAD, ids=[b[0][-1][:40] for b in BAD])
def test_bad_input_gives_one_clear_line(tmp_path, overrides, words):
    user_conf = tmp_path / "user_conf" / "scenario"
    user_conf.mkdir(parents=True)
    (user_conf / "typo.yaml").write_text("name: typo\naircrafts: []\n")
    overrides = [o.replace("{user_conf}", str(user_conf.parent)) for o in overrides]
    proc, out = run_cli_here(tmp_path, *overrides)
    assert proc.returncode != 0
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith("error: ")
    for w in words:
        assert w in lines[0], (w, lines[0])
    assert "Traceback" not in proc.stderr
    assert not (out / "manifest.json").exists()
    assert not out.exists()  # nothing left behind that looks like a run


def test_the_in_process_command_line_answers_as_the_process_does(tmp_path):
    """run_cli_here (the cases above) against run.py in a process of its own: the same exit status and
    the same one line, for a refused value and for a wrong key."""
    for k, bad in enumerate(("plot.dpi=0", "+scenario.nope=1")):
        (tmp_path / f"p{k}").mkdir()
        (tmp_path / f"h{k}").mkdir()
        proc, _ = run_cli(tmp_path / f"p{k}", bad)
        here, _ = run_cli_here(tmp_path / f"h{k}", bad)
        assert proc.returncode == here.returncode == 2
        assert proc.stderr == here.stderr and proc.stderr.startswith("error: ")


@pytest.mark.parametrize("group", ["detector", "bands", "tcas"])
def test_one_group_builds_as_the_whole_config(group):
    """The replay's groups, built alone, equal the whole composed config's."""
    from config import experiment
    from pipeline.compose import compose_raw, project_config

    assert experiment.build_group(compose_raw(), group) == getattr(project_config(), group)
