"""plot: trajectory map with the CPA marked, WCS(t) with separations, and the
DAIDALUS-style guidance bands of one step (track compass rose, bars for ground
speed, vertical speed and altitude, coloured by region).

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
from reports import io  # noqa: E402
from stages.air.figure_style import REGION_COLOURS, SCORE_COLOURS, SCORE_NAMES  # noqa: E402
from stages.air.resolution_plot import resolution_tasks  # noqa: E402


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
        ax.annotate(
            f"{name} start",
            (sim.lon[ok, n][0], sim.lat[ok, n][0]),
            textcoords="offset points",
            xytext=(6, 6 if n == own else -12),
            fontsize=8,
        )
    alert = np.isfinite(sim.lat[:, own]) & (det.wcs[:, own] > 0)
    for s in range(1, 5):
        m = alert & (det.wcs[:, own] == s)
        if m.any():
            ax.scatter(
                sim.lon[m, own],
                sim.lat[m, own],
                s=14,
                color=SCORE_COLOURS[s],
                zorder=4,
                label=f"ownship WCS {s} ({SCORE_NAMES[s]})",
            )
    for other in range(len(traj.ids)):
        if other == own:
            continue
        k, d = traj.closest_approach(own, other)
        if k is None:
            continue
        dz = abs(traj.h[k, own] - traj.h[k, other]) / u.FT
        ax.plot([sim.lon[k, own], sim.lon[k, other]], [sim.lat[k, own], sim.lat[k, other]], "k-", lw=0.8)
        ax.scatter(
            [sim.lon[k, own], sim.lon[k, other]],
            [sim.lat[k, own], sim.lat[k, other]],
            marker="x",
            color="k",
            s=60,
            zorder=5,
            label="CPA" if other == (1 if own == 0 else 0) else None,
        )
        ax.annotate(
            f"CPA {traj.ids[own]}-{traj.ids[other]}\nt = {traj.t[k]:.0f} s\n{d / u.NMI:.2f} nmi, {dz:.0f} ft",
            (sim.lon[k, own], sim.lat[k, own]),
            textcoords="offset points",
            xytext=(45, -70),
            fontsize=8,
            bbox=dict(boxstyle="round", fc="white", alpha=0.85),
            arrowprops=dict(arrowstyle="-", color="k", lw=0.6),
        )
    ax.set_aspect(aspect)
    ax.set_xlabel("Longitude [deg]")
    ax.set_ylabel("Latitude [deg]")
    ax.set_title(f"{title}: trajectories (dots: start)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    io.save_figure(path, fig, dpi)


def vertical_profile(sim, det, title: str, path: Path, dpi: int):
    """Altitude (ft) against time of every aircraft of the nominal flight, the ownship's alerts marked
    by WCS (a climbing or descending intruder shows here, not on the map)."""
    traj, own = sim.traj, sim.ownship
    fig, ax = plt.subplots(figsize=(10, 4.2))
    for n, name in enumerate(traj.ids):
        ok = np.isfinite(traj.h[:, n])
        style = dict(lw=2.4, ls="-") if n == own else dict(lw=1.4, ls="--")
        ax.plot(traj.t[ok], traj.h[ok, n] / u.FT, label=f"{name} ({'ownship' if n == own else 'intruder'})", **style)
    for s in range(1, 5):
        m = np.isfinite(traj.h[:, own]) & (det.wcs[:, own] == s)
        if m.any():
            ax.scatter(
                traj.t[m],
                traj.h[m, own] / u.FT,
                s=10,
                color=SCORE_COLOURS[s],
                zorder=4,
                label=f"ownship WCS {s} ({SCORE_NAMES[s]})",
            )
    lo, hi = ax.get_ylim()
    if hi - lo < 2000.0:  # level flight: a 2,000 ft window around it, not a 0.1 ft one
        mid = 0.5 * (lo + hi)
        ax.set_ylim(mid - 1000.0, mid + 1000.0)
    ax.set_xlabel("Time [s]")
    ax.set_ylabel("Altitude [ft]")
    ax.set_title(f"{title}: vertical profile")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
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
    hi = max(hi, 1000.0)
    a2b.set_ylim(min(lo, -0.04 * hi), hi)  # a 0 ft separation stays visible above the axis
    a2.set_yscale("log")
    a2.set_xlabel("Time [s]")
    a2.set_ylabel("Horizontal separation [nmi]")
    a2b.set_ylabel("Vertical separation [ft]")
    a2.grid(alpha=0.3, which="both")
    h1, l1 = a2.get_legend_handles_labels()
    h2, l2 = a2b.get_legend_handles_labels()
    a2.legend(h1 + h2, l1 + l2, fontsize=8, loc="upper right")
    io.save_figure(path, fig, dpi)


BAR_DIMS = (("hs", "Ground speed [kt]"), ("vs", "Vertical speed [fpm]"), ("alt", "Altitude [ft]"))


def _wind_label(wind) -> str:
    """'wind 20 kt from 270 deg' of an (east, north) m/s wind vector."""
    speed = float(np.hypot(*wind))
    frm = float(np.degrees(np.arctan2(-wind[0], -wind[1])) % 360.0)
    return f"wind {speed / u.KT:.0f} kt from {frm:03.0f} deg"


def bands_figure(bands_rows, res_rows, title: str, path: Path, dpi: int, air_frame: bool = False) -> Path:
    """Bands of one snapshot from the bands/resolutions tables (deg, kt, fpm, ft); ``air_frame``: the
    bands were computed under wind, so the direction is the heading and the speed the airspeed."""
    from matplotlib.patches import Patch  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it

    fig = plt.figure(figsize=(11, 5.2))
    ax = fig.add_subplot(1, 2, 1, projection="polar")
    ax.set_theta_zero_location("N")
    ax.set_theta_direction(-1)
    own = {r.dimension: r for r in res_rows.itertuples()}
    for r in bands_rows[bands_rows.dimension == "hdir"].itertuples():
        th = np.radians(np.linspace(r.low, r.up, max(2, int(r.up - r.low) + 2)))
        ax.fill_between(th, 0.75, 1.0, color=REGION_COLOURS.get(r.region, "#999999"), linewidth=0)
    if "hdir" in own:
        o = own["hdir"]
        ax.annotate(
            "",
            xy=(np.radians(o.ownship_value), 0.95),
            xytext=(0, 0),
            arrowprops=dict(arrowstyle="-|>", color="k", lw=2),
        )
        for val, style in ((o.resolution_up_or_right, "--"), (o.resolution_down_or_left, ":")):
            if np.isfinite(val):
                ax.plot([np.radians(val)] * 2, [0.6, 1.0], style, color="#3182bd", lw=2)
    ax.set_ylim(0, 1.0)
    ax.set_yticks([])
    ax.text(
        0.5,
        -0.14,
        f"{'Heading' if air_frame else 'Track'} [deg]: ownship arrow, resolutions dashed (right) / dotted (left)",
        fontsize=9,
        ha="center",
        transform=ax.transAxes,
    )
    for k, (dim, label) in enumerate(BAR_DIMS):
        if air_frame and dim == "hs":
            label = "Airspeed [kt]"
        bx = fig.add_axes([0.56, 0.70 - 0.27 * k, 0.40, 0.12])
        for r in bands_rows[bands_rows.dimension == dim].itertuples():
            bx.barh(0, r.up - r.low, left=r.low, color=REGION_COLOURS.get(r.region, "#999999"), height=1.0)
        if dim in own:
            o = own[dim]
            bx.axvline(o.ownship_value, color="k", lw=2)
            for val, style in ((o.resolution_up_or_right, "--"), (o.resolution_down_or_left, ":")):
                if np.isfinite(val):
                    bx.axvline(val, color="#3182bd", ls=style, lw=2)
        sub = bands_rows[bands_rows.dimension == dim]
        if len(sub):
            bx.set_xlim(sub.low.min(), sub.up.max())
        bx.set_yticks([])
        bx.set_xlabel(label, fontsize=9)
    handles = [Patch(color=c, label=n) for n, c in REGION_COLOURS.items() if n != "UNKNOWN"]
    fig.legend(handles=handles, loc="lower center", ncol=5, fontsize=8)
    fig.suptitle(title)
    fig.subplots_adjust(left=0.03, right=0.98, top=0.88, bottom=0.16)
    try:
        return io.write_figure(path, fig, dpi)
    finally:
        plt.close(fig)


def dac_grid(sim, det, cell: float, title: str, path: Path, dpi: int) -> Path:
    """The thesis' DAC (chapter 2.1, Fig. 6): aircraft binned into square cells of side ``cell`` from
    the traffic's south-west corner at each step, each compared only with its own and the 8 adjacent
    cells.  Three snapshots (the first alert, the first step the intruder enters the ownship's
    neighbourhood, the CPA): cells, the ownship's 3 x 3 neighbourhood, positions and the last 120 s."""
    from matplotlib.patches import (
        Rectangle,  # lazy: start-up (matplotlib about 0.9 s to import), only this path needs it
    )

    traj, own = sim.traj, sim.ownship
    t = traj.t
    others = [j for j in range(len(traj.ids)) if j != own]

    def cells(k):
        ok = np.isfinite(traj.x[k])
        x0, y0 = np.nanmin(traj.x[k, ok]), np.nanmin(traj.y[k, ok])
        return x0, y0, np.floor((traj.x[k] - x0) / cell), np.floor((traj.y[k] - y0) / cell)

    def adjacent(k):
        _, _, ix, iy = cells(k)
        return any(abs(ix[j] - ix[own]) <= 1 and abs(iy[j] - iy[own]) <= 1 for j in others)

    alerts = np.flatnonzero(det.wcs[:, own] > 0)
    near = [k for k in range(len(t)) if np.isfinite(traj.x[k, own]) and adjacent(k)]
    k_cpa = traj.closest_approach(own, others[0])[0] if others else None
    shots = [(int(alerts[0]), "first alert")] if alerts.size else []
    shots += [(near[0], "intruder enters the neighbourhood")] if near else []
    shots += [(k_cpa, "CPA")] if k_cpa is not None else []
    shots = sorted({k: lab for k, lab in shots}.items())
    fig, axes = plt.subplots(1, len(shots), figsize=(5.2 * len(shots), 5.6), squeeze=False)
    for ax, (k, lab) in zip(axes[0], shots):
        x0, y0, ix, iy = cells(k)
        cx, cy = ix[own], iy[own]
        span = 4
        for gx in range(int(cx) - span, int(cx) + span + 2):
            ax.axvline((x0 + gx * cell) / u.NMI, color="#bbbbbb", lw=0.6)
        for gy in range(int(cy) - span, int(cy) + span + 2):
            ax.axhline((y0 + gy * cell) / u.NMI, color="#bbbbbb", lw=0.6)
        ax.add_patch(
            Rectangle(
                ((x0 + (cx - 1) * cell) / u.NMI, (y0 + (cy - 1) * cell) / u.NMI),
                3 * cell / u.NMI,
                3 * cell / u.NMI,
                color="#9ecae1",
                alpha=0.45,
                lw=0,
                label="ownship neighbourhood (3 x 3)",
            )
        )
        trail = (t >= t[k] - 120.0) & (t <= t[k])
        for j, name in enumerate(traj.ids):
            colour = "C0" if j == own else "C3"
            ax.plot(traj.x[:, j] / u.NMI, traj.y[:, j] / u.NMI, color=colour, lw=0.6, alpha=0.5)
            ax.plot(
                traj.x[trail, j] / u.NMI, traj.y[trail, j] / u.NMI, color=colour, lw=2.2, label=f"{name}, last 120 s"
            )
            ax.plot(traj.x[k, j] / u.NMI, traj.y[k, j] / u.NMI, "o", color=colour, ms=6)
        ax.set_xlim((x0 + (cx - span) * cell) / u.NMI, (x0 + (cx + span + 1) * cell) / u.NMI)
        ax.set_ylim((y0 + (cy - span) * cell) / u.NMI, (y0 + (cy + span + 1) * cell) / u.NMI)
        ax.set_aspect("equal")
        ax.set_xlabel("East [nmi]")
        ax.set_ylabel("North [nmi]")
        inside = "in" if adjacent(k) else "outside"
        ax.set_title(
            f"t = {t[k]:.0f} s ({lab})\nintruder {inside} the neighbourhood, WCS {int(det.wcs[k, own])}", fontsize=10
        )
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.12), ncol=2)
    fig.suptitle(f"{title}: DAC grid, {cell / u.NMI:g} nmi cells, adjacent cells only (the thesis' setting)", y=1.03)
    return io.save_figure(path, fig, dpi)


