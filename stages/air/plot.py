"""plot: trajectory map with the CPA marked, and WCS(t) with separations.

Figures are written atomically as PNG with fixed metadata, so the same
config gives the same bytes.
"""
from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from models import units as u  # noqa: E402
from pipeline import io  # noqa: E402

SCORE_NAMES = ["None", "Preventive", "Corrective", "Warning", "LoWC"]
SCORE_COLOURS = ["#bbbbbb", "#f2c744", "#f08c2b", "#d7301f", "#7a0177"]


def trajectory_map(sim, det, title: str, path: Path, dpi: int):
    traj = sim.traj
    own = sim.ownship
    mean_lat = np.nanmean(sim.lat)
    aspect = 1.0 / np.cos(np.radians(mean_lat))
    width = max(np.nanmax(sim.lon) - np.nanmin(sim.lon), 1e-3)
    height = max(np.nanmax(sim.lat) - np.nanmin(sim.lat), 1e-3) * aspect
    fig, ax = plt.subplots(figsize=(9, float(np.clip(9 * height / width, 3.5, 9)) + 1.2))
    for n, name in enumerate(traj.ids):
        ok = np.isfinite(sim.lat[:, n])
        style = dict(lw=2.6, ls="-", zorder=2) if n == own else dict(lw=1.4, ls="--", zorder=3)
        role = "ownship" if n == own else "intruder"
        ax.plot(sim.lon[ok, n], sim.lat[ok, n], label=f"{name} ({role})", **style)
        ax.plot(sim.lon[ok, n][0], sim.lat[ok, n][0], "o", color="k", ms=4, zorder=3)
        ax.annotate(f"{name} start", (sim.lon[ok, n][0], sim.lat[ok, n][0]), textcoords="offset points",
                    xytext=(6, 6 if n == own else -12), fontsize=8)
    alert = np.isfinite(sim.lat[:, own]) & (det.wcs[:, own] > 0)
    for s in range(1, 5):
        m = alert & (det.wcs[:, own] == s)
        if m.any():
            ax.scatter(sim.lon[m, own], sim.lat[m, own], s=14, color=SCORE_COLOURS[s], zorder=4,
                       label=f"ownship WCS {s} ({SCORE_NAMES[s]})")
    for other in range(len(traj.ids)):
        if other == own:
            continue
        k, d = traj.closest_approach(own, other)
        if k is None:
            continue
        dz = abs(traj.h[k, own] - traj.h[k, other]) / u.FT
        ax.plot([sim.lon[k, own], sim.lon[k, other]], [sim.lat[k, own], sim.lat[k, other]], "k-", lw=0.8)
        ax.scatter([sim.lon[k, own], sim.lon[k, other]], [sim.lat[k, own], sim.lat[k, other]], marker="x",
                   color="k", s=60, zorder=5, label="CPA" if other == (1 if own == 0 else 0) else None)
        ax.annotate(f"CPA {traj.ids[own]}-{traj.ids[other]}\nt = {traj.t[k]:.0f} s\n"
                    f"{d / u.NMI:.2f} nmi, {dz:.0f} ft", (sim.lon[k, own], sim.lat[k, own]),
                    textcoords="offset points", xytext=(12, -36), fontsize=8,
                    bbox=dict(boxstyle="round", fc="white", alpha=0.85))
    ax.set_aspect(aspect)
    ax.set_xlabel("Longitude [deg]")
    ax.set_ylabel("Latitude [deg]")
    ax.set_title(f"{title}: trajectories (dots: start)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="best")
    io.save_figure(path, fig, dpi)


def wcs_timeseries(sim, det, title: str, path: Path, dpi: int):
    traj = sim.traj
    own = sim.ownship
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True, gridspec_kw={"height_ratios": [1, 1.2]})
    a1.step(traj.t, det.wcs[:, own], where="post", color="k", lw=1.4, label=f"{traj.ids[own]} WCS")
    for s in range(1, 5):
        a1.axhspan(s - 0.5, s + 0.5, color=SCORE_COLOURS[s], alpha=0.15, lw=0)
    a1.set_yticks(range(5))
    a1.set_yticklabels([f"{s} {SCORE_NAMES[s]}" for s in range(5)])
    a1.set_ylim(-0.3, 4.5)
    a1.set_ylabel("Well Clear Score")
    a1.set_title(f"{title}: WCS(t) of the ownship")
    a1.grid(alpha=0.3)
    a2b = a2.twinx()
    for other in range(len(traj.ids)):
        if other == own:
            continue
        dh = np.hypot(traj.x[:, own] - traj.x[:, other], traj.y[:, own] - traj.y[:, other]) / u.NMI
        dz = np.abs(traj.h[:, own] - traj.h[:, other]) / u.FT
        a2.plot(traj.t, dh, lw=1.4, color="C0", label=f"horizontal, {traj.ids[other]}")
        a2b.plot(traj.t, dz, lw=1.2, ls="--", color="C3", label=f"vertical, {traj.ids[other]}")
    lo, hi = a2b.get_ylim()
    a2b.set_ylim(min(lo, 0.0), max(hi, 1000.0))
    a2.set_yscale("log")
    a2.set_xlabel("Time [s]")
    a2.set_ylabel("Horizontal separation [nmi]")
    a2b.set_ylabel("Vertical separation [ft]")
    a2.grid(alpha=0.3, which="both")
    h1, l1 = a2.get_legend_handles_labels()
    h2, l2 = a2b.get_legend_handles_labels()
    a2.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper right")
    io.save_figure(path, fig, dpi)


def run(sim, det, name: str, title: str, folder: Path, dpi: int) -> list[Path]:
    folder = Path(folder)
    paths = [folder / f"{name}_trajectories.png", folder / f"{name}_wcs.png"]
    trajectory_map(sim, det, title, paths[0], dpi)
    wcs_timeseries(sim, det, title, paths[1], dpi)
    return paths
