"""Resolution figures of an air run: the candidates the search flew and the one it chose on the map,
their WCS over time, the return offsets and one panel per candidate (``render`` draws them when a
resolution was recovered).

Figures are written atomically as PNG with fixed metadata (:func:`reports.io.save_figure`), so the
same config gives the same bytes.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from models import units as u  # noqa: E402
from reports import io  # noqa: E402
from stages.air.figure_style import RES_COLOURS, SCORE_NAMES  # noqa: E402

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
