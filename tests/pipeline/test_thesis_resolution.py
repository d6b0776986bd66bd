"""Thesis resolution search, recovery and cost (Tables 5, 7, 9, 11, 13) on the five cases, under the
DAIDALUS-faithful reading (every resolution at its band edge: experiment=thesis_daidalus); the shipped
reading (3 value steps beyond the edge) is checked by tests/pipeline/test_paper.py."""

import subprocess
import sys

import numpy as np
import pandas as pd
import pytest

from stages.air.score import COLUMNS  # the cost table's columns, defined once
from tests.conftest import ROOT
from tests.helpers import run_pipeline

pytestmark = pytest.mark.slow  # runs the pipeline (python run.py or in-process): not in the fast subset

FAITHFUL = "solver.manoeuvre.edge_margin_steps=0"  # as experiment=thesis_daidalus
CASES = {"case1_head_on": 5, "case2_acute": 7, "case3_obtuse": 9, "case4_climb": 11, "case5_descent": 13}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = {}
    for name in CASES:
        run_dir, manifest = run_pipeline(
            tmp_path_factory, name, f"scenario={name}", "solver=daidalus_bands", FAITHFUL, "plot.enabled=false"
        )
        out[name] = run_dir
    return out


def costs(runs, name):
    case = name.split("_")[0]
    return pd.read_csv(runs[name] / "tables" / f"thesis_table{CASES[name]:02d}_{case}_costs.csv")


@pytest.mark.parametrize("name", list(CASES))
def test_cost_tables(runs, name, dataframe_regression):
    t = costs(runs, name)
    assert list(t.columns) == COLUMNS
    assert t.chosen.sum() == 1
    # every component as defined: cost = rank + holding + wcs, rank = 0.1 x F_rank
    assert np.allclose(t.cost, t.cost_rank + t.cost_holding + t.cost_wcs)
    ranks = {
        "track_right": 0,
        "track_left": 1,
        "vs_up": 2,
        "vs_down": 3,
        "gs_down": 4,
        "gs_up": 5,
        "alt_up": 2,
        "alt_down": 3,
    }
    assert np.allclose(t.cost_rank, [0.1 * ranks[r] for r in t.resolution])
    dataframe_regression.check(t, default_tolerance=dict(rtol=1e-6, atol=1e-6))


def test_track_is_chosen_in_all_five_cases(runs):
    # thesis finding: horizontal (track) manoeuvres are the most efficient in every case
    for name in CASES:
        t = costs(runs, name)
        assert t[t.chosen].resolution.iloc[0].startswith("track"), name


def test_case4_altitude_resolution_keeps_preventive_alerts(runs):
    t = costs(runs, "case4_climb").set_index("resolution")
    alt = [r for r in t.index if r.startswith("alt")]
    assert alt
    for r in alt:
        assert t.loc[r, "n_preventive"] > 10 and t.loc[r, "n_lowc"] == 0
        assert t.loc[r, "cost"] > 5 * t.loc["track_right", "cost"]


def test_case1_returning_before_the_cpa_brings_alerts_back(runs):
    search = pd.read_csv(runs["case1_head_on"] / "tables" / "thesis_recovery_search_case1.csv")
    tr = search[search.resolution == "track_right"].set_index("return_offset_s")
    assert not tr.loc[0.0, "conflict"]  # returning at the CPA is safe
    assert tr.loc[-10.0, "conflict"] and tr.loc[-10.0, "max_wcs"] == 4  # 10 s earlier loses well clear
    assert list(tr.index[:3]) == [0.0, -5.0, -10.0]  # the search walks earlier in 5 s steps


def test_every_value_step_is_kept(runs):
    att = pd.read_csv(runs["case2_acute"] / "tables" / "thesis_resolution_attempts_case2.csv")
    t = costs(runs, "case2_acute").set_index("resolution")
    for name, g in att.groupby("resolution"):
        assert list(g.attempt) == list(range(len(g)))
        assert g.conflict.iloc[:-1].all()  # stepped only while the flight still conflicts
        assert g.value.iloc[-1] == pytest.approx(t.loc[name, "value"])
    steps = att[att.resolution == "gs_up"].value.diff().dropna()
    assert np.allclose(steps, 5.0)  # ground speed stepped by 5 kt


def test_a_conflicting_speed_resolution_carries_the_lowc_weight(runs):
    t = costs(runs, "case2_acute").set_index("resolution")
    gs = t.loc["gs_up"]
    assert gs.n_lowc > 0 and gs.cost > 1000 * t.loc["track_right", "cost"]


def _cli(tmp_path, *args):
    import os

    env = {**os.environ, "PIPELINE_CACHE_DIR": str(tmp_path / "cache")}
    return subprocess.run(
        [sys.executable, str(ROOT / "run.py"), *args],
        capture_output=True,
        text=True,
        cwd=tmp_path,
        env=env,
        timeout=600,
    )


