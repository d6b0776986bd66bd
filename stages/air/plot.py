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


REGION_COLOURS = {
    "NONE": "#cfe8cf",
    "FAR": "#f7e27a",
    "MID": "#f2a93b",
    "NEAR": "#d7301f",
    "RECOVERY": "#2ca25f",
    "UNKNOWN": "#999999",
}
BAR_DIMS = (("hs", "Ground speed [kt]"), ("vs", "Vertical speed [fpm]"), ("alt", "Altitude [ft]"))


def _wind_label(wind) -> str:
    """'wind 20 kt from 270 deg' of an (east, north) m/s wind vector."""
    speed = float(np.hypot(*wind))
    frm = float(np.degrees(np.arctan2(-wind[0], -wind[1])) % 360.0)
    return f"wind {speed / u.KT:.0f} kt from {frm:03.0f} deg"


def bands_figure(bands_rows, res_rows, title: str, path: Path, dpi: int, air_frame: bool = False) -> Path:
    """Bands of one snapshot from the bands/resolutions tables (deg, kt, fpm, ft); ``air_frame``: the
    bands were computed under wind, so the direction is the heading and the speed the airspeed."""
    from matplotlib.patches import Patch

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
    from matplotlib.patches import Rectangle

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


RES_COLOURS = ["#1f77b4", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22", "#ff7f0e"]
VALUE_UNIT = {"track": "deg", "gs": "kt", "vs": "fpm", "alt": "ft", "ra": "fpm"}


def value_label(r) -> str:
    """'track_right 61 deg, return CPA-5 s': a resolution with its value's unit."""
    return f"{r.name} {r.value:,.0f} {VALUE_UNIT.get(r.kind, '')}, return CPA{r.return_offset_s:+.0f} s"


def _encounter_window(sim, resolved, recovered, pad_nmi: float = 2.0):
    """East/North limits (nmi) around the encounter: the alert - 60 s to the CPA + 120 s."""
    t = sim.traj.t
    win = (t >= resolved.ctx.t_alert - 60) & (t <= resolved.ctx.t_cpa + 120)
    xs = np.concatenate([sim.traj.x[win].ravel()] + [r.states[r.t <= resolved.ctx.t_cpa + 120, 0] for r in recovered])
    ys = np.concatenate([sim.traj.y[win].ravel()] + [r.states[r.t <= resolved.ctx.t_cpa + 120, 1] for r in recovered])
    if not np.isfinite(xs).any():
        return None
    return (
        (np.nanmin(xs) / u.NMI - pad_nmi, np.nanmax(xs) / u.NMI + pad_nmi),
        (np.nanmin(ys) / u.NMI - pad_nmi, np.nanmax(ys) / u.NMI + pad_nmi),
    )


def _nominal_paths(ax, sim, coord):
    """The nominal flights (ownship solid grey, intruders dashed red) in ``coord(j) -> (x, y)``."""
    own = sim.ownship
    for j, name in enumerate(sim.traj.ids):
        x, y = coord(j)
        ax.plot(
            x, y, "-" if j == own else "--", color="#444444" if j == own else "#d62728", lw=1.2, label=f"{name} nominal"
        )


def resolution_tasks(sim, det, outcome, name: str, title: str, dpi: int) -> list:
    """(file name, draw(path)) of the resolution figures: every resolution with its recovery on one map,
    WCS(t) per resolution against the nominal, one panel figure per resolution (map, vertical profile,
    WCS: the thesis' per-resolution figures), and the chosen one's WCS with earlier returns."""
    recovered, costs, resolved = outcome["recovered"], outcome["costs"], outcome["resolved"]
    chosen = costs[costs.chosen].resolution.iloc[0]
    lims = _encounter_window(sim, resolved, recovered)
    tasks = [
        (
            f"{name}_resolutions_map.png",
            lambda p: resolutions_map(sim, resolved, recovered, chosen, lims, title, p, dpi),
        ),
        (
            f"{name}_resolutions_wcs.png",
            lambda p: resolutions_wcs(sim, det, resolved, recovered, chosen, title, p, dpi),
        ),
    ]
    for c, r in enumerate(recovered):
        tasks.append(
            (
                f"{name}_resolution_{r.name}.png",
                lambda p, c=c, r=r: resolution_panel(
                    sim, det, resolved, lims, r, RES_COLOURS[c % len(RES_COLOURS)], r.name == chosen, title, p, dpi
                ),
            )
        )
    if outcome.get("offsets") is not None:
        tasks.append(
            (
                f"{name}_return_offsets_wcs.png",
                lambda p: return_offsets(sim, resolved, outcome["offsets"], title, p, dpi),
            )
        )
    return tasks


def resolutions_map(sim, resolved, recovered, chosen, lims, title, path, dpi):
    own = sim.ownship
    fig, axes = plt.subplots(1, 2, figsize=(14, 6.4))
    for ax, only in zip(axes, (None, chosen)):
        _nominal_paths(ax, sim, lambda j: (sim.traj.x[:, j] / u.NMI, sim.traj.y[:, j] / u.NMI))
        for c, r in enumerate(recovered):
            if only is not None and r.name != only:
                continue
            colour = RES_COLOURS[c % len(RES_COLOURS)]
            ok = np.isfinite(r.states[:, 0])
            ax.plot(r.states[ok, 0] / u.NMI, r.states[ok, 1] / u.NMI, color=colour, lw=1.6, label=value_label(r))
            kr = np.searchsorted(r.t, r.t_return)
            if kr < len(r.t) and ok[kr]:
                ax.plot(r.states[kr, 0] / u.NMI, r.states[kr, 1] / u.NMI, "o", color=colour, ms=4)
        ka = resolved.ctx.k_alert
        ax.plot(sim.traj.x[ka, own] / u.NMI, sim.traj.y[ka, own] / u.NMI, "k^", ms=7, label="manoeuvre start")
        if lims is not None:
            ax.set_xlim(*lims[0])
            ax.set_ylim(*lims[1])
        ax.set_xlabel("East [nmi]")
        ax.set_ylabel("North [nmi]")
        ax.set_aspect("equal", adjustable="box")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
        ax.set_title("every resolution (dots: return start)" if only is None else f"chosen: {chosen}")
    fig.suptitle(f"{title}: resolutions and recovery")
    return io.save_figure(path, fig, dpi)


def resolutions_wcs(sim, det, resolved, recovered, chosen, title, path, dpi):
    """WCS per resolution, small offsets inside each score's band so lines do not hide each other."""
    t = sim.traj.t
    fig, ax = plt.subplots(figsize=(12, 4.8))
    ax.step(t, det.wcs[:, sim.ownship], where="post", color="k", lw=2, label="nominal")
    spread = np.linspace(-0.25, 0.25, len(recovered)) if len(recovered) > 1 else [0.0]
    for c, r in enumerate(recovered):
        ax.step(
            r.t,
            r.wcs + spread[c],
            where="post",
            color=RES_COLOURS[c % len(RES_COLOURS)],
            lw=1.3,
            label=f"{value_label(r)}{' (chosen)' if r.name == chosen else ''}",
        )
    ax.set_yticks(range(5), [f"{s} {n}" for s, n in enumerate(SCORE_NAMES)])
    ax.set_ylim(-0.4, 4.4)
    ax.set_xlabel("Time [s]")
    ax.set_ylabel("Well Clear Score")
    ax.set_xlim(resolved.ctx.t_alert - 60, min(t[-1], resolved.ctx.t_cpa + 240))
    ax.axvline(resolved.ctx.t_cpa, color="grey", ls=":", label="nominal CPA")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    ax.set_title(f"{title}: WCS(t) of each resolution against the nominal flight")
    return io.save_figure(path, fig, dpi)


def return_offsets(sim, resolved, off, title, path, dpi):
    """The chosen resolution's WCS with its return at the CPA and before it (thesis Figs. 37-38)."""
    t = sim.traj.t
    fig, ax = plt.subplots(figsize=(11, 4.2))
    spread = np.linspace(-0.12, 0.12, len(off["offsets"]))
    for c, o in enumerate(off["offsets"]):
        ax.step(
            off["t"],
            off["wcs"][:, c] + spread[c],
            where="post",
            lw=1.5,
            label=f"return at CPA{o:+.0f} s" if o else "return at CPA",
        )
    ax.set_yticks(range(5), [f"{s} {n}" for s, n in enumerate(SCORE_NAMES)])
    ax.set_ylim(-0.4, 4.4)
    ax.set_xlabel("Time [s]")
    ax.set_ylabel("Well Clear Score")
    ax.set_xlim(resolved.ctx.t_alert - 30, min(t[-1], resolved.ctx.t_cpa + 240))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"{title}: {off['name']}, WCS with the return started at and before the CPA")
    return io.save_figure(path, fig, dpi)


