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
    """east (m)"""
    y_m: float = MISSING
    """north (m)"""


@dataclass
class OwnShipConf:
    x_m: float = MISSING
    """start east (m)"""
    y_m: float = MISSING
    """start north (m)"""
    heading_deg: float = MISSING
    """start heading (deg, clockwise from north)"""
    speed_mps: float = MISSING
    """start surge speed (m/s)"""
    waypoints: List[XYConf] = MISSING
    """global path, after the start point"""


@dataclass
class TargetConf:
    id: str = MISSING
    """the target's name in tables and figures"""
    x_m: float = MISSING
    """start east (m)"""
    y_m: float = MISSING
    """start north (m)"""
    heading_deg: float = MISSING
    """course (deg, clockwise from north; held all run)"""
    speed_mps: float = MISSING
    """speed (m/s; held all run)"""


@dataclass
class RandomEncounterConf:
    """``scenario=ship_random``: a seeded Imazu-style encounter (models.sea.encounters); seed = scenario.seed."""

    n_targets: int = MISSING
    """targets drawn"""
    own_speed_mps: float = MISSING
    """(shipped value, conf/scenario/ship_random.yaml) the Imazu 12 kn at 0.25 m/s per kn"""
    approach_m: float = MISSING
    """own start to the encounter area"""
    beyond_m: float = MISSING
    """encounter area to the goal"""
    speed_ratio_min: float = MISSING
    """target / own speed"""
    speed_ratio_max: float = MISSING
    """... up to this ratio"""
    spread_m: float = MISSING
    """CPA points along the own path in +-spread"""
    miss_m: float = MISSING
    """lateral miss at the CPA in +-miss"""
    min_start_separation_m: float = MISSING
    """targets start at least this far from the own ship and from each other (m)"""


@dataclass
class SeaScenarioConf:
    name: str = MISSING
    """the scenario's name (run folders, tables and figure titles carry it)"""
    kind: str = MISSING
    """the scenario kind (sea)"""
    title: str = MISSING
    """the scenario's title on figures"""
    duration_s: float = MISSING
    """simulated time (s)"""
    seed: int = MISSING
    """seed of the radar noise, clutter and (with random) the encounter"""
    own: Optional[OwnShipConf] = MISSING
    """None: from the Imazu file"""
    targets: List[TargetConf] = MISSING
    """the target ships (empty when file or random gives them)"""
    file: Optional[str] = MISSING
    """Imazu-format CSV; when set, own ship and targets come from it"""
    case: Optional[int] = MISSING
    """the Imazu case number of file (1-22)"""
    random: Optional[RandomEncounterConf] = MISSING
    """when set, own ship and targets are drawn from scenario.seed"""
    scale_m_per_nm: float = MISSING
    """Imazu geometry scaled to the USV's 15 m thresholds"""
    speed_mps_per_kn: float = MISSING
    """12 kn -> 3 m/s; arrival times scale consistently"""


@dataclass
class USVConf:
    name: str = MISSING
    """the option's name"""
    m1_kg: float = MISSING
    """surge mass m11, added mass included (kg)"""
    m2_kg: float = MISSING
    """sway mass m22, added mass included (kg)"""
    m3_kgm2: float = MISSING
    """yaw inertia m33, added inertia included (kg m^2)"""
    d1_kgps: float = MISSING
    """linear surge damping d11 (kg/s)"""
    d2_kgps: float = MISSING
    """linear sway damping d22 (kg/s)"""
    d3_kgm2ps: float = MISSING
    """linear yaw damping d33 (kg m^2/s)"""
    v_coupling_sign: float = MISSING
    """the paper prints +(m1/m2) u r in v'; the standard model has -"""
    radius_m: float = MISSING
    """(shipped value, conf/vehicle/usv_abdelaal.yaml) own-ship safety radius d_A"""
    tau_u_min_n: float = MISSING
    """lowest surge force (N)"""
    tau_u_max_n: float = MISSING
    """(shipped value, conf/vehicle/usv_abdelaal.yaml) 3 m/s needs d1 * 3 = 64.5 kN (bounds are not in the paper: ours)"""
    tau_r_max_nm: float = MISSING
    """(shipped value, conf/vehicle/usv_abdelaal.yaml) steady yaw rate tau/d3 = 1.25 rad/s, time constant m3/d3 = 7.9 s"""


@dataclass
class EmergencyConf:
    """The last-resort layer (models.sea.emergency)."""

    enabled: bool = MISSING
    """run the last-resort layer over the NMPC"""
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
    """its derivative gain (N m s/rad)"""
    track_sigma_k: float = MISSING
    """separations taken k * (track position sigma) shorter per target (0: not)"""


