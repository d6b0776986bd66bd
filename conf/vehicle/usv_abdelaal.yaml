# Underactuated 3-DOF USV of the COLREGs paper (Table 1), standard form of the model.
defaults:
  - schema_usv
  - _self_

name: usv_abdelaal
m1_kg: 120.0e3
m2_kg: 172.9e3
m3_kgm2: 636.0e5
d1_kgps: 215.0e2
d2_kgps: 97.0e3
d3_kgm2ps: 802.0e4
v_coupling_sign: -1.0      # correction: the paper prints +(m1/m2) u r in the sway equation
radius_m: 5.0              # own-ship safety radius d_A
tau_u_min_n: 0.0
tau_u_max_n: 2.0e5         # 3 m/s needs d1 * 3 = 64.5 kN (bounds are not in the paper: ours)
tau_r_max_nm: 1.0e7        # steady yaw rate tau/d3 = 1.25 rad/s, time constant m3/d3 = 7.9 s
