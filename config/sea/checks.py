"""Range checks of the ``sea`` kind's groups (:mod:`config.sea.schema`): the scenario's ships, the USV, the
NMPC and its planner (built once to check it: :func:`planner_of`), the last-resort layer, the radar,
its track window and the PDAF validation; each failure one line naming the field."""

from __future__ import annotations

import functools

from config.checks import expect_plausible, no_nested_targets
from config.checks import non_negative as _nonneg
from config.checks import positive as _pos
from config.errors import ConfigError
from config.sea.schema import EmergencyConf, NMPCConf
from models.sea import nmpc, nmpc_codegen


def _ship_state(where: str, ship) -> None:
    """A ship's start: position, heading and speed a ship can have (config.checks.PLAUSIBLE)."""
    expect_plausible(f"{where}.x_m", ship.x_m, "ship position")
    expect_plausible(f"{where}.y_m", ship.y_m, "ship position")
    expect_plausible(f"{where}.heading_deg", ship.heading_deg, "heading")
    expect_plausible(f"{where}.speed_mps", ship.speed_mps, "ship speed")


PLANNER_METHODS = ("step", "layer_acted", "starboard_only")


def planner_of(s: NMPCConf):
    """The planner class of the sea loop, as Hydra builds it from ``solver.planner`` (``_partial_``: the
    loop passes the avoidance parameters, the path, the target ids and the speed); ConfigError when it
    cannot be built or lacks a :class:`models.sea.planner.Planner` method."""

    from hydra.errors import (
        InstantiationException,  # lazy: start-up (hydra about 0.3 s to import), only this path needs it
    )
    from hydra.utils import instantiate  # lazy: start-up (hydra about 0.3 s to import), only this path needs it

    spec = dict(s.planner)
    no_nested_targets(spec, "solver.planner")
    target = spec.get("_target_")
    if not (isinstance(target, str) and "." in target) or spec.get("_partial_") is not True:
        raise ConfigError(
            f"solver.planner: got {spec!r}; expected {{_target_: module.PlannerClass, _partial_: true}} "
            "(stages.sea.components.ColregsPlanner, or a class of your own on PYTHONPATH)"
        )
    try:
        built = instantiate(spec)
    except (InstantiationException, ImportError, TypeError, ValueError) as exc:
        raise ConfigError(
            f"solver.planner._target_: got {target!r}; cannot build it ({' '.join(str(exc).split())[:160]})"
        ) from None
    cls = built.func if isinstance(built, functools.partial) else built
    missing = [m for m in PLANNER_METHODS if not callable(getattr(cls, m, None))]
    if missing:
        raise ConfigError(
            f"solver.planner._target_: got {target!r}; expected a planner class with {', '.join(PLANNER_METHODS)} "
            f"(models.sea.planner.Planner; lacks {', '.join(missing)})"
        )
    return built


