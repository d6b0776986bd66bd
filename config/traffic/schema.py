"""Config schema of the ``traffic`` scenario kind: traffic-scale fast-time simulation with DAA for
every aircraft (``models.air.traffic.sim``).  Speeds in kt, altitudes in ft, densities in nmi^2
per aircraft (BlueSky's "busy" = 100, "dense" = 20)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import List, Optional

from omegaconf import MISSING

from config.checks import expect as _check
from config.checks import positive as _pos
from config.resolvers.schema import BandsParamsConf
from models import units as u

POLICIES = ("preferred_track",)


@dataclass
class TrafficScenarioConf:
    name: str = MISSING
    kind: str = MISSING
    title: str = MISSING
    flights: Optional[str] = MISSING  # flight-plan CSV (formats.flights); null: the generator below
    duration_s: float = MISSING
    dt_s: float = MISSING
    detect_every_s: float = MISSING  # DWC over every pair this often
    seed: int = MISSING
    # the generator (all null with a flights file)
    n_aircraft: Optional[int] = MISSING
    density_nmi2: Optional[float] = MISSING  # square area per aircraft
    climbing_share: Optional[float] = MISSING
    gs_min_kt: Optional[float] = MISSING
    gs_max_kt: Optional[float] = MISSING
    fl_min: Optional[float] = MISSING  # flight levels (100 ft)
    fl_max: Optional[float] = MISSING
    vs_min_fpm: Optional[float] = MISSING  # magnitude of a climb / descent
    vs_max_fpm: Optional[float] = MISSING
    nmac_horizontal_ft: float = MISSING
    nmac_vertical_ft: float = MISSING
    record_pairs: bool = MISSING  # stream every alerted pair of every detection step to results/alerted_pairs.parquet


@dataclass
class TrafficMixConf:
    """The traffic's aircraft (group ``vehicle`` of the traffic kind): OpenAP types, one drawn per flight."""

    name: str = MISSING
    types: List[str] = MISSING  # speeds are clipped into each type's envelope
    max_bank_deg: float = MISSING  # flight-plan traffic: the turn limit of every flight
    max_accel_mps2: float = MISSING


@dataclass
class TrafficBandsConf:
    """``solver=traffic_bands``: the resolution every alerted aircraft of a traffic run takes."""

    name: str = MISSING
    kind: str = MISSING
    traffic_policy: str = MISSING  # one of POLICIES
    clear_s: float = MISSING
    rejoin_ahead_s: float = MISSING
    rejoined_nmi: float = MISSING
    margin_deg: float = MISSING  # flown beyond the band edge, on the preferred side
    bands: BandsParamsConf = MISSING


def validate_solver(s: TrafficBandsConf, prefix="solver"):
    from config.resolvers.schema import validate_bands

    _check(s.traffic_policy in POLICIES, f"{prefix}.traffic_policy", s.traffic_policy, "one of " + ", ".join(POLICIES))
    for name in ("clear_s", "rejoin_ahead_s", "rejoined_nmi"):
        _pos(f"{prefix}.{name}", getattr(s, name))
    _check(0 <= s.margin_deg <= 30, f"{prefix}.margin_deg", s.margin_deg, "a margin in [0, 30] deg")
    validate_bands(s.bands, prefix=f"{prefix}.bands")


def resolver_of(s: TrafficBandsConf):
    """SI resolution policy of a traffic run (models.air.traffic.resolution)."""
    from config.resolvers.models import bands_params_of
    from models.air.traffic.resolution import TrafficResolver

    return TrafficResolver(
        bands=bands_params_of(s.bands),
        policy=s.traffic_policy,
        clear=float(s.clear_s),
        rejoin_ahead=float(s.rejoin_ahead_s),
        rejoined=s.rejoined_nmi * u.NMI,
        turn_rate=s.bands.turn_rate_deg_s * u.DEG,
        margin=s.margin_deg * u.DEG,
    )


def validate_mix(mix: TrafficMixConf, prefix="vehicle"):
    from models.air.flight.aircraft import available_types

    _check(0 < mix.max_bank_deg < 90, f"{prefix}.max_bank_deg", mix.max_bank_deg, "a bank angle in (0, 90) deg")
    _pos(f"{prefix}.max_accel_mps2", mix.max_accel_mps2)
    _check(len(mix.types) >= 1, f"{prefix}.types", mix.types, "at least one OpenAP aircraft type")
    known = available_types()
    for k, t in enumerate(mix.types):
        _check(t.lower() in known, f"{prefix}.types[{k}]", t, "an OpenAP aircraft type, e.g. a320, b738, b788")


GENERATOR = (
    "n_aircraft",
    "density_nmi2",
    "climbing_share",
    "gs_min_kt",
    "gs_max_kt",
    "fl_min",
    "fl_max",
    "vs_min_fpm",
    "vs_max_fpm",
)


