# @package _global_
# DEGAS's example study as far as this project's options express it (degas-core
# code/examples/DAAEncounter/DAAEncounterClass.m and code/metrics_code/RUN_metrics_code.m):
#   python run.py -m experiment=safety_degas_example [scenario.n_batches=2] [scenario.n_encounters=5000]
#   python bench/safety_degas.py   # its table beside DEGAS's public sample
# * perfect surveillance (PerfectSurveillance for both aircraft);
# * LoWC on the non-cooperative volume, 2,200 ft / 450 ft (RUN_metrics_code.m's LoWC_HMD_tresh = 2200):
#   detector=do365b's DWC_Non_Coop alerter (alerter_index 3) for the intruders;
# * horizontal manoeuvres only (enableVertMan = 0, enableHorzMan = 1);
# * DEGAS's M-of-N and hysteresis filters on the alert, and R6 (solver=pilot_degas, the default);
# * not expressed: the sample's encounter set (HMD to 30,000 ft, VMD to 2,600 ft; undocumented) --
#   the pairing stays em-pairing's 3 NM / 1,500 ft; ignorePrevAlert (our pilot triggers on the
#   corrective level, so a preventive alert never starts a response).
defaults:
  - safety_uncor
  - override /detector: do365b
  - override /surveillance: perfect

surveillance:
  alerter_index: 3

solver:
  dimensions: [hdir]
  altitude: null
