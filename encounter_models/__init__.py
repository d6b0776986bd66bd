"""Encounter models shipped with the project, by name (read by ``formats.encounter_model``).

All come from MIT Lincoln Laboratory's public repositories and keep their licences beside them:

* **Manned (intruder) models**, Airspace-Encounter-Models/em-model-manned-bayes ``model/`` at commit
  55bcfd688e5abe7c0288db6fa5cda91edb308cb2, BSD 2-Clause (``LICENSE``), distribution statement in
  ``DISTRIBUTION.md``.  ``uncor_1200code_v2p1.txt`` is kept as it is; the others are the same bytes
  gzip-compressed (the MD5 below is the uncompressed file's).
* **Trajectory sets**: ``trajectories/em_pairing_example`` is em-pairing-uncor-importancesampling's
  ``Example_Trajectory_Encounters/`` (100 trajectories, ``metadata.csv`` as it is, each CSV
  gzip-compressed), X11 (``LICENSE-em-pairing``).
* **UAS ownship models** (HALE, MALE, LEPR), Airspace-Encounter-Models/em-pairing-uncor-importancesampling
  ``Example_Inputs/`` at commit e9f470ca645fd02c926a9cb3d8fb3e0e42fbc901, X11 (``LICENSE-em-pairing``):
  MATLAB statistics and variables files, written in the parameter-file format by
  ``scripts/ship_encounter_models.py`` ("used to support studies for RTCA SC-228").

Each model names its altitude layers (the AGL edges of its variable L, which the files give only as
categories or not at all) and whether MIT's pairing tool holds its geographic domain and airspace class
(``generateDAAEncounterSet.m`` fixes them for the manned models and for no model built from a
statistics file).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).parent
BAYES = "Airspace-Encounter-Models/em-model-manned-bayes@55bcfd688e5abe7c0288db6fa5cda91edb308cb2"
PAIRING = "Airspace-Encounter-Models/em-pairing-uncor-importancesampling@e9f470ca645fd02c926a9cb3d8fb3e0e42fbc901"

# MIT's layers: UncorVsUncor.ini's altLayers for the RADES models (v1, v2.1), FWSEVsFWSE.ini's for the
# ADS-B-trained ones (50-500 ft added, top at 5000 ft), the statistics files' comments for the UAS ones
RADES_LAYERS = (500.0, 1200.0, 3000.0, 5000.0, 18000.0)
ADSB_LAYERS = (50.0, 500.0, 1200.0, 3000.0, 5000.0)


@dataclass(frozen=True)
class ShippedModel:
    """One shipped model: its file (in this folder), what it describes, the AGL edges (ft) of its
    altitude layers, whether MIT holds its G and A (``start``), its source and the MD5 of the source file."""

    file: str
    what: str
    layers_ft: tuple
    start: bool
    role: str  # "intruder" (manned traffic) or "ownship" (a UAS)
    source: str
    md5: str = ""  # of the uncompressed source file; "" where the file is converted (ownship models)


def _manned(name: str, what: str, layers: tuple, md5: str, compressed: bool = True) -> ShippedModel:
    return ShippedModel(
        file=f"{name}.txt.gz" if compressed else f"{name}.txt",
        what=what,
        layers_ft=layers,
        start=True,
        role="intruder",
        source=f"{BAYES} model/{name}.txt",
        md5=md5,
    )


def _uas(stats: str, variables: str, what: str) -> ShippedModel:
    return ShippedModel(
        file=f"{stats.split('_')[0]}_uncor.txt",
        what=what,
        layers_ft=RADES_LAYERS,
        start=False,
        role="ownship",
        source=f"{PAIRING} Example_Inputs/{stats} and {variables}",
    )


MODELS = {
    "uncor_1200code_v2p1": _manned(
        "uncor_1200code_v2p1",
        "1200-code (VFR) aircraft, RADES radar, v2.1: the surrogate for non-cooperative intruders",
        RADES_LAYERS,
        "b8eb8e557fcc13797a1006a6ca1e6018",
        compressed=False,
    ),
    "uncor_1200code_v1": _manned(
        "uncor_1200code_v1",
        "1200-code aircraft over the CONUS, v1.0 (no geographic variable)",
        RADES_LAYERS,
        "fa015186f13721d2590ed6593b3dcb81",
    ),
    "uncor_1200only_fwse_v1p2": _manned(
        "uncor_1200only_fwse_v1p2",
        "fixed-wing single-engine with ADS-B Out squawking 1200, v1.2",
        ADSB_LAYERS,
        "84ace9d649a10f11d36ab9feb276d8b5",
    ),
    "uncor_1200only_fwme_v1p2": _manned(
        "uncor_1200only_fwme_v1p2",
        "fixed-wing multi-engine with ADS-B Out squawking 1200, v1.2",
        ADSB_LAYERS,
        "263ccb39d53ac186b707056501d8214d",
    ),
    "uncor_1200only_rotorcraft_v1p2": _manned(
        "uncor_1200only_rotorcraft_v1p2",
        "rotorcraft with ADS-B Out squawking 1200, v1.2",
        ADSB_LAYERS,
        "138097900ff7bf009dd08864749f01f6",
    ),
    "uncor_1200exclude_fwse_v1p2": _manned(
        "uncor_1200exclude_fwse_v1p2",
        "fixed-wing single-engine with ADS-B Out not squawking 1200, v1.2",
        ADSB_LAYERS,
        "d40d8a24083d93c012429808bd7c1564",
    ),
    "uncor_1200exclude_fwme_v1p2": _manned(
        "uncor_1200exclude_fwme_v1p2",
        "fixed-wing multi-engine with ADS-B Out not squawking 1200, v1.2",
        ADSB_LAYERS,
        "71db5f1a804bc17acd3cbf8b89148f3f",
    ),
    "uncor_1200exclude_rotorcraft_v1p2": _manned(
        "uncor_1200exclude_rotorcraft_v1p2",
        "rotorcraft with ADS-B Out not squawking 1200, v1.2",
        ADSB_LAYERS,
        "e68aa57221662d8ef76042539f2be9bb",
    ),
    "uncor_allcode_fwsingle_v1": _manned(
        "uncor_allcode_fwsingle_v1",
        "fixed-wing single-engine with ADS-B Out, any code, v1.0 (deprecated by MIT)",
        ADSB_LAYERS,
        "c6dcc231e6f8e63036efd509073c7db3",
    ),
    "uncor_allcode_fwmulti_v1": _manned(
        "uncor_allcode_fwmulti_v1",
        "fixed-wing multi-engine with ADS-B Out, any code, v1.0 (deprecated by MIT)",
        ADSB_LAYERS,
        "b3c2ef9fefa26695f677d57b7f08e102",
    ),
    "uncor_allcode_rotorcraft_v1": _manned(
        "uncor_allcode_rotorcraft_v1",
        "rotorcraft with ADS-B Out, any code, v1.0 (deprecated by MIT)",
        ADSB_LAYERS,
        "163d03b310655bf9b4d9cf46287c1ce5",
    ),
    "hale_uncor": _uas(
        "hale_uncor_statistics.m", "uncor_variables.m", "generic HALE UAS (high altitude, long endurance)"
    ),
    "male_uncor": _uas(
        "male_uncor_statistics.m", "uncor_variables.m", "generic MALE UAS (medium altitude, long endurance)"
    ),
    "lepr_uncor": _uas(
        "lepr_uncor_statistics.m", "uncor_variables_lepr.m", "generic LEPR UAS (low-end performance representative)"
    ),
}
# the UAS models' MATLAB sources (statistics file, variables file), for scripts/ship_encounter_models.py
OWNSHIP_SOURCES = {
    name: tuple(m.source.split("Example_Inputs/", 1)[1].split(" and "))
    for name, m in MODELS.items()
    if m.role == "ownship"
}
# recorded trajectory sets (ownship tracks cut by models.air.safety.trajectory_tracks): name -> folder
TRAJECTORY_SETS = {
    "em_pairing_example": "trajectories/em_pairing_example",  # PAIRING Example_Trajectory_Encounters/, gzip
}
DEFAULT = "uncor_1200code_v2p1"
UNCOR_1200 = HERE / MODELS[DEFAULT].file


def path_of(name_or_path: str) -> Path:
    """The file of a shipped model's name, or ``name_or_path`` itself as a path."""
    m = MODELS.get(str(name_or_path))
    return HERE / m.file if m is not None else Path(name_or_path).expanduser()


def trajectory_folder(name_or_path: str) -> Path:
    """The folder of a shipped trajectory set's name, or ``name_or_path`` itself as a folder."""
    rel = TRAJECTORY_SETS.get(str(name_or_path))
    return HERE / rel if rel is not None else Path(name_or_path).expanduser()


def shipped(name_or_path: str) -> ShippedModel | None:
    """The catalogue entry of a shipped model's name (None: a path of the user's)."""
    return MODELS.get(str(name_or_path))
