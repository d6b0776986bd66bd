"""Range checks of the ``safety`` kind (:mod:`config.safety.schema`): the pairing proposals, the
track limits, the ownship profile, the intruders' equipage, the pilot and the operator model."""

from __future__ import annotations

import numpy as np

from config.checks import expect as _check
from config.checks import non_negative as _nonneg
from config.checks import positive as _pos
from config.resolvers.checks import PERSISTENCE_FIELDS, validate_bands, validate_tcas
from config.safety.models import ownship_values
from config.safety.schema import (
    CONDITIONING,
    DIMENSIONS,
    EQUIPAGE,
    OPERATOR_DIMENSIONS,
    PROPOSALS,
    OperatorConf,
    ProposalConf,
    SafetyScenarioConf,
)
from config.surveillance.schema import ALTIMETRY_MODELS
from encounter_models import MODELS, TRAJECTORY_SETS, path_of, shipped, trajectory_folder
from models import units as u
from models.air.flight.pointmass import max_turn_rate
from models.air.surveillance.altimetry import TRANSPONDERS


def _proposal(p: ProposalConf, prefix: str):
    _pos(f"{prefix}.max_ft", p.max_ft)
    e, d = np.asarray(p.edges_ft, float), np.asarray(p.proportions, float)
    _check(
        len(e) >= 2 and np.all(np.diff(e) > 0), f"{prefix}.edges_ft", p.edges_ft, "at least two increasing bin edges"
    )
    _check(
        np.isclose(e[0], -p.max_ft) and np.isclose(e[-1], p.max_ft),
        f"{prefix}.edges_ft",
        p.edges_ft,
        f"edges from -max_ft to max_ft ({-p.max_ft:g} to {p.max_ft:g})",
    )
    _check(
        len(d) == len(e) - 1 and np.all(np.isfinite(d)) and np.all(d > 0),
        f"{prefix}.proportions",
        p.proportions,
        f"{len(e) - 1} positive proportions (one per bin; a zero would leave part of the nominal range unsampled)",
    )


OWNSHIP_RANGES = {  # the performance an ownship can have (a limit of 0 cannot fly its own bands)
    "turn_rate_deg_s": (30.0, "deg/s"),
    "vertical_accel_g": (4.0, "g"),
    "horizontal_accel_mps2": (20.0, "m/s^2"),
    "max_climb_fpm": (10000.0, "ft/min"),
    "max_descent_fpm": (10000.0, "ft/min"),
    "max_bank_deg": (80.0, "deg"),
    "min_speed_kt": (1000.0, "kt"),
    "max_speed_kt": (2000.0, "kt"),
}


def _model(field: str, name, layers, layers_field: str) -> np.ndarray:
    """One aircraft's encounter model (a shipped name or an existing file) and its layers (null: the
    shipped model's own; a shipped model's count of layers): the layers' AGL edges in ft.  What only
    the file can tell (a path's layer count, the variables held) is checked when the batch reads it
    (``stages.safety.chain.check_models``), before anything is written."""
    _check(
        isinstance(name, str) and (shipped(name) is not None or path_of(name).is_file()),
        field,
        name,
        "a shipped encounter model (" + ", ".join(MODELS) + ") or a parameter file's path",
    )
    m = shipped(name)
    if layers is None:
        _check(m is not None, layers_field, None, f"the AGL layer edges of {name}'s L (not a shipped model)")
        layers = m.layers_ft
    lay = np.asarray(layers, float)
    count = f"{len(m.layers_ft)} " if m is not None else ""
    _check(
        (m is None or len(lay) == len(m.layers_ft))
        and len(lay) >= 2
        and np.all(np.isfinite(lay))
        and np.all(np.diff(lay) > 0)
        and lay[0] >= 0
        and lay[-1] <= 60_000,
        layers_field,
        layers,
        f"{count}increasing edges in [0, 60000] ft AGL (one layer per bin of {name}'s L), or null",
    )
    return lay


