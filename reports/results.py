"""Stage results written to the run dir, in the documents' units."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from models import units as u
from reports import alerts_table, io


def trajectories_frame(sim) -> pd.DataFrame:
    tr = sim.traj
    T, n = tr.x.shape
    k, a = np.meshgrid(np.arange(T), np.arange(n), indexing="ij")
    ok = np.isfinite(tr.x[k, a])
    vx, vy, _ = tr.velocity()
    windy = any(tr.wind)
    track = np.degrees(np.arctan2(vx, vy)) % 360.0 if windy else np.degrees(tr.trk)  # ground track
    cols = {
        "time_s": tr.t[k][ok],
        "aircraft": np.array(tr.ids)[a][ok],
        "lat_deg": sim.lat[ok],
        "lon_deg": sim.lon[ok],
        "x_nmi": tr.x[ok] / u.NMI,
        "y_nmi": tr.y[ok] / u.NMI,
        "alt_ft": tr.h[ok] / u.FT,
        "trk_deg": track[ok],
        "gs_kt": np.hypot(vx, vy)[ok] / u.KT,
        "tas_kt": tr.tas[ok] / u.KT,
        "vs_fpm": tr.vs[ok] / u.FPM,
    }
    if windy:  # the heading differs from the track by the drift angle
        cols["heading_deg"] = np.degrees(tr.trk[ok])
    return pd.DataFrame(cols)


def wcs_frame(sim, det) -> pd.DataFrame:
    return pd.DataFrame({"time_s": sim.traj.t, **{f"wcs_{name}": det.wcs[:, n] for n, name in enumerate(sim.traj.ids)}})


def summary(sim, det) -> dict:
    tr = sim.traj
    own = sim.ownship
    out = {
        "aircraft": list(tr.ids),
        "ownship": tr.ids[own],
        "steps": int(len(tr.t)),
        "duration_s": float(tr.t[-1]),
        "pairs_evaluated": det.n_candidates,
        "encounters": [],
    }
    for other in range(len(tr.ids)):
        if other == own:
            continue
        k, d = tr.closest_approach(own, other)
        w = det.wcs[:, own]
        first = np.flatnonzero(w > 0)
        out["encounters"].append(
            {
                "intruder": tr.ids[other],
                "cpa_time_s": None if k is None else float(tr.t[k]),
                "cpa_hsep_nmi": None if k is None else float(d / u.NMI),
                "cpa_vsep_ft": None if k is None else float(abs(tr.h[k, own] - tr.h[k, other]) / u.FT),
                "max_wcs": int(w.max()),
                "first_alert_time_s": float(tr.t[first[0]]) if len(first) else None,
                "steps_per_wcs": {str(s): int((w == s).sum()) for s in range(1, 5)},
            }
        )
    return out


def write(run_dir: Path, sim, det) -> list[Path]:
    res = Path(run_dir) / "results"
    return [
        io.write_csv(res / "trajectories.csv", trajectories_frame(sim), float_format="%.6f"),
        io.atomic_write(res / "pair_alerts.csv", lambda p: p.write_text(alerts_table.to_csv_text(det.pairs))),
        io.write_csv(res / "wcs.csv", wcs_frame(sim, det)),
        io.write_json(res / "summary.json", summary(sim, det)),
    ]
