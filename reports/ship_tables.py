"""The ship paper's tables (1-5): the USV model, the unit-ball constants, the tracking validation, the
position RMSE beside the published one, and the NMPC settings."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from models.sea.pdaf import UNIT_BALL
from reports.tables import write_table

# Table 5 values of the ship paper where ours differ (named in conf/solver/nmpc_colregs.yaml)
SHIP_PAPER_TABLE5 = {"T_cpa [s]": "10"}

SHIP_PAPER_RMSE = {"x": 5.78, "y": 5.34}  # paper Table 4 (one run)


def ship_tables(cfg, rmse: pd.DataFrame, folder: Path) -> list[Path]:

    v, s, d = cfg.vehicle, cfg.solver, cfg.detector
    val = d.validation
    t1 = pd.DataFrame(
        [
            ("m1", v.m1_kg, "kg"),
            ("m2", v.m2_kg, "kg"),
            ("m3", v.m3_kgm2, "kg m^2"),
            ("d1", v.d1_kgps, "kg/s"),
            ("d2", v.d2_kgps, "kg/s"),
            ("d3", v.d3_kgm2ps, "kg m^2/s"),
        ],
        columns=["parameter", "value", "unit"],
    )
    t2 = pd.DataFrame([{"n_z": k, "c_nz": c} for k, c in UNIT_BALL.items()])
    t3 = pd.DataFrame(
        [
            ("P_D", val.p_detect),
            ("P_G", val.p_gate),
            ("lambda [1/m^2]", val.clutter_density),
            ("gamma", val.gate_gamma),
            ("x0", str(list(val.x0))),
            ("P0", f"{val.p0:g} I"),
            ("Q", f"{val.q_factor:g} G diag({val.accel_sd_mps2:g}^2, {val.accel_sd_mps2:g}^2) G^T"),
            ("R", f"diag({val.r_sd_m:g}^2, {val.r_sd_m:g}^2)"),
            ("Ts [s]", val.ts_s),
            ("duration [s]", val.steps * val.ts_s),
            (
                "clutter",
                f"Poisson count, uniform {2 * val.clutter_half_width_m:g} m square around the {val.clutter_center}",
            ),
        ],
        columns=["parameter", "value"],
    )
    t4 = pd.DataFrame(
        [
            {
                "axis": ax,
                "rmse_mean_m": rmse[f"rmse_{ax}"].mean(),
                "rmse_sd_m": rmse[f"rmse_{ax}"].std(ddof=1),
                "rmse_min_m": rmse[f"rmse_{ax}"].min(),
                "rmse_max_m": rmse[f"rmse_{ax}"].max(),
                "runs": len(rmse),
                "rmse_paper_m": SHIP_PAPER_RMSE[ax],
            }
            for ax in ("x", "y")
        ]
    )
    t5 = pd.DataFrame(
        [
            ("D_cpa [m]", s.d_cpa_m),
            ("T_cpa [s]", s.t_cpa_s),
            ("D_th [m]", s.d_th_m),
            ("N", s.horizon),
            ("lambda [1/m^2]", d.clutter_density),
            ("gamma", d.gate_gamma),
            ("P_D", d.p_detect),
            ("P_G", d.p_gate),
            ("Q", f"{d.q_factor:g} G diag({d.accel_sd_mps2:g}^2, {d.accel_sd_mps2:g}^2) G^T"),
            ("R", f"diag({d.r_sd_m:g}^2, {d.r_sd_m:g}^2)"),
            ("Q_MPC (u, v, r, x, y, psi)", f"diag[{s.q_u:g}, {s.q_v:g}, {s.q_r:g}, {s.q_x:g}, {s.q_y:g}, {s.q_psi:g}]"),
            ("R_MPC", f"diag[{s.r_tau_u:g}, {s.r_tau_r:g}]"),
            ("Ts [s]", s.ts_s),
        ],
        columns=["parameter", "value"],
    )
    t5["paper"] = t5.parameter.map(SHIP_PAPER_TABLE5).fillna("as ours")
    out = write_table(t1, folder, "ship", 1, "usv_parameters", "Table 1: USV model parameters")
    out += write_table(t2, folder, "ship", 2, "cnz", "Table 2: unit-ball constant c_nz of the validation volume")
    out += write_table(t3, folder, "ship", 3, "pdaf_parameters", "Table 3: PDAF validation parameters")
    out += write_table(
        t4, folder, "ship", 4, "pdaf_rmse", "Table 4: PDAF RMSE over seeds, beside the paper's single run"
    )
    out += write_table(t5, folder, "ship", 5, "simulation_parameters", "Table 5: simulation parameters")
    return out