def validate_models(sc: SafetyScenarioConf) -> np.ndarray:
    """Both aircraft's encounter models and layers; the ownship's altitude-layer edges (ft)."""
    for field in ("geographic_domain", "airspace_class"):
        v = getattr(sc, field)
        _check(v is None or (isinstance(v, int) and 1 <= v <= 9), f"scenario.{field}", v, "null or a 1-based category")
    lay = _model("scenario.intruder_model", sc.intruder_model, sc.altitude_layers_ft, "scenario.altitude_layers_ft")
    own = sc.ownship
    _check(
        own.trajectories is not None or not own.sample_by_duration,
        "scenario.ownship.sample_by_duration",
        own.sample_by_duration,
        "false without trajectories (scenario.ownship.trajectories)",
    )
    if own.trajectories is not None:
        _check(
            own.model is None and own.altitude_layers_ft is None,
            "scenario.ownship.model" if own.model is not None else "scenario.ownship.altitude_layers_ft",
            own.model if own.model is not None else own.altitude_layers_ft,
            "null with trajectories (the ownship's tracks are cut from them)",
        )
        _check(
            sc.own_profile is None,
            "scenario.ownship.trajectories",
            own.trajectories,
            "null with an own_profile (the profile is the ownship's track)",
        )
        folder = trajectory_folder(own.trajectories)
        _check(
            isinstance(own.trajectories, str) and (folder / "metadata.csv").is_file(),
            "scenario.ownship.trajectories",
            own.trajectories,
            "a shipped trajectory set ("
            + ", ".join(TRAJECTORY_SETS)
            + ") or a folder with metadata.csv (em-pairing format)",
        )
        return lay
    if own.model is None:
        _check(
            own.altitude_layers_ft is None,
            "scenario.ownship.altitude_layers_ft",
            own.altitude_layers_ft,
            "null without a model of its own (scenario.ownship.model: the ownship flies the intruders' layers)",
        )
        return lay
    _check(
        sc.own_profile is None,
        "scenario.ownship.model",
        own.model,
        "null with an own_profile (the profile is the ownship's track; scenario/own_profile=null draws it from a model)",
    )
    return _model("scenario.ownship.model", own.model, own.altitude_layers_ft, "scenario.ownship.altitude_layers_ft")


def validate_ownship(sc: SafetyScenarioConf, bands=None) -> None:
    """Each performance value the ownship sets: positive and within what an aircraft flies; its speed
    range not empty; and, where its speed is declared (``own_profile.speed_kt``,
    ``ownship.max_speed_kt``), a bank that turns at the bands' rate at it (``solver.bands``)."""
    for name, (top, unit) in OWNSHIP_RANGES.items():
        v = getattr(sc.ownship, name)
        if v is not None:
            _check(
                0 < v <= top,
                f"scenario.ownship.{name}",
                v,
                f"a value in (0, {top:g}] {unit} (null: the bands' or the track limits' value)",
            )
    if bands is None:
        return
    v = ownship_values(sc, bands)
    _check(
        v["min_speed_kt"] < v["max_speed_kt"],
        "scenario.ownship.max_speed_kt",
        v["max_speed_kt"],
        f"above its min_speed_kt={v['min_speed_kt']:g} kt",
    )
    declared = [("scenario.own_profile.speed_kt", sc.own_profile.speed_kt)] if sc.own_profile is not None else []
    if sc.ownship.max_speed_kt is not None:
        declared.append(("scenario.ownship.max_speed_kt", sc.ownship.max_speed_kt))
    for field, kt in declared:
        rate = np.degrees(float(max_turn_rate(np.float64(kt * u.KT), v["max_bank_deg"] * u.DEG)))
        _check(
            rate >= v["turn_rate_deg_s"] - 1e-9,
            field,
            kt,
            f"a speed at which its {v['max_bank_deg']:g} deg bank turns at the bands' {v['turn_rate_deg_s']:g} deg/s "
            f"(it gives {rate:.2f} deg/s; raise scenario.ownship.max_bank_deg)",
        )


