"""plot (sea): PDAF truth vs estimate in clutter (Fig. 11), encounter trajectories with
tangent waypoints, safety circles, trigger events and time marks (Figs. 12-14), distance to target over
time; the steps the last-resort layer steered are marked in magenta."""

from __future__ import annotations

from pathlib import Path

import matplotlib

from stages.sea import score

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from reports import io  # noqa: E402


def _square_extent(ax, xs, ys, pad=0.08, min_ratio=0.6):
    """Axis limits holding every point, the narrow axis widened to at least ``min_ratio`` of the
    wide one, so that an encounter along one axis is not drawn as a thin strip."""
    x0, x1, y0, y1 = np.nanmin(xs), np.nanmax(xs), np.nanmin(ys), np.nanmax(ys)
    w, h = max(x1 - x0, 1.0), max(y1 - y0, 1.0)
    big = max(w, h)
    w2, h2 = max(w, min_ratio * big) * (1 + pad), max(h, min_ratio * big) * (1 + pad)
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    ax.set_xlim(cx - w2 / 2, cx + w2 / 2)
    ax.set_ylim(cy - h2 / 2, cy + h2 / 2)


def _mark_every(duration_s: float) -> float:
    """Time-mark spacing: 5, 10, 20 or 30 s, the first giving at most 12 marks over the run."""
    return next((d for d in (5.0, 10.0, 20.0, 30.0) if duration_s / d <= 12), 60.0)


