"""The resolver configs turned into the SI objects of ``models.air``: the band parameters and their
hysteresis, the TCAS II table and RA logic, a plug-in resolver, the resolution search and the
recovery; the schemas are :mod:`config.resolvers.schema`, their checks :mod:`config.resolvers.checks`."""

from __future__ import annotations

from config.checks import expect, no_nested_targets
from config.errors import ConfigError
from config.resolvers.schema import BandsConf, BandsParamsConf, Hold, ManoeuvreStart, PluginConf, RecoverConf, TCASConf
from models import units as u
from models.air.bands.hysteresis import HysteresisParams
from models.air.bands.params import BandsParams
from models.air.resolution.flight import RecoveryParams, ResolverParams
from models.air.tcas.logic import RALogic, SensitivityLevel, TCASTable


def bands_params_of(b: BandsConf, kinematic=None) -> BandsParams:
    """SI band parameters; ``kinematic`` overrides the config's choice."""
    prm = BandsParams(
        lookahead=b.lookahead_s,
        left_hdir=b.left_hdir_deg * u.DEG,
        right_hdir=b.right_hdir_deg * u.DEG,
        hs_min=b.min_hs_kt * u.KT,
        hs_max=b.max_hs_kt * u.KT,
        vs_min=b.min_vs_fpm * u.FPM,
        vs_max=b.max_vs_fpm * u.FPM,
        alt_min=b.min_alt_ft * u.FT,
        alt_max=b.max_alt_ft * u.FT,
        hdir_step=b.step_hdir_deg * u.DEG,
        hs_step=b.step_hs_kt * u.KT,
        vs_step=b.step_vs_fpm * u.FPM,
        alt_step=b.step_alt_ft * u.FT,
        turn_rate=b.turn_rate_deg_s * u.DEG,
        horizontal_accel=b.horizontal_accel_mps2,
        vertical_accel=b.vertical_accel_g * u.G0,
        vertical_rate=b.vertical_rate_fpm * u.FPM,
        recovery=(b.recovery_hdir, b.recovery_hs, b.recovery_vs, b.recovery_alt),
        min_horizontal_recovery=b.min_horizontal_recovery_nmi * u.NMI,
        min_vertical_recovery=b.min_vertical_recovery_ft * u.FT,
        ca_bands=b.ca_bands,
        ca_factor=b.ca_factor,
        horizontal_nmac=b.horizontal_nmac_ft * u.FT,
        vertical_nmac=b.vertical_nmac_ft * u.FT,
        recovery_stability=b.recovery_stability_time_s,
        corrective_region=b.corrective_region,
    )
    use_kin = b.kinematic if kinematic is None else kinematic
    return prm if use_kin else prm.instantaneous()


def band_hysteresis_of(b: BandsParamsConf, det) -> HysteresisParams:
    """Bands hysteresis (SI) from the bands group and the detector's hysteresis / M-of-N values."""
    return HysteresisParams(
        hysteresis=float(det.hysteresis_s),
        persistence=float(det.persistence_s),
        bands_persistence=bool(b.bands_persistence),
        m=int(det.alerting_m),
        n=int(det.alerting_n),
        delta={
            "hdir": b.persistence_preferred_hdir_deg * u.DEG,
            "hs": b.persistence_preferred_hs_kt * u.KT,
            "vs": b.persistence_preferred_vs_fpm * u.FPM,
            "alt": b.persistence_preferred_alt_ft * u.FT,
        },
    )


def tcas_table_of(t: TCASConf) -> TCASTable:
    return TCASTable(
        levels=tuple(
            SensitivityLevel(
                sl=lv.sl,
                alt_max=lv.alt_max_ft * u.FT,
                tau_ta=lv.tau_ta_s,
                dmod_ta=lv.dmod_ta_nmi * u.NMI,
                zthr_ta=lv.zthr_ta_ft * u.FT,
                tau_ra=lv.tau_ra_s,
                dmod_ra=lv.dmod_ra_nmi * u.NMI,
                zthr_ra=lv.zthr_ra_ft * u.FT,
                alim=lv.alim_ft * u.FT,
                hmd_ra=lv.hmd_ra_ft * u.FT,
            )
            for lv in t.levels
        ),
        hmd_filter=t.hmd_filter,
    )


