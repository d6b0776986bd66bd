"""DEGAS's per-encounter results files, both ways (MIT LL degas-core, ``code/metrics_code``).

A results file (``results_nom.mat`` nominal, ``results_mit.mat`` mitigated) holds ``fields`` (a 12 x 1
cell of names) and ``data`` (12 x N, one row per field, one column per encounter):

    encId, systemTime_s, alert, wcv, nmac, tca, hmd_ft, vmd_ft, tOwnAlert, tFirstManeuver, tWcv, dtWcv

(``alert``, ``wcv``, ``nmac`` 0 / 1; times in seconds from the encounter start, NaN where none;
``hmd_ft`` / ``vmd_ft`` at ``tca``).  ``weights.mat`` holds ``weights`` (1 x N, positive).  DEGAS's
``RUN_metrics_code.m`` reads ``nmac``, ``wcv``, ``hmd_ft``, ``vmd_ft`` and the weights.

What each field is when this project writes it (:func:`frames_to_results`): ``encId`` the
encounter's number + 1; ``systemTime_s`` NaN (DEGAS's wall-clock time of the run; not recorded
per encounter); ``alert`` an alert at the pilot's level in that flight; ``wcv`` the loss of well clear
of the corrective volume (DEGAS's example sets the 2,200 ft non-cooperative volume; ours is the
detector's); ``nmac`` the NMAC cylinder of the scenario; ``tca`` the time of the smallest horizontal
separation, with ``hmd_ft`` and the vertical separation then (``vmd_ft``), on our 1 s steps where
DEGAS's are 0.1 s; ``tOwnAlert`` the first alert; ``tFirstManeuver`` the first second the mitigated
ownship is off its track (NaN in the nominal file); ``tWcv`` the first second in loss of well clear;
``dtWcv`` the seconds spent in it.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from config.errors import InputError

FIELDS = (
    "encId",
    "systemTime_s",
    "alert",
    "wcv",
    "nmac",
    "tca",
    "hmd_ft",
    "vmd_ft",
    "tOwnAlert",
    "tFirstManeuver",
    "tWcv",
    "dtWcv",
)
FLAGS = ("alert", "wcv", "nmac")  # 0 or 1
REQUIRED_FINITE = ("encId", "alert", "wcv", "nmac", "hmd_ft", "vmd_ft")


def _load(path: Path) -> dict:
    import scipy.io  # lazy: start-up (scipy.io about 0.1 s to import), only this path needs it

    if not path.is_file():
        raise InputError(f"{path}: no such file")
    try:
        return scipy.io.loadmat(str(path))
    except Exception as exc:  # scipy raises ValueError, TypeError or its own MatReadError on a damaged file
        raise InputError(f"{path}: cannot read it as a MATLAB file ({type(exc).__name__}: {exc})") from None


def _names(cell) -> list[str]:
    out = []
    for item in np.asarray(cell, dtype=object).ravel():
        a = np.asarray(item).ravel()
        out.append(str(a[0]) if a.size else "")
    return out


def read_results(path) -> dict:
    """A DEGAS results file as ``{field: (N,) float array}``, every field present and plausible.

    Parameters
    ----------
    path : str or Path
        ``results_nom.mat`` or ``results_mit.mat``.

    Returns
    -------
    dict
        The 12 fields, each (N,).
    """
    path = Path(path)
    m = _load(path)
    for key in ("fields", "data"):
        if key not in m:
            raise InputError(f"{path}: no variable '{key}'; expected DEGAS's results (fields, data)")
    names = _names(m["fields"])
    missing = [f for f in FIELDS if f not in names]
    if missing:
        raise InputError(f"{path}: field(s) {', '.join(missing)} missing; expected {', '.join(FIELDS)}")
    data = np.asarray(m["data"])
    if data.ndim != 2 or data.shape[0] != len(names) or not np.issubdtype(data.dtype, np.number):
        raise InputError(f"{path}: data is {data.shape}; expected {len(names)} numeric rows, one per field")
    out = {f: data[names.index(f)].astype(float) for f in FIELDS}
    for f in REQUIRED_FINITE:
        if not np.isfinite(out[f]).all():
            raise InputError(f"{path}: field {f} holds NaN or an infinite value; expected a number per encounter")
    for f in FLAGS:
        if not np.isin(out[f], (0.0, 1.0)).all():
            raise InputError(f"{path}: field {f} holds a value other than 0 or 1")
    if (out["hmd_ft"] < 0).any() or (out["vmd_ft"] < 0).any():
        raise InputError(f"{path}: field hmd_ft or vmd_ft holds a negative distance")
    if len(np.unique(out["encId"])) != len(out["encId"]):
        raise InputError(f"{path}: field encId repeats an encounter")
    return out


def read_weights(path) -> np.ndarray:
    """The weights (N,) of ``weights.mat``: finite and positive."""
    path = Path(path)
    m = _load(path)
    if "weights" not in m:
        raise InputError(f"{path}: no variable 'weights'; expected DEGAS's weights (1 x N)")
    w = np.asarray(m["weights"], float).ravel()
    if w.size == 0 or not np.isfinite(w).all() or (w <= 0).any():
        raise InputError(f"{path}: field weights holds NaN, an infinite value or one <= 0; expected positive weights")
    if w.sum() > np.finfo(float).max / 1e6 or w.max() / w.sum() > 1 - 1e-12 and w.size > 1:
        raise InputError(f"{path}: field weights is dominated by one weight or sums past float range")
    return w


def read_study(nominal, mitigated, weights) -> tuple[dict, dict, np.ndarray]:
    """The three files of a DEGAS study, checked against each other (the same encounters in the same
    order, one weight each)."""
    nom, mit, w = read_results(nominal), read_results(mitigated), read_weights(weights)
    for name, res in ((mitigated, mit), (weights, None)):
        n = len(w) if res is None else len(res["encId"])
        if n != len(nom["encId"]):
            raise InputError(f"{name}: {n} encounters; expected {len(nom['encId'])} as in {nominal}")
    if not np.array_equal(nom["encId"], mit["encId"]):
        k = int(np.flatnonzero(nom["encId"] != mit["encId"])[0])
        raise InputError(
            f"{mitigated}: field encId differs from {nominal} at column {k + 1} "
            f"({mit['encId'][k]:g} against {nom['encId'][k]:g}); expected the same encounters in the same order"
        )
    return nom, mit, w


HEADER = b"MATLAB 5.0 MAT-file, DEGAS results written by the daa workbench"  # no date: the same data, the same bytes


def _mat_bytes(mdict: dict) -> bytes:
    """A MATLAB 5 file of ``mdict`` (compressed), its 116-byte descriptive header fixed (scipy writes
    the creation time there)."""
    import io

    import scipy.io  # lazy: start-up (scipy.io about 0.1 s to import), only this path needs it

    buf = io.BytesIO()
    scipy.io.savemat(buf, mdict, do_compression=True)
    raw = buf.getvalue()
    return HEADER.ljust(116, b" ") + raw[116:]


def results_bytes(columns: dict) -> bytes:
    """One DEGAS results file from ``{field: (N,) array}`` (every field of :data:`FIELDS`)."""
    data = np.vstack([np.asarray(columns[f], float) for f in FIELDS])
    fields = np.empty((len(FIELDS), 1), dtype=object)
    for i, f in enumerate(FIELDS):
        fields[i, 0] = f
    return _mat_bytes({"fields": fields, "data": data})


def weights_bytes(weights) -> bytes:
    """DEGAS's ``weights.mat`` (``weights``, 1 x N)."""
    return _mat_bytes({"weights": np.asarray(weights, float).reshape(1, -1)})
