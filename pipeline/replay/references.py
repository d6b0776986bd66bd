"""Replays of the two reference libraries' inputs through the project's models: the ballistic descent
against casex's rows and the PDAF against Stone Soup's scans (``python -m pipeline.replay.cli descent`` /
``pdaf``; the command line is ``pipeline.replay.cli``'s).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from config.errors import UserError, one_line
from models.ground import descent
from models.sea import pdaf
from reports import io

DESCENT_COLUMNS = ("mass_kg", "area_m2", "cd", "height_m", "vx_mps", "vy_down_mps")


def replay_descent(input_path, out_path, model="casex") -> Path:
    """Ballistic descent of every row: distance_m, time_s, speed_mps, angle_deg."""
    import pandas as pd  # lazy: start-up (pandas about 0.8 s to import), only this path needs it

    path = Path(input_path)
    if not path.is_file():
        raise UserError(f"{path}: no such file")
    try:
        df = pd.read_csv(path)
    except (pd.errors.ParserError, UnicodeDecodeError, pd.errors.EmptyDataError) as exc:
        raise UserError(f"{path}: cannot read CSV ({one_line(str(exc))})") from None
    missing = [c for c in DESCENT_COLUMNS if c not in df.columns]
    if missing:
        raise UserError(f"{path}: missing column(s) {', '.join(missing)}; expected {', '.join(DESCENT_COLUMNS)}")
    num = df[list(DESCENT_COLUMNS)].apply(pd.to_numeric, errors="coerce")
    if num.isna().values.any():
        r, c = np.argwhere(num.isna().values)[0]
        raise UserError(f"{path}: row {r + 2} column {DESCENT_COLUMNS[c]}: expected a number")
    for col in ("mass_kg", "area_m2", "cd", "height_m"):
        bad = num[col] <= 0
        if bad.any():
            raise UserError(f"{path}: row {int(np.flatnonzero(bad)[0]) + 2} column {col}: expected a positive number")
    if (num.vx_mps < 0).any():
        raise UserError(f"{path}: column vx_mps: expected horizontal speeds >= 0")
    args = [num[c].to_numpy(float) for c in DESCENT_COLUMNS]
    if model == "casex":
        if (args[4] < args[5]).any():
            raise UserError(
                f"{path}: column vy_down_mps: the closed form needs vx_mps >= vy_down_mps (use --model ode)"
            )
        out = descent.closed_form(*args)
    else:
        out = descent.ode(*args)
    frame = pd.DataFrame(
        {"distance_m": out.distance, "time_s": out.time, "speed_mps": out.speed, "angle_deg": np.degrees(out.angle)}
    )
    return io.atomic_write(Path(out_path), lambda p: frame.to_csv(p, index=False, float_format="%.10g"))


def replay_pdaf(measurements, out_path, meta=None) -> Path:
    """PDAF estimates for every run and scan of a measurements CSV (Stone Soup oracle format)."""
    import pandas as pd  # lazy: start-up (pandas about 0.8 s to import), only this path needs it

    mpath = Path(measurements)
    if not mpath.is_file():
        raise UserError(f"{mpath}: no such file")
    meta_path = Path(meta) if meta else mpath.with_name("meta.json")
    if not meta_path.is_file():
        raise UserError(f"--meta: no such file {meta_path} (the filter parameters; see pdaf_stonesoup/meta.json)")
    p, x0, P0, n_steps, ts = _pdaf_meta(meta_path)
    try:
        df = pd.read_csv(mpath)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise UserError(f"{mpath}: cannot read CSV ({one_line(str(exc))})") from None
    need = ("run", "step", "zx", "zy")
    missing = [c for c in need if c not in df.columns]
    if missing:
        raise UserError(f"{mpath}: missing column(s) {', '.join(missing)}; expected run, step, t_s, idx, zx, zy")
    rows = []
    for run_id in sorted(df.run.unique()):
        d = df[df.run == run_id]
        groups = {k: g[["zx", "zy"]].to_numpy(float) for k, g in d.groupby("step")}
        scans = [groups.get(k, np.empty((0, 2))) for k in range(1, n_steps + 1)]
        rows += [_estimate_row(run_id, k, k * ts, st) for k, st in enumerate(pdaf.run(x0, P0, scans, p), start=1)]
    frame = pd.DataFrame(rows)
    return io.atomic_write(Path(out_path), lambda q: frame.to_csv(q, index=False, float_format="%.17g"))


def _pdaf_meta(meta_path: Path):
    """The filter of a Stone Soup oracle's ``meta.json``: (PDAFParams, x0, P0, scans, scan period s)."""

    from scipy.stats import chi2  # lazy: start-up (scipy about 0.3 s to import), only this path needs it

    try:
        prm = json.loads(meta_path.read_text())["params"]
        p = pdaf.PDAFParams(
            F=np.array(prm["F"], float),
            Q=np.array(prm["Q"], float),
            H=np.array(prm["H"], float),
            R=np.array(prm["R"], float),
            p_detect=float(prm["P_D"]),
            p_gate=float(prm["P_G"]),
            gate=float(chi2.ppf(prm["P_G"], np.array(prm["H"]).shape[0])),
            clutter_density=float(prm["clutter_density"]),
        )
        return p, np.array(prm["x0"], float), np.array(prm["P0"], float), int(prm["n_steps"]), float(prm["Ts"])
    except (KeyError, ValueError, TypeError, json.JSONDecodeError) as exc:
        raise UserError(f"{meta_path}: not a PDAF parameter file ({one_line(str(exc))})") from None


def _estimate_row(run_id, k: int, t: float, st) -> dict:
    """One scan's estimate in the oracle's columns (state, variances, validated count, beta0)."""
    P = st.P
    return {
        "run": run_id,
        "step": k,
        "t_s": t,
        **dict(zip(("x", "y", "vx", "vy"), st.x[:4])),
        **{"P_xx": P[0, 0], "P_yy": P[1, 1], "P_vxvx": P[2, 2], "P_vyvy": P[3, 3], "P_xy": P[0, 1]},
        "n_validated": st.n_validated,
        "beta0": st.beta0,
    }
