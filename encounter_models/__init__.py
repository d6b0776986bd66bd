"""Encounter-model parameter files shipped with the project (read by ``formats.encounter_model``).

``uncor_1200code_v2p1.txt``: MIT Lincoln Laboratory's uncorrelated encounter model of the US
airspace, version 2.1 (Mode 3A/C code 1200 VFR aircraft, 500-18,000 ft AGL), unchanged from
Airspace-Encounter-Models/em-model-manned-bayes ``model/uncor_1200code_v2p1.txt`` at commit
55bcfd688e5abe7c0288db6fa5cda91edb308cb2; BSD 2-Clause (``LICENSE``), distribution statement in
``DISTRIBUTION.md``.
"""

from pathlib import Path

UNCOR_1200 = Path(__file__).with_name("uncor_1200code_v2p1.txt")
