"""Config schema of the ``safety`` scenario kind: DAA safety evaluation over encounters sampled from a
statistical encounter model (``models.air.encounter_*``, ``models.air.safety_metrics``).

Units as in the YAML names (ft, kt, ft/min, deg, s); :func:`pairing_of`, :func:`limits_of` and
:func:`pilot_of` convert to the SI parameter objects of the models.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional

import numpy as np
from omegaconf import MISSING

from config.checks import expect as _check
from config.checks import non_negative as _nonneg
from config.checks import positive as _pos
from config.resolvers import BandsParamsConf
from models import units as u

DIMENSIONS = ("hdir", "vs")  # the band dimension the pilot flies (track, vertical speed)


@dataclass
class ProposalConf:
    """Piecewise-uniform proposal of one miss distance: bin edges (from -max to max) and relative
    densities per bin; the nominal distribution is uniform on [-max, max]."""

    max_ft: float = MISSING
    edges_ft: List[float] = MISSING
    density: List[float] = MISSING


@dataclass
class PairingConf:
    tca_s: int = MISSING  # s from the start of the tracks to the time of closest approach
    hmd: ProposalConf = MISSING
    vmd: ProposalConf = MISSING
    min_start_vertical_ft: float = MISSING  # a pair closer than both of these at the start is drawn again
    min_start_horizontal_nmi: float = MISSING
    max_tries: int = MISSING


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
class ScopeConf:
    """Rejection limits: an ownship track that leaves these, less the largest VMD at both ends, at any
    step is drawn again (stages.safety.simulate)."""

    min_alt_ft: float = MISSING  # AGL
    max_alt_ft: float = MISSING
    max_tries: int = MISSING


@dataclass
class OwnProfileConf:
    """A named ownship profile (e.g. a UAS) flown straight at constant airspeed and vertical rate,
    instead of a track sampled from the model."""

    name: str = MISSING
    speed_kt: float = MISSING
    vs_fpm: float = MISSING
    alt_ft: float = MISSING  # AGL at the start


@dataclass
class SafetyScenarioConf:
    name: str = MISSING
    kind: str = MISSING
    title: str = MISSING
    model_file: Optional[str] = MISSING  # null: the shipped uncor_1200code_v2p1.txt (encounter_models/)
    dirichlet_alpha: float = MISSING  # prior count added to every bin count (0: the counts as they are)
    n_encounters: int = MISSING  # per batch (one job)
    n_batches: int = MISSING  # experiment=safety_uncor sweeps scenario.batch over range(n_batches)
    batch: int = MISSING
    seed: int = MISSING  # with the batch index: the batch's random stream
    duration_s: int = MISSING  # length of every track (1 s steps)
    own_profile: Optional[OwnProfileConf] = MISSING  # null: the ownship's track is sampled from the model too
    pairing: PairingConf = MISSING
    track_limits: TrackLimitsConf = MISSING
    scope: ScopeConf = MISSING
    nmac_horizontal_ft: float = MISSING
    nmac_vertical_ft: float = MISSING
    n_bootstrap: int = MISSING  # resamples of the ratios' 95 % percentile-bootstrap intervals


@dataclass
class PilotConf:
    """``solver=pilot_bands``: the ownship's pilot flying the DAIDALUS bands (models.air.encounter_flights)."""

    name: str = MISSING
    kind: str = MISSING
    delay_s: float = MISSING  # from the first alert at `level` to the start of the manoeuvre
    level: int = MISSING  # alert level that calls for the manoeuvre (2: corrective)
    clear_s: float = MISSING  # below `level` this long: back to the track
    dimension: str = MISSING  # band dimension flown: hdir (track) or vs (vertical speed), preferred side
    margin_deg: float = MISSING  # flown beyond a track band's edge, on the preferred side
    vs_margin_fpm: float = MISSING  # flown beyond a vertical-speed band's edge
    bands: BandsParamsConf = MISSING


def _proposal(p: ProposalConf, prefix: str):
    _pos(f"{prefix}.max_ft", p.max_ft)
    e, d = np.asarray(p.edges_ft, float), np.asarray(p.density, float)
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
        len(d) == len(e) - 1 and np.all(d > 0),
        f"{prefix}.density",
        p.density,
        f"{len(e) - 1} positive densities (one per bin; a zero would leave part of the nominal range unsampled)",
    )


