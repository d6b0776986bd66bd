# @package _global_
# DAA safety over MIT LL's uncorrelated encounter model v2.1 (encounter_models/, BSD 2-Clause):
# two independent tracks per encounter, placed to meet at tca_s with miss distances drawn from the
# proposals below and weighted back to the nominal (uniform) ones; each flown unmitigated and with
# the ownship's DWC alerting, DAIDALUS bands and pilot (solver=pilot_bands).
#   python run.py scenario=safety_uncor                      # one batch
#   python run.py -m experiment=safety_uncor                 # n_batches jobs + safety_metrics.csv
defaults:
  - schema_safety@scenario
  - /kind: safety
  - _self_
  - ownship@scenario.ownship: manned   # the ownship's performance (conf/scenario/ownship/)
  - own_profile@scenario.own_profile: null   # a named ownship instead of a sampled track: scenario/own_profile=uas_small
  - intruder_equipage@scenario.intruder_equipage: none   # the intruder does not respond; scenario/intruder_equipage=tcas2
  - altimetry@scenario.altimetry: null   # P(NMAC) under altimetry error too: scenario/altimetry=icao_annex10

scenario:
  name: safety_uncor
  title: "Uncorrelated encounters (MIT LL v2.1)"
  intruder_model: uncor_1200code_v2p1   # a shipped model (encounter_models/__init__.py: MODELS) or a parameter file's path
  dirichlet_alpha: 0.0      # the file's counts as they are
  conditioning: current     # transitions given the current rates (the network's definition); first: dbn_sample.m's fast path
  geographic_domain: 1      # aircraft from a manned model: CONUS mainland (generateDAAEncounterSet.m's startDefault); null: sampled
  airspace_class: 4         # the same aircraft: "other" airspace (the same source); null: sampled
  altitude_layers_ft: null  # null: the intruder model's own (v2.1: UncorVsUncor.ini altLayers 500-18000 ft; the file's L edges stop at 12500)
  n_encounters: 1000        # per batch
  n_batches: 1
  batch: 0
  seed: 0
  duration_s: 180           # UncorVsUncor.ini sample_time
  own_profile: null         # null: the ownship's track is sampled from the model too (see defaults)
  pairing:
    proposal: importance    # nominal: the nominal encounters themselves (unit weights), the weight check's reference
    tca_s: 150              # UncorVsUncor.ini tCPA
    hmd:                    # UncorVsUncor.ini bin_edges_HMD (18240 ft: 3 NM) and desired_proportions_HMD
      max_ft: 18240.0
      edges_ft: [-18240.0, -1500.0, -500.0, 0.0, 500.0, 1500.0, 18240.0]
      proportions: [0.6666667, 0.8, 1.0, 1.0, 0.8, 0.6666667]
    vmd:                    # UncorVsUncor.ini bin_edges_VMD and desired_proportions_VMD
      max_ft: 1500.0
      edges_ft: [-1500.0, -500.0, -100.0, 0.0, 100.0, 500.0, 1500.0]
      proportions: [0.5, 0.6666667, 1.0, 1.0, 0.6666667, 0.5]
    min_start_vertical_ft: 800.0      # UncorVsUncor.ini H_min: a pair closer than both at the start is not kept
    min_start_horizontal_nmi: 1.5     # UncorVsUncor.ini R_min
    reject_placement_miss: false      # true: generateDAAEncounterSet.m's 500 ft / 20 ft check of the placed pair (docs/notes.md)
    chunk: 4000                       # candidate pairs drawn at a time
    max_candidates_per_encounter: 200 # beyond this many candidates per kept encounter: an error, not a hang
  track_limits:             # the project's point-mass dynamics (assumption: MIT's run_dynamics_fast is not used)
    max_bank_deg: 30.0
    max_accel_kt_s: 2.0
    max_climb_fpm: 3000.0
    max_descent_fpm: 3000.0
    min_speed_kt: 30.0
    max_speed_kt: 300.0
  nmac_horizontal_ft: 500.0
  nmac_vertical_ft: 100.0
  altimetry: null           # null: NMAC on the true altitudes only (see defaults)
  n_bootstrap: 2000

# The detector's fields that only the air and traffic kinds' detection stage reads are null here
# (set, they are refused): the safety kind alerts on each second's level (solver.alert_filter filters
# it), counts LoWC on the corrective volume, pairs are given, and its sensor names the alerter.
detector:
  alerter_index: null
  lowc_score: null
  hysteresis_s: null
  persistence_s: null
  alerting_m: null
  alerting_n: null
  neighbours: null
