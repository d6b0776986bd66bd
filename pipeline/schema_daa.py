"""Schemas of the airspace resolvers: DAIDALUS bands (``solver/daidalus_bands``)
and TCAS II (``solver/tcas2``), their range checks and their SI conversion."""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Dict, List

from omegaconf import MISSING

from models import units as u
from models.bands import BandsParams
from models.tcas import RALogic, SensitivityLevel, TCASTable
from pipeline.checks import expect, non_negative, positive

REGIONS = ("NEAR", "MID", "FAR")
_CONF = __import__("pathlib").Path(__file__).resolve().parent.parent / "conf" / "solver"
DEFAULT_BANDS = _CONF / "daidalus_bands.yaml"
DEFAULT_TCAS = _CONF / "tcas2.yaml"


@dataclass
class StepConf:
    """How far a still-conflicting resolution is pushed per re-simulation (SPEC A6)."""

    alt_ft: float = 100.0
    track_deg: float = 1.0
    gs_kt: float = 5.0
    vs_fpm: float = 100.0
    max_steps: int = 40


@dataclass
class BandsConf:
    name: str = MISSING
    kind: str = "daidalus_bands"
    kinematic: bool = True
    lookahead_s: float = 180.0
    left_hdir_deg: float = 180.0
    right_hdir_deg: float = 180.0
    min_hs_kt: float = 10.0
    max_hs_kt: float = 700.0
    min_vs_fpm: float = -6000.0
    max_vs_fpm: float = 6000.0
    min_alt_ft: float = 100.0
    max_alt_ft: float = 50000.0
    step_hdir_deg: float = 1.0
    step_hs_kt: float = 5.0
    step_vs_fpm: float = 100.0
    step_alt_ft: float = 100.0
    turn_rate_deg_s: float = 3.0
    horizontal_accel_mps2: float = 2.0
    vertical_accel_g: float = 0.25
    vertical_rate_fpm: float = 500.0
    recovery_hdir: bool = True
    recovery_hs: bool = True
    recovery_vs: bool = True
    recovery_alt: bool = True
    min_horizontal_recovery_nmi: float = 0.66
    min_vertical_recovery_ft: float = 450.0
    ca_bands: bool = True
    ca_factor: float = 0.1
    horizontal_nmac_ft: float = 500.0
    vertical_nmac_ft: float = 100.0
    recovery_stability_time_s: float = 3.0
    corrective_region: str = "MID"
    step: StepConf = field(default_factory=StepConf)


@dataclass
class SLConf:
    sl: int = MISSING
    alt_max_ft: float = MISSING
    tau_ta_s: float = MISSING
    dmod_ta_nmi: float = MISSING
    zthr_ta_ft: float = MISSING
    tau_ra_s: float = MISSING
    dmod_ra_nmi: float = MISSING
    zthr_ra_ft: float = MISSING
    alim_ft: float = MISSING
    hmd_ra_ft: float = MISSING


@dataclass
class RAConf:
    rate_fpm: float = 1500.0
    increase_rate_fpm: float = 2500.0
    limits_fpm: List[float] = field(default_factory=lambda: [2000.0, 1000.0, 500.0, 0.0])
    delay_initial_s: float = 5.0
    delay_change_s: float = 2.5
    accel_initial_g: float = 0.25
    accel_change_g: float = 0.35
    descend_inhibit_ft: float = 1100.0
    max_reversals: int = 1


@dataclass
class TCASConf:
    name: str = MISSING
    kind: str = "tcas2"
    lookahead_s: float = 60.0
    hmd_filter: bool = True
    levels: List[SLConf] = field(default_factory=list)
    ra: RAConf = field(default_factory=RAConf)
    step: StepConf = field(default_factory=StepConf)


@dataclass
class RankConf:
    """F_rank per resolution (thesis ch. 4 after NASA GRACE; altitude and TCAS ranks are ours)."""

    track_right: float = 0.0
    track_left: float = 1.0
    vs_up: float = 2.0
    vs_down: float = 3.0
    gs_down: float = 4.0
    gs_up: float = 5.0
    alt_up: float = 2.0
    alt_down: float = 3.0
    tcas_ra: float = 2.0


@dataclass
class CostConf:
    name: str = "thesis"
    w_rank: float = 0.1
    w_ht: float = 0.5
    w_wcs: float = 1.0
    lookahead_s: float = 180.0  # T_lookahead of F_ht
    conflict_wcs: int = 4  # a flight "still conflicts" when its WCS reaches this score after the alert
    rank: RankConf = field(default_factory=RankConf)
    published: Dict[str, Dict[str, float]] = field(default_factory=dict)  # thesis Tables 5-13 costs