def trajectories(run, title, path, dpi):
    fig, ax = plt.subplots(figsize=(10, 7.5))
    ax.plot(run.own[:, 1], run.own[:, 0], color="C0", lw=2, label="own ship")
    em = getattr(run, "emergency", None)
    if em is not None and em.any():
        pts = run.own[em]
        ax.plot(pts[:, 1], pts[:, 0], ".", color="m", ms=4, zorder=4, label="last-resort escape")
    gp = np.vstack([run.start, run.waypoints])
    ax.plot(gp[:, 1], gp[:, 0], "k:", lw=1, label="global path")
    for j, tid in enumerate(run.target_ids):
        ax.plot(
            run.tracks[:, j, 1],
            run.tracks[:, j, 0],
            color="0.35",
            lw=0,
            marker="x",
            ms=3,
            alpha=0.7,
            markevery=max(len(run.t) // 40, 1),
            label=f"{tid} PDAF track (estimate)",
        )
        ax.plot(
            run.targets[:, j, 1],
            run.targets[:, j, 0],
            color=f"C{j + 1}",
            lw=1.6,
            ls="--",
            zorder=3,
            label=f"{tid} (true)",
        )
        k = int(np.argmin(np.hypot(run.own[:, 0] - run.targets[:, j, 0], run.own[:, 1] - run.targets[:, j, 1])))
        c = plt.Circle(
            (run.targets[k, j, 1], run.targets[k, j, 0]), run.clearance, color=f"C{j + 1}", fill=False, lw=1, alpha=0.8
        )
        ax.add_patch(c)
        ax.plot([run.own[k, 1], run.targets[k, j, 1]], [run.own[k, 0], run.targets[k, j, 0]], color="grey", lw=0.8)
    first = True
    for e in run.events:
        k = int(np.searchsorted(run.t, e["t"]))
        k = min(k, len(run.t) - 1)
        if e["kind"] == "avoid":
            ax.plot(e["waypoint"][1], e["waypoint"][0], "r*", ms=12, label="tangent waypoint" if first else None)
            ax.plot(run.own[k, 1], run.own[k, 0], "r^", ms=7, label="avoidance trigger" if first else None)
            first = False
        elif e["kind"] == "return":
            ax.plot(run.own[k, 1], run.own[k, 0], "gs", ms=6)
        elif e["kind"] == "emergency":
            ax.plot(run.own[k, 1], run.own[k, 0], "mX", ms=8, zorder=6)
    ax.plot([], [], "gs", ms=6, label="return to global path")
    if any(e["kind"] == "emergency" for e in run.events):
        ax.plot([], [], "mX", ms=8, label="last-resort layer takes over")
    # time marks: the own ship and every target at the same instants, one colour per instant
    every = _mark_every(float(run.t[-1] - run.t[0]) if len(run.t) > 1 else 1.0)
    k = np.flatnonzero(np.isclose(np.mod(run.t + 1e-9, every), 0.0, atol=1e-6))
    if len(k):
        norm = matplotlib.colors.Normalize(run.t[0], run.t[-1])
        kw = dict(c=run.t[k], cmap="viridis", norm=norm, s=22, edgecolors="k", linewidths=0.4, zorder=5)
        sc = ax.scatter(run.own[k, 1], run.own[k, 0], marker="o", **kw)
        for j in range(len(run.target_ids)):
            ax.scatter(run.targets[k, j, 1], run.targets[k, j, 0], marker="D", **kw)
        cb = fig.colorbar(sc, ax=ax, shrink=0.5, pad=0.1, location="bottom")
        cb.set_label(f"time mark [s], every {every:g} s (o own ship, ◆ targets)")
    r = run.clearance
    xs = np.r_[run.own[:, 1], run.targets[:, :, 1].ravel(), gp[:, 1]]
    ys = np.r_[run.own[:, 0], run.targets[:, :, 0].ravel(), gp[:, 0]]
    _square_extent(ax, np.r_[xs - r, xs + r], np.r_[ys - r, ys + r])
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("East [m]")
    ax.set_ylabel("North [m]")
    ax.set_title(f"{title}\ntrajectories; circles: {run.clearance:g} m safety radius at closest approach")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    io.save_figure(path, fig, dpi)


def distance(run, title, path, dpi):
    fig, ax = plt.subplots(figsize=(8, 4.2))
    for j, tid in enumerate(run.target_ids):
        d = np.hypot(run.own[:, 0] - run.targets[:, j, 0], run.own[:, 1] - run.targets[:, j, 1])
        ax.plot(run.t, d, color=f"C{j + 1}", label=f"own ship to {tid}")  # the target's colour of the map
    ax.axhline(run.clearance, color="r", ls="--", lw=1, label=f"safety radius {run.clearance:g} m")
    for e in run.events:
        if e["kind"] in ("avoid", "return"):
            ax.axvline(e["t"], color="r" if e["kind"] == "avoid" else "g", lw=0.6, alpha=0.6)
    em = getattr(run, "emergency", None)
    if em is not None and em.any():
        edges = np.flatnonzero(np.diff(np.r_[0, em.astype(int), 0]))
        for i, (a, b) in enumerate(zip(edges[::2], edges[1::2])):
            ax.axvspan(
                run.t[a],
                run.t[b - 1] + (run.t[1] - run.t[0]),
                color="m",
                alpha=0.2,
                lw=0,
                label=None if i else "last-resort escape",
            )
    ax.set_yscale("log")
    ax.set_xlabel("Time [s]")
    ax.set_ylabel("Distance [m]")
    ax.set_title(f"{title}\ndistance to target (red: avoidance trigger, green: return)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    io.save_figure(path, fig, dpi)


def pdaf_figure(truth, est, scans, title, path, dpi):
    fig, ax = plt.subplots(figsize=(6.5, 7))
    pts = np.vstack([s for s in scans if len(s)]) if scans else np.empty((0, 2))
    ax.scatter(pts[:, 0], pts[:, 1], s=2, color="grey", alpha=0.35, label="detections (target + clutter)")
    ax.plot(truth[:, 0], truth[:, 1], "k-", lw=2, label="truth")
    ax.plot(est[:, 0], est[:, 1], "C3.-", lw=1.2, ms=4, label="PDAF estimate")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(f"{title}\nPDAF: truth vs estimate in clutter")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    io.save_figure(path, fig, dpi)


def run(sim, name, title, folder, dpi) -> list[Path]:
    folder = Path(folder)
    out = [folder / f"{name}_trajectories.png", folder / f"{name}_distance.png"]
    trajectories(sim, title, out[0], dpi)
    distance(sim, title, out[1], dpi)
    return out


def _all(sim, detector, name, title, folder, dpi) -> list[Path]:

    out = run(sim, name, title, folder, dpi)
    truth, est, scans = score.pdaf_validation_run(detector, 0)
    fig11 = Path(folder) / "ship_fig11_pdaf.png"
    pdaf_figure(truth, est, scans, "PDAF validation (Table 3), seed 0", fig11, dpi)
    return out + [fig11]


def render(sim, detector, name: str, title: str, dpi: int) -> dict:
    """Every figure of a sea run as PNG bytes by file name (cached as one stage)."""
    return io.render_pngs(_all, sim, detector, name, title, dpi=dpi)
