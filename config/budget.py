"""Size budget: a run's largest arrays, estimated from its config before anything is allocated.

A run whose estimate exceeds ``limits.memory_gib`` (conf/config.yaml) is refused with one line
naming the field that makes it large, instead of being accepted and then running out of memory
(or for days) -- ``scenario.duration_s=1e12``, ``detector.clutter_density=1e3``,
``scenario.monte_carlo.samples=1e12``.  The estimates count the arrays each kind keeps for the
whole run (8-byte floats):

* air: ``(T + 1) * n * 8`` trajectory values and ``(T + 1) * n (n - 1) / 2 * 24`` per pair-step
  alert values, ``T = t_max / dt``;
* traffic: ``(T + 1) * 16`` per-step metrics plus the ``n * 40`` aircraft states;
* sea: every radar scan kept for the figures, ``(duration / period) * (targets + clutter) * 2``
  with ``clutter = density * (2 half width)^2`` points per scan; the track window's hypotheses,
  ``4 m^2 * 2 + m^3 K`` for ``m = 1 + clutter`` points in each of ``K`` scans; the PDAF
  validation runs like the scans;
* ground: ``samples * 10`` Monte Carlo values (the grid, whose extent comes from the census
  region, is checked against the same budget once the region is read: ``max_cells``).
"""

from __future__ import annotations

from dataclasses import dataclass

from omegaconf import MISSING

from config.air.schema import ScenarioConf
from config.errors import ConfigError
from config.ground import schema as ground
from config.safety import schema as safety
from config.sea import schema as sea
from config.traffic import schema as traffic

GIB = 1024.0**3
GROUND_BYTES_PER_CELL = 160  # zone, residents, cars, cover, exposure, risk and the FFT's padded planes
SAFETY_FLOATS_PER_STEP = 100  # per encounter and second: two tracks, rate bins and values, two flights, DWC temporaries


@dataclass
class LimitsConf:
    memory_gib: float = MISSING
    """the largest arrays a run may plan for"""


def validate(limits: LimitsConf) -> None:
    if not 0.01 <= limits.memory_gib <= 1e5:
        raise ConfigError(
            f"limits.memory_gib: got {limits.memory_gib!r}; expected a memory budget in [0.01, 100000] GiB"
        )


def _refuse(field: str, value, need: float, what: str, limit_gib: float):
    raise ConfigError(
        f"{field}: got {value!r}; the run would keep {what} ({need / GIB:.3g} GiB) over "
        f"limits.memory_gib = {limit_gib:g}; expected a smaller run (or a larger limits.memory_gib)"
    )


def check(cfg) -> None:
    """ConfigError naming the field that makes the run too large for ``cfg.limits.memory_gib``."""

    limit = cfg.limits.memory_gib * GIB
    sc = cfg.scenario
    if isinstance(sc, ScenarioConf):
        fixed = sc.duration_s is not None
        t_max = sc.duration_s if fixed else sc.max_duration_s
        steps = t_max / sc.dt_s + 1
        n = len(sc.aircraft)
        need = steps * (n * 8 + n * (n - 1) / 2 * 24) * 8
        if need > limit:
            _refuse(
                "scenario.duration_s" if fixed else "scenario.max_duration_s",
                t_max,
                need,
                f"{steps:.3g} steps x {n} aircraft",
                cfg.limits.memory_gib,
            )
    elif isinstance(sc, traffic.TrafficScenarioConf):
        steps = sc.duration_s / sc.dt_s + 1
        need = (steps * 16 + (sc.n_aircraft or 0) * 40) * 8
        if need > limit:
            _refuse("scenario.duration_s", sc.duration_s, need, f"{steps:.3g} steps of metrics", cfg.limits.memory_gib)
    elif isinstance(sc, safety.SafetyScenarioConf):
        cells = sc.n_encounters * (sc.duration_s + 1)
        need = cells * SAFETY_FLOATS_PER_STEP * 8
        if need > limit:
            _refuse(
                "scenario.n_encounters",
                sc.n_encounters,
                need,
                f"{sc.n_encounters} encounters x {sc.duration_s + 1} steps in one batch (more batches: scenario.n_batches)",
                cfg.limits.memory_gib,
            )
    elif isinstance(sc, sea.SeaScenarioConf):
        d = cfg.detector
        targets = sc.random.n_targets if sc.random is not None else max(len(sc.targets), 5)
        clutter = d.clutter_density * (2 * d.clutter_half_width_m) ** 2
        scans = sc.duration_s / d.period_s + 1
        need = scans * (targets + clutter) * 2 * 8
        if need > limit:
            field = "detector.clutter_density" if clutter > targets else "scenario.duration_s"
            _refuse(
                field,
                d.clutter_density if clutter > targets else sc.duration_s,
                need,
                f"{scans:.3g} radar scans of {targets + clutter:.3g} points",
                cfg.limits.memory_gib,
            )
        tw = d.track_window
        if tw.enabled:  # every pair of the two newest and oldest scans' points, scored against the window
            m = 1 + clutter
            need = (4 * m * m * 2 + m * m * tw.scans * m) * 8
            if need > limit:
                _refuse(
                    "detector.clutter_density",
                    d.clutter_density,
                    need,
                    f"{m * m:.3g} track hypotheses over {tw.scans} scans of {m:.3g} points",
                    cfg.limits.memory_gib,
                )
        val = d.validation
        v_clutter = val.clutter_density * (2 * val.clutter_half_width_m) ** 2
        need = val.runs * val.steps * (1 + v_clutter) * 2 * 8
        if need > limit:
            _refuse(
                "detector.validation.clutter_density",
                val.clutter_density,
                need,
                f"{val.runs} x {val.steps} scans of {1 + v_clutter:.3g} points",
                cfg.limits.memory_gib,
            )
    elif isinstance(sc, ground.GroundScenarioConf):
        need = sc.monte_carlo.samples * 10 * 8
        if need > limit:
            _refuse(
                "scenario.monte_carlo.samples",
                sc.monte_carlo.samples,
                need,
                "one value per sample and draw",
                cfg.limits.memory_gib,
            )


def ground_max_cells(cfg) -> int:
    """Grid cells the ground kind may allocate within the budget."""
    return int(cfg.limits.memory_gib * GIB / GROUND_BYTES_PER_CELL)
