"""A safety batch and DEGAS's results files, both ways (``formats.degas_results``: the fields and what
each means when written here).

* :func:`write` puts a batch's encounter table into ``results/degas/`` as ``results_nom.mat``,
  ``results_mit.mat`` and ``weights.mat``, the three files DEGAS's ``RUN_metrics_code.m`` reads.
* :func:`frame_of` turns DEGAS's three files into an encounter table that
  ``stages.safety.metrics.safety_metrics`` reads (weights, NMAC and LoWC of both flights, the first
  alerts and LoWC times, the miss distances), so that a DEGAS study gets this project's tables.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from formats import degas_results as dr
from reports import io


def results_columns(frame: pd.DataFrame, tag: str) -> dict:
    """DEGAS's 12 fields of one flight (``unmitigated`` -> nominal, ``mitigated``) of a batch's table."""
    t_first = frame["t_first_departure_s"] if tag == "mitigated" else np.full(len(frame), np.nan)
    return {
        "encId": frame["encounter"].to_numpy() + 1,
        "systemTime_s": np.full(len(frame), np.nan),
        "alert": np.isfinite(frame[f"t_alert_{tag}_s"].to_numpy()).astype(float),
        "wcv": frame[f"lowc_{tag}"].to_numpy(float),
        "nmac": frame[f"nmac_{tag}"].to_numpy(float),
        "tca": frame[f"t_min_h_{tag}_s"].to_numpy(float),
        "hmd_ft": frame[f"min_h_{tag}_ft"].to_numpy(float),
        "vmd_ft": frame[f"v_at_min_h_{tag}_ft"].to_numpy(float),
        "tOwnAlert": frame[f"t_alert_{tag}_s"].to_numpy(float),
        "tFirstManeuver": np.asarray(t_first, float),
        "tWcv": frame[f"t_lowc_{tag}_s"].to_numpy(float),
        "dtWcv": frame[f"lowc_duration_{tag}_s"].to_numpy(float),
    }


def write(frame: pd.DataFrame, folder: Path) -> list[Path]:
    """The batch as DEGAS's three files in ``folder`` (the same table, the same bytes)."""
    files = {
        "results_nom.mat": dr.results_bytes(results_columns(frame, "unmitigated")),
        "results_mit.mat": dr.results_bytes(results_columns(frame, "mitigated")),
        "weights.mat": dr.weights_bytes(frame["weight"].to_numpy()),
    }
    return [io.atomic_write(folder / name, lambda p, b=raw: p.write_bytes(b)) for name, raw in files.items()]


def frame_of(nom: dict, mit: dict, weights: np.ndarray) -> pd.DataFrame:
    """An encounter table (the columns ``stages.safety.metrics`` reads) from DEGAS's checked files
    (``formats.degas_results.read_study``)."""
    cols = {"encounter": nom["encId"].astype(np.int64) - 1, "weight": np.asarray(weights, float)}
    for tag, res in (("unmitigated", nom), ("mitigated", mit)):
        cols |= {
            f"nmac_{tag}": res["nmac"].astype(bool),
            f"lowc_{tag}": res["wcv"].astype(bool),
            f"t_alert_{tag}_s": res["tOwnAlert"],
            f"t_lowc_{tag}_s": res["tWcv"],
            f"min_h_{tag}_ft": res["hmd_ft"],
            f"v_at_min_h_{tag}_ft": res["vmd_ft"],
        }
    return pd.DataFrame(cols)