def test_sweep_writes_a_summary_per_setting(tmp_path):
    sweep = tmp_path / "sweep"
    proc = _cli(
        tmp_path,
        "-m",
        "experiment=thesis_tables",
        "scenario=case2_acute",
        "cost.w_rank=0.05,0.2",
        "plot.enabled=false",
        f"hydra.sweep.dir={sweep}",
    )
    assert proc.returncode == 0, proc.stderr
    summary = pd.read_csv(sweep / "thesis_summary.csv")
    assert sorted(summary["cost.w_rank"].unique()) == [0.05, 0.2]
    chosen = summary[summary.chosen]
    assert len(chosen) == 2 and set(chosen.resolution) == {"track_right"}
    # the rank part scales with the weight
    left = summary[summary.resolution == "track_left"].set_index("cost.w_rank").cost_rank
    assert left[0.2] == pytest.approx(4 * left[0.05])


@pytest.mark.parametrize(
    "bad,words",
    [
        ("solver.step.track_deg=1,-2", ["solver.step.track_deg", "positive"]),
        ("cost.w_rank=0.1,heavy", ["cost.w_rank", "heavy"]),
    ],
)
@pytest.mark.parametrize(
    "where",
    [
        [],  # the project's sweeper checks every job as it composes it
        ["hydra/launcher=joblib"],  # ... while the launcher's workers start
        ["hydra/sweeper=basic"],
    ],
)  # Hydra's own sweeper: the callback checks
def test_bad_sweep_values_fail_before_any_job(tmp_path, bad, words, where):
    sweep = tmp_path / "sweep"
    proc = _cli(
        tmp_path, "-m", "experiment=thesis_tables", "scenario=case1_head_on", bad, f"hydra.sweep.dir={sweep}", *where
    )
    assert proc.returncode == 2
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: ")
    for w in words:
        assert w in lines[0]
    assert not any(sweep.glob("*/manifest.json"))
    if "hydra/sweeper=basic" not in where:
        assert not sweep.exists()  # checked before the sweep folder is made


def test_tcas_resolution_flies_the_ra_closed_loop_to_alim():
    from config import experiment
    from config.resolvers import models as resolver_models
    from models import units as u
    from stages.air import resolve
    from tests.helpers import air_inputs, air_run, compose_config

    cfg = compose_config("solver=tcas2")
    plan, perf, det_params = air_inputs(cfg)
    sim, det = air_run(cfg)
    solver = resolver_models.resolver_of(cfg.solver, experiment.bands_of(cfg))
    r = resolve.run(
        sim, det.wcs, plan, perf, det_params, solver, cfg.cost.conflict_wcs, resolver_models.recovery_of(cfg.recover)
    )
    (c,) = r.candidates
    assert c.name == "tcas_ra" and c.value == pytest.approx(1500.0)  # an initial climb or descend RA
    ctx = r.ctx
    assert ctx.t_cpa - ctx.t_alert == pytest.approx(35, abs=1.5)  # RA tau at SL 7 (33975 ft)
    fl, _ = resolve.fly(
        sim, plan, perf, ctx, ["ra"], [c.value_si], [ctx.t_cpa + 60], 60.0, det_params.alerter, resolver=solver.resolver
    )
    d = np.hypot(*(fl.states[:, 0, :2] - ctx.intruders[: len(fl.t), 0, :2]).T)
    k = int(np.nanargmin(d))
    assert abs(fl.states[k, 0, 2] - ctx.intruders[k, 0, 2]) >= 600 * u.FT  # ALIM at SL 7, met at the CPA
    vs = fl.states[:, 0, 5]
    assert vs[4] == pytest.approx(0.0, abs=1e-6)  # the pilot responds after 5 s


def _flown(*overrides):
    """The config, nominal run and resolve stage of Case 1 with ``overrides``."""
    from config import experiment
    from config.resolvers import models as resolver_models
    from stages.air import resolve
    from tests.helpers import air_inputs, air_run, compose_config

    cfg = compose_config("solver=daidalus_bands", FAITHFUL, *overrides)
    plan, perf, det_params = air_inputs(cfg)
    sim, det = air_run(cfg)
    solver = resolver_models.resolver_of(cfg.solver, experiment.bands_of(cfg))
    r = resolve.run(
        sim, det.wcs, plan, perf, det_params, solver, cfg.cost.conflict_wcs, resolver_models.recovery_of(cfg.recover)
    )
    return cfg, (sim, det, plan, perf, det_params, solver), r


def _resolve(*overrides):
    _, (sim, det, *_), r = _flown(*overrides)
    return r, det.wcs[:, sim.ownship], sim.traj.t