def render(sim, det, snap, outcome, name: str, title: str, dpi: int, dac_cell: float | None = None) -> dict:
    """Every figure of an air run as PNG bytes by file name (cached as one stage); ``dac_cell`` (m):
    also the thesis' DAC grid figure with cells of that side (drawn in forked workers: ``io.draw_all``)."""
    tasks = [
        (f"{name}_trajectories.png", lambda p: trajectory_map(sim, det, title, p, dpi)),
        (f"{name}_wcs.png", lambda p: wcs_timeseries(sim, det, title, p, dpi)),
        (f"{name}_vertical_profile.png", lambda p: vertical_profile(sim, det, title, p, dpi)),
    ]
    if dac_cell is not None and len(sim.traj.ids) > 1:
        tasks.append((f"{name}_dac_grid.png", lambda p: dac_grid(sim, det, dac_cell, title, p, dpi)))
    if snap is not None:
        frame = f", heading / airspeed in {_wind_label(sim.traj.wind)}" if snap.air_frame else ""
        tasks.append(
            (
                f"{name}_bands.png",
                lambda p: bands_figure(
                    snap.bands,
                    snap.resolutions,
                    f"{title}: ownship bands at t = {snap.time_s:.0f} s{frame}",
                    p,
                    dpi,
                    air_frame=snap.air_frame,
                ),
            )
        )
    if outcome and outcome.get("recovered"):
        tasks += resolution_tasks(sim, det, outcome, name, title, dpi)
    return io.draw_all(tasks)
