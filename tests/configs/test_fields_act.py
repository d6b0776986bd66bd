"""Every field of the safety kind acts or is refused, as a property of the config.

For each composed option set below, every leaf of ``scenario``, ``surveillance``, ``solver`` and
``detector`` is moved once, inside its range where it can be (numbers by a few per cent or by one,
booleans flipped, nulls set to a plausible value, choices to another choice), and the config is built
again: the move must either be refused with one line naming the field, or change the objects the
batch is built from (``chain.batch_params``, the pilot, the alerter, the bands, the model sources).
A field whose move is accepted and changes nothing fails the test: it would be an override without
effect.  Labels and the fields that act after the batch (the study's) are listed with where they act.
"""

from __future__ import annotations

import copy
import math
import pickle

import pytest
from omegaconf import OmegaConf
from omegaconf.errors import OmegaConfBaseException

from config.errors import UserError
from pipeline.compose import compose_raw
from pipeline.describe import to_schema

pytestmark = pytest.mark.slow

# option set -> (overrides, the subtrees moved: the whole config once, then what each option adds)
SETS = {
    "default": ([], ("scenario", "surveillance", "solver", "detector")),
    "adsb": (["surveillance=adsb"], ("surveillance",)),
    "adsb_sc228": (["surveillance=adsb_sc228"], ("surveillance",)),
    "radar": (["detector=do365b", "surveillance=radar"], ("surveillance",)),
    "radar_sc228": (["detector=do365b", "surveillance=radar_sc228"], ("surveillance",)),
    "active": (["surveillance=active"], ("surveillance",)),
    "active_sc228": (["surveillance=active_sc228"], ("surveillance",)),
    "sum": (["detector=do365b_sum", "surveillance=adsb"], ("detector",)),
    "pilot_bands": (["solver=pilot_bands"], ("solver",)),
    "pilot_degas_det": (["solver=pilot_degas_deterministic"], ("solver",)),
    "male": (["scenario/ownship=male"], ("scenario.ownship",)),
    "trajectory": (["scenario/ownship=trajectory"], ("scenario.ownship",)),
    "profile": (["scenario/own_profile=uas_small"], ("scenario.own_profile",)),
    "tcas_intruder": (["scenario/intruder_equipage=tcas2"], ("scenario.intruder_equipage",)),
    "altimetry": (["scenario/altimetry=icao_annex10"], ("scenario.altimetry",)),
}

# fields that name or describe, and fields that act after the batch is built (where they act)
ELSEWHERE = {
    "scenario.name": "a label",
    "scenario.title": "a label (the figures' titles)",
    "scenario.kind": "the scenario kind (a choice of schema)",
    "surveillance.name": "a label (the tables' surveillance column)",
    "solver.name": "a label, and the solver's choice of code",
    "solver.kind": "the solver kind (a choice of schema)",
    "detector.name": "a label",
    "scenario.own_profile.name": "a label",
    "scenario.ownship.name": "a label",
    "scenario.altimetry.name": "the table's name (one is shipped; another is refused)",
    "scenario.intruder_equipage.name": "the equipage's choice (its own option set)",
    "scenario.n_batches": "the sweep's batch list (experiment=safety_uncor)",
    "scenario.n_bootstrap": "the study's bootstrap resamples (stages.safety.metrics)",
    "surveillance.kind": "the sensor's kind (each shipped sensor is its own option set)",
    "detector.kind": "the detector kind (a choice of schema)",
}

# the detector's alerter table is DO-365's, declared once for every kind: the safety kind reads the
# row its sensor names (surveillance.alerter_index; each sensor's option set moves its own row) and of
# that row's levels the volume and the alerting times, not these (the air kind's)
LEVEL_FIELDS_ELSEWHERE = {
    "score": "the air kind's WCS of the level",
    "severity": "the level's label",
    "table1_late_s": "DO-365 Table 1 times of the air kind's alerting table",
    "table1_early_s": "the same",
}

