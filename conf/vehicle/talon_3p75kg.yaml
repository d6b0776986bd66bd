# Talon fixed-wing UAV, 3.75 kg (paper Table 3), with the MITRE failure rates of Table 2.
defaults:
  - schema_uav
  - _self_

name: talon_3p75kg
mass_kg: 3.75
frontal_area_m2: 0.1
cd_mean: 0.9
cd_sd: 0.2
cd_min: 0.05
speed_mean_mps: 18.0
speed_sd_mps: 2.5
vs_mean_mps: 0.0
vs_sd_mps: 1.0
height_mean_m: 50.0
height_sd_m: 5.0
wind_rayleigh_sigma_mps: 1.32565655311
weight_class: null           # null: the lightest class that holds mass_kg (Limited for 3.75 kg)
weight_classes:
  - {name: Micro, max_mass_kg: 0.25, failure_rate_per_h: 1.0e-2}
  - {name: Mini, max_mass_kg: 2.0, failure_rate_per_h: 1.0e-3}
  - {name: Limited, max_mass_kg: 9.5, failure_rate_per_h: 1.0e-4}
  - {name: Bantam, max_mass_kg: 25.0, failure_rate_per_h: 1.0e-5}
fatality_alpha_per_j: 0.0397
fatality_e0_j: 110.0
exposed_area_m2_per_kg: 0.220464
