"""plot: the traffic density map, alerts over time and the separation histogram."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from models import units as u  # noqa: E402
from reports import io  # noqa: E402

LEVEL_COLOURS = ("#f2c94c", "#f2994a", "#d7301f", "#6a1b9a")


def draw(run, prm, level_names, name: str, title: str, folder: Path, dpi: int) -> list[Path]:
    r = run.result
    out = []
    fig, ax = plt.subplots(figsize=(6.4, 5.6))
    ex, ey = r.density_edges
    steps = max(len(r.t), 1)
    cell = (ex[1] - ex[0]) * (ey[1] - ey[0])
    im = ax.pcolormesh(ex, ey, (r.density_hist / steps / cell * 100.0).T, cmap="viridis", shading="flat")
    ax.set_aspect("equal")
    ax.set_xlabel("x east [nmi]")
    ax.set_ylabel("y north [nmi]")
    fig.colorbar(im, ax=ax, label="aircraft per 100 nmi² (time average)")
    ax.set_title(f"{title}: density, {r.flights} flights, {prm.duration:.0f} s simulated")
    out.append(io.save_figure(folder / f"{name}_density.png", fig, dpi))

    fig, ax = plt.subplots(figsize=(8.5, 4.2))
    for k, lv in enumerate(level_names):
        ax.plot(r.t, r.alerts_by_level[:, k], color=LEVEL_COLOURS[k], lw=1.2, label=f"{lv} or above")
    ax.plot(r.t, r.alerts_by_level[:, len(level_names)], color=LEVEL_COLOURS[3], lw=1.6, label="LoWC")
    ax.set_xlabel("simulated time [s]")
    ax.set_ylabel("alerted pairs")
    ax.set_title(f"{title}: DWC alerts over time ({r.flights} flights)")
    ax.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5))
    ax.grid(alpha=0.3)
    fig.tight_layout()
    out.append(io.save_figure(folder / f"{name}_alerts.png", fig, dpi))

    fig, ax = plt.subplots(figsize=(6.8, 4.2))
    sep = r.min_separation
    top = 3.0  # nmi: the episodes beyond (alerts resolved or passing wide) are stacked in the last bin
    if len(sep):
        ax.hist(np.minimum(sep, top), bins=np.linspace(0.0, top, 61), color="#3182bd")
    ax.axvline(0.66, color="#d7301f", ls="--", lw=1.2, label="DTHR 0.66 nmi")
    ax.axvline(prm.nmac[0] / u.NMI, color="k", ls=":", lw=1.2, label=f"NMAC {prm.nmac[0] / u.FT:g} ft")
    ax.set_xlabel("smallest horizontal separation of an alert episode [nmi]")
    ax.set_ylabel("alert episodes")
    beyond = int((sep > top).sum())
    ax.set_title(
        f"{title}: separation of alerted pairs ({len(sep)} episodes)"
        + (f"\n{beyond} beyond {top:.0f} nmi in the last bin" if beyond else ""),
        fontsize=11,
    )
    ax.legend(fontsize=8)
    fig.tight_layout()
    out.append(io.save_figure(folder / f"{name}_separation.png", fig, dpi))
    return out


def render(run, prm, level_names, name: str, title: str, dpi: int) -> dict:
    return io.render_pngs(draw, run, prm, level_names, name, title, dpi=dpi)
