"""Config schema of the ``traffic`` scenario kind: traffic-scale fast-time simulation with DAA for
every aircraft (``models.air.traffic_sim``).  Speeds in kt, altitudes in ft, densities in nmi^2
per aircraft (BlueSky's "busy" = 100, "dense" = 20)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import List

from omegaconf import MISSING

from config.checks import expect as _check
from config.checks import positive as _pos
from models import units as u


@dataclass
class TrafficScenarioConf:
    name: str = MISSING
    kind: str = MISSING
    title: str = MISSING
    n_aircraft: int = MISSING
    density_nmi2: float = MISSING  # square area per aircraft
    duration_s: float = MISSING
    dt_s: float = MISSING
    detect_every_s: float = MISSING  # DWC over every pair this often
    seed: int = MISSING
    climbing_share: float = MISSING
    gs_min_kt: float = MISSING
    gs_max_kt: float = MISSING
    fl_min: float = MISSING  # flight levels (100 ft)
    fl_max: float = MISSING
    vs_min_fpm: float = MISSING  # magnitude of a climb / descent
    vs_max_fpm: float = MISSING
    nmac_horizontal_ft: float = MISSING
    nmac_vertical_ft: float = MISSING
    record_pairs: bool = MISSING  # stream every alerted pair of every detection step to results/alerted_pairs.parquet


@dataclass
class TrafficMixConf:
    """The traffic's aircraft (group ``vehicle`` of the traffic kind): OpenAP types, one drawn per flight."""

    name: str = MISSING
    types: List[str] = MISSING  # speeds are clipped into each type's envelope


def validate_mix(mix: TrafficMixConf, prefix="vehicle"):
    from models.air.aircraft import available_types

    _check(len(mix.types) >= 1, f"{prefix}.types", mix.types, "at least one OpenAP aircraft type")
    known = available_types()
    for k, t in enumerate(mix.types):
        _check(t.lower() in known, f"{prefix}.types[{k}]", t, "an OpenAP aircraft type, e.g. a320, b738, b788")


def validate(sc: TrafficScenarioConf, prefix="scenario"):
    _check(2 <= sc.n_aircraft <= 200_000, f"{prefix}.n_aircraft", sc.n_aircraft, "a number of aircraft in [2, 200000]")
    for name in ("density_nmi2", "duration_s", "dt_s", "detect_every_s", "gs_min_kt", "nmac_horizontal_ft",
                 "nmac_vertical_ft"):
        _pos(f"{prefix}.{name}", getattr(sc, name))
    _check(sc.dt_s <= 5.0, f"{prefix}.dt_s", sc.dt_s, "a step of at most 5 s")
    _check(sc.detect_every_s >= sc.dt_s, f"{prefix}.detect_every_s", sc.detect_every_s,
           f"at least the step dt_s ({sc.dt_s})")
    _check(0 <= sc.climbing_share <= 1, f"{prefix}.climbing_share", sc.climbing_share, "a share in [0, 1]")
    _check(sc.gs_min_kt < sc.gs_max_kt, f"{prefix}.gs_min_kt", sc.gs_min_kt, f"less than gs_max_kt ({sc.gs_max_kt})")
    _check(0 < sc.fl_min < sc.fl_max <= 600, f"{prefix}.fl_min", (sc.fl_min, sc.fl_max), "0 < fl_min < fl_max <= 600")
    _check(0 <= sc.vs_min_fpm <= sc.vs_max_fpm, f"{prefix}.vs_min_fpm", (sc.vs_min_fpm, sc.vs_max_fpm),
           "0 <= vs_min_fpm <= vs_max_fpm")


def traffic_of(sc: TrafficScenarioConf, mix: TrafficMixConf):
    """SI traffic parameters; each type's TAS envelope at the mid flight level from OpenAP."""
    import numpy as np

    from models.air.aircraft import from_openap
    from models.air.traffic_sim import TrafficParams

    h_mid = np.array([0.5 * (sc.fl_min + sc.fl_max) * 100 * u.FT])
    limits = []
    for t in mix.types:
        lo, hi = from_openap(t.lower(), max_bank=0.4, max_accel=0.5).speed_limits(h_mid)
        limits.append((float(np.ravel(lo)[0]), float(np.ravel(hi)[0])))
    side = float(np.sqrt(sc.n_aircraft * sc.density_nmi2) * u.NMI)
    return TrafficParams(
        n_aircraft=int(sc.n_aircraft), side=side, duration=float(sc.duration_s), dt=float(sc.dt_s),
        detect_every=float(sc.detect_every_s), seed=int(sc.seed), climbing_share=float(sc.climbing_share),
        speed_range=(sc.gs_min_kt * u.KT, sc.gs_max_kt * u.KT),
        alt_range=(sc.fl_min * 100 * u.FT, sc.fl_max * 100 * u.FT),
        vs_range=(sc.vs_min_fpm * u.FPM, sc.vs_max_fpm * u.FPM), type_names=tuple(t.lower() for t in mix.types),
        type_speed_limits=tuple(limits), nmac=(sc.nmac_horizontal_ft * u.FT, sc.nmac_vertical_ft * u.FT))
