"""Config schema of the ``sea`` scenario kind (ship collision avoidance, docs/models.md C); its range
checks are :mod:`config.sea.checks`, its conversion to the models' objects :mod:`config.sea.models`.

Positions in metres, x north / y east; headings in degrees clockwise from
north; forces in N and moments in N m.  Corrections of the paper's typos are
named fields (``v_coupling_sign``, ``q_factor``, ``clutter_center``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, List, Optional

from omegaconf import MISSING


@dataclass
class XYConf:
    x_m: float = MISSING
    y_m: float = MISSING


@dataclass
class OwnShipConf:
    x_m: float = MISSING
    y_m: float = MISSING
    heading_deg: float = MISSING
    speed_mps: float = MISSING
    waypoints: List[XYConf] = MISSING
    """global path, after the start point"""


@dataclass
class TargetConf:
    id: str = MISSING
    x_m: float = MISSING
    y_m: float = MISSING
    heading_deg: float = MISSING
    speed_mps: float = MISSING


@dataclass
class RandomEncounterConf:
    """``scenario=ship_random``: a seeded Imazu-style encounter (models.sea.encounters); seed = scenario.seed."""

    n_targets: int = MISSING
    own_speed_mps: float = MISSING
    """(shipped value, conf/scenario/ship_random.yaml) the Imazu 12 kn at 0.25 m/s per kn"""
    approach_m: float = MISSING
    """own start to the encounter area"""
    beyond_m: float = MISSING
    """encounter area to the goal"""
    speed_ratio_min: float = MISSING
    """target / own speed"""
    speed_ratio_max: float = MISSING
    spread_m: float = MISSING
    """CPA points along the own path in +-spread"""
    miss_m: float = MISSING
    """lateral miss at the CPA in +-miss"""
    min_start_separation_m: float = MISSING


@dataclass
class SeaScenarioConf:
    name: str = MISSING
    kind: str = MISSING
    title: str = MISSING
    duration_s: float = MISSING
    seed: int = MISSING
    own: Optional[OwnShipConf] = MISSING
    """None: from the Imazu file"""
    targets: List[TargetConf] = MISSING
    file: Optional[str] = MISSING
    """Imazu-format CSV; when set, own ship and targets come from it"""
    case: Optional[int] = MISSING
    random: Optional[RandomEncounterConf] = MISSING
    """when set, own ship and targets are drawn from scenario.seed"""
    scale_m_per_nm: float = MISSING
    """Imazu geometry scaled to the USV's 15 m thresholds"""
    speed_mps_per_kn: float = MISSING
    """12 kn -> 3 m/s; arrival times scale consistently"""


@dataclass
class USVConf:
    name: str = MISSING
    m1_kg: float = MISSING
    m2_kg: float = MISSING
    m3_kgm2: float = MISSING
    d1_kgps: float = MISSING
    d2_kgps: float = MISSING
    d3_kgm2ps: float = MISSING
    v_coupling_sign: float = MISSING
    """the paper prints +(m1/m2) u r in v'; the standard model has -"""
    radius_m: float = MISSING
    """(shipped value, conf/vehicle/usv_abdelaal.yaml) own-ship safety radius d_A"""
    tau_u_min_n: float = MISSING
    tau_u_max_n: float = MISSING
    """(shipped value, conf/vehicle/usv_abdelaal.yaml) 3 m/s needs d1 * 3 = 64.5 kN (bounds are not in the paper: ours)"""
    tau_r_max_nm: float = MISSING
    """(shipped value, conf/vehicle/usv_abdelaal.yaml) steady yaw rate tau/d3 = 1.25 rad/s, time constant m3/d3 = 7.9 s"""


@dataclass
class EmergencyConf:
    """The last-resort layer (models.sea.emergency)."""

    enabled: bool = MISSING
    horizon_s: float = MISSING
    """prediction horizon H of the check and of the escapes"""
    dt_s: float = MISSING
    """prediction step"""
    trigger_margin_m: float = MISSING
    """the NMPC plan predicted below clearance + this starts the layer"""
    release_margin_m: float = MISSING
    """... which keeps control until the plan predicts clearance + this"""
    goal_margin_m: float = MISSING
    """escapes above clearance + this rank as equally safe"""
    gain_m: float = MISSING
    """an escape must beat the NMPC plan by this much"""
    heading_offsets_deg: List[float] = MISSING
    """escape headings from the heading at take-over (+ = starboard)"""
    surge_fractions: List[float] = MISSING
    """escape surge forces, fractions of vehicle.tau_u_max_n"""
    overtaken_surge_fractions: List[float] = MISSING
    """... added while the nearest target overtakes from astern"""
    k_p_nm_per_rad: float = MISSING
    """heading law of the escapes"""
    k_d_nms_per_rad: float = MISSING
    track_sigma_k: float = MISSING
    """separations taken k * (track position sigma) shorter per target (0: not)"""


