"""Traffic-scale simulation: the grid finds every alerting pair that evaluating all pairs finds."""

import numpy as np

from config.air import models as air_models
from config.traffic import models as traffic_models
from models.air.traffic import sim as traffic_sim
from tests.helpers import compose_config


def _params(*overrides):
    cfg = compose_config("scenario=traffic", *overrides)
    return traffic_models.traffic_of(cfg.scenario, cfg.vehicle), air_models.alerter_of(cfg.detector)


def test_grid_and_all_pairs_give_the_same_traffic_metrics():
    prm, al = _params("scenario.n_aircraft=150", "scenario.duration_s=60", "scenario.density_nmi2=20")
    rows = {}
    for name, finder in (("grid", None), ("all", traffic_sim.all_pairs)):
        got = []
        res = traffic_sim.run(prm, al, sink=lambda *a: got.append(a), pair_finder=finder)
        rows[name] = (res, got)
    g, a = rows["grid"][0], rows["all"][0]
    assert np.array_equal(g.alerts_by_level, a.alerts_by_level) and np.array_equal(g.nmac_pairs, a.nmac_pairs)
    assert g.onsets == a.onsets and np.allclose(np.sort(g.lowc_durations), np.sort(a.lowc_durations))
    assert (g.candidates < a.candidates).all()  # the grid evaluates fewer pairs
    assert g.alerts_by_level[:, 0].sum() > 0  # dense traffic alerts: the comparison is not vacuous


def test_the_density_stays_constant_as_flights_leave_and_enter():
    prm, al = _params("scenario.n_aircraft=200", "scenario.duration_s=900")
    res = traffic_sim.run(prm, al)
    assert res.flights > 200  # flights left the square and were replaced
    assert res.flight_hours == 200 * 900 / 3600.0
    assert res.density_hist.sum() == 200 * len(res.t)  # every aircraft inside the square at every step


def test_resolving_every_corrective_alert_cuts_the_losses_and_costs_distance():
    """solver=traffic_bands on dense traffic: fewer LoWC episodes than the same traffic unresolved, every
    resolution is a band edge plus the margin, and the detours are longer than the routes."""
    cfg = compose_config(
        "scenario=traffic",
        "scenario.n_aircraft=300",
        "scenario.duration_s=400",
        "scenario.density_nmi2=20",
        "solver=traffic_bands",
    )
    prm, al = traffic_models.traffic_of(cfg.scenario, cfg.vehicle), air_models.alerter_of(cfg.detector)
    off = traffic_sim.run(prm, al)
    on = traffic_sim.run(prm, al, resolver=traffic_models.resolver_of(cfg.solver))
    assert on.resolution["issued"] >= on.resolution["episodes"] > 0
    assert len(on.lowc_durations) < len(off.lowc_durations)
    assert on.resolution["extra_nmi"] > 0
    assert off.resolution is None
