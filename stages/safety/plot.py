"""plot: miss distances unmitigated vs mitigated, the alert lead-time histogram, and the ratios of a
sweep against the swept value (risk ratio vs pilot delay)."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from reports import io  # noqa: E402


def _annotate_spikes(ax, counts: np.ndarray, alerting: float) -> None:
    """Name the lead-time histogram's two spikes where they stand out (three times the median bin):
    0 s, an alert in the very second of the loss (the intruder's vertical-rate bin jumps of the
    encounter model bring it into the volume at once); and the alerting time itself, the corrective
    alert raised by the volume's own time threshold as the intruder closes at a steady rate."""
    base = max(float(np.median(counts[counts > 0])) if (counts > 0).any() else 0.0, 1.0)
    spikes = ((0, "0 s: alert and LoWC in one second\n(vertical-rate jumps of the model)"),)
    k = int(round(alerting))
    if 0 < k < len(counts):
        spikes += ((k, f"{k} s: the corrective alert's own\nalerting time on a steady closure"),)
    for k, text in spikes:
        if counts[k] >= 3 * base:
            ax.annotate(
                text,
                xy=(k, counts[k]),
                xytext=(k + 6, counts[k] * 0.9),
                fontsize=7.5,
                arrowprops={"arrowstyle": "->", "lw": 0.7, "color": "0.3"},
            )


def _miss_distances_3d(frame, name: str, title: str, nmac_h_ft: float, nmac_v_ft: float, folder: Path, dpi: int):
    """Horizontal against vertical miss distance at the closest horizontal approach, unmitigated and
    mitigated side by side, each encounter coloured by its importance weight (log scale), the NMAC
    cylinder drawn."""
    from matplotlib.colors import LogNorm
    from matplotlib.patches import Rectangle

    fig, axes = plt.subplots(1, 3, figsize=(11.0, 4.6), gridspec_kw={"width_ratios": [1, 1, 0.05]})
    axes, cax = axes[:2], axes[2]
    axes[1].sharex(axes[0])
    axes[1].sharey(axes[0])
    w = frame.weight.to_numpy(float)
    norm = LogNorm(vmin=max(w.min(), 1e-12), vmax=max(w.max(), w.min() * 10))
    for ax, tag in zip(axes, ("unmitigated", "mitigated")):
        h, v = frame[f"min_h_{tag}_ft"].to_numpy(), frame[f"v_at_min_h_{tag}_ft"].to_numpy()
        order = np.argsort(w)  # the heaviest on top
        sc = ax.scatter(h[order], v[order], c=w[order], s=6, cmap="viridis", norm=norm, alpha=0.8, lw=0)
        ax.add_patch(Rectangle((0, 0), nmac_h_ft, nmac_v_ft, fill=False, ec="#c53030", lw=1.0, label="NMAC cylinder"))
        ax.set_xscale("symlog", linthresh=100)
        ax.set_yscale("symlog", linthresh=10)
        ax.set_xlabel(f"horizontal miss distance, {tag} [ft]")
        ax.set_title(f"{tag}")
    axes[0].set_ylabel("vertical separation at it [ft]")
    axes[0].legend(fontsize=8, loc="upper left")
    fig.colorbar(sc, cax=cax, label="importance weight (log scale)")
    fig.suptitle(f"{title}: miss distances at the closest horizontal approach ({len(frame)} encounters)", fontsize=10)
    return io.save_figure(folder / f"{name}_miss_distances_3d.png", fig, dpi)