@dataclass
class RecoverConf:
    step_s: float = 5.0  # return-time search step around the CPA
    max_steps: int = 24  # bound of the search in each direction
    rejoin_ahead_s: float = 60.0  # rejoin waypoint: the route position this long after the return starts


def validate_step(st: StepConf, prefix):
    for name in ("alt_ft", "track_deg", "gs_kt", "vs_fpm"):
        positive(f"{prefix}.step.{name}", getattr(st, name))
    expect(st.max_steps >= 0, f"{prefix}.step.max_steps", st.max_steps, "a count >= 0")


def validate_cost(c: CostConf, prefix="cost"):
    for name in ("w_rank", "w_ht", "w_wcs"):
        non_negative(f"{prefix}.{name}", getattr(c, name))
    positive(f"{prefix}.lookahead_s", c.lookahead_s)
    expect(1 <= c.conflict_wcs <= 4, f"{prefix}.conflict_wcs", c.conflict_wcs, "a WCS in 1..4")


def validate_recover(r: RecoverConf, prefix="recover"):
    positive(f"{prefix}.step_s", r.step_s)
    non_negative(f"{prefix}.rejoin_ahead_s", r.rejoin_ahead_s)
    expect(r.max_steps >= 0, f"{prefix}.max_steps", r.max_steps, "a count >= 0")


def validate_bands(b: BandsConf, prefix="solver"):
    for name in ("lookahead_s", "step_hdir_deg", "step_hs_kt", "step_vs_fpm", "step_alt_ft",
                 "min_horizontal_recovery_nmi", "min_vertical_recovery_ft", "horizontal_nmac_ft",
                 "vertical_nmac_ft"):
        positive(f"{prefix}.{name}", getattr(b, name))
    for name in ("turn_rate_deg_s", "horizontal_accel_mps2", "vertical_accel_g", "vertical_rate_fpm",
                 "recovery_stability_time_s", "min_hs_kt"):
        non_negative(f"{prefix}.{name}", getattr(b, name))
    expect(0 < b.left_hdir_deg <= 180, f"{prefix}.left_hdir_deg", b.left_hdir_deg, "a value in (0, 180]")
    expect(0 < b.right_hdir_deg <= 180, f"{prefix}.right_hdir_deg", b.right_hdir_deg, "a value in (0, 180]")
    expect(b.min_hs_kt < b.max_hs_kt, f"{prefix}.min_hs_kt", b.min_hs_kt, f"less than max_hs_kt ({b.max_hs_kt})")
    expect(b.min_vs_fpm < b.max_vs_fpm, f"{prefix}.min_vs_fpm", b.min_vs_fpm, f"less than max_vs_fpm ({b.max_vs_fpm})")
    expect(b.min_alt_ft < b.max_alt_ft, f"{prefix}.min_alt_ft", b.min_alt_ft,
           f"less than max_alt_ft ({b.max_alt_ft})")
    expect(0 <= b.ca_factor < 1, f"{prefix}.ca_factor", b.ca_factor, "a value in [0, 1)")
    expect(b.corrective_region in REGIONS, f"{prefix}.corrective_region", b.corrective_region,
           "one of NEAR, MID, FAR")
    validate_step(b.step, prefix)


def validate_tcas(t: TCASConf, prefix="solver"):
    positive(f"{prefix}.lookahead_s", t.lookahead_s)
    expect(len(t.levels) >= 1, f"{prefix}.levels", len(t.levels), "at least one sensitivity level")
    last = -math.inf
    for k, lv in enumerate(t.levels):
        p = f"{prefix}.levels[{k}]"
        expect(lv.alt_max_ft > last, f"{p}.alt_max_ft", lv.alt_max_ft, f"greater than the previous level's ({last})")
        last = lv.alt_max_ft
        for name in ("tau_ta_s", "dmod_ta_nmi", "zthr_ta_ft", "tau_ra_s", "dmod_ra_nmi", "zthr_ra_ft", "alim_ft",
                     "hmd_ra_ft"):
            non_negative(f"{p}.{name}", getattr(lv, name))
    r = t.ra
    for name in ("rate_fpm", "increase_rate_fpm", "accel_initial_g", "accel_change_g"):
        positive(f"{prefix}.ra.{name}", getattr(r, name))
    for name in ("delay_initial_s", "delay_change_s", "descend_inhibit_ft"):
        non_negative(f"{prefix}.ra.{name}", getattr(r, name))
    expect(r.increase_rate_fpm > r.rate_fpm, f"{prefix}.ra.increase_rate_fpm", r.increase_rate_fpm,
           f"greater than rate_fpm ({r.rate_fpm})")
    expect(all(x >= 0 for x in r.limits_fpm) and list(r.limits_fpm) == sorted(r.limits_fpm, reverse=True),
           f"{prefix}.ra.limits_fpm", list(r.limits_fpm), "non-negative limits, weakest (largest) first")
    expect(r.max_reversals >= 0, f"{prefix}.ra.max_reversals", r.max_reversals, "a count >= 0")
    validate_step(t.step, prefix)


