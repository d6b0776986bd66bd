"""Ground-kind results written to the run dir: GeoTIFF maps, path samples, summary."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from formats import geodata
from reports import io


def write(run_dir: Path, exp, risk, model, scores) -> list[Path]:
    res = Path(run_dir) / "results"
    out = [
        io.atomic_write(res / "exposure.tif", lambda p: geodata.write_geotiff(p, exp.grid, exp.exposed)),
        io.atomic_write(res / "risk_map.tif", lambda p: geodata.write_geotiff(p, exp.grid, risk)),
    ]
    rows = []
    for name, s in scores.items():
        rows.append(pd.DataFrame({"path": name, "s_m": s.s, "x_m": s.x, "y_m": s.y, "risk": s.risk}))
    out.append(io.write_csv(res / "path_samples.csv", pd.concat(rows), float_format="%.6g"))
    inside = exp.zone > 0
    summary = {
        "grid": {"rows": exp.grid.nrows, "cols": exp.grid.ncols, "cell_m": exp.grid.cell, "crs": exp.grid.crs},
        "residents": float(exp.residents.sum()),
        "census_population": float(exp.zone_population.sum()),
        "people_in_cars": float(exp.cars.sum()),
        "exposed_max_per_cell": float(exp.exposed.max()),
        "cars_to_residents_on_road_cells": float(
            exp.cars[exp.cars > 0].sum() / max(exp.residents[exp.cars > 0].sum(), 1e-9)
        ),
        "risk_map_max": float(risk.max()),
        "risk_map_mean_inside": float(risk[inside].mean()),
        "impact_distance_median_m": float(np.median(model.distance)),
        "mean_p_fat_given_impact": model.mean_p_fat,
        "paths": {
            n: {"risk_per_operation": s.total, "flight_time_s": s.time, "length_m": s.length} for n, s in scores.items()
        },
    }
    d, r = scores.get("direct"), scores.get("risk_minimised")
    if d and r:
        summary["risk_ratio_direct_over_minimised"] = d.total / max(r.total, 1e-300)
        summary["time_increase"] = r.time / d.time - 1.0
    out.append(io.write_json(res / "summary.json", summary))
    return out