def resolution_panel(sim, det, resolved, lims, r, colour: str, chosen: bool, title: str, path: Path, dpi: int) -> Path:
    """One resolution as the thesis draws it: its map with the recovery, altitude against time (the
    vertical resolutions and the RA in substance, the intruder's climb or descent) and its WCS(t)
    against the nominal."""
    own, traj = sim.ownship, sim.traj
    ctx = resolved.ctx
    t0, t1 = ctx.t_alert - 60.0, min(traj.t[-1], ctx.t_cpa + 240.0)
    fig, (am, av, aw) = plt.subplots(1, 3, figsize=(16, 5.4), gridspec_kw={"width_ratios": [1.0, 1.25, 1.25]})
    ok = np.isfinite(r.states[:, 0])
    _nominal_paths(am, sim, lambda j: (traj.x[:, j] / u.NMI, traj.y[:, j] / u.NMI))
    am.plot(r.states[ok, 0] / u.NMI, r.states[ok, 1] / u.NMI, color=colour, lw=1.8, label=f"{r.name} flown")
    am.plot(traj.x[ctx.k_alert, own] / u.NMI, traj.y[ctx.k_alert, own] / u.NMI, "k^", ms=7, label="manoeuvre start")
    kr = np.searchsorted(r.t, r.t_return)
    if kr < len(r.t) and ok[kr]:
        am.plot(r.states[kr, 0] / u.NMI, r.states[kr, 1] / u.NMI, "o", color=colour, ms=5, label="return start")
    if lims is not None:
        am.set_xlim(*lims[0])
        am.set_ylim(*lims[1])
    am.set_aspect("equal", adjustable="box")
    am.set_xlabel("East [nmi]")
    am.set_ylabel("North [nmi]")
    am.set_title("map")
    am.grid(alpha=0.3)
    am.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.2), ncol=2)
    win = (traj.t >= t0) & (traj.t <= t1)
    _nominal_paths(av, sim, lambda j: (traj.t[win], traj.h[win, j] / u.FT))
    rw = (r.t >= t0) & (r.t <= t1) & ok
    av.plot(r.t[rw], r.states[rw, 2] / u.FT, color=colour, lw=1.8, label=f"{r.name} flown")
    lo, hi = av.get_ylim()
    if hi - lo < 1000.0:
        mid = 0.5 * (lo + hi)
        av.set_ylim(mid - 500.0, mid + 500.0)
    for tv, style, lab in (
        (ctx.t_alert, "-", "manoeuvre start"),
        (r.t_return, "--", "return start"),
        (ctx.t_cpa, ":", "nominal CPA"),
    ):
        av.axvline(tv, color="grey", ls=style, lw=1.0, label=lab)
        aw.axvline(tv, color="grey", ls=style, lw=1.0)
    aw.step(traj.t, det.wcs[:, own], where="post", color="k", lw=1.6, label="nominal")
    aw.step(r.t, r.wcs, where="post", color=colour, lw=1.8, label=f"{r.name}")
    aw.set_yticks(range(5), [f"{s} {n}" for s, n in enumerate(SCORE_NAMES)])
    aw.set_ylim(-0.3, 4.3)
    for ax, ylabel, name, ncol in ((av, "Altitude [ft]", "vertical profile", 3), (aw, "Well Clear Score", "WCS(t)", 2)):
        ax.set_xlim(t0, t1)
        ax.set_xlabel("Time [s]")
        ax.set_ylabel(ylabel)
        ax.set_title(name)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.13), ncol=ncol)
    conflict = " -- still in conflict" if r.conflict else ""
    fig.suptitle(f"{title}: {value_label(r)}{' (chosen)' if chosen else ''}{conflict}")
    return io.save_figure(path, fig, dpi)
