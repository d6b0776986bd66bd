"""The ``safety`` kind's config turned into the SI parameter objects of the models: the pairing of
encounters, the track limits, the intruders' TCAS II, the pilot or operator model, and the system
labels of the results; the schema is :mod:`config.safety.schema`, its checks :mod:`config.safety.checks`."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from config.resolvers.models import ra_logic_of, tcas_table_of
from config.safety.schema import OperatorConf, SafetyScenarioConf
from encounter_models import path_of, shipped, trajectory_folder
from models import units as u
from models.air.safety.alert_filter import AlertFilter
from models.air.safety.pairing import PairingParams, vrel_norm
from models.air.safety.pilot import AltitudeManoeuvre, OperatorModel, PilotModel
from models.air.safety.tracks import TrackLimits
from models.air.surveillance import altimetry
from models.air.tcas.intruder_response import IntruderTCAS


def operator_of(p: OperatorConf):

    return OperatorModel(
        level=int(p.level),
        coordination_below=int(p.coordination_below_level),
        initial_delay=(float(p.initial_delay_min_s), float(p.initial_delay_mean_s)),
        coordination_delay=(
            float(p.coordination_delay_min_s),
            float(p.coordination_delay_k),
            float(p.coordination_delay_theta_s),
        ),
        execution_delay=(float(p.execution_delay_min_s), float(p.execution_delay_mean_s)),
        update_min=tuple(float(v) for v in p.update_min_s),
        update_mean=tuple(float(v) for v in p.update_mean_s),
        p_follow_min=float(p.p_follow_min),
        max_relative_turn=p.max_relative_turn_deg * u.DEG,
        prob_turn=np.asarray(p.prob_turn, float),
        turn_gamma=(float(p.turn_k), p.turn_theta_deg * u.DEG, p.turn_offset_deg * u.DEG),
        turn_gamma_alt=(float(p.turn_k_alt), p.turn_theta_alt_deg * u.DEG, p.turn_offset_alt_deg * u.DEG),
        prob_left_turn=float(p.prob_left_turn),
        prob_descend=float(p.prob_descend),
        by_alert_level=bool(p.by_alert_level),
        alert_filter=None
        if p.alert_filter is None
        else AlertFilter(
            samples=int(p.alert_filter.samples),
            up=int(p.alert_filter.upgrade),
            down=int(p.alert_filter.downgrade),
            hold=int(p.alert_filter.hold_s),
        ),
        vs_margin=0.0 if p.vs_margin_fpm is None else p.vs_margin_fpm * u.FPM,
        dimensions=tuple(p.dimensions),
        heading_bin=p.heading_bin_deg * u.DEG,
        altitude=None
        if p.altitude is None
        else AltitudeManoeuvre(
            k=float(p.altitude.k),
            theta=p.altitude.theta_ft * u.FT,
            offset=p.altitude.offset_ft * u.FT,
            bin=p.altitude.bin_ft * u.FT,
            floor=p.altitude.floor_ft * u.FT,
            rate=p.altitude.rate_fpm * u.FPM,
        ),
        clear_s=float(p.clear_s),
        responds=bool(p.responds),
    )


def pairing_of(sc: SafetyScenarioConf):

    p, lim = sc.pairing, sc.track_limits
    edges = np.asarray(p.hmd.edges_ft, float) * u.FT
    top = lim.max_speed_kt * u.KT
    return PairingParams(
        tca=int(p.tca_s),
        max_hmd=p.hmd.max_ft * u.FT,
        hmd_edges=edges,
        hmd_density=np.asarray(p.hmd.proportions, float) / np.diff(edges),
        max_vmd=p.vmd.max_ft * u.FT,
        vmd_edges=np.asarray(p.vmd.edges_ft, float) * u.FT,
        vmd_proportions=np.asarray(p.vmd.proportions, float),
        h_min=p.min_start_vertical_ft * u.FT,
        r_min=p.min_start_horizontal_nmi * u.NMI,
        proposal=p.proposal,
        reject_placement_miss=bool(p.reject_placement_miss),
        flux_cap=float(
            vrel_norm(np.array([top]), np.array([top]), np.array([(lim.max_climb_fpm + lim.max_descent_fpm) * u.FPM]))[
                0
            ]
        ),
    )


def limits_of(sc: SafetyScenarioConf):

    lim = sc.track_limits
    return TrackLimits(
        max_bank=lim.max_bank_deg * u.DEG,
        max_accel=lim.max_accel_kt_s * u.KT,
        max_climb=lim.max_climb_fpm * u.FPM,
        max_descent=lim.max_descent_fpm * u.FPM,
        v_min=lim.min_speed_kt * u.KT,
        v_max=lim.max_speed_kt * u.KT,
    )


# the ownship's fields a null takes from the bands (solver.bands) and from the track limits, by name
OWN_FROM_BANDS = {name: name for name in ("turn_rate_deg_s", "vertical_accel_g", "horizontal_accel_mps2")}
OWN_FROM_TRACKS = {
    name: name for name in ("max_climb_fpm", "max_descent_fpm", "max_bank_deg", "min_speed_kt", "max_speed_kt")
}


def ownship_values(sc: SafetyScenarioConf, bands) -> dict:
    """The ownship's performance in the config's units, each null taken from the bands
    (``solver.bands``) or the track limits."""
    own = sc.ownship
    out = {}
    for name, src in OWN_FROM_BANDS.items():
        v = getattr(own, name)
        out[name] = getattr(bands, src) if v is None else v
    for name, src in OWN_FROM_TRACKS.items():
        v = getattr(own, name)
        out[name] = getattr(sc.track_limits, src) if v is None else v
    return out


def own_limits_of(sc: SafetyScenarioConf, bands) -> TrackLimits:
    """The ownship's dynamics (SI): its turn-rate limit, vertical acceleration, speed-change
    acceleration, climb / descent limits, bank limit and speed range."""
    v = ownship_values(sc, bands)
    return TrackLimits(
        max_bank=v["max_bank_deg"] * u.DEG,
        max_accel=float(v["horizontal_accel_mps2"]),
        max_climb=v["max_climb_fpm"] * u.FPM,
        max_descent=v["max_descent_fpm"] * u.FPM,
        v_min=v["min_speed_kt"] * u.KT,
        v_max=v["max_speed_kt"] * u.KT,
        max_turn_rate=v["turn_rate_deg_s"] * u.DEG,
        max_vs_accel=v["vertical_accel_g"] * u.G0,
    )


def ownship_label(own: dict, bands: dict) -> str:
    """The ``ownship`` of a metrics row from the composed ``scenario.ownship`` and ``solver.bands``
    (as dicts: a run's config or a job's resolved YAML): its name, the model its track is drawn from
    when not the intruders' (``male [male_uncor]``), and the fields flown apart from the bands' values."""
    apart = [
        f"{name}={own[name]:g}"
        for name, src in OWN_FROM_BANDS.items()
        if own.get(name) is not None and own[name] != bands[src]
    ]
    source = own.get("model") or own.get("trajectories")
    model = f" [{model_label(source)}]" if source is not None else ""
    return own["name"] + model + (f" (flown apart from its bands: {', '.join(apart)})" if apart else "")


def intruder_tcas_of(sc: SafetyScenarioConf):
    """The intruder's TCAS II (models.air.tcas.intruder_response.IntruderTCAS), or None when unequipped."""
    if sc.intruder_equipage.name != "tcas2":
        return None

    t = sc.intruder_equipage.tcas
    return IntruderTCAS(table=tcas_table_of(t), logic=ra_logic_of(t))


