"""Seeded pairs with sensor uncertainty, in the SUM pairs-CSV format (``shared/oracle/daidalus_sum``).

    python scripts/sum_dev_inputs.py OUT.csv SEED N N_ALERTERS

Draws N pairs (those outside the plausible envelope dropped): the ownship anywhere near the origin;
the intruder placed by its closest point of approach (70 %: 5-130 s ahead, up to 1.6 NM and 900 ft
off), flying nearly the ownship's velocity (15 %: slow closure, |v| near the velocity error) or close
to it now (15 %: CPA within 15 s).  Each aircraft's sigmas come from one of four kinds: none (15 %),
ADS-B-like (position 0.002-0.05 NM, velocity 0.5-10 kt), radar-like (0.03-0.6 NM, 3-40 kt, 40-400 ft,
50-900 fpm) or anything in between; half carry a cross covariance (|s_EN|^2 < s_EW s_NS).  The
development set of tests/data/daidalus_sum_dev was drawn with it.
"""

from __future__ import annotations

import sys

import numpy as np
import pandas as pd

KT, FPM, NMI, FT = 1852 / 3600, 0.3048 / 60, 1852.0, 0.3048
NAMES = (
    "s_EW_std_nmi",
    "s_NS_std_nmi",
    "s_EN_std_nmi",
    "sz_std_ft",
    "v_EW_std_kt",
    "v_NS_std_kt",
    "v_EN_std_kt",
    "vz_std_fpm",
)


def _velocity(trk_deg, gs_kt, vs_fpm):
    t = np.radians(trk_deg)
    return np.array([gs_kt * KT * np.sin(t), gs_kt * KT * np.cos(t), vs_fpm * FPM])


def _sigmas(rng):
    kind = rng.choice(["zero", "adsb", "radar", "mixed"], p=[0.15, 0.35, 0.35, 0.15])
    if kind == "zero":
        return [0.0] * 8
    if kind == "adsb":
        p, v, z, w = rng.uniform(0.002, 0.05), rng.uniform(0.5, 10), rng.uniform(5, 60), rng.uniform(10, 200)
    elif kind == "radar":
        p, v, z, w = rng.uniform(0.03, 0.6), rng.uniform(3, 40), rng.uniform(40, 400), rng.uniform(50, 900)
    else:
        p, v, z, w = rng.uniform(0, 0.3), rng.uniform(0, 25), rng.uniform(0, 250), rng.uniform(0, 600)
    out = []
    for scale in (p, v):
        a, b = scale * rng.uniform(0.3, 1.0), scale * rng.uniform(0.3, 1.0)
        c = np.sign(rng.normal()) * np.sqrt(a * b) * rng.uniform(0, 0.95) if rng.random() < 0.5 else 0.0
        out += [a, b, c]
    return out[:3] + [z] + out[3:] + [w]


def draw(seed: int, n: int, n_alerters: int) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    rows = []
    for k in range(n):
        trk, gs, vs = rng.uniform(0, 360), rng.uniform(60, 450), rng.choice([0.0, rng.uniform(-3000, 3000)])
        own = np.array([rng.uniform(-2, 2) * NMI, rng.uniform(-2, 2) * NMI, rng.uniform(2000, 20000) * FT])
        mode = rng.choice(["cpa", "slow", "near"], p=[0.7, 0.15, 0.15])
        if mode == "slow":
            itrk, igs, ivs = trk + rng.normal(0, 8), gs + rng.normal(0, 15), vs + rng.normal(0, 300)
        else:
            itrk, igs, ivs = rng.uniform(0, 360), rng.uniform(60, 450), rng.choice([0.0, rng.uniform(-3000, 3000)])
        vo, vi = _velocity(trk, gs, vs), _velocity(itrk, igs, ivs)
        tc = rng.uniform(5, 130) if mode != "near" else rng.uniform(0, 15)
        off, voff = rng.uniform(0, 1.6) * NMI, rng.uniform(-900, 900) * FT
        ang = rng.uniform(0, 2 * np.pi)
        intr = own + vo * tc + np.array([off * np.cos(ang), off * np.sin(ang), voff]) - vi * tc
        s_own, s_intr = _sigmas(rng), _sigmas(rng)
        row = {
            "encounter_id": f"D{k:04d}",
            "own_x_nmi": own[0] / NMI,
            "own_y_nmi": own[1] / NMI,
            "own_alt_ft": own[2] / FT,
            "own_trk_deg": trk % 360,
            "own_gs_kt": gs,
            "own_vs_fpm": vs,
            "intr_x_nmi": intr[0] / NMI,
            "intr_y_nmi": intr[1] / NMI,
            "intr_alt_ft": intr[2] / FT,
            "intr_trk_deg": np.degrees(np.arctan2(vi[0], vi[1])) % 360,
            "intr_gs_kt": np.hypot(vi[0], vi[1]) / KT,
            "intr_vs_fpm": vi[2] / FPM,
            "intr_alerter": int(rng.integers(1, n_alerters + 1)),
        }
        if not (200 < row["intr_alt_ft"] < 45000 and 10 < row["intr_gs_kt"] < 690 and abs(row["intr_vs_fpm"]) < 5900):
            continue
        row.update({f"own_{a}": b for a, b in zip(NAMES, s_own)})
        row.update({f"intr_{a}": b for a, b in zip(NAMES, s_intr)})
        rows.append(row)
    return pd.DataFrame(rows)


if __name__ == "__main__":
    out, seed, n, n_alerters = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), int(sys.argv[4])
    df = draw(seed, n, n_alerters)
    df.to_csv(out, index=False, float_format="%.6f")
    print(f"{out}: {len(df)} pairs")
