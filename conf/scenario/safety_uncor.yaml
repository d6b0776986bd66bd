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
  - own_profile@scenario.own_profile: null   # a named ownship instead of a sampled track: scenario/own_profile=uas_small

scenario:
  name: safety_uncor
  title: "Uncorrelated encounters (MIT LL v2.1)"
  model_file: null          # null: encounter_models/uncor_1200code_v2p1.txt, shipped
  dirichlet_alpha: 0.0      # the file's counts as they are
  n_encounters: 1000        # per batch
  n_batches: 1
  batch: 0
  seed: 0
  duration_s: 150           # track length; the tracks meet at pairing.tca_s
  own_profile: null         # null: the ownship's track is sampled from the model too (see defaults)
  pairing:
    tca_s: 100
    hmd:                    # nominal: uniform on [-max_ft, max_ft]; proposal: these densities per bin
      max_ft: 6076.0        # 1 NM
      edges_ft: [-6076.0, -2000.0, -500.0, 0.0, 500.0, 2000.0, 6076.0]
      density: [1.0, 3.0, 12.0, 12.0, 3.0, 1.0]
    vmd:
      max_ft: 1000.0
      edges_ft: [-1000.0, -450.0, -100.0, 0.0, 100.0, 450.0, 1000.0]
      density: [1.0, 3.0, 12.0, 12.0, 3.0, 1.0]
    min_start_vertical_ft: 0.0      # a placement closer than both at the start is drawn again; 0: never
    min_start_horizontal_nmi: 0.0   # (a redraw depends on the miss distances: it truncates the nominal)
    max_tries: 20
  track_limits:
    max_bank_deg: 30.0
    max_accel_kt_s: 2.0
    max_climb_fpm: 3000.0
    max_descent_fpm: 3000.0
    min_speed_kt: 30.0
    max_speed_kt: 300.0
  scope:                    # the model's altitude scope: an ownship track leaving it, less the largest
                            # VMD at both ends, is drawn again
    min_alt_ft: 500.0
    max_alt_ft: 18000.0
    max_tries: 20
  nmac_horizontal_ft: 500.0
  nmac_vertical_ft: 100.0
  n_bootstrap: 2000
