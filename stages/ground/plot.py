"""plot (ground): the paper's figure families, maps in metres with a scale bar.

Fig. 4 impact PDF, Fig. 5 fatality curve, Figs. 7-11 population, building
cover, people in cars, exposed people and the ground risk map, Fig. 12 the
two paths, Fig. 13 the risk along each path.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

from models.ground import fatality  # noqa: E402
from reports import io  # noqa: E402

PATH_STYLE = {"direct": dict(color="#1f77b4", lw=2.0, ls="-"), "risk_minimised": dict(color="#2ca02c", lw=2.0, ls="-")}
LABEL = {"direct": "direct path", "risk_minimised": "risk-minimised path"}


def _extent_km(grid):
    xmin, ymin, xmax, ymax = grid.bounds
    return [xmin / 1e3, xmax / 1e3, ymin / 1e3, ymax / 1e3]


def _scale_bar(ax, km=5.0):
    x0, x1 = ax.get_xlim()
    y0, y1 = ax.get_ylim()
    xs, ys = x0 + 0.06 * (x1 - x0), y0 + 0.05 * (y1 - y0)
    ax.plot([xs, xs + km], [ys, ys], color="k", lw=3)
    ax.text(xs + km / 2, ys + 0.015 * (y1 - y0), f"{km:g} km", ha="center", va="bottom", fontsize=8)


def _map(
    grid, data, title, label, path, dpi, norm=None, cmap="viridis", mask=None, paths=None, ends=None, backdrop=None
):
    fig, ax = plt.subplots(figsize=(7.2, 8.2))
    if backdrop is not None:  # the city's extent in light grey
        ax.imshow(
            np.ma.masked_where(~backdrop, np.ones(backdrop.shape)),
            extent=_extent_km(grid),
            origin="upper",
            cmap="Greys",
            vmin=0,
            vmax=6,
            interpolation="nearest",
        )
    shown = np.ma.masked_where(mask, data) if mask is not None else data
    im = ax.imshow(shown, extent=_extent_km(grid), origin="upper", cmap=cmap, norm=norm, interpolation="nearest")
    if paths is not None:
        for name, xs, ys in zip(paths.names, paths.xs, paths.ys):
            ax.plot(np.asarray(xs) / 1e3, np.asarray(ys) / 1e3, label=LABEL.get(name, name), **PATH_STYLE.get(name, {}))
    if ends is not None:
        ax.plot(ends[0][0] / 1e3, ends[1][0] / 1e3, "o", color="white", mec="k", ms=8, label="start")
        ax.plot(ends[0][1] / 1e3, ends[1][1] / 1e3, "*", color="white", mec="k", ms=13, label="goal")
        ax.legend(loc="upper right", fontsize=8)
    cb = fig.colorbar(im, ax=ax, shrink=0.75)
    cb.set_label(label)
    ax.set_xlabel(f"Easting [km] ({grid.crs})")
    ax.set_ylabel(f"Northing [km] ({grid.crs})")
    ax.set_title(title)
    _scale_bar(ax)
    io.save_figure(path, fig, dpi)


def impact_pdf(model, title, path, dpi):
    k = model.kernel
    half = (k.half + 0.5) * k.cell
    fig, ax = plt.subplots(figsize=(6.4, 5.4))
    pdf = k.p_fall / (k.cell * k.cell)
    im = ax.imshow(
        np.ma.masked_equal(pdf, 0),
        extent=[-half, half, -half, half],
        origin="upper",
        cmap="viridis",
        interpolation="nearest",
    )
    ax.plot(0, 0, "+", color="w", ms=14, mew=2, label="failure point")
    circ = np.median(model.distance)
    t = np.linspace(0, 2 * np.pi, 200)
    ax.plot(circ * np.sin(t), circ * np.cos(t), "w--", lw=1.2, zorder=3, label=f"median distance {circ:.0f} m")
    fig.colorbar(im, ax=ax).set_label("impact probability density [1/m$^2$]")
    ax.set_xlabel("East offset [m]")
    ax.set_ylabel("North offset [m]")
    ax.set_title(f"{title}\nimpact point PDF, {len(model.distance):,} samples, {k.cell:g} m cells")
    ax.legend(fontsize=8, loc="upper right")
    io.save_figure(path, fig, dpi)


def fatality_curve(model, vehicle, title, path, dpi):
    e_max = max(600.0, float(np.percentile(model.energy, 99.5)))
    e = np.linspace(0, e_max, 1201)
    fig, ax = plt.subplots(figsize=(7, 4.6))
    ax.plot(
        e,
        fatality.p_fatality(e, vehicle.fatality_alpha, vehicle.fatality_e0),
        "k",
        lw=2,
        label=f"P_fat|impact, alpha={vehicle.fatality_alpha}/J, E0={vehicle.fatality_e0:g} J",
    )
    ax.axvline(vehicle.fatality_e0, color="grey", ls=":", lw=1)
    ax2 = ax.twinx()
    ax2.hist(model.energy, bins=80, color="#ff7f0e", alpha=0.45, density=True, label="impact energies (MC)")
    ax2.set_ylabel("density of impact energy [1/J]")
    ax.set_xlabel("impact kinetic energy E [J]")
    ax.set_ylabel("probability of fatality")
    ax.set_ylim(0, 1.02)
    ax.set_xlim(0, e_max)
    ax.set_title(f"{title}\nprobability of fatality vs impact energy")
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=8, loc="center right")
    ax.grid(alpha=0.3)
    io.save_figure(path, fig, dpi)


def risk_along(scores, title, path, dpi):
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(8, 6.4), sharex=True)
    for name, pr in scores.items():
        st = PATH_STYLE.get(name, {})
        per_m = pr.risk / np.maximum(np.gradient(pr.s), 1e-9)
        a1.plot(pr.s / 1e3, per_m, color=st.get("color"), lw=1.0, label=f"{LABEL.get(name, name)}")
        a2.plot(
            pr.s / 1e3,
            np.cumsum(pr.risk),
            color=st.get("color"),
            lw=1.6,
            label=f"{LABEL.get(name, name)}: {pr.total:.3e} in {pr.time:.1f} s",
        )
    a1.set_yscale("log")
    a1.set_ylabel("risk per metre flown [fatalities/m]")
    a1.set_title(f"{title}\nrisk along the path (P_event x P_fat|event)")
    a1.grid(alpha=0.3, which="both")
    a1.legend(fontsize=8)
    a2.set_xlabel("distance along path [km]")
    a2.set_ylabel("cumulative risk [fatalities]")
    a2.grid(alpha=0.3)
    a2.legend(fontsize=8)
    io.save_figure(path, fig, dpi)


def tasks(model, exp, risk, paths, scores, vehicle, ends, title, dpi) -> list:
    """(file name, draw(path)) of every ground figure (Figs. 4, 5, 7-13)."""
    from scipy import ndimage  # lazy: start-up (scipy about 0.3 s to import), only this path needs it

    g = exp.grid
    outside = exp.zone == 0

    def pos(a):
        vmax = float(a.max())
        return LogNorm(vmin=max(float(np.percentile(a[a > 0], 2)), vmax * 1e-4), vmax=vmax)

    wide = ndimage.maximum_filter(exp.cars, size=5)  # roads are one cell wide: drawn 5 cells wide
    cell = f"{g.cell:g} m cell"
    risk_map = dict(norm=pos(risk), cmap="magma", mask=outside)
    maps = (  # (figure, cells, what they show, colour-bar label, how drawn)
        ("fig07_population", exp.residents, f"residents per {cell} (2020 census, dasymetric)", "people per cell",
         dict(norm=pos(exp.residents), mask=outside)),
        ("fig08_building_cover", exp.cover, "building-to-land ratio (synthetic unless a GeoTIFF is given)",
         "cover ratio [-]", dict(cmap="cividis", mask=outside)),
        ("fig09_traffic", wide, f"people in cars per {cell} (synthetic road layer, drawn 5 cells wide)",
         "people per cell", dict(cmap="plasma", mask=outside | (wide <= 0), backdrop=~outside)),
        ("fig10_exposure", exp.exposed, f"people exposed to a falling UAV per {cell}", "people per cell",
         dict(norm=pos(exp.exposed), mask=outside)),
        ("fig11_risk_map", risk, "ground risk map P_fat|event", "fatalities per event", risk_map),
        ("fig12_paths", risk, "flight paths over the ground risk map", "P_fat|event",
         dict(risk_map, paths=paths, ends=ends)),
    )  # fmt: skip
    return [
        ("groundrisk_fig04_impact_pdf.png", lambda p: impact_pdf(model, title, p, dpi)),
        ("groundrisk_fig05_fatality_curve.png", lambda p: fatality_curve(model, vehicle, title, p, dpi)),
        *(
            (f"groundrisk_{fig}.png", _map_task(g, a, f"{title}\n{what}", label, dpi, kw))
            for fig, a, what, label, kw in maps
        ),
        ("groundrisk_fig13_risk_along_path.png", lambda p: risk_along(scores, title, p, dpi)),
    ]


def _map_task(g, cells, title, label, dpi, how: dict):
    """draw(path) of one map figure (:func:`_map` with ``how`` as its keywords)."""
    return lambda path: _map(g, cells, title, label, path, dpi, **how)


def render(model, exp, risk, paths, scores, vehicle, ends, title: str, dpi: int) -> dict:
    """Every figure of a ground run as PNG bytes by file name (cached as one stage)."""
    return io.draw_all(tasks(model, exp, risk, paths, scores, vehicle, ends, title, dpi))
