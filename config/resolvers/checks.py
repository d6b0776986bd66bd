"""Range checks of the resolvers' groups (:mod:`config.resolvers.schema`: bands, TCAS II, cost,
recovery) and the loading of a user's parameter file into one of them, validated as it is read."""

from __future__ import annotations

import math
from pathlib import Path

from config.checks import expect, non_negative, positive
from config.errors import ConfigError, InputError, one_line
from config.resolvers.schema import (
    REGIONS,
    BandsConf,
    BandsParamsConf,
    CostConf,
    RecoverConf,
    StepConf,
    TCASConf,
    TCASTableConf,
)


def validate_step(st: StepConf, prefix):
    for name in ("alt_ft", "track_deg", "gs_kt", "vs_fpm"):
        positive(f"{prefix}.step.{name}", getattr(st, name))
    expect(st.max_steps >= 0, f"{prefix}.step.max_steps", st.max_steps, "a count >= 0")


def validate_cost(c: CostConf, prefix="cost"):
    for name in ("w_rank", "w_ht", "w_wcs"):
        non_negative(f"{prefix}.{name}", getattr(c, name))
    positive(f"{prefix}.lookahead_s", c.lookahead_s)
    expect(1 <= c.conflict_wcs <= 4, f"{prefix}.conflict_wcs", c.conflict_wcs, "a WCS in 1..4")
    expect(c.wcs_from in ("manoeuvre", "alert"), f"{prefix}.wcs_from", c.wcs_from, "manoeuvre or alert")
    expect(c.wcs_until in ("end", "return"), f"{prefix}.wcs_until", c.wcs_until, "end or return")


def validate_recover(r: RecoverConf, prefix="recover"):
    positive(f"{prefix}.step_s", r.step_s)
    non_negative(f"{prefix}.rejoin_ahead_s", r.rejoin_ahead_s)
    expect(r.max_steps >= 0, f"{prefix}.max_steps", r.max_steps, "a count >= 0")


MAX_BAND_CANDIDATES = 100_000  # per band dimension: a grid finer than that is refused (memory and time)


def validate_bands(b: BandsParamsConf, prefix="solver"):
    for name in (
        "lookahead_s",
        "step_hdir_deg",
        "step_hs_kt",
        "step_vs_fpm",
        "step_alt_ft",
        "min_horizontal_recovery_nmi",
        "min_vertical_recovery_ft",
        "horizontal_nmac_ft",
        "vertical_nmac_ft",
    ):
        positive(f"{prefix}.{name}", getattr(b, name))
    for name in (
        "turn_rate_deg_s",
        "horizontal_accel_mps2",
        "vertical_accel_g",
        "vertical_rate_fpm",
        "recovery_stability_time_s",
        "min_hs_kt",
    ):
        non_negative(f"{prefix}.{name}", getattr(b, name))
    for name, low, high, unit in (  # the bands' ranges: what an aircraft can fly
        ("min_hs_kt", 0.0, 2000.0, "kt"),
        ("max_hs_kt", 0.0, 2000.0, "kt"),
        ("min_vs_fpm", -30000.0, 30000.0, "fpm"),
        ("max_vs_fpm", -30000.0, 30000.0, "fpm"),
        ("min_alt_ft", -2000.0, 100000.0, "ft"),
        ("max_alt_ft", -2000.0, 100000.0, "ft"),
    ):
        x = getattr(b, name)
        expect(low <= x <= high, f"{prefix}.{name}", x, f"a value in [{low:g}, {high:g}] {unit}")
    for name, low, high, unit in (  # 0 is DAIDALUS's instantaneous bands; a tiny rate never reaches a candidate
        ("turn_rate_deg_s", 0.1, 30.0, "deg/s"),
        ("horizontal_accel_mps2", 0.01, 20.0, "m/s^2"),
        ("vertical_accel_g", 0.001, 2.0, "g"),
    ):
        x = getattr(b, name)
        expect(
            x == 0 or low <= x <= high,
            f"{prefix}.{name}",
            x,
            f"0 (instantaneous) or a value in [{low:g}, {high:g}] {unit}",
        )
    for name, span in (  # the size budget of a band grid: candidates per dimension
        ("step_hdir_deg", 360.0),
        ("step_hs_kt", b.max_hs_kt - b.min_hs_kt),
        ("step_vs_fpm", b.max_vs_fpm - b.min_vs_fpm),
        ("step_alt_ft", b.max_alt_ft - b.min_alt_ft),
    ):
        step = getattr(b, name)
        expect(
            step <= 0 or span / step <= MAX_BAND_CANDIDATES,
            f"{prefix}.{name}",
            step,
            f"a step of at least {span / MAX_BAND_CANDIDATES:.3g} (at most {MAX_BAND_CANDIDATES} candidates over the range)",
        )
    expect(0 < b.left_hdir_deg <= 180, f"{prefix}.left_hdir_deg", b.left_hdir_deg, "a value in (0, 180]")
    expect(0 < b.right_hdir_deg <= 180, f"{prefix}.right_hdir_deg", b.right_hdir_deg, "a value in (0, 180]")
    expect(b.min_hs_kt < b.max_hs_kt, f"{prefix}.min_hs_kt", b.min_hs_kt, f"less than max_hs_kt ({b.max_hs_kt})")
    expect(b.min_vs_fpm < b.max_vs_fpm, f"{prefix}.min_vs_fpm", b.min_vs_fpm, f"less than max_vs_fpm ({b.max_vs_fpm})")
    expect(b.min_alt_ft < b.max_alt_ft, f"{prefix}.min_alt_ft", b.min_alt_ft, f"less than max_alt_ft ({b.max_alt_ft})")
    for name in PERSISTENCE_FIELDS:
        if getattr(b, name) is not None or b.bands_persistence:
            non_negative(f"{prefix}.{name}", getattr(b, name))
    expect(0 <= b.ca_factor < 1, f"{prefix}.ca_factor", b.ca_factor, "a value in [0, 1)")
    expect(b.corrective_region in REGIONS, f"{prefix}.corrective_region", b.corrective_region, "one of NEAR, MID, FAR")
    if isinstance(b, BandsConf):
        validate_step(b.step, prefix)
        non_negative(f"{prefix}.manoeuvre.pilot_delay_s", b.manoeuvre.pilot_delay_s)
        non_negative(f"{prefix}.manoeuvre.edge_margin_steps", b.manoeuvre.edge_margin_steps)


