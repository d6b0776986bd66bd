"""The ``traffic`` kind's config turned into the SI objects of ``models.air.traffic``: the traffic
parameters and the resolver of every alert."""

from __future__ import annotations

from config.checks import expect as _check
from config.resolvers.models import bands_params_of
from config.traffic.schema import TrafficBandsConf, TrafficMixConf, TrafficScenarioConf
from models import units as u
from models.air.flight.aircraft import from_openap
from models.air.traffic.resolution import TrafficResolver
from models.air.traffic.sim import TrafficParams


def resolver_of(s: TrafficBandsConf):
    """SI resolution policy of a traffic run (models.air.traffic.resolution)."""

    return TrafficResolver(
        bands=bands_params_of(s.bands),
        policy=s.traffic_policy,
        clear=float(s.clear_s),
        rejoin_ahead=float(s.rejoin_ahead_s),
        rejoined=s.rejoined_nmi * u.NMI,
        turn_rate=s.bands.turn_rate_deg_s * u.DEG,
        margin=s.margin_deg * u.DEG,
    )


def traffic_of(sc: TrafficScenarioConf, mix: TrafficMixConf):
    """SI traffic parameters; each type's TAS envelope at the mid flight level from OpenAP (with
    ``scenario.flights`` the clock and NMAC volume only; the chain adds the flights)."""
    import numpy as np  # lazy: start-up (numpy about 0.1 s to import), only this path needs it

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