def test_the_unpublished_manoeuvre_choices_change_what_is_flown():
    base, wcs, t = _resolve()
    by = {c.name: c for c in base.candidates}
    assert base.ctx.t_alert == t[np.flatnonzero(wcs > 0)[0]] and base.ctx.pre_counts == (0, 0, 0, 0)
    late, _, _ = _resolve("solver.manoeuvre.pilot_delay_s=5")
    assert late.ctx.t_alert == base.ctx.t_alert + 5
    assert sum(late.ctx.pre_counts) == 5 and late.ctx.pre_counts == tuple(
        int((wcs[(t >= base.ctx.t_alert) & (t < base.ctx.t_alert + 5)] == s).sum()) for s in (1, 2, 3, 4)
    )
    corr, _, _ = _resolve("solver.manoeuvre.start=first_corrective")
    assert wcs[np.searchsorted(t, corr.ctx.t_alert)] >= 2
    wide, _, _ = _resolve("solver.manoeuvre.edge_margin_steps=3")
    w = {c.name: c for c in wide.candidates}
    # the first value flown is 3 steps (1 deg each) beyond the band edge the default flies first
    assert w["track_right"].attempts[0].value == pytest.approx((by["track_right"].attempts[0].value + 3) % 360)
    assert w["vs_up"].attempts[0].value == pytest.approx(by["vs_up"].attempts[0].value + 300)


def test_the_wcs_window_variants_score_the_same_flights(runs):
    v = pd.read_csv(runs["case4_climb"] / "results" / "cost_variants.csv")
    t = costs(runs, "case4_climb")
    base = v[(v.wcs_from == "manoeuvre") & (v.wcs_until == "end")].reset_index(drop=True)
    assert np.allclose(base.cost, t.cost) and list(base.chosen) == list(t.chosen)
    short = v[(v.wcs_from == "manoeuvre") & (v.wcs_until == "return")].reset_index(drop=True)
    counts = ["n_preventive", "n_corrective", "n_warning", "n_lowc"]
    assert (short[counts].values <= base[counts].values).all()  # a shorter window never counts more steps
    assert (short.cost_rank == base.cost_rank).all() and (short.cost_holding == base.cost_holding).all()


def test_holding_until_clear_never_returns_before_the_cpa():
    from config.resolvers import models as resolver_models
    from stages.air import recover

    out = {}
    for hold in ("until_return", "until_clear"):
        cfg, (sim, _, plan, perf, det_params, solver), r = _flown(f"recover.hold={hold}")
        out[hold] = {
            c.name: c
            for c in recover.run(
                sim, r, plan, perf, det_params, cfg.cost.conflict_wcs, resolver_models.recovery_of(cfg.recover), solver
            )
        }
    searched, held = out["until_return"], out["until_clear"]
    assert any(c.return_offset_s < 0 for c in searched.values())  # Case 1: the search returns early
    for name, c in held.items():
        assert all(off >= 0 for off, _, _ in c.tried) and c.return_offset_s >= 0
        if not searched[name].conflict and searched[name].return_offset_s <= 0:
            assert c.return_offset_s == 0  # the CPA return is conflict-free: held exactly until the CPA


def test_a_resolver_is_anything_that_proposes_manoeuvres():
    """The resolve stage flies what the solver's resolver proposes (models.air.resolution.resolvers.Resolver):
    an object of no project class -- a 30 deg right turn at the first alert -- is stepped and
    flown like the bands' resolutions, with no edit to the stage."""
    import dataclasses
    import math

    from config import experiment
    from config.resolvers import models as resolver_models
    from models.air.resolution.resolvers import Manoeuvre, Proposal
    from stages.air import resolve
    from tests.helpers import air_inputs, air_run, compose_config

    class TurnRight:
        name = "turn_right_30"

        def propose(self, enc):
            k = enc.k_alert
            vx, vy = enc.air_states[k, enc.ownship, 3:5]
            track = math.atan2(vx, vy) % (2 * math.pi)
            return Proposal(step=k, manoeuvres=(Manoeuvre("track_right", "track", 1, track + math.radians(30)),))

        def controller(self, intruders, t0, dt, n):
            return None

    cfg = compose_config("solver=daidalus_bands")
    plan, perf, det_params = air_inputs(cfg)
    sim, det = air_run(cfg)
    solver = dataclasses.replace(
        resolver_models.resolver_of(cfg.solver, experiment.bands_of(cfg)), resolver=TurnRight()
    )
    r = resolve.run(
        sim, det.wcs, plan, perf, det_params, solver, cfg.cost.conflict_wcs, resolver_models.recovery_of(cfg.recover)
    )
    (c,) = r.candidates
    own = sim.ownship
    vx, vy = sim.traj.air_relative(sim.traj.stacked())[r.ctx.k_alert - round(solver.pilot_delay), own, 3:5]
    first = math.degrees(math.atan2(vx, vy)) % 360 + 30 + solver.edge_margin_steps * cfg.solver.step.track_deg
    assert c.name == "track_right" and c.attempts[0].value == pytest.approx(first % 360, abs=1e-6)
    assert len(c.attempts) >= 1 and (c.conflict or not c.attempts[-1].conflict)
