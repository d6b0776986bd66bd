"""Reader of pairs CSVs (the format of ``oracle/daidalus/pairs_input.csv``): Euclidean x East / y North
in nmi, altitude ft, track deg, ground speed kt, vertical speed fpm; one row per case, optionally
an intruder alerter index and the 16 standard-deviation columns of sensor uncertainty."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from config.checks import implausible, plausible_range
from config.errors import InputError
from formats.encounters import Encounters, alerter_column, velocity_from_track
from models import units as u
from models.air.wellclear import uncertainty as sensor_uncertainty

PAIRS_COLUMNS = (
    "encounter_id",
    "own_x_nmi",
    "own_y_nmi",
    "own_alt_ft",
    "own_trk_deg",
    "own_gs_kt",
    "own_vs_fpm",
    "intr_x_nmi",
    "intr_y_nmi",
    "intr_alt_ft",
    "intr_trk_deg",
    "intr_gs_kt",
    "intr_vs_fpm",
)
# the standard deviations of a pairs CSV, own_ / intr_ + name (SUMData's order) and their SI factor
SIGMA_PAIRS_COLUMNS = (
    ("s_EW_std_nmi", u.NMI),
    ("s_NS_std_nmi", u.NMI),
    ("s_EN_std_nmi", u.NMI),
    ("sz_std_ft", u.FT),
    ("v_EW_std_kt", u.KT),
    ("v_NS_std_kt", u.KT),
    ("v_EN_std_kt", u.KT),
    ("vz_std_fpm", u.FPM),
)


def read_pairs_csv(path: Path) -> Encounters:
    try:
        df = pd.read_csv(path)
    except (OSError, pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise InputError(f"{path}: cannot read pairs CSV ({' '.join(str(exc).split())[:120]})") from None
    missing = [c for c in PAIRS_COLUMNS if c not in df.columns]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)}; expected the pairs_input.csv format")
    if df.empty:
        raise InputError(f"{path}: no encounter rows")
    num = df[list(PAIRS_COLUMNS[1:])]
    bad = num.apply(pd.to_numeric, errors="coerce").isna() & num.notna()
    if bad.values.any() or num.isna().values.any():
        r, c = np.argwhere(bad.values | num.isna().values)[0]
        raise InputError(f"{path}: row {r + 2} column {num.columns[c]}: expected a number")
    num = num.astype(float)
    inf = ~np.isfinite(num.to_numpy())
    if inf.any():
        r, c = np.argwhere(inf)[0]
        raise InputError(f"{path}: row {r + 2} column {num.columns[c]}: got {num.iat[r, c]}; expected a finite number")
    for prefix in ("own", "intr"):
        for col, factor, quantity in (
            ("gs_kt", u.KT, "aircraft ground speed"),
            ("vs_fpm", u.FPM, "aircraft vertical speed"),
            ("alt_ft", u.FT, "aircraft altitude"),
        ):
            name = f"{prefix}_{col}"
            r = implausible(num[name].to_numpy() * factor, quantity)
            if r is not None:
                raise InputError(
                    f"{path}: row {r + 2} column {name}: got {num[name].iat[r]}; expected {plausible_range(quantity)}"
                )

    def state(prefix):
        vx, vy, vz = velocity_from_track(
            num[f"{prefix}_trk_deg"], num[f"{prefix}_gs_kt"] * u.KT, num[f"{prefix}_vs_fpm"] * u.FPM
        )
        return np.column_stack(
            [num[f"{prefix}_x_nmi"] * u.NMI, num[f"{prefix}_y_nmi"] * u.NMI, num[f"{prefix}_alt_ft"] * u.FT, vx, vy, vz]
        )

    n = len(df)
    alerter = (
        alerter_column(path, pd.to_numeric(df["intr_alerter"], errors="coerce").to_numpy(float), 2)
        if "intr_alerter" in df
        else np.ones(n, int)
    )
    own_std, intr_std = _pairs_sigmas(path, df)
    return Encounters(
        case_id=df["encounter_id"].astype(str).to_numpy(),
        time=np.zeros(n),
        ownship=np.full(n, "Ownship"),
        traffic=np.full(n, "Intruder"),
        alerter=alerter,
        own=state("own"),
        intr=state("intr"),
        own_std=own_std,
        intr_std=intr_std,
    )


def _pairs_sigmas(path, df):
    """The (n, 8) standard deviations of both aircraft (SI), or (None, None) when the CSV has none."""
    names = [f"{p}_{c}" for p in ("own", "intr") for c, _ in SIGMA_PAIRS_COLUMNS]
    have = [c for c in names if c in df.columns]
    if not have:
        return None, None
    if len(have) < len(names):
        missing = [c for c in names if c not in df.columns]
        raise InputError(
            f"{path}: missing column(s) {', '.join(missing)}; expected all 16 standard-deviation columns or none"
        )
    num = df[names].apply(pd.to_numeric, errors="coerce")
    vals = num.to_numpy(float)
    factors = np.array([f for _ in range(2) for _, f in SIGMA_PAIRS_COLUMNS])
    out = []
    for k in range(2):
        std = vals[:, 8 * k : 8 * k + 8] * factors[8 * k : 8 * k + 8]
        bad = sensor_uncertainty.invalid_sigma(std)
        if bad is not None:
            r, c, expected = bad
            name = names[8 * k + c]
            raise InputError(f"{path}: row {r + 2} column {name}: got {df[name].iat[r]}; expected {expected}")
        out.append(std)
    return out[0], out[1]
