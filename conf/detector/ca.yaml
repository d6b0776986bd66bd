# Thesis HiTL conflict alert (CA): 5 nmi / 1000 ft within 5 min.
# mode continuous = exact CPA criterion (BlueSky's state-based detection);
# mode sampled    = the thesis' form, straight-line samples every sample_s over the horizon.
defaults:
  - schema_detector
  - do365   # pair-level alerting options and the neighbour search as the DWC detector's
  - _self_

name: ca
kind: ca
lookahead_s: 300.0
ca:
  mode: continuous
  distance_nmi: 5.0
  height_ft: 1000.0
  horizon_s: 300.0
  sample_s: 10.0
neighbours:
  method: reach
  thesis_cell_nmi: 5.0