# a choice's other values, for string fields (the first the config accepts that differs is the move;
# one it refuses is a refusal, which passes)
CHOICES = {
    "scenario.conditioning": ["first", "current"],
    "scenario.intruder_model": ["uncor_1200code_v1"],
    "scenario.pairing.proposal": ["nominal", "importance"],
    "scenario.altimetry.own_transponder": ["mode_c", "mode_s"],
    "scenario.altimetry.intruder_transponder": ["mode_s", "mode_c"],
    "scenario.ownship.model": ["hale_uncor", "male_uncor"],
    "scenario.ownship.trajectories": ["no_such_set"],
    "surveillance.altimetry_error": ["icao_annex10", None],
    "solver.dimensions": [["hdir"], ["hdir", "vs"]],
    "solver.dimension": ["vs", "hdir"],
    "solver.bands.corrective_region": ["NEAR", "MID"],
    "detector.neighbours.method": ["brute", "reach"],
}
# string fields by their last name
CHOICES_BY_NAME = {"region": ["NEAR", "FAR", "MID"], "severity": ["warning", "caution", "advisory"]}
LABELS_BY_NAME = ("name",)  # an alerter's or a level's name: a label

NULL_TRIES = (1.0, 0.5, 5.0, 1, True, [1.0])
NULL_VALUES = {"surveillance.min_range_ft": 4000.0}  # a value a null field is set to where 1 would be too small to see


def _sensed(surveillance) -> tuple:
    """What a sensor and its tracker make of a fixed set of intruders (not the objects themselves, which
    carry fields a kind may not read): reports, covariances and tracks, seed 0.  The intruders stand
    ahead, abeam, behind, close, far, above and below, and close in, so that every kind's coverage,
    sectors and errors are seen."""
    import numpy as np

    from models.air.surveillance.sensors import measure
    from models.air.surveillance.tracking import track

    if surveillance is None:
        return None
    sensor, tracker = surveillance
    nm, T = 1852.0, 90
    e10 = (np.sin(np.radians(10.25)), np.cos(np.radians(10.25)))
    where = [  # (east, north, up) m from the ownship at t = 0, and the closing speed (m/s) along north
        ((0, 3 * nm, 0), 40.0),
        ((0, 12 * nm, 0), 40.0),
        ((5 * nm, 0, 0), 0.0),
        ((0, -2 * nm, 0), -20.0),
        ((0, 1000.0, 0), 0.0),
        ((0, 5000.0, 900.0), 0.0),
        ((0, 5000.0, -1700.0), 0.0),
        ((3 * nm * e10[0], 3 * nm * e10[1], 0), 0.0),  # just outside a 10 deg nose sector
        ((0, 4000.0, 4000.0 * np.tan(np.radians(14.95))), 0.0),  # just inside 15 deg above
        ((9 * nm, 9 * nm, 300.0), 40.0),
        ((0, 1250.0, 0), 0.0),  # 4,100 ft
        ((0, 50.0, 1000.0), 0.0),  # 87 deg above
        ((0, 4000.0, 4000.0 * np.tan(np.radians(15.5))), 0.0),
        ((0, 4000.0, -4000.0 * np.tan(np.radians(14.5))), 0.0),
        ((3 * nm * np.sin(np.radians(112.5)), 3 * nm * np.cos(np.radians(112.5)), 0), 0.0),
        ((0, 22 * nm, 0), 160.0),  # closing through 22 - 14 NM
        ((0, 8 * nm, 0), 160.0),  # through 8 - 0.2 NM
    ]
    own = np.zeros((T, len(where), 6))
    own[..., 2], own[..., 4] = 1500.0, 60.0
    own[..., 1] = 60.0 * np.arange(T)[:, None]
    intr = own.copy()
    t = np.arange(T)[:, None]
    for k, (pos, closing) in enumerate(where):
        intr[:, k, :3] += np.asarray(pos, dtype=float)
        intr[:, k, 4] -= closing
        intr[:, k, 1] -= closing * t[:, 0]
    z, R = measure(sensor, own, intr, 1.0, np.random.default_rng(0))
    est, P, declared = track(tracker, z, R, 1.0)
    return tuple(np.nan_to_num(a, nan=-1.0).tobytes() for a in (z, R, est, P, declared))


def _built(cfg) -> bytes:
    """Everything a safety batch is built from, as bytes: its parameters (the sensor as what it
    senses), the pilot, the alerter, the bands and the model sources."""
    from dataclasses import replace

    from config.resolvers import models as resolver_models
    from config.safety import models as safety_models
    from stages.safety import chain

    sc = cfg.scenario
    prm = chain.batch_params(cfg)
    parts = (
        replace(prm, surveillance=None),
        _sensed(prm.surveillance),
        safety_models.pilot_of(cfg.solver),
        chain.alerter(cfg),
        resolver_models.bands_params_of(cfg.solver.bands) if getattr(cfg.solver, "bands", None) else None,
        safety_models.intruder_source(sc),
        safety_models.own_source(sc),
        chain.own_model_file(sc),
    )
    return pickle.dumps(parts)


