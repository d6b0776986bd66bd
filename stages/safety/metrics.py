"""metrics: the safety tables of an encounter set (one batch, or every batch of a sweep).

``safety_metrics``: per event the weighted probability unmitigated and mitigated with their 95 %
intervals, their ratio and its interval (``models.air.safety.metrics``), as DEGAS reports them:
``nmac`` (risk ratio), ``nmac_unresolved`` (NMAC in both flights) and ``nmac_induced`` (NMAC only
when mitigated; the two ratios add up to the risk ratio), ``lowc`` (LoWC ratio), and
``nmac_given_lowc`` (P(NMAC | LoWC) in each flight); effective sample sizes beside them.

``weight_check``: the importance-sampled encounters against the nominal ones of the same config
(``scenario.pairing.proposal=nominal``): the unmitigated P(NMAC) and P(LoWC) must agree within
their intervals, and the weighted distributions of relative heading, relative speed, VMD and
intruder layer (and the HMD) must match the nominal run's (per bin, a z score of the share difference with the
importance-sampled share's weighted variance; Bonferroni over the bins at a 1 % family level).

``alerting``: the alerting outcome of every encounter (its unmitigated flight) against DO-365's
alerting times, counts and weighted shares, and the alert lead time before the loss of well clear.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.stats import norm

from models.air.safety import metrics as sm
from stages.safety.simulate import ALERT_OUTCOMES

COLUMNS = [
    "metric",
    "unmitigated",
    "unmitigated_ci_low",
    "unmitigated_ci_high",
    "mitigated",
    "mitigated_ci_low",
    "mitigated_ci_high",
    "ratio",
    "ratio_ci_low",
    "ratio_ci_high",
]


def event_labels(nmac_h_ft: float, nmac_v_ft: float) -> dict:
    """What each metric row measures, with the NMAC box of the config."""
    box = f"NMAC ({nmac_h_ft:g} ft / {nmac_v_ft:g} ft)"
    return {
        "nmac": box,
        "nmac_unresolved": f"{box} in both flights",
        "nmac_induced": f"{box} only when mitigated",
        "lowc": "loss of DWC (corrective volume)",
        "nmac_given_lowc": f"P({box} | LoWC), each flight",
        "nmac_altimetry": f"{box} under altimetry error (ICAO Annex 10), the mean of each encounter's chance",
    }


def safety_metrics(frame: pd.DataFrame, n_boot: int, seed: int, labels: dict) -> pd.DataFrame:
    w = frame.weight.to_numpy()
    nu, nm = frame.nmac_unmitigated.to_numpy(bool), frame.nmac_mitigated.to_numpy(bool)
    lu, lm = frame.lowc_unmitigated.to_numpy(bool), frame.lowc_mitigated.to_numpy(bool)
    events = {
        "nmac": (nu, nm),
        "nmac_unresolved": (nu, nu & nm),
        "nmac_induced": (nu, ~nu & nm),
        "lowc": (lu, lm),
    }
    ess = sm.kish(w)
    rows = []
    estimates, (est, lo, hi) = sm.ratio_estimates(w, events, n_boot, seed, extra=[(nu & lu, lu), (nm & lm, lm)])
    for name, r in estimates.items():
        rows.append(
            {
                "metric": name,
                "unmitigated": r.unmitigated,
                "unmitigated_ci_low": r.unmitigated_ci[0],
                "unmitigated_ci_high": r.unmitigated_ci[1],
                "mitigated": r.mitigated,
                "mitigated_ci_low": r.mitigated_ci[0],
                "mitigated_ci_high": r.mitigated_ci[1],
                "ratio": r.ratio,
                "ratio_ci_low": r.ci_low,
                "ratio_ci_high": r.ci_high,
                "events_unmitigated": r.events_unmitigated,
                "events_mitigated": r.events_mitigated,
                "ess_events_unmitigated": r.ess_unmitigated,
                "ess_events_mitigated": r.ess_mitigated,
                "ess_all": ess,
                "encounters": len(frame),
                "what": labels[name],
                "interval": _interval(r),
            }
        )
    rows.append(
        {
            "metric": "nmac_given_lowc",
            "unmitigated": est[0],
            "unmitigated_ci_low": lo[0],
            "unmitigated_ci_high": hi[0],
            "mitigated": est[1],
            "mitigated_ci_low": lo[1],
            "mitigated_ci_high": hi[1],
            "ratio": float("nan"),
            "ratio_ci_low": float("nan"),
            "ratio_ci_high": float("nan"),
            "events_unmitigated": int((nu & lu).sum()),
            "events_mitigated": int((nm & lm).sum()),
            "ess_events_unmitigated": sm.kish(w[lu]),
            "ess_events_mitigated": sm.kish(w[lm]),
            "ess_all": ess,
            "encounters": len(frame),
            "what": labels["nmac_given_lowc"],
            "interval": "95 % percentile bootstrap",
        }
    )
    if "p_nmac_altimetry_unmitigated" in frame:
        rows.append(_expected_row(frame, w, "nmac_altimetry", "p_nmac_altimetry", n_boot, seed, labels, ess))
    return pd.DataFrame(rows)


def _expected_row(frame, w, name: str, column: str, n_boot: int, seed: int, labels: dict, ess: float) -> dict:
    """A row of probabilities that are each encounter's own (a chance, not an event): their weighted
    means in both flights and the ratio, intervals from the same resamples as the other rows."""
    pu, pm = frame[f"{column}_unmitigated"].to_numpy(float), frame[f"{column}_mitigated"].to_numpy(float)
    one = np.ones(len(w))
    est, lo, hi = sm.weighted_ratios(w, [(pu, one), (pm, one), (pm, pu)], n_boot, seed)
    return {
        "metric": name,
        **{
            f"{k}{tail}": v[j]
            for j, k in enumerate(("unmitigated", "mitigated", "ratio"))
            for tail, v in (("", est), ("_ci_low", lo), ("_ci_high", hi))
        },
        "events_unmitigated": int((pu > 0).sum()),
        "events_mitigated": int((pm > 0).sum()),
        "ess_events_unmitigated": sm.kish(w[pu > 0]),
        "ess_events_mitigated": sm.kish(w[pm > 0]),
        "ess_all": ess,
        "encounters": len(frame),
        "what": labels[name],
        "interval": "95 % percentile bootstrap",
    }


def _interval(r) -> str:
    """What the ratio's interval is: undefined without an unmitigated event (the ratio is 0 / 0 and
    written NaN: too few encounters, not a safe DAA), the zero-event bound without a mitigated one."""
    if r.events_unmitigated == 0:
        return "undefined: no unmitigated event (0 / 0), the ratio is NaN; fly more encounters"
    if r.zero_event_bound:
        return "no mitigated event: upper end 3.69 / ess_events_unmitigated (zero-event bound)"
    return "95 % percentile bootstrap"


def checked(hmd_edges_ft, vmd_edges_ft) -> dict:
    """The distributions the weight check compares: column -> (what, bin edges; None: the nominal
    run's deciles).  The miss distances in their proposal's own bins, where a wrong weight shows."""
    return {
        "intruder_heading_deg": ("relative heading of the intruder at TCA [deg]", np.arange(0, 361, 30.0)),
        "rel_speed_tca_kt": ("relative speed at TCA [kt]", None),
        "hmd_ft": ("HMD [ft]", np.asarray(hmd_edges_ft, float)),
        "vmd_ft": ("VMD at TCA [ft]", np.asarray(vmd_edges_ft, float)),
        "intruder_layer": ("intruder altitude layer", np.arange(0.5, 5.0, 1.0)),
    }


def _shares(frame, col, edges):
    w = frame.weight.to_numpy()
    k = np.clip(np.searchsorted(edges, frame[col].to_numpy(), side="right") - 1, 0, len(edges) - 2)
    ind = (k[:, None] == np.arange(len(edges) - 1)[None, :]).astype(float)
    p = (w[:, None] * ind).sum(axis=0) / w.sum()
    var = ((w[:, None] * (ind - p[None, :])) ** 2).sum(axis=0) / w.sum() ** 2  # delta-method variance
    return p, var


def weight_check(
    importance: pd.DataFrame,
    nominal: pd.DataFrame,
    n_boot: int,
    seed: int,
    hmd_edges_ft,
    vmd_edges_ft,
    family: float = 0.01,
):
    """Rows: the unmitigated probabilities (when the frames hold flights), the distributions of
    :func:`checked` and two weighted means, each with its statistic, threshold and ``agrees`` (the
    family-wise level ``family`` split over each check's bins)."""
    frames = (importance, nominal)
    rows = _probability_rows(frames, n_boot, seed, family)
    rows += _distribution_rows(frames, hmd_edges_ft, vmd_edges_ft, family)
    rows += _mean_rows(frames, family)
    return pd.DataFrame(rows)


def _row(frames, check, est, est_ci, nom, nom_ci, z, crit) -> dict:
    importance, nominal = frames
    return {
        "check": check,
        "importance": est,
        "importance_ci": est_ci,
        "nominal": nom,
        "nominal_ci": nom_ci,
        "statistic_max_abs_z": z,
        "threshold": crit,
        "agrees": bool(z < crit),
        "encounters": f"{len(importance)} / {len(nominal)}",
        "ess_importance": sm.kish(importance.weight),
    }


def _probability_rows(frames, n_boot, seed, family) -> list:
    """P(NMAC) and P(LoWC) unmitigated, weighted, in both sets: |a - b| over the standard errors of
    their bootstrap intervals (two-sided normal threshold at ``family``)."""
    rows = []
    for ev in ("nmac", "lowc"):
        col = f"{ev}_unmitigated"
        if any(col not in f for f in frames):
            continue
        est = []
        for f in frames:
            one = np.ones(len(f), dtype=bool)
            e, lo, hi = sm.weighted_ratios(f.weight.to_numpy(), [(f[col].to_numpy(bool), one)], n_boot, seed)
            est.append((e[0], lo[0], hi[0]))
        (a, alo, ahi), (b, blo, bhi) = est
        se = np.hypot((ahi - alo) / (2 * 1.96), (bhi - blo) / (2 * 1.96))
        z = abs(a - b) / se if se > 0 else (0.0 if a == b else np.inf)
        crit = float(norm.ppf(1 - family / 2))
        ci = (f"[{alo:.3g}, {ahi:.3g}]", f"[{blo:.3g}, {bhi:.3g}]")
        rows.append(_row(frames, f"P({ev.upper()}) unmitigated", a, ci[0], b, ci[1], z, crit))
    return rows


def _distribution_rows(frames, hmd_edges_ft, vmd_edges_ft, family) -> list:
    """Each :func:`checked` variable's weighted bin shares against the nominal ones: the largest
    |z| over the bins (nominal deciles where no edges are given; Bonferroni over the bins)."""
    importance, nominal = frames
    rows = []
    for col, (what, edges) in checked(hmd_edges_ft, vmd_edges_ft).items():
        if edges is None:
            edges = np.unique(np.quantile(nominal[col], np.linspace(0, 1, 11)))
            edges[0], edges[-1] = -np.inf, np.inf
        p1, v1 = _shares(importance, col, edges)
        p2, v2 = _shares(nominal, col, edges)
        z = np.abs(p1 - p2) / np.sqrt(np.maximum(v1 + v2, 1e-300))
        crit = float(norm.ppf(1 - family / (2 * len(p1))))
        worst = int(np.argmax(z))
        span = f"worst bin [{edges[worst]:g}, {edges[worst + 1]:g})"
        check = f"distribution of the {what} ({len(p1)} bins)"
        rows.append(_row(frames, check, p1[worst], span, p2[worst], "", float(z.max()), crit))
    return rows


def _mean_rows(frames, family) -> list:
    """The weighted means of the relative speed and |VMD| at TCA against the nominal ones."""
    rows = []
    for col, what in (("rel_speed_tca_kt", "relative speed at TCA [kt]"), ("abs_vmd", "|VMD| at TCA [ft]")):
        m = []
        for f in frames:
            x = f.vmd_ft.abs().to_numpy() if col == "abs_vmd" else f[col].to_numpy()
            w = f.weight.to_numpy()
            mean = float((w * x).sum() / w.sum())
            m.append((mean, float(((w * (x - mean)) ** 2).sum() / w.sum() ** 2)))
        z = abs(m[0][0] - m[1][0]) / np.sqrt(m[0][1] + m[1][1])
        crit = float(norm.ppf(1 - family / 2))
        ci = (f"+- {1.96 * np.sqrt(m[0][1]):.3g}", f"+- {1.96 * np.sqrt(m[1][1]):.3g}")
        rows.append(_row(frames, f"mean {what}", m[0][0], ci[0], m[1][0], ci[1], float(z), crit))
    return rows


def alerting(frame: pd.DataFrame) -> pd.DataFrame:
    w = frame.weight
    rows = []
    for name in ALERT_OUTCOMES:
        sel = frame.alert_outcome == name
        lead = frame.alert_lead_s[sel].dropna()
        rows.append(
            {
                "outcome": name,
                "encounters": int(sel.sum()),
                "weighted_share": float(w[sel].sum() / w.sum()),
                "lead_median_s": float(lead.median()) if len(lead) else float("nan"),
                "lead_p5_s": float(np.percentile(lead, 5)) if len(lead) else float("nan"),
            }
        )
    return pd.DataFrame(rows)


SLOWC_LEVELS = (10.0, 25.0, 50.0, 75.0)  # the severities whose weighted exceedance the table gives


def _weighted_quantile(x: np.ndarray, w: np.ndarray, q: float) -> float:
    order = np.argsort(x)
    cum = np.cumsum(w[order]) / w.sum()
    return float(x[order][min(np.searchsorted(cum, q), len(x) - 1)])


def slowc_table(frame: pd.DataFrame) -> pd.DataFrame:
    """The weighted distribution of the severity of loss of well clear (``slowc_*``, DEGAS's SLoWC,
    0 to 100) over the encounters with a LoWC, per flight: their weighted share, the weighted mean,
    median and 90th percentile, and the weighted share at or above each of :data:`SLOWC_LEVELS`."""
    w = frame.weight.to_numpy(float)
    rows = []
    for tag in ("unmitigated", "mitigated"):
        lowc = frame[f"lowc_{tag}"].to_numpy(bool)
        x, wl = frame[f"slowc_{tag}"].to_numpy(float)[lowc], w[lowc]
        row = {"flight": tag, "encounters_with_lowc": int(lowc.sum()), "p_lowc": float(wl.sum() / w.sum())}
        if lowc.any():
            row |= {
                "slowc_mean": float((wl * x).sum() / wl.sum()),
                "slowc_median": _weighted_quantile(x, wl, 0.5),
                "slowc_p90": _weighted_quantile(x, wl, 0.9),
                **{f"share_slowc_ge_{v:g}": float(wl[x >= v].sum() / wl.sum()) for v in SLOWC_LEVELS},
            }
        rows.append(row)
    return pd.DataFrame(rows)


VMD_BINS_FT = (0.0, 100.0, 500.0, float("inf"))  # |VMD| at TCA: the pairing's inner VMD bins
CLOSURE_BINS_KT = (0.0, 100.0, 200.0, 300.0, float("inf"))  # relative speed at TCA


def _bin_labels(edges, unit: str) -> list[str]:
    return [
        f"{lo:g}-{hi:g} {unit}" if np.isfinite(hi) else f">= {lo:g} {unit}" for lo, hi in zip(edges[:-1], edges[1:])
    ]


def by_class(frame: pd.DataFrame, n_boot: int, seed: int, labels: dict) -> pd.DataFrame:
    """Risk and LoWC ratios with their intervals by encounter class: whether the intruder manoeuvres
    (turns or climbs / descends) before TCA (MIT LL's ``getNominalManeuvers.m``), the |VMD| bin and the
    closure-rate bin at TCA.  A class without an unmitigated event has NaN ratios."""
    classes = {
        "intruder manoeuvre before TCA": np.where(
            frame.intruder_turn_before_tca.to_numpy(bool) | frame.intruder_vertical_before_tca.to_numpy(bool),
            "yes",
            "no",
        ),
        "VMD at TCA (absolute)": pd.cut(
            frame.vmd_ft.abs(), VMD_BINS_FT, right=False, labels=_bin_labels(VMD_BINS_FT, "ft")
        ),
        "closure rate at TCA": pd.cut(
            frame.rel_speed_tca_kt, CLOSURE_BINS_KT, right=False, labels=_bin_labels(CLOSURE_BINS_KT, "kt")
        ),
    }
    rows = []
    for cls, values in classes.items():
        values = np.asarray(values, dtype=object)
        for v in pd.unique(values[pd.notna(values)]):
            part = frame[values == v]
            m = safety_metrics(part, n_boot, seed, labels).set_index("metric")
            row = {
                "class": cls,
                "value": str(v),
                "encounters": len(part),
                "weighted_share": float(part.weight.sum() / frame.weight.sum()),
            }
            for name in ("nmac", "lowc"):
                row |= {
                    f"{name}_events_unmitigated": int(m.loc[name, "events_unmitigated"]),
                    f"{name}_ratio": m.loc[name, "ratio"],
                    f"{name}_ratio_ci_low": m.loc[name, "ratio_ci_low"],
                    f"{name}_ratio_ci_high": m.loc[name, "ratio_ci_high"],
                }
            rows.append(row)
    return pd.DataFrame(rows).sort_values(["class", "value"], kind="stable").reset_index(drop=True)
