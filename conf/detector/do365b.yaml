# RTCA DO-365B without sensor uncertainty mitigation, as NASA DAIDALUS v2.0.4 DO_365B_no_SUM.conf: the DO-365A
# alerters plus 3 = DWC_Non_Coop (2200 ft, 450 ft, no time threshold) for non-cooperative intruders.
defaults:
  - schema_detector
  - do365   # everything but the alerters and the z-scores as DO-365A
  - _self_

name: do365b
alerters:
  - name: DWC_Phase_I
    levels:
      - {name: Preventive, score: 1, severity: Caution, region: NONE, dthr_nmi: 0.66, zthr_ft: 700, tthr_s: 35, tcoa_s: 0,
         alerting_time_s: 55, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Corrective, score: 2, severity: Caution, region: MID, dthr_nmi: 0.66, zthr_ft: 450, tthr_s: 35, tcoa_s: 0,
         alerting_time_s: 55, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Warning, score: 3, severity: Warning, region: NEAR, dthr_nmi: 0.66, zthr_ft: 450, tthr_s: 35, tcoa_s: 0,
         alerting_time_s: 25, early_alerting_time_s: 55, table1_late_s: null, table1_early_s: null}
  - name: DWC_Phase_II
    levels:
      - {name: Preventive, score: 1, severity: Caution, region: NONE, dthr_nmi: 0.2468683, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 45, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Corrective, score: 2, severity: Caution, region: MID, dthr_nmi: 0.2468683, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 45, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
      - {name: Warning, score: 3, severity: Warning, region: NEAR, dthr_nmi: 0.2468683, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 45, early_alerting_time_s: 75, table1_late_s: null, table1_early_s: null}
  - name: DWC_Non_Coop
    levels:
      - {name: Preventive, score: 1, severity: Caution, region: NONE, dthr_nmi: 0.36207343412527, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 55, early_alerting_time_s: 110, table1_late_s: null, table1_early_s: null}
      - {name: Corrective, score: 2, severity: Caution, region: MID, dthr_nmi: 0.36207343412527, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 55, early_alerting_time_s: 110, table1_late_s: null, table1_early_s: null}
      - {name: Warning, score: 3, severity: Warning, region: NEAR, dthr_nmi: 0.36207343412527, zthr_ft: 450, tthr_s: 0, tcoa_s: 0,
         alerting_time_s: 25, early_alerting_time_s: 90, table1_late_s: null, table1_early_s: null}
