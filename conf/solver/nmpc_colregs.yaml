# Event-triggered NMPC with COLREGs starboard tangent waypoints (paper Table 5).
defaults:
  - schema_nmpc
  - _self_

name: nmpc_colregs
horizon: 60                # N
ts_s: 0.1                  # Ts
# Q_MPC = diag[1e5, 1, 1, 1e5, 1e5, 1e5] read in state order (u, v, r, x, y, psi): the printed order
# (x, y, psi, u, v, r) would weight north 1e5 and east 1, which cannot steer a ship; named here.
q_u: 1.0e5
q_v: 1.0
q_r: 1.0
q_x: 1.0e5
q_y: 1.0e5
q_psi: 1.0e5
r_tau_u: 1.0e-8            # R_MPC = diag[1e-8, 1e-8]
r_tau_r: 1.0e-8
safety_boundary_m: 5.0     # S_b
target_radius_m: 5.0       # d_B
d_cpa_m: 15.0              # D_cpa
stand_on_act_s: 20.0       # Rule 17(a)(ii): stand-on / being overtaken: act alone when the 15 m clearance circle is 20 s away
t_cpa_s: 20.0              # T_cpa; the paper uses 10 s: with this hull (yaw time constant m3/d3 = 7.9 s)
                           # and starboard-only turns, 10 s leaves 6 Imazu pairs under the 15 m radius (measured)
d_th_m: 15.0               # D_th
clearance_margin_m: 2.0    # the NMPC keeps r_own + d_B + S_b + this margin (PDAF error, soft constraint)
tangent_margin_m: 5.0
tangent_reached_m: 8.0
return_requires_diverging: true
return_clear_range_m: 30.0     # the target must also be this far away before the return
return_checks_course: true     # a return whose course (own speed toward the path waypoint) puts another
                               # target at risk hands the avoidance over to that target instead
layer_starts_avoidance: true   # the last-resort layer taking over on the path is a risk event: avoidance of the
                               # target nearest to the plan starts (its tangent waypoint), so a plan passing
                               # between D_cpa and the layer's trigger cannot hand control back and forth
goal_reached_m: 5.0
slack_weight: 1.0e9        # soft clearance constraint (0 = hard), per m^2 of squared-distance shortfall
cost_scale: 1.0e-5         # multiplies every cost term: the solver's conditioning (Q ~ 1e5), same optimum
max_iter: 500
tol: 1.0e-6
nlp_solver: fatrop         # the NLP solver: fatrop (Riccati-based interior point on the stage-wise problem; the
                           # same plans as IPOPT to a few mm, in about half the time) or ipopt (MUMPS)
mu_init: 1.0e-4            # initial barrier parameter of the warm-started solves (about 5-7 iterations per step)
ipopt_warm_start_push: 1.0e-6 # IPOPT only: warm_start_bound_push and warm_start_mult_bound_push
codegen: O1                # the NLP's functions compiled to C (gcc -O1, once per problem; same results as
                           # "off", CasADi's interpreter, bit for bit; about 40 % less time per solve)
starboard_only_avoidance: true   # while avoiding, the yaw moment is bounded to [0, tau_r_max]: no turn to port
emergency:                 # last-resort layer (models/sea/emergency.py): escapes when the NMPC plan runs short
  enabled: true
  horizon_s: 10.0          # the plan (6 s) continued straight, and every escape, checked this far ahead
                           # (shorter than the COLREGs trigger's 20 s: a last resort, not the avoidance)
  dt_s: 0.5
  trigger_margin_m: 1.0    # plan predicted under clearance (15 m) + 1 m: the layer looks for an escape
  release_margin_m: 3.0    # ... and keeps control until the plan predicts clearance + 3 m
  goal_margin_m: 10.0      # escapes keeping clearance + 10 m rank as equally safe (then: least turn, starboard)
  gain_m: 0.5              # ... and one must beat the plan by 0.5 m to take over
  heading_offsets_deg: [0, 15, 30, 45, 60, 90, 120, 150, 180, -15, -30, -45, -60, -90, -120, -150]
  surge_fractions: [0.0, 0.32]   # of vehicle.tau_u_max_n: stop, or ~3 m/s (0.3225); no full ahead: speeding
                                 # away cost Imazu case 6 its 15 m (14.8 m) and made its time lost negative
  overtaken_surge_fractions: [1.0]  # full ahead, only while the nearest target overtakes from abaft the beam
  k_p_nm_per_rad: 6.0e7    # heading law: about 1 rad/s natural frequency, damping 0.8 with the hull's d3
  k_d_nms_per_rad: 9.0e7
  track_sigma_k: 1.0       # each target's separations count 1 sigma of its track position shorter (worst axis):
                           # the trigger and the escapes allow for the PDAF's error (0: the tracks as exact)
planner:                   # goal of every control step: COLREGs avoidance (stages/sea/components.py); a planner
  _target_: stages.sea.components.ColregsPlanner   # of your own: its class path (docs/howto/planner.md)
  _partial_: true