def draw(
    frame, name: str, title: str, nmac_h_ft: float, alerting_s: tuple, nmac_v_ft: float, folder: Path, dpi: int
) -> list[Path]:
    """The miss-distance scatter (``nmac_h_ft`` marked), the weighted horizontal-against-vertical miss
    distances (the NMAC cylinder ``nmac_h_ft`` x ``nmac_v_ft`` drawn) and the lead-time histogram (the
    pilot level's alerting and early alerting times, ``alerting_s``, marked; its spikes named)."""
    out = []
    fig, ax = plt.subplots(figsize=(6.2, 5.6))
    u, m = frame.min_h_unmitigated_ft.to_numpy(), frame.min_h_mitigated_ft.to_numpy()
    nmac0, nmac1 = frame.nmac_unmitigated.to_numpy(), frame.nmac_mitigated.to_numpy()
    lo = max(1.0, float(np.nanmin(np.concatenate([u, m]))) * 0.8)
    hi = float(np.nanmax(np.concatenate([u, m]))) * 1.25
    ax.scatter(u[~nmac0], m[~nmac0], s=5, alpha=0.45, color="#2b6cb0", label="no NMAC unmitigated")
    ax.scatter(u[nmac0], m[nmac0], s=9, alpha=0.8, color="#c53030", label="NMAC unmitigated")
    ax.scatter(u[nmac1], m[nmac1], s=30, facecolors="none", edgecolors="k", lw=0.8, label="NMAC mitigated")
    ax.plot([lo, hi], [lo, hi], color="0.4", lw=0.8, ls="--", label="no change")
    ax.axhline(nmac_h_ft, color="#dd6b20", lw=0.8, ls=":", label=f"NMAC horizontal {nmac_h_ft:g} ft")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    ax.set_xlabel("smallest horizontal separation, unmitigated [ft]")
    ax.set_ylabel("smallest horizontal separation, mitigated [ft]")
    ax.set_title(f"{title}\nmiss distances ({len(frame)} encounters)")
    ax.legend(fontsize=8, loc="lower right")  # below the diagonal: nothing is drawn there
    out.append(io.save_figure(folder / f"{name}_miss_distances.png", fig, dpi))
    out.append(_miss_distances_3d(frame, name, title, nmac_h_ft, nmac_v_ft, folder, dpi))

    fig, ax = plt.subplots(figsize=(7.0, 4.2))
    lead = frame.alert_lead_s.dropna().to_numpy()
    if lead.size:
        counts, _, _ = ax.hist(
            lead, bins=np.arange(0, max(lead.max(), 1) + 2) - 0.5, color="#2f855a", edgecolor="white", lw=0.3
        )
        _annotate_spikes(ax, counts, alerting_s[0])
    for t, what, style in ((alerting_s[0], "alerting time", "--"), (alerting_s[1], "early alerting time", ":")):
        ax.axvline(t, color="0.3", lw=0.9, ls=style, label=f"{what} {t:g} s")
    ax.legend(fontsize=8)
    ax.set_xlabel("alert lead time before the loss of well clear [s] (unmitigated flight)")
    ax.set_ylabel("encounters (unweighted)")
    ax.set_title(f"{title}\nalert lead time ({lead.size} encounters with an alert and a LoWC)")
    out.append(io.save_figure(folder / f"{name}_alert_lead_time.png", fig, dpi))
    return out


def draw_ratios(metrics, swept: str, name: str, title: str, folder: Path, dpi: int) -> list[Path]:
    """Risk ratio and LoWC ratio with their 95 % intervals against the swept value (one x per group)."""
    fig, ax = plt.subplots(figsize=(7.0, 4.4))
    x_labels = sorted(metrics[swept].unique(), key=_order)
    numeric = all(_order(v)[0] == 0 for v in x_labels)
    x = np.array([float(v) for v in x_labels]) if numeric else np.arange(len(x_labels), dtype=float)
    width = 0.012 * (np.ptp(x) if len(x) > 1 else 1.0) if numeric else 0.12
    series = (
        ("nmac", "#c53030", "risk ratio (NMAC)", -width),
        ("nmac_induced", "#dd6b20", "induced part of the risk ratio", 0.0),
        ("lowc", "#2b6cb0", "LoWC ratio", width),
    )
    for metric, colour, label, shift in series:
        g = metrics[metrics.metric == metric].set_index(swept).loc[x_labels]
        err = np.vstack([g.ratio - g.ratio_ci_low, g.ratio_ci_high - g.ratio]).clip(min=0)
        # a numeric sweep is joined by lines; categories (sensors, pilots) are not an order to join
        ax.errorbar(x + shift, g.ratio, yerr=err, fmt="o-" if numeric else "o", color=colour, capsize=4, label=label)
    if not numeric:
        ax.set_xticks(x, [str(v) for v in x_labels])
    ax.set_xlabel(swept + (" [s]" if swept.endswith("_s") else ""))
    ax.set_ylabel("mitigated / unmitigated probability")
    ax.set_ylim(bottom=0)
    ax.axhline(1.0, color="0.5", lw=0.8, ls="--")
    n = int(metrics[metrics.metric == "nmac"].encounters.max())
    ax.set_title(f"{title}: ratios, 95 % bootstrap intervals ({n} encounters each)")
    ax.legend(fontsize=8)
    return [io.save_figure(folder / f"{name}_ratios.png", fig, dpi)]


def _order(v):
    try:
        return (0, float(v), "")
    except (TypeError, ValueError):
        return (1, 0.0, str(v))


def render(frame, name: str, title: str, dpi: int, nmac_h_ft: float, alerting_s: tuple, nmac_v_ft: float) -> dict:
    return io.render_pngs(draw, frame, name, title, nmac_h_ft, alerting_s, nmac_v_ft, dpi=dpi)