def validate(sc: SafetyScenarioConf) -> None:
    _check(1 <= sc.n_encounters <= 1_000_000, "scenario.n_encounters", sc.n_encounters, "1 to 1000000 per batch")
    _check(1 <= sc.n_batches <= 100_000, "scenario.n_batches", sc.n_batches, "1 to 100000 batches")
    _check(0 <= sc.batch < sc.n_batches, "scenario.batch", sc.batch, f"a batch index in [0, n_batches={sc.n_batches})")
    _check(20 <= sc.duration_s <= 3600, "scenario.duration_s", sc.duration_s, "a track length of 20 to 3600 s")
    _nonneg("scenario.dirichlet_alpha", sc.dirichlet_alpha)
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
    _proposal(p.hmd, "scenario.pairing.hmd")
    _proposal(p.vmd, "scenario.pairing.vmd")
    _nonneg("scenario.pairing.min_start_vertical_ft", p.min_start_vertical_ft)
    _nonneg("scenario.pairing.min_start_horizontal_nmi", p.min_start_horizontal_nmi)
    _check(1 <= p.max_tries <= 1000, "scenario.pairing.max_tries", p.max_tries, "1 to 1000 tries")
    lim = sc.track_limits
    _check(0 < lim.max_bank_deg < 80, "scenario.track_limits.max_bank_deg", lim.max_bank_deg, "a bank in (0, 80) deg")
    for name in ("max_accel_kt_s", "max_climb_fpm", "max_descent_fpm", "min_speed_kt"):
        _pos(f"scenario.track_limits.{name}", getattr(lim, name))
    _check(
        lim.min_speed_kt < lim.max_speed_kt <= 2000,
        "scenario.track_limits.max_speed_kt",
        lim.max_speed_kt,
        f"above min_speed_kt={lim.min_speed_kt:g} and at most 2000 kt",
    )
    s = sc.scope
    _check(
        -2000 <= s.min_alt_ft < s.max_alt_ft <= 100_000,
        "scenario.scope.max_alt_ft",
        s.max_alt_ft,
        f"above min_alt_ft={s.min_alt_ft:g} and at most 100000 ft",
    )
    _check(1 <= s.max_tries <= 1000, "scenario.scope.max_tries", s.max_tries, "1 to 1000 tries")
    _check(
        s.max_alt_ft - s.min_alt_ft > 2 * p.vmd.max_ft,
        "scenario.scope.max_alt_ft",
        s.max_alt_ft,
        f"a scope wider than twice the largest VMD ({2 * p.vmd.max_ft:g} ft): the ownship keeps it inside",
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
            s.min_alt_ft <= o.alt_ft <= s.max_alt_ft,
            "scenario.own_profile.alt_ft",
            o.alt_ft,
            f"an altitude inside the scope [{s.min_alt_ft:g}, {s.max_alt_ft:g}] ft",
        )
    _pos("scenario.nmac_horizontal_ft", sc.nmac_horizontal_ft)
    _pos("scenario.nmac_vertical_ft", sc.nmac_vertical_ft)
    _check(100 <= sc.n_bootstrap <= 100_000, "scenario.n_bootstrap", sc.n_bootstrap, "100 to 100000 resamples")


def validate_pilot(p: PilotConf, prefix: str = "solver") -> None:
    from config.resolvers import validate_bands

    _check(p.kind == "pilot_bands", f"{prefix}.kind", p.kind, "pilot_bands")
    _nonneg(f"{prefix}.delay_s", p.delay_s)
    _check(p.delay_s <= 120, f"{prefix}.delay_s", p.delay_s, "a delay of at most 120 s")
    _check(p.level in (1, 2, 3), f"{prefix}.level", p.level, "an alert level 1, 2 or 3")
    _nonneg(f"{prefix}.clear_s", p.clear_s)
    _check(0 <= p.margin_deg <= 30, f"{prefix}.margin_deg", p.margin_deg, "a margin in [0, 30] deg")
    _check(0 <= p.vs_margin_fpm <= 2000, f"{prefix}.vs_margin_fpm", p.vs_margin_fpm, "a margin in [0, 2000] ft/min")
    _check(p.dimension in DIMENSIONS, f"{prefix}.dimension", p.dimension, "one of " + ", ".join(DIMENSIONS))
    validate_bands(p.bands, prefix=f"{prefix}.bands")


def model_path(sc: SafetyScenarioConf):
    """The encounter-model file of the scenario (the shipped one when ``model_file`` is null)."""
    from pathlib import Path

    from encounter_models import UNCOR_1200

    return UNCOR_1200 if sc.model_file is None else Path(sc.model_file)


def pairing_of(sc: SafetyScenarioConf):
    from models.air.encounter_pairing import PairingParams

    p = sc.pairing
    return PairingParams(
        tca=int(p.tca_s),
        max_hmd=p.hmd.max_ft * u.FT,
        max_vmd=p.vmd.max_ft * u.FT,
        hmd_edges=np.asarray(p.hmd.edges_ft, float) * u.FT,
        hmd_density=np.asarray(p.hmd.density, float),
        vmd_edges=np.asarray(p.vmd.edges_ft, float) * u.FT,
        vmd_density=np.asarray(p.vmd.density, float),
        h_min=p.min_start_vertical_ft * u.FT,
        r_min=p.min_start_horizontal_nmi * u.NMI,
        max_tries=int(p.max_tries),
    )


def limits_of(sc: SafetyScenarioConf):
    from models.air.encounter_tracks import TrackLimits

    lim = sc.track_limits
    return TrackLimits(
        max_bank=lim.max_bank_deg * u.DEG,
        max_accel=lim.max_accel_kt_s * u.KT,
        max_climb=lim.max_climb_fpm * u.FPM,
        max_descent=lim.max_descent_fpm * u.FPM,
        v_min=lim.min_speed_kt * u.KT,
        v_max=lim.max_speed_kt * u.KT,
    )


def pilot_of(p: PilotConf):
    from models.air.encounter_flights import PilotModel

    return PilotModel(
        delay=float(p.delay_s),
        level=int(p.level),
        clear_s=float(p.clear_s),
        dimension=p.dimension,
        margin=p.margin_deg * u.DEG,
        vs_margin=p.vs_margin_fpm * u.FPM,
    )