def _leaves(node, prefix):
    items = node.items() if OmegaConf.is_dict(node) else enumerate(node)
    for key, value in items:
        path = f"{prefix}.{key}"
        if OmegaConf.is_dict(value) or (OmegaConf.is_list(value) and len(value) and OmegaConf.is_dict(value[0])):
            yield from _leaves(value, path)
        else:
            yield path, value


def _moves(path, value):
    """Candidate values for one field, in order; the first the config accepts is the move."""
    last = path.rsplit(".", 1)[-1]
    if path in CHOICES or last in CHOICES_BY_NAME:
        tries = CHOICES.get(path) or CHOICES_BY_NAME[last]
        plain = OmegaConf.to_container(value) if OmegaConf.is_list(value) else value
        return [c for c in tries if c != plain]
    if value is None:
        return [NULL_VALUES[path]] if path in NULL_VALUES else list(NULL_TRIES)
    if isinstance(value, bool):
        return [not value]
    if isinstance(value, int):
        return [value + 1, value - 1]
    if isinstance(value, float):
        if math.isinf(value):
            return [1e5 if value > 0 else -1e5]
        return [value * 1.05, value * 0.95] if value else [0.1, 1.0]
    if OmegaConf.is_list(value):
        items = list(value)
        if items and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in items):
            moved = copy.copy(items)
            moved[-1] = moved[-1] * 0.95 if moved[-1] else 0.1
            alt = copy.copy(items)
            alt[0] = alt[0] * 1.05 if alt[0] else 0.1
            return [moved, alt, items[:-1]]
        if items and all(OmegaConf.is_list(x) for x in items):  # a table: one inner cell moved
            table = [list(row) for row in items]
            table[-1][-1] = table[-1][-1] * 0.95 if table[-1][-1] else 0.05
            return [table]
        return []
    return []


def _idle_fields(overrides, groups):
    raw = compose_raw(["scenario=safety_uncor", *overrides])
    cfg0 = to_schema(raw)
    base = _built(cfg0)
    row = f"detector.alerters.{cfg0.surveillance.alerter_index - 1}."
    idle, untried = [], []
    for group in groups:
        node = OmegaConf.select(raw, group)
        if node is None:
            continue
        for path, value in _leaves(node, group):
            if path in ELSEWHERE or path.rsplit(".", 1)[-1] in LABELS_BY_NAME:
                continue
            if path.startswith("detector.alerters.") and (
                not path.startswith(row) or path.rsplit(".", 1)[-1] in LEVEL_FIELDS_ELSEWHERE
            ):
                continue
            moves = _moves(path, value)
            if not moves:
                untried.append(path)
                continue
            for move in moves:
                cfg = copy.deepcopy(raw)
                try:
                    OmegaConf.update(cfg, path, move, merge=False, force_add=False)
                except OmegaConfBaseException:
                    continue  # the field's type refuses it
                try:
                    built = _built(to_schema(cfg))
                except UserError as exc:
                    assert path.split(".")[-1] in str(exc) or "\n" not in str(exc), (path, str(exc))
                    continue  # refused: the next candidate, or none accepted
                if built == base:
                    idle.append(f"{path}: {value!r} -> {move!r} accepted and changes nothing")
                break
    return idle, untried


@pytest.mark.parametrize("name", list(SETS))
def test_every_field_acts_or_is_refused(name):
    """Each leaf of the option set moved once: refused with one line naming it, or a change in what the
    batch is built from (the sensor judged by what it senses); labels and study fields listed apart."""
    idle, untried = _idle_fields(*SETS[name])
    assert not untried, f"fields with no move (add a choice to CHOICES or a reason to ELSEWHERE): {untried}"
    assert not idle, "\n".join(idle)


def test_the_check_fails_on_a_field_that_changes_nothing(monkeypatch):
    """The property can fail: with the batch built blind to the sensor, every sensor field is idle."""
    from dataclasses import replace

    from stages.safety import chain

    real = chain.batch_params
    monkeypatch.setattr(chain, "batch_params", lambda cfg: replace(real(cfg), surveillance=None))
    idle, _ = _idle_fields(*SETS["adsb"])
    assert any(line.startswith("surveillance.nacp") for line in idle), idle