def ra_logic_of(t: TCASConf) -> RALogic:
    r = t.ra
    return RALogic(
        ra_rate=r.rate_fpm * u.FPM,
        increase_rate=r.increase_rate_fpm * u.FPM,
        limits=tuple(-x * u.FPM for x in r.limits_fpm),
        delay_initial=r.delay_initial_s,
        delay_change=r.delay_change_s,
        accel_initial=r.accel_initial_g * u.G0,
        accel_change=r.accel_change_g * u.G0,
        descend_inhibit_alt=r.descend_inhibit_ft * u.FT,
        max_reversals=r.max_reversals,
    )


def plugin_resolver(solver: PluginConf, prefix="solver"):
    """The user's resolver object of a ``kind: plugin`` solver; ConfigError when it cannot be built
    or lacks the protocol's methods."""
    from hydra.errors import (
        InstantiationException,  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
    )
    from hydra.utils import instantiate  # lazy: start-up (hydra about 0.3 s to import), only this path needs it

    spec = dict(solver.resolver)
    no_nested_targets(spec, f"{prefix}.resolver")
    target = spec.get("_target_")
    expect(
        isinstance(target, str) and "." in target,
        f"{prefix}.resolver._target_",
        target,
        "the dotted path of a resolver class or factory (module.Name), importable on PYTHONPATH",
    )
    try:
        obj = instantiate(spec)
    except (InstantiationException, ImportError, TypeError, ValueError) as exc:
        raise ConfigError(
            f"{prefix}.resolver._target_: got {target!r}; cannot build it "
            f"({' '.join(str(exc).split())[:160]}); expected a resolver importable on PYTHONPATH"
        ) from None
    missing = [m for m in ("propose", "controller") if not callable(getattr(obj, m, None))]
    expect(
        not missing,
        f"{prefix}.resolver._target_",
        target,
        f"an object with propose(encounter) and controller(...) (models.air.resolution.resolvers.Resolver; lacks "
        f"{', '.join(missing)})",
    )
    return obj


def resolver_of(solver, bands: BandsParamsConf) -> ResolverParams:
    """A solver config (bands, TCAS or a plug-in) in SI; ``bands`` gives the value ranges of the stepping."""
    from models.air.resolution.resolvers import BandsResolver, TCASResolver  # the band search: not for config checks

    st = solver.step
    steps = (
        ("track", st.track_deg * u.DEG),
        ("gs", st.gs_kt * u.KT),
        ("vs", st.vs_fpm * u.FPM),
        ("alt", st.alt_ft * u.FT),
    )
    ranges = (
        ("gs", (bands.min_hs_kt * u.KT, bands.max_hs_kt * u.KT)),
        ("vs", (bands.min_vs_fpm * u.FPM, bands.max_vs_fpm * u.FPM)),
        ("alt", (bands.min_alt_ft * u.FT, bands.max_alt_ft * u.FT)),
    )
    tcas = isinstance(solver, TCASConf)
    man = None if tcas else solver.manoeuvre  # the RA brings its own timing (ra.delay_initial_s)
    if tcas:
        resolver = TCASResolver(name=solver.name, table=tcas_table_of(solver), logic=ra_logic_of(solver))
    elif isinstance(solver, PluginConf):
        resolver = plugin_resolver(solver)
    else:
        resolver = BandsResolver(
            name=solver.name,
            bands=bands_params_of(bands),
            start_wcs=2 if man.start == ManoeuvreStart.first_corrective else 1,
        )
    return ResolverParams(
        name=solver.name,
        kind=solver.kind,
        resolver=resolver,
        steps=steps,
        max_steps=int(st.max_steps),
        ranges=ranges,
        pilot_delay=float(man.pilot_delay_s) if man is not None else 0.0,
        edge_margin_steps=float(man.edge_margin_steps) if man is not None else 0.0,
    )


def recovery_of(r: RecoverConf) -> RecoveryParams:
    return RecoveryParams(
        step=float(r.step_s),
        max_steps=int(r.max_steps),
        rejoin_ahead=float(r.rejoin_ahead_s),
        early=r.hold == Hold.until_return,
    )
