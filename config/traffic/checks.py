"""Range checks of the ``traffic`` kind (:mod:`config.traffic.schema`): the generator or flight-plan
file, the aircraft mix and the traffic resolver; each failure one line naming the field."""

from __future__ import annotations

from config.checks import expect as _check
from config.checks import positive as _pos
from config.resolvers.checks import validate_bands
from config.traffic.schema import POLICIES, TrafficBandsConf, TrafficMixConf, TrafficScenarioConf
from models.air.flight.aircraft import available_types


def validate_solver(s: TrafficBandsConf, prefix="solver"):

    _check(s.traffic_policy in POLICIES, f"{prefix}.traffic_policy", s.traffic_policy, "one of " + ", ".join(POLICIES))
    for name in ("clear_s", "rejoin_ahead_s", "rejoined_nmi"):
        _pos(f"{prefix}.{name}", getattr(s, name))
    _check(0 <= s.margin_deg <= 30, f"{prefix}.margin_deg", s.margin_deg, "a margin in [0, 30] deg")
    validate_bands(s.bands, prefix=f"{prefix}.bands")


def validate_mix(mix: TrafficMixConf, prefix="vehicle"):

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
