# RTCA DO-365A with sensor uncertainty mitigation, as NASA DAIDALUS v2.0.4 DO_365A_SUM.conf: every level's
# detector WCV_TAUMOD_SUM; DWC Phase I alerts at 50 s (not 55 s), Phase II at 40 s (not 45 s).
# Alerter 1 = DWC_Phase_I_SUM, 2 = DWC_Phase_II_SUM.
defaults:
  - schema_detector
  - do365   # everything but the alerters and the z-scores as DO-365A
  - _self_

name: do365a_sum
sum:                      # DO_365A_SUM.conf / DO_365B_SUM.conf (DAIDALUS v2.0.4)
  h_pos_z_score: 1.5
  h_vel_z_score_min: 0.5
  h_vel_z_score_max: 1.0
  h_vel_z_distance_nmi: 5.0
  v_pos_z_score: 0.75
  v_vel_z_score: 1.5
alerters:
  - name: DWC_Phase_I_SUM
    levels:
      - {name: Preventive, score: 1, severity: Caution, region: NONE, dthr_nmi: 0.66, zthr_ft: 700, tthr_s: 35, tcoa_s: 0,
         alerting_time_s: 50, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Corrective, score: 2, severity: Caution, region: MID, dthr_nmi: 0.66, zthr_ft: 450, tthr_s: 35, tcoa_s: 0,
         alerting_time_s: 50, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Warning, score: 3, severity: Warning, region: NEAR, dthr_nmi: 0.66, zthr_ft: 450, tthr_s: 35, tcoa_s: 0,
         alerting_time_s: 25, early_alerting_time_s: 55, table1_late_s: null, table1_early_s: null}
  - name: DWC_Phase_II_SUM
    levels:
      - {name: Preventive, score: 1, severity: Caution, region: NONE, dthr_nmi: 0.2468683, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 40, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Corrective, score: 2, severity: Caution, region: MID, dthr_nmi: 0.2468683, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 40, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Warning, score: 3, severity: Warning, region: NEAR, dthr_nmi: 0.2468683, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 40, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