@dataclass
class NMPCConf:
    name: str = MISSING
    horizon: int = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) N"""
    ts_s: float = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) Ts"""
    q_u: float = MISSING
    """Table 5 Q_MPC = diag[1e5, 1, 1, 1e5, 1e5, 1e5], read in state order (u, v, r, x, y, psi)"""
    q_v: float = MISSING
    q_r: float = MISSING
    q_x: float = MISSING
    q_y: float = MISSING
    q_psi: float = MISSING
    r_tau_u: float = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) R_MPC = diag[1e-8, 1e-8]"""
    r_tau_r: float = MISSING
    safety_boundary_m: float = MISSING
    """S_b"""
    target_radius_m: float = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) d_B"""
    d_cpa_m: float = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) D_cpa"""
    t_cpa_s: float = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) T_cpa; the paper uses 10 s: with this hull (yaw time constant m3/d3 = 7.9 s)"""
    stand_on_act_s: float = (
        MISSING  # Rule 17(a)(ii): a stand-on own ship acts alone this long before the clearance circle
    )
    """(shipped value, conf/solver/nmpc_colregs.yaml) Rule 17(a)(ii): stand-on / being overtaken: act alone when the 15 m clearance circle is 20 s away"""
    d_th_m: float = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) D_th"""
    clearance_margin_m: float = (
        MISSING  # NMPC plans this far outside the safety radius (tracking error, soft constraint)
    )
    """(shipped value, conf/solver/nmpc_colregs.yaml) the NMPC keeps r_own + d_B + S_b + this margin (PDAF error, soft constraint)"""
    tangent_margin_m: float = MISSING
    """tangent circle radius = r_own + r_target + S_b + margin"""
    tangent_reached_m: float = MISSING
    """event trigger: back to the global path inside this radius"""
    return_requires_diverging: bool = MISSING
    """risk cleared counts only once the target is past CPA"""
    return_clear_range_m: float = MISSING
    """... and at least this far away"""
    return_checks_course: bool = MISSING
    """no return onto a course that puts another target at risk: hand over"""
    layer_starts_avoidance: bool = MISSING
    """the last-resort layer acting on the path starts avoiding that target"""
    goal_reached_m: float = MISSING
    slack_weight: float = MISSING
    """soft clearance constraint, cost per m^2 of shortfall"""
    planner: Dict[str, Any] = MISSING
    """{_target_: a planner class, _partial_: true} (models.sea.planner.Planner)"""
    cost_scale: float = MISSING
    """multiplies every NMPC cost term (the solver's conditioning; the optimum is unchanged)"""
    max_iter: int = MISSING
    tol: float = MISSING
    starboard_only_avoidance: bool = MISSING
    """no port yaw moment while avoiding (COLREGs Rules 8, 14, 15, 17(c))"""
    nlp_solver: str = MISSING
    """fatrop | ipopt: the NMPC's NLP solver (models.sea.nmpc)"""
    mu_init: float = MISSING
    """initial barrier parameter of the warm-started solves (both solvers)"""
    ipopt_warm_start_push: float = MISSING
    """IPOPT's warm_start_bound_push and warm_start_mult_bound_push"""
    codegen: str = MISSING
    """off | O0 | O1 | O2 | O3: the NLP's functions compiled to C at that gcc level"""
    emergency: EmergencyConf = MISSING
    """the last-resort layer over the NMPC"""


@dataclass
class PDAFValidationConf:
    """Paper Table 3 scenario (used for Tables 3 and 4)."""

    ts_s: float = MISSING
    steps: int = MISSING
    x0: List[float] = MISSING
    p0: float = MISSING
    accel_sd_mps2: float = MISSING
    q_factor: float = MISSING
    """the factor 10 of Table 3 (validation only)"""
    r_sd_m: float = MISSING
    p_detect: float = MISSING
    p_gate: float = MISSING
    gate_gamma: float = MISSING
    clutter_density: float = MISSING
    clutter_half_width_m: float = MISSING
    clutter_center: str = MISSING
    """measurement | truth (the paper is ambiguous)"""
    truth_process_noise: bool = MISSING
    runs: int = MISSING
    base_seed: int = MISSING


@dataclass
class TrackWindowConf:
    """Track loss detection and re-initiation from the last scans (models.sea.track_window)."""

    enabled: bool = MISSING
    scans: int = MISSING
    """K"""
    restart_margin: float = MISSING
    """log-likelihood ratio the best hypothesis must beat the track by"""
    restart_support: int = MISSING
    """inlier scans the restarting hypothesis needs"""
    refine_passes: int = MISSING
    """least-squares refits of each hypothesis"""
    inlier_sigma: float = MISSING
    """inlier radius in measurement standard deviations (r_sd_m)"""
    max_speed_mps: float = MISSING
    """hypotheses faster than this are not ships"""


@dataclass
class RadarConf:
    name: str = MISSING
    period_s: float = MISSING
    p_detect: float = MISSING
    p_gate: float = MISSING
    gate_gamma: float = MISSING
    clutter_density: float = MISSING
    """Table 5 lambda"""
    clutter_half_width_m: float = MISSING
    clutter_center: str = MISSING
    """(shipped value, conf/detector/pdaf_radar.yaml) measurement | truth (ambiguous in the paper)"""
    r_sd_m: float = MISSING
    """Table 5 R = diag(1.2^2, 1.2^2)"""
    accel_sd_mps2: float = MISSING
    """Table 5 Q = G diag(0.1^2, 0.1^2) G^T"""
    q_factor: float = MISSING
    """(shipped value, conf/detector/pdaf_radar.yaml) no factor 10 in the full simulation (Table 5)"""
    p0: float = MISSING
    track_window: TrackWindowConf = MISSING
    """the closed loop's track maintenance (not the validation run)"""
    validation: PDAFValidationConf = MISSING
    """(shipped value, conf/detector/pdaf_radar.yaml) Table 3: the PDAF validation run (Tables 3 and 4)"""
