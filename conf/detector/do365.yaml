# RTCA DO-365A DAA Well Clear as NASA DAIDALUS v2.0.4 DO_365A_no_SUM.conf (detector WCV_TAUMOD).
# Level order: 1 preventive, 2 corrective, 3 warning.  Thesis Table 1 columns kept beside them:
# the thesis lists the warning early alerting time as 35 s where DAIDALUS uses 55 s.
defaults:
  - schema_detector
  - _self_

name: do365
kind: dwc
lookahead_s: 180.0
alerter_index: 1          # 1 = DWC_Phase_I (en route), 2 = DWC_Phase_II (terminal)
corrective_level: 2       # its volume, violated now, is the thesis' LoWC
lowc_score: 4
alerting_hysteresis: false  # true: M-of-N and persistence per pair, as DAIDALUS with its configuration
hysteresis_s: 5.0
persistence_s: 4.0
alerting_m: 2
alerting_n: 4
alerters:
  - name: DWC_Phase_I
    levels:
      - {name: Preventive, score: 1, severity: Caution, region: NONE, dthr_nmi: 0.66, zthr_ft: 700, tthr_s: 35, tcoa_s: 0,
         alerting_time_s: 55, early_alerting_time_s: 75, table1_late_s: 20, table1_early_s: 75}
      - {name: Corrective, score: 2, severity: Caution, region: MID, dthr_nmi: 0.66, zthr_ft: 450, tthr_s: 35, tcoa_s: 0,
         alerting_time_s: 55, early_alerting_time_s: 75, table1_late_s: 20, table1_early_s: 75}
      - {name: Warning, score: 3, severity: Warning, region: NEAR, dthr_nmi: 0.66, zthr_ft: 450, tthr_s: 35, tcoa_s: 0,
         alerting_time_s: 25, early_alerting_time_s: 55, table1_late_s: 15, table1_early_s: 35}
  - name: DWC_Phase_II
    levels:
      - {name: Preventive, score: 1, severity: Caution, region: NONE, dthr_nmi: 0.2468683, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 45, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Corrective, score: 2, severity: Caution, region: MID, dthr_nmi: 0.2468683, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 45, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Warning, score: 3, severity: Warning, region: NEAR, dthr_nmi: 0.2468683, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 45, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
neighbours:
  method: reach           # reach (exact grid) | thesis (5 nmi cells, adjacent only) | brute
  thesis_cell_nmi: 5.0
ca: null                  # the conflict-alert parameters (detector=ca)
sum: null                 # sensor uncertainty mitigation (detector=do365a_sum / do365b_sum): WCV_TAUMOD_SUM z-scores
