"""Config schema of the ``safety`` scenario kind: DAA safety evaluation over encounters sampled from a
statistical encounter model (``models.air.encounter_*``, ``models.air.safety.metrics``).

Units as in the YAML names (ft, kt, ft/min, deg, s); :mod:`config.safety.models` converts them to the SI parameter objects of the models.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional

import numpy as np
from omegaconf import MISSING

from config.checks import expect as _check
from config.checks import non_negative as _nonneg
from config.checks import positive as _pos
from config.resolvers.schema import BandsParamsConf, TCASTableConf

DIMENSIONS = ("hdir", "vs")  # the band dimension the pilot flies (track, vertical speed)


PROPOSALS = ("importance", "nominal")
EQUIPAGE = ("none", "tcas2")
CONDITIONING = ("current", "first")


@dataclass
class ProposalConf:
    """One miss distance's bins (edges from -max to max) and the desired proportion of encounters per
    bin (the pairing tool's ``bin_edges_*`` and ``desired_proportions_*``): for the HMD the proposal
    puts these masses on the bins (nominal: uniform on [-max, max]); for the VMD a pair is kept with
    its bin's proportion over the largest (nominal: what the two altitudes give, inside [-max, max])."""

    max_ft: float = MISSING
    edges_ft: List[float] = MISSING
    proportions: List[float] = MISSING


@dataclass
class PairingConf:
    proposal: str = MISSING  # importance (weighted) or nominal (the nominal encounters themselves, unit weights)
    tca_s: int = MISSING  # s from the start of the tracks to the time of closest approach
    hmd: ProposalConf = MISSING
    vmd: ProposalConf = MISSING
    min_start_vertical_ft: float = MISSING  # a pair closer than both of these at the start is not kept
    min_start_horizontal_nmi: float = MISSING
    chunk: int = MISSING  # candidate pairs drawn at a time
    max_candidates_per_encounter: int = MISSING  # candidates per encounter at most, else an error


@dataclass
class TrackLimitsConf:
    """Dynamics every sampled track is flown with (and the mitigated ownship)."""

    max_bank_deg: float = MISSING
    max_accel_kt_s: float = MISSING
    max_climb_fpm: float = MISSING
    max_descent_fpm: float = MISSING
    min_speed_kt: float = MISSING
    max_speed_kt: float = MISSING


@dataclass
class OwnProfileConf:
    """A named ownship profile (e.g. a UAS) flown straight at constant airspeed and vertical rate,
    instead of a track sampled from the model."""

    name: str = MISSING
    speed_kt: float = MISSING
    vs_fpm: float = MISSING
    alt_ft: float = MISSING  # AGL at the start


@dataclass
class IntruderEquipageConf:
    """``scenario/intruder_equipage``: ``none`` (on its track) or ``tcas2`` (it carries TCAS II and its
    pilot flies the RAs)."""

    name: str = MISSING
    tcas: Optional[TCASTableConf] = MISSING  # tcas2 only


@dataclass
class SafetyScenarioConf:
    name: str = MISSING
    kind: str = MISSING
    title: str = MISSING
    model_file: Optional[str] = MISSING  # null: the shipped uncor_1200code_v2p1.txt (encounter_models/)
    dirichlet_alpha: float = MISSING  # prior count added to every bin count (0: the counts as they are)
    conditioning: str = MISSING  # current: transitions given the current rates (the definition); first: MIT's fast path
    geographic_domain: Optional[int] = MISSING  # 1-based G held for both aircraft (null: sampled)
    airspace_class: Optional[int] = MISSING  # 1-based A held for both aircraft (null: sampled)
    altitude_layers_ft: List[float] = MISSING  # AGL edges of the layers L (initial altitude uniform inside)
    n_encounters: int = MISSING  # per batch (one job)
    n_batches: int = MISSING  # experiment=safety_uncor sweeps scenario.batch over range(n_batches)
    batch: int = MISSING
    seed: int = MISSING  # with the batch index: the batch's random stream
    duration_s: int = MISSING  # length of every track (1 s steps)
    own_profile: Optional[OwnProfileConf] = MISSING  # null: the ownship's track is sampled from the model too
    intruder_equipage: IntruderEquipageConf = MISSING  # none: unequipped, on its track; tcas2
    pairing: PairingConf = MISSING
    track_limits: TrackLimitsConf = MISSING
    nmac_horizontal_ft: float = MISSING
    nmac_vertical_ft: float = MISSING
    n_bootstrap: int = MISSING  # resamples of the ratios' 95 % percentile-bootstrap intervals


@dataclass
class PilotConf:
    """``solver=pilot_bands``: the ownship's pilot flying the DAIDALUS bands (models.air.safety.flights)."""

    name: str = MISSING
    kind: str = MISSING
    delay_s: float = MISSING  # from the first alert at `level` to the start of the manoeuvre
    level: int = MISSING  # alert level that calls for the manoeuvre (2: corrective)
    clear_s: float = MISSING  # below `level` this long: back to the track
    dimension: str = MISSING  # band dimension flown: hdir (track) or vs (vertical speed), preferred side
    margin_deg: float = MISSING  # flown beyond a track band's edge, on the preferred side
    vs_margin_fpm: float = MISSING  # flown beyond a vertical-speed band's edge
    bands: BandsParamsConf = MISSING


@dataclass
class OperatorConf:
    """``solver=pilot_degas``: DEGAS's stochastic operator model flying the DAIDALUS bands
    (models.air.safety.pilot; values of HeuristicOperatorModelR6)."""

    name: str = MISSING
    kind: str = MISSING
    level: int = MISSING  # alert level that calls for a response (2: corrective)
    coordination_below_level: int = MISSING  # alerts below it are coordinated with ATC (3: warnings act at once)
    initial_delay_min_s: float = MISSING
    initial_delay_mean_s: float = MISSING  # exponential part
    coordination_delay_min_s: float = MISSING
    coordination_delay_k: float = MISSING  # gamma shape
    coordination_delay_theta_s: float = MISSING  # gamma scale
    execution_delay_min_s: float = MISSING
    execution_delay_mean_s: float = MISSING
    update_min_s: List[float] = MISSING  # none, proximate, preventive, corrective, warning, violation
    update_mean_s: List[float] = MISSING
    p_follow_min: float = MISSING
    max_relative_turn_deg: float = MISSING
    prob_turn: List[List[float]] = MISSING  # rows: own vertical rate <= 0, <= 1000 ft/min, above; columns: level 1..3
    turn_k: float = MISSING
    turn_theta_deg: float = MISSING
    turn_offset_deg: float = MISSING
    vs_margin_fpm: float = MISSING
    dimensions: List[str] = MISSING  # hdir, vs
    clear_s: float = MISSING
    responds: bool = MISSING  # false: the ownship has no DAA (solver=unequipped), the intruder's TCAS II alone
    bands: BandsParamsConf = MISSING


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


def validate(sc: SafetyScenarioConf) -> None:
    _check(1 <= sc.n_encounters <= 1_000_000, "scenario.n_encounters", sc.n_encounters, "1 to 1000000 per batch")
    _check(1 <= sc.n_batches <= 100_000, "scenario.n_batches", sc.n_batches, "1 to 100000 batches")
    _check(0 <= sc.batch < sc.n_batches, "scenario.batch", sc.batch, f"a batch index in [0, n_batches={sc.n_batches})")
    _check(20 <= sc.duration_s <= 3600, "scenario.duration_s", sc.duration_s, "a track length of 20 to 3600 s")
    _nonneg("scenario.dirichlet_alpha", sc.dirichlet_alpha)
    _check(
        sc.conditioning in CONDITIONING, "scenario.conditioning", sc.conditioning, "one of " + ", ".join(CONDITIONING)
    )
    for name, top in (("geographic_domain", 4), ("airspace_class", 4)):
        v = getattr(sc, name)
        _check(v is None or 1 <= v <= top, f"scenario.{name}", v, f"null or a 1-based category 1 to {top}")
    lay = np.asarray(sc.altitude_layers_ft, float)
    _check(
        len(lay) == 5 and np.all(np.isfinite(lay)) and np.all(np.diff(lay) > 0) and lay[0] >= 0 and lay[-1] <= 60_000,
        "scenario.altitude_layers_ft",
        sc.altitude_layers_ft,
        "5 increasing edges in [0, 60000] ft AGL (one layer per bin of L)",
    )
    _check(
        model_path(sc).is_file(),
        "scenario.model_file",
        sc.model_file,
        "an encounter-model parameter file (null: the shipped uncor_1200code_v2p1.txt)",
    )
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
        from config.resolvers.schema import validate_tcas

        validate_tcas(eq.tcas, prefix="scenario.intruder_equipage.tcas")
    _check(0 < sc.nmac_horizontal_ft <= 5000, "scenario.nmac_horizontal_ft", sc.nmac_horizontal_ft, "(0, 5000] ft")
    _check(0 < sc.nmac_vertical_ft <= 2000, "scenario.nmac_vertical_ft", sc.nmac_vertical_ft, "(0, 2000] ft")
    _check(100 <= sc.n_bootstrap <= 100_000, "scenario.n_bootstrap", sc.n_bootstrap, "100 to 100000 resamples")


def validate_pilot(p, prefix: str = "solver") -> None:
    from config.resolvers.schema import validate_bands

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
    validate_bands(p.bands, prefix=f"{prefix}.bands")


def validate_operator(p: OperatorConf, prefix: str = "solver") -> None:
    from config.resolvers.schema import validate_bands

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
    _check(0 <= p.turn_k <= 100, f"{prefix}.turn_k", p.turn_k, "a gamma shape in [0, 100]")
    _check(0 <= p.turn_theta_deg <= 90, f"{prefix}.turn_theta_deg", p.turn_theta_deg, "a gamma scale in [0, 90] deg")
    _check(-90 <= p.turn_offset_deg <= 90, f"{prefix}.turn_offset_deg", p.turn_offset_deg, "-90 to 90 deg")
    _check(0 <= p.vs_margin_fpm <= 2000, f"{prefix}.vs_margin_fpm", p.vs_margin_fpm, "a margin in [0, 2000] ft/min")
    _check(
        len(p.dimensions) >= 1 and set(p.dimensions) <= set(DIMENSIONS) and len(set(p.dimensions)) == len(p.dimensions),
        f"{prefix}.dimensions",
        p.dimensions,
        "one or both of " + ", ".join(DIMENSIONS),
    )
    _check(0 <= p.clear_s <= 120, f"{prefix}.clear_s", p.clear_s, "0 to 120 s")
    validate_bands(p.bands, prefix=f"{prefix}.bands")


def model_path(sc: SafetyScenarioConf):
    """The encounter-model file of the scenario (the shipped one when ``model_file`` is null)."""
    from pathlib import Path

    from encounter_models import UNCOR_1200

    return UNCOR_1200 if sc.model_file is None else Path(sc.model_file)