@dataclass
class NMPCConf:
    name: str = MISSING
    """the option's name"""
    horizon: int = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) N"""
    ts_s: float = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) Ts"""
    q_u: float = MISSING
    """Table 5 Q_MPC = diag[1e5, 1, 1, 1e5, 1e5, 1e5], read in state order (u, v, r, x, y, psi)"""
    q_v: float = MISSING
    """state weight on the sway speed v"""
    q_r: float = MISSING
    """state weight on the yaw rate r"""
    q_x: float = MISSING
    """state weight on the east position x"""
    q_y: float = MISSING
    """state weight on the north position y"""
    q_psi: float = MISSING
    """state weight on the heading psi"""
    r_tau_u: float = MISSING
    """(shipped value, conf/solver/nmpc_colregs.yaml) R_MPC = diag[1e-8, 1e-8]"""
    r_tau_r: float = MISSING
    """input weight on the yaw moment"""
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
    """the run ends when the own ship is this close to the last waypoint (m)"""
    slack_weight: float = MISSING
    """soft clearance constraint, cost per m^2 of shortfall"""
    planner: Dict[str, Any] = MISSING
    """{_target_: a planner class, _partial_: true} (models.sea.planner.Planner)"""
    cost_scale: float = MISSING
    """multiplies every NMPC cost term (the solver's conditioning; the optimum is unchanged)"""
    max_iter: int = MISSING
    """iteration limit of each NLP solve"""
    tol: float = MISSING
    """convergence tolerance of each NLP solve"""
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
    """scan period (s)"""
    steps: int = MISSING
    """scans per run"""
    x0: List[float] = MISSING
    """true initial state [x, y, vx, vy] (m, m/s)"""
    p0: float = MISSING
    """initial covariance: p0 times the identity"""
    accel_sd_mps2: float = MISSING
    """white-acceleration standard deviation of the filter's motion model (m/s^2)"""
    q_factor: float = MISSING
    """the factor 10 of Table 3 (validation only)"""
    r_sd_m: float = MISSING
    """measurement noise standard deviation per axis (m)"""
    p_detect: float = MISSING
    """probability of detecting the target on a scan"""
    p_gate: float = MISSING
    """probability that the target's measurement falls in the gate"""
    gate_gamma: float = MISSING
    """gate threshold on the normalised innovation squared"""
    clutter_density: float = MISSING
    """clutter measurements per m^2 (Poisson)"""
    clutter_half_width_m: float = MISSING
    """clutter falls in a square of this half-width around clutter_center (m)"""
    clutter_center: str = MISSING
    """measurement | truth (the paper is ambiguous)"""
    truth_process_noise: bool = MISSING
    """the true target is driven by the motion model's noise too (else constant velocity)"""
    runs: int = MISSING
    """Monte Carlo runs"""
    base_seed: int = MISSING
    """run k is seeded base_seed + k"""


@dataclass
class TrackWindowConf:
    """Track loss detection and re-initiation from the last scans (models.sea.track_window)."""

    enabled: bool = MISSING
    """watch each track for loss and re-initiate it from the last scans"""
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
    """the option's name"""
    period_s: float = MISSING
    """scan period (s)"""
    p_detect: float = MISSING
    """probability of detecting a target on a scan"""
    p_gate: float = MISSING
    """probability that a target's measurement falls in its gate"""
    gate_gamma: float = MISSING
    """gate threshold on the normalised innovation squared"""
    clutter_density: float = MISSING
    """Table 5 lambda"""
    clutter_half_width_m: float = MISSING
    """clutter falls in a square of this half-width around clutter_center (m)"""
    clutter_center: str = MISSING
    """(shipped value, conf/detector/pdaf_radar.yaml) measurement | truth (ambiguous in the paper)"""
    r_sd_m: float = MISSING
    """Table 5 R = diag(1.2^2, 1.2^2)"""
    accel_sd_mps2: float = MISSING
    """Table 5 Q = G diag(0.1^2, 0.1^2) G^T"""
    q_factor: float = MISSING
    """(shipped value, conf/detector/pdaf_radar.yaml) no factor 10 in the full simulation (Table 5)"""
    p0: float = MISSING
    """initial track covariance: p0 times the identity"""
    track_window: TrackWindowConf = MISSING
    """the closed loop's track maintenance (not the validation run)"""
    validation: PDAFValidationConf = MISSING
    """(shipped value, conf/detector/pdaf_radar.yaml) Table 3: the PDAF validation run (Tables 3 and 4)"""