def validate(cfg) -> None:
    sc, v, s, d = cfg.scenario, cfg.vehicle, cfg.solver, cfg.detector
    planner_of(s)
    _pos("scenario.duration_s", sc.duration_s)
    if sc.random is not None:
        r = sc.random
        if sc.file is not None or sc.own is not None or sc.targets:
            raise ConfigError(
                "scenario.random: set with scenario.own / targets / file; expected only one source of "
                "ships (scenario=ship_random draws them)"
            )
        if not 1 <= r.n_targets <= 5:
            raise ConfigError(f"scenario.random.n_targets: got {r.n_targets!r}; expected 1 to 5 target ships")
        for name in ("own_speed_mps", "approach_m", "beyond_m", "speed_ratio_min", "min_start_separation_m"):
            _pos(f"scenario.random.{name}", getattr(r, name))
        expect_plausible("scenario.random.own_speed_mps", r.own_speed_mps, "ship speed")
        expect_plausible("scenario.random.speed_ratio_max", r.own_speed_mps * r.speed_ratio_max, "ship speed")
        for name in ("approach_m", "beyond_m", "spread_m", "miss_m"):
            expect_plausible(f"scenario.random.{name}", getattr(r, name), "ship position")
        for name in ("spread_m", "miss_m"):
            _nonneg(f"scenario.random.{name}", getattr(r, name))
        if not r.speed_ratio_min < r.speed_ratio_max:
            raise ConfigError(
                f"scenario.random.speed_ratio_min: got {r.speed_ratio_min!r}; expected less than "
                f"speed_ratio_max ({r.speed_ratio_max!r})"
            )
    elif sc.file is None:
        if sc.own is None:
            raise ConfigError("scenario.own: missing; expected the own ship, or an Imazu scenario.file")
        if not sc.own.waypoints:
            raise ConfigError("scenario.own.waypoints: empty; expected at least one global waypoint")
        if not sc.targets:
            raise ConfigError("scenario.targets: empty; expected at least one target ship")
        ids = [t.id for t in sc.targets]
        if len(set(ids)) != len(ids):
            raise ConfigError(f"scenario.targets: got ids {ids}; expected unique ids")
        for where, ship in [("scenario.own", sc.own)] + [
            (f"scenario.targets[{k}]", t) for k, t in enumerate(sc.targets)
        ]:
            _ship_state(where, ship)
        start = (sc.own.x_m, sc.own.y_m)
        for j, wp in enumerate(sc.own.waypoints):
            q = f"scenario.own.waypoints[{j}]"
            expect_plausible(f"{q}.x_m", wp.x_m, "ship position")
            expect_plausible(f"{q}.y_m", wp.y_m, "ship position")
            if (wp.x_m, wp.y_m) == start:
                raise ConfigError(
                    f"{q}: got ({wp.x_m}, {wp.y_m}); expected a waypoint away from the previous point of the path"
                )
            start = (wp.x_m, wp.y_m)
    elif sc.case is None:
        raise ConfigError("scenario.case: missing; expected the Imazu case number to load from scenario.file")
    _pos("scenario.scale_m_per_nm", sc.scale_m_per_nm)
    _pos("scenario.speed_mps_per_kn", sc.speed_mps_per_kn)
    for name in (
        "m1_kg",
        "m2_kg",
        "m3_kgm2",
        "d1_kgps",
        "d2_kgps",
        "d3_kgm2ps",
        "radius_m",
        "tau_u_max_n",
        "tau_r_max_nm",
    ):
        _pos(f"vehicle.{name}", getattr(v, name))
    if v.v_coupling_sign not in (-1.0, 1.0):
        raise ConfigError(
            f"vehicle.v_coupling_sign: got {v.v_coupling_sign!r}; expected -1 (standard) or +1 (as printed)"
        )
    if not v.tau_u_min_n < v.tau_u_max_n:
        raise ConfigError(f"vehicle.tau_u_min_n: got {v.tau_u_min_n!r}; expected less than tau_u_max_n")
    if s.horizon < 2:
        raise ConfigError(f"solver.horizon: got {s.horizon!r}; expected at least 2 steps")
    if s.max_iter < 1:
        raise ConfigError(f"solver.max_iter: got {s.max_iter!r}; expected at least 1 solver iteration")
    _pos("solver.tol", s.tol)
    _nonneg("solver.slack_weight", s.slack_weight)
    _pos("solver.cost_scale", s.cost_scale)
    _validate_codegen(s.codegen)
    _validate_nlp_solver(s.nlp_solver)
    _validate_tracking(d, "detector")
    _pos("detector.period_s", d.period_s)
    _validate_window(d.track_window)
    val = d.validation
    _validate_tracking(val, "detector.validation")
    _pos("detector.validation.ts_s", val.ts_s)
    if val.runs < 1:
        raise ConfigError(f"detector.validation.runs: got {val.runs!r}; expected at least 1 run")
    if val.steps < 1:
        raise ConfigError(f"detector.validation.steps: got {val.steps!r}; expected at least 1 step")
    if len(val.x0) != 4:
        raise ConfigError(f"detector.validation.x0: got {list(val.x0)}; expected 4 values (x, y, vx, vy)")
    for name in (
        "ts_s",
        "d_cpa_m",
        "t_cpa_s",
        "stand_on_act_s",
        "d_th_m",
        "tangent_reached_m",
        "goal_reached_m",
        "mu_init",
        "ipopt_warm_start_push",
    ):
        _pos(f"solver.{name}", getattr(s, name))
    for name in (
        "q_u",
        "q_v",
        "q_r",
        "q_x",
        "q_y",
        "q_psi",
        "r_tau_u",
        "r_tau_r",
        "safety_boundary_m",
        "target_radius_m",
        "tangent_margin_m",
        "clearance_margin_m",
    ):
        _nonneg(f"solver.{name}", getattr(s, name))
    _validate_emergency(s.emergency)