def validate(sc: TrafficScenarioConf, prefix="scenario"):
    for name in ("duration_s", "dt_s", "detect_every_s", "nmac_horizontal_ft", "nmac_vertical_ft"):
        _pos(f"{prefix}.{name}", getattr(sc, name))
    _check(sc.dt_s <= 5.0, f"{prefix}.dt_s", sc.dt_s, "a step of at most 5 s")
    _check(
        sc.detect_every_s >= sc.dt_s,
        f"{prefix}.detect_every_s",
        sc.detect_every_s,
        f"at least the step dt_s ({sc.dt_s})",
    )
    _check(
        sc.detect_every_s <= sc.duration_s / 10,
        f"{prefix}.detect_every_s",
        sc.detect_every_s,
        f"at most a tenth of duration_s ({sc.duration_s:g} s): fewer detection steps miss losses of well "
        "clear between them",
    )
    if sc.flights is not None:
        for name in GENERATOR:
            _check(
                getattr(sc, name) is None,
                f"{prefix}.{name}",
                getattr(sc, name),
                "null with scenario.flights (the flights file is the traffic; scenario=traffic_flights)",
            )
        return
    _check(
        any(getattr(sc, name) is not None for name in GENERATOR),
        f"{prefix}.flights",
        None,
        "a flight-plan CSV (scenario.flights=PATH)",
    )
    for name in GENERATOR:
        _check(getattr(sc, name) is not None, f"{prefix}.{name}", None, "a value (or scenario.flights=PATH)")
    _generator(sc, prefix)


def _generator(sc: TrafficScenarioConf, prefix):
    _check(2 <= sc.n_aircraft <= 200_000, f"{prefix}.n_aircraft", sc.n_aircraft, "a number of aircraft in [2, 200000]")
    for name in ("density_nmi2", "gs_min_kt"):
        _pos(f"{prefix}.{name}", getattr(sc, name))
    _check(0 <= sc.climbing_share <= 1, f"{prefix}.climbing_share", sc.climbing_share, "a share in [0, 1]")
    _check(sc.gs_min_kt < sc.gs_max_kt, f"{prefix}.gs_min_kt", sc.gs_min_kt, f"less than gs_max_kt ({sc.gs_max_kt})")
    _check(0 < sc.fl_min < sc.fl_max <= 600, f"{prefix}.fl_min", (sc.fl_min, sc.fl_max), "0 < fl_min < fl_max <= 600")
    _check(
        0 <= sc.vs_min_fpm <= sc.vs_max_fpm,
        f"{prefix}.vs_min_fpm",
        (sc.vs_min_fpm, sc.vs_max_fpm),
        "0 <= vs_min_fpm <= vs_max_fpm",
    )


def traffic_of(sc: TrafficScenarioConf, mix: TrafficMixConf):
    """SI traffic parameters; each type's TAS envelope at the mid flight level from OpenAP (with
    ``scenario.flights`` the clock and NMAC volume only; the chain adds the flights)."""
    import numpy as np

    from models.air.flight.aircraft import from_openap
    from models.air.traffic.sim import TrafficParams

    if sc.flights is not None:  # the flights themselves are read by the chain (stages.traffic.flights)
        return TrafficParams(
            n_aircraft=0,
            side=0.0,
            duration=float(sc.duration_s),
            dt=float(sc.dt_s),
            detect_every=float(sc.detect_every_s),
            seed=int(sc.seed),
            climbing_share=0.0,
            speed_range=(0.0, 0.0),
            alt_range=(0.0, 0.0),
            vs_range=(0.0, 0.0),
            type_names=(),
            type_speed_limits=(),
            nmac=(sc.nmac_horizontal_ft * u.FT, sc.nmac_vertical_ft * u.FT),
        )

    h_mid = np.array([0.5 * (sc.fl_min + sc.fl_max) * 100 * u.FT])
    limits = []
    for k, t in enumerate(mix.types):
        lo, hi = from_openap(t.lower(), max_bank=0.4, max_accel=0.5).speed_limits(h_mid)
        limits.append((float(np.ravel(lo)[0]), float(np.ravel(hi)[0])))
        # draws are clipped into each type's envelope; a range that misses it entirely would fly every
        # aircraft of the type at its envelope edge instead of the speeds asked for
        lo_kt, hi_kt = limits[-1][0] / u.KT, limits[-1][1] / u.KT
        _check(
            sc.gs_min_kt < hi_kt and sc.gs_max_kt > lo_kt,
            "scenario.gs_min_kt",
            (sc.gs_min_kt, sc.gs_max_kt),
            f"a speed range overlapping the {t} envelope at FL"
            f"{0.5 * (sc.fl_min + sc.fl_max):.0f} ({lo_kt:.0f}-{hi_kt:.0f} kt, vehicle.types[{k}])",
        )
    side = float(np.sqrt(sc.n_aircraft * sc.density_nmi2) * u.NMI)
    return TrafficParams(
        n_aircraft=int(sc.n_aircraft),
        side=side,
        duration=float(sc.duration_s),
        dt=float(sc.dt_s),
        detect_every=float(sc.detect_every_s),
        seed=int(sc.seed),
        climbing_share=float(sc.climbing_share),
        speed_range=(sc.gs_min_kt * u.KT, sc.gs_max_kt * u.KT),
        alt_range=(sc.fl_min * 100 * u.FT, sc.fl_max * 100 * u.FT),
        vs_range=(sc.vs_min_fpm * u.FPM, sc.vs_max_fpm * u.FPM),
        type_names=tuple(t.lower() for t in mix.types),
        type_speed_limits=tuple(limits),
        nmac=(sc.nmac_horizontal_ft * u.FT, sc.nmac_vertical_ft * u.FT),
    )
