# @package _global_
# Every table and figure of the three documents from one command:
#   python run.py -m experiment=paper [hydra.launcher.n_jobs=2]
# One job per conf/paper_job/<job>.yaml (the five thesis cases with the DAIDALUS bands resolver, Case 1
# with the TCAS II RA, the Daejeon ground-risk run, the three ship encounters).  At the end
# pipeline.studies.paper.PaperIndex copies every job's tables and figures to outputs/paper/<job>/ and writes
# outputs/paper/index.md (python -m pipeline.studies.paper SWEEP_DIR re-runs that step).
defaults:
  - override /hydra/launcher: joblib

hydra:
  launcher:
    n_jobs: 2
  sweep:
    dir: outputs/multirun/paper_${now:%Y-%m-%d_%H-%M-%S-%f}
    subdir: ${hydra.job.num}_${hydra:runtime.choices.paper_job}
  sweeper:
    params:
      +paper_job: thesis_case1,thesis_case2,thesis_case3,thesis_case4,thesis_case5,thesis_case1_tcas2,groundrisk_daejeon,ship_head_on,ship_crossing,ship_overtaking
  callbacks:
    paper:
      _target_: pipeline.studies.paper.PaperIndex
      out: outputs/paper