def _validate_window(w):
    if w.scans < 3:
        raise ConfigError(f"detector.track_window.scans: got {w.scans!r}; expected at least 3 scans")
    if not 2 <= w.restart_support <= w.scans:
        raise ConfigError(
            f"detector.track_window.restart_support: got {w.restart_support!r}; expected 2 to scans ({w.scans})"
        )
    if w.refine_passes < 1:
        raise ConfigError(f"detector.track_window.refine_passes: got {w.refine_passes!r}; expected at least 1")
    for name in ("restart_margin", "inlier_sigma", "max_speed_mps"):
        _pos(f"detector.track_window.{name}", getattr(w, name))


def _validate_nlp_solver(name):

    if name not in nmpc.SOLVERS:
        raise ConfigError(f"solver.nlp_solver: got {name!r}; expected one of {', '.join(nmpc.SOLVERS)}")


def _validate_codegen(level):

    if level != "off" and level not in nmpc_codegen.LEVELS:
        raise ConfigError(
            f"solver.codegen: got {level!r}; expected off or a gcc level ({', '.join(nmpc_codegen.LEVELS)})"
        )
    if level != "off" and nmpc_codegen.compiler() is None:
        raise ConfigError(
            f"solver.codegen: {level} compiles the NMPC to C but no C compiler was found (cc/gcc on "
            "PATH, or $CC); install one or set solver.codegen=off"
        )


def _validate_emergency(e: EmergencyConf, prefix="solver.emergency"):
    for name in ("horizon_s", "dt_s", "k_p_nm_per_rad"):
        _pos(f"{prefix}.{name}", getattr(e, name))
    for name in ("trigger_margin_m", "release_margin_m", "goal_margin_m", "gain_m", "k_d_nms_per_rad", "track_sigma_k"):
        _nonneg(f"{prefix}.{name}", getattr(e, name))
    if e.dt_s > e.horizon_s:
        raise ConfigError(f"{prefix}.dt_s: got {e.dt_s!r}; expected at most horizon_s ({e.horizon_s})")
    if e.release_margin_m < e.trigger_margin_m:
        raise ConfigError(
            f"{prefix}.release_margin_m: got {e.release_margin_m!r}; expected at least "
            f"trigger_margin_m ({e.trigger_margin_m})"
        )
    if e.goal_margin_m < e.trigger_margin_m:
        raise ConfigError(
            f"{prefix}.goal_margin_m: got {e.goal_margin_m!r}; expected at least trigger_margin_m "
            f"({e.trigger_margin_m})"
        )
    if not e.heading_offsets_deg or any(not -180 <= a <= 180 for a in e.heading_offsets_deg):
        raise ConfigError(
            f"{prefix}.heading_offsets_deg: got {list(e.heading_offsets_deg)}; expected angles in [-180, 180] deg"
        )
    if not e.surge_fractions or any(not 0 <= f <= 1 for f in e.surge_fractions):
        raise ConfigError(f"{prefix}.surge_fractions: got {list(e.surge_fractions)}; expected fractions in [0, 1]")
    if any(not 0 <= f <= 1 for f in e.overtaken_surge_fractions):
        raise ConfigError(
            f"{prefix}.overtaken_surge_fractions: got {list(e.overtaken_surge_fractions)}; expected "
            "fractions in [0, 1] (or an empty list)"
        )


def _validate_tracking(p, prefix):
    """Radar and PDAF values shared by the simulation's detector and the Table 3 validation run."""
    for name in ("clutter_density", "accel_sd_mps2", "q_factor"):
        _nonneg(f"{prefix}.{name}", getattr(p, name))
    for name in ("clutter_half_width_m", "r_sd_m", "p0", "gate_gamma"):
        _pos(f"{prefix}.{name}", getattr(p, name))
    for name in ("p_detect", "p_gate"):
        pv = getattr(p, name)
        if not 0 < pv <= 1:
            raise ConfigError(f"{prefix}.{name}: got {pv!r}; expected a probability in (0, 1]")
    if p.clutter_center not in ("measurement", "truth"):
        raise ConfigError(f"{prefix}.clutter_center: got {p.clutter_center!r}; expected measurement or truth")