def bands_params_of(b: BandsConf, kinematic=None) -> BandsParams:
    """SI band parameters; ``kinematic`` overrides the config's choice."""
    prm = BandsParams(
        lookahead=b.lookahead_s, left_hdir=b.left_hdir_deg * u.DEG, right_hdir=b.right_hdir_deg * u.DEG,
        hs_min=b.min_hs_kt * u.KT, hs_max=b.max_hs_kt * u.KT, vs_min=b.min_vs_fpm * u.FPM, vs_max=b.max_vs_fpm * u.FPM,
        alt_min=b.min_alt_ft * u.FT, alt_max=b.max_alt_ft * u.FT, hdir_step=b.step_hdir_deg * u.DEG,
        hs_step=b.step_hs_kt * u.KT, vs_step=b.step_vs_fpm * u.FPM, alt_step=b.step_alt_ft * u.FT,
        turn_rate=b.turn_rate_deg_s * u.DEG, horizontal_accel=b.horizontal_accel_mps2,
        vertical_accel=b.vertical_accel_g * u.G0, vertical_rate=b.vertical_rate_fpm * u.FPM,
        recovery=(b.recovery_hdir, b.recovery_hs, b.recovery_vs, b.recovery_alt),
        min_horizontal_recovery=b.min_horizontal_recovery_nmi * u.NMI,
        min_vertical_recovery=b.min_vertical_recovery_ft * u.FT, ca_bands=b.ca_bands, ca_factor=b.ca_factor,
        horizontal_nmac=b.horizontal_nmac_ft * u.FT, vertical_nmac=b.vertical_nmac_ft * u.FT,
        recovery_stability=b.recovery_stability_time_s, corrective_region=b.corrective_region)
    use_kin = b.kinematic if kinematic is None else kinematic
    return prm if use_kin else prm.instantaneous()


def tcas_table_of(t: TCASConf) -> TCASTable:
    return TCASTable(levels=tuple(
        SensitivityLevel(sl=lv.sl, alt_max=lv.alt_max_ft * u.FT, tau_ta=lv.tau_ta_s, dmod_ta=lv.dmod_ta_nmi * u.NMI,
                         zthr_ta=lv.zthr_ta_ft * u.FT, tau_ra=lv.tau_ra_s, dmod_ra=lv.dmod_ra_nmi * u.NMI,
                         zthr_ra=lv.zthr_ra_ft * u.FT, alim=lv.alim_ft * u.FT, hmd_ra=lv.hmd_ra_ft * u.FT)
        for lv in t.levels), hmd_filter=t.hmd_filter)


def ra_logic_of(t: TCASConf) -> RALogic:
    r = t.ra
    return RALogic(ra_rate=r.rate_fpm * u.FPM, increase_rate=r.increase_rate_fpm * u.FPM,
                   limits=tuple(-x * u.FPM for x in r.limits_fpm), delay_initial=r.delay_initial_s,
                   delay_change=r.delay_change_s, accel_initial=r.accel_initial_g * u.G0,
                   accel_change=r.accel_change_g * u.G0, descend_inhibit_alt=r.descend_inhibit_ft * u.FT,
                   max_reversals=r.max_reversals)


def load(path, cls, validator):
    """A group YAML file (its Hydra defaults list dropped) merged into ``cls`` and validated."""
    from pathlib import Path

    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    from pipeline.errors import ConfigError, UserError, one_line

    path = Path(path)
    if not path.is_file():
        raise UserError(f"{path}: no such file")
    try:
        data = OmegaConf.load(path)
        data.pop("defaults", None)
        obj = OmegaConf.to_object(OmegaConf.merge(OmegaConf.structured(cls), data))
    except OmegaConfBaseException as exc:
        raise ConfigError(f"{path.name}: {getattr(exc, 'full_key', '')}: {one_line(getattr(exc, 'msg', str(exc)))}") \
            from None
    validator(obj, prefix=path.stem)
    return obj