def validate(sc: SafetyScenarioConf, bands=None) -> None:
    """The scenario's ranges, its models and its ownship (against the pilot's ``solver.bands`` when given)."""
    validate_ownship(sc, bands)
    _check(1 <= sc.n_encounters <= 1_000_000, "scenario.n_encounters", sc.n_encounters, "1 to 1000000 per batch")
    _check(1 <= sc.n_batches <= 100_000, "scenario.n_batches", sc.n_batches, "1 to 100000 batches")
    _check(0 <= sc.batch < sc.n_batches, "scenario.batch", sc.batch, f"a batch index in [0, n_batches={sc.n_batches})")
    _check(20 <= sc.duration_s <= 3600, "scenario.duration_s", sc.duration_s, "a track length of 20 to 3600 s")
    _nonneg("scenario.dirichlet_alpha", sc.dirichlet_alpha)
    _check(
        sc.conditioning in CONDITIONING, "scenario.conditioning", sc.conditioning, "one of " + ", ".join(CONDITIONING)
    )
    lay = validate_models(sc)
    p = sc.pairing
    _check(
        10 <= p.tca_s < sc.duration_s - 5,
        "scenario.pairing.tca_s",
        p.tca_s,
        f"a TCA at least 10 s after the start and 5 s before the end (duration_s={sc.duration_s})",
    )
    _check(p.proposal in PROPOSALS, "scenario.pairing.proposal", p.proposal, "one of " + ", ".join(PROPOSALS))
    _proposal(p.hmd, "scenario.pairing.hmd")
    _proposal(p.vmd, "scenario.pairing.vmd")
    _check(p.hmd.max_ft <= 10 * 6076.12, "scenario.pairing.hmd.max_ft", p.hmd.max_ft, "an HMD of at most 10 NM")
    _check(p.vmd.max_ft <= 10_000, "scenario.pairing.vmd.max_ft", p.vmd.max_ft, "a VMD of at most 10000 ft")
    _check(
        0 <= p.min_start_vertical_ft <= 5000,
        "scenario.pairing.min_start_vertical_ft",
        p.min_start_vertical_ft,
        "0 to 5000 ft",
    )
    _check(
        0 <= p.min_start_horizontal_nmi <= 10,
        "scenario.pairing.min_start_horizontal_nmi",
        p.min_start_horizontal_nmi,
        "0 to 10 NM (a larger start separation leaves no encounter that meets at the TCA)",
    )
    _check(100 <= p.chunk <= 100_000, "scenario.pairing.chunk", p.chunk, "100 to 100000 candidate pairs")
    _check(
        1 <= p.max_candidates_per_encounter <= 10_000,
        "scenario.pairing.max_candidates_per_encounter",
        p.max_candidates_per_encounter,
        "1 to 10000",
    )
    lim = sc.track_limits
    _check(0 < lim.max_bank_deg < 80, "scenario.track_limits.max_bank_deg", lim.max_bank_deg, "a bank in (0, 80) deg")
    for name, top in (
        ("max_accel_kt_s", 20),
        ("max_climb_fpm", 20_000),
        ("max_descent_fpm", 20_000),
        ("min_speed_kt", 1000),
    ):
        v = getattr(lim, name)
        _check(0 < v <= top, f"scenario.track_limits.{name}", v, f"a value in (0, {top}]")
    _check(
        lim.min_speed_kt < lim.max_speed_kt <= 2000,
        "scenario.track_limits.max_speed_kt",
        lim.max_speed_kt,
        f"above min_speed_kt={lim.min_speed_kt:g} and at most 2000 kt",
    )
    if sc.own_profile is not None:
        o = sc.own_profile
        _check(
            lim.min_speed_kt <= o.speed_kt <= lim.max_speed_kt,
            "scenario.own_profile.speed_kt",
            o.speed_kt,
            f"a speed inside the track limits [{lim.min_speed_kt:g}, {lim.max_speed_kt:g}] kt",
        )
        _check(
            -lim.max_descent_fpm <= o.vs_fpm <= lim.max_climb_fpm,
            "scenario.own_profile.vs_fpm",
            o.vs_fpm,
            f"a vertical rate inside [-{lim.max_descent_fpm:g}, {lim.max_climb_fpm:g}] ft/min",
        )
        _check(
            lay[0] <= o.alt_ft <= lay[-1],
            "scenario.own_profile.alt_ft",
            o.alt_ft,
            f"an altitude inside the layers [{lay[0]:g}, {lay[-1]:g}] ft",
        )
    eq = sc.intruder_equipage
    _check(eq.name in EQUIPAGE, "scenario.intruder_equipage.name", eq.name, "one of " + ", ".join(EQUIPAGE))
    _check(
        (eq.tcas is not None) == (eq.name == "tcas2"),
        "scenario.intruder_equipage.tcas",
        "a TCAS table" if eq.tcas is not None else None,
        "the TCAS table with tcas2 only (scenario/intruder_equipage=tcas2)",
    )
    if eq.tcas is not None:
        validate_tcas(eq.tcas, prefix="scenario.intruder_equipage.tcas", intruder=True)
    if sc.altimetry is not None:
        _check(
            sc.altimetry.name in ALTIMETRY_MODELS,
            "scenario.altimetry.name",
            sc.altimetry.name,
            "one of " + ", ".join(ALTIMETRY_MODELS),
        )
        for who in ("own_transponder", "intruder_transponder"):
            v = getattr(sc.altimetry, who)
            _check(v in TRANSPONDERS, f"scenario.altimetry.{who}", v, "one of " + ", ".join(TRANSPONDERS))
    _check(0 < sc.nmac_horizontal_ft <= 5000, "scenario.nmac_horizontal_ft", sc.nmac_horizontal_ft, "(0, 5000] ft")
    _check(0 < sc.nmac_vertical_ft <= 2000, "scenario.nmac_vertical_ft", sc.nmac_vertical_ft, "(0, 2000] ft")
    _check(100 <= sc.n_bootstrap <= 100_000, "scenario.n_bootstrap", sc.n_bootstrap, "100 to 100000 resamples")