def system_label(solver_name: str, equipped: bool, responds: bool = True) -> str:
    """Which system a safety run measures, for its tables."""
    own = f"ownship DAA ({solver_name})" if responds else "unequipped ownship"
    return f"{own} against {'a TCAS II' if equipped else 'an unequipped'} intruder"


def pilot_of(p):

    if isinstance(p, OperatorConf):
        return operator_of(p)
    return PilotModel(
        delay=float(p.delay_s),
        level=int(p.level),
        clear_s=float(p.clear_s),
        dimension=p.dimension,
        margin=p.margin_deg * u.DEG,
        vs_margin=p.vs_margin_fpm * u.FPM,
    )


@dataclass(frozen=True)
class ModelSource:
    """Where one aircraft's tracks are drawn from: the model file, its layers' AGL edges (m) and the
    initial variables held (label -> 0-based bin)."""

    path: Path
    """the encounter-model file"""
    layers: np.ndarray
    """its altitude layers' AGL edges (m)"""
    fixed: dict
    """initial variables held at a bin: label -> 0-based bin"""


def _held(sc: SafetyScenarioConf, name: str) -> dict:
    """The initial variables held for an aircraft drawn from model ``name``: the scenario's geographic
    domain and airspace class for a manned model or a user's file, none for a UAS statistics model
    (MIT's pairing tool fixes none of those)."""
    m = shipped(name)
    if m is not None and not m.start:
        return {}
    return {lab: v - 1 for lab, v in (("G", sc.geographic_domain), ("A", sc.airspace_class)) if v is not None}


def _layers(name: str, given) -> np.ndarray:
    m = shipped(name)
    edges = m.layers_ft if given is None else given
    return np.asarray(edges, float) * u.FT


def intruder_source(sc: SafetyScenarioConf) -> ModelSource:
    """The intruders' model (``scenario.intruder_model``) and its layers."""
    name = sc.intruder_model
    return ModelSource(path_of(name), _layers(name, sc.altitude_layers_ft), _held(sc, name))


def own_source(sc: SafetyScenarioConf) -> ModelSource:
    """The ownship's model (``scenario.ownship.model``; null: the intruders')."""
    name = sc.ownship.model
    if name is None:
        return intruder_source(sc)
    return ModelSource(path_of(name), _layers(name, sc.ownship.altitude_layers_ft), _held(sc, name))


def own_trajectory_folder(sc: SafetyScenarioConf) -> Path | None:
    """The folder of the ownship's trajectory set (None: its track is drawn from a model or scripted)."""
    t = sc.ownship.trajectories
    return None if t is None else trajectory_folder(t)


def model_label(name: str) -> str:
    """A model's name in a metrics row: the shipped name, or a path's file name without suffixes."""
    return name if shipped(name) is not None else Path(name).name.split(".")[0]


def row_labels(sc: dict, solver: dict, surveillance: dict | None) -> dict:
    """What a metrics row was flown with, from the composed groups as dicts (a run's config or a job's
    resolved YAML): the ownship (:func:`ownship_label`), the intruders' encounter model, the model's
    conditioning, the pilot and the surveillance."""
    return {
        "ownship": ownship_label(sc["ownship"], solver["bands"]),
        "intruder_model": model_label(sc["intruder_model"]),
        "conditioning": sc["conditioning"],
        "pilot": solver["name"],
        "surveillance": (surveillance or {}).get("name", "perfect"),
    }


def altimetry_of(sc):
    """``scenario.altimetry`` as (table, own good, intruder good) for
    :func:`models.air.surveillance.altimetry.p_nmac` (None: not computed)."""
    a = sc.altimetry
    if a is None:
        return None
    return altimetry.icao_annex10(), a.own_transponder == "mode_s", a.intruder_transponder == "mode_s"
