"""The sea kind's config turned into the SI parameter objects of ``models.sea`` (ship, NMPC,
avoidance, last-resort layer, radar and its track window); the schema and its checks are
:mod:`config.sea.schema`."""

from __future__ import annotations

from config.sea.schema import NMPCConf, RadarConf, USVConf
from models.sea.colregs import AvoidanceParams
from models.sea.emergency import EmergencyParams
from models.sea.nmpc import NMPCSettings
from models.sea.radar import RadarParams, ValidationRun
from models.sea.track_window import WindowParams
from models.sea.usv import USVParams


def usv_of(v: USVConf):

    return USVParams(v.m1_kg, v.m2_kg, v.m3_kgm2, v.d1_kgps, v.d2_kgps, v.d3_kgm2ps, v.v_coupling_sign)


def avoidance_of(v: USVConf, s: NMPCConf):

    return AvoidanceParams(
        radius_m=v.radius_m,
        target_radius_m=s.target_radius_m,
        safety_boundary_m=s.safety_boundary_m,
        tangent_margin_m=s.tangent_margin_m,
        d_cpa_m=s.d_cpa_m,
        t_cpa_s=s.t_cpa_s,
        stand_on_act_s=s.stand_on_act_s,
        d_th_m=s.d_th_m,
        tangent_reached_m=s.tangent_reached_m,
        return_requires_diverging=s.return_requires_diverging,
        return_clear_range_m=s.return_clear_range_m,
        return_checks_course=s.return_checks_course,
        layer_starts_avoidance=s.layer_starts_avoidance,
        goal_reached_m=s.goal_reached_m,
        starboard_only_avoidance=s.starboard_only_avoidance,
    )


def nmpc_of(v: USVConf, s: NMPCConf, n_obstacles: int):
    """The NMPC problem: horizon, weights, input bounds, IPOPT options; plans outside the clearance plus
    ``clearance_margin_m``."""

    clearance = avoidance_of(v, s).clearance  # r_own + r_target + S_b, defined once (AvoidanceParams)
    return NMPCSettings(
        horizon=s.horizon,
        ts=s.ts_s,
        q=(s.q_x, s.q_y, s.q_psi, s.q_u, s.q_v, s.q_r),
        r=(s.r_tau_u, s.r_tau_r),
        u_min=(v.tau_u_min_n, -v.tau_r_max_nm),
        u_max=(v.tau_u_max_n, v.tau_r_max_nm),
        n_obstacles=n_obstacles,
        clearance=clearance + s.clearance_margin_m,
        max_iter=s.max_iter,
        tol=s.tol,
        slack_weight=s.slack_weight,
        cost_scale=s.cost_scale,
        mu_init=s.mu_init,
        warm_start_push=s.ipopt_warm_start_push,
        codegen=s.codegen,
        nlp_solver=s.nlp_solver,
    )


def emergency_of(v: USVConf, s: NMPCConf):

    e, clearance = s.emergency, avoidance_of(v, s).clearance
    return EmergencyParams(
        enabled=bool(e.enabled),
        horizon_s=e.horizon_s,
        dt_s=e.dt_s,
        trigger_m=clearance + e.trigger_margin_m,
        release_m=clearance + e.release_margin_m,
        goal_m=clearance + e.goal_margin_m,
        gain_m=e.gain_m,
        heading_offsets_deg=tuple(e.heading_offsets_deg),
        surge_fractions=tuple(e.surge_fractions),
        overtaken_surge_fractions=tuple(e.overtaken_surge_fractions),
        k_p=e.k_p_nm_per_rad,
        k_d=e.k_d_nms_per_rad,
        tau_u_max=v.tau_u_max_n,
        tau_r_max=v.tau_r_max_nm,
        track_sigma_k=e.track_sigma_k,
    )


def track_window_of(d: RadarConf):

    w = d.track_window
    return WindowParams(
        enabled=bool(w.enabled),
        scans=w.scans,
        restart_margin=w.restart_margin,
        restart_support=w.restart_support,
        refine_passes=w.refine_passes,
        inlier_sigma=w.inlier_sigma,
        max_speed_mps=w.max_speed_mps,
        r_sd_m=d.r_sd_m,
        p_detect=d.p_detect,
        clutter_density=d.clutter_density,
    )


def radar_of(d: RadarConf):

    v = d.validation
    val = ValidationRun(
        ts_s=v.ts_s,
        steps=v.steps,
        x0=tuple(v.x0),
        p0=v.p0,
        accel_sd_mps2=v.accel_sd_mps2,
        q_factor=v.q_factor,
        r_sd_m=v.r_sd_m,
        p_detect=v.p_detect,
        p_gate=v.p_gate,
        gate_gamma=v.gate_gamma,
        clutter_density=v.clutter_density,
        clutter_half_width_m=v.clutter_half_width_m,
        clutter_center=v.clutter_center,
        truth_process_noise=v.truth_process_noise,
        runs=v.runs,
        base_seed=v.base_seed,
    )
    return RadarParams(
        period_s=d.period_s,
        p_detect=d.p_detect,
        p_gate=d.p_gate,
        gate_gamma=d.gate_gamma,
        clutter_density=d.clutter_density,
        clutter_half_width_m=d.clutter_half_width_m,
        clutter_center=d.clutter_center,
        r_sd_m=d.r_sd_m,
        accel_sd_mps2=d.accel_sd_mps2,
        q_factor=d.q_factor,
        p0=d.p0,
        validation=val,
        track_window=track_window_of(d),
    )