def validate_pilot(p, prefix: str = "solver") -> None:

    if isinstance(p, OperatorConf):
        return validate_operator(p, prefix)
    _check(p.kind == "pilot_bands", f"{prefix}.kind", p.kind, "pilot_bands")
    _nonneg(f"{prefix}.delay_s", p.delay_s)
    _check(p.delay_s <= 120, f"{prefix}.delay_s", p.delay_s, "a delay of at most 120 s")
    _check(p.level in (1, 2, 3), f"{prefix}.level", p.level, "an alert level 1, 2 or 3")
    _nonneg(f"{prefix}.clear_s", p.clear_s)
    _check(0 <= p.margin_deg <= 30, f"{prefix}.margin_deg", p.margin_deg, "a margin in [0, 30] deg")
    _check(0 <= p.vs_margin_fpm <= 2000, f"{prefix}.vs_margin_fpm", p.vs_margin_fpm, "a margin in [0, 2000] ft/min")
    _check(p.dimension in DIMENSIONS, f"{prefix}.dimension", p.dimension, "one of " + ", ".join(DIMENSIONS))
    _validate_pilot_bands(p.bands, f"{prefix}.bands")


def validate_operator(p: OperatorConf, prefix: str = "solver") -> None:

    _check(p.level in (1, 2, 3), f"{prefix}.level", p.level, "an alert level 1, 2 or 3")
    _check(
        p.coordination_below_level in (1, 2, 3, 4),
        f"{prefix}.coordination_below_level",
        p.coordination_below_level,
        "1 to 4 (1: never coordinate, 4: always)",
    )
    for name in (
        "initial_delay_min_s",
        "initial_delay_mean_s",
        "coordination_delay_min_s",
        "coordination_delay_k",
        "coordination_delay_theta_s",
        "execution_delay_min_s",
        "execution_delay_mean_s",
    ):
        v = getattr(p, name)
        _check(np.isfinite(v) and 0 <= v <= 120, f"{prefix}.{name}", v, "a value in [0, 120]")
    for name in ("update_min_s", "update_mean_s"):
        v = np.asarray(getattr(p, name), float)
        _check(
            v.shape == (6,) and np.all(np.isfinite(v)) and np.all((v >= 0) & (v <= 120)),
            f"{prefix}.{name}",
            getattr(p, name),
            "6 values in [0, 120] s (none, proximate, preventive, corrective, warning, violation)",
        )
    _check(
        all(m + e > 0 for m, e in zip(p.update_min_s, p.update_mean_s)),
        f"{prefix}.update_min_s",
        p.update_min_s,
        "a positive interval per alert state (min or mean above 0)",
    )
    _check(0 <= p.p_follow_min <= 1, f"{prefix}.p_follow_min", p.p_follow_min, "a probability in [0, 1]")
    _check(
        0 <= p.max_relative_turn_deg <= 180,
        f"{prefix}.max_relative_turn_deg",
        p.max_relative_turn_deg,
        "0 to 180 deg",
    )
    pt = np.asarray(p.prob_turn, float)
    _check(
        pt.shape == (3, 3) and np.all((pt >= 0) & (pt <= 1)),
        f"{prefix}.prob_turn",
        p.prob_turn,
        "a 3 x 3 matrix of probabilities",
    )
    for suffix in ("", "_alt"):
        k = getattr(p, f"turn_k{suffix}")
        theta, off = getattr(p, f"turn_theta{suffix}_deg"), getattr(p, f"turn_offset{suffix}_deg")
        _check(0 <= k <= 100, f"{prefix}.turn_k{suffix}", k, "a gamma shape in [0, 100]")
        _check(0 <= theta <= 90, f"{prefix}.turn_theta{suffix}_deg", theta, "a gamma scale in [0, 90] deg")
        _check(-90 <= off <= 90, f"{prefix}.turn_offset{suffix}_deg", off, "-90 to 90 deg")
    for name in ("prob_left_turn", "prob_descend"):
        v = getattr(p, name)
        _check(0 <= v <= 1, f"{prefix}.{name}", v, "a probability in [0, 1]")
    dims = list(p.dimensions)
    _check(
        len(dims) >= 1
        and set(dims) <= set(OPERATOR_DIMENSIONS)
        and len(set(dims)) == len(dims)
        and not {"vs", "alt"} <= set(dims),
        f"{prefix}.dimensions",
        p.dimensions,
        "hdir and / or one vertical dimension, alt (R6's altitude targets) or vs",
    )
    _check(
        (p.vs_margin_fpm is not None) == ("vs" in dims),
        f"{prefix}.vs_margin_fpm",
        p.vs_margin_fpm,
        "a margin with the vs dimension only (null without it: R6's altitude targets have none)",
    )
    if p.vs_margin_fpm is not None:
        _check(0 <= p.vs_margin_fpm <= 2000, f"{prefix}.vs_margin_fpm", p.vs_margin_fpm, "a margin in [0, 2000] ft/min")
    _check(
        (p.altitude is not None) == ("alt" in dims),
        f"{prefix}.altitude",
        "set" if p.altitude is not None else None,
        "R6's altitude manoeuvre with the alt dimension only (null without it)",
    )
    _check(
        p.by_alert_level or "alt" not in dims,
        f"{prefix}.dimensions",
        p.dimensions,
        "hdir and vs with by_alert_level=false (the altitude targets are R6's choice by alert level)",
    )
    _check(0 <= p.heading_bin_deg <= 30, f"{prefix}.heading_bin_deg", p.heading_bin_deg, "0 to 30 deg")
    a = p.altitude
    if a is not None:
        _check(0 <= a.k <= 100, f"{prefix}.altitude.k", a.k, "a gamma shape in [0, 100]")
        _check(0 <= a.theta_ft <= 5000, f"{prefix}.altitude.theta_ft", a.theta_ft, "a gamma scale in [0, 5000] ft")
        _check(-5000 <= a.offset_ft <= 5000, f"{prefix}.altitude.offset_ft", a.offset_ft, "-5000 to 5000 ft")
        _check(0 <= a.bin_ft <= 1000, f"{prefix}.altitude.bin_ft", a.bin_ft, "0 to 1000 ft")
        _check(0 <= a.floor_ft <= 5000, f"{prefix}.altitude.floor_ft", a.floor_ft, "0 to 5000 ft AGL")
        _check(0 < a.rate_fpm <= 10000, f"{prefix}.altitude.rate_fpm", a.rate_fpm, "a rate in (0, 10000] ft/min")
    _check(0 <= p.clear_s <= 120, f"{prefix}.clear_s", p.clear_s, "0 to 120 s")
    f = p.alert_filter
    if f is not None:
        _check(1 <= f.samples <= 60, f"{prefix}.alert_filter.samples", f.samples, "a window of 1 to 60 samples")
        for name in ("upgrade", "downgrade"):
            v = getattr(f, name)
            _check(1 <= v <= f.samples, f"{prefix}.alert_filter.{name}", v, f"1 to samples={f.samples}")
        _check(0 <= f.hold_s <= 60, f"{prefix}.alert_filter.hold_s", f.hold_s, "0 to 60 s")
    _validate_pilot_bands(p.bands, f"{prefix}.bands")


def _validate_pilot_bands(b, prefix: str) -> None:
    """The pilot's bands: their values, and no persistence (it acts only with the detector's alert
    hysteresis, which the safety kind has not)."""
    _check(
        not b.bands_persistence, f"{prefix}.bands_persistence", True, "false in the safety kind (no alert hysteresis)"
    )
    for name in PERSISTENCE_FIELDS:
        v = getattr(b, name)
        _check(v is None, f"{prefix}.{name}", v, "null in the safety kind (no bands persistence)")
    validate_bands(b, prefix=prefix)