PERSISTENCE_FIELDS = (
    "persistence_preferred_hdir_deg",
    "persistence_preferred_hs_kt",
    "persistence_preferred_vs_fpm",
    "persistence_preferred_alt_ft",
)
INTRUDER_UNREAD = ("lookahead_s", "ra.table3_climb_max_fpm", "ra.table3_maintain_max_fpm")
"""The TCAS table's fields an intruder's TCAS (the safety kind) does not read."""


def validate_tcas(t: TCASTableConf, prefix="solver", intruder: bool = False):
    """A TCAS table; ``intruder`` (an intruder's TCAS in the safety kind): :data:`INTRUDER_UNREAD` null."""
    for key in INTRUDER_UNREAD:
        v = t
        for part in key.split("."):
            v = getattr(v, part)
        if intruder:
            expect(v is None, f"{prefix}.{key}", v, "null for an intruder's TCAS (it never reads it)")
        else:
            expect(v is not None, f"{prefix}.{key}", None, "a value")
    if intruder:
        _validate_tcas_logic(t, prefix)
        return
    positive(f"{prefix}.lookahead_s", t.lookahead_s)
    _validate_tcas_logic(t, prefix)


def _validate_tcas_logic(t: TCASTableConf, prefix: str):
    expect(len(t.levels) >= 1, f"{prefix}.levels", len(t.levels), "at least one sensitivity level")
    last = -math.inf
    for k, lv in enumerate(t.levels):
        p = f"{prefix}.levels[{k}]"
        expect(lv.alt_max_ft > last, f"{p}.alt_max_ft", lv.alt_max_ft, f"greater than the previous level's ({last})")
        last = lv.alt_max_ft
        for name in (
            "tau_ta_s",
            "dmod_ta_nmi",
            "zthr_ta_ft",
            "tau_ra_s",
            "dmod_ra_nmi",
            "zthr_ra_ft",
            "alim_ft",
            "hmd_ra_ft",
        ):
            non_negative(f"{p}.{name}", getattr(lv, name))
    r = t.ra
    for name in ("rate_fpm", "increase_rate_fpm", "accel_initial_g", "accel_change_g"):
        positive(f"{prefix}.ra.{name}", getattr(r, name))
    for name in ("delay_initial_s", "delay_change_s", "descend_inhibit_ft"):
        non_negative(f"{prefix}.ra.{name}", getattr(r, name))
    expect(
        r.increase_rate_fpm > r.rate_fpm,
        f"{prefix}.ra.increase_rate_fpm",
        r.increase_rate_fpm,
        f"greater than rate_fpm ({r.rate_fpm})",
    )
    expect(
        all(x >= 0 for x in r.limits_fpm) and list(r.limits_fpm) == sorted(r.limits_fpm, reverse=True),
        f"{prefix}.ra.limits_fpm",
        list(r.limits_fpm),
        "non-negative limits, weakest (largest) first",
    )
    expect(r.max_reversals >= 0, f"{prefix}.ra.max_reversals", r.max_reversals, "a count >= 0")
    if isinstance(t, TCASConf):
        validate_step(t.step, prefix)


def load(path, cls, validator, prefix=None):
    """A user's parameter file (YAML of one group's values, e.g. ``replay daa --solver``) merged
    into ``cls`` and validated.  Project configs are composed by Hydra, never read here."""

    from omegaconf import OmegaConf  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it
    from omegaconf.errors import (
        OmegaConfBaseException,  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it
    )

    path = Path(path)
    if not path.is_file():
        raise InputError(f"{path}: no such file")
    try:
        data = OmegaConf.load(path)
        if not isinstance(data, dict) and not OmegaConf.is_dict(data):
            raise InputError(f"{path}: expected a YAML mapping of {cls.__name__} values")
        data.pop("defaults", None)
        obj = OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(cls), data))
    except OmegaConfBaseException as exc:
        raise ConfigError(
            f"{path.name}: {getattr(exc, 'full_key', '')}: {one_line(getattr(exc, 'msg', str(exc)))}"
        ) from None
    except (UnicodeDecodeError, ValueError) as exc:
        raise InputError(f"{path}: not a YAML file of {cls.__name__} values ({type(exc).__name__})") from None
    validator(obj, prefix=prefix or path.stem)
    return obj


def from_container(data: dict, cls, validator, prefix: str):
    """A composed group (plain dict) as a validated ``cls`` instance."""
    from omegaconf import OmegaConf  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it
    from omegaconf.errors import (
        OmegaConfBaseException,  # lazy: start-up (omegaconf about 0.1 s to import), only this path needs it
    )

    try:
        obj = OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(cls), data))
    except OmegaConfBaseException as exc:
        raise ConfigError(
            f"{prefix}.{getattr(exc, 'full_key', '')}: {one_line(getattr(exc, 'msg', str(exc)))}"
        ) from None
    validator(obj, prefix=prefix)
    return obj
